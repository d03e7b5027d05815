#!/bin/sh
# Where the time goes (docs/performance.md, "Where the time goes"): -log_view of toro1 at n = 1e5,
# 50 steps, -sph_skip off, for the default (MUSCL, rk 3bs) and first order with rk 2a.
# Writes bench/results/logview.txt. Usage: sh bench/logview.sh [build/csph]
CSPH=${1:-build/csph}
OUT=$(dirname "$0")/results/logview.txt
run() {
  echo "== toro1 n=1e5, 50 steps, -sph_skip off $*"
  "$CSPH" -scene toro1 -scene_refine 222.2222 -ts_max_steps 50 -sph_skip off -log_view "$@" |
    grep -E "^csph summary|^Phase summary|^(TSStep|TSFunctionEval|SPH[A-Za-z]+|Vec[A-Za-z]+) "
}
{ run; echo; run -sph_reconstruct none -ts_rk_type 2a; } > "$OUT.tmp" && mv "$OUT.tmp" "$OUT"
cat "$OUT"
