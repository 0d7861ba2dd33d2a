// SPDX-License-Identifier: GPL-3.0-or-later
// The skeleton diff: structure by name, then the largest model-space deviations over the
// binding pose and the sampled poses of every shared animation.
#include "src/diff/skeleton_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <unordered_map>

#include "src/model/skeleton_pose.h"

namespace meshpress::diff {
namespace {

using model::OgreName;
using model::Skeleton;
using model::SkeletonAnimation;

std::string Quoted(const std::string& raw) { return "'" + OgreName(raw) + "'"; }

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Index of the first element of `items` whose Ogre name is `name` (by `name_of`).
template <typename T, typename F>
std::unordered_map<std::string, std::size_t> ByName(const std::vector<T>& items, F name_of) {
  std::unordered_map<std::string, std::size_t> out;
  for (std::size_t i = 0; i < items.size(); ++i) out.emplace(OgreName(name_of(items[i])), i);
  return out;
}

// The Ogre name of the bone with `handle`, or "#handle" when there is none.
std::string BoneNameOf(const Skeleton& s, std::uint16_t handle) {
  const int i = s.BoneIndex(handle);
  return i < 0 ? "#" + std::to_string(handle) : OgreName(s.bones[static_cast<std::size_t>(i)].name);
}

std::string ParentName(const Skeleton& s, std::uint16_t handle) {
  for (const model::BoneParent& p : s.parents)
    if (p.child == handle) return "'" + BoneNameOf(s, p.parent) + "'";
  return "(none)";
}

class Comparer {
 public:
  Comparer(const Skeleton& a, const Skeleton& b, SkeletonDiffReport& r) : a_(a), b_(b), r_(r) {}

  void Run() {
    Header();
    Bones();
    Animations();
    Links();
  }

 private:
  void Add(std::string what, bool significant) {
    r_.structure.push_back({std::move(what), significant});
  }

  void Header() {
    if (a_.source.version != b_.source.version)
      Add("version: '" + a_.source.version + "' vs '" + b_.source.version + "'", false);
    if (a_.source.byte_order != b_.source.byte_order)
      Add(std::string("byte order: ") +
              (a_.source.byte_order == ByteOrder::kLittle ? "little" : "big") + " vs " +
              (b_.source.byte_order == ByteOrder::kLittle ? "little" : "big"),
          false);
    auto blend = [](const std::optional<std::uint16_t>& m) {
      return m ? std::to_string(*m) : std::string("absent");
    };
    if (a_.blend_mode != b_.blend_mode)
      Add("blend mode: " + blend(a_.blend_mode) + " vs " + blend(b_.blend_mode), false);
    auto order = [](const Skeleton& s) {
      return s.chunk_order.empty() ? model::CanonicalSkeletonOrder(s) : s.chunk_order;
    };
    // Both in Ogre's order: what differs is the blend mode chunk, reported above.
    if ((!a_.chunk_order.empty() || !b_.chunk_order.empty()) && order(a_) != order(b_))
      Add("top-level chunk order differs", false);
    if (a_.opaque_chunks != b_.opaque_chunks)
      Add("unknown chunks: " + std::to_string(a_.opaque_chunks.size()) + " vs " +
              std::to_string(b_.opaque_chunks.size()) +
              (a_.opaque_chunks.size() == b_.opaque_chunks.size() ? " (different bytes)" : ""),
          false);
  }

