#!/usr/bin/python3
"""Plot one `swarm run` results directory (docs/RESULTS.md) as PNG files.

    scripts/plot.py RESULTS_DIR [--out DIR]

Reads RESULTS_DIR/{trajectories.csv, metrics.json, scenario.yaml} and writes, into DIR
(default RESULTS_DIR/plots):
  positions-<id>.png  x, y and altitude (= -z) of each flying drone against its reference
                      over time (like thesis Figures 4.5, 4.8, 4.17, 4.18);
  distances.png       d_ij(t) of every pair, the collision band d < 2 r shaded;
  topview.png         all paths seen from above, with start and end markers.
Frames: W is NED (x north, y east, z down), positions in metres; altitude h = -z.
Needs Debian's python3-matplotlib (Agg backend); nothing else beyond the standard library.
Exit codes: 0 done, 2 bad input (names the file), 3 matplotlib missing.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

# Columns of trajectories.csv this script reads (docs/RESULTS.md).
NUMERIC_COLUMNS = ("t", "x", "y", "z", "p_e_x", "p_e_y", "p_e_z")
REQUIRED_COLUMNS = NUMERIC_COLUMNS + ("id", "status")


class InputError(Exception):
    """A results file is missing or malformed; the message names the file."""


# ---------------------------------------------------------------- reading a results directory

def read_metrics(path):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    try:
        with open(path, encoding="utf-8") as f:
            metrics = json.load(f)
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}") from e
    for key in ("scenario", "collision_distance_m"):
        if key not in metrics:
            raise InputError(f"{path}: key '{key}' missing")
    return metrics


def _flow_list(path, text, key):
    """The numbers of `key: [a, b, c]` inside the `formation:` block of scenario.yaml."""
    block = re.search(r"^formation:\s*\n((?:[ \t]+.*\n?)*)", text, re.MULTILINE)
    if block is None:
        raise InputError(f"{path}: no 'formation:' section")
    item = re.search(rf"^[ \t]+{key}:\s*\[([^\]]*)\]", block.group(1), re.MULTILINE)
    if item is None:
        raise InputError(f"{path}: formation.{key} not found as a [x, y, z] list")
    try:
        values = [float(v) for v in item.group(1).split(",")]
    except ValueError as e:
        raise InputError(f"{path}: formation.{key}: {e}") from e
    if len(values) != 3:
        raise InputError(f"{path}: formation.{key}: expected 3 numbers, got {len(values)}")
    return values


def read_formation(path):
    """(attitude_rpy [rad], omega_f [rad/s, F]) of the formation frame.

    scenario.yaml is written by scenario_to_yaml() with flow lists (`omega_f: [0, 0, 0]`), so a
    line reader suffices and PyYAML is not needed.
    """
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return _flow_list(path, text, "attitude_rpy"), _flow_list(path, text, "omega_f")


def read_trajectories(path):
    """{id: {"kind": "flying"|"virtual", column: [values per tick]}} in tick order."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (was the run made with --no-trajectories?)")
    drones = {}
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = [c for c in REQUIRED_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise InputError(f"{path}: columns missing: {', '.join(missing)}")
        for row in reader:
            try:
                drone_id = int(row["id"])
                values = {c: float(row[c]) for c in NUMERIC_COLUMNS}
            except (TypeError, ValueError) as e:
                raise InputError(f"{path}:{reader.line_num}: {e}") from e
            d = drones.setdefault(drone_id, {c: [] for c in NUMERIC_COLUMNS} | {"kind": "virtual"})
            for c in NUMERIC_COLUMNS:
                d[c].append(values[c])
            if row["status"] != "virtual":
                d["kind"] = "flying"
    if not drones:
        raise InputError(f"{path}: no data rows")
    times = next(iter(drones.values()))["t"]
    for drone_id, d in drones.items():
        if d["t"] != times:
            raise InputError(f"{path}: drone {drone_id} has other tick times than drone "
                             f"{next(iter(drones))}")
    return drones


# ---------------------------------------------------------------- maths (plain lists, no numpy)

def _matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _rpy_matrix(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll) (docs/SCENARIO.md)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = [[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]]
    ry = [[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]]
    rx = [[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]]
    return _matmul(rz, _matmul(ry, rx))


def _exp_so3(w):
    """exp(S(w)) by Rodrigues' formula."""
    angle = math.sqrt(sum(c * c for c in w))
    if angle == 0.0:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    kx, ky, kz = (c / angle for c in w)
    k = [[0.0, -kz, ky], [kz, 0.0, -kx], [-ky, kx, 0.0]]
    k2 = _matmul(k, k)
    s, c = math.sin(angle), 1.0 - math.cos(angle)
    return [[(i == j) + s * k[i][j] + c * k2[i][j] for j in range(3)] for i in range(3)]


def formation_attitude(rpy, omega_f, t):
    """R_f(t) = R_f0 exp(S(omega_f) t) (thesis 3.79, docs/SCENARIO.md)."""
    return _matmul(_rpy_matrix(*rpy), _exp_so3([w * t for w in omega_f]))


def references_w(drone, rpy, omega_f):
    """The reference position in W at every tick, from the CSV.

    p_e = R_f^T (rho_r - rho) (3.81a), so rho_r = rho + R_f p_e: position plus the published error
    rotated into W. With the shipped scenarios' constant formation (R_f = I) it is rho + p_e.
    """
    constant = all(w == 0.0 for w in omega_f)
    r_const = formation_attitude(rpy, omega_f, 0.0)
    refs = ([], [], [])
    for k, t in enumerate(drone["t"]):
        r = r_const if constant else formation_attitude(rpy, omega_f, t)
        pos = (drone["x"][k], drone["y"][k], drone["z"][k])
        p_e = (drone["p_e_x"][k], drone["p_e_y"][k], drone["p_e_z"][k])
        for i in range(3):
            refs[i].append(pos[i] + sum(r[i][j] * p_e[j] for j in range(3)))
    return refs


def pair_distances(drones):
    """{(i, j): [d_ij per tick]} for every pair i < j, from the W positions."""
    ids = sorted(drones)
    out = {}
    for a, i in enumerate(ids):
        for j in ids[a + 1:]:
            di, dj = drones[i], drones[j]
            out[(i, j)] = [math.sqrt((di["x"][k] - dj["x"][k]) ** 2 + (di["y"][k] - dj["y"][k]) ** 2
                                     + (di["z"][k] - dj["z"][k]) ** 2)
                           for k in range(len(di["t"]))]
    return out


# ---------------------------------------------------------------- figures, one function each

def plot_positions(plt, run, drone_id, out_dir):
    """x, y, altitude of one flying drone against its reference (solid: drone, dashed: reference)."""
    d = run["drones"][drone_id]
    ref_x, ref_y, ref_z = references_w(d, *run["formation"])
    panels = (("x (north) [m]", d["x"], ref_x),
              ("y (east) [m]", d["y"], ref_y),
              ("altitude = -z [m]", [-z for z in d["z"]], [-z for z in ref_z]))
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
    for ax, (label, pos, ref) in zip(axes, panels):
        ax.plot(d["t"], pos, color="C0", label=f"drone {drone_id}")
        ax.plot(d["t"], ref, color="C3", linestyle="--", label="reference")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"{run['name']}: drone {drone_id} position vs reference (W, NED)")
    fig.tight_layout()
    return _save(plt, fig, out_dir, f"positions-{drone_id}.png")


