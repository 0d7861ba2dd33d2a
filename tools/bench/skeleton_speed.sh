#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Whole-process time and peak memory of .skeleton -> .skeleton.xml and back, meshpress against
# OgreXMLConverter in the same run (interleaved), several runs each, medians and ratios
# (markdown on stdout). XML -> binary: each tool reads its own XML (OgreXMLConverter with -o,
# so that it does only what we do: no animation optimiser), and meshpress Ogre's XML too.
#   tools/bench/skeleton_speed.sh [RUNS] [SKELETON...]
#     (default 9 runs; Sinbad's and jaiqua's skeletons from ../shared/corpus/ogre-media)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-9}
shift || true
media=../shared/corpus/ogre-media
(($# > 0)) || set -- "$media/packs/Sinbad/Sinbad.skeleton" "$media/models/jaiqua.skeleton"
bin=build/tools/meshpress
[[ -x $bin ]] || { echo "build first: cmake --build build" >&2; exit 1; }
command -v OgreXMLConverter >/dev/null || { echo "needs ogre-1.12-tools" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# measure NAME CMD...: appends "seconds kilobytes" of one run to $work/NAME
measure() {
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$work/t" "$@" >/dev/null 2>&1
  cat "$work/t" >> "$work/$name"
}
median() { sort -n | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
col() { awk -v c="$2" '{print $c}' "$work/$1" | median; }
row() {  # label ours-file ogre-file
  local ot gt om gm
  ot=$(col "$2" 1); gt=$(col "$3" 1); om=$(col "$2" 2); gm=$(col "$3" 2)
  awk -v l="$1" -v ot="$ot" -v gt="$gt" -v om="$om" -v gm="$gm" 'BEGIN {
    printf "| %s | %.3f | %.3f | %.1fx | %.1f | %.1f | %.1fx |\n", l, ot, gt, gt/ot, om/1024,
      gm/1024, gm/om }'
}

echo "$runs runs each, medians; whole process (/usr/bin/time: elapsed, peak RSS)."
echo
echo '| file, direction | meshpress s | OgreXMLConverter s | speed-up | meshpress peak MB | Ogre peak MB | less memory |'
echo '| --- | --- | --- | --- | --- | --- | --- |'
for skel in "$@"; do
  name=$(basename "$skel" .skeleton)
  rm -f "$work"/ours_* "$work"/ogre_*
  cp "$skel" "$work/in.skeleton"
  "$bin" convert "$work/in.skeleton" "$work/ours.skeleton.xml"
  OgreXMLConverter -q -log /dev/null "$work/in.skeleton" "$work/ogre.skeleton.xml"
  for ((i = 0; i < runs; i++)); do
    measure ours_b2x "$bin" convert "$work/in.skeleton" "$work/o1.skeleton.xml"
    measure ogre_b2x OgreXMLConverter -q -log /dev/null "$work/in.skeleton" "$work/o2.skeleton.xml"
    measure ours_x2b "$bin" convert "$work/ours.skeleton.xml" "$work/o3.skeleton"
    measure ogre_x2b OgreXMLConverter -q -o -log /dev/null "$work/ogre.skeleton.xml" \
      "$work/o4.skeleton"
    measure ours_ox2b "$bin" convert "$work/ogre.skeleton.xml" "$work/o5.skeleton"
  done
  row "$name ($(stat -c %s "$skel") B), binary -> XML" ours_b2x ogre_b2x
  row "$name, XML -> binary (own XML)" ours_x2b ogre_x2b
  row "$name, XML -> binary (Ogre's XML)" ours_ox2b ogre_x2b
done
