// SPDX-License-Identifier: GPL-3.0-or-later
// WriteScript: flattened materials as a script ReadScript reads back into the same model
// (ogre-material-script.md section 14.3).
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "formats/ogre_material/ogre_material.h"

namespace meshpress::formats::ogre_material {
namespace {

using model::ScriptProperty;

// Shortest digits that Ogre's (float)strtod reads back to the same float, else 9 digits.
std::string Number(float v) {
  char buf[48];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  *r.ptr = '\0';
  if (static_cast<float>(std::strtod(buf, nullptr)) != v || std::strchr(buf, 'n') != nullptr)
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return buf;
}

bool NeedsQuotes(const std::string& s) {
  if (s.empty() || s[0] == '$' || s[0] == '"' || s.starts_with("//") || s.starts_with("/*"))
    return true;
  for (char c : s)
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '{' || c == '}' || c == ':')
      return true;
  return false;
}

class Writer {
 public:
  Status Run(const std::vector<model::Material>& materials) {
    for (const model::Material& m : materials) RETURN_IF_ERROR(MaterialOut(m));
    return Status::Ok();
  }
  std::string text;

 private:
  // A name or value as a token: quoted where a bare word would read differently.
  Status Token(const std::string& s, std::string& out) {
    if (s.find('"') != std::string::npos || (!s.empty() && s.back() == '\\'))
      return Status(ErrorCode::kUnsupported, "cannot write '" + s +
                                                 "' in a material script (a quote or a final "
                                                 "backslash cannot be quoted)");
    out += NeedsQuotes(s) ? "\"" + s + "\"" : s;
    return Status::Ok();
  }
  void Indent() { text.append(depth_, '\t'); }
  Status Line(const std::string& name, const std::vector<std::string>& values) {
    Indent();
    text += name;
    for (const std::string& v : values) {
      text += ' ';
      RETURN_IF_ERROR(Token(v, text));
    }
    text += '\n';
    return Status::Ok();
  }
  Status Lines(const std::vector<ScriptProperty>& props) {
    for (const ScriptProperty& p : props) RETURN_IF_ERROR(Line(p.name, p.values));
    return Status::Ok();
  }
  Status Open(const char* cls, const std::string& name, bool name_required) {
    if (name_required && name.empty())
      return Status(ErrorCode::kUnsupported, "a material without a name cannot be written");
    Indent();
    text += cls;
    if (!name.empty()) {
      text += ' ';
      RETURN_IF_ERROR(Token(name, text));
    }
    text += '\n';
    Indent();
    text += "{\n";
    ++depth_;
    return Status::Ok();
  }
  void Close() {
    --depth_;
    Indent();
    text += "}\n";
  }
  static std::vector<std::string> Numbers(std::initializer_list<float> v) {
    std::vector<std::string> out;
    for (float f : v) out.push_back(Number(f));
    return out;
  }
  Status Colour(const char* name, const model::MaterialColour& c) {
    if (c.vertex) return Line(name, {"vertexcolour"});
    return Line(name, Numbers({c.rgba[0], c.rgba[1], c.rgba[2], c.rgba[3]}));
  }

  Status MaterialOut(const model::Material& m) {
    RETURN_IF_ERROR(Open("material", m.name, true));
    if (!m.receive_shadows) RETURN_IF_ERROR(Line("receive_shadows", {"off"}));
    if (m.transparency_casts_shadows) RETURN_IF_ERROR(Line("transparency_casts_shadows", {"on"}));
    RETURN_IF_ERROR(Lines(m.unknown));
    for (const model::Technique& t : m.techniques) {
      RETURN_IF_ERROR(Open("technique", t.name, false));
      if (t.scheme != "Default") RETURN_IF_ERROR(Line("scheme", {t.scheme}));
      if (t.lod_index != 0) RETURN_IF_ERROR(Line("lod_index", {std::to_string(t.lod_index)}));
      RETURN_IF_ERROR(Lines(t.other));
      RETURN_IF_ERROR(Lines(t.unknown));
      for (const model::Pass& p : t.passes) RETURN_IF_ERROR(PassOut(p));
      Close();
    }
    // After the techniques: set_texture_alias applies to the units written above.
    RETURN_IF_ERROR(Lines(m.other));
    Close();
    text += '\n';
    return Status::Ok();
  }

