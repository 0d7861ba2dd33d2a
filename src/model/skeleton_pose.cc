// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre 1.12's skeletal evaluation in double: binding pose, keyframe search, nlerp, base
// keyframes and the parent-to-child composition (the method is in skeleton_pose.h).
#include "src/model/skeleton_pose.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace meshpress::model {
namespace {

using V3 = std::array<double, 3>;
using Q4 = std::array<double, 4>;  // x y z w

// --- Ogre's Quaternion and Vector3 arithmetic, operation for operation ----------------------

// Quaternion::operator*(Quaternion) (Hamilton product), written with w first as Ogre does.
Q4 Mul(const Q4& a, const Q4& b) {
  const double ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const double bx = b[0], by = b[1], bz = b[2], bw = b[3];
  return {aw * bx + ax * bw + ay * bz - az * by, aw * by + ay * bw + az * bx - ax * bz,
          aw * bz + az * bw + ax * by - ay * bx, aw * bw - ax * bx - ay * by - az * bz};
}

double Dot(const Q4& a, const Q4& b) {
  return a[3] * b[3] + a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Quaternion::normalise: multiply by 1 / |q| (NaN for a zero quaternion, as in Ogre).
Q4 Normalise(const Q4& q) {
  const double factor = 1.0 / std::sqrt(q[3] * q[3] + q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  return {q[0] * factor, q[1] * factor, q[2] * factor, q[3] * factor};
}

// Quaternion::Inverse: conjugate / norm, the zero quaternion for a zero one.
Q4 Inverse(const Q4& q) {
  const double norm = q[3] * q[3] + q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
  if (!(norm > 0.0)) return {0, 0, 0, 0};
  const double inv = 1.0 / norm;
  return {-q[0] * inv, -q[1] * inv, -q[2] * inv, q[3] * inv};
}

// Quaternion::nlerp: p + t (q - p), with q negated first when shortest_path and p . q < 0,
// then normalised.
Q4 Nlerp(double t, const Q4& p, const Q4& q, bool shortest_path) {
  Q4 r;
  if (Dot(p, q) < 0.0 && shortest_path) {
    for (int i = 0; i < 4; ++i) r[i] = p[i] + t * (-q[i] - p[i]);
  } else {
    for (int i = 0; i < 4; ++i) r[i] = p[i] + t * (q[i] - p[i]);
  }
  return Normalise(r);
}

V3 Cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Quaternion::operator*(Vector3): v + 2w (q x v) + 2 (q x (q x v)) (nVidia's formula; exact
// rotation for unit q only, which is what Ogre computes for any q).
V3 Rotate(const Q4& q, const V3& v) {
  const V3 qv{q[0], q[1], q[2]};
  V3 uv = Cross(qv, v);
  V3 uuv = Cross(qv, uv);
  const double w2 = 2.0 * q[3];
  for (int i = 0; i < 3; ++i) {
    uv[i] *= w2;
    uuv[i] *= 2.0;
  }
  return {v[0] + uv[0] + uuv[0], v[1] + uv[1] + uuv[1], v[2] + uv[2] + uuv[2]};
}

V3 ToV3(const Vec3& v) { return {v[0], v[1], v[2]}; }
Q4 ToQ4(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }

// Animation::_getTimeIndex's wrap.
double WrapTime(double time, double length) {
  if (time > length && length > 0.0) return std::fmod(time, length);
  return time;
}

using Key = SkeletonPoser::Key;

Key ToKey(const BoneKeyframe& k) {
  Key key;
  key.time = k.time;
  key.rotation = ToQ4(k.rotation);
  key.translation = ToV3(k.translation);
  if (k.scale) key.scale = ToV3(*k.scale);
  return key;
}

// A track's keyframes in Ogre's order, with the handle it animates.
struct SortedTrack {
  std::uint16_t handle = 0;
  std::vector<Key> keys;
};

// NodeAnimationTrack::_applyBaseKeyFrame.
void Rebase(std::vector<Key>& keys, const Key& base) {
  const Q4 inverse = Inverse(base.rotation);
  const V3 inverse_scale{1.0 / base.scale[0], 1.0 / base.scale[1], 1.0 / base.scale[2]};
  for (Key& k : keys) {
    for (int i = 0; i < 3; ++i) k.translation[i] -= base.translation[i];
    k.rotation = Mul(inverse, k.rotation);
    for (int i = 0; i < 3; ++i) k.scale[i] *= inverse_scale[i];
  }
}

}  // namespace

std::vector<std::size_t> SortedKeyframes(const BoneTrack& track) {
  std::vector<std::size_t> order(track.keyframes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Ogre inserts each keyframe at the upper bound of its time: a stable sort.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return track.keyframes[a].time.value < track.keyframes[b].time.value;
  });
  return order;
}

SkeletonPoser::SkeletonPoser(const Skeleton& skeleton) {
  const std::size_t n = skeleton.bones.size();
  std::unordered_map<std::uint16_t, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index.emplace(skeleton.bones[i].handle, i);
  auto find = [&](std::uint16_t handle) -> int {
    auto it = index.find(handle);
    return it == index.end() ? -1 : static_cast<int>(it->second);
  };

  // Hierarchy: the first parent record of each child; self parents and unknown handles ignored.
  parent_.assign(n, -1);
  std::vector<bool> has_record(n, false);
  for (const BoneParent& p : skeleton.parents) {
    const int c = find(p.child), q = find(p.parent);
    if (c < 0 || q < 0 || c == q || has_record[static_cast<std::size_t>(c)]) continue;
    has_record[static_cast<std::size_t>(c)] = true;
    parent_[static_cast<std::size_t>(c)] = q;
  }
  // Depth-first from the roots; what is not reached hangs in a cycle: its first bone (in bone
  // order) becomes a root, which breaks the cycle.
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t i = 0; i < n; ++i)
    if (parent_[i] >= 0) children[static_cast<std::size_t>(parent_[i])].push_back(i);
  std::vector<bool> visited(n, false);
  order_.reserve(n);
  auto visit = [&](std::size_t root) {
    std::vector<std::size_t> stack{root};
    while (!stack.empty()) {
      const std::size_t b = stack.back();
      stack.pop_back();
      if (visited[b]) continue;
      visited[b] = true;
      order_.push_back(b);
      for (auto c = children[b].rbegin(); c != children[b].rend(); ++c)
        if (!visited[*c]) stack.push_back(*c);
    }
  };
  for (std::size_t i = 0; i < n; ++i)
    if (parent_[i] < 0) visit(i);
  for (std::size_t i = 0; i < n; ++i) {
    if (visited[i]) continue;
    if (parent_[i] >= 0) {
      auto& siblings = children[static_cast<std::size_t>(parent_[i])];
      siblings.erase(std::find(siblings.begin(), siblings.end(), i));
    }
    parent_[i] = -1;
    visit(i);
  }

  // Binding pose: Bone::setOrientation normalises; no scale means (1,1,1).
  binding_.local.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Bone& b = skeleton.bones[i];
    Transform& t = binding_.local[i];
    t.position = ToV3(b.position);
    t.orientation = Normalise(ToQ4(b.orientation));
    if (b.scale) t.scale = ToV3(*b.scale);
  }
  Derive(binding_);

