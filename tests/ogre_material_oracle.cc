// SPDX-License-Identifier: GPL-3.0-or-later
// Test oracle: how Ogre 1.12 itself (OgreMain, no render system) compiles a .material script.
//
// Usage: ogre_material_oracle [--location DIR]... FILE.material
// Starts Ogre's Root without a render system (no plug-ins, log output off) with Ogre's
// DefaultTextureManager (textures are created as names only, never loaded) and a bare
// GpuProgramManager, puts FILE's folder and then every DIR, in that order, as FileSystem
// locations into a resource group of its own (so that `import` finds its sources there), and
// compiles exactly FILE with ScriptCompilerManager::parseScript, the stream named by FILE's base
// name as in a resource group initialisation. No other script is compiled: programs defined in
// .program files are unknown ("reference to a non existing object"). The materials are not
// loaded (nothing touches a GPU); their Technique, Pass and TextureUnitState objects are read as
// the compiler left them.
//
// Output (one record a line, fields separated by one space, floats as %.9g; a name is the rest
// of its line, and an empty last field leaves out its separating space; line ends inside names
// and messages are written as the two characters \n or \r):
//   log MESSAGE                       each message Ogre logged during the compile (all levels)
//   then every material of the group, in creation order (Ogre's resource handles):
//   material NAME
//   technique I scheme SCHEME lod_index N name NAME
//   pass I name NAME
//   ambient|diffuse|specular|emissive R G B A    (or "vertexcolour": tracked vertex colour)
//   shininess X / scene_blend SRC DST / separate_alpha_blend SRC DST (only when the alpha
//   factors differ from the colour factors) /
//   depth_check on|off / depth_write on|off / depth_func F / alpha_rejection F V /
//   cull_hardware M / cull_software M / lighting on|off / shading M / polygon_mode M
//   unit I name NAME
//   texture NAME / texture_type T / frames N, then "frame I NAME" for each frame when N > 1 /
//   duration X / mipmaps N|unlimited / gamma on|off / content_type T / tex_coord_set N /
//   address U V W / border R G B A / filtering MIN MAG MIP / max_anisotropy N / mipmap_bias X /
//   colour_op_ex OP SRC1 SRC2 [manual F] [colour1 R G B A colour2 R G B A] /
//   alpha_op_ex OP SRC1 SRC2 [manual F] [alpha1 A alpha2 A] / env_map T / scroll U V /
//   scale U V / rotate DEGREES / transform M00 M01 ... M33 (row-major) /
//   effect scroll_anim_uv|scroll_anim_u|scroll_anim_v|rotate_anim SPEED /
//   effect wave_xform TYPE WAVE BASE FREQUENCY PHASE AMPLITUDE / effect projective
//   end
// Every field is printed, defaults included; names as the script keywords spell them.
// Exit 0 when the compile returned; 1 after "exception MESSAGE" (last line, after the log and
// the materials created until then) when Ogre threw; 2 with a message on stderr for any other
// failure (usage, unreadable FILE). Run only by the tests, in a subprocess (1.12 crashes on some
// scripts, e.g. import cycles).
#include <OgreColourValue.h>
#include <OgreDataStream.h>
#include <OgreException.h>
#include <OgreGpuProgramManager.h>
#include <OgreLog.h>
#include <OgreLogManager.h>
#include <OgreMaterial.h>
#include <OgreMaterialManager.h>
#include <OgreMatrix4.h>
#include <OgrePass.h>
#include <OgreResourceGroupManager.h>
#include <OgreRoot.h>
#include <OgreScriptCompiler.h>
#include <OgreTechnique.h>
#include <OgreTexture.h>
#include <OgreTextureManager.h>
#include <OgreTextureUnitState.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr const char* kGroup = "MeshpressMaterialOracle";

// The text on one output line: line ends written as \n and \r.
std::string OneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      out += c;
    }
  }
  return out;
}

// "KEY NAME", or "KEY" alone when NAME is empty.
void PrintNamed(const std::string& prefix, const std::string& name) {
  if (name.empty()) {
    std::printf("%s\n", prefix.c_str());
  } else {
    std::printf("%s %s\n", prefix.c_str(), OneLine(name).c_str());
  }
}

double D(Ogre::Real value) { return static_cast<double>(value); }

const char* OnOff(bool value) { return value ? "on" : "off"; }

