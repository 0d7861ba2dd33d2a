// SPDX-License-Identifier: GPL-3.0-or-later
// ReadScript: the abstract tree of script_tree.cc translated into model::Material as Ogre's
// script translators do (ogre-material-script.md sections 4-8), and Probe.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <span>
#include <string_view>

#include "formats/ogre_material/ogre_material.h"
#include "formats/ogre_material/script_tree.h"

namespace meshpress::formats::ogre_material {
namespace {

using model::ScriptProperty;

bool OneOf(const std::string& v, std::span<const std::string_view> words) {
  return std::find(words.begin(), words.end(), v) != words.end();
}
bool OneOf(const std::string& v, std::initializer_list<std::string_view> words) {
  return std::find(words.begin(), words.end(), v) != words.end();
}

constexpr std::string_view kBlendFactors[] = {"one",
                                              "zero",
                                              "dest_colour",
                                              "src_colour",
                                              "one_minus_dest_colour",
                                              "one_minus_src_colour",
                                              "dest_alpha",
                                              "src_alpha",
                                              "one_minus_dest_alpha",
                                              "one_minus_src_alpha"};
constexpr std::string_view kCompare[] = {"always_fail",   "always_pass", "less",
                                         "less_equal",    "equal",       "not_equal",
                                         "greater_equal", "greater"};
constexpr std::string_view kLayerOps[] = {"source1",
                                          "source2",
                                          "modulate",
                                          "modulate_x2",
                                          "modulate_x4",
                                          "add",
                                          "add_signed",
                                          "add_smooth",
                                          "subtract",
                                          "blend_diffuse_alpha",
                                          "blend_texture_alpha",
                                          "blend_current_alpha",
                                          "blend_manual",
                                          "dotproduct",
                                          "blend_diffuse_colour"};
constexpr std::string_view kLayerSources[] = {"src_current", "src_texture", "src_diffuse",
                                              "src_specular", "src_manual"};

// Properties that are read and kept but that the glTF mapping does not use.
constexpr std::string_view kPassOther[] = {"polygon_mode_overrideable",
                                           "fog_override",
                                           "colour_write",
                                           "max_lights",
                                           "start_light",
                                           "iteration",
                                           "light_scissor",
                                           "light_clip_planes",
                                           "illumination_stage",
                                           "point_size",
                                           "point_sprites",
                                           "point_size_attenuation",
                                           "point_size_min",
                                           "point_size_max",
                                           "line_width",
                                           "depth_bias",
                                           "iteration_depth_bias",
                                           "scene_blend_op",
                                           "separate_scene_blend_op",
                                           "transparent_sorting",
                                           "normalise_normals",
                                           "light_mask"};
constexpr std::string_view kUnitOther[] = {"colour_op_multipass_fallback", "binding_type",
                                           "unordered_access_mipmap"};
constexpr std::string_view kTechniqueOther[] = {
    "shadow_caster_material", "shadow_receiver_material", "gpu_vendor_rule", "gpu_device_rule"};
constexpr std::string_view kMaterialOther[] = {"lod_values", "lod_distances", "lod_strategy"};
constexpr std::string_view kProgramRefs[] = {"vertex_program_ref",
                                             "fragment_program_ref",
                                             "geometry_program_ref",
                                             "tessellation_hull_program_ref",
                                             "tessellation_domain_program_ref",
                                             "compute_program_ref",
                                             "mesh_program_ref",
                                             "task_program_ref",
                                             "shadow_caster_vertex_program_ref",
                                             "shadow_caster_fragment_program_ref",
                                             "shadow_receiver_vertex_program_ref",
                                             "shadow_receiver_fragment_program_ref"};
// Top-level objects other than materials: skipped (section 4).
constexpr std::string_view kSkippedObjects[] = {"vertex_program",
                                                "fragment_program",
                                                "geometry_program",
                                                "tessellation_hull_program",
                                                "tessellation_domain_program",
                                                "compute_program",
                                                "mesh_program",
                                                "task_program",
                                                "shared_params",
                                                "sampler",
                                                "compositor",
                                                "particle_system",
                                                "particle_emitter",
                                                "particle_affector",
                                                "overlay",
                                                "overlay_template",
                                                "font",
                                                "gpu_program"};

class Translator {
 public:
  Translator(const Script& s, Diagnostics& diag) : s_(s), diag_(diag) {}

