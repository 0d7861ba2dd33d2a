// SPDX-License-Identifier: GPL-3.0-or-later
// `publish` of textured sample meshes: every texture a material's chosen pass names is in the
// .glb, PNG and JPEG byte for byte, the others (TGA, DDS) as PNG of the same pixels, each
// file once; the materials' texture slots point at them; the Khronos validator accepts the
// file (when node and tools/viewer's gltf-validator are installed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "formats/image/image.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;

struct Glb {
  nlohmann::json doc;
  std::vector<std::uint8_t> bin;
};

std::uint32_t U32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

Glb ReadGlb(const fs::path& p) {
  const std::vector<std::uint8_t> b = testing::ReadBytes(p);
  Glb g;
  const std::uint32_t json_len = U32(b, 12);
  g.doc = nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + json_len);
  const std::size_t bin_at = 20 + json_len;
  if (bin_at + 8 <= b.size()) g.bin.assign(b.begin() + bin_at + 8, b.end());
  return g;
}

std::vector<std::uint8_t> ImageBytes(const Glb& g, std::size_t image) {
  const nlohmann::json& view =
      g.doc["bufferViews"][g.doc["images"][image]["bufferView"].get<std::size_t>()];
  const std::size_t at = view.value("byteOffset", 0), n = view["byteLength"];
  return {g.bin.begin() + static_cast<std::ptrdiff_t>(at),
          g.bin.begin() + static_cast<std::ptrdiff_t>(at + n)};
}

formats::image::Pixels Pixels(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  Diagnostics d;
  Result<formats::image::Pixels> p = formats::image::Decode(bytes, name, d);
  EXPECT_TRUE(p.ok()) << name << ": " << p.status().ToString();
  return p.ok() ? *p : formats::image::Pixels{};
}

TEST(MaterialPublish, TexturedSampleMeshesCarryTheirTextures) {
  const fs::path media = testing::CorpusDir() / "ogre-media";
  testing::TempDir dir;
  struct Case {
    fs::path mesh;
    std::size_t images;  // distinct texture files its materials use
  };
  const std::vector<Case> cases = {
      {media / "packs/Sinbad/Sinbad.mesh", 3},                // TGA
      {media / "models/ogrehead.mesh", 2},                    // JPEG, an env map left out
      {media / "packs/DamagedHelmet/DamagedHelmet.mesh", 4},  // PBR: base, MR, normal, emissive
      // Unlit: its DDS lightmaps cannot be occlusion (spec 9.11), so only the JPEG bases.
      {media / "packs/fresneldemo/RomanBathLower.mesh", 2},
      {media / "models/spine.mesh", 1},  // DDS (DXT5)
  };
  std::vector<std::string> outputs;
  for (const Case& c : cases) {
    const fs::path out = dir / (c.mesh.stem().string() + ".glb");
    testing::CommandResult r =
        testing::Run({testing::MeshpressBinary(), "publish", c.mesh.string(), out.string(),
                      "--materials", (media / "materials/scripts").string(), "--textures",
                      (media / "materials/textures").string()});
    ASSERT_EQ(r.exit_code, 0) << c.mesh << ": " << r.err;
    outputs.push_back(out.string());
    // The files the materials resolved to, by file name (what the glTF image is named).
    testing::CommandResult info =
        testing::Run({testing::MeshpressBinary(), "info", c.mesh.string(), "--json", "--materials",
                      (media / "materials/scripts").string(), "--textures",
                      (media / "materials/textures").string()});
    ASSERT_EQ(info.exit_code, 0) << info.err;
    std::map<std::string, fs::path> files;
    const nlohmann::json resolved = nlohmann::json::parse(info.out);  // the loop is over a part
    for (const auto& m : resolved["materials"])
      for (const auto& t : m["textures"])
        if (t["found"].get<bool>() && t["role"] != "environment" && t["role"] != "other")
          files[fs::path(t["file"].get<std::string>()).filename().string()] =
              t["file"].get<std::string>();
    const Glb g = ReadGlb(out);
    ASSERT_TRUE(g.doc.contains("images")) << c.mesh;
    EXPECT_EQ(g.doc["images"].size(), c.images) << c.mesh;
    EXPECT_GE(files.size(), c.images) << c.mesh;
    // Each embedded image is one of those files (Draco names no image: matched by content),
    // each file once: PNG and JPEG byte for byte, the others as PNG of the same pixels.
    std::set<std::string> matched;
    for (std::size_t i = 0; i < g.doc["images"].size(); ++i) {
      const std::vector<std::uint8_t> embedded = ImageBytes(g, i);
      const std::string mime = g.doc["images"][i]["mimeType"];
      std::string match;
      for (const auto& [name, file] : files) {
        const std::vector<std::uint8_t> source = testing::ReadBytes(file);
        const formats::image::ImageType type = formats::image::Sniff(source, name);
        const bool web =
            type == formats::image::ImageType::kPng || type == formats::image::ImageType::kJpeg;
        if (web ? embedded == source
                : mime == "image/png" && Pixels(embedded, "x.png") == Pixels(source, name)) {
          match = name;
          break;
        }
      }
      EXPECT_FALSE(match.empty()) << c.mesh << ": image " << i << " (" << mime
                                  << ") is none of its textures";
      EXPECT_TRUE(matched.insert(match).second) << c.mesh << ": " << match << " twice";
    }
    // Every texture slot of every material points at an image.
    for (const auto& m : g.doc["materials"]) {
      std::vector<const nlohmann::json*> slots;
      if (m.contains("pbrMetallicRoughness")) {
        const auto& pbr = m["pbrMetallicRoughness"];
        for (const char* k : {"baseColorTexture", "metallicRoughnessTexture"})
          if (pbr.contains(k)) slots.push_back(&pbr[k]);
      }
      for (const char* k : {"normalTexture", "occlusionTexture", "emissiveTexture"})
        if (m.contains(k)) slots.push_back(&m[k]);
      for (const nlohmann::json* s : slots) {
        const std::size_t t = (*s)["index"];
        ASSERT_LT(t, g.doc["textures"].size());
        EXPECT_LT(g.doc["textures"][t]["source"].get<std::size_t>(), g.doc["images"].size());
      }
    }
  }
  const fs::path validator = fs::path(MESHPRESS_SOURCE_DIR) / "tests/browser/validate.mjs";
  const fs::path modules =
      fs::path(MESHPRESS_SOURCE_DIR) / "tools/viewer/node_modules/gltf-validator";
  if (!testing::HaveProgram("node") || !fs::exists(modules)) {
    GTEST_SKIP() << "no node or gltf-validator (tools/install-deps.sh): not validated";
  }
  std::vector<std::string> argv = {"node", validator.string(), "--min-files",
                                   std::to_string(outputs.size())};
  argv.insert(argv.end(), outputs.begin(), outputs.end());
  testing::CommandResult v = testing::Run(argv);
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
}

}  // namespace
}  // namespace meshpress
