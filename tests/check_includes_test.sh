#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tools/check_includes.py on a copy of the tree's sources: it passes on the copy as it is,
# and names each wrong include planted into it (file:line and the two layers).
#   tests/check_includes_test.sh SOURCE_DIR
set -euo pipefail
root=$1
check="${PYTHON:-python3} $root/tools/check_includes.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fresh_copy() {
  rm -rf "$work/tree"
  mkdir -p "$work/tree"
  (cd "$root" && find src formats tools samples -path '*/node_modules' -prune -o \
    \( -name '*.h' -o -name '*.cc' \) -print0 | xargs -0 cp --parents -t "$work/tree")
}
expect_failure() {  # what: the check must fail and print each of the remaining lines
  local what=$1 out
  shift
  if out=$($check "$work/tree"); then
    echo "FAIL: the check passed with $what"; exit 1
  fi
  for line in "$@"; do
    grep -qF -- "$line" <<<"$out" || { echo "FAIL: $what: no '$line' in:"; echo "$out"; exit 1; }
  done
  echo "ok: $what"
}
plant() {  # file line-number text
  sed -i "$2a $3" "$work/tree/$1"
}

fresh_copy
$check "$work/tree" >/dev/null || { echo "FAIL: the copy of the tree does not pass"; exit 1; }
echo "ok: the tree as it is"

plant formats/max3ds/reader.cc 1 '#include "src/merge/merge.h"'
plant src/model/asset.cc 1 '#include "formats/registry.h"'
plant formats/gltf/glb.cc 1 '#include "formats/ogre_xml/ogre_xml.h"'
plant src/diff/diff.cc 1 '#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>'
plant src/model/asset.h 1 '#include <tinyxml2.h>'
plant src/records/triangle_records.cc 1 '#include "src/merge/merge.h"'
plant formats/registry.cc 1 '#include "model/asset.h"'
expect_failure "planted includes" \
  'formats/max3ds/reader.cc:2: formats -> merge (formats may use model, base): #include "src/merge/merge.h"' \
  'src/model/asset.cc:2: model -> formats (model may use base): #include "formats/registry.h"' \
  'formats/gltf/glb.cc:2: formats/gltf -> formats/ogre_xml (a plug-in' \
  'src/diff/diff.cc:2: <CGAL/...> outside' \
  'src/model/asset.h:2: a public header of src/' \
  'src/records/triangle_records.cc:2: records -> merge (records may use' \
  'formats/registry.cc:2: not spelled from the repository root'

# An allowed arrow that disappears leaves its KNOWN entry unused: reported, so the list
# only shrinks (an entry planted into a copy of the check, for an include the tree lacks).
fresh_copy
sed 's|^KNOWN = \[\]|KNOWN = [("formats/registry.cc", "src/diff/diff.h", "planted")]|' \
  "$root/tools/check_includes.py" >"$work/check_includes.py"
grep -q '"planted"' "$work/check_includes.py" || { echo "FAIL: cannot plant a KNOWN entry"; exit 1; }
check="${PYTHON:-python3} $work/check_includes.py"
expect_failure "an unused KNOWN entry" \
  'KNOWN entry no longer needed (remove it): formats/registry.cc includes "src/diff/diff.h"'