  Result<std::vector<model::Material>> Run() {
    std::map<std::string, int> seen;  // material name -> line
    std::vector<model::Material> out;
    for (const Node& n : s_.top)
      if (n.kind == Node::Kind::kObject && !n.abstract && n.cls == "sampler")
        samplers_[n.name] = &n;
    for (const Node& n : s_.top) {
      if (n.kind == Node::Kind::kProperty) {
        Unknown("script", n, "top-level property");
        continue;
      }
      if (n.kind != Node::Kind::kObject || n.abstract) continue;
      if (n.cls != "material") {
        if (OneOf(n.cls, kSkippedObjects))
          Skipped(n);
        else
          Unknown("a script", n);
        continue;
      }
      if (n.name.empty())
        return Status(ErrorCode::kInvalidInput,
                      "material without a name (Ogre: object name expected)",
                      Where(s_.file, n.line, n.column));
      if (auto [it, fresh] = seen.emplace(n.name, n.line); !fresh)
        return Status(ErrorCode::kInvalidInput,
                      "second material '" + n.name + "' in this script (the first is at line " +
                          std::to_string(it->second) +
                          "; Ogre: material with the name already exists)",
                      Where(s_.file, n.line, n.column));
      out.push_back(MaterialOf(n));
    }
    Flush();
    return out;
  }

 private:
  model::ScriptPlace At(const Node& n) const { return {s_.file, n.line, n.column}; }
  std::string Here(const Node& n) const { return Where(s_.file, n.line, n.column); }
  ScriptProperty Keep(const Node& n) const {
    ScriptProperty p;
    p.name = n.cls;
    for (const Value& v : n.values) p.values.push_back(v.text);
    p.at = At(n);
    return p;
  }

  // Notes, one per kind and name, with a count and the first place.
  void Tally(const std::string& what, const Node& n) {
    auto [it, fresh] = tallies_.emplace(what, Tallied{Here(n), 0});
    ++it->second.count;
    (void)fresh;
  }
  void Unknown(const char* where, const Node& n, const char* kind = nullptr) {
    Tally(std::string(kind ? kind : (n.kind == Node::Kind::kObject ? "object" : "property")) +
              " '" + n.cls + "' in " + where + " (not recognised: kept, not converted)",
          n);
  }
  void Skipped(const Node& n) { Tally("object '" + n.cls + "' (skipped)", n); }
  void Flush() {
    for (const auto& [what, t] : tallies_)
      diag_.Note("material", s_.file + ": " + what + ": " + std::to_string(t.count) +
                                 (t.count == 1 ? " time, at " : " times, first at ") + t.first);
  }
  void Invalid(const Node& n, const std::string& why) {
    diag_.Warn("material", Here(n) + ": " + n.cls + ": " + why +
                               " (Ogre: invalid parameters): the setting is unchanged");
  }

