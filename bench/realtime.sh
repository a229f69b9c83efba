#!/usr/bin/env bash
# Real-time capacity and latency of the dds backend on this machine (a bench, not a test):
#  1. the DDS floor: ddsperf ping/pong at 200 Hz (Cyclone), one-way = round trip / 2;
#  2. swarm run --backend dds --time realtime for N drones (grid formation change, 5 s) on each vendor:
#     command deadline-miss fraction, one-hop latency median/p99, CPU per process.
# The largest N with < 1% misses is the capacity.
# Usage: bench/realtime.sh [--vendors "cyclone fast fast/tcp"] [--network loopback|system] [BUILD_DIR] [N...]
#   --vendors: the rows, VENDOR or fast/TRANSPORT (udp | udp-shm | tcp); default "cyclone fast" (fast = udp).
#   --network: swarm run's --network (system: every interface, the vendors' multicast); default loopback.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
vendors="cyclone fast"
network=loopback
while [ $# -gt 0 ]; do
  case "$1" in
    --vendors) vendors="$2"; shift 2 ;;
    --network) network="$2"; shift 2 ;;
    *) break ;;
  esac
done
build="${1:-$top/build}"; shift || true
sizes=("${@:-2 4 8 12 16 20 24}")
swarm="$build/orchestrator/swarm"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
domain=229

echo "== DDS floor (ddsperf, Cyclone, reliable, 200 Hz ping/pong, 5 s)"
if command -v ddsperf >/dev/null; then
  ddsperf -D 7 -i $domain pong >/dev/null 2>&1 &
  pong=$!
  ddsperf -D 5 -i $domain ping 200Hz 2>/dev/null | grep -E "rtt|mean" | tail -3 || true
  kill $pong 2>/dev/null || true; wait $pong 2>/dev/null || true
else
  echo "ddsperf not installed (cyclonedds-tools)"
fi

printf '\n== swarm real time, 5 s, grid formation change\n'
printf '%-8s %4s %10s %12s %12s %10s  %s\n' vendor N miss_frac hop_med_us hop_p99_us rtf verdict
for row in $vendors; do
  vendor="${row%%/*}"
  transport=udp; [ "$row" != "$vendor" ] && transport="${row#*/}"
  for n in ${sizes[@]}; do
    /usr/bin/python3 "$top/bench/formation_scenario.py" "$n" 5 > "$tmp/g$n.yaml"
    out="$tmp/rt-$vendor-$transport-$n"
    rc=0
    "$swarm" run --backend dds --time realtime --vendor "$vendor" --fast-transport "$transport" --network "$network" --domain $domain \
        --allow-overload --quiet --no-trajectories "$tmp/g$n.yaml" --out "$out" 2>"$tmp/err" || rc=$?
    if [ ! -f "$out/metrics.json" ]; then
      printf '%-8s %4s failed (exit %s, nothing written): %s\n' "$row" "$n" "$rc" "$(tail -1 "$tmp/err")"
      continue
    fi
    # A run that lost a process or missed ticks is printed with its verdict: its speed is not a figure.
    /usr/bin/python3 - "$out/metrics.json" "$row" "$n" "$rc" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); rt = m.get("realtime") or {}; v = m["verdict"]
hop = (rt.get("one_hop_latency_us") or {}).get("error_state") or {}
def f(x, spec):
    return format(x, spec) if isinstance(x, (int, float)) else "unknown"
miss = rt.get("command_deadline_miss_fraction")
print(f"{sys.argv[2]:<8} {sys.argv[3]:>4} {f(miss, '>10.4f'):>10} {f(hop.get('median'), '>12.0f'):>12} "
      f"{f(hop.get('p99'), '>12.0f'):>12} {f(m.get('realtime_factor'), '>10.3f'):>10}  {v['status']}, real time {v['realtime']}, "
      f"{v['ticks_recorded']} of {v['ticks_planned']} ticks, exit {sys.argv[4]}")
PY
  done
done