def plot_distances(plt, run, out_dir):
    """d_ij(t) of every pair; the band d < 2 r (collision) shaded; the overall minimum marked."""
    distances = pair_distances(run["drones"])
    times = next(iter(run["drones"].values()))["t"]
    d_coll = run["collision_distance_m"]
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.axhspan(0.0, d_coll, color="red", alpha=0.15, label=f"collision: d < 2 r = {d_coll:.3g} m")
    many = len(distances) > 10
    best = min(distances, key=lambda p: min(distances[p]))
    for pair, d in distances.items():
        if many and pair != best:
            ax.plot(times, d, linewidth=0.7, alpha=0.5, color="grey")
        else:
            ax.plot(times, d, linewidth=1.5, label=f"d_{pair[0]},{pair[1]}")
    k_min = min(range(len(times)), key=lambda k: distances[best][k])
    ax.plot(times[k_min], distances[best][k_min], "kv")
    ax.annotate(f"min d_{best[0]},{best[1]} = {distances[best][k_min]:.4f} m at t = {times[k_min]:.3f} s",
                (times[k_min], distances[best][k_min]), textcoords="offset points", xytext=(10, 10))
    if many:
        ax.plot([], [], linewidth=0.7, color="grey", label=f"the other {len(distances) - 1} pairs")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("d_ij = |rho_i - rho_j| [m]")
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    ax.set_title(f"{run['name']}: inter-agent distances")
    fig.tight_layout()
    return _save(plt, fig, out_dir, "distances.png")


