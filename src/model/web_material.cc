// SPDX-License-Identifier: GPL-3.0-or-later
#include "src/model/web_material.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace meshpress::model {
namespace {

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

bool IsPbr(const Pass& p) {
  for (const ScriptProperty& r : p.rtss)
    if (r.name == "lighting_stage" && !r.values.empty() && r.values[0] == "metal_roughness")
      return true;
  return false;
}

// The RTSS metal-roughness property (`lighting_stage metal_roughness texture T [occlusion]`).
const ScriptProperty* MetalRoughnessProperty(const Pass& p) {
  for (const ScriptProperty& r : p.rtss)
    if (r.name == "lighting_stage" && r.values.size() >= 3 && r.values[0] == "metal_roughness" &&
        r.values[1] == "texture")
      return &r;
  return nullptr;
}

int Wrap(const std::string& mode) {
  if (mode == "clamp" || mode == "border") return 33071;  // CLAMP_TO_EDGE
  if (mode == "mirror") return 33648;                     // MIRRORED_REPEAT
  return 10497;                                           // REPEAT
}

// Section 9.8's table.
WebSampler SamplerOf(const TextureUnit& u) {
  WebSampler s;
  s.wrap_s = Wrap(u.address[0]);
  s.wrap_t = Wrap(u.address[1]);
  const std::string& min = u.filtering[0];
  const std::string& mag = u.filtering[1];
  const std::string& mip = u.filtering[2];
  const bool linear_min = min == "linear" || min == "anisotropic";
  const bool no_mips = mip == "none" || (u.mipmaps && *u.mipmaps == 0);
  if (no_mips)
    s.min_filter = linear_min ? 9729 : 9728;
  else if (mip == "point")
    s.min_filter = linear_min ? 9985 : 9984;
  else
    s.min_filter = linear_min ? 9987 : 9986;
  s.mag_filter = (mag == "linear" || mag == "anisotropic") ? 9729 : 9728;
  return s;
}

class Mapper {
 public:
  Mapper(const Material& m, Diagnostics& diag) : m_(m), diag_(diag) {}

