#!/usr/bin/python3
"""What recording trajectories costs (a bench, not a test): `swarm run` (inproc) of the N-drone
grid formation change of bench/formation_scenario.py without trajectories, with trajectories.csv, with
trajectories.h5, and each every K-th tick, as whole processes; each configuration REPEAT times,
interleaved, the fastest taken. Prints wall seconds, the ratio to the no-trajectories run of the
same round (the cost of recording is ratio - 1), the file size and bytes per row.

    bench/trajectories.py [--build DIR] [--drones 64] [--duration 5] [--repeat 3] [--every 10]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(HERE, "..", "build"))
    ap.add_argument("--drones", type=int, default=64)
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--every", type=int, default=10)
    a = ap.parse_args()
    swarm = os.path.join(a.build, "orchestrator", "swarm")
    configs = [("none", ["--no-trajectories"]), ("csv", []), ("hdf5", ["--trajectories-format", "hdf5"]),
               (f"csv every {a.every}", ["--trajectories-every", str(a.every)]),
               (f"hdf5 every {a.every}", ["--trajectories-format", "hdf5", "--trajectories-every", str(a.every)])]
    best = {name: None for name, _ in configs}
    size, verdict = {}, {}
    with tempfile.TemporaryDirectory(prefix="swarmsim-bench-traj-") as tmp:
        scen = os.path.join(tmp, "grid.yaml")
        with open(scen, "w", encoding="utf-8") as f:
            f.write(subprocess.run([sys.executable, os.path.join(HERE, "formation_scenario.py"), str(a.drones),
                                    str(a.duration)], check=True, capture_output=True, text=True).stdout)
        for r in range(a.repeat):
            for i, (name, extra) in enumerate(configs):
                out = os.path.join(tmp, f"r{r}-{i}")
                t0 = time.monotonic()
                p = subprocess.run([swarm, "run", scen, "--quiet", "--out", out, *extra], capture_output=True, text=True)
                wall = time.monotonic() - t0
                if p.returncode != 0:
                    sys.exit(f"swarm run {' '.join(extra)} exited {p.returncode}: {p.stderr}")
                best[name] = wall if best[name] is None else min(best[name], wall)
                files = [f for f in os.listdir(out) if f.startswith("trajectories.")]
                size[name] = os.path.getsize(os.path.join(out, files[0])) if files else 0
                with open(os.path.join(out, "metrics.json"), encoding="utf-8") as m:
                    verdict[name] = json.load(m)["verdict"]["status"]
                subprocess.run(["rm", "-rf", out], check=True)
    ticks = round(a.duration * 200)  # k = 0 .. ticks - 1
    print(f"inproc, {a.drones} drones, {a.duration} s grid formation change, whole process, fastest of {a.repeat}; "
          f"load {os.getloadavg()[0]:.2f}")
    print(f"{'trajectories':<16} {'wall_s':>8} {'ratio':>7} {'file_MB':>9} {'B/row':>7} {'verdict':>9}")
    for name, _ in configs:
        rows = ticks if "every" not in name else (ticks + a.every - 1) // a.every
        per_row = size[name] / (rows * a.drones) if size[name] else 0
        print(f"{name:<16} {best[name]:8.3f} {best[name] / best['none']:7.2f} {size[name] / 1e6:9.2f} {per_row:7.0f} "
              f"{verdict[name]:>9}")


if __name__ == "__main__":
    main()