  // --- values (section 7.1) ---
  std::optional<float> Real(const Node& n, const std::string& v) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end == v.c_str()) return std::nullopt;
    if (*end != '\0') {
      const bool comma = *end == ',' && std::isdigit(static_cast<unsigned char>(end[-1])) &&
                         std::isdigit(static_cast<unsigned char>(end[1]));
      diag_.Warn("material", Here(n) + ": " + n.cls + " value '" + v + "' is read as " +
                                 v.substr(0, static_cast<std::size_t>(end - v.c_str())) +
                                 (comma ? " (a comma used as decimal separator? Ogre reads "
                                          "only up to it)"
                                        : " (Ogre reads the number at its start)"));
    }
    return static_cast<float>(d);
  }
  std::optional<unsigned long> UInt(const Node& n, const std::string& v) {
    char* end = nullptr;
    const unsigned long u = std::strtoul(v.c_str(), &end, 0);
    if (end == v.c_str() || v[0] == '-') return std::nullopt;
    if (*end != '\0')
      diag_.Warn("material",
                 Here(n) + ": " + n.cls + " value '" + v + "' is read as " + std::to_string(u));
    return u;
  }
  std::optional<bool> Bool(const std::string& v) {
    if (OneOf(v, {"on", "true", "yes"})) return true;
    if (OneOf(v, {"off", "false", "no"})) return false;
    return std::nullopt;
  }
  const std::string& V(const Node& n, std::size_t i) const { return n.values[i].text; }
  bool Count(const Node& n, std::size_t lo, std::size_t hi) {
    if (n.values.size() < lo || n.values.size() > hi) {
      Invalid(n, std::to_string(n.values.size()) + " values, expected " +
                     (lo == hi ? std::to_string(lo)
                               : std::to_string(lo) + " to " + std::to_string(hi)));
      return false;
    }
    return true;
  }
  // `n` floats from the values, all or nothing.
  bool Reals(const Node& n, std::size_t from, std::size_t count, float* out) {
    std::vector<float> v;
    for (std::size_t i = from; i < from + count; ++i) {
      std::optional<float> f = Real(n, V(n, i));
      if (!f) {
        Invalid(n, "'" + V(n, i) + "' is not a number");
        return false;
      }
      v.push_back(*f);
    }
    std::copy(v.begin(), v.end(), out);
    return true;
  }
  bool OnOff(const Node& n, bool& out) {
    if (!Count(n, 1, 1)) return false;
    std::optional<bool> b = Bool(V(n, 0));
    if (!b) {
      Invalid(n, "'" + V(n, 0) + "' is not on/off");
      return false;
    }
    out = *b;
    return true;
  }
  bool Word(const Node& n, std::initializer_list<std::string_view> words, std::string& out) {
    return Word(n, std::span<const std::string_view>(words.begin(), words.size()), out);
  }
  bool Word(const Node& n, std::span<const std::string_view> words, std::string& out) {
    if (!Count(n, 1, 1)) return false;
    if (!OneOf(V(n, 0), words)) {
      Invalid(n, "unknown value '" + V(n, 0) + "'");
      return false;
    }
    out = V(n, 0);
    return true;
  }
  // `r g b [a]` or `vertexcolour` (section 6.1).
  void Colour(const Node& n, model::MaterialColour& c) {
    if (n.values.size() == 1 && V(n, 0) == "vertexcolour") {
      c.vertex = true;
      return;
    }
    if (!Count(n, 3, 4)) return;
    std::array<float, 4> rgba = c.rgba;
    if (Reals(n, 0, n.values.size(), rgba.data())) {
      c.rgba = rgba;
      c.vertex = false;
    }
  }

  // --- objects ---
  model::Material MaterialOf(const Node& n) {
    model::Material m;
    m.name = n.name;
    m.parents = n.inherits;
    m.at = At(n);
    std::vector<std::pair<std::string, std::string>> aliases;
    for (const Node& c : n.children) {
      if (c.kind == Node::Kind::kSet) continue;
      if (c.kind == Node::Kind::kObject) {
        if (c.cls == "technique" && !c.abstract)
          m.techniques.push_back(TechniqueOf(c));
        else if (!c.abstract)
          Unknown("a material", c);
        continue;
      }
      if (c.cls == "receive_shadows") {
        OnOff(c, m.receive_shadows);
      } else if (c.cls == "transparency_casts_shadows") {
        OnOff(c, m.transparency_casts_shadows);
      } else if (c.cls == "set_texture_alias") {
        if (Count(c, 2, 2)) aliases.emplace_back(V(c, 0), V(c, 1));
        m.other.push_back(Keep(c));
      } else if (OneOf(c.cls, kMaterialOther)) {
        m.other.push_back(Keep(c));
      } else {
        Unknown("a material", c);
        m.unknown.push_back(Keep(c));
      }
    }
    // set_texture_alias: every unit whose alias (or name) it is gets the file (section 3.2).
    for (const auto& [alias, file] : aliases)
      for (model::Technique& t : m.techniques)
        for (model::Pass& p : t.passes)
          for (model::TextureUnit& u : p.units)
            if ((!u.alias.empty() ? u.alias : u.name) == alias) {
              u.texture = file;
              u.frames.clear();
            }
    return m;
  }

