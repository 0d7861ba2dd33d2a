#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress optimize against meshopt_simplify (target error 1e-6) and Blender 3.4 limited
# dissolve + triangulate (operators timed in-process) on the samples and two corpus meshes,
# in one run, and meshpress's whole-process time and peak memory. Markdown on stdout. Needs
# `tools/install-deps.sh --bench` and a build.
#   tools/bench/optimize_bench.sh [ANGLE_DEG]     (Blender's angle limit, default 0.1)
set -euo pipefail
cd "$(dirname "$0")/../.."
angle=${1:-0.1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/samples/make_samples "$work" >/dev/null
meshes=("$work/pyramid.mesh" "$work/horseshoe.mesh" "$work/bogie.mesh"
        ../shared/corpus/ogre/models_tudorhouse.mesh ../shared/corpus/ogre/models_sibenik.mesh)
build/tools/bench/optimize_compare --obj "$work" --runs 31 "${meshes[@]}"
# Whole process: `meshpress optimize IN OUT` (read, optimize, write), hyperfine's median of 15
# runs after 2 warm-ups, and the peak RSS of one run.
if command -v hyperfine >/dev/null && command -v jq >/dev/null; then
  printf '\nWhole process, `meshpress optimize IN OUT`:\n\n'
  echo '| mesh | median ms | peak RSS MB |'
  echo '| --- | --- | --- |'
  for m in "${meshes[@]}"; do
    name=$(basename "$m")
    hyperfine -N -w 2 -r 15 --export-json "$work/hf.json" \
      "build/tools/meshpress optimize $m $work/$name.opt.mesh" >/dev/null 2>&1
    ms=$(jq '.results[0].median * 1000' "$work/hf.json")
    rss=$( { /usr/bin/time -f %M build/tools/meshpress optimize "$m" "$work/$name.opt.mesh" \
             2>&1 >/dev/null; } | tail -1)
    printf '| %s | %.2f | %.1f |\n' "$name" "$ms" "$(awk -v k="$rss" 'BEGIN { print k / 1024 }')"
  done
fi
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
