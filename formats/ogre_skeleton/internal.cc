// SPDX-License-Identifier: GPL-3.0-or-later
// Chunk names, version strings and the top-level ids of the .skeleton format.
#include "formats/ogre_skeleton/internal.h"

#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/model/skeleton.h"

namespace meshpress::formats::ogre_skeleton {

std::string_view ChunkName(std::uint16_t id) {
  switch (id) {
    case model::kSkeletonHeader:
      return "SKELETON_HEADER";
    case model::kSkeletonBlendMode:
      return "SKELETON_BLENDMODE";
    case model::kSkeletonBone:
      return "SKELETON_BONE";
    case model::kSkeletonBoneParent:
      return "SKELETON_BONE_PARENT";
    case model::kSkeletonAnimation:
      return "SKELETON_ANIMATION";
    case model::kSkeletonAnimationBaseInfo:
      return "SKELETON_ANIMATION_BASEINFO";
    case model::kSkeletonAnimationTrack:
      return "SKELETON_ANIMATION_TRACK";
    case model::kSkeletonAnimationKeyframe:
      return "SKELETON_ANIMATION_TRACK_KEYFRAME";
    case model::kSkeletonAnimationLink:
      return "SKELETON_ANIMATION_LINK";
    default:
      return "";
  }
}

const char* FindVersionByHeader(std::string_view raw) {
  if (raw.ends_with('\r')) raw.remove_suffix(1);
  if (raw == model::kSkeletonVersion110) return model::kSkeletonVersion110;
  if (raw == model::kSkeletonVersion180) return model::kSkeletonVersion180;
  return nullptr;
}

const char* FindVersionByName(std::string_view name) {
  if (name == "1.8" || name == "1.80" || name == model::kSkeletonVersion180)
    return model::kSkeletonVersion180;
  if (name == "1.0" || name == "1.1" || name == "1.10" || name == model::kSkeletonVersion110)
    return model::kSkeletonVersion110;
  return nullptr;
}

bool IsTopLevelId(std::uint16_t id) {
  return id == model::kSkeletonBlendMode || id == model::kSkeletonBone ||
         id == model::kSkeletonBoneParent || id == model::kSkeletonAnimation ||
         id == model::kSkeletonAnimationLink;
}

}  // namespace meshpress::formats::ogre_skeleton
