#!/usr/bin/python3
"""CTest driver: trajectories.h5 (`swarm run --trajectories-format hdf5`) read back with h5py equals
trajectories.csv of the same run value for value, and `--trajectories-every K` keeps exactly the
ticks k with k % K == 0 of the every-tick file (docs/RESULTS.md).

    test_trajectories_hdf5.py --swarm PATH

Exits 77 (CTest SKIP_RETURN_CODE) when this interpreter has no h5py (python3-h5py); with CI set that is a failure.
"""

import argparse
import csv
import filecmp
import os
import subprocess
import sys
import tempfile

from checks import Checks, missing

EVERY = 3

# Two flying drones in a near head-on crossing (the avoidance term acts, statuses vary) and a
# virtual one (status "virtual"), 0.5 s: ticks 0..99 x 3 drones.
SCENARIO = """\
name: h5-equal
duration: 0.5
formation: {rho_f: [0, 0, -1.5]}
links:
  default: {delay: 0.01, loss: 0.2}
drones:
  - id: 1
    reference: [-0.5, 0, 0]
    start: {position: [0.3, -0.01, 0]}
  - id: 2
    reference: [0.5, 0, 0]
    start: {position: [-0.3, 0.01, 0]}
  - id: 7
    kind: virtual
    reference: [0, 1, 0]
"""
DRONES = 3


def read_csv(path):
    """(header, rows): numbers as Python floats (the CSV's shortest round-trip text reads back to
    the very double written), id as int, status as text."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    out = []
    for r in body:
        out.append(tuple(int(v) if name == "id" else v if name == "status" else float(v)
                         for name, v in zip(header, r)))
    return header, out


def read_h5(path, h5py):
    """(header, rows, every attribute) of trajectories.h5, in the same Python types as read_csv."""
    with h5py.File(path, "r") as f:
        d = f["trajectories"]
        every = int(d.attrs["every"])
        table = d[...]
    header = list(table.dtype.names)
    rows = []
    for rec in table:
        rows.append(tuple(rec[n].decode("ascii") if n == "status" else int(rec[n]) if n == "id" else float(rec[n])
                          for n in header))
    return header, rows, every, table.dtype


def run(swarm, scenario, out, *extra):
    r = subprocess.run([swarm, "run", scenario, "--quiet", "--out", out, *extra], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"swarm run {' '.join(extra)} exited {r.returncode}: {r.stderr}")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--swarm", required=True)
    a = ap.parse_args()
    try:
        import h5py  # noqa: PLC0415  (optional: python3-h5py)
        import numpy  # noqa: PLC0415
    except ImportError as e:
        return missing(f"no h5py/numpy in {sys.executable} ({e}); install python3-h5py")
    check = Checks("trajectories.h5: ")
    with tempfile.TemporaryDirectory(prefix="swarmsim-h5-") as tmp:
        scen = os.path.join(tmp, "s.yaml")
        with open(scen, "w", encoding="utf-8") as f:
            f.write(SCENARIO)
        csv1 = run(a.swarm, scen, os.path.join(tmp, "csv1"))
        h51 = run(a.swarm, scen, os.path.join(tmp, "h51"), "--trajectories-format", "hdf5")
        h51b = run(a.swarm, scen, os.path.join(tmp, "h51b"), "--trajectories-format", "hdf5")
        csvk = run(a.swarm, scen, os.path.join(tmp, "csvk"), "--trajectories-every", str(EVERY))
        h5k = run(a.swarm, scen, os.path.join(tmp, "h5k"), "--trajectories-format", "hdf5",
                  "--trajectories-every", str(EVERY))

        check(sorted(os.listdir(h51)) == ["links.json", "metrics.json", "scenario.yaml", "trajectories.h5"],
              f"an hdf5 run writes trajectories.h5 in place of trajectories.csv: {sorted(os.listdir(h51))}")
        header, rows = read_csv(os.path.join(csv1, "trajectories.csv"))
        h_header, h_rows, h_every, dtype = read_h5(os.path.join(h51, "trajectories.h5"), h5py)
        check(h_header == header, f"the fields are the CSV's columns in order: {h_header} vs {header}")
        check(h_every == 1, f"attribute every is 1 by default, got {h_every}")
        check(len(rows) == DRONES * 100, f"the CSV has one row per drone per tick: {len(rows)}")
        check(len(h_rows) == len(rows), f"as many rows: {len(h_rows)} vs {len(rows)}")
        diffs = [(i, a_, b_) for i, (a_, b_) in enumerate(zip(rows, h_rows)) if a_ != b_]
        check(not diffs, f"every value equals the CSV's; first difference {diffs[:1]}")
        check(all(dtype[n] == numpy.float64 for n in header if n not in ("id", "status")),
              "every number column is float64")
        check(dtype["id"] == numpy.int32, f"id is int32: {dtype['id']}")
        statuses = {r[-1] for r in h_rows}
        check("virtual" in statuses and "ok" in statuses, f"statuses read back as text: {statuses}")
        check(filecmp.cmp(os.path.join(h51, "trajectories.h5"), os.path.join(h51b, "trajectories.h5"),
                          shallow=False), "two equal runs give byte-identical trajectories.h5")

        # Every K-th tick: the rows of ticks k = 0, K, 2K, ... of the every-tick file, in order
        # (the tick index of a row counted from its position: DRONES rows per tick).
        want = [r for i, r in enumerate(rows) if (i // DRONES) % EVERY == 0]
        _, rows_k = read_csv(os.path.join(csvk, "trajectories.csv"))
        check(rows_k == want, f"--trajectories-every {EVERY}: {len(rows_k)} rows, want {len(want)} "
                              f"(ticks 0, {EVERY}, ... of the every-tick CSV)")
        _, h_rows_k, h_every_k, _ = read_h5(os.path.join(h5k, "trajectories.h5"), h5py)
        check(h_rows_k == want, f"hdf5 --trajectories-every {EVERY}: {len(h_rows_k)} rows equal the CSV's")
        check(h_every_k == EVERY, f"attribute every is {EVERY}, got {h_every_k}")
        for d in (csv1, csvk):
            with open(os.path.join(d, "metrics.json"), encoding="utf-8") as f:
                m = f.read()
            with open(os.path.join(csv1, "metrics.json"), encoding="utf-8") as f:
                ref = f.read()
            strip = lambda t: "\n".join(l for l in t.splitlines()  # noqa: E731
                                        if "wall_time_s" not in l and "realtime_factor" not in l
                                        and "results_dir" not in l)
            check(strip(m) == strip(ref), f"metrics.json of {os.path.basename(d)} equals the every-tick run's "
                                          "(metrics use every tick)")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
