// SPDX-License-Identifier: GPL-3.0-or-later
// A mesh's materials and textures found as Ogre's resource locations find them, on the
// sample media laid out as Ogre's samples are (models/, materials/scripts, materials/textures,
// self-contained packs): the spec's inventory (ogre-material-script.md section 15) of the 30
// meshes is 20 with textured materials whose files are all there, 6 untextured (5 of them
// Ogre's built-in BaseWhite) and 4 naming a material no script defines.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;

nlohmann::json Info(const fs::path& mesh, testing::CommandResult* out = nullptr) {
  const fs::path media = testing::CorpusDir() / "ogre-media";
  testing::CommandResult r =
      testing::Run({testing::MeshpressBinary(), "info", mesh.string(), "--json", "--materials",
                    (media / "materials/scripts").string(), "--textures",
                    (media / "materials/textures").string()});
  EXPECT_EQ(r.exit_code, 0) << mesh << ": " << r.err;
  if (out != nullptr) *out = r;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(MaterialResolution, TheSampleMeshesResolveAsTheSpecsInventory) {
  const fs::path media = testing::CorpusDir() / "ogre-media";
  std::vector<fs::path> meshes;
  for (const auto& e : fs::directory_iterator(media / "models"))
    if (e.path().extension() == ".mesh") meshes.push_back(e.path());
  meshes.push_back(media / "packs/Sinbad/Sinbad.mesh");
  meshes.push_back(media / "packs/Sinbad/Sword.mesh");
  meshes.push_back(media / "packs/DamagedHelmet/DamagedHelmet.mesh");
  ASSERT_EQ(meshes.size(), 30u);
  std::set<std::string> undefined, base_white, textured, untextured;
  for (const fs::path& m : meshes) {
    testing::CommandResult r;
    const nlohmann::json j = Info(m, &r);
    const std::string stem = m.stem().string();
    bool any_texture = false, any_undefined = false;
    for (const nlohmann::json& mat : j["materials"]) {
      if (mat["defined_in"].is_null()) {
        any_undefined = true;
        EXPECT_NE(r.err.find("'" + mat["name"].get<std::string>() + "' is defined by no script"),
                  std::string::npos)
            << stem << ": " << r.err;
      } else if (mat["defined_in"] == "built-in") {
        base_white.insert(stem);
      }
      for (const nlohmann::json& t : mat["textures"]) {
        any_texture = true;
        EXPECT_TRUE(t["found"].get<bool>()) << stem << ": " << t.dump();
        if (t["found"].get<bool>()) {
          EXPECT_TRUE(fs::exists(t["file"].get<std::string>()));
        }
      }
    }
    if (any_undefined)
      undefined.insert(stem);
    else if (any_texture)
      textured.insert(stem);
    else
      untextured.insert(stem);
  }
  EXPECT_EQ(undefined, (std::set<std::string>{"athene", "geosphere4500", "geosphere8000", "lego"}));
  EXPECT_EQ(base_white,
            (std::set<std::string>{"column", "cornell", "cube", "sphere", "uv_sphere"}));
  EXPECT_EQ(textured.size(), 20u);
  EXPECT_EQ(untextured.size(), 6u);
}

// The roles of the spec's useful cases (section 15).
TEST(MaterialResolution, TextureRolesOfTheUsefulCases) {
  const fs::path media = testing::CorpusDir() / "ogre-media";
  auto roles = [&](const fs::path& mesh) {
    std::multiset<std::string> out;
    const nlohmann::json info = Info(mesh);  // kept: the loop runs over a part of it
    for (const nlohmann::json& m : info["materials"])
      for (const nlohmann::json& t : m["textures"])
        out.insert(t["role"].get<std::string>() + " " + t["name"].get<std::string>());
    return out;
  };
  EXPECT_EQ(roles(media / "packs/DamagedHelmet/DamagedHelmet.mesh"),
            (std::multiset<std::string>{
                "base_colour Default_albedo.jpg", "emissive Default_emissive.jpg",
                "metal_roughness Default_metalRoughness.jpg", "normal Default_normal.jpg"}));
  const std::multiset<std::string> ogrehead = roles(media / "models/ogrehead.mesh");
  EXPECT_EQ(ogrehead.count("environment spheremap.png"), 1u);  // Ogre/Earring's env map
  const std::multiset<std::string> bath = roles(media / "packs/fresneldemo/RomanBathLower.mesh");
  EXPECT_EQ(bath.count("detail RomanBathLightingMap.dds"), 2u);  // lightmaps on UV set 1
  for (const std::string& r : roles(media / "packs/Sinbad/Sinbad.mesh"))
    EXPECT_TRUE(r.ends_with(".tga")) << r;
}

TEST(MaterialResolution, NamesFoundByTheLenientRulesAreNoted) {
  testing::TempDir dir;
  const fs::path media = testing::CorpusDir() / "ogre-media";
  fs::copy_file(media / "models/ogrehead.mesh", dir / "head.mesh");
  // The script under another letter case of its textures' names, the texture as PNG where
  // the script says JPEG.
  const std::string script =
      "material Ogre/Skin { technique { pass { texture_unit { texture greenskin.JPG } } } }\n"
      "material Ogre/Tusks { technique { pass { texture_unit { texture tusk.png } } } }\n";
  testing::WriteBytes(dir / "head.material",
                      std::vector<std::uint8_t>(script.begin(), script.end()));
  fs::copy_file(media / "materials/textures/GreenSkin.jpg", dir / "GreenSkin.jpg");
  fs::copy_file(media / "materials/textures/tusk.jpg", dir / "tusk.jpg");
  testing::CommandResult r =
      testing::Run({testing::MeshpressBinary(), "info", (dir / "head.mesh").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::map<std::string, std::string> files;
  for (const nlohmann::json& m : j["materials"])
    for (const nlohmann::json& t : m["textures"])
      if (t["found"].get<bool>())
        files[t["name"]] = fs::path(t["file"].get<std::string>()).filename();
  EXPECT_EQ(files["greenskin.JPG"], "GreenSkin.jpg");
  EXPECT_EQ(files["tusk.png"], "tusk.jpg");
  EXPECT_NE(r.err.find("another image type"), std::string::npos) << r.err;
  // Ogre/Eyes and Ogre/Earring are in no script here: warned, and --strict refuses nothing
  // for info (it writes nothing), but the warning says what the output would show.
  EXPECT_NE(r.err.find("'Ogre/Eyes' is defined by no script"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace meshpress
