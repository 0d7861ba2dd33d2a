#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress optimize against meshopt_simplify (target error 1e-6) and Blender 3.4 limited
# dissolve + triangulate (operators timed in-process) on the samples and two corpus meshes,
# in one run. Markdown on stdout. Needs `tools/install-deps.sh --bench` and a build.
#   tools/bench/optimize_bench.sh [ANGLE_DEG]     (Blender's angle limit, default 0.1)
set -euo pipefail
cd "$(dirname "$0")/../.."
angle=${1:-0.1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/samples/make_samples "$work" >/dev/null
meshes=("$work/pyramid.mesh" "$work/horseshoe.mesh" "$work/bogie.mesh"
        ../shared/corpus/ogre/models_tudorhouse.mesh ../shared/corpus/ogre/models_sibenik.mesh)
build/tools/bench/optimize_compare --obj "$work" "${meshes[@]}"
if command -v blender >/dev/null; then
  printf '\nBlender %s, limited dissolve (angle %s degrees) + triangulate:\n\n' \
    "$(blender --version 2>/dev/null | head -1 | awk '{print $2}')" "$angle"
  echo '| mesh | Blender after | Blender s (operators) | Blender distance |'
  echo '| --- | --- | --- | --- |'
  for m in "${meshes[@]}"; do
    name=$(basename "$m")
    r=$(blender -b --factory-startup --python tools/bench/blender_dissolve.py -- \
          "$work/$name.obj" "$work/$name.blender.obj" "$angle" 2>/dev/null | grep '^RESULT')
    d=$(build/tools/bench/optimize_compare --obj-distance "$work/$name.obj" "$work/$name.blender.obj")
    echo "| $name | $(echo "$r" | awk '{print $2}') | $(echo "$r" | awk '{print $3}') | $d |"
  done
fi