// An enumeration value outside the names below (none is expected).
const char* Unknown(int) { return "unknown"; }

const char* BlendFactorName(Ogre::SceneBlendFactor f) {
  switch (f) {
    case Ogre::SBF_ONE:
      return "one";
    case Ogre::SBF_ZERO:
      return "zero";
    case Ogre::SBF_DEST_COLOUR:
      return "dest_colour";
    case Ogre::SBF_SOURCE_COLOUR:
      return "src_colour";
    case Ogre::SBF_ONE_MINUS_DEST_COLOUR:
      return "one_minus_dest_colour";
    case Ogre::SBF_ONE_MINUS_SOURCE_COLOUR:
      return "one_minus_src_colour";
    case Ogre::SBF_DEST_ALPHA:
      return "dest_alpha";
    case Ogre::SBF_SOURCE_ALPHA:
      return "src_alpha";
    case Ogre::SBF_ONE_MINUS_DEST_ALPHA:
      return "one_minus_dest_alpha";
    case Ogre::SBF_ONE_MINUS_SOURCE_ALPHA:
      return "one_minus_src_alpha";
  }
  return Unknown(f);
}

const char* CompareName(Ogre::CompareFunction f) {
  switch (f) {
    case Ogre::CMPF_ALWAYS_FAIL:
      return "always_fail";
    case Ogre::CMPF_ALWAYS_PASS:
      return "always_pass";
    case Ogre::CMPF_LESS:
      return "less";
    case Ogre::CMPF_LESS_EQUAL:
      return "less_equal";
    case Ogre::CMPF_EQUAL:
      return "equal";
    case Ogre::CMPF_NOT_EQUAL:
      return "not_equal";
    case Ogre::CMPF_GREATER_EQUAL:
      return "greater_equal";
    case Ogre::CMPF_GREATER:
      return "greater";
  }
  return Unknown(f);
}

const char* CullHardwareName(Ogre::CullingMode m) {
  switch (m) {
    case Ogre::CULL_NONE:
      return "none";
    case Ogre::CULL_CLOCKWISE:
      return "clockwise";
    case Ogre::CULL_ANTICLOCKWISE:
      return "anticlockwise";
  }
  return Unknown(m);
}

const char* CullSoftwareName(Ogre::ManualCullingMode m) {
  switch (m) {
    case Ogre::MANUAL_CULL_NONE:
      return "none";
    case Ogre::MANUAL_CULL_BACK:
      return "back";
    case Ogre::MANUAL_CULL_FRONT:
      return "front";
  }
  return Unknown(m);
}

const char* ShadingName(Ogre::ShadeOptions s) {
  switch (s) {
    case Ogre::SO_FLAT:
      return "flat";
    case Ogre::SO_GOURAUD:
      return "gouraud";
    case Ogre::SO_PHONG:
      return "phong";
  }
  return Unknown(s);
}

const char* PolygonModeName(Ogre::PolygonMode m) {
  switch (m) {
    case Ogre::PM_SOLID:
      return "solid";
    case Ogre::PM_WIREFRAME:
      return "wireframe";
    case Ogre::PM_POINTS:
      return "points";
  }
  return Unknown(m);
}

const char* TextureTypeName(Ogre::TextureType t) {
  switch (t) {
    case Ogre::TEX_TYPE_1D:
      return "1d";
    case Ogre::TEX_TYPE_2D:
      return "2d";
    case Ogre::TEX_TYPE_3D:
      return "3d";
    case Ogre::TEX_TYPE_CUBE_MAP:
      return "cubic";
    case Ogre::TEX_TYPE_2D_ARRAY:
      return "2d_array";
    case Ogre::TEX_TYPE_2D_RECT:
      return "2d_rect";
    case Ogre::TEX_TYPE_EXTERNAL_OES:
      return "external_oes";
  }
  return Unknown(t);
}

const char* ContentTypeName(Ogre::TextureUnitState::ContentType t) {
  switch (t) {
    case Ogre::TextureUnitState::CONTENT_NAMED:
      return "named";
    case Ogre::TextureUnitState::CONTENT_SHADOW:
      return "shadow";
    case Ogre::TextureUnitState::CONTENT_COMPOSITOR:
      return "compositor";
  }
  return Unknown(t);
}

