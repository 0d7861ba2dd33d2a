// SPDX-License-Identifier: GPL-3.0-or-later
// The lossless Skeleton: everything an Ogre .skeleton (or .skeleton.xml) says, in file order,
// raw values, so that writing it back changes nothing. Nothing is sorted, renormalised or
// deduplicated on reading; the semantic views (Ogre's sorted keyframes, its normalised bone
// orientations) are computed where they are needed (skeleton_pose.h).
// See ../shared/docs/ogre-skeleton-format.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/base/byte_io.h"
#include "src/base/float32.h"

namespace meshpress::model {

using Vec3 = std::array<Float32, 3>;  // x y z
using Quat = std::array<Float32, 4>;  // x y z w: the order on disk (not Ogre's constructor's)

// Chunk ids (ogre-skeleton-format.md 3.1). The file header 0x1000 is not a chunk.
inline constexpr std::uint16_t kSkeletonHeader = 0x1000;
inline constexpr std::uint16_t kSkeletonBlendMode = 0x1010;
inline constexpr std::uint16_t kSkeletonBone = 0x2000;
inline constexpr std::uint16_t kSkeletonBoneParent = 0x3000;
inline constexpr std::uint16_t kSkeletonAnimation = 0x4000;
inline constexpr std::uint16_t kSkeletonAnimationBaseInfo = 0x4010;
inline constexpr std::uint16_t kSkeletonAnimationTrack = 0x4100;
inline constexpr std::uint16_t kSkeletonAnimationKeyframe = 0x4110;
inline constexpr std::uint16_t kSkeletonAnimationLink = 0x5000;

// The two header strings (2.1).
inline constexpr const char* kSkeletonVersion110 = "[Serializer_v1.10]";
inline constexpr const char* kSkeletonVersion180 = "[Serializer_v1.80]";

// Every chunk struct carries `declared_length`: the length field as the file stored it, only
// when it differs from what Ogre's writer puts there for the same content (Appendix A: the
// bone's excludes its name, SKELETON_ANIMATION of Ogre 1.8/1.9 omits its base info...). Empty
// means "as Ogre writes it"; a writer then computes it.

struct Bone {
  std::string name;  // raw bytes before the 0x0A (a trailing 0x0D kept; OgreName drops it)
  std::uint16_t handle = 0;
  Vec3 position;              // relative to the parent (binding pose)
  Quat orientation;           // as stored, not normalised
  std::optional<Vec3> scale;  // present iff stored (Ogre: chunk length > 36)
  std::optional<std::uint32_t> declared_length;
  bool operator==(const Bone&) const = default;
};

// One SKELETON_BONE_PARENT record.
struct BoneParent {
  std::uint16_t child = 0;
  std::uint16_t parent = 0;
  std::optional<std::uint32_t> declared_length;
  bool operator==(const BoneParent&) const = default;
};

struct BoneKeyframe {
  Float32 time;
  Quat rotation;  // relative to the binding pose, as stored
  Vec3 translation;
  std::optional<Vec3> scale;  // present iff stored (Ogre: chunk length > 38)
  std::optional<std::uint32_t> declared_length;
  bool operator==(const BoneKeyframe&) const = default;
};

struct BoneTrack {
  std::uint16_t bone = 0;               // handle
  std::vector<BoneKeyframe> keyframes;  // file order (may be unsorted, may repeat times)
  std::optional<std::uint32_t> declared_length;
  bool operator==(const BoneTrack&) const = default;
};

// SKELETON_ANIMATION_BASEINFO (v1.80): keyframes are relative to a reference pose.
struct SkeletonBaseInfo {
  std::string animation;  // raw bytes; empty = the animation itself
  Float32 time;
  std::optional<std::uint32_t> declared_length;
  bool operator==(const SkeletonBaseInfo&) const = default;
};

struct SkeletonAnimation {
  std::string name;  // raw bytes
  Float32 length;    // seconds: the loop period
  std::optional<SkeletonBaseInfo> base_info;
  std::vector<BoneTrack> tracks;  // file order
  std::optional<std::uint32_t> declared_length;
  bool operator==(const SkeletonAnimation&) const = default;
};

// SKELETON_ANIMATION_LINK: play another skeleton's animations, translations times `scale`.
struct AnimationLink {
  std::string skeleton;  // raw bytes of the resource name
  Float32 scale;
  std::optional<std::uint32_t> declared_length;
  bool operator==(const AnimationLink&) const = default;
};

// A top-level chunk with an id no Ogre version knows, kept byte for byte (header included,
// file byte order).
struct SkeletonOpaqueChunk {
  std::uint16_t id = 0;
  std::vector<std::uint8_t> bytes;
  bool operator==(const SkeletonOpaqueChunk&) const = default;
};

struct SkeletonSource {
  std::string format;                         // "ogre-skeleton", "ogre-skeleton-xml"
  std::string version = kSkeletonVersion180;  // exact header string
  ByteOrder byte_order = ByteOrder::kLittle;
  bool operator==(const SkeletonSource&) const = default;
};

struct Skeleton {
  SkeletonSource source;
  // SKELETON_BLENDMODE's raw u16 (0 average, 1 cumulative, other values kept), or absent.
  std::optional<std::uint16_t> blend_mode;
  std::optional<std::uint32_t> blend_mode_declared_length;
  std::vector<Bone> bones;          // file order (Ogre needs handle order; see CheckSkeleton)
  std::vector<BoneParent> parents;  // file order
  std::vector<SkeletonAnimation> animations;  // file order
  std::vector<AnimationLink> links;           // file order
  std::vector<SkeletonOpaqueChunk> opaque_chunks;
  // The top-level chunk ids in file order, with repeats (one 0x2000 per bone...), and
  // kSkeletonOpaqueMarker where each opaque chunk stood. Empty means Ogre's writing order
  // (CanonicalSkeletonOrder).
  std::vector<std::uint16_t> chunk_order;
  bool operator==(const Skeleton&) const = default;

