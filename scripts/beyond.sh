#!/bin/sh
# The figures of docs/BEYOND.md: `swarm margin` and `swarm sweep` on scenarios/beyond/ (written by
# scripts/beyond_scenarios.py). Results go to a temporary directory, never into the repo.
#   scripts/beyond.sh [BUILD_DIR]        (default build/)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
swarm=${1:-$root/build}/orchestrator/swarm
out=$(mktemp -d "${TMPDIR:-/tmp}/beyond.XXXXXX")
echo "results in $out"

echo "## critical delay of the crossing (ideal links + constant delay), 4 seeds"
for f in thesis/crossing-k5-0.5 beyond/crossing-k5-0.5-extrapolate beyond/crossing-k5-0.5-model; do
  echo "$f:"
  "$swarm" margin "$root/scenarios/$f.yaml" --vary delay --lo 0 --hi 0.6 --tol 0.002 --seeds 4 2>/dev/null | grep "any seed"
done

echo "## collisions over thesis-tcp, 10 seeds (collided runs / runs, min d min / median / max)"
for f in crossing-k5-0.5-tcp crossing-k5-0.5-tcp-extrapolate crossing-k5-0.5-tcp-gate crossing-k5-0.5-tcp-hold \
         crossing-k5-0.5-tcp-hold-extrapolate crossing-k5-0.5-tcp-hold-model \
         swap8-kavoid-tcp swap8-kavoid-tcp-extrapolate swap8-kavoid-tcp-gate swap8-kavoid-tcp-hold \
         swap8-kavoid-tcp-hold-extrapolate swap8-kavoid-tcp-hold-model; do
  "$swarm" sweep "$root/scenarios/beyond/$f.yaml" --grid duration=20 --seeds 10 --out "$out/$f" >/dev/null 2>&1
  python3 - "$out/$f/sweep.csv" "$f" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
d = sorted(float(r["min_distance"]) for r in rows)
print(f"{sys.argv[2]}: {sum(int(r['collided']) for r in rows)} / {len(rows)} collided; "
      f"min d {d[0]:.4f} / {statistics.median(d):.4f} / {d[-1]:.4f} m")
PY
done

# The law options of section 5.2 (docs/MODELS.md) on the same files, through --set.
sat='law={saturation: {f_min: 0.0261, f_max: 1.3066, tilt_max: 0.5}}'
ps='law={repulsion: bodies}'
both='law={repulsion: bodies, saturation: {f_min: 0.0261, f_max: 1.3066, tilt_max: 0.5}}'
echo "## critical delay of the crossing with the law options, 4 seeds"
for v in "$ps" "$sat" "$both"; do
  echo "$v:"
  "$swarm" margin "$root/scenarios/thesis/crossing-k5-0.5.yaml" --set "$v" --vary delay --lo 0 --hi 0.6 --tol 0.002 \
    --seeds 4 2>/dev/null | grep "any seed"
done
echo "## collisions over thesis-tcp with the law options, 10 seeds"
i=0
for f in crossing-k5-0.5-tcp crossing-k5-0.5-tcp-gate swap8-kavoid-tcp swap8-kavoid-tcp-gate; do
  for v in "$ps" "$sat" "$both"; do
    i=$((i + 1))
    "$swarm" sweep "$root/scenarios/beyond/$f.yaml" --set "$v" --grid duration=20 --seeds 10 --out "$out/law$i" >/dev/null 2>&1
    python3 - "$out/law$i/sweep.csv" "$f $v" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
d = sorted(float(r["min_distance"]) for r in rows)
print(f"{sys.argv[2]}: {sum(int(r['collided']) for r in rows)} / {len(rows)} collided; "
      f"min d {d[0]:.4f} / {statistics.median(d):.4f} / {d[-1]:.4f} m")
PY
  done
done
