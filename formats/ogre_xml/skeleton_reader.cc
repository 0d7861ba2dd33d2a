// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml reader on tinyxml2. Our documents (with the meshpress namespace) read back
// to exactly the Skeleton they were written from; Ogre's and exporters' documents become the
// Skeleton OgreXMLConverter 1.12 builds from them (SKELETON.md, "Reading Ogre's dialect").
#include <tinyxml2.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>
#include <map>
#include <string>
#include <unordered_map>

#include "formats/ogre_xml/ogre_xml.h"
#include "formats/ogre_xml/skeleton_dialect.h"
#include "formats/ogre_xml/text.h"

namespace meshpress::formats::ogre_xml {
namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

// Float comparison (Ogre's Vector3 !=), not bits.
bool IsUnitScale(const model::Vec3& v) {
  return v[0].value == 1.0f && v[1].value == 1.0f && v[2].value == 1.0f;
}

bool OnlyBlanks(const char* s) {
  for (; *s; ++s)
    if (*s != ' ' && (*s < '\t' || *s > '\r')) return false;
  return true;
}

class SkeletonXmlReader {
 public:
  SkeletonXmlReader(std::span<const std::uint8_t> bytes, Diagnostics& diag)
      : bytes_(bytes), diag_(diag), doc_(true, tinyxml2::PRESERVE_WHITESPACE) {}
  Result<model::Skeleton> Run();

 private:
  // --- errors and notes ---
  static int Line(const XMLElement* e) { return e->GetLineNum(); }
  static Status Error(const XMLElement* e, const std::string& message) {
    return InvalidInput("<" + std::string(e->Name()) + ">: " + message,
                        "line " + std::to_string(Line(e)));
  }
  // Notes and warnings of one kind are told once, with a count, the first line and the first
  // `example` (the text that caused it).
  void Tell(bool loss, const std::string& part, const std::string& message, int line,
            const std::string& example = "");
  void FlushTallies();

  // --- attributes ---
  std::string Ns(const char* local) const { return prefix_ + local; }
  const char* NsAttr(const XMLElement* e, const char* local) const {
    return ours_ ? e->Attribute(Ns(local).c_str()) : nullptr;
  }
  // The two on every chunk element and every rotation, spelled once.
  const char* NsAttr(const XMLElement* e, const std::string& full) const {
    return ours_ ? e->Attribute(full.c_str()) : nullptr;
  }
  // A float as Ogre reads it: a missing attribute is `missing`, text that is not a number 0.
  float Real(const XMLElement* e, const char* element, const char* name, float missing = 0);
  Status Handle(const XMLElement* e, std::uint16_t& handle);
  Status Length(const XMLElement* e, std::optional<std::uint32_t>& declared) const;
  // The name in attribute `name` and, in our documents, the raw bytes of `raw_attr` when the
  // printed name is still what we write for them. `printed` is the attribute's text.
  Status Name(const XMLElement* e, const char* name, const char* raw_attr, const char* part,
              std::string& raw, std::string* printed = nullptr);
  Status Rotation(const XMLElement* rotation, bool bone, model::Quat& q);
  void Scale(const XMLElement* e, model::Vec3& v);
  Status BoneByName(const XMLElement* e, const char* attr, std::uint16_t& handle) const;

  // --- parts ---
  Status ReadRoot(const XMLElement* root);
  Status ReadBones(const XMLElement* bones);
  Status ReadHierarchy(const XMLElement* hierarchy);
  Status ReadAnimations(const XMLElement* animations);
  Status ReadKeyframe(const XMLElement* k, model::BoneKeyframe& key);
  Status ReadLinks(const XMLElement* links);
  Status ReadOpaqueChunks(const XMLElement* root);
  Status CheckChunkOrder(const XMLElement* root) const;
  int LineOf(const model::SkeletonPlace& place) const;

  std::span<const std::uint8_t> bytes_;
  Diagnostics& diag_;
  tinyxml2::XMLDocument doc_;
  bool ours_ = false;
  std::string prefix_;
  std::string ns_len_, ns_q_;  // "mp:len", "mp:q" (or another prefix)
  model::Skeleton s_;

