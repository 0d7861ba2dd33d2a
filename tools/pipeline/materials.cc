// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/pipeline/materials.h"

#include <algorithm>
#include <map>
#include <set>
#include <system_error>

#include "formats/web_plugin.h"
#include "src/base/file_io.h"
#include "src/model/web_material.h"
#include "tools/pipeline/resolve.h"

namespace meshpress::pipeline {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

// The scripts of `folder`, by name; `first` (a file name) ahead of the others when there.
std::vector<fs::path> ScriptsIn(const fs::path& folder, const std::string& first) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder.empty() ? "." : folder, ec))
    if (e.is_regular_file(ec) && Lower(e.path().extension().string()) == ".material")
      found.push_back(folder.empty() ? e.path().filename() : e.path());
  std::sort(found.begin(), found.end(), [&](const fs::path& a, const fs::path& b) {
    const bool fa = a.filename() == first, fb = b.filename() == first;
    if (fa != fb) return fa;
    return a.filename().string() < b.filename().string();
  });
  return found;
}

// A texture file by Resolver's rules, then by its stem with another image extension.
std::optional<Found> FindTexture(const Resolver& resolver, const std::string& name,
                                 bool& other_extension) {
  other_extension = false;
  if (std::optional<Found> f = resolver.Find(name)) return f;
  std::string stem = name;
  std::replace(stem.begin(), stem.end(), '\\', '/');
  const std::size_t dot = stem.rfind('.');
  if (dot != std::string::npos && stem.find('/', dot) == std::string::npos) stem.resize(dot);
  for (const char* ext : {".dds", ".png", ".tga", ".jpg", ".jpeg", ".bmp"})
    if (std::optional<Found> f = resolver.Find(stem + ext)) {
      other_extension = true;
      return f;
    }
  return std::nullopt;
}

std::string Places(const std::vector<fs::path>& folders) {
  std::string s;
  for (const fs::path& f : folders) s += (s.empty() ? "" : ", ") + (f.empty() ? "." : f.string());
  return s;
}

}  // namespace

Status AddMaterials(const LoadRequest& request, model::Bundle& bundle, Diagnostics& diag) {
  const model::Asset& mesh = bundle.meshes[0].asset;
  const fs::path mesh_path(request.path);
  const fs::path mesh_folder = mesh_path.parent_path();
  std::vector<fs::path> script_folders{mesh_folder};
  script_folders.insert(script_folders.end(), request.material_folders.begin(),
                        request.material_folders.end());

  // Read every script once; keep each one's diagnostics for later.
  std::vector<Diagnostics> script_diags;
  std::set<fs::path> seen;
  for (std::size_t f = 0; f < script_folders.size(); ++f) {
    const std::string first = f == 0 ? mesh_path.stem().string() + ".material" : "";
    for (const fs::path& script : ScriptsIn(script_folders[f], first)) {
      std::error_code ec;
      const fs::path canonical = fs::weakly_canonical(script, ec);
      if (!seen.insert(ec ? script : canonical).second) continue;
      Diagnostics d;
      Result<model::BundleMaterialScript> read =
          LoadMaterialScript(script.string(), request.material_folders, d);
      if (!read.ok()) {
        diag.Warn("materials",
                  "the script " + script.string() +
                      " does not read, its materials are missing: " + read.status().ToString());
        continue;
      }
      bundle.material_scripts.push_back(std::move(read).value());
      script_diags.push_back(std::move(d));
    }
  }

  // Material name -> (script, material): the first definition in that order.
  struct Definition {
    std::size_t script, material;
  };
  std::map<std::string, std::vector<Definition>> by_name;
  std::map<std::string, std::vector<Definition>> by_lower_name;
  for (std::size_t s = 0; s < bundle.material_scripts.size(); ++s)
    for (std::size_t m = 0; m < bundle.material_scripts[s].materials.size(); ++m) {
      const std::string& name = bundle.material_scripts[s].materials[m].name;
      by_name[name].push_back({s, m});
      by_lower_name[Lower(name)].push_back({s, m});
    }

  std::vector<std::string> names;  // the mesh's materials, in submesh order, once each
  for (const model::SubMesh& sm : mesh.submeshes)
    if (std::find(names.begin(), names.end(), sm.material) == names.end())
      names.push_back(sm.material);

  std::set<std::size_t> used_scripts;
  for (const std::string& name : names) {
    model::Reference& r = bundle.references.emplace_back();
    r.kind = model::ReferenceKind::kMaterialScript;
    r.name = name;
    r.part = "materials";
    const std::vector<Definition>* defs = nullptr;
    if (auto it = by_name.find(name); it != by_name.end()) {
      defs = &it->second;
    } else if (auto lower = by_lower_name.find(Lower(name)); lower != by_lower_name.end()) {
      defs = &lower->second;
      r.resolution.letter_case = true;
      const model::Material& m =
          bundle.material_scripts[defs->front().script].materials[defs->front().material];
      diag.Note("materials", "material '" + name + "' matched '" + m.name +
                                 "' by ignoring letter case (Ogre 1.12 would not find it)");
    }
    if (defs == nullptr) {
      if (model::BuiltInMaterial(name)) {
        r.built_in = true;
        continue;
      }
      diag.Warn("materials", "material '" + name + "' is defined by no script in " +
                                 Places(script_folders) +
                                 ": Ogre renders it with BaseWhite (white, lit), and so will "
                                 "the output");
      continue;
    }
    const Definition d = defs->front();
    const model::BundleMaterialScript& script = bundle.material_scripts[d.script];
    const model::Material& material = script.materials[d.material];
    r.path = script.file.path;
    r.loaded = d.script;
    r.line = material.at.line;
    used_scripts.insert(d.script);
    if (defs->size() > 1) {
      const Definition& again = (*defs)[1];
      const model::Material& other =
          bundle.material_scripts[again.script].materials[again.material];
      diag.Warn("materials", "material '" + name + "' is defined again in " +
                                 bundle.material_scripts[again.script].file.path.string() + ":" +
                                 std::to_string(other.at.line) + "; the first, in " +
                                 script.file.path.string() + ":" + std::to_string(r.line) +
                                 ", is used (Ogre stops at the second)");
    }

    const model::Technique* technique = model::ChosenTechnique(material);
    if (technique == nullptr) {
      diag.Warn("materials", "material '" + name + "' has no technique with a pass to show: " +
                                 "it becomes the default (white) material");
      continue;
    }
    std::vector<fs::path> texture_folders{script.file.path.parent_path(), mesh_folder};
    texture_folders.insert(texture_folders.end(), request.texture_folders.begin(),
                           request.texture_folders.end());
    const Resolver textures(texture_folders);
    for (const model::TextureUse& use : model::TextureUses(technique->passes[0])) {
      if (use.role == model::TextureRole::kNotATexture) continue;
      model::Reference& t = bundle.references.emplace_back();
      t.kind = model::ReferenceKind::kTexture;
      t.name = use.texture;
      t.part = "textures";
      t.material = name;
      t.role = model::TextureRoleName(use.role);
      bool other_extension = false;
      std::optional<Found> found = FindTexture(textures, use.texture, other_extension);
      if (!found) {
        diag.Warn("textures", "texture '" + use.texture + "' of material '" + name +
                                  "' is in none of " + Places(texture_folders));
        continue;
      }
      t.path = found->path;
      t.resolution = found->resolution;
      if (!found->resolution.exact() || other_extension)
        diag.Note("textures", "texture '" + use.texture + "' of material '" + name + "' found as " +
                                  found->path.string() +
                                  (other_extension ? " (another image type)" : ""));
    }
  }
  for (std::size_t s : used_scripts)
    for (const Warning& w : script_diags[s].warnings())
      if (w.loss) diag.Warn(w.part, w.message);
  return Status::Ok();
}