const char* AddressName(Ogre::TextureAddressingMode m) {
  switch (m) {
    case Ogre::TAM_WRAP:
      return "wrap";
    case Ogre::TAM_CLAMP:
      return "clamp";
    case Ogre::TAM_MIRROR:
      return "mirror";
    case Ogre::TAM_BORDER:
      return "border";
    case Ogre::TAM_UNKNOWN:
      return "unknown";
  }
  return Unknown(m);
}

const char* FilterName(Ogre::FilterOptions f) {
  switch (f) {
    case Ogre::FO_NONE:
      return "none";
    case Ogre::FO_POINT:
      return "point";
    case Ogre::FO_LINEAR:
      return "linear";
    case Ogre::FO_ANISOTROPIC:
      return "anisotropic";
  }
  return Unknown(f);
}

const char* BlendOpName(Ogre::LayerBlendOperationEx op) {
  switch (op) {
    case Ogre::LBX_SOURCE1:
      return "source1";
    case Ogre::LBX_SOURCE2:
      return "source2";
    case Ogre::LBX_MODULATE:
      return "modulate";
    case Ogre::LBX_MODULATE_X2:
      return "modulate_x2";
    case Ogre::LBX_MODULATE_X4:
      return "modulate_x4";
    case Ogre::LBX_ADD:
      return "add";
    case Ogre::LBX_ADD_SIGNED:
      return "add_signed";
    case Ogre::LBX_ADD_SMOOTH:
      return "add_smooth";
    case Ogre::LBX_SUBTRACT:
      return "subtract";
    case Ogre::LBX_BLEND_DIFFUSE_ALPHA:
      return "blend_diffuse_alpha";
    case Ogre::LBX_BLEND_TEXTURE_ALPHA:
      return "blend_texture_alpha";
    case Ogre::LBX_BLEND_CURRENT_ALPHA:
      return "blend_current_alpha";
    case Ogre::LBX_BLEND_MANUAL:
      return "blend_manual";
    case Ogre::LBX_DOTPRODUCT:
      return "dotproduct";
    case Ogre::LBX_BLEND_DIFFUSE_COLOUR:
      return "blend_diffuse_colour";
  }
  return Unknown(op);
}

const char* BlendSourceName(Ogre::LayerBlendSource s) {
  switch (s) {
    case Ogre::LBS_CURRENT:
      return "src_current";
    case Ogre::LBS_TEXTURE:
      return "src_texture";
    case Ogre::LBS_DIFFUSE:
      return "src_diffuse";
    case Ogre::LBS_SPECULAR:
      return "src_specular";
    case Ogre::LBS_MANUAL:
      return "src_manual";
  }
  return Unknown(s);
}

const char* EnvMapName(int subtype) {
  switch (subtype) {
    case Ogre::TextureUnitState::ENV_CURVED:
      return "spherical";
    case Ogre::TextureUnitState::ENV_PLANAR:
      return "planar";
    case Ogre::TextureUnitState::ENV_REFLECTION:
      return "cubic_reflection";
    case Ogre::TextureUnitState::ENV_NORMAL:
      return "cubic_normal";
  }
  return Unknown(subtype);
}

const char* TransformTypeName(int subtype) {
  switch (subtype) {
    case Ogre::TextureUnitState::TT_TRANSLATE_U:
      return "scroll_x";
    case Ogre::TextureUnitState::TT_TRANSLATE_V:
      return "scroll_y";
    case Ogre::TextureUnitState::TT_SCALE_U:
      return "scale_x";
    case Ogre::TextureUnitState::TT_SCALE_V:
      return "scale_y";
    case Ogre::TextureUnitState::TT_ROTATE:
      return "rotate";
  }
  return Unknown(subtype);
}

const char* WaveName(Ogre::WaveformType w) {
  switch (w) {
    case Ogre::WFT_SINE:
      return "sine";
    case Ogre::WFT_TRIANGLE:
      return "triangle";
    case Ogre::WFT_SQUARE:
      return "square";
    case Ogre::WFT_SAWTOOTH:
      return "sawtooth";
    case Ogre::WFT_INVERSE_SAWTOOTH:
      return "inverse_sawtooth";
    case Ogre::WFT_PWM:
      return "pwm";
  }
  return Unknown(w);
}