  // Bone handles by the text of their name attribute; -1 when two bones print the same.
  std::unordered_map<std::string, int> bone_by_name_;
  // Lines of the elements, for errors found by CheckSkeleton.
  int root_line_ = 1;
  std::vector<int> bone_lines_, parent_lines_, animation_lines_, link_lines_;
  std::vector<std::vector<int>> track_lines_;
  std::vector<std::vector<std::vector<int>>> key_lines_;
  std::vector<int> chunk_lines_;

  struct Tally {
    bool loss = false;
    std::string part, message, example;
    int first_line = 0;
    std::size_t count = 0;
  };
  std::map<std::string, std::size_t> tally_index_;
  std::vector<Tally> tallies_;
};

void SkeletonXmlReader::Tell(bool loss, const std::string& part, const std::string& message,
                             int line, const std::string& example) {
  auto [it, fresh] = tally_index_.emplace(part + '\n' + message, tallies_.size());
  if (fresh) tallies_.push_back({loss, part, message, example, line, 0});
  ++tallies_[it->second].count;
}

void SkeletonXmlReader::FlushTallies() {
  for (const Tally& t : tallies_) {
    std::string m = t.message + (t.example.empty() ? "" : " (" + t.example + ")") +
                    (t.count > 1 ? " (" + std::to_string(t.count) + " times, first at line " +
                                       std::to_string(t.first_line) + ")"
                                 : " (line " + std::to_string(t.first_line) + ")");
    t.loss ? diag_.Warn(t.part, std::move(m)) : diag_.Note(t.part, std::move(m));
  }
  tallies_.clear();
}

float SkeletonXmlReader::Real(const XMLElement* e, const char* element, const char* name,
                              float missing) {
  const char* s = e->Attribute(name);
  const int line = Line(e);
  if (s == nullptr) {
    char value[40];
    value[FormatFloat(value, missing)] = 0;
    Tell(false, "numbers",
         std::string("<") + element + "> without " + name + ": read as " + value + ", as Ogre does",
         line);
    return missing;
  }
  float v = 0;
  const std::size_t used = ParseOgreFloat(s, v);
  if (used == 0) {
    Tell(
        true, "numbers",
        std::string("<") + element + "> " + name + " that is not a number: read as 0, as Ogre does",
        line, std::string(name) + "=\"" + s + "\"");
    return 0;
  }
  if (!OnlyBlanks(s + used))
    Tell(true, "numbers",
         std::string("<") + element + "> " + name +
             ": the text after the number is ignored, as Ogre does",
         line, std::string(name) + "=\"" + s + "\"");
  return v;
}

Status SkeletonXmlReader::Handle(const XMLElement* e, std::uint16_t& handle) {
  handle = 0;
  const char* s = e->Attribute("id");
  if (s == nullptr) {
    Tell(false, "bones", "<bone> without id: handle 0, as Ogre 1.12 reads it", Line(e));
    return Status::Ok();
  }
  std::int64_t v = 0;
  const std::size_t used = ParseOgreInt(s, v);
  if (used == 0 || !OnlyBlanks(s + used)) {
    if (!ours_ && used == 0) {
      Tell(true, "bones", "<bone> id that is not a number: handle 0, as Ogre reads it", Line(e),
           std::string("id=\"") + s + "\"");
      return Status::Ok();
    }
    if (ours_ || used == 0) return Error(e, std::string("id=\"") + s + "\" is not a bone handle");
    Tell(true, "bones", "<bone> id: the text after the number is ignored, as Ogre does", Line(e),
         std::string("id=\"") + s + "\"");
  }
  if (v < 0 || v > 0xFFFF)
    return Error(e, std::string("id=\"") + s + "\" is not a handle from 0 to 65535");
  handle = static_cast<std::uint16_t>(v);
  return Status::Ok();
}

Status SkeletonXmlReader::Length(const XMLElement* e,
                                 std::optional<std::uint32_t>& declared) const {
  const char* s = NsAttr(e, ns_len_);
  if (s == nullptr) return Status::Ok();
  std::uint64_t v = 0;
  if (!ParseUInt(s, 0xFFFFFFFFu, v))
    return Error(e, Ns("len") + "=\"" + s + "\" is not a chunk length");
  declared = static_cast<std::uint32_t>(v);
  return Status::Ok();
}

Status SkeletonXmlReader::Name(const XMLElement* e, const char* name, const char* raw_attr,
                               const char* part, std::string& raw, std::string* printed) {
  const char* text = e->Attribute(name);
  if (text == nullptr)
    Tell(false, part,
         std::string("<") + e->Name() + "> without " + name + ": an empty name, as Ogre reads it",
         Line(e));
  raw = text ? text : "";
  if (printed) *printed = raw;
  const char* hex = NsAttr(e, raw_attr);
  if (hex == nullptr) return Status::Ok();
  std::string bytes;
  if (!FromHex(hex, bytes)) return Error(e, Ns(raw_attr) + " is not hexadecimal");
  if (PrintedName(bytes) == raw) {
    raw = std::move(bytes);
  } else {
    Tell(true, part,
         std::string("<") + e->Name() + "> " + name + "=\"" + raw + "\" is not what " +
             Ns(raw_attr) + " prints as (edited?): the " + name + " attribute wins",
         Line(e));
  }
  return Status::Ok();
}

Status SkeletonXmlReader::Rotation(const XMLElement* r, bool bone, model::Quat& q) {
  const char* element = bone ? "rotation" : "rotate";
  const XMLElement* axis = r ? r->FirstChildElement("axis") : nullptr;
  if (r && !axis && !bone)
    return Error(r, "missing <axis> (OgreXMLConverter fails: \"Missing 'axis' element\")");
  if (const char* exact = r ? NsAttr(r, ns_q_) : nullptr) {
    model::Quat mine;
    std::string_view rest = exact;
    for (Float32& f : mine) {
      float v = 0;
      if (!ParseFloat(NextToken(rest), v)) return Error(r, Ns("q") + " needs four numbers x y z w");
      f = v;
    }
    if (!NextToken(rest).empty()) return Error(r, Ns("q") + " needs four numbers x y z w");
    // mp:q stands only while the standard attributes still read (as Ogre reads them) as what
    // we wrote for it. Our text of a float reads back as that float, so comparing values is
    // comparing with our text, but for respellings of the same number.
    const AngleAxis aa = OurAngleAxis(mine);
    auto same = [](const XMLElement* e, const char* attr, float v) {
      const char* s = e ? e->Attribute(attr) : nullptr;
      if (s == nullptr) return false;
      float read = 0;
      const std::size_t used = ParseOgreFloat(s, read);
      return used > 0 && OnlyBlanks(s + used) &&
             std::bit_cast<std::uint32_t>(read) == std::bit_cast<std::uint32_t>(v);
    };
    if (same(r, "angle", aa.angle) && same(axis, "x", aa.axis[0]) && same(axis, "y", aa.axis[1]) &&
        same(axis, "z", aa.axis[2])) {
      q = mine;
      return Status::Ok();
    }
    Tell(true, bone ? "bones" : "keyframes",
         std::string("<") + element + "> angle/axis differ from what " + Ns("q") +
             " prints as (edited?): the angle and axis win, " + Ns("q") + " is ignored",
         Line(r));
  }
  const float angle = r ? Real(r, element, "angle") : 0;
  const float x = axis ? Real(axis, "axis", "x") : 0;
  const float y = axis ? Real(axis, "axis", "y") : 0;
  const float z = axis ? Real(axis, "axis", "z") : 0;
  if (r && !axis) Tell(false, "bones", "<rotation> without <axis>: the axis is (0, 0, 0)", Line(r));
  q = OgreFromAngleAxis(angle, x, y, z);
  if (bone) q = OgreNormalised(q);  // Ogre's setOrientation
  return Status::Ok();
}

void SkeletonXmlReader::Scale(const XMLElement* e, model::Vec3& v) {
  if (e->Attribute("factor")) {
    const float f = Real(e, "scale", "factor");
    v = {f, f, f};
    if (e->Attribute("x") || e->Attribute("y") || e->Attribute("z"))
      Tell(true, "numbers", "<scale> with factor and x/y/z: the factor wins, as in Ogre", Line(e));
    return;
  }
  v[0] = e->Attribute("x") ? Real(e, "scale", "x") : 1.0f;
  for (int i : {1, 2}) {
    const char* axis = i == 1 ? "y" : "z";
    if (e->Attribute(axis)) {
      v[static_cast<std::size_t>(i)] = Real(e, "scale", axis);
    } else {
      // Ogre tests x for presence but reads y and z unconditionally: an absent one is 0.
      v[static_cast<std::size_t>(i)] = 0.0f;
      Tell(true, "numbers",
           std::string("<scale> without ") + axis +
               ": read as 0, as Ogre does (write all three, or factor)",
           Line(e));
    }
  }
}

Status SkeletonXmlReader::BoneByName(const XMLElement* e, const char* attr,
                                     std::uint16_t& handle) const {
  const char* name = e->Attribute(attr);
  const std::string key = name ? name : "";
  auto it = bone_by_name_.find(key);
  if (it == bone_by_name_.end())
    return Error(e, std::string(attr) + "=\"" + key + "\": no bone has this name" +
                        (name ? "" : " (the attribute is missing)"));
  if (it->second < 0)
    return Error(e, std::string(attr) + "=\"" + key + "\": two bones print as this name");
  handle = static_cast<std::uint16_t>(it->second);
  return Status::Ok();
}

Status SkeletonXmlReader::ReadRoot(const XMLElement* root) {
  std::optional<std::uint16_t> exact_blend;
  if (ours_) {
    if (const char* v = NsAttr(root, "version")) s_.source.version = v;
    if (const char* endian = NsAttr(root, "endian")) {
      if (std::strcmp(endian, "big") == 0) {
        s_.source.byte_order = ByteOrder::kBig;
      } else if (std::strcmp(endian, "little") != 0) {
        return Error(root, Ns("endian") + " must be little or big");
      }
    }
    std::uint64_t v = 0;
    if (const char* b = NsAttr(root, "blendmode")) {
      if (!ParseUInt(b, 0xFFFF, v)) return Error(root, Ns("blendmode") + " is not a u16");
      exact_blend = static_cast<std::uint16_t>(v);
    }
    if (const char* b = NsAttr(root, "blendlen")) {
      if (!ParseUInt(b, 0xFFFFFFFFu, v)) return Error(root, Ns("blendlen") + " is not a length");
      s_.blend_mode_declared_length = static_cast<std::uint32_t>(v);
    }
    if (const char* order = NsAttr(root, "order")) {
      std::string_view rest = order;
      for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest)) {
        unsigned id = 0;
        auto r = std::from_chars(tok.data(), tok.data() + tok.size(), id, 16);
        if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || id > 0xFFFF)
          return Error(root, Ns("order") + " holds '" + std::string(tok) + "', not a chunk id");
        s_.chunk_order.push_back(static_cast<std::uint16_t>(id));
      }
    }
  }
  const char* word = root->Attribute("blendmode");
  if (ours_ && word && std::string_view(word) == BlendModeWord(exact_blend)) {
    s_.blend_mode = exact_blend;
    return Status::Ok();
  }
  // OgreXMLConverter writes [Serializer_v1.80], which always has the blend-mode chunk.
  s_.blend_mode = word && std::strcmp(word, "cumulative") == 0 ? 1 : 0;
  if (ours_)
    Tell(true, "blend_mode",
         std::string("blendmode=\"") + (word ? word : "") + "\" is not what " + Ns("blendmode") +
             " prints as (edited?): the blendmode attribute wins",
         Line(root));
  else if (word && std::strcmp(word, "average") != 0 && std::strcmp(word, "cumulative") != 0)
    Tell(false, "blend_mode",
         std::string("blendmode=\"") + word +
             "\" is neither average nor cumulative: average, "
             "as Ogre reads it",
         Line(root));
  return Status::Ok();
}

