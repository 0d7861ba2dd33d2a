// SPDX-License-Identifier: GPL-3.0-or-later
// diff::DiffSkeletons: a skeleton against itself, against a copy with one rotated keyframe, and
// against copies with each kind of structural change.
#include "src/diff/skeleton_diff.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/skeleton.h"
#include "src/model/skeleton_pose.h"
#include "tests/skeleton_corpus.h"
#include "tests/test_util.h"

namespace meshpress::diff {
namespace {

using model::Quat;
using model::Skeleton;
using model::Vec3;

constexpr double kPi = 3.14159265358979323846;

Quat Rot(double degrees, int axis) {
  const double h = degrees * kPi / 360;
  Quat q{0.0f, 0.0f, 0.0f, static_cast<float>(std::cos(h))};
  q[static_cast<std::size_t>(axis)] = static_cast<float>(std::sin(h));
  return q;
}

// Hamilton product a * b of quaternions stored x y z w, rounded to float.
Quat Mul(const Quat& a, const Quat& b) {
  const double ax = a[0], ay = a[1], az = a[2], aw = a[3], bx = b[0], by = b[1], bz = b[2],
               bw = b[3];
  return {static_cast<float>(aw * bx + ax * bw + ay * bz - az * by),
          static_cast<float>(aw * by + ay * bw + az * bx - ax * bz),
          static_cast<float>(aw * bz + az * bw + ax * by - ay * bx),
          static_cast<float>(aw * bw - ax * bx - ay * by - az * bz)};
}

model::Bone Bone(std::string name, std::uint16_t handle, Vec3 position, Quat q) {
  model::Bone b;
  b.name = std::move(name);
  b.handle = handle;
  b.position = position;
  b.orientation = q;
  return b;
}

model::BoneKeyframe Key(float time, Quat rotation, Vec3 translation = {}) {
  model::BoneKeyframe k;
  k.time = time;
  k.rotation = rotation;
  k.translation = translation;
  return k;
}

model::BoneParent Parent(std::uint16_t child, std::uint16_t parent);

// A chain root (handle 2) -> arm (handle 1) -> tip (handle 0), and a second root; the parent
// handles are larger than the children's on purpose (a tie must not go to the smaller handle).
Skeleton Arm() {
  Skeleton s;
  s.source.version = model::kSkeletonVersion110;
  s.bones.push_back(Bone("tip", 0, {0.0f, 2.0f, 0.0f}, Rot(5, 0)));
  s.bones.push_back(Bone("arm", 1, {0.0f, 3.0f, 0.0f}, Rot(30, 2)));
  s.bones.push_back(Bone("root", 2, {1.0f, 0.0f, 0.0f}, Rot(-20, 1)));
  s.bones.push_back(Bone("other", 3, {0.0f, 0.0f, 4.0f}, Rot(0, 0)));
  s.parents.push_back(Parent(0, 1));
  s.parents.push_back(Parent(1, 2));
  model::SkeletonAnimation wave;
  wave.name = "wave";
  wave.length = 2.0f;
  wave.tracks.push_back(
      {1, {Key(0.0f, Rot(0, 0)), Key(0.5f, Rot(40, 0)), Key(1.0f, Rot(-30, 2))}, std::nullopt});
  wave.tracks.push_back(
      {2, {Key(0.0f, Rot(0, 0), {0.0f, 1.0f, 0.0f}), Key(2.0f, Rot(60, 1))}, std::nullopt});
  s.animations.push_back(wave);
  model::SkeletonAnimation idle;
  idle.name = "idle";
  idle.length = 1.0f;
  idle.tracks.push_back({3, {Key(0.0f, Rot(10, 2))}, std::nullopt});
  s.animations.push_back(idle);
  return s;
}

model::BoneParent Parent(std::uint16_t child, std::uint16_t parent) {
  model::BoneParent p;
  p.child = child;
  p.parent = parent;
  return p;
}

bool Has(const SkeletonDiffReport& r, const std::string& what, bool significant) {
  for (const StructuralChange& c : r.structure)
    if (c.what == what && c.significant == significant) return true;
  return false;
}

std::string Changes(const SkeletonDiffReport& r) {
  std::string out;
  for (const StructuralChange& c : r.structure)
    out += (c.significant ? "[significant] " : "[info] ") + c.what + "\n";
  return out;
}

TEST(SkeletonDiff, ASkeletonAgainstItselfIsEquivalent) {
  const Skeleton s = Arm();
  const SkeletonDiffReport r = DiffSkeletons(s, s, {});
  EXPECT_TRUE(r.structure.empty()) << Changes(r);
  EXPECT_TRUE(r.equivalent);
  EXPECT_EQ(r.position.value, 0);
  EXPECT_EQ(r.orientation.value, 0);
  EXPECT_EQ(r.scale.value, 0);
  EXPECT_EQ(r.position.bone, "");
  // Binding pose + wave at 0 .25 .5 .75 1 1.5 2 + idle at 0 .5 1.
  EXPECT_EQ(r.samples, 1u + 7u + 3u);
  // Extent: the farthest binding-pose bone from the origin; tolerance relative to it.
  const model::SkeletonPose bind = model::BindingPose(s);
  double extent = 0;
  for (const model::Transform& t : bind.derived)
    extent = std::max(extent, std::hypot(t.position[0], t.position[1], t.position[2]));
  EXPECT_DOUBLE_EQ(r.extent, extent);
  EXPECT_DOUBLE_EQ(r.tolerance, 1e-6 * extent);
}

TEST(SkeletonDiff, FindsTheBoneOfARotatedKeyframe) {
  const Skeleton a = Arm();
  Skeleton b = a;
  // Keyframe 1 (t = 0.5) of arm's track turned by 10 degrees about x.
  Quat& q = b.animations[0].tracks[0].keyframes[1].rotation;
  q = Mul(q, Rot(10, 0));
  const SkeletonDiffReport r = DiffSkeletons(a, b, {});
  EXPECT_TRUE(r.structure.empty()) << Changes(r);
  EXPECT_FALSE(r.equivalent);
  // The arm turned; its child tip turned with it by the same angle, but the arm is named.
  EXPECT_EQ(r.orientation.bone, "arm");
  EXPECT_NEAR(r.orientation.value, 10 * kPi / 180, 1e-6);
  EXPECT_FALSE(r.orientation.binding);
  EXPECT_EQ(r.orientation.animation, "wave");
  EXPECT_DOUBLE_EQ(r.orientation.time, 0.5);
  // Only the tip moves.
  EXPECT_EQ(r.position.bone, "tip");
  EXPECT_GT(r.position.value, 0.1);
  EXPECT_EQ(r.scale.value, 0);

  // Absolute tolerances wide enough make it equivalent again.
  SkeletonDiffOptions loose;
  loose.relative = false;
  loose.tolerance = 1;
  loose.orientation_tolerance = 0.2;
  EXPECT_TRUE(DiffSkeletons(a, b, loose).equivalent);
}

TEST(SkeletonDiff, FindsAMovedBindingPose) {
  const Skeleton a = Arm();
  Skeleton b = a;
  b.bones[2].position[0] = 1.5f;  // root
  const SkeletonDiffReport r = DiffSkeletons(a, b, {});
  EXPECT_FALSE(r.equivalent);
  EXPECT_NEAR(r.position.value, 0.5, 1e-6);
  EXPECT_TRUE(r.position.binding);
  EXPECT_EQ(r.position.bone, "root");  // first in hierarchy order among equal deviations
  EXPECT_EQ(r.orientation.value, 0);
}

TEST(SkeletonDiff, StructuralChanges) {
  const Skeleton a = Arm();
  {
    Skeleton b = a;
    b.bones[3].name = "another";
    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(Has(r, "bone 'other' only in A", true)) << Changes(r);
    EXPECT_TRUE(Has(r, "bone 'another' only in B", true)) << Changes(r);
    EXPECT_TRUE(Has(r, "animation 'idle': track of bone 'other' only in A", true)) << Changes(r);
    EXPECT_TRUE(Has(r, "animation 'idle': track of bone 'another' only in B", true)) << Changes(r);
    EXPECT_FALSE(r.equivalent);
    EXPECT_EQ(r.position.value, 0);  // the bones in both did not move
  }
  {
    Skeleton b = a;
    b.animations[0].tracks.erase(b.animations[0].tracks.begin());
    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(Has(r, "animation 'wave': track of bone 'arm' only in A", true)) << Changes(r);
    EXPECT_FALSE(r.equivalent);
  }
  {
    Skeleton b = a;
    model::SkeletonAnimation extra;
    extra.name = "extra";
    extra.length = 1.0f;
    b.animations.push_back(extra);
    b.animations[1].length = 1.5f;
    b.animations[0].tracks[1].keyframes.pop_back();
    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(Has(r, "animation 'extra' only in B", true)) << Changes(r);
    EXPECT_TRUE(Has(r, "length of animation 'idle': 1 vs 1.5", true)) << Changes(r);
    EXPECT_TRUE(Has(r, "animation 'wave', bone 'root': 2 vs 1 keyframes", true)) << Changes(r);
  }
  {
    Skeleton b = a;
    b.parents[0].parent = 2;  // tip now hangs from root
    b.bones[3].handle = 4;
    b.animations[1].tracks[0].bone = 4;
    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(Has(r, "parent of bone 'tip': 'arm' vs 'root'", true)) << Changes(r);
    EXPECT_TRUE(Has(r, "handle of bone 'other': 3 vs 4", true)) << Changes(r);
    EXPECT_EQ(r.structure.size(), 2u) << Changes(r);
  }
  {
    // Informational only: the same poses.
    Skeleton b = a;
    b.source.version = model::kSkeletonVersion180;
    b.blend_mode = 0;
    std::swap(b.animations[0], b.animations[1]);
    std::swap(b.animations[1].tracks[0], b.animations[1].tracks[1]);
    b.bones[0].scale = Vec3{1.0f, 1.0f, 1.0f};
    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(Has(r, "version: '[Serializer_v1.10]' vs '[Serializer_v1.80]'", false))
        << Changes(r);
    EXPECT_TRUE(Has(r, "blend mode: absent vs 0", false)) << Changes(r);
    EXPECT_TRUE(Has(r, "animations stored in another order", false)) << Changes(r);
    EXPECT_TRUE(Has(r, "animation 'wave': tracks stored in another order", false)) << Changes(r);
    EXPECT_TRUE(Has(r, "bone 'tip' stores a scale in B only", false)) << Changes(r);
    EXPECT_TRUE(r.equivalent) << Changes(r);
    EXPECT_EQ(r.orientation.value, 0);
  }
  {
    // Keyframes stored in another order but sorted the same: the same poses.
    Skeleton b = a;
    auto& keys = b.animations[0].tracks[0].keyframes;
    std::swap(keys[0], keys[2]);
    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(Has(r, "animation 'wave', bone 'arm': keyframes stored in another order", false))
        << Changes(r);
    EXPECT_TRUE(r.equivalent) << Changes(r);
  }
}

TEST(SkeletonDiff, NanOnBothSidesIsNoDeviation) {
  Skeleton a = Arm();
  a.bones[3].orientation = {0.0f, 0.0f, 0.0f, 0.0f};  // Ogre makes it NaN
  SkeletonDiffReport r = DiffSkeletons(a, a, {});
  EXPECT_EQ(r.orientation.value, 0);
  EXPECT_TRUE(r.equivalent);
  Skeleton b = Arm();
  r = DiffSkeletons(a, b, {});
  EXPECT_TRUE(std::isinf(r.orientation.value));
  EXPECT_EQ(r.orientation.bone, "other");
  EXPECT_FALSE(r.equivalent);
}

// --- the corpus ------------------------------------------------------------------------------

Skeleton ReadCorpus(const std::string& name) {
  Diagnostics diag;
  Result<Skeleton> r = formats::ogre_skeleton::Read(testing::ReadCorpusSkeleton(name), diag);
  EXPECT_TRUE(r.ok()) << name << ": " << r.status().ToString();
  return r.ok() ? std::move(r).value() : Skeleton{};
}

TEST(SkeletonDiffCorpus, EverySkeletonAgainstItselfAndItsOtherVersionAndByteOrder) {
  for (const std::string& name : testing::CorpusSkeletonPaths()) {
    SCOPED_TRACE(name);
    const Skeleton a = ReadCorpus(name);
    ASSERT_FALSE(a.bones.empty());
    SkeletonDiffReport r = DiffSkeletons(a, a, {});
    EXPECT_TRUE(r.structure.empty()) << Changes(r);
    EXPECT_TRUE(r.equivalent);
    EXPECT_EQ(r.position.value, 0);
    EXPECT_EQ(r.orientation.value, 0);
    EXPECT_EQ(r.scale.value, 0);
    std::size_t samples = 1;
    for (const model::SkeletonAnimation& anim : a.animations)
      samples += model::SampleTimes(anim).size();
    EXPECT_EQ(r.samples, samples);

    // Written as [Serializer_v1.80], big-endian, and read back: the same skeleton to Ogre.
    Diagnostics diag;
    formats::ogre_skeleton::WriteOptions options;
    options.version = model::kSkeletonVersion180;
    options.byte_order = ByteOrder::kBig;
    Result<std::vector<std::uint8_t>> bytes = formats::ogre_skeleton::Write(a, options, diag);
    ASSERT_TRUE(bytes.ok()) << bytes.status().ToString();
    Result<Skeleton> b = formats::ogre_skeleton::Read(*bytes, diag);
    ASSERT_TRUE(b.ok()) << b.status().ToString();
    r = DiffSkeletons(a, *b, {});
    EXPECT_TRUE(r.equivalent) << Changes(r);
    EXPECT_TRUE(Has(r, "version: '[Serializer_v1.10]' vs '[Serializer_v1.80]'", false))
        << Changes(r);
    EXPECT_TRUE(Has(r, "byte order: little vs big", false)) << Changes(r);
    EXPECT_TRUE(Has(r, "blend mode: absent vs 0", false)) << Changes(r);
    EXPECT_EQ(r.position.value, 0);
    EXPECT_EQ(r.orientation.value, 0);
  }
}

// One keyframe of one track turned by 10 degrees: the diff names the bone, the animation, the
// keyframe's time and the angle. The track is the first of the first animation whose bone has
// children (so that a tie with a descendant is possible) and at least 3 keyframes; the
// keyframe is its middle one.
TEST(SkeletonDiffCorpus, FindsARotatedKeyframe) {
  for (const char* name : {"models/jaiqua.skeleton", "models/robot.skeleton",
                           "models/penguin.skeleton", "packs/Sinbad/Sinbad.skeleton"}) {
    SCOPED_TRACE(name);
    const Skeleton a = ReadCorpus(name);
    ASSERT_FALSE(a.animations.empty());
    Skeleton b = a;
    std::optional<std::pair<std::size_t, std::size_t>> at;  // animation, track
    for (std::size_t ai = 0; ai < a.animations.size() && !at; ++ai)
      for (std::size_t ti = 0; ti < a.animations[ai].tracks.size() && !at; ++ti) {
        const model::BoneTrack& t = a.animations[ai].tracks[ti];
        const bool has_child =
            std::any_of(a.parents.begin(), a.parents.end(),
                        [&](const model::BoneParent& p) { return p.parent == t.bone; });
        if (has_child && t.keyframes.size() >= 3) at = {ai, ti};
      }
    ASSERT_TRUE(at);
    model::BoneTrack& track = b.animations[at->first].tracks[at->second];
    model::BoneKeyframe& key = track.keyframes[track.keyframes.size() / 2];
    key.rotation = Mul(key.rotation, Rot(10, 0));
    const std::string bone =
        model::OgreName(a.bones[static_cast<std::size_t>(a.BoneIndex(track.bone))].name);

    const SkeletonDiffReport r = DiffSkeletons(a, b, {});
    EXPECT_TRUE(r.structure.empty()) << Changes(r);
    EXPECT_FALSE(r.equivalent);
    EXPECT_EQ(r.orientation.bone, bone);
    EXPECT_NEAR(r.orientation.value, 10 * kPi / 180, 1e-5);
    EXPECT_EQ(r.orientation.animation, model::OgreName(a.animations[at->first].name));
    EXPECT_EQ(r.orientation.time, double{key.time});
    EXPECT_GT(r.position.value, r.tolerance);
    std::cout << name << ": bone " << r.orientation.bone << " in " << r.orientation.animation
              << " at " << r.orientation.time << ": " << r.orientation.value * 180 / kPi
              << " degrees; position " << r.position.value << " (" << r.position.bone << "), "
              << r.samples << " poses\n";
  }
}

}  // namespace
}  // namespace meshpress::diff
