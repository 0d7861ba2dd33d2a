// SPDX-License-Identifier: GPL-3.0-or-later
#include "src/model/material.h"

#include <cmath>
#include <initializer_list>

namespace meshpress::model {

std::optional<Material> BuiltInMaterial(const std::string& name) {
  if (name != "BaseWhite" && name != "BaseWhiteNoLighting") return std::nullopt;
  // Ogre's MaterialManager makes both in code: one technique, one default pass; the second
  // with lighting off.
  Material m;
  m.name = name;
  Pass& p = m.techniques.emplace_back().passes.emplace_back();
  p.lighting = name == "BaseWhite";
  return m;
}

namespace {

bool HasPrograms(const Technique& t) {
  for (const Pass& p : t.passes)
    if (!p.programs.empty()) return true;
  return false;
}

std::string Lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool IsOneOf(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (s == w) return true;
  return false;
}

// Section 9.7's unit names (lower case) of a shader pass.
TextureRole RoleByName(const std::string& unit_name) {
  const std::string n = Lower(unit_name);
  if (IsOneOf(n, {"albedo", "diffuse", "basecolor", "base_color", "colormap", "diffusemap"}))
    return TextureRole::kBaseColour;
  if (IsOneOf(n, {"normal", "normalmap", "bump", "nrm"})) return TextureRole::kNormal;
  if (IsOneOf(n, {"emissive", "emission", "glow", "illum"})) return TextureRole::kEmissive;
  if (IsOneOf(n, {"metalroughness", "metallicroughness", "orm"}))
    return TextureRole::kMetalRoughness;
  if (IsOneOf(n, {"ambientocclusion", "occlusion", "ao"})) return TextureRole::kOcclusion;
  if (n == "lightmap") return TextureRole::kDetail;
  return TextureRole::kOther;
}

}  // namespace

const Technique* ChosenTechnique(const Material& m) {
  const Technique* first = nullptr;
  for (const Technique& t : m.techniques) {
    if (t.scheme != "Default" || t.lod_index != 0) continue;
    if (first == nullptr) first = &t;
    if (!HasPrograms(t)) return t.passes.empty() ? nullptr : &t;
  }
  return first != nullptr && !first->passes.empty() ? first : nullptr;
}

std::array<float, 16> OgreTextureMatrix(const TextureUnit& u) {
  if (u.transform) return *u.transform;
  using M = std::array<float, 16>;
  auto mul = [](const M& a, const M& b) {
    M r{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) r[i * 4 + j] += a[i * 4 + k] * b[k * 4 + j];
    return r;
  };
  const M identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  M x = identity;
  if (u.scale[0] != 1 || u.scale[1] != 1) {
    x[0] = 1 / u.scale[0];
    x[5] = 1 / u.scale[1];
    x[3] = -0.5f * x[0] + 0.5f;
    x[7] = -0.5f * x[5] + 0.5f;
  }
  if (u.scroll[0] != 0 || u.scroll[1] != 0) {
    M t = identity;
    t[3] = u.scroll[0];
    t[7] = u.scroll[1];
    x = mul(t, x);
  }
  if (u.rotate != 0) {
    const float theta = u.rotate * static_cast<float>(3.14159265358979323846 / 180.0);
    const float c = std::cos(theta), s = std::sin(theta);
    M r = identity;
    r[0] = c;
    r[1] = -s;
    r[4] = s;
    r[5] = c;
    r[3] = 0.5f + (-0.5f * c - -0.5f * s);
    r[7] = 0.5f + (-0.5f * s + -0.5f * c);
    x = mul(r, x);
  }
  return x;
}

const char* TextureRoleName(TextureRole role) {
  switch (role) {
    case TextureRole::kBaseColour:
      return "base_colour";
    case TextureRole::kEmissive:
      return "emissive";
    case TextureRole::kNormal:
      return "normal";
    case TextureRole::kMetalRoughness:
      return "metal_roughness";
    case TextureRole::kOcclusion:
      return "occlusion";
    case TextureRole::kDetail:
      return "detail";
    case TextureRole::kEnvironment:
      return "environment";
    case TextureRole::kOther:
      return "other";
    case TextureRole::kNotATexture:
      return "not_a_texture";
  }
  return "other";
}

std::vector<TextureUse> TextureUses(const Pass& pass) {
  std::vector<TextureUse> uses;
  const bool shader = !pass.programs.empty();
  bool base = false, emissive = false;
  for (std::size_t i = 0; i < pass.units.size(); ++i) {
    const TextureUnit& u = pass.units[i];
    TextureUse use;
    use.texture = u.frames.empty() ? u.texture : u.frames[0];
    use.unit = i;
    use.tex_coord_set = u.tex_coord_set;
    bool rtss_normal = false;
    for (const ScriptProperty& r : u.rtss) rtss_normal |= r.name == "normal_map";
    const std::string& op = u.colour_op.empty() ? std::string() : u.colour_op[0];
    const bool texture_operand = u.colour_op.size() > 1 && u.colour_op[1] == "src_texture";
    if (use.texture.empty() || u.content_type != "named") {
      use.role = TextureRole::kNotATexture;
    } else if (rtss_normal) {
      use.role = TextureRole::kNormal;
    } else if (u.env_map != "off") {
      use.role = TextureRole::kEnvironment;
    } else if (shader) {
      use.role = RoleByName(u.name.empty() ? u.alias : u.name);
    } else if (texture_operand &&
               IsOneOf(op, {"modulate", "source1", "modulate_x2", "modulate_x4"})) {
      use.role = base ? TextureRole::kDetail : TextureRole::kBaseColour;
      base = true;
    } else if (texture_operand && IsOneOf(op, {"add", "add_signed", "add_smooth"}) && !emissive) {
      use.role = TextureRole::kEmissive;
      emissive = true;
    } else {
      use.role = TextureRole::kOther;
    }
    uses.push_back(std::move(use));
  }
  // RTSS: `lighting_stage metal_roughness texture TEX [occlusion]` and
  // `lighting_stage normal_map TEX` name textures of their own.
  for (const ScriptProperty& r : pass.rtss) {
    if (r.name != "lighting_stage" || r.values.size() < 2) continue;
    TextureUse use;
    if (r.values[0] == "metal_roughness" && r.values.size() >= 3 && r.values[1] == "texture") {
      use.role = TextureRole::kMetalRoughness;
      use.texture = r.values[2];
    } else if (r.values[0] == "normal_map") {
      use.role = TextureRole::kNormal;
      use.texture = r.values[1];
    } else {
      continue;
    }
    uses.push_back(std::move(use));
  }
  return uses;
}

}  // namespace meshpress::model