Status SkeletonXmlReader::ReadBones(const XMLElement* bones) {
  for (const XMLElement* e = bones->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::strcmp(e->Name(), "bone") != 0)
      return Error(e,
                   "only <bone> elements may be in <bones> (OgreXMLConverter makes a bone "
                   "of every child element and fails)");
    model::Bone& b = s_.bones.emplace_back();
    bone_lines_.push_back(Line(e));
    RETURN_IF_ERROR(Handle(e, b.handle));
    std::string printed;
    RETURN_IF_ERROR(Name(e, "name", "rawname", "bones", b.name, &printed));
    auto [it, fresh] = bone_by_name_.emplace(printed, b.handle);
    if (!fresh) {
      // Ogre: "A bone with the name ... already exists". Ours may print two raw names alike.
      if (!ours_) return Error(e, "two bones are named '" + printed + "'");
      it->second = -1;
    }
    RETURN_IF_ERROR(Length(e, b.declared_length));
    if (const XMLElement* position = e->FirstChildElement("position")) {
      for (std::size_t i = 0; i < 3; ++i)
        b.position[i] = Real(position, "position", i == 0 ? "x" : i == 1 ? "y" : "z");
    } else {
      Tell(false, "bones", "<bone> without <position>: (0, 0, 0), as Ogre reads it", Line(e));
    }
    if (!e->FirstChildElement("rotation"))
      Tell(false, "bones", "<bone> without <rotation>: the identity, as Ogre reads it", Line(e));
    RETURN_IF_ERROR(Rotation(e->FirstChildElement("rotation"), true, b.orientation));
    if (const XMLElement* scale = e->FirstChildElement("scale")) {
      model::Vec3 v;
      Scale(scale, v);
      // Ogre's binary writer stores a scale only when it is not exactly (1, 1, 1); ours
      // say presence with the element.
      if (ours_ || !IsUnitScale(v)) b.scale = v;
    }
  }
  return Status::Ok();
}

