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
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "formats/ogre_xml/ogre_xml.h"
#include "formats/ogre_xml/skeleton_dialect.h"
#include "formats/ogre_xml/skeleton_scan.h"
#include "formats/ogre_xml/text.h"

namespace meshpress::formats::ogre_xml {
namespace {

// An attribute's value; nullopt when the element has no such attribute.
using Attr = std::optional<std::string_view>;

// The reader works on either tree through one of these two adapters (the subset of an
// element it uses). Names of attributes and elements are NUL-terminated (literals or
// std::string), as tinyxml2 needs them.
class TinyNode {
 public:
  TinyNode(const tinyxml2::XMLElement* e = nullptr) : e_(e) {}  // NOLINT: implicit on purpose
  explicit operator bool() const { return e_ != nullptr; }
  std::string_view Name() const { return e_->Name(); }
  int Line() const { return e_->GetLineNum(); }
  Attr Attribute(const char* name) const {
    const char* v = e_->Attribute(name);
    return v ? Attr(v) : std::nullopt;
  }
  TinyNode FirstChild(const char* name = nullptr) const { return e_->FirstChildElement(name); }
  TinyNode Next(const char* name = nullptr) const { return e_->NextSiblingElement(name); }
  template <typename F>
  void ForEachAttribute(F f) const {
    for (const tinyxml2::XMLAttribute* a = e_->FirstAttribute(); a; a = a->Next())
      f(std::string_view(a->Name()), std::string_view(a->Value()));
  }

 private:
  const tinyxml2::XMLElement* e_;
};

class ScanNode {
 public:
  ScanNode() = default;
  ScanNode(const XmlScan* t, std::uint32_t i) : t_(t), i_(i) {}
  explicit operator bool() const { return i_ != XmlScan::kNone; }
  std::string_view Name() const { return t_->Name(i_); }
  int Line() const { return t_->Line(i_); }
  Attr Attribute(const char* name) const {
    const std::uint32_t a = t_->FindAttr(i_, name);
    return a == XmlScan::kNone ? std::nullopt : Attr(t_->AttrValue(a));
  }
  ScanNode FirstChild(const char* name = nullptr) const { return Named(t_->FirstChild(i_), name); }
  ScanNode Next(const char* name = nullptr) const { return Named(t_->Next(i_), name); }
  template <typename F>
  void ForEachAttribute(F f) const {
    for (std::uint32_t a = t_->AttrBegin(i_), end = t_->AttrEnd(i_); a < end; ++a)
      f(t_->AttrName(a), t_->AttrValue(a));
  }

 private:
  ScanNode Named(std::uint32_t e, const char* name) const {
    if (name != nullptr)
      while (e != XmlScan::kNone && t_->Name(e) != name) e = t_->Next(e);
    return {t_, e};
  }
  const XmlScan* t_ = nullptr;
  std::uint32_t i_ = XmlScan::kNone;
};

// Float comparison (Ogre's Vector3 !=), not bits.
bool IsUnitScale(const model::Vec3& v) {
  return v[0].value == 1.0f && v[1].value == 1.0f && v[2].value == 1.0f;
}

bool OnlyBlanks(std::string_view s) {
  for (char c : s)
    if (c != ' ' && (c < '\t' || c > '\r')) return false;
  return true;
}

// The reader, on either tree (TinyNode or ScanNode).
template <typename Node>
class SkeletonXmlReader {
 public:
  explicit SkeletonXmlReader(Diagnostics& diag) : diag_(diag) {}
  // Reads the document of root element `root` (null: it has none).
  Result<model::Skeleton> Run(Node root);

 private:
  // --- errors and notes ---
  static int Line(Node e) { return e.Line(); }
  static Status Error(Node e, const std::string& message) {
    return InvalidInput("<" + std::string(e.Name()) + ">: " + message,
                        "line " + std::to_string(Line(e)));
  }
  // Notes and warnings of one kind are told once, with a count, the first line and the first
  // `example` (the text that caused it).
  void Tell(bool loss, const std::string& part, const std::string& message, int line,
            const std::string& example = "");
  void FlushTallies();

