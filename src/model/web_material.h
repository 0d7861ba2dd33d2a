// SPDX-License-Identifier: GPL-3.0-or-later
// An Ogre material as a glTF 2.0 material says it (ogre-material-script.md section 9): the
// factors, alpha mode, sidedness, unlit flag, texture slots with their samplers and
// KHR_texture_transform, and a warning for each thing glTF cannot say.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/model/material.h"

namespace meshpress::model {

// glTF sampler enums (9.8).
struct WebSampler {
  int wrap_s = 10497;  // REPEAT
  int wrap_t = 10497;
  int min_filter = 9985;  // LINEAR_MIPMAP_NEAREST: Ogre's default, bilinear
  int mag_filter = 9729;  // LINEAR
  bool operator==(const WebSampler&) const = default;
};

// KHR_texture_transform: uv' = T(offset) R(rotation) S(scale) uv (9.6).
struct WebTextureTransform {
  std::array<double, 2> offset = {0, 0};
  double rotation = 0;  // radians
  std::array<double, 2> scale = {1, 1};
};

struct WebTextureRef {
  std::string texture;  // the name in the script (resolved to a file by the caller)
  // Its image in WebMaterials::images; npos: none (not found), the slot is not written.
  std::size_t image = static_cast<std::size_t>(-1);
  unsigned tex_coord = 0;
  WebSampler sampler;
  std::optional<WebTextureTransform> transform;  // none: identity
};

enum class AlphaMode : std::uint8_t { kOpaque, kMask, kBlend };

struct WebMaterial {
  std::string name;
  std::array<double, 4> base_colour = {1, 1, 1, 1};  // linear
  double metallic = 0;  // written explicitly: glTF's default, 1, is a metal
  double roughness = 1;
  std::array<double, 3> emissive = {0, 0, 0};  // linear, clamped to 0..1
  AlphaMode alpha_mode = AlphaMode::kOpaque;
  double alpha_cutoff = 0.5;
  bool double_sided = false;
  bool unlit = false;            // KHR_materials_unlit
  bool reverse_winding = false;  // cull_hardware anticlockwise: flip the primitives' triangles
  bool invisible = false;        // alpha_rejection always_fail: Ogre draws nothing
  bool vertex_colours = false;   // the pass tracks them: COLOR_0 belongs in the primitive
  // KHR_materials_specular of a lit fixed-function pass: factor 0 for a black specular.
  std::optional<double> specular_factor;
  std::optional<std::array<double, 3>> specular_colour;
  std::optional<WebTextureRef> base_colour_texture, emissive_texture, normal_texture,
      metal_roughness_texture, occlusion_texture;
};

// An image as a glTF file embeds it (PNG or JPEG bytes).
struct WebImage {
  std::string name;  // its file name, for the glTF image's name
  std::vector<std::uint8_t> bytes;
  std::string mime_type;  // image/png, image/jpeg
};

// What publish gives the glTF writer: a material per name the mesh uses, and the images
// their texture slots index (each image once, however many slots use it).
struct WebMaterials {
  std::vector<WebMaterial> materials;
  std::vector<WebImage> images;
  const WebMaterial* Find(const std::string& name) const {
    for (const WebMaterial& m : materials)
      if (m.name == name) return &m;
    return nullptr;
  }
};

// The glTF material of `material` (its ChosenTechnique's first pass). Every attribute glTF
// cannot say, or says only approximately, is a warning (part "materials") naming the
// material and the Ogre attribute, once per material. No technique with a pass: the default.
WebMaterial ToWebMaterial(const Material& material, Diagnostics& diag);

// What a material that is not defined, or has nothing to show, becomes (section 9, first
// paragraph): white, not metallic, rough.
WebMaterial DefaultWebMaterial(const std::string& name);

// Ogre's texture matrix (OgreTextureMatrix) as KHR_texture_transform; nullopt for the
// identity. `exact` is false for a matrix with shear, which the extension cannot hold (the
// nearest rotation and scale are given).
std::optional<WebTextureTransform> ToWebTransform(const TextureUnit& unit, bool& exact);

// sRGB-encoded to linear (9.3).
double SrgbToLinear(double c);

}  // namespace meshpress::model