Status SkeletonXmlReader::ReadHierarchy(const XMLElement* hierarchy) {
  for (const XMLElement* e = hierarchy->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::strcmp(e->Name(), "boneparent") != 0)
      return Error(e,
                   "only <boneparent> elements may be in <bonehierarchy> (OgreXMLConverter "
                   "reads every child element as one and fails)");
    model::BoneParent& p = s_.parents.emplace_back();
    parent_lines_.push_back(Line(e));
    RETURN_IF_ERROR(BoneByName(e, "bone", p.child));
    RETURN_IF_ERROR(BoneByName(e, "parent", p.parent));
    RETURN_IF_ERROR(Length(e, p.declared_length));
  }
  return Status::Ok();
}

Status SkeletonXmlReader::ReadKeyframe(const XMLElement* k, model::BoneKeyframe& key) {
  key.time = Real(k, "keyframe", "time");
  RETURN_IF_ERROR(Length(k, key.declared_length));
  if (const XMLElement* t = k->FirstChildElement("translate"))
    for (std::size_t i = 0; i < 3; ++i)
      key.translation[i] = Real(t, "translate", i == 0 ? "x" : i == 1 ? "y" : "z");
  if (const XMLElement* r = k->FirstChildElement("rotate")) {
    RETURN_IF_ERROR(Rotation(r, false, key.rotation));
  } else {
    key.rotation = {0.0f, 0.0f, 0.0f, 1.0f};
  }
  if (const XMLElement* scale = k->FirstChildElement("scale")) {
    model::Vec3 v;
    Scale(scale, v);
    if (ours_ || !IsUnitScale(v)) key.scale = v;
  }
  return Status::Ok();
}

