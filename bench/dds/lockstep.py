#!/usr/bin/env python3
"""Lockstep throughput and start-up time of `swarm run --backend dds` (figures of docs/DDS.md).

For N = 2 (the thesis crossing), 8 (swap8-kavoid) and 16 (a 16-drone circle swap, radius 2 m,
written here) on each vendor it runs the scenario, reads metrics.json (realtime_factor = sim s per
wall s, discovery_s = collector start to t = 0) and the CPU time of every process (each node is
started through /usr/bin/time by a wrapper in SWARMSIM_BIN_DIR), and prints a Markdown table.
--fast-transports runs the `fast` vendor once per Fast DDS transport (rows "fast/tcp", ...).
A footer gives the OS floor measured before and after (build/bench/bench_loopback_floor: one loopback
datagram with its wake-up, no DDS) and the lockstep rate that floor alone would allow.

  bench/dds/lockstep.py --build build [--sizes 2 8 16] [--vendors fast cyclone mixed]
                        [--fast-transports udp tcp] [--duration 5] [--repeat 1] [--domain-base 190]
"""
import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
THESIS = os.path.join(REPO, "scenarios", "thesis")


def with_duration(text, duration):
    out, n = re.subn(r"(?m)^duration: .*$", "duration: %g" % duration, text)
    if n != 1:
        sys.exit("lockstep.py: no single 'duration:' line to replace")
    return out


def circle_scenario(n, radius, duration):
    """swap8-kavoid's header with n drones on a circle of `radius`, each swapping to its antipode."""
    head = open(os.path.join(THESIS, "swap8-kavoid.yaml")).read().split("\ndrones:\n")[0]
    head = re.sub(r"(?m)^name: .*$", "name: circle%d-kavoid" % n, with_duration(head, duration))
    lines = [head, "drones:"]
    for i in range(n):
        a = 2 * math.pi * i / n
        s = 1 if i % 2 else -1  # 1 mm tangential offset, as in swap8, breaks the exact symmetry
        px = radius * math.cos(a) - s * 0.001 * math.sin(a)
        py = radius * math.sin(a) + s * 0.001 * math.cos(a)
        rx, ry = radius * math.cos(a + math.pi), radius * math.sin(a + math.pi)
        lines += ["  - id: %d" % (i + 1), "    kind: flying",
                  "    reference: [%.12f, %.12f, 0]" % (rx, ry),
                  "    start:",
                  "      position: [%.12f, %.12f, 0]" % (px, py),
                  "      velocity: [0, 0, 0]", "      attitude_rpy: [0, 0, 0]", "      angular_velocity: [0, 0, 0]"]
    lines += ["links:", "  default: ideal", ""]
    return "\n".join(lines)


def scenario_file(tmp, n, duration):
    path = os.path.join(tmp, "n%d.yaml" % n)
    if n == 2:
        text = with_duration(open(os.path.join(THESIS, "crossing-k5-0.5.yaml")).read(), duration)
    elif n == 8:
        text = with_duration(open(os.path.join(THESIS, "swap8-kavoid.yaml")).read(), duration)
    else:
        text = circle_scenario(n, 2.0, duration)
    with open(path, "w") as f:
        f.write(text)
    return path


def wrappers(tmp, build):
    """SWARMSIM_BIN_DIR with swarm-plant / swarm-agent wrappers that record CPU via /usr/bin/time."""
    d = os.path.join(tmp, "bin")
    os.makedirs(d)
    for name, sub in (("swarm-plant", "plant"), ("swarm-agent", "agent")):
        real = os.path.join(build, sub, name)
        if not os.access(real, os.X_OK):
            sys.exit("lockstep.py: %s not built" % real)
        w = os.path.join(d, name)
        with open(w, "w") as f:
            f.write('#!/bin/sh\nexec /usr/bin/time -q -f "%%U %%S %%e %%w %%c" -o "$SWARMSIM_CPU_DIR/%s.$$" %s "$@"\n' % (name, real))
        os.chmod(w, 0o755)
    return d


def usage_of(path):
    """(CPU s, context switches, kernel CPU s) of one process from its /usr/bin/time record."""
    with open(path) as f:
        u, s, e, w, c = f.read().split()[-5:]
    return float(u) + float(s), int(w) + int(c), float(s)


def run(swarm, tmp, bindir, scenario, vendor, transport, domain, tag):
    out = os.path.join(tmp, "results-" + tag)
    cpu_dir = os.path.join(tmp, "cpu-" + tag)
    os.makedirs(cpu_dir)
    env = dict(os.environ, SWARMSIM_BIN_DIR=bindir, SWARMSIM_CPU_DIR=cpu_dir, TMPDIR=tmp)
    total = os.path.join(cpu_dir, "swarm")
    cmd = ["/usr/bin/time", "-q", "-f", "%U %S %e %w %c", "-o", total, swarm, "run", scenario, "--out", out, "--quiet"]
    if vendor != "inproc":
        cmd += ["--backend", "dds", "--vendor", vendor, "--domain", str(domain), "--fast-transport", transport]
    t0 = time.monotonic()
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=900)
    elapsed = time.monotonic() - t0
    if p.returncode != 0:
        return {"error": p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "exit %d" % p.returncode}
    m = json.load(open(os.path.join(out, "metrics.json")))
    shutil.rmtree(out)
    plant = [usage_of(os.path.join(cpu_dir, f)) for f in os.listdir(cpu_dir) if f.startswith("swarm-plant.")]
    agents = [usage_of(os.path.join(cpu_dir, f)) for f in os.listdir(cpu_dir) if f.startswith("swarm-agent.")]
    everything, switches, kernel = usage_of(total)  # wait4's rusage: swarm and every child it reaped
    plant = [x[0] for x in plant]
    agents = [x[0] for x in agents]
    return {"switches": switches, "kernel_share": kernel / everything if everything > 0 else 0.0, "rtf": m["realtime_factor"], "run_s": m["wall_time_s"], "discovery_s": m.get("discovery_s", 0.0),
            "elapsed_s": elapsed, "ticks": m["ticks"], "duration_s": m["duration_s"],
            "cpu_plant": sum(plant), "cpu_agents": sum(agents),
            "cpu_orch": everything - sum(plant) - sum(agents), "cpu_total": everything}