model::WebMaterials WebMaterialsOf(const model::Bundle& bundle, Diagnostics& diag) {
  model::WebMaterials out;
  std::map<fs::path, std::optional<std::size_t>> images;  // file -> its image, once each
  auto image_of = [&](const fs::path& file) -> std::optional<std::size_t> {
    auto [it, fresh] = images.emplace(file, std::nullopt);
    if (!fresh) return it->second;
    Result<std::vector<std::uint8_t>> bytes = ReadFile(file.string());
    if (!bytes.ok()) {
      diag.Warn("textures", bytes.status().ToString() + ": the texture is left out");
      return std::nullopt;
    }
    Result<formats::image::WebImage> web =
        formats::web::ToWebImage(*bytes, file.filename().string(), diag);
    if (!web.ok()) {
      diag.Warn("textures",
                file.string() + ": " + web.status().ToString() + ": the texture is left out");
      return std::nullopt;
    }
    model::WebImage& image = out.images.emplace_back();
    image.name = file.filename().string();
    image.bytes = std::move(web->bytes);
    image.mime_type = std::move(web->mime_type);
    it->second = out.images.size() - 1;
    return it->second;
  };
  for (const model::Reference& r : bundle.references) {
    if (r.kind != model::ReferenceKind::kMaterialScript) continue;
    model::WebMaterial w;
    if (r.loaded && *r.loaded < bundle.material_scripts.size()) {
      const model::BundleMaterialScript& script = bundle.material_scripts[*r.loaded];
      const model::Material* m = nullptr;
      for (const model::Material& candidate : script.materials)
        if (candidate.at.line == r.line && (candidate.name == r.name || r.resolution.letter_case))
          m = &candidate;
      w = m != nullptr ? model::ToWebMaterial(*m, diag) : model::DefaultWebMaterial(r.name);
      w.name = r.name;  // as the mesh names it
    } else {
      w = model::DefaultWebMaterial(r.name);
    }
    for (std::optional<model::WebTextureRef>* slot :
         {&w.base_colour_texture, &w.emissive_texture, &w.normal_texture,
          &w.metal_roughness_texture, &w.occlusion_texture}) {
      if (!*slot) continue;
      for (const model::Reference& t : bundle.references)
        if (t.kind == model::ReferenceKind::kTexture && t.material == r.name &&
            t.name == (*slot)->texture && t.path) {
          if (std::optional<std::size_t> image = image_of(*t.path)) (*slot)->image = *image;
          break;
        }
    }
    out.materials.push_back(std::move(w));
  }
  return out;
}

}  // namespace meshpress::pipeline
