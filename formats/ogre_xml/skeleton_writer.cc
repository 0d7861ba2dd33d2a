// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml writer: streams text, Ogre's dialect plus the extension attributes of
// SKELETON.md, so that OgreXMLConverter reads it and our reader gets the Skeleton back exactly.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>

#include "formats/ogre_xml/ogre_xml.h"
#include "formats/ogre_xml/skeleton_dialect.h"
#include "formats/ogre_xml/text.h"

namespace meshpress::formats::ogre_xml {
namespace {

class SkeletonXmlWriter {
 public:
  SkeletonXmlWriter(const model::Skeleton& s, Diagnostics& diag) : s_(s), diag_(diag) {}
  Result<std::vector<std::uint8_t>> Run();

 private:
  // --- text ---
  // The text goes into out_[0, used_): out_'s capacity is reserved ahead from an estimate
  // (untouched capacity costs no memory) and its size grows 64 KB at a time, so each piece
  // is one memcpy and only the pages written are ever touched.
  std::uint8_t* Room(std::size_t n) {
    if (used_ + n > out_.size()) out_.resize(used_ + std::max<std::size_t>(n, 64 * 1024));
    std::uint8_t* at = out_.data() + used_;
    used_ += n;
    return at;
  }
  void Put(std::string_view s) {
    if (!s.empty()) std::memcpy(Room(s.size()), s.data(), s.size());
  }
  void Put(char c) { *Room(1) = static_cast<std::uint8_t>(c); }
  void Tabs() { std::memset(Room(depth_), '\t', depth_); }
  void Open(const char* name) {
    Put('\n');
    Tabs();
    Put('<');
    Put(name);
  }
  void EndEmpty() { Put(" />"); }
  void EndOpen() {
    Put('>');
    ++depth_;
  }
  void Close(const char* name) {
    --depth_;
    Put('\n');
    Tabs();
    Put("</");
    Put(name);
    Put('>');
  }
  void AttrStart(const char* name) {
    Put(' ');
    Put(name);
    Put("=\"");
  }
  void Attr(const char* name, std::string_view escaped) {
    AttrStart(name);
    Put(escaped);
    Put('"');
  }
  void AttrText(const char* name, std::string_view text) {
    AttrStart(name);
    Escaped(text);
    Put('"');
  }
  void AttrU(const char* name, std::uint64_t v) {
    char buf[24];
    AttrStart(name);
    Put(std::string_view(buf, FormatUInt(buf, v)));
    Put('"');
  }
  void AttrF(const char* name, float v) {
    char buf[40];
    AttrStart(name);
    Put(std::string_view(buf, FormatFloat(buf, v)));
    Put('"');
  }
  // A name as printed for Ogre; RawTwin, after the standard attributes, its raw bytes when
  // the two differ.
  void AttrName(const char* name, const std::string& raw) { AttrText(name, PrintedName(raw)); }
  void RawTwin(const char* raw_attr, const std::string& raw) {
    if (PrintedName(raw) != raw)
      Attr(raw_attr, ToHex(reinterpret_cast<const std::uint8_t*>(raw.data()), raw.size()));
  }
  void AttrLength(const std::optional<std::uint32_t>& declared) {
    if (declared) AttrU("mp:len", *declared);
  }
  void Escaped(std::string_view v);
  void Vector(const char* element, const model::Vec3& v) {
    Open(element);
    AttrF("x", v[0]);
    AttrF("y", v[1]);
    AttrF("z", v[2]);
    EndEmpty();
  }
  void Rotation(const char* element, const model::Quat& q);

  // --- parts ---
  void Bones();
  void Hierarchy();
  void Animations();
  void Keyframe(const model::BoneKeyframe& k);
  void Links();
  void OpaqueChunks();
  const std::string& BoneText(std::uint16_t handle) const {
    return printed_[static_cast<std::size_t>(s_.BoneIndex(handle))];
  }
  void WarnOfCollisions(const char* part, const char* what, std::vector<std::string> names);