  WebMaterial Run() {
    const Technique* t = ChosenTechnique(m_);
    if (t == nullptr) {
      Warn("technique",
           "no technique with a pass (scheme Default, lod 0): the default "
           "(white) material");
      return DefaultWebMaterial(m_.name);
    }
    if (t->passes.size() > 1)
      Warn("passes", std::to_string(t->passes.size() - 1) +
                         " further passes are dropped (glTF draws one material per primitive)");
    const Pass& p = t->passes[0];
    WebMaterial w;
    w.name = m_.name;
    const bool pbr = IsPbr(p);
    const std::vector<TextureUse> uses = TextureUses(p);
    if (!p.programs.empty())
      Warn("programs", "shader programs: texture roles are guessed from unit names");

    // Unlit: lighting off, or a first unit that replaces the lit colour (9.11).
    const bool replace_first = !p.units.empty() && !p.units[0].colour_op.empty() &&
                               p.units[0].colour_op[0] == "source1" &&
                               p.units[0].colour_op[1] == "src_texture";
    w.unlit = !p.lighting || replace_first;

    // Colours (9.3): fixed-function values are sRGB-encoded, RTSS PBR ones linear, and so
    // are those of a pass whose base texture is flagged gamma.
    const TextureUnit* base_unit = nullptr;
    for (const TextureUse& u : uses)
      if (u.role == TextureRole::kBaseColour && u.unit < p.units.size()) {
        base_unit = &p.units[u.unit];
        break;
      }
    const bool linear = pbr || (base_unit != nullptr && base_unit->gamma);
    auto decode = [&](float c) { return linear ? double{c} : SrgbToLinear(c); };

    if (w.unlit) {
      w.base_colour = {1, 1, 1, 1};
      w.vertex_colours = p.ambient.vertex || p.diffuse.vertex;
    } else if (p.diffuse.vertex) {
      w.base_colour = {1, 1, 1, 1};
      w.vertex_colours = true;
    } else {
      for (int i = 0; i < 3; ++i) w.base_colour[i] = Clamp01(decode(p.diffuse.rgba[i]));
      w.base_colour[3] = Clamp01(p.diffuse.rgba[3]);
    }
    if (!w.unlit && (p.specular.vertex || p.emissive.vertex))
      Warn("vertexcolour", "specular or emissive vertexcolour has no glTF equivalent");

    // Metal and roughness (9.1).
    const ScriptProperty* mr = MetalRoughnessProperty(p);
    if (pbr && mr != nullptr) {
      w.metallic = 1;
      w.roughness = 1;
    } else if (pbr) {
      w.roughness = Clamp01(p.specular.rgba[0]);
      w.metallic = Clamp01(p.specular.rgba[1]);
    } else {
      w.metallic = 0;
      w.roughness = std::pow(2.0 / (std::max(0.0f, p.shininess) + 2.0), 0.25);
      if (!w.unlit) {
        const bool black =
            p.specular.rgba[0] == 0 && p.specular.rgba[1] == 0 && p.specular.rgba[2] == 0;
        w.specular_factor = black ? 0.0 : 1.0;
        if (!black)
          w.specular_colour = std::array<double, 3>{Clamp01(decode(p.specular.rgba[0])),
                                                    Clamp01(decode(p.specular.rgba[1])),
                                                    Clamp01(decode(p.specular.rgba[2]))};
      }
    }

    // Textures by role (9.2, 9.7, 9.10).
    for (const TextureUse& u : uses) {
      const TextureUnit* unit = u.unit < p.units.size() ? &p.units[u.unit] : nullptr;
      switch (u.role) {
        case TextureRole::kBaseColour:
          if (!w.base_colour_texture) w.base_colour_texture = Ref(u, unit);
          break;
        case TextureRole::kEmissive:
          if (!w.emissive_texture) w.emissive_texture = Ref(u, unit);
          break;
        case TextureRole::kNormal:
          if (!w.normal_texture) w.normal_texture = Ref(u, unit);
          break;
        case TextureRole::kMetalRoughness:
          if (!w.metal_roughness_texture) w.metal_roughness_texture = Ref(u, unit);
          break;
        case TextureRole::kOcclusion:
          if (!w.occlusion_texture) w.occlusion_texture = Ref(u, unit);
          break;
        case TextureRole::kDetail:
          // A lightmap or detail map (9.10 (b)): baked shadows survive as occlusion of a lit
          // material; an unlit one has no occlusion in three.js.
          if (!w.unlit && !w.occlusion_texture) {
            w.occlusion_texture = Ref(u, unit);
            Warn("detail", "the second modulating texture '" + u.texture +
                               "' (a lightmap?) becomes the occlusion texture: approximate");
          } else {
            Warn("detail", "the second modulating texture '" + u.texture + "' is dropped");
          }
          break;
        case TextureRole::kEnvironment:
          Warn("env_map", "the reflection texture '" + u.texture + "' is dropped");
          break;
        case TextureRole::kOther:
          Warn("colour_op", "texture '" + u.texture +
                                "': its blend (or its shader role) has no glTF equivalent: "
                                "dropped");
          break;
        case TextureRole::kNotATexture:
          break;
      }
    }
    if (mr != nullptr && mr->values.size() >= 4 &&
        std::find(mr->values.begin() + 3, mr->values.end(), "occlusion") != mr->values.end() &&
        !w.occlusion_texture)
      w.occlusion_texture = w.metal_roughness_texture;

    // Emissive (9.3): lit FFP colour under the base texture glows in its colours.
    if (!w.unlit) {
      std::array<double, 3> e{};
      bool any = false, over = false;
      for (int i = 0; i < 3; ++i) {
        e[i] = decode(p.emissive.rgba[i]);
        any |= e[i] > 0;
        over |= e[i] > 1;
      }
      if (over) Warn("emissive", "emissive above 1 is clamped");
      if (w.emissive_texture) {
        if (any)
          Warn("emissive", "both an emissive colour and an added texture: the texture is kept");
        w.emissive = {1, 1, 1};
      } else if (any) {
        for (int i = 0; i < 3; ++i) w.emissive[i] = Clamp01(e[i]);
        if (w.base_colour_texture && !pbr) w.emissive_texture = w.base_colour_texture;
      }
    } else if (w.emissive_texture) {
      Warn("emissive", "an unlit material shows no emissive texture: dropped");
      w.emissive_texture.reset();
    }

    Alpha(p, w);

    // Culling (9.5).
    if (p.cull_hardware == "none") w.double_sided = true;
    if (p.cull_hardware == "anticlockwise") w.reverse_winding = true;

    // What has no glTF field (9.1's last paragraph), when not at Ogre's default.
    if (!p.depth_check) Warn("depth_check", "depth_check off");
    if (!p.depth_write && w.alpha_mode != AlphaMode::kBlend) Warn("depth_write", "depth_write off");
    if (p.depth_func != "less_equal") Warn("depth_func", "depth_func " + p.depth_func);
    if (p.polygon_mode != "solid") Warn("polygon_mode", "polygon_mode " + p.polygon_mode);
    if (p.shading == "flat") Warn("shading", "shading flat");
    for (const TextureUnit& u : p.units) {
      if (u.frames.size() > 1) Warn("anim_texture", "anim_texture: only its first frame is shown");
      if (!u.animations.empty())
        Warn("texture_animation", "scroll_anim/rotate_anim/wave_xform: the animation is lost");
      if (u.texture_type != "2d" && !u.texture.empty())
        Warn("texture_type", "a " + u.texture_type + " texture cannot be shown");
      if (u.alpha_op[0] != "modulate" || u.alpha_op[1] != "src_texture")
        Warn("alpha_op_ex", "alpha_op_ex " + u.alpha_op[0]);
    }
    return w;
  }

