#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Web delivery size (issue #6): `meshpress publish` (Draco in .glb) against gltfpack -cc and
# draco_transcoder, both fed our plain `publish --no-draco` .glb, on the same meshes. For every
# output: bytes, bytes after `gzip -9`, and the geometric error measured the same way for all
# (build/tools/bench/glb_error: symmetric Hausdorff distance from the original mesh / its box
# diagonal), plus the attributes the output kept and their deviation. gltfpack and
# draco_transcoder run at their defaults and at "matched" position bits: the fewest bits
# (gltfpack -vp, draco_transcoder -qp) whose measured error is not above ours.
# Markdown on stdout (summary, then every output), progress on stderr.
#   tools/bench/publish_size.sh [MESH...]     (default: every mesh of ../shared/corpus/ogre)
# Needs a build with glb_error (tools/install-deps.sh --bench, plus nlohmann-json3-dev),
# gltfpack, draco_transcoder, gzip, jq, python3. Without `meshpress publish` (while it is being
# written) the plain .glb comes from `assimp export` of a v1.8 copy and our rows are missing;
# matching then aims at publish's default bound, 1e-4 of the diagonal.
set -euo pipefail
cd "$(dirname "$0")/../.."
mp=build/tools/meshpress
ge=build/tools/bench/glb_error
for t in "$mp" "$ge"; do [[ -x $t ]] || { echo "missing $t (build first)" >&2; exit 2; }; done
for t in gltfpack draco_transcoder gzip jq python3; do
  command -v "$t" >/dev/null || { echo "missing $t" >&2; exit 2; }
