#!/usr/bin/env bash
# Builds csph (installing what is missing) and runs the default scene, paper32, with its plot:
# out/paper32.csv (final state with the exact solution) and out/paper32.png.
# Usage: bash scripts/run.sh [SCENE] [extra csph options...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
scene=${1:-paper32}
[ $# -gt 0 ] && shift
mkdir -p out
rm -f "out/$scene.exact.csv"
./build/csph -scene "$scene" -final_csv "out/$scene.csv" -sph_exact_csv "out/$scene.exact.csv" "$@"
exact=()
[ -f "out/$scene.exact.csv" ] && exact=(--exact "out/$scene.exact.csv")
/usr/bin/python3 scripts/plot_profiles.py "out/$scene.csv" -o "out/$scene.png" --title "csph $scene" "${exact[@]}"
echo "csph: wrote out/$scene.csv and out/$scene.png"