  void Bones() {
    const auto in_b = ByName(b_.bones, [](const model::Bone& x) { return x.name; });
    const auto in_a = ByName(a_.bones, [](const model::Bone& x) { return x.name; });
    for (const model::Bone& ba : a_.bones) {
      auto it = in_b.find(OgreName(ba.name));
      if (it == in_b.end()) {
        Add("bone " + Quoted(ba.name) + " only in A", true);
        continue;
      }
      const model::Bone& bb = b_.bones[it->second];
      if (ba.handle != bb.handle)
        Add("handle of bone " + Quoted(ba.name) + ": " + std::to_string(ba.handle) + " vs " +
                std::to_string(bb.handle),
            true);
      const std::string pa = ParentName(a_, ba.handle), pb = ParentName(b_, bb.handle);
      if (pa != pb) Add("parent of bone " + Quoted(ba.name) + ": " + pa + " vs " + pb, true);
      if (ba.scale.has_value() != bb.scale.has_value())
        Add("bone " + Quoted(ba.name) + " stores a scale in " + (ba.scale ? "A" : "B") + " only",
            false);
    }
    for (const model::Bone& bb : b_.bones)
      if (!in_a.contains(OgreName(bb.name))) Add("bone " + Quoted(bb.name) + " only in B", true);
    std::vector<std::string> na, nb;
    for (const model::Bone& x : a_.bones)
      if (in_b.contains(OgreName(x.name))) na.push_back(OgreName(x.name));
    for (const model::Bone& x : b_.bones)
      if (in_a.contains(OgreName(x.name))) nb.push_back(OgreName(x.name));
    if (na != nb) Add("bones stored in another order", false);
  }

  void Animations() {
    auto name = [](const SkeletonAnimation& x) { return x.name; };
    const auto in_b = ByName(b_.animations, name);
    const auto in_a = ByName(a_.animations, name);
    std::vector<std::string> na, nb;
    for (const SkeletonAnimation& aa : a_.animations) {
      auto it = in_b.find(OgreName(aa.name));
      if (it == in_b.end()) {
        Add("animation " + Quoted(aa.name) + " only in A", true);
        continue;
      }
      na.push_back(OgreName(aa.name));
      Animation(aa, b_.animations[it->second]);
    }
    for (const SkeletonAnimation& ab : b_.animations) {
      if (!in_a.contains(OgreName(ab.name)))
        Add("animation " + Quoted(ab.name) + " only in B", true);
      else
        nb.push_back(OgreName(ab.name));
    }
    if (na != nb) Add("animations stored in another order", false);
  }

  void Animation(const SkeletonAnimation& aa, const SkeletonAnimation& ab) {
    const std::string what = "animation " + Quoted(aa.name);
    if (aa.length != ab.length)
      Add("length of " + what + ": " + Number(aa.length) + " vs " + Number(ab.length), true);
    auto base = [](const SkeletonAnimation& x) {
      return x.base_info
                 ? "'" + OgreName(x.base_info->animation) + "' at " + Number(x.base_info->time)
                 : std::string("none");
    };
    if (base(aa) != base(ab))
      Add("base info of " + what + ": " + base(aa) + " vs " + base(ab), false);

    std::unordered_map<std::string, std::size_t> tb, ta;
    for (std::size_t t = 0; t < ab.tracks.size(); ++t)
      tb.emplace(BoneNameOf(b_, ab.tracks[t].bone), t);
    for (std::size_t t = 0; t < aa.tracks.size(); ++t)
      ta.emplace(BoneNameOf(a_, aa.tracks[t].bone), t);
    std::vector<std::string> oa, ob;
    for (const model::BoneTrack& track : aa.tracks) {
      const std::string bone = BoneNameOf(a_, track.bone);
      auto it = tb.find(bone);
      if (it == tb.end()) {
        Add(what + ": track of bone '" + bone + "' only in A", true);
        continue;
      }
      oa.push_back(bone);
      Track(what + ", bone '" + bone + "'", track, ab.tracks[it->second]);
    }
    for (const model::BoneTrack& track : ab.tracks) {
      const std::string bone = BoneNameOf(b_, track.bone);
      if (!ta.contains(bone))
        Add(what + ": track of bone '" + bone + "' only in B", true);
      else
        ob.push_back(bone);
    }
    if (oa != ob) Add(what + ": tracks stored in another order", false);
  }

