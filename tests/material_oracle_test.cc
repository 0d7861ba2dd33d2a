// SPDX-License-Identifier: GPL-3.0-or-later
// Our material script reader against Ogre 1.12's own compiler (tests/ogre_material_oracle.cc,
// OgreMain in a subprocess): every material of every corpus script, and scripts made from
// the spec's quirks, must come out with the same techniques, passes, units and values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "formats/ogre_material/ogre_material.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;

std::string F(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

std::string Colour(const model::MaterialColour& c) {
  if (c.vertex) return "vertexcolour";
  return F(c.rgba[0]) + " " + F(c.rgba[1]) + " " + F(c.rgba[2]) + " " + F(c.rgba[3]);
}

// Our materials in the oracle's dump format (ogre_material_oracle.cc).
std::string Dump(const std::vector<model::Material>& materials) {
  std::ostringstream o;
  for (const model::Material& m : materials) {
    o << "material " << m.name << "\n";
    for (std::size_t t = 0; t < m.techniques.size(); ++t) {
      const model::Technique& tech = m.techniques[t];
      o << "technique " << t << " scheme " << tech.scheme << " lod_index " << tech.lod_index
        << " name" << (tech.name.empty() ? "" : " " + tech.name) << "\n";
      for (std::size_t p = 0; p < tech.passes.size(); ++p) {
        const model::Pass& pass = tech.passes[p];
        o << "pass " << p << " name" << (pass.name.empty() ? "" : " " + pass.name) << "\n";
        o << "ambient " << Colour(pass.ambient) << "\n";
        o << "diffuse " << Colour(pass.diffuse) << "\n";
        o << "specular " << Colour(pass.specular) << "\n";
        o << "emissive " << Colour(pass.emissive) << "\n";
        o << "shininess " << F(pass.shininess) << "\n";
        o << "scene_blend " << pass.scene_blend[0] << " " << pass.scene_blend[1] << "\n";
        if (pass.separate_alpha_blend && *pass.separate_alpha_blend != pass.scene_blend)
          o << "separate_alpha_blend " << (*pass.separate_alpha_blend)[0] << " "
            << (*pass.separate_alpha_blend)[1] << "\n";
        o << "depth_check " << (pass.depth_check ? "on" : "off") << "\n";
        o << "depth_write " << (pass.depth_write ? "on" : "off") << "\n";
        o << "depth_func " << pass.depth_func << "\n";
        o << "alpha_rejection " << pass.alpha_rejection << " "
          << static_cast<int>(pass.alpha_rejection_value) << "\n";
        o << "cull_hardware " << pass.cull_hardware << "\n";
        o << "cull_software " << pass.cull_software << "\n";
        o << "lighting " << (pass.lighting ? "on" : "off") << "\n";
        o << "shading " << pass.shading << "\n";
        o << "polygon_mode " << pass.polygon_mode << "\n";
        for (std::size_t i = 0; i < pass.units.size(); ++i) {
          const model::TextureUnit& u = pass.units[i];
          // Ogre 1.12 names an unnamed unit by its index, in hexadecimal ("a" is the 11th).
          char index[24];
          std::snprintf(index, sizeof index, "%zx", i);
          o << "unit " << i << " name " << (u.name.empty() ? index : u.name) << "\n";
          o << "texture" << (u.texture.empty() ? "" : " " + u.texture) << "\n";
          o << "texture_type " << u.texture_type << "\n";
          const std::size_t frames = u.frames.empty() ? 1 : u.frames.size();
          o << "frames " << frames << "\n";
          if (frames > 1)
            for (std::size_t f = 0; f < frames; ++f)
              o << "frame " << f << " " << u.frames[f] << "\n";
          o << "duration " << F(u.frame_duration) << "\n";
          o << "mipmaps " << (u.mipmaps ? std::to_string(*u.mipmaps) : "unlimited") << "\n";
          o << "gamma " << (u.gamma ? "on" : "off") << "\n";
          o << "content_type " << u.content_type << "\n";
          o << "tex_coord_set " << u.tex_coord_set << "\n";
          o << "address " << u.address[0] << " " << u.address[1] << " " << u.address[2] << "\n";
          o << "border " << F(u.border[0]) << " " << F(u.border[1]) << " " << F(u.border[2]) << " "
            << F(u.border[3]) << "\n";
          o << "filtering " << u.filtering[0] << " " << u.filtering[1] << " " << u.filtering[2]
            << "\n";
          o << "max_anisotropy " << u.max_anisotropy << "\n";
          o << "mipmap_bias " << F(u.mipmap_bias) << "\n";
          o << "colour_op_ex " << u.colour_op[0] << " " << u.colour_op[1] << " " << u.colour_op[2]
            << "\n";
          o << "alpha_op_ex " << u.alpha_op[0] << " " << u.alpha_op[1] << " " << u.alpha_op[2]
            << "\n";
          o << "env_map " << u.env_map << "\n";
          o << "scroll " << F(u.scroll[0]) << " " << F(u.scroll[1]) << "\n";
          o << "scale " << F(u.scale[0]) << " " << F(u.scale[1]) << "\n";
          o << "rotate " << F(u.rotate) << "\n";
          o << "transform";
          for (float v : model::OgreTextureMatrix(u)) o << " " << F(v);
          o << "\n";
        }
      }
    }
    o << "end\n";
  }
  return o.str();
}

std::vector<std::string> Lines(const std::string& text, bool oracle) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (oracle && (line.starts_with("log ") || line.starts_with("effect "))) continue;
    // A colour_op_ex / alpha_op_ex line: the operation and sources (manual values aside).
    if (line.starts_with("colour_op_ex ") || line.starts_with("alpha_op_ex ")) {
      std::istringstream w(line);
      std::string a, b, c, d;
      w >> a >> b >> c >> d;
      line = a + " " + b + " " + c + " " + d;
    }
    out.push_back(line);
  }
  return out;
}