  Status PassOut(const model::Pass& p) {
    const model::Pass d;
    RETURN_IF_ERROR(Open("pass", p.name, false));
    RETURN_IF_ERROR(Colour("ambient", p.ambient));
    RETURN_IF_ERROR(Colour("diffuse", p.diffuse));
    if (p.specular.vertex)
      RETURN_IF_ERROR(Line("specular", {"vertexcolour", Number(p.shininess)}));
    else if (p.specular.rgba != d.specular.rgba || p.shininess != d.shininess)
      RETURN_IF_ERROR(
          Line("specular", Numbers({p.specular.rgba[0], p.specular.rgba[1], p.specular.rgba[2],
                                    p.specular.rgba[3], p.shininess})));
    if (p.emissive.vertex || p.emissive.rgba != d.emissive.rgba)
      RETURN_IF_ERROR(Colour("emissive", p.emissive));
    if (p.separate_alpha_blend)
      RETURN_IF_ERROR(Line("separate_scene_blend",
                           {p.scene_blend[0], p.scene_blend[1], (*p.separate_alpha_blend)[0],
                            (*p.separate_alpha_blend)[1]}));
    else if (p.scene_blend != d.scene_blend)
      RETURN_IF_ERROR(Line("scene_blend", {p.scene_blend[0], p.scene_blend[1]}));
    if (!p.depth_check) RETURN_IF_ERROR(Line("depth_check", {"off"}));
    if (!p.depth_write) RETURN_IF_ERROR(Line("depth_write", {"off"}));
    if (p.depth_func != d.depth_func) RETURN_IF_ERROR(Line("depth_func", {p.depth_func}));
    if (p.alpha_rejection != d.alpha_rejection || p.alpha_rejection_value != 0)
      RETURN_IF_ERROR(
          Line("alpha_rejection", {p.alpha_rejection, std::to_string(p.alpha_rejection_value)}));
    if (p.alpha_to_coverage) RETURN_IF_ERROR(Line("alpha_to_coverage", {"on"}));
    if (p.cull_hardware != d.cull_hardware)
      RETURN_IF_ERROR(Line("cull_hardware", {p.cull_hardware}));
    if (p.cull_software != d.cull_software)
      RETURN_IF_ERROR(Line("cull_software", {p.cull_software}));
    if (!p.lighting) RETURN_IF_ERROR(Line("lighting", {"off"}));
    if (p.shading != d.shading) RETURN_IF_ERROR(Line("shading", {p.shading}));
    if (p.polygon_mode != d.polygon_mode) RETURN_IF_ERROR(Line("polygon_mode", {p.polygon_mode}));
    RETURN_IF_ERROR(Lines(p.other));
    RETURN_IF_ERROR(Lines(p.unknown));
    for (const model::ProgramRef& r : p.programs) {
      RETURN_IF_ERROR(Open(r.cls.c_str(), r.name, false));
      RETURN_IF_ERROR(Lines(r.params));
      Close();
    }
    if (!p.rtss.empty()) {
      RETURN_IF_ERROR(Open("rtshader_system", "", false));
      RETURN_IF_ERROR(Lines(p.rtss));
      Close();
    }
    for (const model::TextureUnit& u : p.units) RETURN_IF_ERROR(UnitOut(u));
    Close();
    return Status::Ok();
  }

