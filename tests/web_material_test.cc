// SPDX-License-Identifier: GPL-3.0-or-later
// The Ogre -> glTF material mapping (ogre-material-script.md section 9), on materials read
// from small scripts: the spec's worked examples and table rows.
#include "src/model/web_material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formats/ogre_material/ogre_material.h"

namespace meshpress {
namespace {

model::Material One(const std::string& script) {
  Diagnostics diag;
  Result<std::vector<model::Material>> r = formats::ogre_material::ReadScript(
      std::vector<std::uint8_t>(script.begin(), script.end()), "t.material", diag);
  EXPECT_TRUE(r.ok() && r->size() == 1) << r.status().ToString();
  return r.ok() && !r->empty() ? r->front() : model::Material{};
}

model::WebMaterial Map(const std::string& pass_body, Diagnostics* out = nullptr) {
  Diagnostics diag;
  model::WebMaterial w = model::ToWebMaterial(
      One("material M { technique { pass {\n" + pass_body + "\n} } }\n"), diag);
  if (out != nullptr) *out = diag;
  return w;
}

bool Warned(const Diagnostics& d, const std::string& word) {
  for (const Warning& w : d.warnings())
    if (w.message.find(word) != std::string::npos) return true;
  return false;
}

TEST(WebMaterial, TheSpecsWorkedTransformExample) {
  const model::WebMaterial w =
      Map("texture_unit { texture a.png\n scale 2 4\n scroll 0.1 0.2\n rotate 30 }");
  ASSERT_TRUE(w.base_colour_texture && w.base_colour_texture->transform);
  const model::WebTextureTransform& t = *w.base_colour_texture->transform;
  EXPECT_NEAR(t.scale[0], 0.5, 1e-6);
  EXPECT_NEAR(t.scale[1], 0.25, 1e-6);
  EXPECT_NEAR(t.rotation, -0.5235988, 1e-6);
  EXPECT_NEAR(t.offset[0], 0.332596, 1e-6);
  EXPECT_NEAR(t.offset[1], 0.489952, 1e-6);
  // Recomposed, the glTF transform maps every point where Ogre's matrix does.
  const std::array<float, 16> m =
      model::OgreTextureMatrix(One("material M { technique { pass { texture_unit { texture "
                                   "a.png\n scale 2 4\n scroll 0.1 0.2\n rotate 30 } } } }")
                                   .techniques[0]
                                   .passes[0]
                                   .units[0]);
  for (double u : {0.0, 0.3, 1.0})
    for (double v : {0.0, 0.7, 1.0}) {
      const double c = std::cos(t.rotation), s = std::sin(t.rotation);
      const double x = t.scale[0] * u, y = t.scale[1] * v;
      EXPECT_NEAR(c * x + s * y + t.offset[0], m[0] * u + m[1] * v + m[3], 1e-6);
      EXPECT_NEAR(-s * x + c * y + t.offset[1], m[4] * u + m[5] * v + m[7], 1e-6);
    }
}

TEST(WebMaterial, TusksScaleIsTheInverseAboutTheCentre) {
  const model::WebMaterial w = Map("texture_unit { texture tusk.jpg\n scale 0.2 0.2 }");
  ASSERT_TRUE(w.base_colour_texture && w.base_colour_texture->transform);
  EXPECT_NEAR(w.base_colour_texture->transform->scale[0], 5, 1e-5);
  EXPECT_NEAR(w.base_colour_texture->transform->offset[0], -2, 1e-5);
  EXPECT_NEAR(w.base_colour_texture->transform->offset[1], -2, 1e-5);
  EXPECT_FALSE(Map("texture_unit { texture a.png }").base_colour_texture->transform);
}

TEST(WebMaterial, FixedFunctionColoursAreDecodedAndNotMetal) {
  const model::WebMaterial w = Map("diffuse 0.5 0.5 0.5 0.25\nspecular 0 0 0 1 50");
  EXPECT_NEAR(w.base_colour[0], 0.2140411, 1e-6);  // sRGB 0.5
  EXPECT_DOUBLE_EQ(w.base_colour[3], 0.25);        // alpha is not decoded
  EXPECT_EQ(w.metallic, 0);
  EXPECT_NEAR(w.roughness, 0.44, 0.005);  // shininess 50
  EXPECT_EQ(w.specular_factor, 0.0);      // black specular: no highlight
  EXPECT_NEAR(Map("specular 1 1 1 1 0").roughness, 1, 1e-9);
  EXPECT_NEAR(Map("specular 1 1 1 1 12.5").roughness, 0.61, 0.005);
  EXPECT_NEAR(Map("specular 1 1 1 1 128").roughness, 0.35, 0.005);
}

TEST(WebMaterial, RtssMetalRoughness) {
  model::WebMaterial w =
      Map("diffuse 0.8 0.8 0.8\nspecular 0.5 0.25 0 0 0\n"
          "rtshader_system { lighting_stage metal_roughness }");
  EXPECT_NEAR(w.base_colour[0], 0.8, 1e-6);  // linear already
  EXPECT_NEAR(w.roughness, 0.5, 1e-6);
  EXPECT_NEAR(w.metallic, 0.25, 1e-6);
  w =
      Map("texture_unit { texture albedo.jpg }\n"
          "rtshader_system { lighting_stage metal_roughness texture mr.png occlusion }");
  ASSERT_TRUE(w.metal_roughness_texture && w.occlusion_texture);
  EXPECT_EQ(w.metal_roughness_texture->texture, "mr.png");
  EXPECT_EQ(w.occlusion_texture->texture, "mr.png");
  EXPECT_EQ(w.metallic, 1);
  EXPECT_EQ(w.roughness, 1);
}

TEST(WebMaterial, AlphaModes) {
  EXPECT_EQ(Map("").alpha_mode, model::AlphaMode::kOpaque);
  EXPECT_EQ(Map("scene_blend alpha_blend").alpha_mode, model::AlphaMode::kBlend);
  model::WebMaterial w = Map("alpha_rejection greater_equal 128");
  EXPECT_EQ(w.alpha_mode, model::AlphaMode::kMask);
  EXPECT_DOUBLE_EQ(w.alpha_cutoff, 128 / 255.0);
  EXPECT_DOUBLE_EQ(Map("alpha_rejection greater 127").alpha_cutoff, 128 / 255.0);
  Diagnostics d;
  EXPECT_EQ(Map("alpha_rejection less 10", &d).alpha_mode, model::AlphaMode::kOpaque);
  EXPECT_TRUE(Warned(d, "inverted"));
  EXPECT_TRUE(Map("alpha_rejection always_fail").invisible);
  w = Map("scene_blend add", &d);
  EXPECT_EQ(w.alpha_mode, model::AlphaMode::kBlend);
  EXPECT_TRUE(w.unlit);
  EXPECT_EQ(Map("scene_blend modulate", &d).alpha_mode, model::AlphaMode::kOpaque);
  EXPECT_TRUE(Warned(d, "no glTF mode"));
  EXPECT_EQ(Map("scene_blend alpha_blend\nalpha_rejection greater 0", &d).alpha_mode,
            model::AlphaMode::kMask);
  EXPECT_TRUE(Warned(d, "soft edge"));
}

TEST(WebMaterial, UnlitCullingAndVertexColours) {
  model::WebMaterial w = Map("lighting off\ndiffuse 0.1 0.2 0.3\nemissive 1 0 0");
  EXPECT_TRUE(w.unlit);
  EXPECT_EQ(w.base_colour, (std::array<double, 4>{1, 1, 1, 1}));
  EXPECT_EQ(w.emissive, (std::array<double, 3>{0, 0, 0}));
  EXPECT_TRUE(Map("texture_unit { texture a.png\n colour_op replace }").unlit);
  EXPECT_TRUE(Map("cull_hardware none").double_sided);
  EXPECT_TRUE(Map("cull_hardware anticlockwise").reverse_winding);
  w = Map("diffuse vertexcolour");
  EXPECT_TRUE(w.vertex_colours);
  EXPECT_EQ(w.base_colour[0], 1);
}

TEST(WebMaterial, TextureRolesAndSamplers) {
  model::WebMaterial w =
      Map("emissive 0.5 0.5 0.5\ntexture_unit { texture base.png\n tex_address_mode clamp "
          "mirror\n filtering trilinear }\ntexture_unit { texture light.png\n tex_coord_set "
          "1 }\ntexture_unit { texture glow.png\n colour_op add }\ntexture_unit { texture "
          "env.png\n env_map spherical }");
  ASSERT_TRUE(w.base_colour_texture && w.emissive_texture && w.occlusion_texture);
  EXPECT_EQ(w.base_colour_texture->sampler.wrap_s, 33071);
  EXPECT_EQ(w.base_colour_texture->sampler.wrap_t, 33648);
  EXPECT_EQ(w.base_colour_texture->sampler.min_filter, 9987);
  EXPECT_EQ(w.emissive_texture->texture, "glow.png");
  EXPECT_EQ(w.emissive, (std::array<double, 3>{1, 1, 1}));  // an add unit is unscaled
  EXPECT_EQ(w.occlusion_texture->texture, "light.png");     // the lightmap (9.10 b)
  EXPECT_EQ(w.occlusion_texture->tex_coord, 1u);
  // An emissive colour and a base texture: the surface glows in the texture's colours.
  w = Map("emissive 1 1 1\ntexture_unit { texture base.png }");
  ASSERT_TRUE(w.emissive_texture);
  EXPECT_EQ(w.emissive_texture->texture, "base.png");
  EXPECT_EQ(Map("texture_unit { texture a.png 0\n filtering none }").base_colour_texture->sampler,
            (model::WebSampler{10497, 10497, 9728, 9728}));
}

TEST(WebMaterial, NoPassIsTheDefaultMaterial) {
  Diagnostics d;
  const model::WebMaterial w = model::ToWebMaterial(One("material E {}\n"), d);
  EXPECT_EQ(w.base_colour, (std::array<double, 4>{1, 1, 1, 1}));
  EXPECT_EQ(w.metallic, 0);
  EXPECT_EQ(w.roughness, 1);
  EXPECT_TRUE(Warned(d, "default"));
  EXPECT_TRUE(model::DefaultWebMaterial("BaseWhiteNoLighting").unlit);
}

}  // namespace
}  // namespace meshpress
