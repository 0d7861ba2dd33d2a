// SPDX-License-Identifier: GPL-3.0-or-later
// The Skeleton's order, names, counts and the whole-skeleton rules both readers apply.
#include "src/model/skeleton.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace meshpress::model {
namespace {

using Kind = SkeletonPlace::Kind;

bool Finite(const Float32* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i].value)) return false;
  return true;
}
template <std::size_t N>
bool Finite(const std::array<Float32, N>& v) {
  return Finite(v.data(), N);
}

// The length Ogre computes for a bone orientation (float, as it normalises at load).
float LengthSquared(const Quat& q) { return q[3] * q[3] + q[0] * q[0] + q[1] * q[1] + q[2] * q[2]; }

std::string Quoted(const std::string& raw) { return "'" + OgreName(raw) + "'"; }

class Checker {
 public:
  explicit Checker(const Skeleton& s) : s_(s) {}

  std::vector<SkeletonFinding> Run() {
    Bones();
    Parents();
    Animations();
    Links();
    if (s_.blend_mode && *s_.blend_mode > 1)
      Add(Severity::kWarning, {}, "blend_mode",
          "blend mode " + std::to_string(*s_.blend_mode) +
              " is neither 0 (average) nor 1 (cumulative); Ogre treats it as cumulative");
    return std::move(out_);
  }

 private:
  void Add(Severity severity, SkeletonPlace place, std::string part, std::string message) {
    out_.push_back({severity, place, std::move(part), std::move(message)});
  }
  std::string BoneName(std::uint16_t handle) const {
    int i = s_.BoneIndex(handle);
    return i < 0 ? "#" + std::to_string(handle)
                 : Quoted(s_.bones[static_cast<std::size_t>(i)].name);
  }

  void Bones() {
    std::unordered_set<std::uint16_t> handles;
    std::unordered_set<std::string> names;
    bool in_order = true;
    std::uint32_t largest = 0;
    std::size_t largest_at = 0;
    for (std::size_t i = 0; i < s_.bones.size(); ++i) {
      const Bone& b = s_.bones[i];
      const SkeletonPlace at{Kind::kBone, i};
      if (!handles.insert(b.handle).second)
        Add(Severity::kError, at, "bones",
            "bone " + Quoted(b.name) + " repeats handle " + std::to_string(b.handle));
      if (!names.insert(OgreName(b.name)).second)
        Add(Severity::kError, at, "bones", "two bones are named " + Quoted(b.name));
      if (b.handle != i) in_order = false;
      if (b.handle > largest || i == 0) {
        largest = b.handle;
        largest_at = i;
      }
      if (!Finite(b.position) || !Finite(b.orientation) || (b.scale && !Finite(*b.scale)))
        Add(Severity::kError, at, "bones", "bone " + Quoted(b.name) + " has a non-finite value");
      else if (LengthSquared(b.orientation) == 0)
        Add(Severity::kWarning, at, "bones",
            "bone " + Quoted(b.name) + " has a zero orientation (Ogre makes it NaN)");
      if (b.scale &&
          ((*b.scale)[0].value == 0 || (*b.scale)[1].value == 0 || (*b.scale)[2].value == 0))
        Add(Severity::kWarning, at, "bones",
            "bone " + Quoted(b.name) +
                " has a zero scale component (its inverse bind "
                "transform is singular)");
    }
    if (!s_.bones.empty() && largest + 1 != s_.bones.size() && handles.size() == s_.bones.size())
      Add(Severity::kError, {Kind::kBone, largest_at}, "bones",
          "bone handles are not 0.." + std::to_string(s_.bones.size() - 1) + " (largest " +
              std::to_string(largest) + "): Ogre crashes on a gap");
    else if (!in_order)
      Add(Severity::kWarning, {Kind::kSkeleton}, "bones",
          "bones are not stored in handle order (Ogre 1.12 accepts it, Ogre 14 and assimp refuse)");
    if (s_.bones.size() > kOgreMaxBones)
      Add(Severity::kWarning, {Kind::kSkeleton}, "bones",
          std::to_string(s_.bones.size()) + " bones: Ogre accepts at most 256");
  }