def plot_topview(plt, run, out_dir):
    """Paths seen from above: east (y) to the right, north (x) up; o start, s end, * virtual."""
    fig, ax = plt.subplots(figsize=(7, 7))
    for n, (drone_id, d) in enumerate(sorted(run["drones"].items())):
        colour = f"C{n % 10}"
        if d["kind"] == "virtual":
            ax.plot(d["y"][0], d["x"][0], "*", color=colour, markersize=14, zorder=2,
                    label=f"virtual {drone_id} (altitude {-d['z'][0]:.2f} m)")
            continue
        ax.plot(d["y"], d["x"], color=colour, label=f"drone {drone_id}")
        ax.plot(d["y"][0], d["x"][0], "o", color=colour, fillstyle="none", markersize=9, zorder=4)
        ax.plot(d["y"][-1], d["x"][-1], "s", color=colour, zorder=4)
    ax.plot([], [], "ko", fillstyle="none", label="start")
    ax.plot([], [], "ks", label="end")
    ax.set_xlabel("y (east) [m]")
    ax.set_ylabel("x (north) [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    ax.set_title(f"{run['name']}: top view (W, NED, seen from above)")
    fig.tight_layout()
    return _save(plt, fig, out_dir, "topview.png")


def _save(plt, fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


# ---------------------------------------------------------------- command line

def load_run(results_dir):
    if not os.path.isdir(results_dir):
        raise InputError(f"{results_dir}: no such directory")
    metrics = read_metrics(os.path.join(results_dir, "metrics.json"))
    return {
        "name": metrics["scenario"],
        "collision_distance_m": float(metrics["collision_distance_m"]),
        "formation": read_formation(os.path.join(results_dir, "scenario.yaml")),
        "drones": read_trajectories(os.path.join(results_dir, "trajectories.csv")),
    }


def import_pyplot():
    try:
        import matplotlib
    except ImportError:
        print(f"plot.py: matplotlib is not importable by {sys.executable}; install Debian's "
              "python3-matplotlib and run with /usr/bin/python3", file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results_dir", metavar="RESULTS_DIR", help="a directory written by `swarm run`")
    parser.add_argument("--out", metavar="DIR", help="where to write the PNGs (default RESULTS_DIR/plots)")
    args = parser.parse_args(argv)
    plt = import_pyplot()
    try:
        run = load_run(args.results_dir)
    except InputError as e:
        print(f"plot.py: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    out_dir = args.out or os.path.join(args.results_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    written = [plot_positions(plt, run, i, out_dir)
               for i, d in sorted(run["drones"].items()) if d["kind"] == "flying"]
    if len(run["drones"]) > 1:
        written.append(plot_distances(plt, run, out_dir))
    written.append(plot_topview(plt, run, out_dir))
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