void PrintColour(const char* key, const Ogre::ColourValue& c) {
  std::printf("%s %.9g %.9g %.9g %.9g\n", key, D(c.r), D(c.g), D(c.b), D(c.a));
}

void PrintPassColour(const char* key, const Ogre::ColourValue& c, bool tracked) {
  if (tracked) {
    std::printf("%s vertexcolour\n", key);
  } else {
    PrintColour(key, c);
  }
}

void PrintBlendMode(const char* key, const Ogre::LayerBlendModeEx& mode) {
  std::printf("%s %s %s %s", key, BlendOpName(mode.operation), BlendSourceName(mode.source1),
              BlendSourceName(mode.source2));
  if (mode.operation == Ogre::LBX_BLEND_MANUAL) std::printf(" manual %.9g", D(mode.factor));
  if (mode.source1 == Ogre::LBS_MANUAL || mode.source2 == Ogre::LBS_MANUAL) {
    if (mode.blendType == Ogre::LBT_COLOUR) {
      const Ogre::ColourValue& a = mode.colourArg1;
      const Ogre::ColourValue& b = mode.colourArg2;
      std::printf(" colour1 %.9g %.9g %.9g %.9g colour2 %.9g %.9g %.9g %.9g", D(a.r), D(a.g),
                  D(a.b), D(a.a), D(b.r), D(b.g), D(b.b), D(b.a));
    } else {
      std::printf(" alpha1 %.9g alpha2 %.9g", D(mode.alphaArg1), D(mode.alphaArg2));
    }
  }
  std::printf("\n");
}

void PrintUnit(unsigned index, const Ogre::TextureUnitState& unit) {
  PrintNamed("unit " + std::to_string(index) + " name", unit.getName());
  PrintNamed("texture", unit.getTextureName());
  std::printf("texture_type %s\n", TextureTypeName(unit.getTextureType()));
  const unsigned frames = unit.getNumFrames();
  std::printf("frames %u\n", frames);
  if (frames > 1) {
    for (unsigned i = 0; i < frames; ++i) {
      PrintNamed("frame " + std::to_string(i), unit.getFrameTextureName(i));
    }
  }
  std::printf("duration %.9g\n", D(unit.getAnimationDuration()));
  const int mipmaps = unit.getNumMipmaps();
  if (mipmaps == Ogre::MIP_UNLIMITED || mipmaps == Ogre::MIP_DEFAULT) {
    std::printf("mipmaps unlimited\n");
  } else {
    std::printf("mipmaps %d\n", mipmaps);
  }
  std::printf("gamma %s\n", OnOff(unit.isHardwareGammaEnabled()));
  std::printf("content_type %s\n", ContentTypeName(unit.getContentType()));
  std::printf("tex_coord_set %u\n", unit.getTextureCoordSet());
  const Ogre::Sampler::UVWAddressingMode& address = unit.getTextureAddressingMode();
  std::printf("address %s %s %s\n", AddressName(address.u), AddressName(address.v),
              AddressName(address.w));
  PrintColour("border", unit.getTextureBorderColour());
  std::printf("filtering %s %s %s\n", FilterName(unit.getTextureFiltering(Ogre::FT_MIN)),
              FilterName(unit.getTextureFiltering(Ogre::FT_MAG)),
              FilterName(unit.getTextureFiltering(Ogre::FT_MIP)));
  std::printf("max_anisotropy %u\n", unit.getTextureAnisotropy());
  std::printf("mipmap_bias %.9g\n", static_cast<double>(unit.getTextureMipmapBias()));
  PrintBlendMode("colour_op_ex", unit.getColourBlendMode());
  PrintBlendMode("alpha_op_ex", unit.getAlphaBlendMode());

  const Ogre::TextureUnitState::EffectMap& effects = unit.getEffects();
  auto env_map = effects.find(Ogre::TextureUnitState::ET_ENVIRONMENT_MAP);
  std::printf("env_map %s\n",
              env_map == effects.end() ? "off" : EnvMapName(env_map->second.subtype));
  std::printf("scroll %.9g %.9g\n", D(unit.getTextureUScroll()), D(unit.getTextureVScroll()));
  std::printf("scale %.9g %.9g\n", D(unit.getTextureUScale()), D(unit.getTextureVScale()));
  std::printf("rotate %.9g\n", D(unit.getTextureRotate().valueDegrees()));
  const Ogre::Matrix4& m = unit.getTextureTransform();
  std::printf("transform");
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) std::printf(" %.9g", D(m[row][column]));
  }
  std::printf("\n");
  for (const auto& [type, effect] : effects) {
    switch (type) {
      case Ogre::TextureUnitState::ET_ENVIRONMENT_MAP:
        break;
      case Ogre::TextureUnitState::ET_PROJECTIVE_TEXTURE:
        std::printf("effect projective\n");
        break;
      case Ogre::TextureUnitState::ET_UVSCROLL:
        std::printf("effect scroll_anim_uv %.9g\n", D(effect.arg1));
        break;
      case Ogre::TextureUnitState::ET_USCROLL:
        std::printf("effect scroll_anim_u %.9g\n", D(effect.arg1));
        break;
      case Ogre::TextureUnitState::ET_VSCROLL:
        std::printf("effect scroll_anim_v %.9g\n", D(effect.arg1));
        break;
      case Ogre::TextureUnitState::ET_ROTATE:
        std::printf("effect rotate_anim %.9g\n", D(effect.arg1));
        break;
      case Ogre::TextureUnitState::ET_TRANSFORM:
        std::printf("effect wave_xform %s %s %.9g %.9g %.9g %.9g\n",
                    TransformTypeName(effect.subtype), WaveName(effect.waveType), D(effect.base),
                    D(effect.frequency), D(effect.phase), D(effect.amplitude));
        break;
    }
  }
}

