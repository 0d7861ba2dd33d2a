// SPDX-License-Identifier: GPL-3.0-or-later
// Test helpers on Assets: which part differs, and forgetting parts a warning named.
#pragma once

#include <set>
#include <string>

#include "src/base/diagnostics.h"
#include "src/model/asset.h"

namespace meshpress::testing {

// "" when equal; else the first differing part ("submeshes[2].geometry.buffers[0]", ...).
std::string AssetDifference(const model::Asset& a, const model::Asset& b);

// The parts named by the loss warnings of `diag`.
std::set<std::string> NamedParts(const Diagnostics& diag);

// Makes `a` (the source) and `b` (after a conversion) comparable where the warnings named a
// loss: what the named parts lost is removed from `a` in the way the writer documents it
// (pose normals zeroed and flagged absent, LOD dropped...). Also equalises `source`.
// The parts ForgetNamedParts knows; a warning naming any other loss fails the tests.
inline const std::set<std::string> kForgettableParts = {
    "lod", "lod_strategy", "lod_values", "pose_normals", "morph_normals", "edge_lists"};
void ForgetNamedParts(const std::set<std::string>& parts, model::Asset& a, model::Asset& b);

}  // namespace meshpress::testing
