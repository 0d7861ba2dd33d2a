// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/ogre_xml/bulk.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <string_view>

namespace meshpress::formats::ogre_xml {
namespace {

// Containers worth cutting, with the child element they hold.
struct BulkKind {
  std::string_view container, child;
};
constexpr BulkKind kKinds[] = {{"vertexbuffer", "vertex"}, {"faces", "face"}};

bool NameChar(char c) {
  return c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '>' && c != '/' && c != '=';
}

// Newlines in [p, end), eight bytes at a time.
std::size_t CountNewlines(const char* p, const char* end) {
  std::size_t n = 0;
  for (; p + 8 <= end; p += 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    const std::uint64_t x = w ^ 0x0A0A0A0A0A0A0A0Aull;  // '\n' bytes become zero
    const std::uint64_t t = ((x & 0x7F7F7F7F7F7F7F7Full) + 0x7F7F7F7F7F7F7F7Full) | x;
    // One bit per newline byte; summed by a multiply (no popcount instruction assumed).
    n += static_cast<std::size_t>((((~t & 0x8080808080808080ull) >> 7) * 0x0101010101010101ull) >>
                                  56);
  }
  for (; p < end; ++p) n += *p == '\n';
  return n;
}

// Positions in the document, with line numbers counted lazily (only where one is asked for,
// in one pass over the bytes in between).
class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  // `at` must not precede the previous call's position.
  int LineAt(std::size_t at) {
    line_ += static_cast<int>(CountNewlines(s_.data() + counted_, s_.data() + at));
    counted_ = at;
    return line_;
  }
  // Skips past `terminator` found at or after pos_; false when there is none.
  bool SkipPast(std::string_view terminator) {
    const std::size_t at = s_.find(terminator, pos_);
    if (at == std::string_view::npos) return false;
    pos_ = at + terminator.size();
    return true;
  }

  std::string_view s_;
  std::size_t pos_ = 0;

 private:
  std::size_t counted_ = 0;  // line_ is the line of this position
  int line_ = 1;
};

struct Tag {
  enum Kind { kStart, kEnd, kEmpty, kOther } kind = kOther;
  std::string_view name;
  std::size_t begin = 0;  // position of '<'
};

// Reads the markup at sc.pos_ (a '<'); false when it does not end.
bool ReadTag(Scanner& sc, Tag& tag) {
  const std::string_view s = sc.s_;
  tag.begin = sc.pos_;
  const char* p = s.data() + sc.pos_;
  const char* const end = s.data() + s.size();
  if (end - p >= 2 && (p[1] == '!' || p[1] == '?')) {
    const std::string_view rest(p, static_cast<std::size_t>(end - p));
    tag.kind = Tag::kOther;
    if (rest.starts_with("<!--")) return sc.SkipPast("-->");
    if (rest.starts_with("<![CDATA[")) return sc.SkipPast("]]>");
    if (rest.starts_with("<?")) return sc.SkipPast("?>");
    return sc.SkipPast(">");  // DOCTYPE and the like (no internal subsets in meshes)
  }
  const bool is_end = end - p >= 2 && p[1] == '/';
  const char* q = p + (is_end ? 2 : 1);
  const char* name_begin = q;
  while (q < end && NameChar(*q)) ++q;
  tag.name = std::string_view(name_begin, static_cast<std::size_t>(q - name_begin));
  // The tag ends at the first '>' outside a quoted attribute value ('>' may appear inside
  // one); a table finds the next '>' or quote in one test per byte.
  static constexpr auto kStop = [] {
    std::array<bool, 256> t{};
    t['>'] = t['"'] = t['\''] = true;
    return t;
  }();
  for (;;) {
    while (q < end && !kStop[static_cast<unsigned char>(*q)]) ++q;
    if (q == end) return false;
    if (*q == '>') break;
    const char quote = *q++;
    while (q < end && *q != quote) ++q;
    if (q == end) return false;
    ++q;
  }
  if (tag.name.empty()) return false;
  tag.kind = is_end ? Tag::kEnd : (q[-1] == '/' ? Tag::kEmpty : Tag::kStart);
  sc.pos_ = static_cast<std::size_t>(q - s.data()) + 1;
  return true;
}

// The first "<name" at or after `from` (before `to`) followed by a character that ends a tag
// name, or npos. memchr for the needle's rarest byte in the text ahead ("</faces" has an 's'
// that <face> elements lack), then compare: the needle starts with the document's most
// common byte, on which a plain search crawls.
std::size_t FindTagStart(std::string_view s, std::string_view open, std::size_t from,
                         std::size_t to) {
  const std::size_t m = open.size();
  if (to > s.size() || from + m > to) return std::string_view::npos;
  std::array<std::size_t, 256> seen{};
  const std::size_t sample_end = std::min(to, from + 4096);
  for (std::size_t i = from; i < sample_end; ++i) ++seen[static_cast<unsigned char>(s[i])];
  std::size_t k = 0;
  for (std::size_t i = 1; i < m; ++i)
    if (seen[static_cast<unsigned char>(open[i])] <= seen[static_cast<unsigned char>(open[k])])
      k = i;
  const char* const base = s.data();
  for (std::size_t at = from; at + m <= to;) {
    const void* hit = std::memchr(base + at + k, open[k], to - at - k);
    if (hit == nullptr) return std::string_view::npos;
    const std::size_t start = static_cast<std::size_t>(static_cast<const char*>(hit) - base) - k;
    if (start + m > to) return std::string_view::npos;
    if (std::memcmp(base + start, open.data(), m) == 0 &&
        (start + m >= s.size() || !NameChar(base[start + m])))
      return start;
    at = start + 1;
  }
  return std::string_view::npos;
}

}  // namespace

