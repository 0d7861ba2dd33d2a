// SPDX-License-Identifier: GPL-3.0-or-later
// The records' per-vertex tables (the first step of BuildRecords, internal to src/records).
#pragma once

#include "src/model/asset.h"
#include "src/records/triangle_records.h"

namespace meshpress::records {

// Fills out.positions (every geometry's positions welded by value, asset-wide), their bounds
// (out.lo, out.hi, out.radius2) and out.geometries: per geometry (shared, then each
// submesh's own) its welded position ids, skin set ids, attribute columns and moving
// vertices. A geometry without a readable position element, or with an element of unknown
// type or outside its buffer, is left not `present`. Cost O(v log v) for v vertices (the
// skin sets are sorted; welding is O(v) expected).
void BuildGeometryRecords(const model::Asset& asset, AssetRecords& out);

}  // namespace meshpress::records