def samples_per_tick(n):
    # Deliveries per lockstep tick: SwarmState, 1 written, read by the N agents; ErrorState, N written, each
    # read by the N agents (own sample included); Command, N written, read by the plant; TickRecord, 1
    # written by the plant, read by the collector; Clock, 1 written by the collector, read by the plant.
    return n + n * n + n + 1 + 1


def loopback_floor(build):
    """us of CPU per loopback datagram with a wake-up, no DDS (bench_loopback_floor); None if not built."""
    exe = os.path.join(build, "bench", "bench_loopback_floor")
    if not os.access(exe, os.X_OK):
        return None
    out = subprocess.run([exe, "20000"], stdout=subprocess.PIPE, text=True, check=True, timeout=120).stdout
    m = re.search(r"([0-9.]+) us CPU per datagram", out)
    if not m:
        sys.exit("lockstep.py: cannot read bench_loopback_floor's output: " + out)
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 8, 16])
    ap.add_argument("--vendors", nargs="+", default=["fast", "cyclone", "mixed"])
    ap.add_argument("--fast-transports", nargs="+", default=["udp"], choices=["udp", "udp-shm", "tcp"],
                    help="Fast DDS transports of the fast vendor's rows (cyclone and mixed always use udp)")
    ap.add_argument("--duration", type=float, default=5.0, help="sim seconds per run")
    ap.add_argument("--repeat", type=int, default=1, help="runs per cell; the table shows the median")
    ap.add_argument("--domain-base", type=int, default=190, help="domains base..base+9 are used in turn")
    a = ap.parse_args()
    swarm = os.path.join(a.build, "orchestrator", "swarm")
    if not os.access(swarm, os.X_OK):
        sys.exit("lockstep.py: %s not built" % swarm)
    tmp = tempfile.mkdtemp(prefix="swarmsim-bench-dds-")
    try:
        bindir = wrappers(tmp, a.build)
        floors = [loopback_floor(a.build)]
        with open("/proc/loadavg") as f:
            load = f.read().split()[:3]
        print("# dds lockstep, %g s of sim per run, %d run(s) per cell (median), %d cores, load average %s at start"
              % (a.duration, a.repeat, os.cpu_count(), " ".join(load)))
        print()
        print("| N | vendor | sim s / wall s | ms / tick | discovery_s | swarm run total s | "
              "CPU s per sim s: plant / agents / orchestrator | samples / tick | CPU us / sample | context switches / tick | kernel share of CPU |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        k = 0
        for n in a.sizes:
            scenario = scenario_file(tmp, n, a.duration)
            cells = [("inproc", "udp")] + [(v, t) for v in a.vendors for t in (a.fast_transports if v == "fast" else ["udp"])]
            for vendor, transport in cells:
                label = vendor if transport == "udp" else "%s/%s" % (vendor, transport)
                rows = []
                for r in range(a.repeat if vendor != "inproc" else 1):
                    rows.append(run(swarm, tmp, bindir, scenario, vendor, transport, a.domain_base + k % 10,
                                    "%d-%s-%s-%d" % (n, vendor, transport, r)))
                    k += 1
                ok = [x for x in rows if "error" not in x]
                if not ok:
                    print("| %d | %s | failed: %s |||||||||" % (n, label, rows[0]["error"]))
                    continue
                med = lambda key: statistics.median(x[key] for x in ok)
                ticks, dur = ok[0]["ticks"], ok[0]["duration_s"]
                if vendor == "inproc":
                    print("| %d | inproc | %.1f | %.3f | - | %.2f | %.3f (one process) | - | - | - | - |"
                          % (n, med("rtf"), 1e3 * med("run_s") / ticks, med("elapsed_s"), med("cpu_total") / dur))
                    continue
                spt = samples_per_tick(n)
                print("| %d | %s | %.2f | %.3f | %.3f | %.2f | %.2f / %.2f / %.2f | %d | %.1f | %.0f | %.0f%% |"
                      % (n, label, med("rtf"), 1e3 * med("run_s") / ticks, med("discovery_s"), med("elapsed_s"),
                         med("cpu_plant") / dur, med("cpu_agents") / dur, med("cpu_orch") / dur, spt,
                         1e6 * med("cpu_total") / (ticks * spt), med("switches") / ticks, 100 * med("kernel_share")))
                sys.stdout.flush()
        floors.append(loopback_floor(a.build))
        if None not in floors:
            print()
            print("# OS floor (bench_loopback_floor, no DDS): %.1f us CPU per loopback datagram with its wake-up at the"
                  " start, %.1f at the end; at that cost alone a tick of N agents (N^2 + N + 2 cross-process"
                  " deliveries on %d cores) could go at most %s sim s per wall s"
                  % (floors[0], floors[1], os.cpu_count(),
                     ", ".join("%.1f (N = %d)" % (5000.0 * os.cpu_count() / ((n * n + n + 2) * min(floors)), n)
                               for n in a.sizes)))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
