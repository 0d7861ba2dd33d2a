// SPDX-License-Identifier: GPL-3.0-or-later
// How Ogre 1.12 poses a Skeleton: the binding pose and one animation at a time, with Ogre's
// keyframe order, time wrap, keyframe search, interpolation and composition (quirks included).
//
// The method is Ogre's own (ogre-skeleton-format.md 3.3, 5.1-5.4; OgreAnimation.cpp,
// OgreAnimationTrack.cpp, OgreNode.cpp, OgreQuaternion.cpp), step by step, checked against
// OgreMain 1.12.10 itself by tests/skeleton_pose_test.cc (tests/ogre_skeleton_oracle.cc) on
// every corpus skeleton and on synthetic files for each quirk. Where Ogre 1.12.10 and the spec
// disagree, Ogre wins and the comment says so.
//
// Precision: everything is computed in double from the stored floats (Ogre computes in float),
// so our poses are Ogre's up to float rounding: on the corpus the largest differences are
// 2.3e-6 of the skeleton's extent in position (Sinbad) and 7.3e-7 rad in rotation (jaiqua). The
// formulas are Ogre's, not merely equivalent ones (its quaternion-vector product, its nlerp
// with the identity, its normalisations), so that the rounding is the only difference.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "src/model/skeleton.h"

