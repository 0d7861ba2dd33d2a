#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs every command of a meshpress binary on every corpus file and sample into a folder, so
# that two builds can be compared for identical behaviour (a refactoring must change nothing):
#   tools/bench/snapshot.sh BINARY OUTDIR [CORPUS]
#   diff -r OUTDIR_BEFORE OUTDIR_AFTER && echo identical
# Each run keeps its output files, stdout, stderr and exit code; timings ("seconds", "N.NNN s")
# are blanked, since they are the only thing allowed to differ, and so are the folders of the
# samples and of OUTDIR.
set -uo pipefail
bin=$(realpath "$1")
out=$2
corpus=${3:-$(dirname "$0")/../../../shared/corpus}
corpus=$(realpath "$corpus")
mkdir -p "$out"
out=$(realpath "$out")
samples=$(mktemp -d)
"$(dirname "$bin")/../samples/make_samples" "$samples" >/dev/null

blank_times() {  # file...: the only values that may differ between two runs
  sed -i -E -e 's/"seconds": *[-0-9.e+]+/"seconds": 0/g' -e 's/[0-9]+\.[0-9]+ s$/T s/' \
    -e "s#$samples#SAMPLES#g" -e "s#$out#OUT#g" "$@"
}

run() {  # name command...: runs one command in $dir, keeping its stdout, stderr and exit code
  local name=$1
  shift
  (cd "$dir" && "$bin" "$@" >"$name.stdout" 2>"$name.stderr")
  echo $? >"$dir/$name.rc"
  blank_times "$dir/$name.stdout" "$dir/$name.stderr"
}

snapshot() {  # input file
  local in=$1 base
  base=$(basename "$in")
  dir="$out/$base"
  mkdir -p "$dir"
  run info info "$in"
  run info_json info --json "$in"
  run records_json records --json "$in"
  run to_xml convert "$in" out.mesh.xml
  run to_mesh convert "$in" out.mesh
  run to_big18 convert "$in" out_big18.mesh --format-version 1.8 --endian big
  run to_3ds convert "$in" out.3ds
  run xml_to_mesh convert out.mesh.xml out_from_xml.mesh
  run optimize optimize "$in" opt.mesh --report opt.json
  run optimize_tol optimize "$in" opt_tol.mesh --angle 2 --distance 0.01 --report opt_tol.json
  run records_tol records --json --angle 2 --distance 0.01 "$in"
  run publish_glb publish "$in" out.glb --report publish_glb.json
  run publish_drc publish "$in" out.drc --report publish_drc.json
  run publish_plain publish "$in" plain.glb --no-draco --report publish_plain.json
  run diff_opt diff --json "$in" opt.mesh
  run diff_glb diff --json "$in" out.glb
  run info_glb info --json out.glb
  blank_times "$dir"/*.json 2>/dev/null
}

shopt -s nullglob nocaseglob
inputs=("$corpus"/ogre/*.mesh "$corpus"/3ds/*.3ds "$corpus"/ogre-media/models/*.mesh
        "$corpus"/ogre-media/packs/*/*.mesh "$samples"/*.mesh)
for f in "${inputs[@]}"; do snapshot "$f"; done
rm -rf "$samples"
echo "snapshot of ${#inputs[@]} inputs in $out"