Status SkeletonXmlReader::ReadAnimations(const XMLElement* animations) {
  for (const XMLElement* a = animations->FirstChildElement("animation"); a;
       a = a->NextSiblingElement("animation")) {
    model::SkeletonAnimation& anim = s_.animations.emplace_back();
    animation_lines_.push_back(Line(a));
    std::vector<int>& track_lines = track_lines_.emplace_back();
    std::vector<std::vector<int>>& key_lines = key_lines_.emplace_back();
    RETURN_IF_ERROR(Name(a, "name", "rawname", "animations", anim.name));
    anim.length = Real(a, "animation", "length");
    RETURN_IF_ERROR(Length(a, anim.declared_length));
    if (const XMLElement* b = a->FirstChildElement("baseinfo")) {
      model::SkeletonBaseInfo& base = anim.base_info.emplace();
      RETURN_IF_ERROR(Name(b, "baseanimationname", "rawbase", "animations", base.animation));
      base.time = Real(b, "baseinfo", "basekeyframetime");
      RETURN_IF_ERROR(Length(b, base.declared_length));
    }
    const XMLElement* tracks = a->FirstChildElement("tracks");
    if (tracks == nullptr) continue;
    for (const XMLElement* t = tracks->FirstChildElement("track"); t;
         t = t->NextSiblingElement("track")) {
      model::BoneTrack& track = anim.tracks.emplace_back();
      track_lines.push_back(Line(t));
      std::vector<int>& lines = key_lines.emplace_back();
      RETURN_IF_ERROR(BoneByName(t, "bone", track.bone));
      RETURN_IF_ERROR(Length(t, track.declared_length));
      const XMLElement* keys = t->FirstChildElement("keyframes");
      if (keys == nullptr) continue;
      for (const XMLElement* k = keys->FirstChildElement("keyframe"); k;
           k = k->NextSiblingElement("keyframe")) {
        lines.push_back(Line(k));
        RETURN_IF_ERROR(ReadKeyframe(k, track.keyframes.emplace_back()));
      }
    }
  }
  return Status::Ok();
}

