// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/ogre_xml/bulk.h"

#include <algorithm>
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

class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  // Moves to `to`, counting lines.
  void Advance(std::size_t to) {
    line_ += static_cast<int>(std::count(s_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                         s_.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
    pos_ = to;
  }
  // Skips past `terminator` found at or after pos_; false when there is none.
  bool SkipPast(std::string_view terminator) {
    const std::size_t at = s_.find(terminator, pos_);
    if (at == std::string_view::npos) return false;
    Advance(at + terminator.size());
    return true;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

struct Tag {
  enum Kind { kStart, kEnd, kEmpty, kOther } kind = kOther;
  std::string_view name;
  std::size_t begin = 0;  // position of '<'
};

// Reads the markup at sc.pos_ (a '<'); false when it does not end.
bool ReadTag(Scanner& sc, Tag& tag) {
  std::string_view s = sc.s_;
  tag.begin = sc.pos_;
  const std::string_view rest = s.substr(sc.pos_);
  if (rest.starts_with("<!--")) {
    tag.kind = Tag::kOther;
    return sc.SkipPast("-->");
  }
  if (rest.starts_with("<![CDATA[")) {
    tag.kind = Tag::kOther;
    return sc.SkipPast("]]>");
  }
  if (rest.starts_with("<?")) {
    tag.kind = Tag::kOther;
    return sc.SkipPast("?>");
  }
  if (rest.starts_with("<!")) {  // DOCTYPE and the like (no internal subsets in meshes)
    tag.kind = Tag::kOther;
    return sc.SkipPast(">");
  }
  const bool end = rest.starts_with("</");
  std::size_t i = sc.pos_ + (end ? 2 : 1);
  const std::size_t name_begin = i;
  while (i < s.size() && NameChar(s[i])) ++i;
  tag.name = s.substr(name_begin, i - name_begin);
  // Attributes: a '>' inside a quoted value does not end the tag.
  char quote = 0;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      break;
    }
  }
  if (i >= s.size() || tag.name.empty()) return false;
  tag.kind = end ? Tag::kEnd : (s[i - 1] == '/' ? Tag::kEmpty : Tag::kStart);
  sc.Advance(i + 1);
  return true;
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
    sc.Advance(lt);
    const int tag_line = sc.line_;
    Tag tag;
    if (!ReadTag(sc, tag)) return std::nullopt;
    if (tag.kind != Tag::kStart) continue;
    const BulkKind* kind = nullptr;
    for (const BulkKind& k : kKinds)
      if (tag.name == k.container) kind = &k;
    if (kind == nullptr) continue;

    // A bulk container: scan its content, counting and cutting between direct children.
    BulkChunk chunk;
    chunk.container = std::string(kind->container);
    chunk.line = tag_line;
    const std::size_t content_begin = sc.pos_;
    const int content_line = sc.line_;
    BulkBatch batch{content_begin, content_begin, content_line};
    int depth = 1;
    std::size_t content_end = 0;
    while (content_end == 0) {
      const std::size_t next = s.find('<', sc.pos_);
      if (next == std::string_view::npos) return std::nullopt;
      sc.Advance(next);
      Tag t;
      if (!ReadTag(sc, t)) return std::nullopt;
      switch (t.kind) {
        case Tag::kStart:
          if (depth == 1 && t.name == kind->child) ++chunk.children;
          ++depth;
          break;
        case Tag::kEmpty:
          if (depth == 1 && t.name == kind->child) ++chunk.children;
          break;
        case Tag::kEnd:
          if (--depth == 0) {
            if (t.name != kind->container) return std::nullopt;
            content_end = t.begin;
          }
          break;
        case Tag::kOther:
          break;
      }
      // Between direct children: close the batch once it is big enough.
      if (depth == 1 && sc.pos_ - batch.begin >= batch_bytes) {
        batch.end = sc.pos_;
        chunk.batches.push_back(batch);
        batch = {sc.pos_, sc.pos_, sc.line_};
      }
    }
    batch.end = content_end;
    if (batch.end > batch.begin) chunk.batches.push_back(batch);

    // Skeleton: everything up to the start tag's '>', the marker attribute, then the cut
    // content's newlines, then on from the end tag.
    const std::size_t gt = content_begin - 1;
    out.skeleton.append(s.substr(copied, gt - copied));
    out.skeleton += ' ';
    out.skeleton += kBulkAttribute;
    out.skeleton += "=\"" + std::to_string(out.chunks.size()) + "\">";
    out.skeleton.append(static_cast<std::size_t>(
                            std::count(s.begin() + static_cast<std::ptrdiff_t>(content_begin),
                                       s.begin() + static_cast<std::ptrdiff_t>(content_end), '\n')),
                        '\n');
    copied = content_end;
    out.chunks.push_back(std::move(chunk));
  }
  if (out.chunks.empty()) return std::nullopt;
  out.skeleton.append(s.substr(copied));
  return out;
}

}  // namespace meshpress::formats::ogre_xml
