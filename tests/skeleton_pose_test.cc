// SPDX-License-Identifier: GPL-3.0-or-later
// model::SkeletonPoser against Ogre 1.12 itself (tests/ogre_skeleton_oracle.cc) on every corpus
// skeleton and on synthetic skeletons for each quirk, and against hand-computed poses.
#include "src/model/skeleton_pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/skeleton.h"
#include "tests/skeleton_corpus.h"
#include "tests/test_util.h"

namespace meshpress::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

// --- files: the ogre_skeleton plug-in reads the corpus and writes the synthetic skeletons --------

Skeleton ReadSkeleton(const std::vector<std::uint8_t>& bytes) {
  Diagnostics diag;
  Result<Skeleton> r = formats::ogre_skeleton::Read(bytes, diag);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : Skeleton{};
}

std::vector<std::uint8_t> WriteSkeleton(const Skeleton& s) {
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> r = formats::ogre_skeleton::Write(s, {}, diag);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : std::vector<std::uint8_t>{};
}

// --- the Ogre oracle
// ------------------------------------------------------------------------------

std::string OracleBinary() { return MESHPRESS_OGRE_SKELETON_ORACLE; }

struct OgrePose {
  std::string animation;  // empty: binding
  double time = 0;
  std::vector<Transform> bones;  // by handle
};
struct OgreResult {
  std::string error;
  std::vector<std::string> names;  // by handle
  std::vector<int> parents;        // by handle, -1 for a root
  std::vector<OgrePose> poses;     // binding first, then one per query
};

struct Query {
  std::size_t animation = 0;
  float time = 0;
};

OgreResult RunOgre(const std::filesystem::path& skeleton_file, const Skeleton& s,
                   const std::vector<Query>& queries) {
  OgreResult r;
  testing::TempDir dir;
  std::ostringstream q;
  for (const Query& query : queries) {
    char t[32];
    std::snprintf(t, sizeof t, "%.9g", double{query.time});
    q << t << ' ' << OgreName(s.animations[query.animation].name) << '\n';
  }
  const std::string text = q.str();
  testing::WriteBytes(dir / "queries", std::vector<std::uint8_t>(text.begin(), text.end()));
  testing::CommandResult run =
      testing::Run({OracleBinary(), skeleton_file.string(), (dir / "queries").string()}, {}, 300);
  if (run.exit_code != 0) {
    r.error = "oracle exit " + std::to_string(run.exit_code) + ": " + run.err;
    return r;
  }
  std::istringstream in(run.out);
  std::string line;
  std::size_t bones = 0;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "bones") {
      l >> bones;
    } else if (word == "bone") {
      unsigned handle = 0;
      int parent = 0;
      l >> handle >> parent;
      std::string name;
      std::getline(l, name);
      r.names.push_back(name.empty() ? name : name.substr(1));
      r.parents.push_back(parent);
    } else if (word == "pose") {
      OgrePose& p = r.poses.emplace_back();
      std::string rest;
      l >> rest;
      if (rest != "binding") {
        p.time = std::stod(rest);
        std::getline(l, p.animation);
        p.animation = p.animation.substr(1);
      }
      for (std::size_t i = 0; i < bones; ++i) {
        std::getline(in, line);
        std::istringstream bl(line);
        unsigned handle = 0;
        Transform t;
        bl >> handle >> t.position[0] >> t.position[1] >> t.position[2] >> t.orientation[0] >>
            t.orientation[1] >> t.orientation[2] >> t.orientation[3] >> t.scale[0] >> t.scale[1] >>
            t.scale[2];
        p.bones.push_back(t);
      }
    }
  }
  if (r.poses.size() != queries.size() + 1) r.error = "oracle printed too few poses";
  return r;
}

// Rotation angle between two orientations up to sign (2 acos |a . b|, computed stably).
double Angle(std::array<double, 4> a, std::array<double, 4> b) {
  auto unit = [](std::array<double, 4>& q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= n;
  };
  unit(a);
  unit(b);
  double dot = 0;
  for (int i = 0; i < 4; ++i) dot += a[i] * b[i];
  if (dot < 0)
    for (double& c : b) c = -c;
  double minus = 0, plus = 0;
  for (int i = 0; i < 4; ++i) {
    minus += (a[i] - b[i]) * (a[i] - b[i]);
    plus += (a[i] + b[i]) * (a[i] + b[i]);
  }
  return 4 * std::atan2(std::sqrt(minus), std::sqrt(plus));
}

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double Extent(const SkeletonPose& binding) {
  double e = 0;
  for (const Transform& t : binding.derived) e = std::max(e, Distance(t.position, {0, 0, 0}));
  return e > 0 ? e : 1;
}

