// SPDX-License-Identifier: GPL-3.0-or-later
// The corpus skeletons and the spec's table of them.
#include "tests/skeleton_corpus.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_util.h"

namespace meshpress::testing {

const std::vector<CorpusSkeleton>& CorpusSkeletons() {
  static const std::vector<CorpusSkeleton> kCorpus = {
      {"models/ninja.skeleton",
       74585,
       28,
       {"Joint1"},
       20,
       560,
       1796,
       0,
       0,
       {{"Attack1", 28, 89},  {"Attack2", 28, 85},   {"Attack3", 28, 80},      {"Backflip", 28, 96},
        {"Block", 28, 31},    {"Climb", 28, 75},     {"Crouch", 28, 131},      {"Death1", 28, 66},
        {"Death2", 28, 79},   {"HighJump", 28, 175}, {"Idle1", 28, 113},       {"Idle2", 28, 74},
        {"Idle3", 28, 81},    {"Jump", 28, 85},      {"JumpNoHeight", 28, 87}, {"Kick", 28, 119},
        {"SideKick", 28, 88}, {"Spin", 28, 80},      {"Stealth", 28, 64},      {"Walk", 28, 98}}},
      {"models/robot.skeleton",
       18984,
       18,
       {"Joint1"},
       5,
       90,
       453,
       0,
       0,
       {{"Die", 18, 50},
        {"Idle", 18, 126},
        {"Shoot", 18, 90},
        {"Slump", 18, 25},
        {"Walk", 18, 162}}},
      {"models/jaiqua.skeleton",
       134164,
       38,
       {"Jaiqua_Mod"},
       5,
       99,
       3453,
       0,
       0,
       {{"Run", 20, 119},
        {"Sneak", 20, 1300},
        {"Stagger", 19, 1349},
        {"Turn", 20, 520},
        {"Walk", 20, 165}}},
      {"models/fish.skeleton", 672, 5, {"Bone01"}, 1, 5, 9, 0, 0, {{"swim", 5, 9}}},
      {"models/penguin.skeleton",
       9788,
       24,
       {"lower_torso", "left_thigh", "right_thigh"},
       1,
       22,
       215,
       0,
       0,
       {{"amuse", 22, 215}}},
      {"models/spine.mesh.skeleton", 11737, 3, {"RootBone"}, 1, 3, 303, 1, 0, {{"Walk", 3, 303}}},
      {"packs/Sinbad/Sinbad.skeleton",
       369567,
       69,
       {"Root"},
       13,
       292,
       9254,
       0,
       948,
       {{"Dance", 61, 2318},
        {"DrawSwords", 21, 175},
        {"HandsClosed", 30, 30},
        {"HandsRelaxed", 8, 8},
        {"IdleBase", 7, 1377},
        {"IdleTop", 19, 3382},
        {"JumpEnd", 28, 167},
        {"JumpLoop", 27, 660},
        {"JumpStart", 28, 168},
        {"RunBase", 12, 187},
        {"RunTop", 11, 197},
        {"SliceHorizontal", 20, 292},
        {"SliceVertical", 20, 293}}},
  };
  return kCorpus;
}

std::vector<std::string> CorpusSkeletonPaths() {
  std::vector<std::string> paths;
  for (const CorpusSkeleton& c : CorpusSkeletons()) paths.emplace_back(c.path);
  return paths;
}

std::vector<std::uint8_t> ReadCorpusSkeleton(const std::string& path) {
  const std::filesystem::path p = CorpusFile("ogre-media", path);
  if (std::filesystem::exists(p)) return ReadBytes(p);
  ADD_FAILURE() << "corpus skeleton missing: " << p;
  return {};
}

}  // namespace meshpress::testing
