#!/usr/bin/env bash
# The test command of the README and of CI: install deps, build, run every CTest test
# (labels: unit, sim, scenario, netem, bus, dds, sweep, scripts, security; `ctest -L LABEL` picks one).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh"
ctest --test-dir "$top/build" --output-on-failure -j"$(nproc)" "$@"