struct Maxima {
  double position = 0, rotation = 0, scale = 0;  // position relative to the extent
  std::string position_at, rotation_at, scale_at;
  std::size_t poses = 0;
};

// Our poses against Ogre's for the binding pose and every query.
Maxima CompareWithOgre(const std::filesystem::path& file, const Skeleton& s,
                       const std::vector<Query>& queries) {
  Maxima m;
  OgreResult ogre = RunOgre(file, s, queries);
  EXPECT_EQ(ogre.error, "");
  if (!ogre.error.empty()) return m;
  // Ogre's bones are ours: names and parents by handle.
  EXPECT_EQ(ogre.names.size(), s.bones.size());
  if (ogre.names.size() != s.bones.size()) return m;
  SkeletonPoser poser(s);
  for (std::size_t i = 0; i < s.bones.size(); ++i) {
    const std::uint16_t h = s.bones[i].handle;
    EXPECT_EQ(ogre.names[h], OgreName(s.bones[i].name));
    const int p = poser.Parents()[i];
    EXPECT_EQ(ogre.parents[h], p < 0 ? -1 : int{s.bones[static_cast<std::size_t>(p)].handle});
  }
  const double extent = Extent(poser.Binding());
  for (std::size_t k = 0; k < ogre.poses.size(); ++k) {
    const SkeletonPose ours =
        k == 0 ? poser.Binding() : poser.Pose(queries[k - 1].animation, queries[k - 1].time);
    const OgrePose& theirs = ogre.poses[k];
    ++m.poses;
    for (std::size_t i = 0; i < s.bones.size(); ++i) {
      const Transform& a = ours.derived[i];
      const Transform& b = theirs.bones[s.bones[i].handle];
      const std::string at = (k == 0 ? std::string("binding")
                                     : OgreName(s.animations[queries[k - 1].animation].name) +
                                           " t=" + std::to_string(queries[k - 1].time)) +
                             " bone " + OgreName(s.bones[i].name);
      const double dp = Distance(a.position, b.position) / extent;
      const double dr = Angle(a.orientation, b.orientation);
      double ds = 0;
      for (int c = 0; c < 3; ++c) ds = std::max(ds, std::abs(a.scale[c] - b.scale[c]));
      if (!(dp <= m.position)) m.position = dp, m.position_at = at;
      if (!(dr <= m.rotation)) m.rotation = dr, m.rotation_at = at;
      if (!(ds <= m.scale)) m.scale = ds, m.scale_at = at;
    }
  }
  return m;
}

// Every sample time of every animation (as the float Ogre's API takes), plus times before 0 and
// past the length (wrapped by Ogre's fmod).
std::vector<Query> AllQueries(const Skeleton& s) {
  std::vector<Query> out;
  for (std::size_t a = 0; a < s.animations.size(); ++a) {
    std::vector<float> times;
    for (double t : SampleTimes(s.animations[a])) times.push_back(static_cast<float>(t));
    const float length = s.animations[a].length;
    times.push_back(-0.5f);
    times.push_back(length * 1.5f + 0.01f);
    times.push_back(length * 3.25f);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    for (float t : times) out.push_back({a, t});
  }
  return out;
}

void ExpectWithin(const Maxima& m, const std::string& what) {
  std::cout << what << ": " << m.poses << " poses; largest position difference " << m.position
            << " of the extent (" << m.position_at << "), rotation " << m.rotation << " rad ("
            << m.rotation_at << "), scale " << m.scale << " (" << m.scale_at << ")\n";
  EXPECT_LE(m.position, 1e-5) << m.position_at;
  EXPECT_LE(m.rotation, 1e-5) << m.rotation_at;
  EXPECT_LE(m.scale, 1e-5) << m.scale_at;
}

// --- the corpus against Ogre --------------------------------------------------------------

class CorpusPose : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusPose, EveryAnimationAtEverySampleTimeIsOgres) {
  ASSERT_FALSE(OracleBinary().empty()) << "Ogre oracle not built (libogre-1.12-dev)";
  const std::filesystem::path file = testing::CorpusFile("ogre-media", GetParam());
  ASSERT_TRUE(std::filesystem::exists(file)) << "corpus file missing: " << file;
  const Skeleton s = ReadSkeleton(testing::ReadBytes(file));
  ASSERT_FALSE(s.bones.empty());
  const std::vector<Query> queries = AllQueries(s);
  const Maxima m = CompareWithOgre(file, s, queries);
  EXPECT_EQ(m.poses, queries.size() + 1);
  ExpectWithin(m, GetParam());
  ::testing::Test::RecordProperty("position", std::to_string(m.position));
  ::testing::Test::RecordProperty("rotation", std::to_string(m.rotation));
}