  model::Technique TechniqueOf(const Node& n) {
    model::Technique t;
    t.name = n.name;
    t.at = At(n);
    for (const Node& c : n.children) {
      if (c.kind == Node::Kind::kSet) continue;
      if (c.kind == Node::Kind::kObject) {
        if (c.cls == "pass" && !c.abstract)
          t.passes.push_back(PassOf(c));
        else if (!c.abstract)
          Unknown("a technique", c);
        continue;
      }
      if (c.cls == "scheme") {
        if (Count(c, 1, 1)) t.scheme = V(c, 0);
      } else if (c.cls == "lod_index") {
        if (Count(c, 1, 1))
          if (std::optional<unsigned long> u = UInt(c, V(c, 0))) t.lod_index = *u & 0xFFFF;
      } else if (OneOf(c.cls, kTechniqueOther)) {
        t.other.push_back(Keep(c));
      } else {
        Unknown("a technique", c);
        t.unknown.push_back(Keep(c));
      }
    }
    return t;
  }

  static bool SceneBlendName(const std::string& v, std::array<std::string, 2>& out) {
    if (v == "add")
      out = {"one", "one"};
    else if (v == "modulate")
      out = {"dest_colour", "zero"};
    else if (v == "colour_blend")
      out = {"src_colour", "one_minus_src_colour"};
    else if (v == "alpha_blend")
      out = {"src_alpha", "one_minus_src_alpha"};
    else if (v == "replace")
      out = {"one", "zero"};
    else
      return false;
    return true;
  }

  void SceneBlend(const Node& n, std::array<std::string, 2>& out) {
    if (n.values.size() == 1) {
      if (!SceneBlendName(V(n, 0), out)) Invalid(n, "unknown blend '" + V(n, 0) + "'");
      return;
    }
    if (!Count(n, 2, 2)) return;
    if (!OneOf(V(n, 0), kBlendFactors) || !OneOf(V(n, 1), kBlendFactors)) {
      Invalid(n, "unknown blend factor");
      return;
    }
    out = {V(n, 0), V(n, 1)};
  }

