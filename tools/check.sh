#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite, as CI runs it (.ci/run calls this): installs the dependencies, builds
# with -Werror, checks the includes against the layer table, runs the tests (with the
# installed package's), runs them again under ASan+UBSan, runs every libFuzzer target for
# 60 s (two at a time), and checks the formatting. The builds are
# CMakePresets.json's.
#   tools/check.sh            everything
#   tools/check.sh --quick    dependencies, plain build, includes and tests only
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
[[ "${1:-}" == "--quick" ]] && quick=1
jobs=$(nproc)
fuzz_seconds=${MESHPRESS_FUZZ_SECONDS:-60}

step() { printf '\n==== %s (%s)\n' "$1" "$(date +%T)"; }

step "dependencies"
tools/install-deps.sh

step "build (RelWithDebInfo, -Werror)"
cmake --preset default >/dev/null
cmake --build --preset default -j "$jobs"

step "includes (the layer table)"
python3 tools/check_includes.py

step "tests"
ctest --preset default -j "$jobs"
((quick)) && exit 0

step "format"
mapfile -t sources < <(git ls-files '*.cc' '*.h')
clang-format --dry-run --Werror "${sources[@]}"

step "build (ASan+UBSan)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"

step "tests (ASan+UBSan)"
ctest --preset asan -j "$jobs"

step "fuzz (${fuzz_seconds} s per target)"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs"
run_fuzzer() {  # name seed-folder [more libFuzzer flags]
  local work name=$1 seeds=$2
  shift 2
  work=$(mktemp -d)
  if ! build-fuzz/tools/fuzz/"$name" -max_total_time="$fuzz_seconds" -max_len=262144 \
      -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix="$work/" "$@" \
      "$work" "$seeds" >"$work/log" 2>&1; then
    tail -50 "$work/log"
    echo "fuzzer $name failed; crashing inputs (base64, so that a CI log reproduces them):"
    for f in "$work"/crash-* "$work"/timeout-* "$work"/oom-* "$work"/leak-*; do
      [ -e "$f" ] || continue
      echo "$f ($(stat -c %s "$f") bytes):"; head -c 65536 "$f" | base64 -w 100
    done
    return 1
  fi
  grep -E "^(Done|stat::number_of_executed_units)|oom/timeout/crash" "$work/log" | tail -2 |
    sed "s/^/$name: /"
  rm -rf "$work"
}
# Two at a time, one per core (each fuzzer is one process on one core).
failed=0
run_fuzzer fuzz_ogre_binary ../shared/corpus/ogre & first=$!
run_fuzzer fuzz_ogre_xml tools/fuzz/seeds/ogre_xml & second=$!
wait "$first" || failed=1
wait "$second" || failed=1
# fuzz_web reads .glb and .drc through Debian's libdraco 1.5.5, whose bitstream decoder has a
# slow path no check of ours can bound (a count read from the file drives a loop that runs on
# past the data: up to about 10 s and 256 MB per texture coordinate attribute; README, "Web
# delivery"). So that target runs in fork mode, where such a unit is counted and skipped; a
# crash or a sanitizer report still fails the run. Its seeds are publish's own output for a
# few corpus meshes.
web_seeds=$(mktemp -d)
seed() {  # mesh output [publish options]: publish's warnings are not this step's business
  local log
  if ! log=$(build/tools/meshpress publish "../shared/corpus/ogre/$1.mesh" "$web_seeds/$2" \
      "${@:3}" 2>&1); then
    echo "$log"; echo "making the fuzz_web seed $2 failed"; exit 1
  fi
}
for m in models_cube models_ninja models_knot PCZAppMedia_ROOM_NX testmirroreduvmesh; do
  seed "$m" "$m.drc"
  seed "$m" "$m.glb"
  seed "$m" "$m.plain.glb" --no-draco
done
run_fuzzer fuzz_max3ds ../shared/corpus/3ds & first=$!
run_fuzzer fuzz_web "$web_seeds" -fork=1 -ignore_timeouts=1 -ignore_ooms=1 & second=$!
wait "$first" || failed=1
wait "$second" || failed=1
rm -rf "$web_seeds"
# fuzz_ogre_skeleton reads binary skeletons and, for inputs starting with '<', .skeleton.xml.
# Its seeds: the corpus skeletons (v1.10, little-endian), OgreXMLConverter's XML of the small
# ones and its big-endian v1.80 binaries of that XML, and our own XML of them (the mp: extras).
skeleton_seeds=$(mktemp -d)
cp ../shared/corpus/ogre-media/models/*.skeleton "$skeleton_seeds/"
for s in fish penguin robot spine.mesh; do
  log=$skeleton_seeds/converter.log xml=$skeleton_seeds/$s.skeleton.xml
  if ! { OgreXMLConverter -q -log "$log" "../shared/corpus/ogre-media/models/$s.skeleton" "$xml" &&
         OgreXMLConverter -q -log "$log" -E big -o "$xml" "$skeleton_seeds/$s.v180big.skeleton"
       } >/dev/null 2>&1; then
    cat "$log"; echo "making the fuzz_ogre_skeleton seeds of $s failed"; exit 1
  fi
  build/tools/meshpress convert "../shared/corpus/ogre-media/models/$s.skeleton" \
    "$skeleton_seeds/$s.ours.skeleton.xml" >/dev/null
done
rm -f "$skeleton_seeds/converter.log"
# fuzz_ogre_material: every corpus material script (the packs' too) as seeds.
material_seeds=$(mktemp -d)
find ../shared/corpus/ogre-media -name '*.material' -exec cp {} "$material_seeds/" \;
run_fuzzer fuzz_ogre_skeleton "$skeleton_seeds" & first=$!
run_fuzzer fuzz_ogre_material "$material_seeds" & second=$!
wait "$first" || failed=1
wait "$second" || failed=1
rm -rf "$skeleton_seeds" "$material_seeds"
# fuzz_image: every Ogre media image (materials/textures and the packs) as seeds. It has no
# partner yet, so it runs in fork mode with two workers, one per core; the next target pairs
# with it instead (then without -fork).
image_seeds=$(mktemp -d)
find ../shared/corpus/ogre-media -type f \( -iname '*.png' -o -iname '*.jpg' -o -iname '*.jpeg' \
  -o -iname '*.tga' -o -iname '*.dds' -o -iname '*.bmp' \) -exec cp {} "$image_seeds/" \;
run_fuzzer fuzz_image "$image_seeds" -fork=2 || failed=1
rm -rf "$image_seeds"
((failed == 0)) || { echo "a fuzzer failed (see above)"; exit 1; }

step "all checks passed"