namespace meshpress::model {

// A bone's transform: relative to its parent (local) or to the model (derived).
struct Transform {
  std::array<double, 3> position{0, 0, 0};
  std::array<double, 4> orientation{0, 0, 0, 1};  // x y z w, as in the model
  std::array<double, 3> scale{1, 1, 1};
  bool operator==(const Transform&) const = default;
};

// One pose of a skeleton. Index i of both vectors is bone i of skeleton.bones (file order,
// which is handle order in every file Ogre writes).
struct SkeletonPose {
  std::vector<Transform> local;
  std::vector<Transform> derived;  // model space
};

// Ogre's stable keyframe order of a track (ogre-skeleton-format.md 3.8): indices into
// track.keyframes sorted by time, keyframes of equal time in file order. O(n log n).
std::vector<std::size_t> SortedKeyframes(const BoneTrack& track);

// The binding pose as Ogre holds it after loading: each bone's stored position, its
// orientation normalised (q / |q|; a zero quaternion gives NaN, as in Ogre), its scale or
// (1,1,1); derived transforms by 5.1. O(bones).
SkeletonPose BindingPose(const Skeleton& skeleton);

// The pose Ogre shows for skeleton.animations[animation] alone at `time` (seconds) with weight
// 1 and link scale 1: `skeleton->reset(); animation->apply(skeleton, time)`. Step by step:
//  * Time: when time > length > 0, time = fmod(time, length). time == length and time < 0
//    are used as they are.
//  * Per track, on the stably sorted keyframes (SortedKeyframes): k2 = the first keyframe with
//    time >= t; k1 = k2, or its predecessor when t < time(k2) (so before the first keyframe
//    the first is held, and of two keyframes with the same time the first is reached exactly
//    at that time, the second right after it). When no keyframe has time >= t (t after the
//    last keyframe), Ogre 1.12 interpolates from the LAST keyframe to the FIRST one placed at
//    length + time(first) (measured with OgreMain 1.12.10; the spec's 5.3 says the last one
//    is held, which is wrong for 1.12). The fraction is (t - t1) / (t2 - t1), 0 when t1 == t2
//    (then k1 is used as stored); with length 0 it can leave [0, 1] (Ogre extrapolates).
//  * Interpolation (Ogre's defaults, IM_LINEAR / RIM_LINEAR): translation and scale lerp,
//    rotation nlerp on the shortest path (the second quaternion negated when the dot product
//    is negative), normalised.
//  * Composition with the binding pose (5.2): position += translation (parent frame);
//    orientation = normalise(orientation * r) with r = the key rotation normalised and negated
//    when its w < 0 (Ogre's nlerp from the identity at weight 1); scale *= key scale.
//  * Base keyframe (5.4, SKELETON_ANIMATION_BASEINFO): before evaluation each track's
//    keyframes are rewritten as Ogre does the first time it applies the animation: the base
//    animation (by Ogre name; empty = this one) is sampled at the base time as above, giving
//    (tb, qb, sb), and t' = t - tb, q' = qb^-1 * q, s' = s * (1 / sb). The base animation's
//    keyframes are taken as stored (its own base info not applied: Ogre as freshly loaded).
//    Where Ogre throws or crashes (the base animation does not exist, has no track for the
//    bone, or that track has no keyframes) the keyframes are left as they are.
//  * Tracks without keyframes, and tracks for handles that name no bone, change nothing.
//  * Derived transforms by 5.1 (no shear): orientation = Qp * Q, scale = Sp (x) S,
//    position = Pp + Qp * (Sp (x) P).
// An `animation` index out of range gives the binding pose. Defensive on invalid skeletons
// (CheckSkeleton errors, which no reader lets through): a bone whose parent chain makes a
// cycle, or whose parent handle does not exist, is posed as a root; a bone's second parent
// record is ignored. Cost: O(bones + keyframes log keyframes) per call; use SkeletonPoser to
// evaluate many times.
SkeletonPose AnimatedPose(const Skeleton& skeleton, std::size_t animation, double time);

// The times at which the pose of `animation` is worth sampling, ascending and distinct: every
// keyframe time of every track, the length, and the midpoint of each two consecutive of those.
// Between two consecutive such times every track interpolates between the same two keyframes,
// so the extremes of a deviation are near these samples. Non-finite times are left out.
std::vector<double> SampleTimes(const SkeletonAnimation& animation);
// The same over the keyframe times and lengths of both animations together (for a diff).
std::vector<double> SampleTimes(const SkeletonAnimation& a, const SkeletonAnimation& b);

// The work of AnimatedPose done once for a skeleton (hierarchy order, sorted and rebased
// keyframes), for evaluating many poses: Pose(a, t) == AnimatedPose(skeleton, a, t). Holds
// copies of what it needs (no reference to `skeleton`). Construction O(bones + keyframes log
// keyframes), Pose O(bones + log keyframes per track).
class SkeletonPoser {
 public:
  explicit SkeletonPoser(const Skeleton& skeleton);
  const SkeletonPose& Binding() const { return binding_; }
  SkeletonPose Pose(std::size_t animation, double time) const;
  // Bone indices with every parent before its children: roots in bone order, each followed
  // depth-first by its descendants (children in bone order).
  const std::vector<std::size_t>& HierarchyOrder() const { return order_; }
  // The index into skeleton.bones of each bone's parent, or -1 for a root.
  const std::vector<int>& Parents() const { return parent_; }

  // A keyframe as evaluated: doubles, the scale filled in, rebased when the animation has a
  // base info.
  struct Key {
    double time = 0;
    std::array<double, 4> rotation{0, 0, 0, 1};  // x y z w
    std::array<double, 3> translation{0, 0, 0};
    std::array<double, 3> scale{1, 1, 1};
  };
  struct Track {
    std::size_t bone = 0;   // index into skeleton.bones
    std::vector<Key> keys;  // Ogre's stable order
  };
  struct Animation {
    double length = 0;
    std::vector<Track> tracks;  // file order, tracks for unknown handles and empty ones left out
  };
  const std::vector<Animation>& Animations() const { return animations_; }

  // The interpolated keyframe of `keys` (sorted, not empty) at `time` (already wrapped) for an
  // animation of `length`: Ogre's getKeyFramesAtTime + getInterpolatedKeyFrame.
  static Key Interpolate(const std::vector<Key>& keys, double length, double time);

 private:
  void Derive(SkeletonPose& pose) const;

  std::vector<int> parent_;
  std::vector<std::size_t> order_;
  std::vector<Animation> animations_;
  SkeletonPose binding_;
};

}  // namespace meshpress::model