  void Track(const std::string& what, const model::BoneTrack& ta, const model::BoneTrack& tb) {
    if (ta.keyframes.size() != tb.keyframes.size()) {
      Add(what + ": " + std::to_string(ta.keyframes.size()) + " vs " +
              std::to_string(tb.keyframes.size()) + " keyframes",
          true);
      return;
    }
    const auto sa = model::SortedKeyframes(ta), sb = model::SortedKeyframes(tb);
    bool file_order = true;
    double largest = 0;
    std::size_t scale_a = 0, scale_b = 0;
    for (std::size_t k = 0; k < sa.size(); ++k) {
      file_order = file_order && ta.keyframes[k].time == tb.keyframes[k].time;
      largest = std::max(
          largest, std::abs(double{ta.keyframes[sa[k]].time} - double{tb.keyframes[sb[k]].time}));
      const bool ha = ta.keyframes[sa[k]].scale.has_value();
      const bool hb = tb.keyframes[sb[k]].scale.has_value();
      scale_a += ha && !hb;
      scale_b += hb && !ha;
    }
    if (largest > 0)
      Add(what + ": keyframe times differ (by up to " + Number(largest) + " s)", false);
    else if (!file_order)
      Add(what + ": keyframes stored in another order", false);
    if (scale_a)
      Add(what + ": " + std::to_string(scale_a) + " keyframes store a scale in A only", false);
    if (scale_b)
      Add(what + ": " + std::to_string(scale_b) + " keyframes store a scale in B only", false);
  }

  void Links() {
    for (const model::AnimationLink& la : a_.links) {
      auto it = std::find_if(b_.links.begin(), b_.links.end(), [&](const model::AnimationLink& l) {
        return l.skeleton == la.skeleton;
      });
      if (it == b_.links.end())
        Add("animation link " + Quoted(la.skeleton) + " only in A", true);
      else if (it->scale != la.scale)
        Add("scale of animation link " + Quoted(la.skeleton) + ": " + Number(la.scale) + " vs " +
                Number(it->scale),
            true);
    }
    for (const model::AnimationLink& lb : b_.links)
      if (std::none_of(a_.links.begin(), a_.links.end(),
                       [&](const model::AnimationLink& l) { return l.skeleton == lb.skeleton; }))
        Add("animation link " + Quoted(lb.skeleton) + " only in B", true);
  }