  // --- attributes ---
  std::string Ns(const char* local) const { return prefix_ + local; }
  Attr NsAttr(Node e, const char* local) const {
    return ours_ ? e.Attribute(Ns(local).c_str()) : std::nullopt;
  }
  // The two on every chunk element and every rotation, spelled once.
  Attr NsAttr(Node e, const std::string& full) const {
    return ours_ ? e.Attribute(full.c_str()) : std::nullopt;
  }
  // A float as Ogre reads it: a missing attribute is `missing`, text that is not a number 0.
  float Real(Node e, const char* element, const char* name, float missing = 0);
  Status Handle(Node e, std::uint16_t& handle);
  Status Length(Node e, std::optional<std::uint32_t>& declared) const;
  // The name in attribute `name` and, in our documents, the raw bytes of `raw_attr` when the
  // printed name is still what we write for them. `printed` is the attribute's text.
  Status Name(Node e, const char* name, const char* raw_attr, const char* part, std::string& raw,
              std::string* printed = nullptr);
  Status Rotation(Node rotation, bool bone, model::Quat& q);
  void Scale(Node e, model::Vec3& v);
  Status BoneByName(Node e, const char* attr, std::uint16_t& handle) const;

  // --- parts ---
  Status ReadRoot(Node root);
  Status ReadBones(Node bones);
  Status ReadHierarchy(Node hierarchy);
  Status ReadAnimations(Node animations);
  Status ReadKeyframe(Node k, model::BoneKeyframe& key);
  Status ReadLinks(Node links);
  Status ReadOpaqueChunks(Node root);
  Status CheckChunkOrder(Node root) const;
  int LineOf(const model::SkeletonPlace& place) const;

