// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton reader: Ogre's walk (ogre-skeleton-format.md 1.5), with its errors made clear.
#include <algorithm>
#include <string>
#include <unordered_set>
#include <utility>

#include "formats/ogre_skeleton/internal.h"
#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/base/byte_io.h"

namespace meshpress::formats::ogre_skeleton {
namespace {

using model::Skeleton;

struct ChunkHeader {
  std::uint16_t id = 0;
  std::uint32_t length = 0;
  std::size_t start = 0;
};

// One step of a chunk path: "SKELETON_BONE 'Joint1'", "SKELETON_ANIMATION_TRACK #3". Bones,
// animations and links are named once their name is read (`label`), the others numbered.
struct Frame {
  std::uint16_t id = 0;
  std::size_t index = 0;
  const std::string* label = nullptr;
  std::size_t start = 0;
  std::uint32_t declared = 0;
};

std::string Quoted(const std::string& raw) { return "'" + model::OgreName(raw) + "'"; }

std::string Segment(std::uint16_t id, std::size_t index, const std::string* label) {
  std::string s(ChunkName(id));
  return s + (label != nullptr ? " " + Quoted(*label) : " #" + std::to_string(index));
}

// A string of the file for a message: at most 64 bytes, control bytes as \xNN.
std::string Printable(std::string_view raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size() && i < 64; ++i) {
    const auto c = static_cast<unsigned char>(raw[i]);
    if (c < 0x20 || c == 0x7f) {
      static const char* const kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (raw.size() > 64) out += "...";
  return out;
}

// Where each element was read, so that CheckSkeleton's findings get an offset and a path.
struct Places {
  std::vector<std::size_t> bones, parents, animations, links;
  std::vector<std::vector<std::size_t>> tracks;                  // [animation][track]
  std::vector<std::vector<std::vector<std::size_t>>> keyframes;  // [animation][track][key]
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, Diagnostics& diag, const ReadOptions& options)
      : in_(bytes), diag_(diag), strict_(!options.ignore_lengths) {}

  Result<Skeleton> Run();

 private:
  // --- locations and errors ---
  std::string Location(std::size_t offset) const {
    std::string loc = "offset " + HexOffset(offset);
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      loc += i == 0 ? " in " : " > ";
      loc += Segment(frames_[i].id, frames_[i].index, frames_[i].label);
    }
    return loc;
  }
  Status ErrorAt(std::size_t offset, std::string message) const {
    return InvalidInput(std::move(message), Location(offset));
  }
  Status Error(std::string message) const { return ErrorAt(in_.offset(), std::move(message)); }
  Status Truncated(const char* what, std::size_t need) const {
    return Error(std::string("truncated: ") + what + " needs " + std::to_string(need) + " bytes, " +
                 std::to_string(in_.remaining()) + " left");
  }
  // A length that only ReadOptions::ignore_lengths accepts.
  Status LengthError(std::size_t offset, std::string message) const {
    return ErrorAt(offset, std::move(message) +
                               " (corrupt file, or written by a tool that stores wrong lengths)")
        .About(Setting::kIgnoreLengths);
  }

  // --- primitives ---
  Status U16(std::uint16_t& v, const char* what) {
    return in_.ReadU16(v) ? Status::Ok() : Truncated(what, 2);
  }
  Status F32s(Float32* v, int n, const char* what) {
    for (int i = 0; i < n; ++i)
      if (!in_.ReadF32(v[i])) return Truncated(what, 4);
    return Status::Ok();
  }
  // Raw bytes up to the 0x0A: a trailing 0x0D is kept (model::OgreName drops it).
  Status String(std::string& s, const char* what) {
    if (!in_.ReadTerminated('\n', s))
      return Error(std::string("truncated: ") + what + " has no line feed (0x0A) before the end");
    return Status::Ok();
  }