  model::Pass PassOf(const Node& n) {
    model::Pass p;
    p.name = n.name;
    p.at = At(n);
    for (const Node& c : n.children) {
      if (c.kind == Node::Kind::kSet) continue;
      if (c.kind == Node::Kind::kObject) {
        if (c.abstract) continue;
        if (c.cls == "texture_unit") {
          p.units.push_back(UnitOf(c));
        } else if (OneOf(c.cls, kProgramRefs)) {
          model::ProgramRef& ref = p.programs.emplace_back();
          ref.cls = c.cls;
          ref.name = c.name;
          ref.at = At(c);
          for (const Node& r : c.children)
            if (r.kind == Node::Kind::kProperty) ref.params.push_back(Keep(r));
        } else if (c.cls == "rtshader_system") {
          for (const Node& r : c.children)
            if (r.kind == Node::Kind::kProperty) p.rtss.push_back(Keep(r));
        } else {
          Unknown("a pass", c);
        }
        continue;
      }
      const std::string& k = c.cls;
      if (k == "ambient") {
        Colour(c, p.ambient);
      } else if (k == "diffuse") {
        Colour(c, p.diffuse);
      } else if (k == "emissive") {
        Colour(c, p.emissive);
      } else if (k == "specular") {
        Specular(c, p);
      } else if (k == "scene_blend") {
        SceneBlend(c, p.scene_blend);
        p.separate_alpha_blend.reset();
      } else if (k == "separate_scene_blend") {
        if (c.values.size() == 2) {
          std::array<std::string, 2> colour, alpha;
          if (SceneBlendName(V(c, 0), colour) && SceneBlendName(V(c, 1), alpha)) {
            p.scene_blend = colour;
            p.separate_alpha_blend = alpha;
          } else {
            Invalid(c, "unknown blend");
          }
        } else if (Count(c, 4, 4)) {
          bool ok = true;
          for (std::size_t i = 0; i < 4; ++i) ok = ok && OneOf(V(c, i), kBlendFactors);
          if (ok) {
            p.scene_blend = {V(c, 0), V(c, 1)};
            p.separate_alpha_blend = std::array<std::string, 2>{V(c, 2), V(c, 3)};
          } else {
            Invalid(c, "unknown blend factor");
          }
        }
      } else if (k == "depth_check") {
        OnOff(c, p.depth_check);
      } else if (k == "depth_write") {
        OnOff(c, p.depth_write);
      } else if (k == "depth_func") {
        Word(c, kCompare, p.depth_func);
      } else if (k == "alpha_rejection") {
        if (Count(c, 1, 2) && OneOf(V(c, 0), kCompare)) {
          std::uint8_t value = p.alpha_rejection_value;
          bool ok = true;
          if (c.values.size() == 2) {
            std::optional<unsigned long> u = UInt(c, V(c, 1));
            if (u)
              value = static_cast<std::uint8_t>(*u & 0xFF);  // Ogre keeps 8 bits
            else
              ok = false;
          }
          if (ok) {
            p.alpha_rejection = V(c, 0);
            p.alpha_rejection_value = value;
          } else {
            Invalid(c, "'" + V(c, 1) + "' is not a number");
          }
        } else if (!c.values.empty() && !OneOf(V(c, 0), kCompare)) {
          Invalid(c, "unknown function '" + V(c, 0) + "'");
        }
      } else if (k == "alpha_to_coverage") {
        OnOff(c, p.alpha_to_coverage);
      } else if (k == "cull_hardware") {
        Word(c, {"clockwise", "anticlockwise", "none"}, p.cull_hardware);
      } else if (k == "cull_software") {
        Word(c, {"back", "front", "none"}, p.cull_software);
      } else if (k == "lighting") {
        OnOff(c, p.lighting);
      } else if (k == "shading") {
        Word(c, {"flat", "gouraud", "phong"}, p.shading);
      } else if (k == "polygon_mode") {
        Word(c, {"solid", "wireframe", "points"}, p.polygon_mode);
      } else if (OneOf(k, kPassOther)) {
        p.other.push_back(Keep(c));
      } else {
        Unknown("a pass", c);
        p.unknown.push_back(Keep(c));
      }
    }
    return p;
  }

  // 4 values r g b shininess, 5 values r g b a shininess, `vertexcolour shininess`.
  void Specular(const Node& n, model::Pass& p) {
    if (n.values.size() == 2 && V(n, 0) == "vertexcolour") {
      float s;
      if (Reals(n, 1, 1, &s)) {
        p.specular.vertex = true;
        p.shininess = s;
      }
      return;
    }
    if (!Count(n, 4, 5)) return;
    // The colour and the shininess are two settings: Ogre takes a valid colour even when
    // the shininess is not a number.
    const std::size_t channels = n.values.size() - 1;
    float v[4];
    if (Reals(n, 0, channels, v)) {
      p.specular.vertex = false;
      p.specular.rgba = {v[0], v[1], v[2], channels == 4 ? v[3] : p.specular.rgba[3]};
    }
    Reals(n, channels, 1, &p.shininess);
  }

  bool AddressMode(const std::string& v) { return OneOf(v, {"wrap", "clamp", "mirror", "border"}); }

