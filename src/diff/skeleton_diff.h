// SPDX-License-Identifier: GPL-3.0-or-later
// Comparison of two skeletons (`meshpress diff A.skeleton B.skeleton`): what differs in their
// structure, and how far apart their bones are in model space when Ogre poses both.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "src/diff/structural_change.h"
#include "src/model/skeleton.h"

namespace meshpress::diff {

struct SkeletonDiffOptions {
  // Largest position deviation still "equivalent": absolute in model units, or relative to A's
  // extent when `relative` (the largest distance of a binding-pose bone from the origin, or 1
  // when that is 0).
  double tolerance = 1e-6;
  bool relative = true;
  double orientation_tolerance = 1e-6;  // radians
  double scale_tolerance = 1e-6;        // absolute, per derived scale component
};

// Where a largest deviation was found.
struct BoneDeviation {
  double value = 0;       // distance (model units), angle (radians) or scale difference
  std::string bone;       // Ogre name (model::OgreName); empty when nothing deviates
  bool binding = true;    // found in the binding pose (then `animation` is empty, `time` 0)
  std::string animation;  // Ogre name
  double time = 0;        // seconds, as given to Ogre (before its wrap)
};

struct SkeletonDiffReport {
  std::vector<StructuralChange> structure;
  // Largest deviations of the derived (model-space) transforms over every compared pose and
  // every bone present in both (matched by name): position distance, rotation angle between
  // the orientations (up to sign), largest difference of a derived scale component.
  BoneDeviation position, orientation, scale;
  double tolerance = 0;  // position, absolute, as applied
  double orientation_tolerance = 0;
  double scale_tolerance = 0;
  double extent = 0;        // of A (see SkeletonDiffOptions::tolerance)
  std::size_t samples = 0;  // poses compared: the binding pose and each (animation, time)
  bool equivalent = false;  // no significant structural change and every deviation within
                            // its tolerance
};

// Compares `a` with `b`.
//
// Structure. Bones are matched by Ogre name, animations by Ogre name, tracks of an animation
// by the name of the bone their handle names. Significant: a bone, animation, track or link in
// one only; a matched bone's handle or parent (by name); an animation's length; a track's
// keyframe count; an animation link's scale. Informational: version string, byte order, blend
// mode (presence and value), base infos, top-level chunk order, animation and track order,
// keyframe order and times (their effect is in the deviations), which bones and keyframes store
// a scale, unknown chunks.
//
// Deviations. Poses as model::SkeletonPoser computes them (Ogre 1.12's evaluation): the
// binding pose, then each animation of A that B also has, at every model::SampleTimes(a, b)
// (every keyframe time of either side, both lengths, and midway between consecutive ones).
// Samples are visited in that order (animations in A's file order, times ascending) and bones
// in A's hierarchy order (a parent before its descendants, SkeletonPoser::HierarchyOrder);
// a later sample replaces the recorded largest only when it is larger by more than a relative
// 1e-9, so the first place reaching a maximum is reported: a rotated bone is named itself, not
// one of its descendants (which share its orientation deviation). A value that is NaN on one
// side only counts as infinite.
//
// Cost: O((bones + tracks log keyframes) x samples), samples = 1 + the sum over matched
// animations of about twice their distinct keyframe times.
SkeletonDiffReport DiffSkeletons(const model::Skeleton& a, const model::Skeleton& b,
                                 const SkeletonDiffOptions& options);

}  // namespace meshpress::diff