// Numbers equal within 1e-6 (the texture matrix is computed in another order), words equal.
bool SameLine(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::istringstream x(a), y(b);
  std::string p, q;
  while (true) {
    const bool more_x = static_cast<bool>(x >> p), more_y = static_cast<bool>(y >> q);
    if (more_x != more_y) return false;
    if (!more_x) return true;
    if (p == q) continue;
    char* ep = nullptr;
    char* eq = nullptr;
    const double u = std::strtod(p.c_str(), &ep), v = std::strtod(q.c_str(), &eq);
    if (*ep != 0 || *eq != 0 || std::abs(u - v) > 1e-6 * std::max(1.0, std::abs(u))) return false;
  }
}

struct Comparison {
  bool ogre_threw = false;
  std::string ogre_output;
  Result<std::vector<model::Material>> ours = Status(ErrorCode::kProcessing, "not read");
  std::string first_difference;  // "" when equal
};

Comparison Compare(const fs::path& script) {
  Comparison c;
  testing::CommandResult r = testing::Run({MESHPRESS_OGRE_MATERIAL_ORACLE, script.string()});
  c.ogre_threw = r.exit_code == 1;
  c.ogre_output = r.out;
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << script << ": " << r.err;
  const std::vector<std::uint8_t> bytes = testing::ReadBytes(script);
  formats::ogre_material::ScriptReadOptions options;
  options.open = [&](const std::string& name) -> Result<std::vector<std::uint8_t>> {
    const fs::path p = script.parent_path() / name;
    if (!fs::exists(p)) return Status(ErrorCode::kIoError, "not found");
    return testing::ReadBytes(p);
  };
  Diagnostics diag;
  c.ours = formats::ogre_material::ReadScript(bytes, script.filename().string(), diag, options);
  if (!c.ours.ok() || c.ogre_threw) return c;
  const std::vector<std::string> theirs = Lines(r.out, true);
  const std::vector<std::string> mine = Lines(Dump(*c.ours), false);
  std::string material;
  for (std::size_t i = 0; i < std::max(theirs.size(), mine.size()); ++i) {
    const std::string t = i < theirs.size() ? theirs[i] : "(nothing)";
    const std::string m = i < mine.size() ? mine[i] : "(nothing)";
    if (t.starts_with("material ")) material = t;
    // Ogre's cube textures get a generated name.
    if (t.starts_with("texture CubeTex_") && m.starts_with("texture")) continue;
    if (!SameLine(t, m)) {
      c.first_difference =
          material + ", line " + std::to_string(i + 1) + ": Ogre '" + t + "', ours '" + m + "'";
      break;
    }
  }
  return c;
}

