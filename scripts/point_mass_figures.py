#!/usr/bin/python3
"""The figures of docs/POINT_MASS.md from `swarm run` results of the chapter-3 scenarios, beside the
thesis's closed forms. Standard library only.

    scripts/point_mass_figures.py RESULTS_DIR...

Each RESULTS_DIR is a run of scenarios/thesis/ch3-single-1d-apf.yaml, ch3-single-1d-clf.yaml or
ch3-double-2d.yaml (recognised by the scenario name in its metrics.json); the script reads its
trajectories.csv and scenario.yaml (the gains and references as run) and prints one block per run.
Exit codes: 0 done, 2 bad input (names the file).
"""

import csv
import json
import math
import os
import re
import sys


def fail(msg):
    print("point_mass_figures.py: " + msg, file=sys.stderr)
    sys.exit(2)


def read_run(d):
    try:
        with open(os.path.join(d, "metrics.json")) as f:
            metrics = json.load(f)
        with open(os.path.join(d, "scenario.yaml")) as f:
            scenario = f.read()
        ticks = {}
        with open(os.path.join(d, "trajectories.csv")) as f:
            for row in csv.DictReader(f):
                ticks.setdefault(float(row["t"]), []).append(
                    ([float(row["x"]), float(row["y"]), float(row["z"])],
                     [float(row["vx"]), float(row["vy"]), float(row["vz"])]))
    except (OSError, ValueError, KeyError) as e:
        fail(f"{d}: {e}")
    return metrics, scenario, [ticks[t] for t in sorted(ticks)], sorted(ticks)


def drones(scenario):
    """(reference, kp, kv, k_avoid) of each drone, from the scenario as run (scenario_to_yaml's lines)."""
    refs = [list(map(float, m.split(","))) for m in re.findall(r"^    reference: \[([^\]]*)\]", scenario, re.M)]
    gains = re.findall(r"^    gains: \{kp: ([^,]+), kv: ([^,]+), k_avoid: ([^}]+)\}", scenario, re.M)
    waves = re.findall(r"^    reference_wave: \{amplitude: \[([^\]]*)\], phase: ([^}]+)\}", scenario, re.M)
    return refs, [tuple(map(float, g)) for g in gains], [(list(map(float, a.split(","))), float(p)) for a, p in waves]


def rho_f(scenario):
    m = re.search(r"^  rho_f: \[([^\]]*)\]", scenario, re.M)
    return list(map(float, m.group(1).split(","))) if m else [0.0, 0.0, 0.0]


def clf(metrics, scenario, track):
    refs, gains, _ = drones(scenario)
    k1, k2, k3 = gains[0][0], gains[1][0], gains[0][2]
    x1r, x2r = refs[0][0], refs[1][0]
    dr = x1r - x2r
    c = -((k3 / (k1 * dr)) * (1 + k1 / k2)) ** (1.0 / 3.0)  # (A.4), the real cube root of a negative number
    xt1 = (c - dr) / (1 + k1 / k2)
    xt2 = -k1 / k2 * xt1
    B = k3 * (2 * c - 3 * dr) / (c ** 4 * dr)  # (A.3) at (A.4)
    tr, s = -k1 - k2 + 2 * B, math.sqrt((k1 - k2) ** 2 + 4 * B * B)

    def V(x1, x2):  # (3.47)
        d = x1 - x2
        return 0.5 * k1 * (x1 - x1r) ** 2 + 0.5 * k2 * (x2 - x2r) ** 2 + 0.5 * k3 * (1 / d - 1 / dr) ** 2

    xs = [(t[0][0][0], t[1][0][0]) for t in track]
    Vs = [V(a, b) for a, b in xs]
    rises = sum(1 for a, b in zip(Vs, Vs[1:]) if b > a + 1e-12 * Vs[0])  # above V's own rounding
    x1, x2 = xs[-1]
    print(f"  (A.4) d_12 = {c:.12f}   run: {x1 - x2:.12f}   (difference {abs(x1 - x2 - c):.1e} m)")
    print(f"  (A.4) x~_1 = {xt1:.12f}, x~_2 = {xt2:.12f}   run: {x1 - x1r:.12f}, {x2 - x2r:.12f}")
    print(f"  (A.2) eigenvalues there: {(tr - s) / 2:.4f}, {(tr + s) / 2:.4f} 1/s")
    print(f"  d_12 sign kept: {all((a - b) < 0 for a, b in xs) == (xs[0][0] - xs[0][1] < 0)};"
          f" min |d_12| = {min(abs(a - b) for a, b in xs):.4f} m;"
          f" V (3.47): {Vs[0]:.4f} -> {Vs[-1]:.6f}, ticks on which it rose by more than 1e-12 V(0): {rises}")