  void Parents() {
    parent_.clear();
    std::unordered_map<std::uint16_t, std::size_t> record;  // child -> its (first valid) record
    for (std::size_t i = 0; i < s_.parents.size(); ++i) {
      const BoneParent& p = s_.parents[i];
      const SkeletonPlace at{Kind::kParent, i};
      if (s_.BoneIndex(p.child) < 0 || s_.BoneIndex(p.parent) < 0) {
        Add(Severity::kError, at, "hierarchy",
            "parent record " + std::to_string(p.child) + " <- " + std::to_string(p.parent) +
                " names a bone that does not exist");
        continue;
      }
      if (p.child == p.parent) {
        Add(Severity::kError, at, "hierarchy", "bone " + BoneName(p.child) + " is its own parent");
        continue;
      }
      if (!parent_.emplace(p.child, p.parent).second) {
        Add(Severity::kError, at, "hierarchy",
            "bone " + BoneName(p.child) + " gets a second parent " + BoneName(p.parent));
        continue;
      }
      record.emplace(p.child, i);
    }
    // A cycle: walking up from a bone comes back to a bone of the same walk.
    std::unordered_map<std::uint16_t, int> state;  // 1 on the current walk, 2 done
    for (const auto& [start, unused] : parent_) {
      std::vector<std::uint16_t> walk;
      std::uint16_t h = start;
      bool cycle = false;
      while (true) {
        int& st = state[h];
        if (st == 2) break;
        if (st == 1) {
          cycle = true;
          break;
        }
        st = 1;
        walk.push_back(h);
        auto up = parent_.find(h);
        if (up == parent_.end()) break;
        h = up->second;
      }
      for (std::uint16_t w : walk) state[w] = 2;
      if (cycle) {
        Add(Severity::kError, {Kind::kParent, record.at(h)}, "hierarchy",
            "the parent records make a cycle through bone " + BoneName(h));
        return;
      }
    }
  }

  void Animations() {
    std::unordered_set<std::string> names;
    for (std::size_t a = 0; a < s_.animations.size(); ++a) {
      const SkeletonAnimation& anim = s_.animations[a];
      const SkeletonPlace at{Kind::kAnimation, a};
      const std::string what = "animation " + Quoted(anim.name);
      if (!names.insert(OgreName(anim.name)).second)
        Add(Severity::kError, at, "animations", "two animations are named " + Quoted(anim.name));
      if (!std::isfinite(anim.length.value) ||
          (anim.base_info && !std::isfinite(anim.base_info->time.value)))
        Add(Severity::kError, at, "animations", what + " has a non-finite length or base time");
      std::unordered_set<std::uint16_t> bones;
      bool unsorted = false, equal = false, outside = false, non_unit = false;
      for (std::size_t t = 0; t < anim.tracks.size(); ++t) {
        const BoneTrack& track = anim.tracks[t];
        const SkeletonPlace tat{Kind::kTrack, a, t};
        if (s_.BoneIndex(track.bone) < 0)
          Add(Severity::kError, tat, "animations",
              what + " has a track for bone handle " + std::to_string(track.bone) +
                  ", which does not exist");
        else if (!bones.insert(track.bone).second)
          Add(Severity::kError, tat, "animations",
              what + " has a second track for bone " + BoneName(track.bone));
        for (std::size_t k = 0; k < track.keyframes.size(); ++k) {
          const BoneKeyframe& key = track.keyframes[k];
          if (!std::isfinite(key.time.value) || !Finite(key.rotation) || !Finite(key.translation) ||
              (key.scale && !Finite(*key.scale))) {
            Add(Severity::kError, {Kind::kKeyframe, a, t, k}, "keyframes",
                what + ", bone " + BoneName(track.bone) + ": keyframe " + std::to_string(k) +
                    " has a non-finite value");
            continue;
          }
          if (k > 0) {
            const float prev = track.keyframes[k - 1].time.value;
            if (key.time.value < prev) unsorted = true;
            if (key.time.value == prev) equal = true;
          }
          if (key.time < 0 || key.time > anim.length) outside = true;
          if (std::abs(LengthSquared(key.rotation) - 1.0f) > 1e-3f) non_unit = true;
        }
      }
      if (unsorted)
        Add(Severity::kNote, at, "keyframes",
            what + " has keyframes out of time order (Ogre sorts them stably)");
      if (equal) Add(Severity::kNote, at, "keyframes", what + " has keyframes that share a time");
      if (outside)
        Add(Severity::kNote, at, "keyframes", what + " has keyframes before 0 or past its length");
      if (non_unit)
        Add(Severity::kNote, at, "keyframes",
            what + " has keyframe rotations that are not unit quaternions");
    }
  }