INSTANTIATE_TEST_SUITE_P(Ogre, CorpusPose, ::testing::ValuesIn(testing::CorpusSkeletonPaths()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = std::filesystem::path(param.param).filename().string();
                           n = n.substr(0, n.find('.'));
                           return n;
                         });

// --- synthetic skeletons: hand-computed poses, then Ogre's ----------------------------------

Quat RotZ(double degrees) {
  const double h = degrees * kPi / 360;
  return {0.0f, 0.0f, static_cast<float>(std::sin(h)), static_cast<float>(std::cos(h))};
}
constexpr Quat kIdentity{0.0f, 0.0f, 0.0f, 1.0f};

Bone MakeBone(std::string name, std::uint16_t handle, Vec3 position, Quat orientation = kIdentity,
              std::optional<Vec3> scale = std::nullopt) {
  Bone b;
  b.name = std::move(name);
  b.handle = handle;
  b.position = position;
  b.orientation = orientation;
  b.scale = scale;
  return b;
}

BoneKeyframe Key(float time, Vec3 translation, Quat rotation = kIdentity,
                 std::optional<Vec3> scale = std::nullopt) {
  BoneKeyframe k;
  k.time = time;
  k.rotation = rotation;
  k.translation = translation;
  k.scale = scale;
  return k;
}

using Tracks = std::vector<std::pair<std::uint16_t, std::vector<BoneKeyframe>>>;

SkeletonAnimation Anim(std::string name, float length, Tracks tracks) {
  SkeletonAnimation a;
  a.name = std::move(name);
  a.length = length;
  for (auto& [bone, keys] : tracks) {
    BoneTrack& t = a.tracks.emplace_back();
    t.bone = bone;
    t.keyframes = std::move(keys);
  }
  return a;
}

BoneParent Parent(std::uint16_t child, std::uint16_t parent) {
  BoneParent p;
  p.child = child;
  p.parent = parent;
  return p;
}

Skeleton OneBone() {
  Skeleton s;
  s.source.version = kSkeletonVersion110;
  s.bones.push_back(MakeBone("root", 0, {0.0f, 0.0f, 0.0f}));
  return s;
}

double X(const SkeletonPose& p, std::size_t bone = 0) { return p.derived[bone].position[0]; }

// Runs `s` through Ogre: written by the test writer, posed at every sample time and the given
// extra times.
void ExpectOgreAgrees(const Skeleton& s, const std::string& what) {
  ASSERT_FALSE(OracleBinary().empty()) << "Ogre oracle not built (libogre-1.12-dev)";
  testing::TempDir dir;
  const std::filesystem::path file = dir / "synthetic.skeleton";
  testing::WriteBytes(file, WriteSkeleton(s));
  // Ogre reads what we pose: the file holds `s`.
  Skeleton back = ReadSkeleton(testing::ReadBytes(file));
  back.source.format.clear();
  EXPECT_EQ(back, s);
  std::vector<Query> queries = AllQueries(s);
  for (std::size_t a = 0; a < s.animations.size(); ++a)
    for (float t : {-3.0f, 0.0f, 0.25f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.5f, 4.0f, 7.0f})
      queries.push_back({a, t});
  ExpectWithin(CompareWithOgre(file, s, queries), what);
}

TEST(SkeletonPose, SortedKeyframesIsOgresStableOrder) {
  BoneTrack t;
  for (float time : {1.0f, 0.0f, 1.0f, 2.0f, 0.0f}) t.keyframes.push_back(Key(time, {}));
  EXPECT_EQ(SortedKeyframes(t), (std::vector<std::size_t>{1, 4, 0, 2, 3}));
  EXPECT_TRUE(SortedKeyframes(BoneTrack{}).empty());
}