 private:
  void Warn(const std::string& attribute, const std::string& what) {
    if (!warned_.insert(attribute).second) return;
    diag_.Warn("materials", "material '" + m_.name + "': " + what);
  }

  WebTextureRef Ref(const TextureUse& use, const TextureUnit* unit) {
    WebTextureRef r;
    r.texture = use.texture;
    r.tex_coord = use.tex_coord_set;
    if (unit == nullptr) return r;  // named by an RTSS property: Ogre's default sampler
    r.sampler = SamplerOf(*unit);
    if (unit->address[0] == "border" || unit->address[1] == "border")
      Warn("tex_border_colour", "border addressing becomes clamping (no border colour)");
    if (unit->max_anisotropy != 1) Warn("max_anisotropy", "max_anisotropy has no glTF field");
    bool exact = true;
    if (unit->scale[0] == 0 || unit->scale[1] == 0) {
      Warn("scale", "texture scale 0: the transform is dropped");
    } else {
      r.transform = ToWebTransform(*unit, exact);
      if (!exact) Warn("transform", "a sheared texture transform: the nearest one is used");
    }
    return r;
  }

  // Section 9.4.
  void Alpha(const Pass& p, WebMaterial& w) {
    const std::string& src = p.scene_blend[0];
    const std::string& dst = p.scene_blend[1];
    const bool opaque_blend = src == "one" && dst == "zero";
    const bool alpha_blend = src == "src_alpha" && dst == "one_minus_src_alpha";
    const std::string& f = p.alpha_rejection;
    const unsigned v = p.alpha_rejection_value;
    bool mask = false;
    if (f == "greater_equal") {
      mask = true;
      w.alpha_cutoff = v / 255.0;
    } else if (f == "greater") {
      mask = true;
      w.alpha_cutoff = std::min(255u, v + 1) / 255.0;
    } else if (f == "always_fail") {
      w.invisible = true;
      Warn("alpha_rejection", "alpha_rejection always_fail: Ogre draws nothing");
    } else if (f != "always_pass") {
      Warn("alpha_rejection", "alpha_rejection " + f + " (an inverted test) cannot be said");
    }
    if (mask) {
      w.alpha_mode = AlphaMode::kMask;
      if (!opaque_blend) Warn("scene_blend", "alpha test and blending: the soft edge is lost");
      return;
    }
    if (opaque_blend) return;
    if (alpha_blend) {
      w.alpha_mode = AlphaMode::kBlend;
    } else if (src == "one" && dst == "one_minus_src_alpha") {
      w.alpha_mode = AlphaMode::kBlend;
      Warn("scene_blend", "premultiplied alpha blending: edges differ");
    } else if ((src == "one" || src == "src_alpha") && dst == "one") {
      w.alpha_mode = AlphaMode::kBlend;
      w.unlit = true;
      Warn("scene_blend", "additive blending has no glTF mode: an unlit blended material");
    } else {
      Warn("scene_blend", "scene_blend " + src + " " + dst + " has no glTF mode: opaque");
    }
  }

  const Material& m_;
  Diagnostics& diag_;
  std::set<std::string> warned_;
};

}  // namespace

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

WebMaterial DefaultWebMaterial(const std::string& name) {
  WebMaterial w;
  w.name = name;
  w.unlit = name == "BaseWhiteNoLighting";
  return w;
}

std::optional<WebTextureTransform> ToWebTransform(const TextureUnit& unit, bool& exact) {
  exact = true;
  const std::array<float, 16> m = OgreTextureMatrix(unit);
  const double l00 = m[0], l01 = m[1], l10 = m[4], l11 = m[5];
  WebTextureTransform t;
  t.offset = {m[3], m[7]};
  const double det = l00 * l11 - l01 * l10;
  t.scale = {std::hypot(l00, l10), std::copysign(std::hypot(l01, l11), det)};
  t.rotation = -std::atan2(l10, l00);
  // Columns orthogonal: an exact rotation and scale.
  exact = std::abs(l00 * l01 + l10 * l11) <= 1e-6 * std::max(1.0, std::abs(det));
  const bool identity =
      t.offset[0] == 0 && t.offset[1] == 0 && t.rotation == 0 && t.scale[0] == 1 && t.scale[1] == 1;
  if (identity) return std::nullopt;
  return t;
}

WebMaterial ToWebMaterial(const Material& material, Diagnostics& diag) {
  return Mapper(material, diag).Run();
}

}  // namespace meshpress::model
