#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Whole-process time and peak memory of .skeleton -> .skeleton.xml and back, meshpress against
# OgreXMLConverter 1.12 in the same run (markdown on stdout). Time: hyperfine's mean (RUNS runs
# after 3 warm-ups, no shell); memory: peak RSS of one run (/usr/bin/time). XML -> binary: each
# tool reads its own XML (OgreXMLConverter with -o, so that it does only what we do: no
# animation optimiser), and meshpress Ogre's XML too. Needs tools/install-deps.sh --bench.
#   tools/bench/skeleton_speed.sh [RUNS] [SKELETON...]
#     (default 30 runs; Sinbad's and jaiqua's skeletons from ../shared/corpus/ogre-media)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-30}
shift || true
media=../shared/corpus/ogre-media
(($# > 0)) || set -- "$media/packs/Sinbad/Sinbad.skeleton" "$media/models/jaiqua.skeleton"
bin=$PWD/build/tools/meshpress
[[ -x $bin ]] || { echo "build first: cmake --build build" >&2; exit 1; }
for tool in OgreXMLConverter hyperfine jq /usr/bin/time; do
  command -v "$tool" >/dev/null || { echo "needs $tool (tools/install-deps.sh --bench)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mean_ms() {  # command...: hyperfine's mean in ms
  hyperfine -N -w 3 -r "$runs" --export-json "$work/h.json" "$*" >/dev/null 2>&1
  jq '.results[0].mean * 1000' "$work/h.json"
}
peak_mb() {  # command...: peak RSS in MB of one run
  /usr/bin/time -f "%M" -o "$work/t" "$@" >/dev/null 2>&1
  awk '{printf "%.1f", $1 / 1024}' "$work/t"
}
row() {  # label "ours command" "ogre command"
  local ot gt om gm
  ot=$(mean_ms $2); gt=$(mean_ms $3)
  # shellcheck disable=SC2086 # the commands are words
  om=$(peak_mb $2); gm=$(peak_mb $3)
  awk -v l="$1" -v ot="$ot" -v gt="$gt" -v om="$om" -v gm="$gm" 'BEGIN {
    printf "| %s | %.1f | %.1f | %.1fx | %.1f | %.1f | %.1fx |\n", l, ot, gt, gt/ot, om, gm, gm/om }'
}

echo "$runs runs each after 3 warm-ups, hyperfine means; peak RSS of one run."
echo
echo '| file, direction | meshpress ms | OgreXMLConverter ms | speed-up | meshpress peak MB | Ogre peak MB | less memory |'
echo '| --- | --- | --- | --- | --- | --- | --- |'
ogre="OgreXMLConverter -q -log /dev/null"
row "start-up: meshpress --version, OgreXMLConverter on fish.skeleton (672 B)" "$bin --version" \
  "$ogre $media/models/fish.skeleton $work/fish.skeleton.xml"
for skel in "$@"; do
  name=$(basename "$skel" .skeleton)
  cp "$skel" "$work/in.skeleton"
  "$bin" convert "$work/in.skeleton" "$work/ours.skeleton.xml"
  $ogre "$work/in.skeleton" "$work/ogre.skeleton.xml"
  row "$name ($(stat -c %s "$skel") B), binary -> XML" \
    "$bin convert $work/in.skeleton $work/o1.skeleton.xml" \
    "$ogre $work/in.skeleton $work/o2.skeleton.xml"
  row "$name, XML -> binary (own XML)" "$bin convert $work/ours.skeleton.xml $work/o3.skeleton" \
    "$ogre -o $work/ogre.skeleton.xml $work/o4.skeleton"
  row "$name, XML -> binary (Ogre's XML)" "$bin convert $work/ogre.skeleton.xml $work/o5.skeleton" \
    "$ogre -o $work/ogre.skeleton.xml $work/o4.skeleton"
done
