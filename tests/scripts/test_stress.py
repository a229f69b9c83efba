#!/usr/bin/python3
"""CTest driver: the figures and conclusions of docs/STRESS.md section 3, re-measured.

    test_stress.py --swarm PATH --scenarios DIR

Runs the section's `swarm sweep` and `swarm run` commands (about 450 runs of the 26.49 s crossing,
inproc backend) and checks each statement against sweep.csv, summary.csv or trajectories.csv,
never against printed text. `swarm margin` prints text only, so its two margins are checked as
sweep points: the bracket's safe end collides for no seed, its other end for some seed. The
expected values below are transcribed from docs/STRESS.md; a failure names the statement, what it
says and what was measured. Exit 1 if any check failed.
"""

import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
from checks import Checks

COLLISION_M = 0.18                      # 2 r
D0 = 2 * math.hypot(0.1375, 0.010)      # d_12(0) of the crossing, 0.2757 m

# "min d_12 [m] over 20 seeds (summary.csv)": min / median / max, collided of 20, Wilson 95 %.
TABLE_20 = {
    "crossing-tcp-k5-0": ((0.0158, 0.0158, 0.0158), 20, None),
    "crossing-tcp-k5-0.5": ((0.0208, 0.0224, 0.0267), 20, (0.84, 1.0)),
    "crossing-tcp-backlog-k5-0.5": ((0.0257, 0.0371, 0.0396), 20, None),
    "crossing-udp-k5-0.5": ((0.2611, 0.2757, 0.2757), 0, (0.0, 0.16)),
}
# "Per seed, k5 = 0.5 over thesis-tcp": seed -> (min d_12 [m], at t [s]).
PER_SEED = {1: (0.0224, 0.615), 2: (0.0222, 0.615), 3: (0.0229, 0.610), 4: (0.0224, 0.615),
            5: (0.0225, 0.620), 6: (0.0226, 0.615), 7: (0.0227, 0.615), 8: (0.0223, 0.615),
            9: (0.0222, 0.615), 10: (0.0222, 0.615)}
K5_0 = (0.0158, 0.585)  # "every seed gives the ideal run's 0.0158 m at t = 0.585 s"
# "The initial approach": seeds 1-10 over thesis-tcp, d_12 grows to PEAK, turns at TURN, drops
# below d_12(0) at BELOW; the backlog variant drops below at BELOW_BACKLOG, min 0.026-0.040 m.
APPROACH_SEEDS = range(1, 11)
PEAK, TURN, BELOW, BELOW_BACKLOG = 0.3134, 0.225, 0.345, 0.340
BACKLOG_MIN_RANGE = (0.026, 0.040)
IDEAL_AT_0_6 = 0.516  # "d_12 rises to 0.516 m by t = 0.6 s" over ideal links
# "Over thesis-udp N of 20 seeds stay at d_12(0)"; the others: seed -> (min d_12 [m], at t [s]).
UDP_STAY = 16
UDP_DIPS = {5: (0.2715, 1.115), 13: (0.2611, 1.100), 16: (0.2679, 1.095), 19: (0.2747, 1.135)}
# "What breaks it": --grid k_avoid=0.5,1,2 delay=0,0.05,0.1,0.15,0.25 startup.loss=0,0.5, 10 seeds;
# seeds colliding of 10 per (k_avoid, startup.loss) at each delay.
GRID_DELAYS = (0.0, 0.05, 0.1, 0.15, 0.25)
GRID = {
    (0.5, 0.0): (0, 0, 0, 10, 10),      # collides from delay 0.15 (not at 0.1)
    (0.5, 0.5): (10, 10, 10, 10, 10),   # collides at every delay
    (1.0, 0.0): (0, 0, 10, 10, 10),     # from 0.1 (not at 0.05)
    (1.0, 0.5): (10, 10, 10, 10, 10),   # every delay
    (2.0, 0.0): (0, 10, 10, 10, 10),    # from 0.05 (not at 0)
    (2.0, 0.5): (8, 9, 10, 10, 10),     # 8 of 10 at 0, 9 of 10 at 0.05, all from 0.1
}
GRID_K05_LOSS_D0 = (0.017, 0.027, 0.050)  # min / median / max min d at k_avoid 0.5, delay 0
TILT_K2_DELAY_005 = 110  # "max tilt 110° with k_avoid = 2 over ideal links with 0.05 s delay"
# `swarm margin` (any seed): (scenario, seeds, tol, safe delay, colliding delay).
MARGINS = {
    "ideal links + constant delay": ("thesis/crossing-k5-0.5", 4, 0.001, 0.11484375, 0.115625),
    "thesis-udp delay floor": ("stress/crossing-udp-k5-0.5", 10, 0.005, 0.0625, 0.065625),
}
IDEAL_MARGIN_ABOUT = 0.115              # "tolerates about 0.115 s of constant delay"
THESIS_TCP_DELAYS = (0.2, 0.3)          # "below the 0.2-0.3 s the thesis measured over TCP"