void PrintPass(unsigned index, const Ogre::Pass& pass) {
  PrintNamed("pass " + std::to_string(index) + " name", pass.getName());
  const Ogre::TrackVertexColourType tracking = pass.getVertexColourTracking();
  PrintPassColour("ambient", pass.getAmbient(), tracking & Ogre::TVC_AMBIENT);
  PrintPassColour("diffuse", pass.getDiffuse(), tracking & Ogre::TVC_DIFFUSE);
  PrintPassColour("specular", pass.getSpecular(), tracking & Ogre::TVC_SPECULAR);
  PrintPassColour("emissive", pass.getSelfIllumination(), tracking & Ogre::TVC_EMISSIVE);
  std::printf("shininess %.9g\n", D(pass.getShininess()));
  std::printf("scene_blend %s %s\n", BlendFactorName(pass.getSourceBlendFactor()),
              BlendFactorName(pass.getDestBlendFactor()));
  // Pass::hasSeparateSceneBlending() of 1.12.10 always returns true (a deprecated stub): the
  // blending is separate when the alpha factors differ from the colour factors.
  const bool separate = pass.getSourceBlendFactorAlpha() != pass.getSourceBlendFactor() ||
                        pass.getDestBlendFactorAlpha() != pass.getDestBlendFactor();
  if (separate) {
    std::printf("separate_alpha_blend %s %s\n", BlendFactorName(pass.getSourceBlendFactorAlpha()),
                BlendFactorName(pass.getDestBlendFactorAlpha()));
  }
  std::printf("depth_check %s\n", OnOff(pass.getDepthCheckEnabled()));
  std::printf("depth_write %s\n", OnOff(pass.getDepthWriteEnabled()));
  std::printf("depth_func %s\n", CompareName(pass.getDepthFunction()));
  std::printf("alpha_rejection %s %u\n", CompareName(pass.getAlphaRejectFunction()),
              unsigned{pass.getAlphaRejectValue()});
  std::printf("cull_hardware %s\n", CullHardwareName(pass.getCullingMode()));
  std::printf("cull_software %s\n", CullSoftwareName(pass.getManualCullingMode()));
  std::printf("lighting %s\n", OnOff(pass.getLightingEnabled()));
  std::printf("shading %s\n", ShadingName(pass.getShadingMode()));
  std::printf("polygon_mode %s\n", PolygonModeName(pass.getPolygonMode()));
  const Ogre::Pass::TextureUnitStates& units = pass.getTextureUnitStates();
  for (unsigned i = 0; i < units.size(); ++i) PrintUnit(i, *units[i]);
}

