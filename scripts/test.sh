#!/usr/bin/env bash
# The test command of the README and of CI: install deps, build, run every CTest test.
# Slow stress tests (label `stress`) run with a small size unless SWARMSIM_STRESS_SIZE is set.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh"
export SWARMSIM_STRESS_SIZE="${SWARMSIM_STRESS_SIZE:-small}"
ctest --test-dir "$top/build" --output-on-failure -j"$(nproc)" "$@"