TEST(SkeletonPose, UnsortedAndEqualKeyframeTimes) {
  Skeleton s = OneBone();
  // File order 1, 0, 1, 2: Ogre's order 0 (x 0), 1 (x 10), 1 (x 20), 2 (x 30).
  s.animations.push_back(
      Anim("a", 3.0f,
           {{0,
             {Key(1.0f, {10.0f, 0.0f, 0.0f}), Key(0.0f, {0.0f, 0.0f, 0.0f}),
              Key(1.0f, {20.0f, 0.0f, 0.0f}), Key(2.0f, {30.0f, 0.0f, 0.0f})}}}));
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 0.5)), 5);
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 1.0)), 10);  // the first of the two at t = 1
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 1.5)), 25);  // then from the second
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 2.5)), 15);  // after the last: towards the first at 3
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 3.0)), 0);   // t = length is not wrapped: the first
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 4.0)), 10);  // fmod(4, 3) = 1
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, -1.0)), 0);  // t < 0 is not wrapped: the first held
  ExpectOgreAgrees(s, "unsorted and equal times");
}

TEST(SkeletonPose, TimeWrapAndHeldKeyframes) {
  Skeleton s = OneBone();
  // A track that starts after 0 and ends before the length.
  s.animations.push_back(
      Anim("a", 2.0f, {{0, {Key(0.5f, {10.0f, 0.0f, 0.0f}), Key(1.5f, {20.0f, 0.0f, 0.0f})}}}));
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 0.25)), 10);  // before the first: held
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 1.0)), 15);
  // After the last keyframe Ogre 1.12 interpolates to the first, placed at length + 0.5.
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 1.75)), 17.5);
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 2.0)), 15);
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 2.25)), 10);  // fmod: 0.25
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 4.0)), 10);   // fmod: 0, before the first: held
  ExpectOgreAgrees(s, "time wrap");
}

TEST(SkeletonPose, KeyframesPastTheLength) {
  Skeleton s = OneBone();
  s.animations.push_back(Anim("a", 2.0f,
                              {{0,
                                {Key(0.0f, {0.0f, 0.0f, 0.0f}), Key(1.0f, {10.0f, 0.0f, 0.0f}),
                                 Key(3.0f, {30.0f, 0.0f, 0.0f})}}}));
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 1.5)), 15);  // towards the keyframe past the length
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 2.0)), 20);
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 2.5)), 5);  // wrapped to 0.5 before reaching it
  ExpectOgreAgrees(s, "keyframes past the length");
}

TEST(SkeletonPose, LengthZero) {
  Skeleton s = OneBone();
  s.animations.push_back(
      Anim("a", 0.0f, {{0, {Key(0.0f, {0.0f, 0.0f, 0.0f}), Key(1.0f, {10.0f, 0.0f, 0.0f})}}}));
  s.animations.push_back(Anim("pose", 0.0f, {{0, {Key(0.0f, {7.0f, 0.0f, 0.0f})}}}));
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 0.5)), 5);  // no wrap with length 0
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 1.0)), 10);
  // After the last keyframe: towards the first at 0 + 0, fraction (2 - 1) / (0 - 1) = -1: Ogre
  // extrapolates.
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 0, 2.0)), 20);
  for (double t : {0.0, 1.0, -1.0, 5.0}) EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 1, t)), 7);
  ExpectOgreAgrees(s, "length 0");
}

TEST(SkeletonPose, RotationsNlerpOnTheShortestPathFromTheBindingPose) {
  Skeleton s = OneBone();
  s.bones[0].orientation = {0.0f, 0.0f, 0.0f, 2.0f};  // not unit: normalised at load
  // Keyframes: 80 degrees, then 200 degrees stored negated (w < 0; the same rotation). Their
  // dot product is negative, so nlerp negates the second back and goes the short way.
  const Quat q200 = RotZ(200);
  const Quat q200neg{-q200[0], -q200[1], -q200[2], -q200[3]};
  s.animations.push_back(
      Anim("turn", 2.0f, {{0, {Key(0.0f, {}, RotZ(80)), Key(1.0f, {}, q200neg)}}}));
  // Binding pose: identity after normalisation.
  const SkeletonPose bind = BindingPose(s);
  EXPECT_DOUBLE_EQ(bind.local[0].orientation[3], 1);
  // At 0.5: nlerp halfway between 80 and 200 degrees: 140 degrees (nlerp is exact at 0.5).
  const SkeletonPose half = AnimatedPose(s, 0, 0.5);
  EXPECT_NEAR(Angle(half.derived[0].orientation,
                    {0, 0, std::sin(140 * kPi / 360), std::cos(140 * kPi / 360)}),
              0, 1e-6);
  // Non-unit keyframe rotations are normalised through nlerp (w = -3 is the identity).
  s.animations.push_back(Anim("still", 1.0f, {{0, {Key(0.0f, {}, {0.0f, 0.0f, 0.0f, -3.0f})}}}));
  const SkeletonPose still = AnimatedPose(s, 1, 0.0);
  EXPECT_NEAR(Angle(still.derived[0].orientation, {0, 0, 0, 1}), 0, 1e-12);
  ExpectOgreAgrees(s, "rotations");
}