void PrintMaterial(const Ogre::Material& material) {
  PrintNamed("material", material.getName());
  const Ogre::Material::Techniques& techniques = material.getTechniques();
  for (unsigned t = 0; t < techniques.size(); ++t) {
    const Ogre::Technique& technique = *techniques[t];
    PrintNamed("technique " + std::to_string(t) + " scheme " + OneLine(technique.getSchemeName()) +
                   " lod_index " + std::to_string(technique.getLodIndex()) + " name",
               technique.getName());
    const Ogre::Technique::Passes& passes = technique.getPasses();
    for (unsigned p = 0; p < passes.size(); ++p) PrintPass(p, *passes[p]);
  }
  std::printf("end\n");
}

// Prints every message of the default log while it is attached.
class LogPrinter : public Ogre::LogListener {
 public:
  void messageLogged(const Ogre::String& message, Ogre::LogMessageLevel, bool, const Ogre::String&,
                     bool& skip) override {
    std::printf("log %s\n", OneLine(message).c_str());
    std::fflush(stdout);
    skip = true;
  }
};

struct Arguments {
  std::vector<std::string> locations;
  std::string file;
};

bool ParseArguments(int argc, char** argv, Arguments* arguments) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--location" && i + 1 < argc) {
      arguments->locations.push_back(argv[++i]);
    } else if (arg.rfind("--", 0) == 0 || !arguments->file.empty()) {
      return false;
    } else {
      arguments->file = arg;
    }
  }
  return !arguments->file.empty();
}

int Run(const Arguments& arguments) {
  std::ifstream file(arguments.file, std::ios::binary);
  if (!file) {
    std::fprintf(stderr, "cannot open %s\n", arguments.file.c_str());
    return 2;
  }
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t slash = arguments.file.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : arguments.file.substr(0, slash + 1);
  const std::string base =
      slash == std::string::npos ? arguments.file : arguments.file.substr(slash + 1);

  // The log first (no file, no console), so that Root uses it; then Root without plug-ins or
  // render system, the default materials, and the texture manager of offline tools.
  auto log_manager = std::make_unique<Ogre::LogManager>();
  Ogre::Log* log = log_manager->createLog("oracle.log", true, false, true);
  log->setLogDetail(Ogre::LL_BOREME);
  auto root = std::make_unique<Ogre::Root>("", "", "");
  Ogre::MaterialManager::getSingleton().initialise();
  auto textures = std::make_unique<Ogre::DefaultTextureManager>();
  // A render system would bring its own; the programs of the scripts only need to be named.
  auto programs = std::make_unique<Ogre::GpuProgramManager>();

  Ogre::ResourceGroupManager& groups = Ogre::ResourceGroupManager::getSingleton();
  groups.createResourceGroup(kGroup);
  groups.addResourceLocation(folder, "FileSystem", kGroup);
  for (const std::string& location : arguments.locations) {
    groups.addResourceLocation(location, "FileSystem", kGroup);
  }

  Ogre::DataStreamPtr stream =
      std::make_shared<Ogre::MemoryDataStream>(base, bytes.data(), bytes.size(), false, true);
  LogPrinter printer;
  log->addListener(&printer);
  std::string exception;
  bool threw = false;
  try {
    Ogre::ScriptCompilerManager::getSingleton().parseScript(stream, kGroup);
  } catch (const Ogre::Exception& e) {
    threw = true;
    exception = e.getDescription();
  } catch (const std::exception& e) {
    threw = true;
    exception = e.what();
  }
  log->removeListener(&printer);

  // Materials in creation order: the handle map is ordered by handle, handles count up.
  Ogre::ResourceManager::ResourceMapIterator resources =
      Ogre::MaterialManager::getSingleton().getResourceIterator();
  while (resources.hasMoreElements()) {
    Ogre::ResourcePtr resource = resources.getNext();
    if (resource->getGroup() != kGroup) continue;
    PrintMaterial(static_cast<const Ogre::Material&>(*resource));
  }
  if (threw) std::printf("exception %s\n", OneLine(exception).c_str());
  std::fflush(stdout);

  // Release the group's materials and textures while their managers still exist.
  groups.destroyResourceGroup(kGroup);
  programs.reset();
  textures.reset();
  root.reset();
  return threw ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments arguments;
  if (!ParseArguments(argc, argv, &arguments)) {
    std::fprintf(stderr, "usage: ogre_material_oracle [--location DIR]... FILE.material\n");
    return 2;
  }
  try {
    return Run(arguments);
  } catch (const Ogre::Exception& e) {
    std::fprintf(stderr, "Ogre: %s\n", e.getFullDescription().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
