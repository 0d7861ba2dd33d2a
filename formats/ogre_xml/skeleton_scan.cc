// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/ogre_xml/skeleton_scan.h"

#include <algorithm>
#include <array>

namespace meshpress::formats::ogre_xml {
namespace {

constexpr int kMaxDepth = 64;  // tinyxml2 9.0 refuses more than 100

// Byte classes, one table lookup per byte in the loops.
enum : std::uint8_t {
  kBlank = 1,      // space, tab, CR, LF (tinyxml2 also skips \v and \f: those fall back)
  kNameStart = 2,  // ASCII letters, '_', ':'
  kNameChar = 4,   // and digits, '.', '-'
  kValueStop = 8,  // ends the plain run of a value: a quote, '<', '&', CR, LF
};
constexpr std::array<std::uint8_t, 256> kClass = [] {
  std::array<std::uint8_t, 256> t{};
  for (char c : {' ', '\t', '\r', '\n'}) t[static_cast<unsigned char>(c)] |= kBlank;
  for (int c = 0; c < 256; ++c) {
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    if (alpha || c == '_' || c == ':') t[static_cast<std::size_t>(c)] |= kNameStart | kNameChar;
    if ((c >= '0' && c <= '9') || c == '.' || c == '-') t[static_cast<std::size_t>(c)] |= kNameChar;
  }
  for (char c : {'"', '\'', '<', '&', '\r', '\n'}) t[static_cast<unsigned char>(c)] |= kValueStop;
  return t;
}();
inline bool Is(char c, std::uint8_t cls) { return kClass[static_cast<unsigned char>(c)] & cls; }

// XML 1.0 Char, the references decoded here; others (0, surrogates, U+FFFE...) fall back.
bool IsXmlChar(std::uint32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

// Occurrences of `c` in [p, end): memchr hops from one to the next (std::count goes byte by
// byte, and these bytes are a few percent of a document).
std::size_t CountByte(const char* p, const char* end, char c) {
  std::size_t n = 0;
  while (p < end) {
    const void* hit = std::memchr(p, c, static_cast<std::size_t>(end - p));
    if (hit == nullptr) break;
    ++n;
    p = static_cast<const char*>(hit) + 1;
  }
  return n;
}

void AppendUtf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// A character reference at p ("&#..."), up to `end`; false when tinyxml2 would not read it
// as exactly this character (no digits, too many, 'X', not an XML character).
bool DecodeCharRef(const char*& p, const char* end, std::string& out) {
  const char* q = p + 2;
  const bool hex = q < end && *q == 'x';
  if (hex) ++q;
  const char* digits = q;
  std::uint32_t c = 0;
  for (; q < end && *q != ';'; ++q) {
    unsigned d;
    if (*q >= '0' && *q <= '9') {
      d = static_cast<unsigned>(*q - '0');
    } else if (hex && *q >= 'a' && *q <= 'f') {
      d = static_cast<unsigned>(*q - 'a' + 10);
    } else if (hex && *q >= 'A' && *q <= 'F') {
      d = static_cast<unsigned>(*q - 'A' + 10);
    } else {
      return false;
    }
    if (q - digits >= (hex ? 6 : 7)) return false;
    c = c * (hex ? 16u : 10u) + d;
  }
  if (q == end || q == digits || !IsXmlChar(c)) return false;
  AppendUtf8(out, c);
  p = q + 1;
  return true;
}

// The value [p, end) as tinyxml2 gives it (StrPair ATTRIBUTE_VALUE): newlines normalised,
// entities and character references decoded. False: one that we do not mirror.
bool DecodeValue(const char* p, const char* end, std::string& out) {
  static constexpr struct {
    std::string_view pattern;
    char value;
  } kEntities[] = {{"quot;", '"'}, {"amp;", '&'}, {"apos;", '\''}, {"lt;", '<'}, {"gt;", '>'}};
  while (p < end) {
    const char c = *p;
    if (c == '\r') {
      p += p + 1 < end && p[1] == '\n' ? 2 : 1;
      out += '\n';
    } else if (c == '\n') {
      p += p + 1 < end && p[1] == '\r' ? 2 : 1;  // tinyxml2 also folds LF CR
      out += '\n';
    } else if (c != '&') {
      out += c;
      ++p;
    } else if (p + 1 < end && p[1] == '#') {
      if (!DecodeCharRef(p, end, out)) return false;
    } else {
      const std::string_view rest(p + 1, static_cast<std::size_t>(end - p - 1));
      bool found = false;
      for (const auto& e : kEntities) {
        if (rest.starts_with(e.pattern)) {
          out += e.value;
          p += 1 + e.pattern.size();
          found = true;
          break;
        }
      }
      if (!found) return false;  // tinyxml2 would keep some stale byte instead
    }
  }
  return true;
}

}  // namespace

bool XmlScan::Scan(std::span<const std::uint8_t> bytes) {
  decoded_.clear();
  // 32-bit offsets; tinyxml2 counts lines in an int. An empty document is tinyxml2's error.
  if (bytes.empty() || bytes.size() >= 0x7FFFFFFFu) return false;
  const char* const s = reinterpret_cast<const char*>(bytes.data());
  const char* const end = s + bytes.size();
  doc_ = s;
  // Every element has a '<', every attribute a '=': room for all of them, in one block.
  const std::size_t element_room = CountByte(s, end, '<');
  const std::size_t attr_room = CountByte(s, end, '=');
  static_assert(sizeof(Element) % alignof(Attribute) == 0);
  table_ = PageBuffer(element_room * sizeof(Element) + attr_room * sizeof(Attribute));
  elements_.Place(static_cast<Element*>(table_.data()), element_room);
  attrs_.Place(reinterpret_cast<Attribute*>(static_cast<Element*>(table_.data()) + element_room),
               attr_room);

  const char* p = s;
  if (bytes.size() >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
  std::uint32_t line = 1;
  bool prolog = true;  // nothing but declarations yet
  bool done = false;   // the root element is closed
  struct Open {
    std::uint32_t element, last_child;  // last_child 0: none yet
  };
  Open stack[kMaxDepth];
  int depth = 0;
  auto offset = [&](const char* at) { return static_cast<std::uint32_t>(at - s); };
  auto blanks = [&](const char*& q) {
    for (; q < end && Is(*q, kBlank); ++q) line += *q == '\n';
  };
  auto newlines = [&](const char* from, const char* to) {
    line += static_cast<std::uint32_t>(CountByte(from, to, '\n'));
  };
  auto find = [&](const char* from, std::string_view what) -> const char* {
    const std::string_view rest(from, static_cast<std::size_t>(end - from));
    const std::size_t at = rest.find(what);
    return at == std::string_view::npos ? nullptr : from + at;
  };

  for (;;) {
    blanks(p);
    if (p == end) break;
    if (*p != '<' || end - p < 2) return false;  // text, or a lone '<'
    const char c1 = p[1];
    if (c1 == '?') {
      // tinyxml2: declarations (any "<?...?>") only before everything else.
      if (!prolog) return false;
      const char* q = find(p + 2, "?>");
      if (q == nullptr) return false;
      newlines(p, q);
      p = q + 2;
      continue;
    }
    if (c1 == '!') {
      // Comments outside the root; DOCTYPE, CDATA and comments inside elements fall back.
      if (depth > 0 || end - p < 4 || std::memcmp(p, "<!--", 4) != 0) return false;
      const char* q = find(p + 4, "--");  // XML allows no "--" inside a comment
      if (q == nullptr || end - q < 3 || q[2] != '>') return false;
      newlines(p, q);
      p = q + 3;
      prolog = false;
      continue;
    }
    if (c1 == '/') {
      if (depth == 0) return false;
      const Element& open = elements_[stack[depth - 1].element];
      const char* q = p + 2;
      if (end - q < open.name_len || std::memcmp(q, s + open.name, open.name_len) != 0)
        return false;
      q += open.name_len;
      blanks(q);
      if (q == end || *q != '>') return false;
      p = q + 1;
      if (--depth == 0) done = true;
      continue;
    }

    // A start tag.
    if (done || depth == kMaxDepth) return false;
    prolog = false;
    const char* name = p + 1;
    const char* q = name;
    if (!Is(*q, kNameStart)) return false;
    for (++q; q < end && Is(*q, kNameChar); ++q) {
    }
    if (q - name > 0xFF) return false;
    if (elements_.full()) return false;  // cannot happen: each has its '<'
    const auto index = static_cast<std::uint32_t>(elements_.size());
    elements_.push_back({offset(name), line, static_cast<std::uint32_t>(attrs_.size()), 0,
                         static_cast<std::uint16_t>(q - name), 0});
    if (depth > 0) {
      Open& parent = stack[depth - 1];
      if (parent.last_child)
        elements_[parent.last_child].next = index;
      else
        elements_[parent.element].has_child = 1;
      parent.last_child = index;
    }
    const std::size_t first_attr = attrs_.size();
    for (;;) {
      const char* before = q;
      blanks(q);
      if (q == end) return false;
      if (*q == '>') {
        ++q;
        stack[depth++] = {index, 0};
        break;
      }
      if (*q == '/') {
        if (end - q < 2 || q[1] != '>') return false;
        q += 2;
        if (depth == 0) done = true;
        break;
      }
      if (q == before || !Is(*q, kNameStart)) return false;
      const char* attr = q;
      for (++q; q < end && Is(*q, kNameChar); ++q) {
      }
      const auto attr_len = static_cast<std::uint32_t>(q - attr);
      if (attr_len > 0x7F) return false;
      blanks(q);
      if (q == end || *q != '=') return false;
      ++q;
      blanks(q);
      if (q == end || (*q != '"' && *q != '\'')) return false;
      const char quote = *q++;
      const char* value = q;
      bool special = false;
      for (;;) {
        while (q < end && !Is(*q, kValueStop)) ++q;
        if (q == end || *q == '<') return false;
        if (*q == quote) break;
        if (*q != '"' && *q != '\'') {
          special = true;
          line += *q == '\n';
        }
        ++q;
      }
      const std::string_view attr_name(attr, attr_len);
      for (std::size_t a = first_attr; a < attrs_.size(); ++a)
        if (AttrName(static_cast<std::uint32_t>(a)) == attr_name) return false;
      if (attrs_.full()) return false;  // cannot happen: each has its '='
      Attribute a{offset(attr), offset(value), 0};
      std::size_t len = static_cast<std::size_t>(q - value);
      if (special) {
        a.value = static_cast<std::uint32_t>(decoded_.size());
        if (!DecodeValue(value, q, decoded_)) return false;
        len = decoded_.size() - a.value;
      }
      if (len >= (1u << 24)) return false;
      a.bits = static_cast<std::uint32_t>(len) << 8 | attr_len << 1 | (special ? 1u : 0u);
      attrs_.push_back(a);
      ++q;
    }
    p = q;
  }
  return done && depth == 0;
}

}  // namespace meshpress::formats::ogre_xml
