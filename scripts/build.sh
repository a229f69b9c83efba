#!/usr/bin/env bash
# Configures and builds swarmsim into build/ (Release with debug info), after installing deps.
# With arguments, builds only those targets (scripts/demo.sh: the three executables).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/install-deps.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
if [ $# -gt 0 ]; then
  cmake --build "$top/build" -j"$(nproc)" --target "$@"
else
  cmake --build "$top/build" -j"$(nproc)"
fi
