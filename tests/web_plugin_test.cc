// SPDX-License-Identifier: GPL-3.0-or-later
// The web plug-in module (formats/web_plugin.h): the registry loads it only for .drc/.glb,
// it refuses a loader of another build, and a missing module is a clear error.
#include "formats/web_plugin.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "formats/ogre_binary/ogre_binary.h"
#include "samples/sample_meshes.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;

// Writes the sample box as a .mesh into `dir` and gives its path.
std::string SampleMesh(const testing::TempDir& dir) {
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> bytes =
      formats::ogre_binary::Write(samples::GridBox(1, 2, 3, 2), {}, diag);
  EXPECT_TRUE(bytes.ok()) << bytes.status().ToString();
  const std::string path = (dir / "box.mesh").string();
  testing::WriteBytes(path, bytes.ok() ? *bytes : std::vector<std::uint8_t>{});
  return path;
}

// The tool run with LD_DEBUG=libs (the dynamic loader names each library it loads, on
// standard error) and `env` set.
testing::CommandResult RunTracingLibraries(std::vector<std::string> args,
                                           std::vector<std::string> env = {}) {
  std::vector<std::string> argv = {"/usr/bin/env", "LD_DEBUG=libs"};
  argv.insert(argv.end(), env.begin(), env.end());
  argv.push_back(testing::MeshpressBinary());
  argv.insert(argv.end(), args.begin(), args.end());
  return testing::Run(argv);
}

bool LoadedDraco(const testing::CommandResult& r) {
  return r.err.find("libdraco.so") != std::string::npos;
}

TEST(WebPlugin, OnlyJobsOnDrcOrGlbLoadLibdraco) {
  testing::TempDir dir;
  const std::string mesh = SampleMesh(dir);
  testing::CommandResult xml =
      RunTracingLibraries({"convert", mesh, (dir / "box.mesh.xml").string()});
  ASSERT_EQ(xml.exit_code, 0) << xml.err;
  EXPECT_FALSE(LoadedDraco(xml));
  EXPECT_EQ(xml.err.find("meshpress_web.so"), std::string::npos);

  testing::CommandResult glb = RunTracingLibraries({"publish", mesh, (dir / "box.glb").string()});
  ASSERT_EQ(glb.exit_code, 0) << glb.err;
  EXPECT_TRUE(LoadedDraco(glb));
  // The probe needs no module: info on a .glb loads it to read, not to recognise.
  testing::CommandResult drc = RunTracingLibraries({"convert", mesh, (dir / "box.drc").string()});
  ASSERT_EQ(drc.exit_code, 0) << drc.err;
  EXPECT_TRUE(LoadedDraco(drc));
}

TEST(WebPlugin, AMissingModuleIsAnErrorNamingWhereItWasLookedFor) {
  testing::TempDir dir;
  const std::string mesh = SampleMesh(dir);
  const std::string missing = (dir / "nowhere" / "meshpress_web.so").string();
  const fs::path out = dir / "box.glb";
  testing::CommandResult r =
      testing::Run({"/usr/bin/env", "MESHPRESS_WEB_PLUGIN=" + missing, testing::MeshpressBinary(),
                    "publish", mesh, out.string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("cannot load the web plug-in"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // Jobs without web formats do not need it.
  r = testing::Run({"/usr/bin/env", "MESHPRESS_WEB_PLUGIN=" + missing, testing::MeshpressBinary(),
                    "convert", mesh, (dir / "box.mesh.xml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(WebPlugin, TheModuleRefusesAnotherBuildsKey) {
  void* handle = ::dlopen(MESHPRESS_WEB_MODULE, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << ::dlerror();
  auto entry =
      reinterpret_cast<formats::web::EntryPoint>(::dlsym(handle, formats::web::kEntryPoint));
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry(nullptr), nullptr);
  EXPECT_EQ(entry("web-plugin-1 another build"), nullptr);
  const formats::web::Plugin* plugin = entry(formats::web::AbiKey().c_str());
  ASSERT_NE(plugin, nullptr);
  EXPECT_NE(plugin->read_glb, nullptr);
  EXPECT_NE(plugin->write_drc, nullptr);
  // The loader of this program finds the build tree's module by itself.
  Result<const formats::web::Plugin*> loaded = formats::web::Load();
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(*loaded, plugin);  // the same module: dlopen gives the loaded one
}

}  // namespace
}  // namespace meshpress
