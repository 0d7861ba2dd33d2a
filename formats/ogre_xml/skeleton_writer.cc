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
  SkeletonXmlWriter(const model::Skeleton& s, Diagnostics& diag, ByteOutput& out)
      : s_(s), diag_(diag), out_(out) {}
  Status Run();

 private:
  // --- text --- (each piece one memcpy into the output buffer)
  void Put(std::string_view s) { out_.Put(s); }
  void Put(char c) { out_.Put(c); }
  void Tabs() { out_.Fill(depth_, '\t'); }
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
  OutputBuffer out_;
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

Status SkeletonXmlWriter::Run() {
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
  return out_.Finish();
}

}  // namespace

Status WriteSkeleton(const model::Skeleton& skeleton, Diagnostics& diag, ByteOutput& out) {
  return SkeletonXmlWriter(skeleton, diag, out).Run();
}

Result<std::vector<std::uint8_t>> WriteSkeleton(const model::Skeleton& skeleton,
                                                Diagnostics& diag) {
  VectorOutput out;
  RETURN_IF_ERROR(WriteSkeleton(skeleton, diag, out));
  return std::move(out.bytes);
}

}  // namespace meshpress::formats::ogre_xml
