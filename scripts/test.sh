#!/usr/bin/env bash
# The test command of the README and of CI: install deps, build, run every CTest test
# (labels: unit, sim, scenario, netem, bus, dds, sweep, scripts, security, faults; `ctest -L LABEL` picks one).
# Label faults-long (the full fuzzer and signal loops) is left out: `ctest --test-dir build -L faults-long`.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/install-deps.sh" --tests
"$top/scripts/build.sh"
ctest --test-dir "$top/build" --output-on-failure -j"$(nproc)" -LE faults-long "$@"
