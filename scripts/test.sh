#!/usr/bin/env bash
# Builds csph (installing what is missing) and runs the whole test suite through CTest.
# Usage: bash scripts/test.sh [extra ctest options...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
ctest --output-on-failure -j2 "$@"