TEST(SkeletonPose, MultipleRootsAParentWithALargerHandleAndBonesOutOfHandleOrder) {
  Skeleton s;
  s.source.version = kSkeletonVersion110;
  // Stored as handles 2, 0, 1 (Ogre 1.12 accepts a permutation); 0 is a child of 1, 2 a root.
  s.bones.push_back(MakeBone("other", 2, {0.0f, 0.0f, 5.0f}));
  s.bones.push_back(MakeBone("child", 0, {1.0f, 0.0f, 0.0f}));
  s.bones.push_back(MakeBone("root", 1, {1.0f, 0.0f, 0.0f}, RotZ(90)));
  s.parents.push_back(Parent(0, 1));
  s.animations.push_back(Anim("a", 1.0f,
                              {{1, {Key(0.0f, {0.0f, 0.0f, 0.0f}), Key(1.0f, {0.0f, 2.0f, 0.0f})}},
                               {2, {Key(0.0f, {0.0f, 0.0f, 0.0f}, RotZ(90))}}}));
  SkeletonPoser poser(s);
  EXPECT_EQ(poser.Parents(), (std::vector<int>{-1, 2, -1}));
  EXPECT_EQ(poser.HierarchyOrder(), (std::vector<std::size_t>{0, 2, 1}));
  const SkeletonPose bind = poser.Binding();
  EXPECT_NEAR(bind.derived[1].position[0], 1, 1e-7);  // (1,0,0) + rotZ(90) (1,0,0)
  EXPECT_NEAR(bind.derived[1].position[1], 1, 1e-7);
  EXPECT_DOUBLE_EQ(bind.derived[0].position[2], 5);
  const SkeletonPose p = poser.Pose(0, 0.5);
  EXPECT_NEAR(p.derived[1].position[0], 1, 1e-7);  // root moved by (0, 1, 0) in its parent frame
  EXPECT_NEAR(p.derived[1].position[1], 2, 1e-7);
  ExpectOgreAgrees(s, "roots and handles");
}

TEST(SkeletonPose, ScalesCompose) {
  Skeleton s;
  s.source.version = kSkeletonVersion110;
  s.bones.push_back(MakeBone("root", 0, {0.0f, 0.0f, 0.0f}, kIdentity, Vec3{2.0f, 1.0f, 1.0f}));
  s.bones.push_back(MakeBone("child", 1, {1.0f, 1.0f, 0.0f}, RotZ(90)));
  s.bones.push_back(MakeBone("tip", 2, {1.0f, 0.0f, 0.0f}));
  s.parents.push_back(Parent(1, 0));
  s.parents.push_back(Parent(2, 1));
  s.animations.push_back(Anim("grow", 1.0f,
                              {{1,
                                {Key(0.0f, {}, kIdentity, Vec3{1.0f, 3.0f, 1.0f}),
                                 Key(1.0f, {}, kIdentity, Vec3{1.0f, 5.0f, 1.0f})}}}));
  const SkeletonPose bind = BindingPose(s);
  EXPECT_DOUBLE_EQ(bind.derived[1].position[0], 2);  // root scale applies to the position
  EXPECT_DOUBLE_EQ(bind.derived[1].position[1], 1);
  EXPECT_NEAR(bind.derived[2].position[0], 2, 1e-7);  // rotZ(90) (2 * 1, 0, 0) + (2, 1, 0)
  EXPECT_NEAR(bind.derived[2].position[1], 3, 1e-7);
  const SkeletonPose p = AnimatedPose(s, 0, 0.5);
  EXPECT_DOUBLE_EQ(p.local[1].scale[1], 4);
  EXPECT_DOUBLE_EQ(p.derived[2].scale[0], 2);
  EXPECT_DOUBLE_EQ(p.derived[2].scale[1], 4);
  ExpectOgreAgrees(s, "scales");
}