  // Keyframes in Ogre's order, as stored; then the base keyframe rewrite of 5.4.
  std::vector<std::vector<SortedTrack>> sorted(skeleton.animations.size());
  for (std::size_t a = 0; a < skeleton.animations.size(); ++a) {
    for (const BoneTrack& track : skeleton.animations[a].tracks) {
      SortedTrack st;
      st.handle = track.bone;
      for (std::size_t k : SortedKeyframes(track)) st.keys.push_back(ToKey(track.keyframes[k]));
      sorted[a].push_back(std::move(st));
    }
  }
  std::unordered_map<std::string, std::size_t> by_name;
  for (std::size_t a = 0; a < skeleton.animations.size(); ++a)
    by_name.emplace(OgreName(skeleton.animations[a].name), a);

  animations_.resize(skeleton.animations.size());
  for (std::size_t a = 0; a < skeleton.animations.size(); ++a) {
    const SkeletonAnimation& anim = skeleton.animations[a];
    Animation& out = animations_[a];
    out.length = anim.length;
    int base = -1;  // index of the base animation, when there is a base info Ogre can use
    if (anim.base_info) {
      const std::string name = OgreName(anim.base_info->animation);
      if (name.empty()) {
        base = static_cast<int>(a);
      } else if (auto it = by_name.find(name); it != by_name.end()) {
        base = static_cast<int>(it->second);
      }
    }
    for (std::size_t t = 0; t < anim.tracks.size(); ++t) {
      const SortedTrack& st = sorted[a][t];
      const int bone = find(st.handle);
      if (bone < 0 || st.keys.empty()) continue;
      Track track{static_cast<std::size_t>(bone), st.keys};
      if (base >= 0) {
        const auto& base_tracks = sorted[static_cast<std::size_t>(base)];
        auto bt = std::find_if(base_tracks.begin(), base_tracks.end(),
                               [&](const SortedTrack& s) { return s.handle == st.handle; });
        if (bt != base_tracks.end() && !bt->keys.empty()) {
          const double base_length = skeleton.animations[static_cast<std::size_t>(base)].length;
          const double base_time = WrapTime(anim.base_info->time, base_length);
          Rebase(track.keys, Interpolate(bt->keys, base_length, base_time));
        }
      }
      out.tracks.push_back(std::move(track));
    }
  }
}

