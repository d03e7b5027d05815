#!/bin/sh
# A/B of two csph binaries (docs/performance.md: the before/after figures of a change): runs them
# interleaved, REPEAT times each, with -log_view, and prints the TSStep, SPHRHS, SPHPairRiemann,
# SPHStateCheck, SPHStableDt and SPHHalo times of every run. Build the old one from its commit, e.g.
#   git worktree add /tmp/old COMMIT && cmake -S /tmp/old -B /tmp/build-old && cmake --build /tmp/build-old --target csph
# Usage: sh bench/ab.sh OLD_CSPH NEW_CSPH [RANKS [REPEAT]] -- [csph options]
# (default: 1 rank, 2 repeats, toro1 at n = 1e6, 30 steps, -sph_skip off)
OLD=$1 NEW=$2; shift 2
RANKS=1 REPEAT=2
[ $# -gt 0 ] && [ "$1" != "--" ] && { RANKS=$1; shift; }
[ $# -gt 0 ] && [ "$1" != "--" ] && { REPEAT=$1; shift; }
[ "${1:-}" = "--" ] && shift
[ $# -gt 0 ] || set -- -scene toro1 -scene_refine 2222.222 -ts_max_steps 30 -sph_skip off
LAUNCH=""
[ "$RANKS" -gt 1 ] && LAUNCH="mpiexec --allow-run-as-root --oversubscribe -n $RANKS"
i=0
while [ $i -lt "$REPEAT" ]; do
  for B in "$OLD" "$NEW"; do
    printf '%-40s ' "$B"
    $LAUNCH "$B" "$@" -log_view -sph_allow_unused | awk '/^(TSStep|SPHRHS|SPHPairRiemann|SPHStateCheck|SPHStableDt|SPHHalo) / {printf "%s %s  ", $1, $4} END {print ""}'
  done
  i=$((i + 1))
done