TEST(SkeletonPose, BaseKeyframesRewriteTheTracks) {
  Skeleton s = OneBone();
  s.source.version = kSkeletonVersion180;
  s.blend_mode = 0;
  // Relative to itself at t = 1: translation 5, rotation 45 degrees, scale 2 there.
  SkeletonAnimation self =
      Anim("self", 2.0f,
           {{0,
             {Key(0.0f, {0.0f, 0.0f, 0.0f}, RotZ(0), Vec3{1.0f, 1.0f, 1.0f}),
              Key(2.0f, {10.0f, 0.0f, 0.0f}, RotZ(90), Vec3{3.0f, 3.0f, 3.0f})}}});
  self.base_info = SkeletonBaseInfo{"", 1.0f, std::nullopt};
  s.animations.push_back(self);
  // Relative to another animation's pose.
  s.animations.push_back(Anim("pose", 0.0f, {{0, {Key(0.0f, {100.0f, 0.0f, 0.0f})}}}));
  SkeletonAnimation add = Anim("add", 1.0f, {{0, {Key(0.0f, {101.0f, 0.0f, 0.0f})}}});
  add.base_info = SkeletonBaseInfo{"pose", 0.0f, std::nullopt};
  s.animations.push_back(add);
  // A base animation that does not exist: Ogre throws; we leave the keyframes alone.
  SkeletonAnimation missing = Anim("missing", 1.0f, {{0, {Key(0.0f, {3.0f, 0.0f, 0.0f})}}});
  missing.base_info = SkeletonBaseInfo{"nowhere", 0.0f, std::nullopt};

  const SkeletonPose p0 = AnimatedPose(s, 0, 0.0);
  EXPECT_NEAR(X(p0), -5, 1e-12);
  EXPECT_NEAR(Angle(p0.derived[0].orientation, {0, 0, std::sin(-kPi / 8), std::cos(-kPi / 8)}), 0,
              1e-7);
  EXPECT_NEAR(p0.derived[0].scale[0], 0.5, 1e-12);
  const SkeletonPose p2 = AnimatedPose(s, 0, 2.0);
  EXPECT_NEAR(X(p2), 5, 1e-12);
  EXPECT_NEAR(p2.derived[0].scale[0], 1.5, 1e-12);
  EXPECT_NEAR(X(AnimatedPose(s, 2, 0.0)), 1, 1e-12);
  ExpectOgreAgrees(s, "base keyframes");

  s.animations.push_back(missing);
  EXPECT_DOUBLE_EQ(X(AnimatedPose(s, 3, 0.0)), 3);
}

TEST(SkeletonPose, EmptyTracksAndOutOfRangeAnimations) {
  Skeleton s = OneBone();
  s.bones[0].position = {1.0f, 2.0f, 3.0f};
  s.animations.push_back(Anim("empty", 1.0f, {{0, {}}}));
  EXPECT_EQ(AnimatedPose(s, 0, 0.5).derived[0], BindingPose(s).derived[0]);
  EXPECT_EQ(AnimatedPose(s, 7, 0.5).derived[0], BindingPose(s).derived[0]);
  ExpectOgreAgrees(s, "empty track");
}

TEST(SkeletonPose, CyclesDoNotHang) {
  Skeleton s;
  s.bones.push_back(MakeBone("a", 0, {1.0f, 0.0f, 0.0f}));
  s.bones.push_back(MakeBone("b", 1, {0.0f, 1.0f, 0.0f}));
  s.parents.push_back(Parent(0, 1));
  s.parents.push_back(Parent(1, 0));
  SkeletonPoser poser(s);
  EXPECT_EQ(poser.Parents(), (std::vector<int>{-1, 0}));  // the cycle is broken at bone 0
  EXPECT_DOUBLE_EQ(poser.Binding().derived[1].position[0], 1);
  EXPECT_DOUBLE_EQ(poser.Binding().derived[1].position[1], 1);
}

TEST(SkeletonPose, SampleTimes) {
  SkeletonAnimation a =
      Anim("a", 2.0f, {{0, {Key(1.0f, {}), Key(0.0f, {}), Key(1.0f, {})}}, {1, {Key(0.5f, {})}}});
  EXPECT_EQ(SampleTimes(a), (std::vector<double>{0, 0.25, 0.5, 0.75, 1, 1.5, 2}));
  SkeletonAnimation b = Anim("b", 3.0f, {{0, {Key(2.5f, {})}}});
  EXPECT_EQ(SampleTimes(a, b),
            (std::vector<double>{0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.25, 2.5, 2.75, 3}));
  EXPECT_EQ(SampleTimes(Anim("z", 0.0f, {})), (std::vector<double>{0}));
}

}  // namespace
}  // namespace meshpress::model
