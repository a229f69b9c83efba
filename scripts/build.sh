#!/usr/bin/env bash
# Configures and builds swarmsim into build/ (CMakePresets.json "default": RelWithDebInfo, Ninja, ccache),
# after installing deps. With arguments, builds only those targets (scripts/demo.sh: the three executables).
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/install-deps.sh"
# ccache keys on paths relative to the checkout, so two checkouts (git worktrees) share one cache.
export CCACHE_BASEDIR="$top" CCACHE_NOHASHDIR=1
cd "$top"
if [ -f build/CMakeCache.txt ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' build/CMakeCache.txt; then
  echo "build.sh: build/ was configured with another generator; remove it (rm -rf build) and run again" >&2
  exit 3
fi
cmake --preset default >/dev/null
if [ $# -gt 0 ]; then
  cmake --build build -j"$(nproc)" --target "$@"
else
  cmake --build build -j"$(nproc)"
fi