Status SkeletonXmlReader::ReadLinks(const XMLElement* links) {
  for (const XMLElement* l = links->FirstChildElement("animationlink"); l;
       l = l->NextSiblingElement("animationlink")) {
    model::AnimationLink link;
    RETURN_IF_ERROR(Name(l, "skeletonName", "rawskel", "links", link.skeleton));
    link.scale = l->Attribute("scale") ? Real(l, "animationlink", "scale") : 1.0f;
    RETURN_IF_ERROR(Length(l, link.declared_length));
    if (!ours_ && std::any_of(s_.links.begin(), s_.links.end(),
                              [&](const auto& other) { return other.skeleton == link.skeleton; })) {
      Tell(true, "links",
           "a second <animationlink> to '" + link.skeleton + "' is dropped, as Ogre does", Line(l));
      continue;
    }
    link_lines_.push_back(Line(l));
    s_.links.push_back(std::move(link));
  }
  return Status::Ok();
}

Status SkeletonXmlReader::ReadOpaqueChunks(const XMLElement* root) {
  const std::string name = Ns("chunk");
  for (const XMLElement* c = root->FirstChildElement(name.c_str()); c;
       c = c->NextSiblingElement(name.c_str())) {
    model::SkeletonOpaqueChunk& chunk = s_.opaque_chunks.emplace_back();
    chunk_lines_.push_back(Line(c));
    std::uint64_t v = 0;
    const char* id = c->Attribute("id");
    if (id == nullptr || !ParseUInt(id, 0xFFFF, v)) return Error(c, "id must be a chunk id");
    chunk.id = static_cast<std::uint16_t>(v);
    std::string bytes;
    const char* hex = c->Attribute("hex");
    if (hex == nullptr || !FromHex(hex, bytes) || bytes.size() < 6)
      return Error(c, "hex must hold the chunk's bytes, its 6-byte header included");
    chunk.bytes.assign(bytes.begin(), bytes.end());
  }
  return Status::Ok();
}

