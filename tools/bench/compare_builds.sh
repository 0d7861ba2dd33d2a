#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Two builds of meshpress against each other in one run, alternating, so that both see the
# same machine state: the optimizer in process (optimize_compare --ours-only, its median of 31)
# on the benchmark meshes, and whole-process time and peak RSS of `convert` binary -> XML and
# XML -> binary. Medians of ROUNDS rounds and the ratio NEW / OLD (markdown on stdout).
#   tools/bench/compare_builds.sh OLD_BUILD_DIR NEW_BUILD_DIR [ROUNDS]   (default 7)
set -euo pipefail
old=$(realpath "$1")
new=$(realpath "$2")
rounds=${3:-7}
cd "$(dirname "$0")/../.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$new/samples/make_samples" "$work" >/dev/null
meshes=("$work/pyramid.mesh" "$work/horseshoe.mesh" "$work/bogie.mesh"
        ../shared/corpus/ogre/models_tudorhouse.mesh ../shared/corpus/ogre/models_sibenik.mesh)
xml_mesh=../shared/corpus/ogre/models_sibenik.mesh
"$old/tools/meshpress" convert "$xml_mesh" "$work/in.mesh.xml"

# optimize_ms BUILD MESH: the in-process median (ms) optimize_compare prints for MESH
optimize_ms() {
  "$1/tools/bench/optimize_compare" --ours-only --runs 31 "$2" |
    awk -F"|" 'NR > 2 && NF > 5 {gsub(/ /, "", $5); print $5; exit}'
}
# process BUILD NAME ARGS...: appends "seconds kilobytes" of one run to $work/NAME
process() {
  local build=$1 name=$2
  shift 2
  /usr/bin/time -f "%e %M" -o "$work/t" "$build/tools/meshpress" "$@" >/dev/null 2>&1
  cat "$work/t" >>"$work/$name"
}
for ((r = 0; r < rounds; r++)); do
  for side in old new; do
    build=${!side}
    for m in "${meshes[@]}"; do
      optimize_ms "$build" "$m" >>"$work/$side.opt.$(basename "$m")"
    done
    process "$build" "$side.m2x" convert "$xml_mesh" "$work/$side.mesh.xml"
    process "$build" "$side.x2m" convert "$work/in.mesh.xml" "$work/$side.mesh"
  done
done
median() { sort -n | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
col() { awk -v c="$2" '{print $c}' "$work/$1" | median; }
printf '%d rounds, alternating; medians.\n\n' "$rounds"
echo '| what | old | new | new / old |'
echo '| --- | --- | --- | --- |'
for m in "${meshes[@]}"; do
  n=$(basename "$m")
  awk -v n="$n" -v o="$(col "old.opt.$n" 1)" -v w="$(col "new.opt.$n" 1)" \
    'BEGIN {printf "| optimize %s, in-process ms | %.4f | %.4f | %.3f |\n", n, o, w, w / o}'
done
for d in m2x x2m; do
  label=$([[ $d == m2x ]] && echo "binary -> XML" || echo "XML -> binary")
  awk -v l="$label" -v o="$(col "old.$d" 1)" -v w="$(col "new.$d" 1)" \
    'BEGIN {printf "| %s (sibenik), whole process s | %.3f | %.3f | %.3f |\n", l, o, w, w / o}'
  awk -v l="$label" -v o="$(col "old.$d" 2)" -v w="$(col "new.$d" 2)" \
    'BEGIN {printf "| %s (sibenik), peak RSS MB | %.1f | %.1f | %.3f |\n", l, o / 1024, w / 1024, w / o}'
done
