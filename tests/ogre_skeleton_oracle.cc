// SPDX-License-Identifier: GPL-3.0-or-later
// Test oracle: how Ogre 1.12 itself (OgreMain, no render system) poses a .skeleton.
//
// Usage: ogre_skeleton_oracle FILE.skeleton [QUERIES]
// Loads FILE with Ogre's SkeletonSerializer into a Skeleton of Ogre's SkeletonManager, then
// prints the binding pose and, for each line "TIME NAME" of QUERIES (TIME read as a double and
// given to Ogre as its float Real; NAME the rest of the line), the pose of that animation at
// that time with weight 1, as Ogre computes it: skeleton->reset(), animation->apply(skeleton,
// time), then every bone's _getDerivedPosition/_getDerivedOrientation/_getDerivedScale.
//
// Output (one record a line, fields separated by one space, floats as %.9g):
//   bones N
//   bone HANDLE PARENT NAME          (PARENT -1 for a root; NAME the rest of the line)
//   pose binding                      then N lines "HANDLE px py pz qx qy qz qw sx sy sz"
//   pose TIME NAME                    then N lines as above
// Exit 1 with a message on stderr when Ogre refuses the file or a query names no animation.
// Run only by the tests, in a subprocess (1.12 aborts or crashes on some damaged files).
#include <OgreAnimation.h>
#include <OgreBone.h>
#include <OgreDataStream.h>
#include <OgreException.h>
#include <OgreLogManager.h>
#include <OgreResourceGroupManager.h>
#include <OgreSkeleton.h>
#include <OgreSkeletonManager.h>
#include <OgreSkeletonSerializer.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace {

void PrintPose(Ogre::Skeleton& skeleton) {
  for (unsigned short h = 0; h < skeleton.getNumBones(); ++h) {
    Ogre::Bone* bone = skeleton.getBone(h);
    const Ogre::Vector3& p = bone->_getDerivedPosition();
    const Ogre::Quaternion& q = bone->_getDerivedOrientation();
    const Ogre::Vector3& s = bone->_getDerivedScale();
    std::printf("%u %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", unsigned{h}, double{p.x},
                double{p.y}, double{p.z}, double{q.x}, double{q.y}, double{q.z}, double{q.w},
                double{s.x}, double{s.y}, double{s.z});
  }
}

int Run(int argc, char** argv) {
  // Ogre's singletons, the least that SkeletonManager::create and importSkeleton need: a log
  // (no file, no console), the resource groups and the skeleton manager. No Root, no render
  // system: nothing here touches a GPU.
  auto log_manager = std::make_unique<Ogre::LogManager>();
  log_manager->createLog("oracle.log", true, false, true);
  auto groups = std::make_unique<Ogre::ResourceGroupManager>();
  auto skeletons = std::make_unique<Ogre::SkeletonManager>();

  std::ifstream file(argv[1], std::ios::binary);
  if (!file) {
    std::fprintf(stderr, "cannot open %s\n", argv[1]);
    return 1;
  }
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  Ogre::DataStreamPtr stream(new Ogre::MemoryDataStream(bytes.data(), bytes.size(), false));
  Ogre::SkeletonPtr skeleton = Ogre::SkeletonManager::getSingleton().create(
      "oracle", Ogre::ResourceGroupManager::DEFAULT_RESOURCE_GROUP_NAME);
  Ogre::SkeletonSerializer serializer;
  serializer.importSkeleton(stream, skeleton.get());

  std::printf("bones %u\n", unsigned{skeleton->getNumBones()});
  for (unsigned short h = 0; h < skeleton->getNumBones(); ++h) {
    Ogre::Bone* bone = skeleton->getBone(h);
    const Ogre::Node* parent = bone->getParent();
    int parent_handle = parent ? static_cast<const Ogre::Bone*>(parent)->getHandle() : -1;
    std::printf("bone %u %d %s\n", unsigned{h}, parent_handle, bone->getName().c_str());
  }
  skeleton->reset(true);
  std::printf("pose binding\n");
  PrintPose(*skeleton);

  if (argc < 3) return 0;
  std::ifstream queries(argv[2]);
  if (!queries) {
    std::fprintf(stderr, "cannot open %s\n", argv[2]);
    return 1;
  }
  std::string line;
  while (std::getline(queries, line)) {
    if (line.empty()) continue;
    std::size_t space = line.find(' ');
    if (space == std::string::npos) {
      std::fprintf(stderr, "bad query line: %s\n", line.c_str());
      return 1;
    }
    const double time = std::strtod(line.substr(0, space).c_str(), nullptr);
    const std::string name = line.substr(space + 1);
    if (!skeleton->hasAnimation(name)) {
      std::fprintf(stderr, "no animation %s\n", name.c_str());
      return 1;
    }
    Ogre::Animation* animation = skeleton->getAnimation(name);
    skeleton->reset(true);
    animation->apply(skeleton.get(), static_cast<Ogre::Real>(time));
    std::printf("pose %.9g %s\n", time, name.c_str());
    PrintPose(*skeleton);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: ogre_skeleton_oracle FILE.skeleton [QUERIES]\n");
    return 2;
  }
  try {
    return Run(argc, argv);
  } catch (const Ogre::Exception& e) {
    std::fprintf(stderr, "Ogre: %s\n", e.getFullDescription().c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