  // --- chunk framing ---
  // False when fewer than a header's bytes are left; the cursor does not move.
  bool PeekHeader(ChunkHeader& h) {
    if (in_.remaining() < kChunkHeaderSize) return false;
    h.start = in_.offset();
    in_.ReadU16(h.id);
    in_.ReadU32(h.length);
    in_.Seek(h.start);
    return true;
  }
  Status Open(const ChunkHeader& h, std::size_t index) {
    frames_.push_back({h.id, index, nullptr, h.start, h.length});
    if (strict_) {
      const std::string name(ChunkName(h.id));
      if (h.length < kChunkHeaderSize)
        return LengthError(h.start, name + " stores length " + std::to_string(h.length) +
                                        ", less than its own 6-byte header");
      if (std::uint64_t{h.start} + h.length > in_.size())
        return ErrorAt(h.start, "truncated: " + name + " stores length " +
                                    std::to_string(h.length) + " but only " +
                                    std::to_string(in_.size() - h.start) +
                                    " bytes are left in the file");
    }
    in_.Skip(kChunkHeaderSize);
    return Status::Ok();
  }
  // Closes the innermost chunk. `uncounted`: bytes Ogre leaves out of the length by design
  // (the bone name); `base_info`: the size of an animation's base info, which Ogre 1.8/1.9
  // also left out. Gives the stored length when it is not Ogre's (the model's declared_length).
  Result<std::optional<std::uint32_t>> Close(std::size_t uncounted = 0, std::size_t base_info = 0);

  // --- chunks ---
  Status ReadBlendMode(const ChunkHeader& h);
  Status ReadBone(const ChunkHeader& h);
  Status ReadParent(const ChunkHeader& h);
  Status ReadAnimation(const ChunkHeader& h);
  Status ReadTrack(const ChunkHeader& h, model::SkeletonAnimation& anim, std::size_t a);
  Status ReadLink(const ChunkHeader& h);
  Status ReadOpaque(const ChunkHeader& h);

  // --- after the walk ---
  std::string PlaceLocation(const model::SkeletonPlace& p) const;
  Status ApplyChecks();
  void LateReferenceNotes();

