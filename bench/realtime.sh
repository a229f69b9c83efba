#!/usr/bin/env bash
# Real-time capacity and latency of the dds backend on this machine (a bench, not a test):
#  1. the DDS floor: ddsperf ping/pong at 200 Hz (Cyclone), one-way = round trip / 2;
#  2. swarm run --backend dds --time realtime for N drones (circle swap, 5 s) on each vendor:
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

printf '\n== swarm real time, 5 s, circle swap\n'
printf '%-8s %4s %10s %12s %12s %10s\n' vendor N miss_frac hop_med_us hop_p99_us rtf
for row in $vendors; do
  vendor="${row%%/*}"
  transport=udp; [ "$row" != "$vendor" ] && transport="${row#*/}"
  for n in ${sizes[@]}; do
    /usr/bin/python3 "$top/bench/circle_scenario.py" "$n" 5 > "$tmp/c$n.yaml"
    out="$tmp/rt-$vendor-$transport-$n"
    if ! "$swarm" run --backend dds --time realtime --vendor "$vendor" --fast-transport "$transport" --network "$network" --domain $domain \
         --allow-overload --quiet --no-trajectories "$tmp/c$n.yaml" --out "$out" 2>"$tmp/err"; then
      printf '%-8s %4s failed: %s\n' "$row" "$n" "$(tail -1 "$tmp/err")"
      continue
    fi
    /usr/bin/python3 - "$out/metrics.json" "$row" "$n" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); rt = m["realtime"]; hop = rt["one_hop_latency_us"]["error_state"]
print(f"{sys.argv[2]:<8} {sys.argv[3]:>4} {rt['command_deadline_miss_fraction']:>10.4f} {hop['median']:>12.0f} {hop['p99']:>12.0f} {m['realtime_factor']:>10.3f}")
PY
  done
done