  const Skeleton& a_;
  const Skeleton& b_;
  SkeletonDiffReport& r_;
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

template <std::size_t N>
bool AllFinite(const std::array<double, N>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// When either side is not finite: 0 when both are the same values (NaN equal to NaN), else
// infinite. nullopt when both are finite.
template <std::size_t N>
std::optional<double> NonFinite(const std::array<double, N>& a, const std::array<double, N>& b) {
  if (AllFinite(a) && AllFinite(b)) return std::nullopt;
  for (std::size_t i = 0; i < N; ++i) {
    const bool same = (std::isnan(a[i]) && std::isnan(b[i])) || a[i] == b[i];
    if (!same) return kInfinity;
  }
  return 0.0;
}

double PositionDeviation(const model::Transform& a, const model::Transform& b) {
  if (auto v = NonFinite(a.position, b.position)) return *v;
  const double dx = a.position[0] - b.position[0], dy = a.position[1] - b.position[1],
               dz = a.position[2] - b.position[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The rotation angle between two orientations, up to sign: 2 acos(|qa . qb|) computed as
// 4 atan2(|qa - qb|, |qa + qb|) on the normalised quaternions with qb's sign chosen so that
// qa . qb >= 0 (the half angle between two unit vectors is atan2(|a - b|, |a + b|)); stable
// near 0, where acos loses half the digits.
double OrientationDeviation(const model::Transform& a, const model::Transform& b) {
  if (auto v = NonFinite(a.orientation, b.orientation)) return *v;
  auto unit = [](std::array<double, 4> q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n > 0)
      for (double& c : q) c /= n;
    return q;
  };
  const std::array<double, 4> qa = unit(a.orientation);
  std::array<double, 4> qb = unit(b.orientation);
  double dot = 0;
  for (int i = 0; i < 4; ++i) dot += qa[i] * qb[i];
  if (dot < 0)
    for (double& c : qb) c = -c;
  double minus = 0, plus = 0;
  for (int i = 0; i < 4; ++i) {
    minus += (qa[i] - qb[i]) * (qa[i] - qb[i]);
    plus += (qa[i] + qb[i]) * (qa[i] + qb[i]);
  }
  return 4.0 * std::atan2(std::sqrt(minus), std::sqrt(plus));
}

double ScaleDeviation(const model::Transform& a, const model::Transform& b) {
  if (auto v = NonFinite(a.scale, b.scale)) return *v;
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(a.scale[i] - b.scale[i]));
  return d;
}

// Replaces `worst` when `value` is larger by more than a relative 1e-9 (see the header).
void Keep(BoneDeviation& worst, double value, const std::string& bone, bool binding,
          const std::string& animation, double time) {
  const bool larger = std::isinf(worst.value) ? false : value > worst.value * (1 + 1e-9);
  if (!larger || value <= 0) return;
  worst = {value, bone, binding, animation, time};
}

}  // namespace

SkeletonDiffReport DiffSkeletons(const Skeleton& a, const Skeleton& b,
                                 const SkeletonDiffOptions& options) {
  SkeletonDiffReport r;
  Comparer(a, b, r).Run();

  const model::SkeletonPoser pa(a), pb(b);
  // A's extent: the largest distance of a binding-pose bone from the origin.
  double extent = 0;
  for (const model::Transform& t : pa.Binding().derived) {
    const double d = std::sqrt(t.position[0] * t.position[0] + t.position[1] * t.position[1] +
                               t.position[2] * t.position[2]);
    if (std::isfinite(d)) extent = std::max(extent, d);
  }
  r.extent = extent > 0 ? extent : 1.0;
  r.tolerance = options.relative ? options.tolerance * r.extent : options.tolerance;
  r.orientation_tolerance = options.orientation_tolerance;
  r.scale_tolerance = options.scale_tolerance;

  // Bones of A in hierarchy order with their index in B.
  const auto in_b = ByName(b.bones, [](const model::Bone& x) { return x.name; });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<std::string> names(a.bones.size());
  for (std::size_t i : pa.HierarchyOrder()) {
    names[i] = OgreName(a.bones[i].name);
    auto it = in_b.find(names[i]);
    if (it != in_b.end()) pairs.emplace_back(i, it->second);
  }

  auto compare = [&](const model::SkeletonPose& xa, const model::SkeletonPose& xb, bool binding,
                     const std::string& animation, double time) {
    ++r.samples;
    for (const auto& [ia, ib] : pairs) {
      const model::Transform& ta = xa.derived[ia];
      const model::Transform& tb = xb.derived[ib];
      Keep(r.position, PositionDeviation(ta, tb), names[ia], binding, animation, time);
      Keep(r.orientation, OrientationDeviation(ta, tb), names[ia], binding, animation, time);
      Keep(r.scale, ScaleDeviation(ta, tb), names[ia], binding, animation, time);
    }
  };
  compare(pa.Binding(), pb.Binding(), true, "", 0);
  const auto anims_b = ByName(b.animations, [](const SkeletonAnimation& x) { return x.name; });
  for (std::size_t ia = 0; ia < a.animations.size(); ++ia) {
    const std::string name = OgreName(a.animations[ia].name);
    auto it = anims_b.find(name);
    if (it == anims_b.end()) continue;
    for (double t : model::SampleTimes(a.animations[ia], b.animations[it->second]))
      compare(pa.Pose(ia, t), pb.Pose(it->second, t), false, name, t);
  }

  bool significant = false;
  for (const StructuralChange& c : r.structure) significant = significant || c.significant;
  r.equivalent = !significant && r.position.value <= r.tolerance &&
                 r.orientation.value <= r.orientation_tolerance &&
                 r.scale.value <= r.scale_tolerance;
  return r;
}

}  // namespace meshpress::diff