Key SkeletonPoser::Interpolate(const std::vector<Key>& keys, double length, double time) {
  // AnimationTrack::getKeyFramesAtTime.
  auto it = std::lower_bound(keys.begin(), keys.end(), time,
                             [](const Key& k, double t) { return k.time < t; });
  std::size_t i1, i2;
  double t2;
  if (it == keys.end()) {
    // Past the last keyframe: 1.12 interpolates towards the first, placed one length later.
    i2 = 0;
    t2 = length + keys.front().time;
    i1 = keys.size() - 1;
  } else {
    i2 = static_cast<std::size_t>(it - keys.begin());
    t2 = keys[i2].time;
    i1 = i2;
    if (i1 != 0 && time < keys[i1].time) --i1;
  }
  const double t1 = keys[i1].time;
  const double f = t1 == t2 ? 0.0 : (time - t1) / (t2 - t1);
  // NodeAnimationTrack::getInterpolatedKeyFrame (IM_LINEAR, RIM_LINEAR, shortest path).
  const Key& k1 = keys[i1];
  if (f == 0.0) return k1;
  const Key& k2 = keys[i2];
  Key r;
  r.time = time;
  r.rotation = Nlerp(f, k1.rotation, k2.rotation, true);
  for (int i = 0; i < 3; ++i) {
    r.translation[i] = k1.translation[i] + (k2.translation[i] - k1.translation[i]) * f;
    r.scale[i] = k1.scale[i] + (k2.scale[i] - k1.scale[i]) * f;
  }
  return r;
}

void SkeletonPoser::Derive(SkeletonPose& pose) const {
  // Node::_updateFromParent with orientation and scale inherited (Ogre's default).
  pose.derived.resize(pose.local.size());
  for (std::size_t i : order_) {
    const Transform& l = pose.local[i];
    Transform& d = pose.derived[i];
    if (parent_[i] < 0) {
      d = l;
      continue;
    }
    const Transform& p = pose.derived[static_cast<std::size_t>(parent_[i])];
    d.orientation = Mul(p.orientation, l.orientation);
    for (int k = 0; k < 3; ++k) d.scale[k] = p.scale[k] * l.scale[k];
    const V3 scaled{p.scale[0] * l.position[0], p.scale[1] * l.position[1],
                    p.scale[2] * l.position[2]};
    const V3 rotated = Rotate(p.orientation, scaled);
    for (int k = 0; k < 3; ++k) d.position[k] = rotated[k] + p.position[k];
  }
}

SkeletonPose SkeletonPoser::Pose(std::size_t animation, double time) const {
  if (animation >= animations_.size()) return binding_;
  const Animation& anim = animations_[animation];
  SkeletonPose pose;
  pose.local = binding_.local;  // Skeleton::reset
  const double t = WrapTime(time, anim.length);
  static const Q4 kIdentity{0, 0, 0, 1};
  for (const Track& track : anim.tracks) {
    // NodeAnimationTrack::applyToNode, weight 1, scale 1.
    const Key key = Interpolate(track.keys, anim.length, t);
    Transform& local = pose.local[track.bone];
    for (int i = 0; i < 3; ++i) local.position[i] += key.translation[i];  // Node::translate
    const Q4 r = Nlerp(1.0, kIdentity, key.rotation, true);
    local.orientation = Normalise(Mul(local.orientation, r));    // Node::rotate, TS_LOCAL
    for (int i = 0; i < 3; ++i) local.scale[i] *= key.scale[i];  // Node::scale
  }
  Derive(pose);
  return pose;
}

SkeletonPose BindingPose(const Skeleton& skeleton) { return SkeletonPoser(skeleton).Binding(); }

SkeletonPose AnimatedPose(const Skeleton& skeleton, std::size_t animation, double time) {
  return SkeletonPoser(skeleton).Pose(animation, time);
}

namespace {

void AddTimes(const SkeletonAnimation& animation, std::vector<double>& times) {
  if (std::isfinite(animation.length.value)) times.push_back(animation.length);
  for (const BoneTrack& track : animation.tracks)
    for (const BoneKeyframe& k : track.keyframes)
      if (std::isfinite(k.time.value)) times.push_back(k.time);
}

std::vector<double> WithMidpoints(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<double> out;
  out.reserve(times.size() * 2);
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0) {
      const double mid = times[i - 1] + (times[i] - times[i - 1]) / 2;
      if (mid > times[i - 1] && mid < times[i]) out.push_back(mid);
    }
    out.push_back(times[i]);
  }
  return out;
}

}  // namespace

std::vector<double> SampleTimes(const SkeletonAnimation& animation) {
  std::vector<double> times;
  AddTimes(animation, times);
  return WithMidpoints(std::move(times));
}

std::vector<double> SampleTimes(const SkeletonAnimation& a, const SkeletonAnimation& b) {
  std::vector<double> times;
  AddTimes(a, times);
  AddTimes(b, times);
  return WithMidpoints(std::move(times));
}

}  // namespace meshpress::model