  Status UnitOut(const model::TextureUnit& u) {
    const model::TextureUnit d;
    RETURN_IF_ERROR(Open("texture_unit", u.name, false));
    if (!u.alias.empty()) RETURN_IF_ERROR(Line("texture_alias", {u.alias}));
    if (u.frames.size() == 1) {
      // One frame can only come from the short form (`NAME 1 DURATION`, the frame being
      // NAME with "_0" before its extension): the long form needs two frames.
      std::string base = u.frames[0];
      const std::size_t dot = base.rfind('.');
      const std::size_t at = (dot == std::string::npos ? base.size() : dot);
      if (at >= 2 && base.compare(at - 2, 2, "_0") == 0) {
        base.erase(at - 2, 2);
        RETURN_IF_ERROR(Line("anim_texture", {base, "1", Number(u.frame_duration)}));
      } else {
        RETURN_IF_ERROR(Line("texture", {u.frames[0]}));  // not from a script: a plain texture
      }
    } else if (!u.frames.empty()) {
      std::vector<std::string> v = u.frames;
      v.push_back(Number(u.frame_duration));
      RETURN_IF_ERROR(Line("anim_texture", v));
    } else if (!u.texture.empty()) {
      std::vector<std::string> v = {u.texture};
      if (u.texture_type != d.texture_type) v.push_back(u.texture_type);
      if (u.mipmaps) v.push_back(std::to_string(*u.mipmaps));
      if (u.gamma) v.push_back("gamma");
      RETURN_IF_ERROR(Line("texture", v));
    }
    if (u.frames.empty() && u.texture.empty() &&
        (u.texture_type != d.texture_type || u.gamma || u.mipmaps))
      return Status(ErrorCode::kUnsupported,
                    "a texture unit with texture options but no texture cannot be written");
    if (u.content_type != d.content_type) RETURN_IF_ERROR(Line("content_type", {u.content_type}));
    if (u.tex_coord_set != 0)
      RETURN_IF_ERROR(Line("tex_coord_set", {std::to_string(u.tex_coord_set)}));
    if (u.address != d.address)
      RETURN_IF_ERROR(Line("tex_address_mode", {u.address[0], u.address[1], u.address[2]}));
    if (u.border != d.border)
      RETURN_IF_ERROR(
          Line("tex_border_colour", Numbers({u.border[0], u.border[1], u.border[2], u.border[3]})));
    if (u.filtering != d.filtering)
      RETURN_IF_ERROR(Line("filtering", {u.filtering[0], u.filtering[1], u.filtering[2]}));
    if (u.max_anisotropy != d.max_anisotropy)
      RETURN_IF_ERROR(Line("max_anisotropy", {std::to_string(u.max_anisotropy)}));
    if (u.mipmap_bias != d.mipmap_bias)
      RETURN_IF_ERROR(Line("mipmap_bias", {Number(u.mipmap_bias)}));
    if (!u.sampler_ref.empty()) RETURN_IF_ERROR(Line("sampler_ref", {u.sampler_ref}));
    if (u.colour_op != d.colour_op) RETURN_IF_ERROR(Line("colour_op_ex", u.colour_op));
    if (u.alpha_op != d.alpha_op) RETURN_IF_ERROR(Line("alpha_op_ex", u.alpha_op));
    if (u.env_map != d.env_map) RETURN_IF_ERROR(Line("env_map", {u.env_map}));
    if (u.scroll != d.scroll) RETURN_IF_ERROR(Line("scroll", Numbers({u.scroll[0], u.scroll[1]})));
    if (u.scale != d.scale) RETURN_IF_ERROR(Line("scale", Numbers({u.scale[0], u.scale[1]})));
    if (u.rotate != d.rotate) RETURN_IF_ERROR(Line("rotate", {Number(u.rotate)}));
    if (u.transform) {
      std::vector<std::string> v;
      for (float f : *u.transform) v.push_back(Number(f));
      RETURN_IF_ERROR(Line("transform", v));
    }
    RETURN_IF_ERROR(Lines(u.animations));
    RETURN_IF_ERROR(Lines(u.other));
    RETURN_IF_ERROR(Lines(u.unknown));
    if (!u.rtss.empty()) {
      RETURN_IF_ERROR(Open("rtshader_system", "", false));
      RETURN_IF_ERROR(Lines(u.rtss));
      Close();
    }
    Close();
    return Status::Ok();
  }

  std::size_t depth_ = 0;
};

}  // namespace

Result<std::string> WriteScript(const std::vector<model::Material>& materials) {
  Writer w;
  RETURN_IF_ERROR(w.Run(materials));
  return std::move(w.text);
}

}  // namespace meshpress::formats::ogre_material