  Diagnostics& diag_;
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

template <typename Node>
void SkeletonXmlReader<Node>::Tell(bool loss, const std::string& part, const std::string& message,
                                   int line, const std::string& example) {
  auto [it, fresh] = tally_index_.emplace(part + '\n' + message, tallies_.size());
  if (fresh) tallies_.push_back({loss, part, message, example, line, 0});
  ++tallies_[it->second].count;
}

template <typename Node>
void SkeletonXmlReader<Node>::FlushTallies() {
  for (const Tally& t : tallies_) {
    std::string m = t.message + (t.example.empty() ? "" : " (" + t.example + ")") +
                    (t.count > 1 ? " (" + std::to_string(t.count) + " times, first at line " +
                                       std::to_string(t.first_line) + ")"
                                 : " (line " + std::to_string(t.first_line) + ")");
    t.loss ? diag_.Warn(t.part, std::move(m)) : diag_.Note(t.part, std::move(m));
  }
  tallies_.clear();
}

template <typename Node>
float SkeletonXmlReader<Node>::Real(Node e, const char* element, const char* name, float missing) {
  const Attr s = e.Attribute(name);
  if (!s) {
    char value[40];
    value[FormatFloat(value, missing)] = 0;
    Tell(false, "numbers",
         std::string("<") + element + "> without " + name + ": read as " + value + ", as Ogre does",
         Line(e));
    return missing;
  }
  float v = 0;
  const std::size_t used = ParseOgreFloat(*s, v);
  if (used == 0) {
    Tell(
        true, "numbers",
        std::string("<") + element + "> " + name + " that is not a number: read as 0, as Ogre does",
        Line(e), std::string(name) + "=\"" + std::string(*s) + "\"");
    return 0;
  }
  if (used < s->size() && !OnlyBlanks(s->substr(used)))
    Tell(true, "numbers",
         std::string("<") + element + "> " + name +
             ": the text after the number is ignored, as Ogre does",
         Line(e), std::string(name) + "=\"" + std::string(*s) + "\"");
  return v;
}

template <typename Node>
Status SkeletonXmlReader<Node>::Handle(Node e, std::uint16_t& handle) {
  handle = 0;
  const Attr id = e.Attribute("id");
  if (!id) {
    Tell(false, "bones", "<bone> without id: handle 0, as Ogre 1.12 reads it", Line(e));
    return Status::Ok();
  }
  const std::string s(*id);
  std::int64_t v = 0;
  const std::size_t used = ParseOgreInt(s, v);
  if (used == 0 || !OnlyBlanks(std::string_view(s).substr(used))) {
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

template <typename Node>
Status SkeletonXmlReader<Node>::Length(Node e, std::optional<std::uint32_t>& declared) const {
  const Attr s = NsAttr(e, ns_len_);
  if (!s) return Status::Ok();
  std::uint64_t v = 0;
  if (!ParseUInt(*s, 0xFFFFFFFFu, v))
    return Error(e, Ns("len") + "=\"" + std::string(*s) + "\" is not a chunk length");
  declared = static_cast<std::uint32_t>(v);
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::Name(Node e, const char* name, const char* raw_attr,
                                     const char* part, std::string& raw, std::string* printed) {
  const Attr text = e.Attribute(name);
  if (!text)
    Tell(false, part,
         "<" + std::string(e.Name()) + "> without " + name + ": an empty name, as Ogre reads it",
         Line(e));
  raw = text ? std::string(*text) : std::string();
  if (printed) *printed = raw;
  const Attr hex = NsAttr(e, raw_attr);
  if (!hex) return Status::Ok();
  std::string bytes;
  if (!FromHex(*hex, bytes)) return Error(e, Ns(raw_attr) + " is not hexadecimal");
  if (PrintedName(bytes) == raw) {
    raw = std::move(bytes);
  } else {
    Tell(true, part,
         "<" + std::string(e.Name()) + "> " + name + "=\"" + raw + "\" is not what " +
             Ns(raw_attr) + " prints as (edited?): the " + name + " attribute wins",
         Line(e));
  }
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::Rotation(Node r, bool bone, model::Quat& q) {
  const char* element = bone ? "rotation" : "rotate";
  const Node axis = r ? r.FirstChild("axis") : Node();
  if (r && !axis && !bone)
    return Error(r, "missing <axis> (OgreXMLConverter fails: \"Missing 'axis' element\")");
  if (const Attr exact = r ? NsAttr(r, ns_q_) : std::nullopt) {
    model::Quat mine;
    std::string_view rest = *exact;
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
    auto same = [](Node e, const char* attr, float v) {
      const Attr s = e ? e.Attribute(attr) : std::nullopt;
      if (!s) return false;
      float read = 0;
      const std::size_t used = ParseOgreFloat(*s, read);
      return used > 0 && OnlyBlanks(s->substr(used)) &&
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

template <typename Node>
void SkeletonXmlReader<Node>::Scale(Node e, model::Vec3& v) {
  if (e.Attribute("factor")) {
    const float f = Real(e, "scale", "factor");
    v = {f, f, f};
    if (e.Attribute("x") || e.Attribute("y") || e.Attribute("z"))
      Tell(true, "numbers", "<scale> with factor and x/y/z: the factor wins, as in Ogre", Line(e));
    return;
  }
  v[0] = e.Attribute("x") ? Real(e, "scale", "x") : 1.0f;
  for (int i : {1, 2}) {
    const char* axis = i == 1 ? "y" : "z";
    if (e.Attribute(axis)) {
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

template <typename Node>
Status SkeletonXmlReader<Node>::BoneByName(Node e, const char* attr, std::uint16_t& handle) const {
  const Attr name = e.Attribute(attr);
  const std::string key = name ? std::string(*name) : std::string();
  auto it = bone_by_name_.find(key);
  if (it == bone_by_name_.end())
    return Error(e, std::string(attr) + "=\"" + key + "\": no bone has this name" +
                        (name ? "" : " (the attribute is missing)"));
  if (it->second < 0)
    return Error(e, std::string(attr) + "=\"" + key + "\": two bones print as this name");
  handle = static_cast<std::uint16_t>(it->second);
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::ReadRoot(Node root) {
  std::optional<std::uint16_t> exact_blend;
  if (ours_) {
    if (const Attr v = NsAttr(root, "version")) s_.source.version = *v;
    if (const Attr endian = NsAttr(root, "endian")) {
      if (*endian == "big") {
        s_.source.byte_order = ByteOrder::kBig;
      } else if (*endian != "little") {
        return Error(root, Ns("endian") + " must be little or big");
      }
    }
    std::uint64_t v = 0;
    if (const Attr b = NsAttr(root, "blendmode")) {
      if (!ParseUInt(*b, 0xFFFF, v)) return Error(root, Ns("blendmode") + " is not a u16");
      exact_blend = static_cast<std::uint16_t>(v);
    }
    if (const Attr b = NsAttr(root, "blendlen")) {
      if (!ParseUInt(*b, 0xFFFFFFFFu, v)) return Error(root, Ns("blendlen") + " is not a length");
      s_.blend_mode_declared_length = static_cast<std::uint32_t>(v);
    }
    if (const Attr order = NsAttr(root, "order")) {
      std::string_view rest = *order;
      for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest)) {
        unsigned id = 0;
        auto r = std::from_chars(tok.data(), tok.data() + tok.size(), id, 16);
        if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || id > 0xFFFF)
          return Error(root, Ns("order") + " holds '" + std::string(tok) + "', not a chunk id");
        s_.chunk_order.push_back(static_cast<std::uint16_t>(id));
      }
    }
  }
  const Attr word = root.Attribute("blendmode");
  if (ours_ && word && *word == BlendModeWord(exact_blend)) {
    s_.blend_mode = exact_blend;
    return Status::Ok();
  }
  // OgreXMLConverter writes [Serializer_v1.80], which always has the blend-mode chunk.
  s_.blend_mode = word && *word == "cumulative" ? 1 : 0;
  if (ours_)
    Tell(true, "blend_mode",
         "blendmode=\"" + std::string(word ? *word : "") + "\" is not what " + Ns("blendmode") +
             " prints as (edited?): the blendmode attribute wins",
         Line(root));
  else if (word && *word != "average" && *word != "cumulative")
    Tell(false, "blend_mode",
         "blendmode=\"" + std::string(*word) +
             "\" is neither average nor cumulative: average, "
             "as Ogre reads it",
         Line(root));
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::ReadBones(Node bones) {
  for (Node e = bones.FirstChild(); e; e = e.Next()) {
    if (e.Name() != "bone")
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
    if (Node position = e.FirstChild("position")) {
      for (std::size_t i = 0; i < 3; ++i)
        b.position[i] = Real(position, "position", i == 0 ? "x" : i == 1 ? "y" : "z");
    } else {
      Tell(false, "bones", "<bone> without <position>: (0, 0, 0), as Ogre reads it", Line(e));
    }
    if (!e.FirstChild("rotation"))
      Tell(false, "bones", "<bone> without <rotation>: the identity, as Ogre reads it", Line(e));
    RETURN_IF_ERROR(Rotation(e.FirstChild("rotation"), true, b.orientation));
    if (Node scale = e.FirstChild("scale")) {
      model::Vec3 v;
      Scale(scale, v);
      // Ogre's binary writer stores a scale only when it is not exactly (1, 1, 1); ours
      // say presence with the element.
      if (ours_ || !IsUnitScale(v)) b.scale = v;
    }
  }
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::ReadHierarchy(Node hierarchy) {
  for (Node e = hierarchy.FirstChild(); e; e = e.Next()) {
    if (e.Name() != "boneparent")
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

template <typename Node>
Status SkeletonXmlReader<Node>::ReadKeyframe(Node k, model::BoneKeyframe& key) {
  key.time = Real(k, "keyframe", "time");
  RETURN_IF_ERROR(Length(k, key.declared_length));
  if (Node t = k.FirstChild("translate"))
    for (std::size_t i = 0; i < 3; ++i)
      key.translation[i] = Real(t, "translate", i == 0 ? "x" : i == 1 ? "y" : "z");
  if (Node r = k.FirstChild("rotate")) {
    RETURN_IF_ERROR(Rotation(r, false, key.rotation));
  } else {
    key.rotation = {0.0f, 0.0f, 0.0f, 1.0f};
  }
  if (Node scale = k.FirstChild("scale")) {
    model::Vec3 v;
    Scale(scale, v);
    if (ours_ || !IsUnitScale(v)) key.scale = v;
  }
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::ReadAnimations(Node animations) {
  for (Node a = animations.FirstChild("animation"); a; a = a.Next("animation")) {
    model::SkeletonAnimation& anim = s_.animations.emplace_back();
    animation_lines_.push_back(Line(a));
    std::vector<int>& track_lines = track_lines_.emplace_back();
    std::vector<std::vector<int>>& key_lines = key_lines_.emplace_back();
    RETURN_IF_ERROR(Name(a, "name", "rawname", "animations", anim.name));
    anim.length = Real(a, "animation", "length");
    RETURN_IF_ERROR(Length(a, anim.declared_length));
    if (Node b = a.FirstChild("baseinfo")) {
      model::SkeletonBaseInfo& base = anim.base_info.emplace();
      RETURN_IF_ERROR(Name(b, "baseanimationname", "rawbase", "animations", base.animation));
      base.time = Real(b, "baseinfo", "basekeyframetime");
      RETURN_IF_ERROR(Length(b, base.declared_length));
    }
    Node tracks = a.FirstChild("tracks");
    if (!tracks) continue;
    for (Node t = tracks.FirstChild("track"); t; t = t.Next("track")) {
      model::BoneTrack& track = anim.tracks.emplace_back();
      track_lines.push_back(Line(t));
      std::vector<int>& lines = key_lines.emplace_back();
      RETURN_IF_ERROR(BoneByName(t, "bone", track.bone));
      RETURN_IF_ERROR(Length(t, track.declared_length));
      Node keys = t.FirstChild("keyframes");
      if (!keys) continue;
      std::size_t count = 0;  // reserved: growing costs fresh memory, i.e. page faults
      for (Node k = keys.FirstChild("keyframe"); k; k = k.Next("keyframe")) ++count;
      track.keyframes.reserve(count);
      lines.reserve(count);
      for (Node k = keys.FirstChild("keyframe"); k; k = k.Next("keyframe")) {
        lines.push_back(Line(k));
        RETURN_IF_ERROR(ReadKeyframe(k, track.keyframes.emplace_back()));
      }
    }
  }
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::ReadLinks(Node links) {
  for (Node l = links.FirstChild("animationlink"); l; l = l.Next("animationlink")) {
    model::AnimationLink link;
    RETURN_IF_ERROR(Name(l, "skeletonName", "rawskel", "links", link.skeleton));
    link.scale = l.Attribute("scale") ? Real(l, "animationlink", "scale") : 1.0f;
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

template <typename Node>
Status SkeletonXmlReader<Node>::ReadOpaqueChunks(Node root) {
  const std::string name = Ns("chunk");
  for (Node c = root.FirstChild(name.c_str()); c; c = c.Next(name.c_str())) {
    model::SkeletonOpaqueChunk& chunk = s_.opaque_chunks.emplace_back();
    chunk_lines_.push_back(Line(c));
    std::uint64_t v = 0;
    const Attr id = c.Attribute("id");
    if (!id || !ParseUInt(*id, 0xFFFF, v)) return Error(c, "id must be a chunk id");
    chunk.id = static_cast<std::uint16_t>(v);
    std::string bytes;
    const Attr hex = c.Attribute("hex");
    if (!hex || !FromHex(*hex, bytes) || bytes.size() < 6)
      return Error(c, "hex must hold the chunk's bytes, its 6-byte header included");
    chunk.bytes.assign(bytes.begin(), bytes.end());
  }
  return Status::Ok();
}

template <typename Node>
Status SkeletonXmlReader<Node>::CheckChunkOrder(Node root) const {
  const std::vector<std::uint16_t>& order =
      s_.chunk_order.empty() ? model::CanonicalSkeletonOrder(s_) : s_.chunk_order;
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
  for (Node c = root.FirstChild(name.c_str()); c; c = c.Next(name.c_str()), ++k) {
    while (next < order.size() && order[next] != model::kSkeletonOpaqueMarker) ++next;
    std::uint64_t index = 0;
    const Attr s = c.Attribute("index");
    if (!s || !ParseUInt(*s, 0xFFFFFFFFu, index) || index != next)
      return Error(c, "index must be " + std::to_string(next) +
                          ", the chunk's position among the top-level chunks" +
                          (s_.chunk_order.empty() ? " (after all the others)" : " in mp:order"));
    ++next;
  }
  return Status::Ok();
}

template <typename Node>
int SkeletonXmlReader<Node>::LineOf(const model::SkeletonPlace& p) const {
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

template <typename Node>
Result<model::Skeleton> SkeletonXmlReader<Node>::Run(Node root) {
  if (!root || root.Name() != "skeleton")
    return InvalidInput(
        "the root element is <" + std::string(root ? root.Name() : "") + ">, not <skeleton>",
        "line " + std::to_string(root ? root.Line() : 1));
  root_line_ = Line(root);
  root.ForEachAttribute([&](std::string_view n, std::string_view value) {
    if (n.starts_with("xmlns:") && kNamespace == value) {
      ours_ = true;
      prefix_ = std::string(n.substr(6)) + ":";
      ns_len_ = Ns("len");
      ns_q_ = Ns("q");
    }
  });
  s_.source.format = "ogre-skeleton-xml";
  s_.source.version = model::kSkeletonVersion180;  // what OgreXMLConverter writes
  RETURN_IF_ERROR(ReadRoot(root));

  Node bones = root.FirstChild("bones");
  Node hierarchy = root.FirstChild("bonehierarchy");
  Node animations = root.FirstChild("animations");
  Node links = root.FirstChild("animationlinks");
  if (bones && !hierarchy)
    return Error(bones,
                 "there is no <bonehierarchy> (write an empty one for a skeleton without "
                 "parents): OgreXMLConverter 1.12 would read the bone names and silently "
                 "drop everything else");
  if (!bones && ((hierarchy && hierarchy.FirstChild()) ||
                 (animations && animations.FirstChild("animation")) ||
                 (links && links.FirstChild("animationlink"))))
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

// The tinyxml2 path: every document, and the canonical errors.
Result<model::Skeleton> ReadWithTinyXml(std::span<const std::uint8_t> bytes, Diagnostics& diag) {
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  if (doc.Parse(reinterpret_cast<const char*>(bytes.data()), bytes.size()) !=
      tinyxml2::XML_SUCCESS) {
    std::string what = doc.ErrorStr() ? doc.ErrorStr() : "malformed XML";
    return InvalidInput("malformed XML: " + what, "line " + std::to_string(doc.ErrorLineNum()));
  }
  return SkeletonXmlReader<TinyNode>(diag).Run(doc.RootElement());
}

// The fast path: a document in the scanner's subset (skeleton_scan.h) that reads without an
// error; nullopt for every other one (the caller reads it with tinyxml2, for its messages).
std::optional<model::Skeleton> ReadWithScan(std::span<const std::uint8_t> bytes,
                                            Diagnostics& diag) {
  XmlScan tree;
  if (!tree.Scan(bytes) || tree.size() == 0) return std::nullopt;
  Diagnostics mine;
  Result<model::Skeleton> s = SkeletonXmlReader<ScanNode>(mine).Run(ScanNode(&tree, 0));
  if (!s.ok()) return std::nullopt;
  for (const Warning& w : mine.warnings())
    w.loss ? diag.Warn(w.part, w.message) : diag.Note(w.part, w.message);
  return std::move(s).value();
}

}  // namespace

Result<model::Skeleton> ReadSkeleton(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                     const SkeletonXmlReadOptions& options) {
  if (options.used_fast_path) *options.used_fast_path = false;
  if (bytes.empty()) return InvalidInput("empty file: not an Ogre XML skeleton", "line 1");
  // XML allows no NUL character; tinyxml2 would stop reading at one as if the file ended.
  if (const void* nul = std::memchr(bytes.data(), 0, bytes.size())) {
    const auto* at = static_cast<const std::uint8_t*>(nul);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(bytes.data(), at, '\n'));
    return InvalidInput("a NUL byte, which XML does not allow (a UTF-16 or binary file?)",
                        "line " + std::to_string(line));
  }
  if (options.fast_path) {
    if (std::optional<model::Skeleton> s = ReadWithScan(bytes, diag)) {
      if (options.used_fast_path) *options.used_fast_path = true;
      return std::move(*s);
    }
  }
  return ReadWithTinyXml(bytes, diag);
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