done
if (($# == 0)); then
  shopt -s nullglob nocaseglob
  set -- ../shared/corpus/ogre/*.mesh
  shopt -u nocaseglob
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Copies of the two binaries of the build, so that a rebuild during the run changes nothing.
cp "$mp" "$work/meshpress"
cp "$ge" "$work/glb_error"
mp=$work/meshpress ge=$work/glb_error
have_publish=1
"$mp" --help 2>/dev/null | grep -qE "^ +publish " || have_publish=0
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD -- src formats tools/meshpress 2>/dev/null || rev="$rev + uncommitted changes"
printf 'Build of %s; %s; draco_transcoder of Debian draco %s; %s meshes.\n\n' "$rev" \
  "$(gltfpack -v 2>&1 | head -1)" "$(dpkg-query -W -f='${Version}' draco 2>/dev/null)" "$#"
rows="$work/rows.tsv"  # mesh tool bytes gzip err attrs normal uv
: >"$rows"
summary="$work/summary.tsv"
: >"$summary"
skipped=()

gz() { gzip -9 -c "$1" | wc -c; }
# measure ORIGINAL OUTPUT -> "rel_error attributes normal_dev uv_dev" (or fails)
measure() {
  "$ge" "$1" "$2" --json | jq -r '[.hausdorff_relative, (.output_attributes | gsub(" "; "+")),
    (.normal_deviation // "-"), (.uv_deviation // "-")] | @tsv'
}
row() {  # mesh tool file original
  local m
  m=$(measure "$4" "$3") || return 1
  printf '%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$(stat -c %s "$3")" "$(gz "$3")" "$m" >>"$rows"
  echo "$m" | cut -f1
}
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b * (1 + 1e-9) + 1e-15) }'; }
# match NAME LO HI TARGET ORIGINAL CMD...: the fewest bits in LO..HI whose error is <= TARGET
# (binary search, error assumed to fall with more bits); CMD gets BITS and OUT appended as
# "$bits" "$out" through the wrapper functions below. Prints "bits error file".
match() {
  local name=$1 lo=$2 hi=$3 target=$4 orig=$5 fn=$6 best_bits=$3 best_err="" best_file=""
  while ((lo <= hi)); do
    local mid=$(((lo + hi) / 2)) out e
    out="$work/$name.$mid.glb"
    "$fn" "$mid" "$out" >/dev/null 2>&1 || return 1
    e=$("$ge" "$orig" "$out" --json | jq -r .hausdorff_relative) || return 1
    if le "$e" "$target"; then
      best_bits=$mid best_err=$e best_file=$out hi=$((mid - 1))
    else
      lo=$((mid + 1))
    fi
  done
  if [[ -z $best_file ]]; then  # even the most bits are above the target: report those
    best_file="$work/$name.$best_bits.glb"
    [[ -f $best_file ]] || "$fn" "$best_bits" "$best_file" >/dev/null 2>&1 || return 1
  fi
  echo "$best_bits $best_file"
}
gp_bits() { gltfpack -i "$plain" -o "$2" -cc -vp "$1"; }
# gltfpack keeps TEXCOORD_0 only for materials with a texture, and ours have none (Ogre's
# .material scripts are not read): a copy of the plain .glb whose materials all use a 1x1
# texture makes it keep (and quantize) the UVs, for a comparison of the same data.
textured() {
  python3 - "$1" "$2" <<'PY'
import base64, json, struct, sys
b = open(sys.argv[1], 'rb').read()
n = struct.unpack('<I', b[12:16])[0]
j = json.loads(b[20:20 + n])
png = base64.b64encode(base64.b64decode(
    'iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg=='))
j['images'] = [{'uri': 'data:image/png;base64,' + png.decode()}]
j['textures'] = [{'source': 0}]
for m in j.get('materials', []):
    m.setdefault('pbrMetallicRoughness', {})['baseColorTexture'] = {'index': 0}
s = json.dumps(j, separators=(',', ':')).encode()
s += b' ' * (-len(s) % 4)
rest = b[20 + n:]
open(sys.argv[2], 'wb').write(struct.pack('<III', 0x46546C67, 2, 20 + len(s) + len(rest)) +
                              struct.pack('<II', len(s), 0x4E4F534A) + s + rest)
PY
}
dt_bits() { draco_transcoder -i "$plain" -o "$2" -qp "$1"; }

for mesh in "$@"; do
  name=$(basename "$mesh")
  echo "$name" >&2
  d="$work/$name.d"
  mkdir -p "$d"
  plain="$d/plain.glb"
  target=1e-4
  if ((have_publish)); then
    if ! "$mp" publish "$mesh" "$d/ours.glb" --report "$d/r.json" >"$d/log" 2>&1 ||
      ! "$mp" publish "$mesh" "$plain" --no-draco >>"$d/log" 2>&1; then
      skipped+=("$name: publish: $(tail -1 "$d/log")")
      continue
    fi
    if ! ours_err=$(row "$name" "meshpress publish" "$d/ours.glb" "$mesh"); then
      skipped+=("$name: glb_error on our output failed")
      continue
    fi
    row "$name" "meshpress publish --no-draco" "$plain" "$mesh" >/dev/null || true
    target=$ours_err
  else
    if ! "$mp" convert --format-version 1.8 "$mesh" "$d/v18.mesh" >"$d/log" 2>&1 ||
      ! assimp export "$d/v18.mesh" "$plain" >>"$d/log" 2>&1 || [[ ! -s $plain ]]; then
      skipped+=("$name: assimp export failed")
      continue
    fi
    row "$name" "plain (assimp, substitute)" "$plain" "$mesh" >/dev/null || true
  fi
  if ! gltfpack -i "$plain" -o "$d/gp.glb" -cc >>"$d/log" 2>&1 ||
    ! gp_err=$(row "$name" "gltfpack -cc" "$d/gp.glb" "$mesh"); then
    skipped+=("$name: gltfpack -cc failed")
    continue
  fi
  # Matched: the fewest bits at which the tool is at least as accurate as we are; and, for the
  # bracket, one bit fewer (error above ours).
  gp_n= dt_n=
  read -r gp_n gp_file < <(match "$name.gp" 1 16 "$target" "$mesh" gp_bits) || true
  if [[ -n $gp_n ]]; then
    row "$name" "gltfpack -cc -vp $gp_n" "$gp_file" "$mesh" >/dev/null
    if ((gp_n > 1)) && gp_bits $((gp_n - 1)) "$d/gp1.glb" >/dev/null 2>&1; then
      row "$name" "gltfpack -cc -vp $((gp_n - 1)) (bracket)" "$d/gp1.glb" "$mesh" >/dev/null
    fi
    if textured "$plain" "$d/tex.glb" &&
      gltfpack -i "$d/tex.glb" -o "$d/gpt.glb" -cc -vp "$gp_n" >/dev/null 2>&1; then
      row "$name" "gltfpack -cc -vp $gp_n, UVs kept" "$d/gpt.glb" "$mesh" >/dev/null
    fi
  fi
  draco_transcoder -i "$plain" -o "$d/dt.glb" >>"$d/log" 2>&1 &&
    row "$name" "draco_transcoder" "$d/dt.glb" "$mesh" >/dev/null
  read -r dt_n dt_file < <(match "$name.dt" 1 30 "$target" "$mesh" dt_bits) || true
  if [[ -n $dt_n ]]; then
    row "$name" "draco_transcoder -qp $dt_n" "$dt_file" "$mesh" >/dev/null
  fi
  rm -f "$work/$name".*.glb
done

# Summary: one line per mesh, gzip bytes and error of ours against the two gltfpack runs.
awk -F'\t' '
  function ratio(a, b) { return b > 0 ? sprintf("%.2f", a / b) : "-" }
  { if (!($1 in order)) order[$1] = ++n
    if ($2 == "meshpress publish") { og[$1] = $4; oe[$1] = $5 }
    else if ($2 == "gltfpack -cc") { gg[$1] = $4; ge[$1] = $5 }
    else if ($2 ~ /^gltfpack -cc -vp [0-9]+$/) { mg[$1] = $4; me[$1] = $5; mb[$1] = substr($2, 18) }
    else if ($2 ~ /, UVs kept$/) { tg[$1] = $4 }
    else if ($2 == "draco_transcoder") { dg[$1] = $4 }
    else if ($2 ~ /^draco_transcoder -qp/) { xg[$1] = $4 } }
  END {
    print "| mesh | ours gzip | ours error | gltfpack -cc gzip | error | ratio | gltfpack matched -vp | gzip | error | ratio | matched, UVs kept: gzip | ratio | draco_transcoder gzip (default / matched) | goal |"
    print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    for (m in order) list[order[m]] = m
    for (i = 1; i <= n; ++i) {
      m = list[i]
      if (!(m in og)) { print "| " m " | - | - | " gg[m] " | " sprintf("%.2g", ge[m]) " | - | " mb[m] " | " mg[m] " | " sprintf("%.2g", me[m]) " | - | " tg[m] " | - | " dg[m] " / " xg[m] " | - |"; continue }
      # goal: smaller than gltfpack -cc after gzip at equal or lower error (the default run when
      # its error is not below ours, else the matched run)
      ref = (ge[m] + 0 >= oe[m] * (1 - 1e-9)) ? gg[m] : mg[m]
      goal = (og[m] + 0 < ref + 0) ? "met" : "**not met**"; total++; if (goal == "met") met++
      printf "| %s | %s | %.2g | %s | %.2g | %s | %s | %s | %.2g | %s | %s | %s | %s / %s | %s |\n", m, og[m], oe[m], gg[m], ge[m], ratio(gg[m], og[m]), mb[m], mg[m], me[m], ratio(mg[m], og[m]), tg[m], ratio(tg[m], og[m]), dg[m], xg[m], goal
    }
    if (total) printf "\nGoal met on %d of %d meshes.\n", met, total
  }' "$rows"
printf '\nEvery output (error: symmetric Hausdorff distance / diagonal; normal: largest |n - n0| of\n'
printf 'unit normals, uv: largest UV distance, both to the best original vertex within the largest\n'
printf 'vertex displacement; ratio: gzip bytes / ours):\n\n'
echo '| mesh | tool | bytes | gzip bytes | error | ratio to ours | attributes | normal | uv |'
echo '| --- | --- | --- | --- | --- | --- | --- | --- | --- |'
awk -F'\t' '
  $2 == "meshpress publish" { ours[$1] = $4 }
  { r = ($1 in ours) ? sprintf("%.2f", $4 / ours[$1]) : "-"
    printf "| %s | %s | %s | %s | %.2g | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, r, $6,
      ($7 == "-" ? "-" : sprintf("%.2g", $7)), ($8 == "-" ? "-" : sprintf("%.2g", $8)) }' "$rows"
if ((${#skipped[@]})); then
  printf '\nSkipped:\n\n'
  for s in "${skipped[@]}"; do echo "* $s"; done
fi
