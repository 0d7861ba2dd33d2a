#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# tests/if_corpus.sh CORPUS_DIR COMMAND...: runs COMMAND when the corpus is there; otherwise
# says so and exits 77, which ctest counts as skipped (SKIP_RETURN_CODE).
corpus=${MESHPRESS_CORPUS:-$1}
shift
if [ ! -d "$corpus" ]; then
  echo "skipped: the corpus is not at $corpus (put ../shared beside the checkout, or set MESHPRESS_CORPUS)"
  exit 77
fi
exec "$@"