  // colour_op_ex / alpha_op_ex: OP SRC1 SRC2 [manual] [colours...], checked and kept.
  void OpEx(const Node& n, std::vector<std::string>& out, bool colour) {
    if (n.values.size() < 3 || !OneOf(V(n, 0), kLayerOps) || !OneOf(V(n, 1), kLayerSources) ||
        !OneOf(V(n, 2), kLayerSources)) {
      Invalid(n, "expected an operation and two sources");
      return;
    }
    const std::size_t max = 3 + (V(n, 0) == "blend_manual") + (colour ? 6 : 2);
    if (n.values.size() > max) {
      Invalid(n, "too many values");
      return;
    }
    std::vector<std::string> v;
    for (const Value& x : n.values) v.push_back(x.text);
    out = std::move(v);
  }

  model::TextureUnit UnitOf(const Node& n) {
    model::TextureUnit u;
    u.name = n.name;
    u.at = At(n);
    for (const Node& c : n.children) {
      if (c.kind == Node::Kind::kSet) continue;
      if (c.kind == Node::Kind::kObject) {
        if (c.cls == "rtshader_system") {
          for (const Node& r : c.children)
            if (r.kind == Node::Kind::kProperty) u.rtss.push_back(Keep(r));
        } else if (!c.abstract) {
          Unknown("a texture unit", c);
        }
        continue;
      }
      const std::string& k = c.cls;
      if (k == "texture") {
        Texture(c, u);
      } else if (k == "anim_texture") {
        AnimTexture(c, u);
      } else if (k == "cubic_texture") {
        if (c.values.size() == 2 || c.values.size() == 7) {
          // The base name (or the first face); the faces stay in `other`.
          u.texture = V(c, 0);
          u.texture_type = "cubic";
          u.frames.clear();
          u.other.push_back(Keep(c));
        } else {
          Invalid(c, "expected 2 or 7 values");
        }
      } else if (k == "texture_alias") {
        if (Count(c, 1, 1)) u.alias = V(c, 0);
      } else if (k == "content_type") {
        if (Count(c, 1, 4) && OneOf(V(c, 0), {"named", "shadow", "compositor"})) {
          u.content_type = V(c, 0);
          if (c.values.size() > 1) u.other.push_back(Keep(c));
        } else {
          Invalid(c, "unknown content type");
        }
      } else if (k == "tex_coord_set") {
        if (Count(c, 1, 1)) {
          if (std::optional<unsigned long> s = UInt(c, V(c, 0)))
            u.tex_coord_set = static_cast<unsigned>(*s);
          else
            Invalid(c, "'" + V(c, 0) + "' is not a number");
        }
      } else if (SamplerProperty(c, u)) {
      } else if (k == "sampler_ref") {
        // The named sampler's properties, as if written here (Ogre shares the object).
        if (Count(c, 1, 1)) {
          u.sampler_ref = V(c, 0);
          auto it = samplers_.find(u.sampler_ref);
          if (it == samplers_.end())
            Invalid(c, "no sampler '" + u.sampler_ref + "' in this script");
          else
            for (const Node& sp : it->second->children)
              if (sp.kind == Node::Kind::kProperty) SamplerProperty(sp, u);
        }
      } else if (k == "colour_op") {
        if (Count(c, 1, 1)) {
          const std::string& v = V(c, 0);
          if (v == "replace")
            u.colour_op = {"source1", "src_texture", "src_current"};
          else if (v == "add")
            u.colour_op = {"add", "src_texture", "src_current"};
          else if (v == "modulate")
            u.colour_op = {"modulate", "src_texture", "src_current"};
          else if (v == "alpha_blend")
            u.colour_op = {"blend_texture_alpha", "src_texture", "src_current"};
          else
            Invalid(c, "unknown operation '" + v + "'");
        }
      } else if (k == "colour_op_ex") {
        OpEx(c, u.colour_op, true);
      } else if (k == "alpha_op_ex") {
        OpEx(c, u.alpha_op, false);
      } else if (k == "env_map") {
        Word(c, {"off", "spherical", "planar", "cubic_reflection", "cubic_normal"}, u.env_map);
      } else if (k == "scroll" || k == "scale") {
        // Two numbers exactly: with one, Ogre 1.12.10 reads past its values and crashes.
        if (Count(c, 2, 2)) {
          std::array<float, 2> v;
          if (Reals(c, 0, 2, v.data())) (k == "scroll" ? u.scroll : u.scale) = v;
        }
      } else if (k == "rotate") {
        if (Count(c, 1, 1)) Reals(c, 0, 1, &u.rotate);
      } else if (k == "transform") {
        if (Count(c, 16, 16)) {
          std::array<float, 16> m;
          if (Reals(c, 0, 16, m.data())) u.transform = m;
        }
      } else if (OneOf(k, {"scroll_anim", "rotate_anim", "wave_xform"})) {
        u.animations.push_back(Keep(c));
      } else if (OneOf(k, kUnitOther)) {
        u.other.push_back(Keep(c));
      } else {
        Unknown("a texture unit", c);
        u.unknown.push_back(Keep(c));
      }
    }
    return u;
  }

