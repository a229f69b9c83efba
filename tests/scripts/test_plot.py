#!/usr/bin/python3
"""CTest driver: scripts/plot.py on the results of a 0.5 s run writes one PNG per figure.

    test_plot.py --swarm PATH --plot PATH

Exits 77 (CTest SKIP_RETURN_CODE) when this interpreter has no matplotlib (python3-matplotlib).
"""

import argparse
import importlib.util
import os
import subprocess
import sys
import tempfile

SKIP = 77

# Two flying drones and a virtual one: every figure kind, and the virtual drone in the pair plot.
SCENARIO = """\
name: plot-smoke
duration: 0.5
formation: {rho_f: [0, 0, -1.5]}
drones:
  - id: 1
    reference: [-0.5, 0, 0]
    start: {position: [0.3, -0.01, 0]}
  - id: 2
    reference: [0.5, 0, 0]
    start: {position: [-0.3, 0.01, 0]}
  - id: 3
    kind: virtual
    reference: [0, 1, 0]
"""
# One positions plot per flying drone, the pair distances, the top view.
EXPECTED = {"positions-1.png", "positions-2.png", "distances.png", "topview.png"}
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def run(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    return proc.returncode, proc.stdout, proc.stderr


def check(results, condition, message):
    """Records one check: results holds (passed, message) of every check made."""
    results.append((bool(condition), message))
    return bool(condition)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--plot", required=True)
    args = parser.parse_args()
    if importlib.util.find_spec("matplotlib") is None:
        print(f"SKIPPED: {sys.executable} has no matplotlib (install python3-matplotlib)")
        return SKIP
    results = []
    with tempfile.TemporaryDirectory(prefix="swarmsim-plot-test-") as tmp:
        scenario = os.path.join(tmp, "plot-smoke.yaml")
        with open(scenario, "w", encoding="utf-8") as f:
            f.write(SCENARIO)
        results_dir = os.path.join(tmp, "results")
        rc, _, err = run([args.swarm, "run", scenario, "--out", results_dir, "--quiet"])
        if rc != 0:
            print(f"FAILED: swarm run exited {rc}: {err}")
            return 1

        out = os.path.join(tmp, "plots")
        rc, stdout, err = run([sys.executable, args.plot, results_dir, "--out", out])
        check(results, rc == 0, f"plot.py exited {rc}: {err}")
        printed = {os.path.basename(line) for line in stdout.splitlines() if line}
        check(results, printed == EXPECTED,
              f"plot.py printed {sorted(printed)}, expected {sorted(EXPECTED)}")
        for name in sorted(EXPECTED):
            path = os.path.join(out, name)
            if not check(results, os.path.isfile(path), f"{path} not written"):
                continue
            with open(path, "rb") as f:
                head = f.read(len(PNG_MAGIC))
            check(results, head == PNG_MAGIC, f"{path} is not a PNG")
            size = os.path.getsize(path)
            check(results, size > 5000, f"{path} is only {size} bytes: an empty figure?")

        # A results directory without trajectories.csv: exit 2, and the message names the file.
        os.remove(os.path.join(results_dir, "trajectories.csv"))
        rc, _, err = run([sys.executable, args.plot, results_dir, "--out", os.path.join(tmp, "none")])
        check(results, rc == 2, f"plot.py without trajectories.csv exited {rc}, expected 2")
        check(results, "trajectories.csv" in err, f"error does not name trajectories.csv: {err!r}")

    failed = [message for passed, message in results if not passed]
    for message in failed:
        print(f"FAILED: {message}")
    print(f"{len(results) - len(failed)} checks passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