  ByteCursor in_;
  Diagnostics& diag_;
  const bool strict_;
  std::vector<Frame> frames_;
  Skeleton skel_;
  const char* version_ = nullptr;  // the canonical header string
  Places places_;
  std::unordered_set<std::uint16_t> seen_handles_;                // bones read so far
  std::vector<std::size_t> late_parents_;                         // indexes of parent records
  std::vector<std::pair<std::size_t, std::size_t>> late_tracks_;  // animation, track
  std::size_t length_mismatches_ = 0, short_animations_ = 0;
  std::string mismatches_, first_short_animation_;
};

Result<std::optional<std::uint32_t>> Reader::Close(std::size_t uncounted, std::size_t base_info) {
  const Frame& f = frames_.back();
  const std::uint64_t ogre = in_.offset() - f.start - uncounted;
  std::optional<std::uint32_t> kept;
  if (f.declared != ogre) {
    const std::string what = std::string(ChunkName(f.id)) + " stores length " +
                             std::to_string(f.declared) + ", Ogre's for its content is " +
                             std::to_string(ogre);
    if (base_info != 0 && f.declared + std::uint64_t{base_info} == ogre) {
      // Ogre 1.8 and 1.9 did not count the base info in the animation (Appendix A).
      if (short_animations_++ == 0) first_short_animation_ = Location(f.start);
    } else if (strict_) {
      return LengthError(f.start, what);
    } else if (length_mismatches_++ < 4) {
      mismatches_ += (length_mismatches_ > 1 ? "; " : "") + Location(f.start) + ": " + what;
    }
    kept = f.declared;
  }
  frames_.pop_back();
  return kept;
}

Result<Skeleton> Reader::Run() {
  if (in_.size() == 0) return InvalidInput("empty file: not an Ogre skeleton", "offset 0x0");
  if (in_.size() < 2)
    return InvalidInput("file too short for an Ogre skeleton header", "offset 0x0");
  const std::uint8_t* b = in_.data().data();
  if (b[0] == 0x00 && b[1] == 0x10) {
    in_.set_order(ByteOrder::kLittle);
  } else if (b[0] == 0x10 && b[1] == 0x00) {
    in_.set_order(ByteOrder::kBig);
  } else {
    return InvalidInput(
        "not an Ogre skeleton: the header id is neither 0x1000 little- nor big-endian",
        "offset 0x0");
  }
  in_.Skip(2);
  std::string header;
  if (!in_.ReadTerminated('\n', header))
    return InvalidInput("not an Ogre skeleton: no version string (ended by 0x0A) after the header",
                        "offset 0x2");
  version_ = FindVersionByHeader(header);
  if (version_ == nullptr) {
    if (header.starts_with("[MeshSerializer_"))
      return InvalidInput("an Ogre mesh ('" + Printable(header) + "'), not a skeleton",
                          "offset 0x2");
    return InvalidInput("unknown skeleton version '" + Printable(header) +
                            "' (Ogre writes [Serializer_v1.10] and [Serializer_v1.80])",
                        "offset 0x2");
  }
  if (header != version_)
    diag_.Note("version",
               "offset 0x2: the version string ends in a carriage return, which Ogre "
               "drops; kept for rewriting");
  skel_.source.format = "ogre-skeleton";
  skel_.source.version = std::move(header);
  skel_.source.byte_order = in_.order();

  std::vector<std::uint16_t> order;
  while (!in_.at_end()) {
    ChunkHeader h;
    if (!PeekHeader(h))
      return Error("truncated: " + std::to_string(in_.remaining()) +
                   " bytes left, fewer than a chunk header");
    switch (h.id) {
      case model::kSkeletonBlendMode:
        RETURN_IF_ERROR(ReadBlendMode(h));
        break;
      case model::kSkeletonBone:
        RETURN_IF_ERROR(ReadBone(h));
        break;
      case model::kSkeletonBoneParent:
        RETURN_IF_ERROR(ReadParent(h));
        break;
      case model::kSkeletonAnimation:
        RETURN_IF_ERROR(ReadAnimation(h));
        break;
      case model::kSkeletonAnimationLink:
        RETURN_IF_ERROR(ReadLink(h));
        break;
      default:
        RETURN_IF_ERROR(ReadOpaque(h));
        order.push_back(model::kSkeletonOpaqueMarker);
        continue;
    }
    order.push_back(h.id);
  }

  RETURN_IF_ERROR(ApplyChecks());
  LateReferenceNotes();
  if (short_animations_ > 0)
    diag_.Note("chunk_lengths",
               std::to_string(short_animations_) +
                   " SKELETON_ANIMATION lengths leave out their SKELETON_ANIMATION_BASEINFO, as "
                   "Ogre 1.8 and 1.9 wrote them; kept for rewriting. First: " +
                   first_short_animation_);
  if (length_mismatches_ > 0)
    diag_.Note("chunk_lengths", std::to_string(length_mismatches_) +
                                    " stored chunk lengths differ from Ogre's; read by content as "
                                    "Ogre does and kept for rewriting: " +
                                    mismatches_ + (length_mismatches_ > 4 ? "; ..." : ""));
  if (order != model::CanonicalSkeletonOrder(skel_)) skel_.chunk_order = std::move(order);
  return std::move(skel_);
}

Status Reader::ReadBlendMode(const ChunkHeader& h) {
  if (skel_.blend_mode)
    return ErrorAt(h.start,
                   "a second SKELETON_BLENDMODE (Ogre uses the last one; a lossless reading "
                   "cannot keep both)");
  RETURN_IF_ERROR(Open(h, 0));
  std::uint16_t mode = 0;
  RETURN_IF_ERROR(U16(mode, "blend mode"));
  ASSIGN_OR_RETURN(skel_.blend_mode_declared_length, Close());
  skel_.blend_mode = mode;
  return Status::Ok();
}

Status Reader::ReadBone(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, skel_.bones.size()));
  if (strict_ && h.length != kBoneLength && h.length != kBoneScaledLength)
    return LengthError(h.start, "SKELETON_BONE stores length " + std::to_string(h.length) +
                                    ": Ogre writes 36 (no scale) or 48 (with scale), the name "
                                    "not counted");
  model::Bone bone;
  RETURN_IF_ERROR(String(bone.name, "bone name"));
  frames_.back().label = &bone.name;
  RETURN_IF_ERROR(U16(bone.handle, "bone handle"));
  RETURN_IF_ERROR(F32s(bone.position.data(), 3, "bone position"));
  RETURN_IF_ERROR(F32s(bone.orientation.data(), 4, "bone orientation"));
  if (h.length > kBoneLength)  // Ogre's rule, whatever the length
    RETURN_IF_ERROR(F32s(bone.scale.emplace().data(), 3, "bone scale"));
  ASSIGN_OR_RETURN(bone.declared_length, Close(bone.name.size() + 1));
  places_.bones.push_back(h.start);
  seen_handles_.insert(bone.handle);
  skel_.bones.push_back(std::move(bone));
  return Status::Ok();
}