  // Index into `bones` of the bone with this handle, or -1.
  int BoneIndex(std::uint16_t handle) const;
};

// In Skeleton::chunk_order, where an opaque chunk stood (no skeleton chunk has id 0).
inline constexpr std::uint16_t kSkeletonOpaqueMarker = 0;

// The most bones Ogre accepts in one skeleton (OGRE_MAX_NUM_BONES).
inline constexpr std::size_t kOgreMaxBones = 256;

// A name as Ogre sees it: the raw bytes less one trailing 0x0D.
std::string OgreName(const std::string& raw);

// The top-level chunk ids of what `skeleton` holds, in the order Ogre's writer puts them:
// blend mode (when the skeleton has one), bones, parent records, animations, links; opaque
// chunks last. (Ogre's v1.80 writer always writes a blend mode: the .skeleton writer adds one
// when it converts a v1.10 skeleton, which is not a matter of order.)
std::vector<std::uint16_t> CanonicalSkeletonOrder(const Skeleton& skeleton);

// --- validation ------------------------------------------------------------------------------

// Which element of a Skeleton a finding is about: a reader maps it to a byte offset or an XML
// line, a report to a name.
struct SkeletonPlace {
  enum class Kind : std::uint8_t {
    kSkeleton,
    kBone,
    kParent,
    kAnimation,
    kTrack,
    kKeyframe,
    kLink
  };
  Kind kind = Kind::kSkeleton;
  std::size_t index = 0;     // bone, parent record, animation or link
  std::size_t track = 0;     // kTrack, kKeyframe
  std::size_t keyframe = 0;  // kKeyframe
  bool operator==(const SkeletonPlace&) const = default;
};

enum class Severity : std::uint8_t {
  kError,    // not a usable skeleton: every reader refuses it (exit 2)
  kWarning,  // Ogre (some version) refuses or misreads it; kept as it is
  kNote,     // Ogre accepts it, glTF will not (unsorted keyframes...): kept, reported by info
};

struct SkeletonFinding {
  Severity severity = Severity::kError;
  SkeletonPlace place;
  std::string part;  // Warning::part: "bones", "hierarchy", "animations", "keyframes"...
  std::string message;
};

// Every rule of ogre-skeleton-format.md 3.11 that needs the whole skeleton, in one place for
// both readers. Errors: duplicate handles or names, a handle gap, a parent that does not exist,
// a self parent, a second parent, a cycle, a track for an unknown bone or a second track for a
// bone, duplicate animation names, non-finite values. Warnings: handles not in file order,
// more than 256 bones, zero-length bone orientations, zero scale components, blend modes other
// than 0/1. Notes: unsorted or equal keyframe times, keyframes before 0 or past the length,
// non-unit keyframe rotations. Findings are in skeleton order; errors first is not promised.
std::vector<SkeletonFinding> CheckSkeleton(const Skeleton& skeleton);

// Counts for `info`.
struct SkeletonStats {
  std::size_t bones = 0, roots = 0, animations = 0, tracks = 0, keyframes = 0;
  std::size_t bone_scales = 0, keyframe_scales = 0;
};
SkeletonStats ComputeStats(const Skeleton& skeleton);

// Handles of the bones without a parent record, in bone (file) order.
std::vector<std::uint16_t> RootBones(const Skeleton& skeleton);

}  // namespace meshpress::model