  // The properties a unit shares with `sampler` objects; false for another property.
  bool SamplerProperty(const Node& c, model::TextureUnit& u) {
    const std::string& k = c.cls;
    if (k == "tex_address_mode") {
      if (Count(c, 1, 3)) {
        bool ok = true;
        for (const Value& v : c.values) ok = ok && AddressMode(v.text);
        if (!ok) {
          Invalid(c, "unknown address mode");
        } else if (c.values.size() == 1) {
          u.address = {V(c, 0), V(c, 0), V(c, 0)};
        } else if (c.values.size() == 2) {
          u.address = {V(c, 0), V(c, 1), V(c, 0)};
        } else {
          u.address = {V(c, 0), V(c, 1), V(c, 2)};
        }
      }
    } else if (k == "tex_border_colour") {
      if (Count(c, 3, 4)) {
        std::array<float, 4> b = u.border;
        if (Reals(c, 0, c.values.size(), b.data())) u.border = b;
      }
    } else if (k == "filtering") {
      Filtering(c, u);
    } else if (k == "max_anisotropy") {
      if (Count(c, 1, 1))
        if (std::optional<unsigned long> a = UInt(c, V(c, 0)))
          u.max_anisotropy = static_cast<unsigned>(*a);
    } else if (k == "mipmap_bias") {
      if (Count(c, 1, 1)) Reals(c, 0, 1, &u.mipmap_bias);
    } else if (OneOf(k, {"compare_test", "comp_func", "compare_func"})) {
      u.other.push_back(Keep(c));
    } else {
      return false;
    }
    return true;
  }

  // texture NAME [type] [mipmaps] [PF_*] [gamma] [alpha], options in any order (section 6.2).
  void Texture(const Node& n, model::TextureUnit& u) {
    if (!Count(n, 1, 5)) return;
    model::TextureUnit t = u;
    t.texture = V(n, 0);
    t.frames.clear();
    for (std::size_t i = 1; i < n.values.size(); ++i) {
      const std::string& v = V(n, i);
      if (OneOf(v, {"1d", "2d", "3d", "cubic", "2d_array"})) {
        t.texture_type = v;
      } else if (v == "2darray") {
        t.texture_type = "2d_array";
      } else if (v == "unlimited") {
        t.mipmaps.reset();
      } else if (v == "gamma") {
        t.gamma = true;
      } else if (v == "alpha" || v.starts_with("PF_")) {
        if (t.other.empty() || t.other.back().at.line != n.line) t.other.push_back(Keep(n));
      } else if (std::optional<unsigned long> m = UInt(n, v)) {
        t.mipmaps = static_cast<int>(*m);
      } else {
        // Ogre reports the option and still takes the texture.
        diag_.Warn("material", Here(n) + ": texture option '" + v +
                                   "' is not one (Ogre: invalid parameters): ignored");
      }
    }
    u = std::move(t);
  }

