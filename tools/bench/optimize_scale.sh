#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The optimizer's scale curve on the bogie-like sample: ~10k, 100k, 1M and 10M triangles, one
# process each; in-process seconds, whole-process seconds, peak RSS, growth exponent.
set -euo pipefail
cd "$(dirname "$0")/../.."
echo '| triangles before -> after | in-process s | whole process s | peak RSS MB | exponent |'
echo '| --- | --- | --- | --- | --- |'
prev_n=0 prev_t=0
for scale in 1 4 13 39; do
  start=$(date +%s.%N)
  read -r before after secs rss < <(build/tools/bench/optimize_scale "$scale")
  whole=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  exp=$(awk -v n="$before" -v t="$secs" -v pn="$prev_n" -v pt="$prev_t" \
    'BEGIN { if (pn > 0) printf "%.2f", log(t/pt)/log(n/pn); else printf "-" }')
  printf '| %s -> %s | %.2f | %.2f | %s | %s |\n' "$before" "$after" "$secs" "$whole" "$rss" "$exp"
  prev_n=$before prev_t=$secs
done
