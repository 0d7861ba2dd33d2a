// SPDX-License-Identifier: GPL-3.0-or-later
// Checks every reference and byte range of a .glb that Draco's glTF decoder follows.
#pragma once

#include <cstdint>
#include <span>

#include "src/base/status.h"

namespace meshpress::formats::gltf {

// kInvalidInput naming the first problem, or Ok. Buffers and images with URIs are refused
// (a .glb is read from its own bytes only).
Status CheckGlb(std::span<const std::uint8_t> glb);

}  // namespace meshpress::formats::gltf