  // anim_texture NAME FRAMES DURATION, or F1 F2 ... DURATION.
  void AnimTexture(const Node& n, model::TextureUnit& u) {
    if (n.values.size() < 3) {
      Invalid(n, "expected a name, a frame count and a duration, or frames and a duration");
      return;
    }
    float duration;
    if (!Reals(n, n.values.size() - 1, 1, &duration)) return;
    std::vector<std::string> frames;
    char* end = nullptr;
    const std::string& second = V(n, 1);
    const unsigned long count = std::strtoul(second.c_str(), &end, 10);
    if (n.values.size() == 3 && end != second.c_str() && *end == '\0') {
      const std::string& base = V(n, 0);
      const std::size_t dot = base.rfind('.');
      for (unsigned long i = 0; i < count && i < 4096; ++i)
        frames.push_back(dot == std::string::npos
                             ? base + "_" + std::to_string(i)
                             : base.substr(0, dot) + "_" + std::to_string(i) + base.substr(dot));
    } else {
      for (std::size_t i = 0; i + 1 < n.values.size(); ++i) frames.push_back(V(n, i));
    }
    u.frames = frames;
    u.texture = frames.empty() ? std::string() : frames[0];
    u.frame_duration = duration;
  }

  void Filtering(const Node& n, model::TextureUnit& u) {
    if (n.values.size() == 1) {
      const std::string& v = V(n, 0);
      if (v == "none")
        u.filtering = {"point", "point", "none"};
      else if (v == "bilinear")
        u.filtering = {"linear", "linear", "point"};
      else if (v == "trilinear")
        u.filtering = {"linear", "linear", "linear"};
      else if (v == "anisotropic")
        u.filtering = {"anisotropic", "anisotropic", "linear"};
      else
        Invalid(n, "unknown filtering '" + v + "'");
      return;
    }
    if (!Count(n, 3, 3)) return;
    for (std::size_t i = 0; i < 3; ++i)
      if (!OneOf(V(n, i), {"none", "point", "linear", "anisotropic"})) {
        Invalid(n, "unknown filter '" + V(n, i) + "'");
        return;
      }
    u.filtering = {V(n, 0), V(n, 1), V(n, 2)};
  }

  struct Tallied {
    std::string first;
    int count;
  };
  const Script& s_;
  Diagnostics& diag_;
  std::map<std::string, Tallied> tallies_;
  std::map<std::string, const Node*> samplers_;  // the script's `sampler` objects
};

}  // namespace

Result<std::vector<model::Material>> ReadScript(std::span<const std::uint8_t> bytes,
                                                const std::string& file, Diagnostics& diag,
                                                const ScriptReadOptions& options) {
  ASSIGN_OR_RETURN(std::vector<Token> tokens, Lex(bytes, file));
  ASSIGN_OR_RETURN(Script script, Parse(tokens, file, diag));
  std::vector<std::string> importing;
  RETURN_IF_ERROR(Compile(script, diag, options, importing));
  return Translator(script, diag).Run();
}

int Probe(std::span<const std::uint8_t> head) {
  // The first word after blanks and comments (the head may end anywhere: no lexing).
  std::string_view s(reinterpret_cast<const char*>(head.data()), head.size());
  for (;;) {
    const std::size_t start = s.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos) return 0;
    s.remove_prefix(start);
    if (s.starts_with("//")) {
      const std::size_t nl = s.find('\n');
      if (nl == std::string_view::npos) return 0;
      s.remove_prefix(nl);
    } else if (s.starts_with("/*")) {
      const std::size_t close = s.find("*/", 2);
      if (close == std::string_view::npos) return 0;
      s.remove_prefix(close + 2);
    } else {
      break;
    }
  }
  const std::string word(s.substr(0, s.find_first_of(" \t\r\n{")));
  return OneOf(word, {"material", "abstract", "import", "set", "vertex_program", "fragment_program",
                      "geometry_program", "sampler", "shared_params"})
             ? 100
             : 0;
}

}  // namespace meshpress::formats::ogre_material