bool HaveOracle() { return std::string(MESHPRESS_OGRE_MATERIAL_ORACLE).size() > 0; }

TEST(MaterialOracle, EveryCorpusScriptReadsAsOgreCompilesIt) {
  if (!HaveOracle()) GTEST_SKIP() << "no Ogre (libogre-1.12-dev): no oracle";
  std::vector<fs::path> scripts;
  for (const char* dir : {"ogre-media/materials/scripts", "ogre-media/packs"})
    for (const auto& e : fs::recursive_directory_iterator(testing::CorpusDir() / dir))
      if (e.path().extension() == ".material") scripts.push_back(e.path());
  std::sort(scripts.begin(), scripts.end());
  ASSERT_GE(scripts.size(), 50u);
  std::size_t materials = 0;
  for (const fs::path& s : scripts) {
    Comparison c = Compare(s);
    ASSERT_TRUE(c.ours.ok()) << s << ": " << c.ours.status().ToString();
    EXPECT_FALSE(c.ogre_threw) << s << ": " << c.ogre_output;
    EXPECT_EQ(c.first_difference, "") << s;
    materials += c.ours->size();
  }
  EXPECT_GT(materials, 250u);  // 279 in the corpus of 2026-12: the comparison covers them
}

// Scripts made of the spec's quirks (sections 1-3, 6, 7): each compiled by Ogre and by us.
TEST(MaterialOracle, SpecQuirksReadAsOgreCompilesThem) {
  if (!HaveOracle()) GTEST_SKIP() << "no Ogre (libogre-1.12-dev): no oracle";
  const std::map<std::string, std::string> scripts = {
      {"glued_colon",
       "material Base { technique { pass { diffuse 1 0 0 } } }\n"
       "material D :Base\n{\n}\nmaterial E:Base {}\nmaterial F : Base {}\n"},
      {"comments",
       "material M { technique { pass {\n diffuse 1 1 1//note\n"
       " ambient 0.5 0.5 0.5 /* x */\n /*/ specular 1 1 1 1 */\n"
       " texture_unit { texture foo//bar.png }\n} } }\n"},
      {"block_comment_joins",
       "material M { technique { pass {\n diffuse 0.5 0.5 0.5 /* x\n"
       "*/ ambient 0 0 0\n} } }\n"},
      {"quotes",
       "material \"1 - Default\" { technique { pass { texture_unit { texture "
       "\"my file.png\" } texture_unit { texture \"C:\\t\\w.png\" } } } }\n"},
      {"unquoted_path",
       "material M { technique { pass { texture_unit { texture C:\\t\\w.png } "
       "} } }\n"},
      {"one_line_block",
       "material M { technique { pass {\n texture_unit { texture a.png "
       "colour_op add }\n texture_unit { texture b.png }\n} } }\n"},
      {"specular",
       "material M { technique {\n pass { specular 0.64 0.64 0.64 32 0 }\n"
       " pass { specular 0.1 0.2 0.3 12.5 }\n pass { specular 1 1 1 }\n"
       " pass { specular vertexcolour 7 }\n} }\n"},
      {"blend",
       "material M { technique {\n pass { scene_blend alpha_blend }\n"
       " pass { scene_blend add }\n pass { scene_blend modulate }\n"
       " pass { scene_blend colour_blend }\n pass { scene_blend one_minus_dest_alpha "
       "src_colour }\n pass { separate_scene_blend add alpha_blend }\n"
       " pass { alpha_rejection greater 300 }\n pass { alpha_rejection greater_equal "
       "128 cull_hardware none }\n pass {\n cull_hardware anticlockwise\n lighting "
       "off\n depth_write off\n depth_check off\n depth_func greater\n shading flat\n"
       " polygon_mode wireframe\n }\n} }\n"},
      {"numbers",
       "material M { technique { pass {\n diffuse 0,5 0,5 0,5\n ambient 1.0f 0.5 "
       "1\n texture_unit { tex_coord_set 010 }\n texture_unit { tex_coord_set 0x3 "
       "}\n texture_unit { tex_coord_set 08 }\n lighting 1\n} } }\n"},
      {"variables",
       "set $c \"1 0 0 0.5\"\nmaterial M { set $t tex.png\n technique { pass {\n"
       " diffuse $c\n texture_unit { texture $t }\n texture_unit { texture "
       "$nothere }\n} } }\n"},
      {"inheritance",
       "abstract material Base {\n technique {\n  pass Main {\n   diffuse 0.2 0.3 0.4\n"
       "   texture_unit Diffuse { texture base.png scale 2 2 scroll 0.5 0.5 }\n"
       "   texture_unit { texture detail.png }\n  }\n }\n}\n"
       "material NamedOverride : Base { technique { pass Main { texture_unit Diffuse {\n"
       " texture mine.png\n } } } }\n"
       "material Unnamed : Base { technique { pass { diffuse 1 1 1 } } }\n"
       "material ByOrder : Base { technique { pass Main { texture_unit { colour_op add }\n"
       " texture_unit { texture extra.png } texture_unit { texture extra2.png } } } }\n"
       "material Later : After {}\nmaterial After { technique { pass { lighting off } } }\n"
       "material Missing : Nowhere { technique { pass { diffuse 1 0 0 } } }\n"
       "material Two : After Base {}\n"},
      {"wildcard",
       "material Base { technique { pass A { diffuse 1 0 0 } pass B { diffuse 0 1 "
       "0 } } }\nmaterial D : Base { technique { pass * { lighting off } } }\n"},
      {"aliases",
       "material Base { technique { pass { texture_unit { texture_alias DiffuseMap "
       "texture a.png } texture_unit Named { texture b.png } } } }\n"
       "material D : Base { set_texture_alias DiffuseMap c.png set_texture_alias "
       "Named d.png }\n"},
      {"units",
       "material M { technique { pass {\n"
       " texture_unit { texture sky.dds cubic }\n texture_unit { texture x.png 0 gamma "
       "}\n texture_unit { anim_texture flame.jpg 3 1.5 }\n texture_unit { "
       "anim_texture a.png b.png c.png 2 }\n texture_unit {\n  texture t.png\n  "
       "tex_address_mode clamp\n }\n texture_unit {\n  tex_address_mode mirror "
       "border\n  filtering trilinear\n }\n texture_unit {\n  filtering none\n  "
       "tex_address_mode wrap clamp mirror\n  max_anisotropy 8\n }\n texture_unit {\n "
       " filtering anisotropic\n  colour_op replace\n }\n texture_unit {\n  filtering "
       "point linear none\n  colour_op alpha_blend\n  env_map spherical\n }\n "
       "texture_unit {\n  colour_op_ex add_signed src_current src_texture\n  "
       "alpha_op_ex source1 src_diffuse src_current\n }\n texture_unit {\n  scale 2 4\n "
       " scroll 0.1 0.2\n  rotate 30\n }\n texture_unit { scale 0.2 0.2 }\n "
       "texture_unit { content_type shadow tex_border_colour 1 0 0 }\n} } }\n"},
  };
  testing::TempDir dir;
  for (const auto& [name, text] : scripts) {
    const fs::path p = dir / (name + ".material");
    testing::WriteBytes(p, std::vector<std::uint8_t>(text.begin(), text.end()));
    Comparison c = Compare(p);
    ASSERT_TRUE(c.ours.ok()) << name << ": " << c.ours.status().ToString();
    ASSERT_FALSE(c.ogre_threw) << name << ": " << c.ogre_output;
    EXPECT_EQ(c.first_difference, "") << name << "\n" << c.ogre_output;
  }
}

}  // namespace
}  // namespace meshpress
