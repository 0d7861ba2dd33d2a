#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Whole-process time and peak memory of binary -> XML and XML -> binary, meshpress against
# OgreXMLConverter in the same run, several runs each, medians and ratios (markdown on stdout).
#   tools/bench/xml_speed.sh [MESH] [RUNS]     (default ../shared/corpus/ogre/models_sibenik.mesh, 7)
set -euo pipefail
cd "$(dirname "$0")/../.."
mesh=${1:-../shared/corpus/ogre/models_sibenik.mesh}
runs=${2:-7}
bin=build/tools/meshpress
parse_only=build/tools/bench/xml_parse_only
[[ -x $bin && -x $parse_only ]] || { echo "build first: cmake --build build" >&2; exit 1; }
command -v OgreXMLConverter >/dev/null || { echo "needs ogre-1.12-tools" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$mesh" "$work/in.mesh"
"$bin" convert "$work/in.mesh" "$work/ours.mesh.xml"
OgreXMLConverter -q -log /dev/null "$work/in.mesh" "$work/ogre.mesh.xml"

# measure NAME CMD...: appends "seconds kilobytes" of one run to $work/NAME
measure() {
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$work/t" "$@" >/dev/null 2>&1
  cat "$work/t" >> "$work/$name"
}
for ((i = 0; i < runs; i++)); do  # interleaved, so both tools see the same machine state
  measure ours_m2x "$bin" convert "$work/in.mesh" "$work/o1.mesh.xml"
  measure ogre_m2x OgreXMLConverter -q -log /dev/null "$work/in.mesh" "$work/o2.mesh.xml"
  measure ours_x2m "$bin" convert "$work/ours.mesh.xml" "$work/o3.mesh"
  measure ogre_x2m OgreXMLConverter -q -log /dev/null "$work/ogre.mesh.xml" "$work/o4.mesh"
  "$parse_only" "$work/ours.mesh.xml" >> "$work/tinyxml2"
done
median() { sort -n | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
col() { awk -v c="$2" '{print $c}' "$work/$1" | median; }
printf 'Input: `%s` (%s bytes), XML %s bytes (ours) / %s bytes (Ogre), %d runs, medians.\n\n' \
  "$(basename "$mesh")" "$(stat -c %s "$mesh")" "$(stat -c %s "$work/ours.mesh.xml")" \
  "$(stat -c %s "$work/ogre.mesh.xml")" "$runs"
echo '| direction | meshpress s | OgreXMLConverter s | speed-up | meshpress peak MB | Ogre peak MB |'
echo '| --- | --- | --- | --- | --- | --- |'
for d in m2x x2m; do
  ot=$(col ours_$d 1); gt=$(col ogre_$d 1); om=$(col ours_$d 2); gm=$(col ogre_$d 2)
  label=$([[ $d == m2x ]] && echo "binary -> XML" || echo "XML -> binary")
  awk -v l="$label" -v ot="$ot" -v gt="$gt" -v om="$om" -v gm="$gm" \
    'BEGIN {printf "| %s | %.3f | %.3f | %.2fx | %.1f | %.1f |\n", l, ot, gt, gt/ot, om/1024, gm/1024}'
done
pt=$(col tinyxml2 1); pm=$(col tinyxml2 2)
awk -v pt="$pt" -v pm="$pm" 'BEGIN {printf "\ntinyxml2 alone (parse into its DOM, in-process): %.3f s, peak %.1f MB.\n", pt, pm/1024}'