std::optional<BulkSplit> SplitBulk(std::span<const std::uint8_t> doc, std::size_t min_bytes,
                                   std::size_t batch_bytes) {
  if (doc.size() < min_bytes) return std::nullopt;
  const std::string_view s(reinterpret_cast<const char*>(doc.data()), doc.size());
  Scanner sc(s);
  BulkSplit out;
  out.skeleton.reserve(doc.size() / 16);
  std::size_t copied = 0;  // bytes of `s` already in the skeleton

  while (true) {
    const std::size_t lt = s.find('<', sc.pos_);
    if (lt == std::string_view::npos) break;
    sc.pos_ = lt;
    Tag tag;
    if (!ReadTag(sc, tag)) return std::nullopt;
    if (tag.kind != Tag::kStart) continue;
    const BulkKind* kind = nullptr;
    for (const BulkKind& k : kKinds)
      if (tag.name == k.container) kind = &k;
    if (kind == nullptr) continue;

    // A bulk container: its content runs to the first "</container" (if that one is inside
    // a comment or CDATA, the last batch ends in an unterminated comment, which tinyxml2
    // rejects, and the reader starts again on the whole document).
    BulkChunk chunk;
    chunk.container = std::string(kind->container);
    chunk.line = sc.LineAt(tag.begin);
    const std::size_t content_begin = sc.pos_;
    const std::string close = "</" + chunk.container;
    const std::size_t content_end = FindTagStart(s, close, content_begin, s.size());
    if (content_end == std::string_view::npos) return std::nullopt;
    std::size_t after = content_end + close.size();
    while (after < s.size() &&
           (s[after] == ' ' || s[after] == '\t' || s[after] == '\r' || s[after] == '\n'))
      ++after;
    if (after >= s.size() || s[after] != '>') return std::nullopt;
    // Batches end before a child's start tag (a cut inside a comment, CDATA or a nested
    // element of the same name makes that batch malformed: again the whole document).
    const std::string open = "<" + std::string(kind->child);
    const int first_line = sc.LineAt(content_begin);  // in order: LineAt only moves on
    std::size_t begin = content_begin;
    while (content_end - begin > batch_bytes) {
      const std::size_t cut = FindTagStart(s, open, begin + batch_bytes, content_end);
      if (cut == std::string_view::npos) break;
      chunk.batches.push_back({begin, cut, sc.LineAt(begin)});
      begin = cut;
    }
    chunk.batches.push_back({begin, content_end, sc.LineAt(begin)});

    // Skeleton: everything up to the start tag's '>', the marker attribute, then the cut
    // content's newlines, then on from the end tag.
    const std::size_t gt = content_begin - 1;
    out.skeleton.append(s.substr(copied, gt - copied));
    out.skeleton += ' ';
    out.skeleton += kBulkAttribute;
    out.skeleton += "=\"" + std::to_string(out.chunks.size()) + "\">";
    const int last_line = sc.LineAt(content_end);
    out.skeleton.append(static_cast<std::size_t>(last_line - first_line), '\n');
    copied = content_end;
    sc.pos_ = after + 1;
    out.chunks.push_back(std::move(chunk));
  }
  if (out.chunks.empty()) return std::nullopt;
  out.skeleton.append(s.substr(copied));
  return out;
}

}  // namespace meshpress::formats::ogre_xml
