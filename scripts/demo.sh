#!/usr/bin/env bash
# The README's main job: install deps, build, run the two-drone crossing of thesis 4.3 (k5 = 0.5)
# and print its metrics.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/build.sh" swarm swarm_plant swarm_agent
backend="${1:-inproc}"
"$top/build/orchestrator/swarm" run --backend "$backend" "$top/scenarios/thesis/crossing-k5-0.5.yaml"  # results root: docs/RESULTS.md