  const model::Skeleton& s_;
  Diagnostics& diag_;
  std::vector<std::uint8_t> out_;
  std::size_t used_ = 0;
  std::size_t depth_ = 0;
  std::vector<std::string> printed_;  // bone names as printed, by bone index
};

void SkeletonXmlWriter::Escaped(std::string_view v) {
  for (char c : v) {
    switch (c) {
      case '&':
        Put("&amp;");
        break;
      case '<':
        Put("&lt;");
        break;
      case '>':
        Put("&gt;");
        break;
      case '"':
        Put("&quot;");
        break;
      // Attribute-value normalisation would turn these into spaces.
      case '\t':
        Put("&#9;");
        break;
      case '\n':
        Put("&#10;");
        break;
      case '\r':
        Put("&#13;");
        break;
      default:
        Put(c);
    }
  }
}

void SkeletonXmlWriter::Rotation(const char* element, const model::Quat& q) {
  const AngleAxis aa = OurAngleAxis(q);
  Open(element);
  AttrF("angle", aa.angle);
  AttrStart("mp:q");
  for (std::size_t i = 0; i < 4; ++i) {
    char buf[40];
    if (i) Put(' ');
    Put(std::string_view(buf, FormatFloat(buf, q[i])));
  }
  Put('"');
  EndOpen();
  Open("axis");
  AttrF("x", aa.axis[0]);
  AttrF("y", aa.axis[1]);
  AttrF("z", aa.axis[2]);
  EndEmpty();
  Close(element);
}

void SkeletonXmlWriter::WarnOfCollisions(const char* part, const char* what,
                                         std::vector<std::string> names) {
  std::unordered_map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!seen.emplace(names[i], i).second) {
      diag_.Warn(part, std::string("two ") + what + " names print as '" + names[i] +
                           "' (bytes that are not XML text are written as \\xHH): "
                           "OgreXMLConverter cannot read this document");
      return;
    }
}

void SkeletonXmlWriter::Bones() {
  if (s_.bones.empty()) {
    Open("bones");
    EndEmpty();
    return;
  }
  Open("bones");
  EndOpen();
  for (const model::Bone& b : s_.bones) {
    Open("bone");
    AttrU("id", b.handle);
    AttrName("name", b.name);
    RawTwin("mp:rawname", b.name);
    AttrLength(b.declared_length);
    EndOpen();
    Vector("position", b.position);
    Rotation("rotation", b.orientation);
    if (b.scale) Vector("scale", *b.scale);
    Close("bone");
  }
  Close("bones");
}

void SkeletonXmlWriter::Hierarchy() {
  // Always written, even empty: without it Ogre 1.12 reads the bone names and nothing else.
  Open("bonehierarchy");
  if (s_.parents.empty()) {
    EndEmpty();
    return;
  }
  EndOpen();
  for (const model::BoneParent& p : s_.parents) {
    Open("boneparent");
    AttrText("bone", BoneText(p.child));
    AttrText("parent", BoneText(p.parent));
    AttrLength(p.declared_length);
    EndEmpty();
  }
  Close("bonehierarchy");
}

void SkeletonXmlWriter::Keyframe(const model::BoneKeyframe& k) {
  Open("keyframe");
  AttrF("time", k.time);
  AttrLength(k.declared_length);
  EndOpen();
  Vector("translate", k.translation);
  Rotation("rotate", k.rotation);
  if (k.scale) Vector("scale", *k.scale);
  Close("keyframe");
}

void SkeletonXmlWriter::Animations() {
  Open("animations");
  if (s_.animations.empty()) {
    EndEmpty();
    return;
  }
  EndOpen();
  for (const model::SkeletonAnimation& a : s_.animations) {
    Open("animation");
    AttrName("name", a.name);
    AttrF("length", a.length);
    RawTwin("mp:rawname", a.name);
    AttrLength(a.declared_length);
    EndOpen();
    if (a.base_info) {
      Open("baseinfo");
      AttrName("baseanimationname", a.base_info->animation);
      AttrF("basekeyframetime", a.base_info->time);
      RawTwin("mp:rawbase", a.base_info->animation);
      AttrLength(a.base_info->declared_length);
      EndEmpty();
    }
    Open("tracks");
    if (a.tracks.empty()) {
      EndEmpty();
    } else {
      EndOpen();
      for (const model::BoneTrack& t : a.tracks) {
        Open("track");
        AttrText("bone", BoneText(t.bone));
        AttrLength(t.declared_length);
        EndOpen();
        Open("keyframes");
        if (t.keyframes.empty()) {
          EndEmpty();
        } else {
          EndOpen();
          for (const model::BoneKeyframe& k : t.keyframes) Keyframe(k);
          Close("keyframes");
        }
        Close("track");
      }
      Close("tracks");
    }
    Close("animation");
  }
  Close("animations");
}

void SkeletonXmlWriter::Links() {
  if (s_.links.empty()) return;
  Open("animationlinks");
  EndOpen();
  for (const model::AnimationLink& l : s_.links) {
    Open("animationlink");
    AttrName("skeletonName", l.skeleton);
    AttrF("scale", l.scale);
    RawTwin("mp:rawskel", l.skeleton);
    AttrLength(l.declared_length);
    EndEmpty();
  }
  Close("animationlinks");
}

void SkeletonXmlWriter::OpaqueChunks() {
  const std::vector<std::uint16_t> order =
      s_.chunk_order.empty() ? model::CanonicalSkeletonOrder(s_) : s_.chunk_order;
  std::size_t next = 0;
  for (const model::SkeletonOpaqueChunk& c : s_.opaque_chunks) {
    while (next < order.size() && order[next] != model::kSkeletonOpaqueMarker) ++next;
    Open("mp:chunk");
    AttrU("index", next++);
    char id[8];
    std::snprintf(id, sizeof id, "0x%04x", c.id);
    Attr("id", id);
    Attr("hex", ToHex(c.bytes.data(), c.bytes.size()));
    EndEmpty();
  }
}

Result<std::vector<std::uint8_t>> SkeletonXmlWriter::Run() {
  // Ogre's dialect names bones in references, so a skeleton our readers refuse (duplicate
  // names, a track for a missing bone, NaN...) has no document.
  for (const model::SkeletonFinding& f : model::CheckSkeleton(s_))
    if (f.severity == model::Severity::kError)
      return Status(ErrorCode::kProcessing, "cannot write this skeleton as XML: " + f.message);
  printed_.reserve(s_.bones.size());
  for (const model::Bone& b : s_.bones) printed_.push_back(PrintedName(b.name));
  WarnOfCollisions("bones", "bone", printed_);
  {
    std::vector<std::string> names;
    for (const model::SkeletonAnimation& a : s_.animations) names.push_back(PrintedName(a.name));
    WarnOfCollisions("animations", "animation", std::move(names));
  }

  std::size_t keyframes = 0;
  for (const model::SkeletonAnimation& a : s_.animations)
    for (const model::BoneTrack& t : a.tracks) keyframes += t.keyframes.size();
  // More than the corpus takes (Sinbad 260, jaiqua 281 bytes per keyframe).
  out_.reserve(8192 + 500 * s_.bones.size() + 400 * keyframes);

  Put("<?xml version=\"1.0\"?>\n<skeleton");
  Attr("blendmode", BlendModeWord(s_.blend_mode));
  Attr("xmlns:mp", kNamespace);
  AttrText("mp:version", s_.source.version);
  Attr("mp:endian", s_.source.byte_order == ByteOrder::kBig ? "big" : "little");
  if (s_.blend_mode) AttrU("mp:blendmode", *s_.blend_mode);
  if (s_.blend_mode_declared_length) AttrU("mp:blendlen", *s_.blend_mode_declared_length);
  if (!s_.chunk_order.empty()) {
    AttrStart("mp:order");
    for (std::size_t i = 0; i < s_.chunk_order.size(); ++i) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%s%04x", i ? " " : "", s_.chunk_order[i]);
      Put(buf);
    }
    Put('"');
  }
  EndOpen();
  Bones();
  Hierarchy();
  Animations();
  Links();
  OpaqueChunks();
  Close("skeleton");
  Put('\n');
  out_.resize(used_);
  return std::move(out_);
}

}  // namespace

Result<std::vector<std::uint8_t>> WriteSkeleton(const model::Skeleton& skeleton,
                                                Diagnostics& diag) {
  return SkeletonXmlWriter(skeleton, diag).Run();
}

}  // namespace meshpress::formats::ogre_xml