class Swarm:
    def __init__(self, swarm, scenarios, tmp):
        self.swarm, self.scenarios, self.tmp, self.n = swarm, scenarios, tmp, 0

    def _run(self, args, what):
        proc = subprocess.run([self.swarm, *args], capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise RuntimeError(f"`swarm {' '.join(args)}` ({what}) exited {proc.returncode}: "
                               f"{proc.stderr.strip()}")

    def sweep(self, scenario, seeds, grid=()):
        """(rows of sweep.csv sorted by grid point and seed, rows of summary.csv)."""
        self.n += 1
        out = os.path.join(self.tmp, f"sweep-{self.n}")
        args = ["sweep", os.path.join(self.scenarios, f"{scenario}.yaml"), "--seeds", str(seeds),
                "--out", out]
        for g in grid:
            args += ["--grid", g]
        self._run(args, scenario)
        with open(os.path.join(out, "sweep.csv"), newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(out, "summary.csv"), newline="", encoding="utf-8") as f:
            summary = list(csv.DictReader(f))
        bad = [r for r in rows if r["status"] == "failed"]  # the verdict's status: collided is a result
        if bad:
            raise RuntimeError(f"{scenario}: {len(bad)} runs failed: {bad[0]['error']}")
        return rows, summary

    def d12(self, scenario, seed, t_max):
        """(times, d_12) from trajectories.csv of `swarm run --seed`, ticks with t <= t_max."""
        self.n += 1
        out = os.path.join(self.tmp, f"run-{self.n}")
        self._run(["run", os.path.join(self.scenarios, f"{scenario}.yaml"), "--seed", str(seed),
                   "--out", out, "--quiet"], f"{scenario} seed {seed}")
        pos = {}
        with open(os.path.join(out, "trajectories.csv"), newline="", encoding="utf-8") as f:
            for row in csv.DictReader(f):
                t = float(row["t"])
                if t > t_max + 1e-9:
                    break
                pos.setdefault(t, {})[int(row["id"])] = (float(row["x"]), float(row["y"]),
                                                         float(row["z"]))
        times = sorted(pos)
        return times, [math.dist(pos[t][1], pos[t][2]) for t in times]


def r4(v):
    return round(float(v), 4)


def check_table_20(check, swarm):
    rows = {}
    for name, ((lo, med, hi), collided, wilson) in TABLE_20.items():
        rows[name], summary = swarm.sweep(f"stress/{name}", 20)
        s = summary[0]
        got = (r4(s["min_distance_min"]), r4(s["min_distance_median"]), r4(s["min_distance_max"]))
        check(got == (lo, med, hi), f"{name}: 20-seed min d_12 min / median / max is "
                                    f"{lo} / {med} / {hi}, measured {got[0]} / {got[1]} / {got[2]}")
        check(int(s["collided"]) == collided and int(s["runs"]) == 20,
              f"{name}: {collided} of 20 collided, measured {s['collided']} of {s['runs']}")
        if wilson:
            got = (round(float(s["p_collision_lo95"]), 2), round(float(s["p_collision_hi95"]), 2))
            check(got == wilson,
                  f"{name}: P in [{wilson[0]}, {wilson[1]}], measured [{got[0]}, {got[1]}]")
    # The conclusions: k5 = 0.5 over thesis-tcp collides in every seed, over thesis-udp in none.
    v = [float(r["min_distance"]) for r in rows["crossing-tcp-k5-0.5"]]
    check(max(v) < COLLISION_M, f"crossing-tcp-k5-0.5 collides (min d_12 < {COLLISION_M} m) in every "
                                f"seed; the largest min d_12 of 20 seeds is {max(v):.4f} m")
    v = [float(r["min_distance"]) for r in rows["crossing-udp-k5-0.5"]]
    check(min(v) >= COLLISION_M, f"crossing-udp-k5-0.5 is safe (min d_12 >= {COLLISION_M} m) in every "
                                 f"seed; the smallest min d_12 of 20 seeds is {min(v):.4f} m")
    return rows


def check_per_seed(check, rows):
    by_seed = {int(r["seed"]): r for r in rows["crossing-tcp-k5-0.5"]}
    for seed, (d, t) in PER_SEED.items():
        r = by_seed[seed]
        got = (r4(r["min_distance"]), round(float(r["min_distance_t"]), 3))
        check(got == (d, t), f"per-seed table, seed {seed}: min d_12 {d} m at t = {t} s, measured "
                             f"{got[0]} m at t = {got[1]} s")


def check_k5_0(check, swarm, rows):
    ideal, _ = swarm.sweep("thesis/crossing-k5-0", 1)
    ref = ideal[0]
    got = (r4(ref["min_distance"]), round(float(ref["min_distance_t"]), 3))
    check(got == K5_0, f"the ideal crossing-k5-0 run: {K5_0[0]} m at t = {K5_0[1]} s, measured "
                       f"{got[0]} m at t = {got[1]} s")
    key = ("min_distance", "min_distance_t")
    differ = [r["seed"] for r in rows["crossing-tcp-k5-0"]
              if [r[k] for k in key] != [ref[k] for k in key]]
    check(not differ, f"with k5 = 0 every thesis-tcp seed gives the ideal run's min d_12 and its time; "
                      f"seeds {', '.join(differ)} do not")


def check_approach(check, swarm, rows):
    for seed in APPROACH_SEEDS:
        times, d = swarm.d12("stress/crossing-tcp-k5-0.5", seed, 1.0)
        k = 0
        while k + 1 < len(d) and d[k + 1] >= d[k]:
            k += 1
        below = next((t for t, v in zip(times[1:], d[1:]) if v < d[0]), None)
        got = (r4(d[0]), r4(d[k]), round(times[k], 3), None if below is None else round(below, 3))
        want = (r4(D0), PEAK, TURN, BELOW)
        check(got == want, f"initial approach, thesis-tcp seed {seed}: d_12 grows from {want[0]} m to "
                           f"{PEAK} m, turns at t = {TURN} s, drops below d_12(0) at t = {BELOW} s; "
                           f"measured from {got[0]} m to {got[1]} m, turns at t = {got[2]} s, below at "
                           f"t = {got[3]} s")
        times, d = swarm.d12("stress/crossing-tcp-backlog-k5-0.5", seed, 1.0)
        below = next((round(t, 3) for t, v in zip(times[1:], d[1:]) if v < d[0]), None)
        check(below == BELOW_BACKLOG, f"backlog variant seed {seed}: below d_12(0) at t = "
                                      f"{BELOW_BACKLOG} s, measured {below}")
    v = [float(r["min_distance"]) for r in rows["crossing-tcp-backlog-k5-0.5"]]
    got = (round(min(v), 3), round(max(v), 3))
    check(got == BACKLOG_MIN_RANGE,
          f"backlog variant: min {BACKLOG_MIN_RANGE[0]}-{BACKLOG_MIN_RANGE[1]} m, measured "
          f"{got[0]}-{got[1]} m over 20 seeds")
    # Over ideal links: never closer than d_12(0); d_12 rises to 0.516 m by t = 0.6 s.
    ideal, _ = swarm.sweep("thesis/crossing-k5-0.5", 1)
    check(float(ideal[0]["min_distance_t"]) == 0.0 and float(ideal[0]["min_distance"]) == D0,
          f"over ideal links the k5 = 0.5 crossing never comes closer than d_12(0) = {D0:.4f} m; min "
          f"d_12 {ideal[0]['min_distance']} m at t = {ideal[0]['min_distance_t']} s")
    times, d = swarm.d12("thesis/crossing-k5-0.5", 1, 0.6)
    check(round(max(d), 3) == IDEAL_AT_0_6,
          f"over ideal links d_12 rises to {IDEAL_AT_0_6} m by t = 0.6 s; measured {max(d):.4f} m")
    # Over thesis-udp: UDP_STAY of 20 stay at d_12(0), the others dip to UDP_DIPS.
    udp = {int(r["seed"]): r for r in rows["crossing-udp-k5-0.5"]}
    stay = sorted(s for s, r in udp.items() if float(r["min_distance_t"]) == 0.0)
    dips = {s: (r4(r["min_distance"]), round(float(r["min_distance_t"]), 3))
            for s, r in udp.items() if s not in stay}
    check(len(stay) == UDP_STAY, f"over thesis-udp {UDP_STAY} of 20 seeds stay at d_12(0); measured "
                                 f"{len(stay)} (the others: seeds {sorted(dips)})")
    check(dips == UDP_DIPS, f"over thesis-udp the seeds that dip below d_12(0) are "
                            f"{ {s: v for s, v in sorted(UDP_DIPS.items())} } (min d_12, t); measured "
                            f"{ {s: v for s, v in sorted(dips.items())} }")


def check_grid(check, swarm):
    rows, summary = swarm.sweep("stress/crossing-tcp-k5-0.5", 10, [
        "k_avoid=0.5,1,2", "delay=" + ",".join(f"{d:g}" for d in GRID_DELAYS), "startup.loss=0,0.5"])
    for (k, loss), want in GRID.items():
        got = []
        for delay in GRID_DELAYS:
            point = [s for s in summary if float(s["k_avoid"]) == k and float(s["delay"]) == delay
                     and float(s["startup.loss"]) == loss]
            got.append(int(point[0]["collided"]) if len(point) == 1 else None)
        delays = ", ".join(f"{d:g}" for d in GRID_DELAYS)
        check(tuple(got) == want,
              f"'what breaks it', k_avoid {k:g}, start-up loss {loss:g}: seeds colliding of 10 at "
              f"delay {delays} are {', '.join(map(str, want))}; measured {', '.join(map(str, got))}")
    point = [s for s in summary if float(s["k_avoid"]) == 0.5 and float(s["delay"]) == 0.0
             and float(s["startup.loss"]) == 0.5][0]
    got = tuple(round(float(point[c]), 3) for c in
                ("min_distance_min", "min_distance_median", "min_distance_max"))
    check(got == GRID_K05_LOSS_D0, f"k_avoid 0.5, start-up loss 0.5, delay 0: min d "
                                   f"{' / '.join(map(str, GRID_K05_LOSS_D0))} m, measured "
                                   f"{' / '.join(map(str, got))} m")
    tilt, _ = swarm.sweep("thesis/crossing-k5-0.5", 1, ["k_avoid=2", "delay=0.05"])
    got = float(tilt[0]["max_tilt_deg"])
    check(round(got) == TILT_K2_DELAY_005, f"max tilt {TILT_K2_DELAY_005}° with k_avoid = 2 over ideal "
                                           f"links with 0.05 s delay; measured {got:.1f}°")


def check_margins(check, swarm):
    for what, (scenario, seeds, tol, safe, collides) in MARGINS.items():
        check(0 < collides - safe <= tol,
              f"margin ({what}): bracket ({safe}, {collides}] is not within its tol {tol}")
        extra = (0.0, 0.4, *THESIS_TCP_DELAYS) if scenario.startswith("thesis/") else ()
        delays = sorted({safe, collides, *extra})
        _, summary = swarm.sweep(scenario, seeds, ["delay=" + ",".join(repr(d) for d in delays)])
        n = {float(s["delay"]): int(s["collided"]) for s in summary}
        check(n[safe] == 0, f"margin ({what}): no seed of {seeds} collides at delay {safe}; "
                            f"{n[safe]} do")
        check(n[collides] >= 1, f"margin ({what}): some seed of {seeds} collides at delay {collides}; "
                                f"none does")
        if extra:
            check(n[0.0] == 0 and n[0.4] >= 1, f"margin ({what}): the search interval [0, 0.4] has a "
                                               f"safe lower and colliding upper end; {n[0.0]} and "
                                               f"{n[0.4]} of {seeds} seeds collide there")
            check(safe < IDEAL_MARGIN_ABOUT <= collides,
                  f"margin ({what}): 'about {IDEAL_MARGIN_ABOUT} s' lies outside ({safe}, {collides}]")
            check(all(n[d] == seeds for d in THESIS_TCP_DELAYS),
                  f"margin ({what}): every seed collides at the thesis's TCP delays "
                  f"{THESIS_TCP_DELAYS}; collided {[n[d] for d in THESIS_TCP_DELAYS]} of {seeds}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--scenarios", required=True, help="the scenarios/ directory")
    args = parser.parse_args()
    check = Checks("docs/STRESS.md: ")
    with tempfile.TemporaryDirectory(prefix="swarmsim-stress-test-") as tmp:
        swarm = Swarm(args.swarm, args.scenarios, tmp)
        try:
            rows = check_table_20(check, swarm)
            check_per_seed(check, rows)
            check_k5_0(check, swarm, rows)
            check_approach(check, swarm, rows)
            check_grid(check, swarm)
            check_margins(check, swarm)
        except RuntimeError as e:
            check(False, str(e))
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