def double(metrics, scenario, track):
    refs, gains, _ = drones(scenario)
    f = rho_f(scenario)
    kp1, kp2, k5 = gains[0][0], gains[1][0], gains[0][2]
    r12 = math.dist(refs[0], refs[1])

    def V(t):  # (3.65)
        p = [[t[i][0][a] - f[a] for a in range(3)] for i in range(2)]
        v = [t[i][1] for i in range(2)]
        e = 1 / math.dist(p[0], p[1]) - 1 / r12
        return (0.5 * kp1 * math.dist(p[0], refs[0]) ** 2 + 0.5 * kp2 * math.dist(p[1], refs[1]) ** 2 +
                0.5 * sum(x * x for x in v[0]) + 0.5 * sum(x * x for x in v[1]) + 0.5 * k5 * e * e)

    Vs = [V(t) for t in track]
    d = [math.dist(t[0][0], t[1][0]) for t in track]
    bound = 1 / (1 / r12 + math.sqrt(2 * Vs[0] / k5))
    print(f"  min d_12 = {min(d):.4f} m (at t = {metrics['min_distance']['t']} s); bound from V (3.65) <= V(0):"
          f" {bound:.4f} m; d_12(end) = {d[-1]:.6f} m (d_12,r = {r12})")
    print(f"  V (3.65): {Vs[0]:.4f} -> {Vs[-1]:.2e}, ticks on which it rose: {sum(1 for a, b in zip(Vs, Vs[1:]) if b > a + 1e-12 * Vs[0])},"
          f" by at most {max(b - a for a, b in zip(Vs, Vs[1:])):.1e}")
    print(f"  final position errors: {max(m['final_position_error'] for m in metrics['drones']):.2e} m")


def apf(metrics, scenario, track, times):
    refs, gains, waves = drones(scenario)
    k1, k2 = gains[0][0], gains[0][2]
    vel = re.search(r"reference_velocity: \[([^\]]*)\]", scenario)
    freq = float(re.search(r"reference_frequency: ([0-9.e+-]+)", scenario).group(1))
    d0 = refs[0][0] - refs[1][0]
    (a1, f1), (a2, f2) = waves[0], waves[1]
    C = math.hypot(a1[0] * math.cos(f1) - a2[0] * math.cos(f2), a1[0] * math.sin(f1) - a2[0] * math.sin(f2))
    M1, M2, M3 = d0 + C, 1 / (d0 - C), 2 * math.pi * freq * C  # (3.11)
    b = k1 * M1 + 2 * k2 * M2 + M3
    eps1 = (-b + math.sqrt(b * b + 8 * k1 * k2)) / (2 * k1)  # (3.13)
    gaps = [[t[i][0][0] - t[i + 1][0][0] for i in range(len(t) - 1)] for t in track]
    print(f"  (3.11) M1 = {M1:.4f} m, M2 = {M2:.4f} 1/m, M3 = {M3:.4f} m/s (reference velocity {vel.group(1)} m/s);"
          f" (3.13) eps_1 = {eps1:.4f} m")
    print(f"  order kept (no overtaking): {all(g > 0 for gs in gaps for g in gs)}; min gap of each pair of"
          f" neighbours: {', '.join(f'{min(gs[i] for gs in gaps):.4f}' for i in range(len(gaps[0])))} m;"
          f" d_12(0) = {gaps[0][0]:.4f} m")
    print(f"  final tracking errors: {max(m['final_position_error'] for m in metrics['drones']):.2e} m")


def main():
    if len(sys.argv) < 2:
        fail("usage: point_mass_figures.py RESULTS_DIR...")
    for d in sys.argv[1:]:
        metrics, scenario, track, times = read_run(d)
        name = metrics.get("scenario", "")
        print(f"{name} ({d}):")
        if name == "ch3-single-1d-clf":
            clf(metrics, scenario, track)
        elif name == "ch3-double-2d":
            double(metrics, scenario, track)
        elif name == "ch3-single-1d-apf":
            apf(metrics, scenario, track, times)
        else:
            fail(f"{d}: not a run of a chapter-3 scenario ({name!r})")


if __name__ == "__main__":
    main()
