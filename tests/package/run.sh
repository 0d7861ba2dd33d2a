#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs a build into a temporary prefix and builds tests/package/consumer.cc against it
# twice, with find_package(meshpress) and with `pkg-config --cflags --libs meshpress`; each
# program optimizes MESH and writes a .glb, which must be valid glTF and read back.
#   tests/package/run.sh BUILD_DIR MESH     (CXX: the compiler, default c++)
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 BUILD_DIR MESH" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
build=$1 mesh=$2
cxx=${CXX:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null

# 1. CMake: find_package(meshpress) and meshpress::meshpress.
cmake -S "$here" -B "$work/cmake" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release >"$work/cmake.log" 2>&1 ||
  { cat "$work/cmake.log"; exit 1; }
cmake --build "$work/cmake" >>"$work/cmake.log" 2>&1 || { cat "$work/cmake.log"; exit 1; }

# 2. pkg-config, on a plain compiler command line.
pc=$(find "$prefix" -name meshpress.pc)
[[ -n "$pc" ]] || { echo "no meshpress.pc under $prefix"; exit 1; }
flags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs meshpress)
echo "pkg-config --cflags --libs meshpress: $flags"
# shellcheck disable=SC2086 # the flags are words
"$cxx" -std=c++20 -O2 "$here/consumer.cc" -o "$work/consumer_pc" $flags

check_glb() {  # file: the glTF binary header (magic, version 2, length) and a read-back
  local file=$1 magic version length
  magic=$(head -c 4 "$file")
  version=$(od -An -tu4 -j4 -N4 "$file" | tr -d ' ')
  length=$(od -An -tu4 -j8 -N4 "$file" | tr -d ' ')
  [[ "$magic" == glTF && "$version" == 2 && "$length" == "$(stat -c %s "$file")" ]] ||
    { echo "$file: not a glTF 2.0 binary (magic '$magic', version $version, length $length)"; exit 1; }
  "$prefix/bin/meshpress" info "$file" >/dev/null
}
# The consumers write .glb through the installed web plug-in module (the prefix is not the
# configured one, so they are told where it is; the installed tool finds it by itself).
plugin=$(find "$prefix" -name meshpress_web.so)
[[ -n "$plugin" ]] || { echo "no meshpress_web.so under $prefix"; exit 1; }
MESHPRESS_WEB_PLUGIN=$plugin "$work/cmake/consumer" "$mesh" "$work/cmake.glb"
MESHPRESS_WEB_PLUGIN=$plugin "$work/consumer_pc" "$mesh" "$work/pc.glb"
check_glb "$work/cmake.glb"
check_glb "$work/pc.glb"
cmp "$work/cmake.glb" "$work/pc.glb"
echo "package: find_package and pkg-config consumers wrote the same valid .glb"