Status SkeletonXmlReader::CheckChunkOrder(const XMLElement* root) const {
  const std::vector<std::uint16_t>& order =
      s_.chunk_order.empty() ? model::CanonicalSkeletonOrder(s_, s_.source.version)
                             : s_.chunk_order;
  if (!s_.chunk_order.empty()) {
    auto count = [&](std::uint16_t id) {
      return static_cast<std::size_t>(std::count(order.begin(), order.end(), id));
    };
    for (std::uint16_t id : order)
      if (id != model::kSkeletonOpaqueMarker && id != model::kSkeletonBlendMode &&
          id != model::kSkeletonBone && id != model::kSkeletonBoneParent &&
          id != model::kSkeletonAnimation && id != model::kSkeletonAnimationLink)
        return Error(root, Ns("order") + " names chunk id " + std::to_string(id) +
                               ", which is not a top-level chunk");
    if (count(model::kSkeletonBone) != s_.bones.size() ||
        count(model::kSkeletonBoneParent) != s_.parents.size() ||
        count(model::kSkeletonAnimation) != s_.animations.size() ||
        count(model::kSkeletonAnimationLink) != s_.links.size() ||
        count(model::kSkeletonOpaqueMarker) != s_.opaque_chunks.size() ||
        count(model::kSkeletonBlendMode) > 1 ||
        (count(model::kSkeletonBlendMode) == 1) != s_.blend_mode.has_value())
      return Error(root, Ns("order") + " does not list the chunks of the document");
  }
  // Each mp:chunk says where it stands; that must be the position the order gives it.
  const std::string name = Ns("chunk");
  std::size_t next = 0, k = 0;
  for (const XMLElement* c = root->FirstChildElement(name.c_str()); c;
       c = c->NextSiblingElement(name.c_str()), ++k) {
    while (next < order.size() && order[next] != model::kSkeletonOpaqueMarker) ++next;
    std::uint64_t index = 0;
    const char* s = c->Attribute("index");
    if (s == nullptr || !ParseUInt(s, 0xFFFFFFFFu, index) || index != next)
      return Error(c, "index must be " + std::to_string(next) +
                          ", the chunk's position among the top-level chunks" +
                          (s_.chunk_order.empty() ? " (after all the others)" : " in mp:order"));
    ++next;
  }
  return Status::Ok();
}

int SkeletonXmlReader::LineOf(const model::SkeletonPlace& p) const {
  using Kind = model::SkeletonPlace::Kind;
  auto at = [](const std::vector<int>& lines, std::size_t i, int fallback) {
    return i < lines.size() ? lines[i] : fallback;
  };
  switch (p.kind) {
    case Kind::kBone:
      return at(bone_lines_, p.index, root_line_);
    case Kind::kParent:
      return at(parent_lines_, p.index, root_line_);
    case Kind::kAnimation:
      return at(animation_lines_, p.index, root_line_);
    case Kind::kTrack:
      return p.index < track_lines_.size() ? at(track_lines_[p.index], p.track, root_line_)
                                           : root_line_;
    case Kind::kKeyframe:
      if (p.index < key_lines_.size() && p.track < key_lines_[p.index].size())
        return at(key_lines_[p.index][p.track], p.keyframe, root_line_);
      return root_line_;
    case Kind::kLink:
      return at(link_lines_, p.index, root_line_);
    case Kind::kSkeleton:
      break;
  }
  return root_line_;
}