  void Links() {
    for (std::size_t i = 0; i < s_.links.size(); ++i)
      if (!std::isfinite(s_.links[i].scale.value))
        Add(Severity::kError, {Kind::kLink, i}, "links",
            "animation link " + Quoted(s_.links[i].skeleton) + " has a non-finite scale");
  }

  const Skeleton& s_;
  std::unordered_map<std::uint16_t, std::uint16_t> parent_;  // child -> parent, valid records
  std::vector<SkeletonFinding> out_;
};

}  // namespace

int Skeleton::BoneIndex(std::uint16_t handle) const {
  // Ogre's files store bones in handle order: try that first.
  if (handle < bones.size() && bones[handle].handle == handle) return handle;
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].handle == handle) return static_cast<int>(i);
  return -1;
}

std::string OgreName(const std::string& raw) {
  if (!raw.empty() && raw.back() == '\r') return raw.substr(0, raw.size() - 1);
  return raw;
}

std::vector<std::uint16_t> CanonicalSkeletonOrder(const Skeleton& skeleton) {
  std::vector<std::uint16_t> order;
  if (skeleton.blend_mode) order.push_back(kSkeletonBlendMode);
  order.insert(order.end(), skeleton.bones.size(), kSkeletonBone);
  order.insert(order.end(), skeleton.parents.size(), kSkeletonBoneParent);
  order.insert(order.end(), skeleton.animations.size(), kSkeletonAnimation);
  order.insert(order.end(), skeleton.links.size(), kSkeletonAnimationLink);
  order.insert(order.end(), skeleton.opaque_chunks.size(), kSkeletonOpaqueMarker);
  return order;
}

std::vector<SkeletonFinding> CheckSkeleton(const Skeleton& skeleton) {
  return Checker(skeleton).Run();
}

SkeletonStats ComputeStats(const Skeleton& skeleton) {
  SkeletonStats s;
  s.bones = skeleton.bones.size();
  s.roots = RootBones(skeleton).size();
  s.animations = skeleton.animations.size();
  for (const Bone& b : skeleton.bones) s.bone_scales += b.scale.has_value();
  for (const SkeletonAnimation& a : skeleton.animations) {
    s.tracks += a.tracks.size();
    for (const BoneTrack& t : a.tracks) {
      s.keyframes += t.keyframes.size();
      for (const BoneKeyframe& k : t.keyframes) s.keyframe_scales += k.scale.has_value();
    }
  }
  return s;
}

std::vector<std::uint16_t> RootBones(const Skeleton& skeleton) {
  std::unordered_set<std::uint16_t> children;
  for (const BoneParent& p : skeleton.parents) children.insert(p.child);
  std::vector<std::uint16_t> roots;
  for (const Bone& b : skeleton.bones)
    if (!children.contains(b.handle)) roots.push_back(b.handle);
  return roots;
}

}  // namespace meshpress::model