Status Reader::ReadParent(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, skel_.parents.size()));
  model::BoneParent p;
  RETURN_IF_ERROR(U16(p.child, "child bone handle"));
  RETURN_IF_ERROR(U16(p.parent, "parent bone handle"));
  ASSIGN_OR_RETURN(p.declared_length, Close());
  if (!seen_handles_.contains(p.child) || !seen_handles_.contains(p.parent))
    late_parents_.push_back(skel_.parents.size());
  places_.parents.push_back(h.start);
  skel_.parents.push_back(p);
  return Status::Ok();
}

Status Reader::ReadAnimation(const ChunkHeader& h) {
  const std::size_t a = skel_.animations.size();
  RETURN_IF_ERROR(Open(h, a));
  model::SkeletonAnimation anim;
  RETURN_IF_ERROR(String(anim.name, "animation name"));
  frames_.back().label = &anim.name;
  RETURN_IF_ERROR(F32s(&anim.length, 1, "animation length"));
  places_.tracks.emplace_back();
  places_.keyframes.emplace_back();
  // Ogre's walk: one header; a base info only as the first child; then tracks while the id
  // is a track's; the first other id ends the animation and is read again at the top level.
  std::size_t base_info_size = 0;
  ChunkHeader c;
  if (PeekHeader(c) && c.id == model::kSkeletonAnimationBaseInfo) {
    RETURN_IF_ERROR(Open(c, 0));
    model::SkeletonBaseInfo& base = anim.base_info.emplace();
    RETURN_IF_ERROR(String(base.animation, "base animation name"));
    RETURN_IF_ERROR(F32s(&base.time, 1, "base keyframe time"));
    ASSIGN_OR_RETURN(base.declared_length, Close());
    base_info_size = in_.offset() - c.start;
  }
  while (PeekHeader(c) && c.id == model::kSkeletonAnimationTrack)
    RETURN_IF_ERROR(ReadTrack(c, anim, a));
  ASSIGN_OR_RETURN(anim.declared_length, Close(0, base_info_size));
  places_.animations.push_back(h.start);
  skel_.animations.push_back(std::move(anim));
  return Status::Ok();
}

