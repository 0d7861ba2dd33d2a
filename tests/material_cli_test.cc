// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress info X.material`: the text and JSON listing, and exit 2 with file:line:column
// for a malformed script.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formats/ogre_material/ogre_material.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

void Write(const std::filesystem::path& p, const std::string& text) {
  testing::WriteBytes(p, std::vector<std::uint8_t>(text.begin(), text.end()));
}

TEST(MaterialCli, InfoJsonListsWhatTheReaderReads) {
  const std::filesystem::path script =
      testing::CorpusDir() / "ogre-media/packs/Sinbad/Sinbad.material";
  testing::CommandResult r =
      testing::Run({testing::MeshpressBinary(), "info", script.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "ogre-material");
  Diagnostics diag;
  Result<std::vector<model::Material>> ours =
      formats::ogre_material::ReadScript(testing::ReadBytes(script), script.string(), diag);
  ASSERT_TRUE(ours.ok());
  ASSERT_EQ(j["materials"].size(), ours->size());
  for (std::size_t i = 0; i < ours->size(); ++i) {
    const nlohmann::json& m = j["materials"][i];
    const model::Material& o = (*ours)[i];
    EXPECT_EQ(m["name"], o.name);
    ASSERT_EQ(m["techniques"].size(), o.techniques.size());
    for (std::size_t t = 0; t < o.techniques.size(); ++t) {
      ASSERT_EQ(m["techniques"][t]["passes"].size(), o.techniques[t].passes.size());
      for (std::size_t p = 0; p < o.techniques[t].passes.size(); ++p) {
        const auto& units = m["techniques"][t]["passes"][p]["units"];
        ASSERT_EQ(units.size(), o.techniques[t].passes[p].units.size());
        for (std::size_t u = 0; u < units.size(); ++u)
          EXPECT_EQ(units[u]["texture"], o.techniques[t].passes[p].units[u].texture);
      }
    }
  }
  r = testing::Run({testing::MeshpressBinary(), "info", script.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("material 'Sinbad/Body'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("texture 'sinbad_body.tga'"), std::string::npos) << r.out;
}

TEST(MaterialCli, AMalformedScriptIsExit2WithFileLineAndColumn) {
  testing::TempDir dir;
  struct Case {
    const char* name;
    std::string text;
    std::string where;
  };
  const std::vector<Case> cases = {
      {"brace.material", "material A\n{\n}\n}\n", ":4:1"},
      {"quote.material", "material A\n{\n technique { pass { texture_unit { texture \"x.png\n",
       ":3:"},
      {"open.material", "material A\n{\n technique\n {\n", ":4:2"},
      {"set.material", "set $x\nmaterial A {}\n", ":1:1"},
      {"twice.material", "material A {}\nmaterial A {}\n", ":2:1"},
      {"cycle.material", "import * from cycle.material\nmaterial A {}\n", ":1:1"},
  };
  for (const Case& c : cases) {
    const std::filesystem::path p = dir / c.name;
    Write(p, c.text);
    testing::CommandResult r = testing::Run({testing::MeshpressBinary(), "info", p.string()});
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(p.string() + c.where), std::string::npos) << c.name << ": " << r.err;
  }
}

TEST(MaterialCli, AScriptIsNotAMeshForTheMeshCommands) {
  testing::TempDir dir;
  const std::filesystem::path p = dir / "a.material";
  Write(p, "material A {}\n");
  testing::CommandResult r =
      testing::Run({testing::MeshpressBinary(), "convert", p.string(), (dir / "a.mesh").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("material script"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "a.mesh"));
}

}  // namespace
}  // namespace meshpress
