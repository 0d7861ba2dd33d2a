// SPDX-License-Identifier: GPL-3.0-or-later
// Materials as Ogre's script compiler makes them: techniques, passes and texture units with
// every attribute the glTF mapping uses (ogre-material-script.md sections 5, 6 and 8), after
// imports, inheritance and variables, and with what was not understood kept.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace meshpress::model {

// Where something was written: the script's name as the reader was given it, 1-based line
// and column (0 when unknown: a material made by a reader of another format).
struct ScriptPlace {
  std::string file;
  int line = 0;
  int column = 0;
};

// A property as written (after variables), kept where the model has no field for it: RTSS
// properties, texture animations, attributes that do not matter for glTF, unknown ones.
struct ScriptProperty {
  std::string name;
  std::vector<std::string> values;
  ScriptPlace at;
};

// r g b a as Ogre stores them (float); `vertex` = the `vertexcolour` form (the colour is
// tracked from the vertex colour).
struct MaterialColour {
  std::array<float, 4> rgba = {1, 1, 1, 1};
  bool vertex = false;
};

// Enumerations are kept as the script's keywords (lower case, one of the spec's lists); a
// value outside the list is refused on reading ("invalid parameters") and the default kept.
struct TextureUnit {
  std::string name;                 // "" for an unnamed unit
  std::string alias;                // texture_alias (deprecated)
  std::string texture;              // the file name as written; "" when none
  std::string texture_type = "2d";  // 1d 2d 3d cubic 2d_array
  std::optional<int> mipmaps;       // nullopt: unlimited
  bool gamma = false;
  // anim_texture: every frame (texture is the first) and the loop's duration in seconds.
  std::vector<std::string> frames;
  float frame_duration = 0;
  std::string content_type = "named";  // named shadow compositor
  unsigned tex_coord_set = 0;
  std::array<std::string, 3> address = {"wrap", "wrap", "wrap"};  // wrap clamp mirror border
  std::array<float, 4> border = {0, 0, 0, 1};
  std::array<std::string, 3> filtering = {"linear", "linear", "point"};  // min mag mip
  unsigned max_anisotropy = 1;
  float mipmap_bias = 0;
  std::string sampler_ref;
  // colour_op_ex / alpha_op_ex as Ogre stores them (`colour_op` is one of their short forms):
  // operation, two sources, then the manual factor and colours when written.
  std::vector<std::string> colour_op = {"modulate", "src_texture", "src_current"};
  std::vector<std::string> alpha_op = {"modulate", "src_texture", "src_current"};
  std::string env_map = "off";  // off spherical planar cubic_reflection cubic_normal
  std::array<float, 2> scroll = {0, 0};
  std::array<float, 2> scale = {1, 1};
  float rotate = 0;                                // degrees
  std::optional<std::array<float, 16>> transform;  // row-major, replaces the three above
  std::vector<ScriptProperty> animations;          // scroll_anim rotate_anim wave_xform
  std::vector<ScriptProperty> rtss;                // its rtshader_system block (Ogre 14)
  std::vector<ScriptProperty> other;               // read, not needed for glTF
  std::vector<ScriptProperty> unknown;             // not recognised
  ScriptPlace at;
};

// `vertex_program_ref NAME { param_named ... }` and the other *_program_ref objects of a pass.
struct ProgramRef {
  std::string cls;   // vertex_program_ref, fragment_program_ref, ...
  std::string name;  // the program
  std::vector<ScriptProperty> params;
  ScriptPlace at;
};

struct Pass {
  std::string name;
  MaterialColour ambient;
  MaterialColour diffuse;
  MaterialColour specular{{0, 0, 0, 1}, false};
  MaterialColour emissive{{0, 0, 0, 1}, false};
  float shininess = 0;
  std::array<std::string, 2> scene_blend = {"one", "zero"};  // source, destination factor
  std::optional<std::array<std::string, 2>> separate_alpha_blend;
  bool depth_check = true;
  bool depth_write = true;
  std::string depth_func = "less_equal";
  std::string alpha_rejection = "always_pass";
  std::uint8_t alpha_rejection_value = 0;
  bool alpha_to_coverage = false;
  std::string cull_hardware = "clockwise";  // clockwise anticlockwise none
  std::string cull_software = "back";
  bool lighting = true;
  std::string shading = "gouraud";
  std::string polygon_mode = "solid";
  std::vector<TextureUnit> units;
  std::vector<ProgramRef> programs;
  std::vector<ScriptProperty> rtss;     // its rtshader_system block
  std::vector<ScriptProperty> other;    // read, not needed for glTF
  std::vector<ScriptProperty> unknown;  // not recognised
  ScriptPlace at;
};

struct Technique {
  std::string name;
  std::string scheme = "Default";
  unsigned lod_index = 0;
  std::vector<Pass> passes;
  std::vector<ScriptProperty> other;
  std::vector<ScriptProperty> unknown;
  ScriptPlace at;
};

struct Material {
  std::string name;
  std::vector<std::string> parents;  // the bases it names (`material A : B C`), as written
  std::vector<Technique> techniques;
  bool receive_shadows = true;
  bool transparency_casts_shadows = false;
  std::vector<ScriptProperty> other;
  std::vector<ScriptProperty> unknown;
  ScriptPlace at;  // where its definition starts
};

// The technique a converter uses (ogre-material-script.md 5.3): among those of scheme
// Default and lod index 0, the first without GPU programs, else the first; nullptr when
// there is none or it has no pass. Only its first pass becomes the glTF material.
const Technique* ChosenTechnique(const Material& m);

// What a texture of a pass is for, by the rules of sections 9.2 (fixed-function and RTSS
// passes: by colour operation, environment mapping and the RTSS properties) and 9.7 (passes
// with GPU programs: by unit name).
enum class TextureRole : std::uint8_t {
  kBaseColour,      // the first base candidate
  kEmissive,        // the first add unit
  kNormal,          // RTSS normal map, or a shader unit named so
  kMetalRoughness,  // RTSS lighting_stage metal_roughness texture
  kOcclusion,
  kDetail,       // a further base candidate (lightmap, detail map): lossy in glTF
  kEnvironment,  // env_map: a reflection, not a surface texture
  kOther,        // blends glTF cannot say, shader units of no known name
  kNotATexture,  // no file: no texture name, content_type other than named
};
const char* TextureRoleName(TextureRole role);  // "base_colour", "emissive", ...

struct TextureUse {
  TextureRole role = TextureRole::kOther;
  std::string texture;  // the name as written (the first frame of an anim_texture)
  // The unit it is in, or npos for a texture named by an RTSS property of the pass.
  std::size_t unit = static_cast<std::size_t>(-1);
  unsigned tex_coord_set = 0;
};
std::vector<TextureUse> TextureUses(const Pass& pass);

// The texture matrix Ogre 1.12 applies to a unit's coordinates (TextureUnitState::
// recalcTextureMatrix, in float as Ogre computes it): `transform` when set, else scale about
// the centre, then scroll, then rotate about the centre. Row-major 4x4.
std::array<float, 16> OgreTextureMatrix(const TextureUnit& unit);

// Ogre's built-in materials (defined in code, in no script): BaseWhite (white, lit) and
// BaseWhiteNoLighting (white, unlit). nullopt for any other name.
std::optional<Material> BuiltInMaterial(const std::string& name);

}  // namespace meshpress::model