Result<model::Skeleton> SkeletonXmlReader::Run() {
  if (bytes_.empty()) return InvalidInput("empty file: not an Ogre XML skeleton", "line 1");
  // XML allows no NUL character; tinyxml2 would stop reading at one as if the file ended.
  if (const void* nul = std::memchr(bytes_.data(), 0, bytes_.size())) {
    const auto* at = static_cast<const std::uint8_t*>(nul);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(bytes_.data(), at, '\n'));
    return InvalidInput("a NUL byte, which XML does not allow (a UTF-16 or binary file?)",
                        "line " + std::to_string(line));
  }
  if (doc_.Parse(reinterpret_cast<const char*>(bytes_.data()), bytes_.size()) !=
      tinyxml2::XML_SUCCESS) {
    std::string what = doc_.ErrorStr() ? doc_.ErrorStr() : "malformed XML";
    return InvalidInput("malformed XML: " + what, "line " + std::to_string(doc_.ErrorLineNum()));
  }
  const XMLElement* root = doc_.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "skeleton") != 0)
    return InvalidInput(
        std::string("the root element is <") + (root ? root->Name() : "") + ">, not <skeleton>",
        "line " + std::to_string(root ? root->GetLineNum() : 1));
  root_line_ = Line(root);
  for (const XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    std::string_view n = a->Name();
    if (n.starts_with("xmlns:") && kNamespace == a->Value()) {
      ours_ = true;
      prefix_ = std::string(n.substr(6)) + ":";
      ns_len_ = Ns("len");
      ns_q_ = Ns("q");
    }
  }
  s_.source.format = "ogre-skeleton-xml";
  s_.source.version = model::kSkeletonVersion180;  // what OgreXMLConverter writes
  RETURN_IF_ERROR(ReadRoot(root));

  const XMLElement* bones = root->FirstChildElement("bones");
  const XMLElement* hierarchy = root->FirstChildElement("bonehierarchy");
  const XMLElement* animations = root->FirstChildElement("animations");
  const XMLElement* links = root->FirstChildElement("animationlinks");
  if (bones && !hierarchy)
    return Error(bones,
                 "there is no <bonehierarchy> (write an empty one for a skeleton without "
                 "parents): OgreXMLConverter 1.12 would read the bone names and silently "
                 "drop everything else");
  if (!bones && ((hierarchy && hierarchy->FirstChildElement()) ||
                 (animations && animations->FirstChildElement("animation")) ||
                 (links && links->FirstChildElement("animationlink"))))
    return Error(root, "there is no <bones>: OgreXMLConverter would read nothing of this document");
  if (bones) {
    RETURN_IF_ERROR(ReadBones(bones));
    RETURN_IF_ERROR(ReadHierarchy(hierarchy));
    if (animations) RETURN_IF_ERROR(ReadAnimations(animations));
    if (links) RETURN_IF_ERROR(ReadLinks(links));
  }
  if (ours_) {
    RETURN_IF_ERROR(ReadOpaqueChunks(root));
    RETURN_IF_ERROR(CheckChunkOrder(root));
  }
  FlushTallies();
  for (const model::SkeletonFinding& f : model::CheckSkeleton(s_)) {
    if (f.severity == model::Severity::kError)
      return InvalidInput(f.message, "line " + std::to_string(LineOf(f.place)));
    if (f.severity == model::Severity::kWarning) diag_.Note(f.part, f.message);
  }
  return std::move(s_);
}

}  // namespace

Result<model::Skeleton> ReadSkeleton(std::span<const std::uint8_t> bytes, Diagnostics& diag) {
  return SkeletonXmlReader(bytes, diag).Run();
}

int ProbeSkeleton(std::span<const std::uint8_t> head) {
  std::string_view s(reinterpret_cast<const char*>(head.data()), head.size());
  if (s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);
  // Skip the declaration, comments, processing instructions and blanks to the first element.
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
      continue;
    }
    if (c != '<') return 0;
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t end = s.find("-->", i + 4);
      if (end == std::string_view::npos) return 0;
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0 || s.compare(i, 2, "<!") == 0) {
      const std::size_t end = s.find('>', i + 2);
      if (end == std::string_view::npos) return 0;
      i = end + 1;
      continue;
    }
    const std::string_view rest = s.substr(i + 1);
    constexpr std::string_view kRoot = "skeleton";
    if (rest.size() > kRoot.size() && rest.starts_with(kRoot)) {
      const char next = rest[kRoot.size()];
      if (next == '>' || next == '/' || next == ' ' || next == '\t' || next == '\r' || next == '\n')
        return 100;
    }
    return 0;
  }
  return 0;
}

}  // namespace meshpress::formats::ogre_xml
