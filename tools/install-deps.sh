#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The one list of Debian 12 packages meshpress needs to build, test and benchmark.
# Usage: tools/install-deps.sh            build + test dependencies
#        tools/install-deps.sh --bench    also the tools the benchmarks compare against
set -euo pipefail

packages=(
  # build; python3 runs the include check (tools/check_includes.py)
  build-essential cmake ninja-build pkg-config python3
  # libraries
  libcli11-dev libtinyxml2-dev libfast-float-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # tools/bench/glb_error (meshopt-compressed .glb), whose measurement a test compares with
  # publish's report
  libmeshoptimizer-dev
  # the optimizer: constrained Delaunay triangulation with exact predicates
  libcgal-dev libgmp-dev libmpfr-dev
  # web delivery: Draco (its glTF headers need Eigen and tinygltf)
  libdraco-dev libeigen3-dev libtinygltf-dev nlohmann-json3-dev
  # the glTF publisher's textures (formats/image; stb_image, above, decodes PNG, JPEG, TGA
  # and BMP): DDS blocks, PNG encoding, the CRCs of the PNG files passed through
  libsquish-dev libpng-dev zlib1g-dev
  # fuzzing (libFuzzer) and sanitizers with clang
  clang libclang-rt-14-dev
  # real clients the tests check our output against
  ogre-1.12-tools assimp-utils lib3ds-dev draco
  # OgreMain itself: tests/ogre_skeleton_oracle poses skeletons as Ogre does
  libogre-1.12-dev
  # the browser test (tools/viewer): Debian's Chromium, driven by playwright-core from npm
  chromium nodejs
)
if [[ "${1:-}" == "--bench" ]]; then
  packages+=(hyperfine time blender gltfpack jq)
fi

export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
if ((${#missing[@]})); then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm packages of the viewer and the browser test (three, playwright-core, gltf-validator),
# exactly as package-lock.json pins them. Never a browser download: Chromium is Debian's.
# (Debian's nodejs comes without npm; NodeSource's has it built in and conflicts with Debian's.)
if ! command -v npm >/dev/null; then
  $SUDO apt-get install -y -qq --no-install-recommends npm
fi
viewer="$(dirname "$0")/viewer"
if [[ -f "$viewer/package-lock.json" ]]; then
  (cd "$viewer" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
fi
