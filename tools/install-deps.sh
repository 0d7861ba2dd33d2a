#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The one list of Debian 12 packages meshpress needs to build, test and benchmark.
# Usage: tools/install-deps.sh            build + test dependencies
#        tools/install-deps.sh --bench    also the tools the benchmarks compare against
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config
  # libraries
  libcli11-dev libtinyxml2-dev libfast-float-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # the optimizer: constrained Delaunay triangulation with exact predicates
  libcgal-dev libgmp-dev libmpfr-dev
  # fuzzing (libFuzzer) and sanitizers with clang
  clang libclang-rt-14-dev
  # real clients the tests check our output against
  ogre-1.12-tools assimp-utils lib3ds-dev
)
if [[ "${1:-}" == "--bench" ]]; then
  packages+=(hyperfine time libmeshoptimizer-dev blender)
fi

export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
