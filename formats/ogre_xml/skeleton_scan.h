// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml reader's fast path: a scanner for a strict subset of XML 1.0 that builds
// a compact read-only element tree in three flat vectors, instead of tinyxml2's DOM.
//
// The subset: an optional UTF-8 BOM (at the very start), XML declarations and processing
// instructions before anything else (tinyxml2 refuses them later), comments outside the root
// element, blanks (space, tab, CR, LF) between markup, elements with ASCII names, attributes in
// single or double quotes (at least one blank before each), self-closing tags and matching end
// tags; no text content (the skeleton reader reads none). Attribute values are what tinyxml2
// (9.0, as the reader configures it: entities processed) makes of them: CR LF, LF CR, CR and
// LF each become one LF, tabs are kept (tinyxml2 does no attribute-value normalisation), the
// five predefined entities and character references (`&#N;`, `&#xH;`, to an XML character)
// are decoded. Anything else (DOCTYPE, CDATA, text, comments inside elements, an unknown
// entity or a reference tinyxml2 treats oddly, `<` in a value, duplicate attributes, a second
// root, more than 64 levels, malformed anything) makes Scan() return false: the caller then
// parses the whole document with tinyxml2, so that every result and every error message is
// tinyxml2's. Bytes that are not UTF-8 are kept as they are, as tinyxml2 keeps them.
#pragma once

#include <cstdint>
#include <cstring>
#include <new>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/page_buffer.h"

namespace meshpress::formats::ogre_xml {

class XmlScan {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  // Element 0 is the root; elements are in document order, so an element's first child (if
  // it has children) is the next element, and its attributes run up to the next element's.
  struct Element {
    std::uint32_t name = 0;  // offset of the name in the document
    std::uint32_t line = 1;  // line of its '<'
    std::uint32_t attr = 0;  // index of its first attribute
    std::uint32_t next = 0;  // next sibling, 0 when none (the root has none)
    std::uint16_t name_len = 0;
    std::uint16_t has_child = 0;
  };
  struct Attribute {
    std::uint32_t name = 0;   // offset in the document
    std::uint32_t value = 0;  // offset in the document, or in decoded() when decoded
    std::uint32_t bits = 0;   // value length << 8 | name length << 1 | decoded
  };

  // Scans `doc` (which must outlive the tree); false when it is outside the subset.
  bool Scan(std::span<const std::uint8_t> doc);

  std::size_t size() const { return elements_.size(); }
  std::string_view Name(std::uint32_t e) const {
    return {doc_ + elements_[e].name, elements_[e].name_len};
  }
  int Line(std::uint32_t e) const { return static_cast<int>(elements_[e].line); }
  std::uint32_t FirstChild(std::uint32_t e) const { return elements_[e].has_child ? e + 1 : kNone; }
  std::uint32_t Next(std::uint32_t e) const {
    return elements_[e].next ? elements_[e].next : kNone;
  }
  std::uint32_t AttrBegin(std::uint32_t e) const { return elements_[e].attr; }
  std::uint32_t AttrEnd(std::uint32_t e) const {
    return e + 1 < elements_.size() ? elements_[e + 1].attr
                                    : static_cast<std::uint32_t>(attrs_.size());
  }
  std::string_view AttrName(std::uint32_t a) const {
    return {doc_ + attrs_[a].name, (attrs_[a].bits >> 1) & 0x7F};
  }
  std::string_view AttrValue(std::uint32_t a) const {
    const Attribute& x = attrs_[a];
    return {((x.bits & 1) ? decoded_.data() : doc_) + x.value, x.bits >> 8};
  }
  // The attribute `name` (NUL-terminated) of `e`, kNone when it has none. Compares in place:
  // no strlen or memcmp call per lookup (the reader makes several per keyframe).
  std::uint32_t FindAttr(std::uint32_t e, const char* name) const {
    for (std::uint32_t a = AttrBegin(e), end = AttrEnd(e); a < end; ++a) {
      const Attribute& x = attrs_[a];
      const char* p = doc_ + x.name;
      const std::uint32_t n = (x.bits >> 1) & 0x7F;
      std::uint32_t i = 0;
      while (i < n && name[i] == p[i]) ++i;
      if (i == n && name[n] == 0) return a;
    }
    return kNone;
  }

 private:
  // An array of plain records with a fixed capacity, inside table_.
  template <typename T>
  class Array {
   public:
    void Place(T* at, std::size_t capacity) {
      data_ = at;
      size_ = 0;
      capacity_ = capacity;
    }
    std::size_t size() const { return size_; }
    bool full() const { return size_ == capacity_; }
    void push_back(const T& v) { new (data_ + size_++) T(v); }  // callers check full() first
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }

   private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
  };

  const char* doc_ = nullptr;
  // Both arrays in one block, sized from the document up front: the tree of a 1 MB document
  // is about 0.7 MB of fresh memory, which a PageBuffer maps in one huge page.
  PageBuffer table_;
  Array<Element> elements_;
  Array<Attribute> attrs_;
  std::string decoded_;  // values with references or line breaks, as tinyxml2 gives them
};

}  // namespace meshpress::formats::ogre_xml
