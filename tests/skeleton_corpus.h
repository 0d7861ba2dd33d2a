// SPDX-License-Identifier: GPL-3.0-or-later
// The skeletons of the corpus (../shared/corpus/ogre-media) with the facts the spec measured on
// them (ogre-skeleton-format.md 8.1), for every skeleton test program.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace meshpress::testing {

struct AnimationCounts {
  const char* name;
  std::size_t tracks, keyframes;
};

// ogre-skeleton-format.md 8.1.
struct CorpusSkeleton {
  const char* path;  // under corpus/ogre-media
  std::size_t bytes, bones;
  std::vector<std::string> roots;
  std::size_t animations, tracks, keyframes, bone_scales, keyframe_scales;
  std::vector<AnimationCounts> per_animation;
};

// The seven: the six of models/ and Sinbad's.
const std::vector<CorpusSkeleton>& CorpusSkeletons();
// Their paths under corpus/ogre-media, in the same order.
std::vector<std::string> CorpusSkeletonPaths();
// The bytes of one of them (a test failure, and no bytes, when it is missing).
std::vector<std::uint8_t> ReadCorpusSkeleton(const std::string& path);

}  // namespace meshpress::testing