Status Reader::ReadTrack(const ChunkHeader& h, model::SkeletonAnimation& anim, std::size_t a) {
  const std::size_t t = anim.tracks.size();
  RETURN_IF_ERROR(Open(h, t));
  model::BoneTrack& track = anim.tracks.emplace_back();
  std::vector<std::size_t>& key_places = places_.keyframes[a].emplace_back();
  places_.tracks[a].push_back(h.start);
  RETURN_IF_ERROR(U16(track.bone, "track bone handle"));
  if (!seen_handles_.contains(track.bone)) late_tracks_.emplace_back(a, t);
  // Room for the keyframes the length announces, bounded by the bytes left.
  const std::size_t room = std::min<std::size_t>(h.length, in_.remaining()) / kKeyframeLength;
  track.keyframes.reserve(room);
  key_places.reserve(room);
  ChunkHeader c;
  while (PeekHeader(c) && c.id == model::kSkeletonAnimationKeyframe) {
    RETURN_IF_ERROR(Open(c, track.keyframes.size()));
    if (strict_ && c.length != kKeyframeLength && c.length != kKeyframeScaledLength)
      return LengthError(c.start, "SKELETON_ANIMATION_TRACK_KEYFRAME stores length " +
                                      std::to_string(c.length) +
                                      ": Ogre writes 38 (no scale) or 50 (with scale)");
    model::BoneKeyframe& key = track.keyframes.emplace_back();
    RETURN_IF_ERROR(F32s(&key.time, 1, "keyframe time"));
    RETURN_IF_ERROR(F32s(key.rotation.data(), 4, "keyframe rotation"));
    RETURN_IF_ERROR(F32s(key.translation.data(), 3, "keyframe translation"));
    if (c.length > kKeyframeLength)  // Ogre's rule, whatever the length
      RETURN_IF_ERROR(F32s(key.scale.emplace().data(), 3, "keyframe scale"));
    ASSIGN_OR_RETURN(key.declared_length, Close());
    key_places.push_back(c.start);
  }
  ASSIGN_OR_RETURN(track.declared_length, Close());
  return Status::Ok();
}

Status Reader::ReadLink(const ChunkHeader& h) {
  RETURN_IF_ERROR(Open(h, skel_.links.size()));
  model::AnimationLink link;
  RETURN_IF_ERROR(String(link.skeleton, "linked skeleton name"));
  frames_.back().label = &link.skeleton;
  RETURN_IF_ERROR(F32s(&link.scale, 1, "link scale"));
  ASSIGN_OR_RETURN(link.declared_length, Close());
  places_.links.push_back(h.start);
  skel_.links.push_back(std::move(link));
  return Status::Ok();
}

// Ogre does not skip an id it does not know (it reads the next 6 bytes as a header): such a
// chunk is kept when its own length delimits it, i.e. it ends where a chunk Ogre knows at the
// top level starts, or at the end of the file.
Status Reader::ReadOpaque(const ChunkHeader& h) {
  const std::string what =
      ChunkName(h.id).empty()
          ? "unknown chunk id " + HexOffset(h.id)
          : std::string(ChunkName(h.id)) + " at the top level (Ogre does not know it there)";
  const std::string length = " stores length " + std::to_string(h.length);
  if (h.length < kChunkHeaderSize)
    return ErrorAt(h.start, what + length + ", less than a chunk header: corrupt file");
  const std::uint64_t end = std::uint64_t{h.start} + h.length;
  if (end > in_.size())
    return ErrorAt(h.start, what + length + " but only " + std::to_string(in_.size() - h.start) +
                                " bytes are left in the file: corrupt or truncated");
  if (end != in_.size() && (end + 2 > in_.size() || !IsTopLevelId(LoadUnsigned<std::uint16_t>(
                                                        in_.data().data() + end, in_.order()))))
    return ErrorAt(h.start, what + length +
                                ", which does not end where a known top-level chunk starts nor "
                                "at the end of the file: corrupt file");
  std::span<const std::uint8_t> bytes;
  in_.ReadBytes(h.length, bytes);
  skel_.opaque_chunks.push_back({h.id, {bytes.begin(), bytes.end()}});
  diag_.Note("chunks", Location(h.start) + ": " + what + " (" + std::to_string(h.length) +
                           " bytes) kept as it is; Ogre would read its bytes as further chunks");
  return Status::Ok();
}

