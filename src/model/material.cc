// SPDX-License-Identifier: GPL-3.0-or-later
#include "src/model/material.h"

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

}  // namespace meshpress::model