std::string Reader::PlaceLocation(const model::SkeletonPlace& p) const {
  using Kind = model::SkeletonPlace::Kind;
  auto at = [](std::size_t offset) { return "offset " + HexOffset(offset) + " in "; };
  switch (p.kind) {
    case Kind::kSkeleton:
      break;
    case Kind::kBone:
      return at(places_.bones[p.index]) +
             Segment(model::kSkeletonBone, p.index, &skel_.bones[p.index].name);
    case Kind::kParent:
      return at(places_.parents[p.index]) + Segment(model::kSkeletonBoneParent, p.index, nullptr);
    case Kind::kLink:
      return at(places_.links[p.index]) +
             Segment(model::kSkeletonAnimationLink, p.index, &skel_.links[p.index].skeleton);
    case Kind::kAnimation:
    case Kind::kTrack:
    case Kind::kKeyframe: {
      const std::string anim =
          Segment(model::kSkeletonAnimation, p.index, &skel_.animations[p.index].name);
      if (p.kind == Kind::kAnimation) return at(places_.animations[p.index]) + anim;
      const std::string track =
          anim + " > " + Segment(model::kSkeletonAnimationTrack, p.track, nullptr);
      if (p.kind == Kind::kTrack) return at(places_.tracks[p.index][p.track]) + track;
      return at(places_.keyframes[p.index][p.track][p.keyframe]) + track + " > " +
             Segment(model::kSkeletonAnimationKeyframe, p.keyframe, nullptr);
    }
  }
  return "offset 0x0";
}

Status Reader::ApplyChecks() {
  std::vector<model::SkeletonFinding> findings = model::CheckSkeleton(skel_);
  for (const model::SkeletonFinding& f : findings)
    if (f.severity == model::Severity::kError)
      return InvalidInput(f.message, PlaceLocation(f.place));
  for (const model::SkeletonFinding& f : findings) {
    if (f.severity != model::Severity::kWarning) continue;
    if (f.place.kind == model::SkeletonPlace::Kind::kSkeleton)
      diag_.Note(f.part, f.message);
    else
      diag_.Note(f.part, PlaceLocation(f.place) + ": " + f.message);
  }
  return Status::Ok();
}

// Ogre needs a bone read before a parent record or track names it (1.12 aborts, master
// refuses); the model does not depend on the order, so such a file is kept as it is.
void Reader::LateReferenceNotes() {
  if (!late_parents_.empty())
    diag_.Note("hierarchy",
               std::to_string(late_parents_.size()) +
                   " parent records name a bone stored later in the file (Ogre would abort "
                   "there); kept in file order. First: " +
                   PlaceLocation({model::SkeletonPlace::Kind::kParent, late_parents_[0]}));
  if (!late_tracks_.empty())
    diag_.Note("animations",
               std::to_string(late_tracks_.size()) +
                   " tracks name a bone stored later in the file (Ogre would abort there); kept "
                   "in file order. First: " +
                   PlaceLocation({model::SkeletonPlace::Kind::kTrack, late_tracks_[0].first,
                                  late_tracks_[0].second}));
}

}  // namespace

Result<model::Skeleton> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                             const ReadOptions& options) {
  Reader reader(bytes, diag, options);
  return reader.Run();
}

int Probe(std::span<const std::uint8_t> head) {
  if (head.size() < 2) return 0;
  if (!((head[0] == 0x00 && head[1] == 0x10) || (head[0] == 0x10 && head[1] == 0x00))) return 0;
  std::string_view rest(reinterpret_cast<const char*>(head.data() + 2), head.size() - 2);
  const std::size_t nl = rest.find('\n');
  if (nl == std::string_view::npos) return rest.starts_with("[Serializer_v") ? 50 : 0;
  const std::string_view header = rest.substr(0, nl);
  if (FindVersionByHeader(header) != nullptr) return 100;
  return header.starts_with("[Serializer_v") ? 50 : 0;
}

}  // namespace meshpress::formats::ogre_skeleton
