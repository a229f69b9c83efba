#!/usr/bin/env python3
"""Regenerate docs/VALIDATION.md: our runs of the shipped thesis scenarios against the thesis's
simulated values (de Jonge 2020, sections 4.2.2 and 4.3, Tables 4.1-4.4).

    scripts/validation.py [--swarm PATH] [--write | --out FILE] [--json FILE]

Runs every scenario of scenarios/thesis/ with `swarm run` (inproc backend) twice, with
--feedforward agent and --feedforward full, into a temporary directory, computes the thesis's
quantities from trajectories.csv with the thesis's own definitions, cross-checks them against
metrics.json, and prints the Markdown report on stdout; --write writes it to docs/VALIDATION.md
instead, --out FILE to FILE (nothing in the repository is written unless asked). The report depends only on the runs' results (no
paths, times or options in it), so a fresh report equals the committed one while the results do.
--json FILE also writes the values behind the report (schema: measurements() below), which
tests/scripts/test_validation.py checks against the claims the report makes. Standard library only.
Exit codes: 0 done, 1 a run failed or metrics.json disagrees (the report is still written),
2 bad input (a missing file or program, named).
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import swarmsim_results  # noqa: E402  (the one reader of a results directory)
from swarmsim_results import InputError  # noqa: E402


def read_trajectories(results_dir):
    """{id: {"kind": "flying"|"virtual", "t": [...], column: [values per tick]}} from swarmsim_results.Run."""
    run = swarmsim_results.Run(results_dir)
    drones = {}
    for j, drone_id in enumerate(run.ids):
        d = {"kind": run.kinds[j], "t": run.t.tolist()}
        for c in run.columns():
            d[c] = run.col(c)[:, j].tolist()
        drones[drone_id] = d
    return drones

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
SCENARIO_DIR = os.path.join(REPO, "scenarios", "thesis")
SCENARIOS = ("step-single", "virtual-k5-0", "virtual-k5-1", "crossing-k5-0", "crossing-k5-0.5",
             "swap8-k0", "swap8-kavoid")
MODES = ("agent", "full")
ABLATION = "none"  # --feedforward none: w_d = w_d' = 0, run for the thesis scenarios only
STRESS = (("crossing-tcp-k5-0", 0.240, "crashed"), ("crossing-tcp-k5-0.5", 0.275, "no collision"))
STRESS_SEEDS = 10
SAMPLE_RATE_HZ = 200  # (4.15): n = 200 Delta t samples
AXES = ("x", "y", "z")
CROSS_CHECK_TOL = 1e-9  # relative; both sides compute the same numbers from the same doubles

# The thesis's SIMULATED values (not its experiments).
THESIS_MIN_D = {  # min d_12 [m], section 4.2.2 and 4.3 text
    "virtual-k5-0": 0.3360, "virtual-k5-1": 0.4629, "crossing-k5-0": 0.0156, "crossing-k5-0.5": 0.2757}
THESIS_T41 = ({"x": 0.5709, "y": 0.0057, "z": 0.7807}, 27.995)  # Table 4.1, (4.15), Delta t [s]
THESIS_T42 = {  # Table 4.2, first reach [s], simulation rows
    "step-single": {"x": 1.37, "y": 1.38, "z": 1.1},
    "virtual-k5-0": {"x": 1.37, "y": 1.38, "z": 1.1},
    "virtual-k5-1": {"x": 1.07, "y": 2.31, "z": 1.59}}
THESIS_T43 = {  # Table 4.3, (4.15), Delta t [s]
    "virtual-k5-0": ({"x": 0.9371, "y": 0.0093, "z": 1.2815}, 17.055),
    "virtual-k5-1": ({"x": 0.8321, "y": 0.0119, "z": 1.0315}, 22.73)}
THESIS_T44 = {  # Table 4.4, crossing with k5 = 0.5, per drone: (4.15), Delta t [s]
    1: ({"x": 0.6540, "y": 0.2413, "z": 0.8788}, 23.82),
    2: ({"x": 0.5881, "y": 0.2170, "z": 0.7902}, 26.49)}


# ---------------------------------------------------------------- the thesis's definitions

def rms_415(values, dt):
    """(4.15): (1/Dt) sqrt(p(1)^2 + ... + p(n)^2), n = 200 Dt: the samples t_k = k/200 < Dt."""
    n = round(SAMPLE_RATE_HZ * dt)
    if len(values) < n:
        raise ValueError(f"(4.15) over {dt} s needs {n} samples, the run has {len(values)}")
    return math.sqrt(sum(v * v for v in values[:n])) / dt


def first_reach(times, values):
    """Table 4.2: first tick at which p_e,k is 0 or has the other sign than at t = 0 (None: never)."""
    p0 = values[0]
    for t, v in zip(times, values):
        if p0 == 0.0 or v * p0 <= 0.0:
            return t
    return None


def distance_series(a, b):
    return [math.sqrt((a["x"][k] - b["x"][k]) ** 2 + (a["y"][k] - b["y"][k]) ** 2
                      + (a["z"][k] - b["z"][k]) ** 2) for k in range(len(a["t"]))]


def collision_episodes(times, d, d_coll):
    """[(t start, closest distance)] of the runs of consecutive ticks with d < 2 r."""
    episodes, inside = [], False
    for t, v in zip(times, d):
        if v < d_coll and not inside:
            episodes.append([t, v])
        elif v < d_coll:
            episodes[-1][1] = min(episodes[-1][1], v)
        inside = v < d_coll
    return episodes


# ---------------------------------------------------------------- running and analysing

class Run:
    """One `swarm run` of a scenario, analysed from its trajectories.csv."""

    def __init__(self, name, mode, results_dir):
        self.name, self.mode = name, mode
        metrics_path = os.path.join(results_dir, "metrics.json")
        if not os.path.isfile(metrics_path):
            raise InputError(f"{metrics_path}: no such file")
        try:
            with open(metrics_path, encoding="utf-8") as f:
                self.metrics = json.load(f)
            self.duration = float(self.metrics["duration_s"])
            self.d_coll = float(self.metrics["collision_distance_m"])
        except json.JSONDecodeError as e:
            raise InputError(f"{metrics_path}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}") from e
        except KeyError as e:
            raise InputError(f"{metrics_path}: key {e} missing") from e
        self.drones = read_trajectories(results_dir)
        self.times = next(iter(self.drones.values()))["t"]
        if len(self.times) > 1 and abs(self.times[1] - self.times[0] - 1.0 / SAMPLE_RATE_HZ) > 1e-12:
            raise InputError(f"{results_dir}: ticks are not {SAMPLE_RATE_HZ} Hz; (4.15) assumes them")
        scenario_path = os.path.join(results_dir, "scenario.yaml")
        if not os.path.isfile(scenario_path):
            raise InputError(f"{scenario_path}: no such file")
        with open(scenario_path, encoding="utf-8") as f:
            self.k_avoid = sorted({float(v) for v in re.findall(r"k_avoid: ([^,}\s]+)", f.read())})
        self.flying = [i for i in sorted(self.drones) if self.drones[i]["kind"] == "flying"]
        self.pairs = {}
        ids = sorted(self.drones)
        for n, i in enumerate(ids):
            for j in ids[n + 1:]:
                d = distance_series(self.drones[i], self.drones[j])
                k = min(range(len(d)), key=d.__getitem__)
                self.pairs[(i, j)] = {"d": d, "min": d[k], "k_min": k,
                                      "episodes": collision_episodes(self.times, d, self.d_coll)}

    def min_pair(self):
        return min(self.pairs, key=lambda p: self.pairs[p]["min"])

    def rms(self, drone_id, dt=None):
        d = self.drones[drone_id]
        return {a: rms_415(d[f"p_e_{a}"], self.duration if dt is None else dt) for a in AXES}

    def reach(self, drone_id):
        d = self.drones[drone_id]
        return {a: first_reach(d["t"], d[f"p_e_{a}"]) for a in AXES}

    def liftoff(self, drone_id):
        """First tick at which the drone is above the ground (z < 0)."""
        d = self.drones[drone_id]
        return next((t for t, z in zip(d["t"], d["z"]) if z < 0.0), None)

    def cross_check(self):
        """[(what, ours, metrics.json)] where our CSV-derived value disagrees with metrics.json."""
        bad = []

        def differ(a, b):
            if a is None or b is None:
                return a is not b
            return abs(a - b) > CROSS_CHECK_TOL * max(1.0, abs(a), abs(b))

        for entry in self.metrics.get("min_distance_per_pair") or []:
            pair = tuple(sorted(entry["pair"]))
            if pair not in self.pairs:
                bad.append((f"pair {pair}", None, entry["value"]))
            elif differ(self.pairs[pair]["min"], entry["value"]):
                bad.append((f"min d_{pair[0]}{pair[1]}", self.pairs[pair]["min"], entry["value"]))
        n_episodes = sum(len(p["episodes"]) for p in self.pairs.values())
        if n_episodes != len(self.metrics.get("collisions", [])):
            bad.append(("collision episodes", n_episodes, len(self.metrics.get("collisions", []))))
        for m in self.metrics["drones"]:
            rms, reach = self.rms(m["id"]), self.reach(m["id"])
            for a in AXES:
                if differ(rms[a], m["rms_modified"][a]):
                    bad.append((f"drone {m['id']} rms_modified.{a}", rms[a], m["rms_modified"][a]))
                if differ(reach[a], m["first_reach_time"][a]):
                    bad.append((f"drone {m['id']} first_reach_time.{a}", reach[a],
                                m["first_reach_time"][a]))
        return bad


def run_swarm(swarm, name, mode, tmp):
    out = os.path.join(tmp, f"{name}-{mode}")
    scenario = os.path.join(SCENARIO_DIR, f"{name}.yaml")
    if not os.path.isfile(scenario):
        raise InputError(f"{scenario}: no such file")
    cmd = [swarm, "run", scenario, "--out", out, "--feedforward", mode, "--quiet"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"`{' '.join(cmd)}` exited {proc.returncode}:\n{proc.stderr.strip()}")
    return Run(name, mode, out)


# ---------------------------------------------------------------- Markdown helpers

def f4(v):
    return "n/a" if v is None else f"{v:.4f}"


def f3(v):
    return "never" if v is None else f"{v:.3f}"


def ratio(ours, thesis):
    return None if ours is None or not thesis else ours / thesis


def verdict(r):
    """A size word for ours/thesis; differences beyond 10% are called large, in bold."""
    if r is None:
        return "not comparable"
    p = (r - 1.0) * 100.0
    if abs(p) < 0.5:
        return "agrees (within 0.5%)"
    if abs(p) <= 10.0:
        return f"ours {p:+.1f}%"
    return f"**ours {p:+.0f}%: a large difference**"


def table(header, rows):
    def cells(values):  # a "|" inside a cell would end it
        return "| " + " | ".join(str(v).replace("|", "\\|") for v in values) + " |"

    out = [cells(header), "|" + "|".join("---" for _ in header) + "|"]
    out += [cells(row) for row in rows]
    return out + [""]


# ---------------------------------------------------------------- report sections

MODEL_PROSE = """\
## Why our simulation and the thesis's differ at all

These hold for every row below; the rows add what is specific to them.

- **Different simulated plant.** The thesis's simulations ran the Parrot Mambo model of its
  Simulink set-up (Simulink Support Package for Parrot Minidrones, section 4.1; the thesis never
  writes the model down); that model has motor dynamics. Ours integrates the bare rigid body
  (3.76) with RK4 at 1 kHz on a ground plane: thrust and torques act instantly and are held over
  the 5 ms control tick, the controller sees the true state (no sensors, estimator or noise).
- **Different takeoff.** Section 4.2.2 itself says that the simulated takeoff differed from the
  experimental one, and moved the simulated virtual drone to an altitude of 1 m (instead of the
  experiment's 1.5 m) for that reason. Every run here starts on the ground, so the takeoff is
  inside every number.
- **An inferred start.** The "small offset in y-direction" of the single-drone step (4.2.2) is not
  given; we use 0.01 m, inferred from Table 4.1's y/x ratio (0.0057 / 0.5709), and reuse it in the
  virtual-drone scenarios. Table 4.1's y row therefore agrees with its x row *by construction*,
  and the y rows of Table 4.3, driven by the same offset, are no independent evidence either.
- **An unspecified feedforward.** The thesis does not say how the derivatives inside (3.119) and
  (3.125) are obtained. `agent` mode uses what an agent really has, `full` an oracle; the
  section "Feedforward" below shows how much that choice moves the numbers.
- **(4.15) is not an RMS.** It is (1/Δt) sqrt(Σ p_e,k²) over n = 200 Δt samples, so it scales
  with 1/Δt (and with the sample rate) at a fixed trajectory; we use exactly the thesis's Δt and
  200 Hz. The thesis's own numbers confirm that it used this formula (section "(4.15) in the
  thesis's own numbers").
"""

DEFINITIONS_PROSE = """\
## How each quantity is computed (from trajectories.csv, not from metrics.json)

- **min d_12**: the smallest |rho_1 - rho_2| over the 200 Hz control ticks (true positions, W).
  A collision is d < 2 r = 0.18 m (Mambo body 0.18 x 0.18 m).
- **(4.15)**: (1/Δt) sqrt(p_e,k(t_0)² + ... + p_e,k(t_{n-1})²) with t_j = j / 200 s and
  n = 200 Δt, i.e. the samples with t < Δt, per axis k of p_e in F (3.81a).
- **First reach (Table 4.2)**: the first tick at which p_e,k is zero or has changed sign from its
  value at t = 0 (0 if it starts at 0). Resolution 5 ms; the thesis rounds to 0.01 s.
- **Ratio**: ours / thesis's simulated value. "Large" means more than 10% either way.
"""


def section_min_d(runs):
    lines = ["## Minimum inter-agent distance (sections 4.2.2 and 4.3)", ""]
    rows = []
    for name, thesis in THESIS_MIN_D.items():
        run = runs[(name, "agent")]
        p = run.pairs[(1, 2)]
        k = p["k_min"]
        t = run.times[k]
        r = ratio(p["min"], thesis)
        d1 = run.drones[1]
        where = (f"at t = {t:.3f} s drone 1 is at x = {d1['x'][k]:.3f} m, y = {d1['y'][k]:.3f} m, "
                 f"altitude {-d1['z'][k]:.3f} m")
        if name == "virtual-k5-0":
            side = "closer" if p["min"] > thesis else "farther"
            why = (f"{verdict(r)} ({(p['min'] - thesis) * 100:+.1f} cm). With k5 = 0 drone 1 ignores "
                   f"the virtual drone, so this is how close the plain step trajectory passes the "
                   f"point [0 0 1 alt]; {where}. The thesis's drone passes "
                   f"{abs(p['min'] - thesis) * 100:.1f} cm {side}: "
                   f"its step response differs in shape (Tables 4.1, 4.2 rows); it publishes no "
                   f"trajectory, so which coordinate differs at that moment is unknown.")
        elif name == "virtual-k5-1":
            why = (f"{verdict(r)} ({(p['min'] - thesis) * 100:+.1f} cm). k5 = 1 on drone 1 only: the "
                   f"repulsion from the virtual drone sets this; {where}. Same plant and takeoff "
                   f"differences as above.")
        elif name == "crossing-k5-0":
            ep = p["episodes"]
            span = (f"d < 0.18 m from t = {ep[0][0]:.3f} s" if ep else "no collision in ours")
            why = (f"{verdict(r)} ({(p['min'] - thesis) * 1000:+.1f} mm). k5 = 0: no interaction; "
                   f"both runs are collisions ({span}, closest at t = {t:.3f} s).")
        else:
            d0 = p["d"][0]
            later = min(p["d"][1:])
            why = (f"{verdict(r)}. In both it is d_12(t_0) = 2 sqrt(0.1375² + 0.010²) = "
                   f"{d0:.4f} m (closest at t = {t:.3f} s; after t_0 ours never drops below "
                   f"{later:.4f} m): fixed by the start positions, so agreement here only shows "
                   f"that neither run brings the drones closer than they started.")
        rows.append((name, f4(p["min"]), f4(thesis), f4(r), why))
    lines += table(("scenario", "ours [m]", "thesis sim [m]", "ours/thesis", "why it differs"), rows)
    return lines


def section_t41(runs):
    run = runs[("step-single", "agent")]
    thesis, dt = THESIS_T41
    ours = run.rms(1, dt)
    reach = run.reach(1)
    ratios = {a: ratio(ours[a], thesis[a]) for a in AXES}
    lift = run.liftoff(1)
    why = {
        "x": (f"{verdict(ratios['x'])}. Same Δt and n; the thesis's Σ p_e,x² is "
              f"{1 / ratios['x'] ** 2:.2f}x ours, while its first reach x is only "
              f"{abs(THESIS_T42['step-single']['x'] - reach['x']):.3f} s later than ours (Table 4.2). "
              f"So its error is larger elsewhere along the response (overshoot, settling, or a slower "
              f"start and faster approach); the thesis publishes no trace to tell which. Different "
              f"plant (motor dynamics) and takeoff, see above."),
        "y": (f"{verdict(ratios['y'])}. Not independent: the 0.01 m start offset was inferred "
              f"from this table's y/x ratio, so ours/thesis for y ({ratios['y']:.3f}) follows x "
              f"({ratios['x']:.3f}) by construction."),
        "z": (f"{verdict(ratios['z'])}; the thesis's Σ p_e,z² is {1 / ratios['z'] ** 2:.2f}x ours. "
              f"Our drone leaves the ground at once (z < 0 from t = {f3(lift)} s: the thrust of the "
              f"law at rest exceeds m g and acts instantly) and first reaches 1.5 m at "
              f"{f3(reach['z'])} s, as the thesis's {THESIS_T42['step-single']['z']} s. A pure "
              f"takeoff delay in the thesis's model would have delayed that first reach too, so a "
              f"delay alone does not explain this; the shape of the climb and overshoot must differ."),
    }
    lines = ["## Table 4.1: single drone step, (4.15) with Δt = 27.995 s", ""]
    rows = [(f"p_1,e,{a}", f4(ours[a]), f4(thesis[a]), f4(ratios[a]), why[a]) for a in AXES]
    lines += table(("quantity", "ours", "thesis sim", "ours/thesis", "why it differs"), rows)
    spread = max(ratios.values()) - min(ratios.values())
    listed = ", ".join(f4(ratios[a]) for a in AXES)
    lines += [f"The three ratios lie within {spread:.3f} of each other ({listed}). "
              f"A common factor would also fit a different sample count than the stated n = 200 Δt "
              f"(a factor 1/{sum(ratios.values()) / 3:.3f} in (4.15) is a factor "
              f"{(3 / sum(ratios.values())) ** 2:.2f} in the number of samples); the thesis states "
              f"n = 200 Δt, so we do not assume otherwise, but we cannot exclude it either.", ""]
    return lines


def section_t42(runs):
    lines = ["## Table 4.2: time to first reach the reference [s], simulation rows", ""]
    rows = []
    step = runs[("step-single", "agent")].reach(1)
    for name, thesis in THESIS_T42.items():
        ours = runs[(name, "agent")].reach(1)
        for a in AXES:
            r = ratio(ours[a], thesis[a])
            dt_s = None if ours[a] is None else ours[a] - thesis[a]
            if dt_s is None:
                why = "never reached in ours"
            else:
                why = f"{verdict(r)} ({dt_s:+.3f} s; the thesis rounds to 0.01 s)."
            if name == "step-single" and a == "y":
                order = "before" if ours["y"] < ours["x"] else "after"
                why += (f" Ours reaches y {abs(ours['y'] - ours['x']):.3f} s {order} x; the thesis's "
                        f"y comes 0.01 s after x, which it attributes to J's (1,1) != (2,2) "
                        f"elements. We use the same J (4.1), so that order is not reproduced by J alone.")
            if name == "virtual-k5-0":
                same = ours[a] == step[a]
                why += (" Identical to the step run, as in the thesis: with k5 = 0 the virtual drone "
                        "has no effect on drone 1." if same else
                        f" Differs from the step run ({f3(step[a])} s) although k5 = 0: unexpected.")
            rows.append((name, a, f3(ours[a]), f"{thesis[a]:.2f}", f4(r), why))
    lines += table(("scenario", "axis", "ours", "thesis sim", "ours/thesis", "why it differs"), rows)
    return lines


def section_t43(runs):
    lines = ["## Table 4.3: single drone and virtual drone, (4.15)", ""]
    rows = []
    step_ratio = {a: ratio(runs[("step-single", "agent")].rms(1, THESIS_T41[1])[a], THESIS_T41[0][a])
                  for a in AXES}
    for name, (thesis, dt) in THESIS_T43.items():
        ours = runs[(name, "agent")].rms(1, dt)
        for a in AXES:
            r = ratio(ours[a], thesis[a])
            if name == "virtual-k5-0":
                why = (f"{verdict(r)}. The step trajectory seen through a shorter Δt (k5 = 0: the "
                       f"virtual drone has no effect), so it repeats Table 4.1's difference "
                       f"(there ours/thesis = {step_ratio[a]:.3f}); nothing new.")
            elif a == "y":
                why = (f"{verdict(r)}. y is driven only by the inferred 0.01 m offset (the virtual "
                       f"drone sits at y = 0), so it is no independent evidence.")
            else:
                why = (f"{verdict(r)}; the thesis's Σ p_e,{a}² is {1 / r ** 2:.2f}x ours. In the "
                       f"step without evasion ours/thesis is {step_ratio[a]:.3f} (Table 4.1), so the "
                       f"evasion adds {(step_ratio[a] - r) * 100:.0f} percentage points to the "
                       f"difference. The evasion from the virtual drone at 1 m altitude happens during "
                       f"the climb, i.e. in the takeoff that section 4.2.2 says the thesis's model "
                       f"does differently.")
            rows.append((name, f"p_1,e,{a}", f"{dt}", f4(ours[a]), f4(thesis[a]), f4(r), why))
    lines += table(("scenario", "quantity", "Δt [s]", "ours", "thesis sim", "ours/thesis",
                    "why it differs"), rows)
    return lines


def section_t44(runs):
    run = runs[("crossing-k5-0.5", "agent")]
    lines = ["## Table 4.4: two drones crossing with k5 = 0.5, (4.15)", "",
             "Drone 1 over its first 23.82 s with Δt = 23.82 s, drone 2 over 26.49 s with Δt = 26.49 s, "
             "as in the table (one run of 26.49 s; n = 200 Δt samples each).", ""]
    rows = []
    step_ratio = {a: ratio(runs[("step-single", "agent")].rms(1, THESIS_T41[1])[a], THESIS_T41[0][a])
                  for a in AXES}
    for drone_id, (thesis, dt) in THESIS_T44.items():
        ours = run.rms(drone_id, dt)
        for a in AXES:
            r = ratio(ours[a], thesis[a])
            why = f"{verdict(r)}; the thesis's Σ p_e,{a}² is {1 / r ** 2:.2f}x ours."
            if a == "y":
                why += (" y here is the evasion sideways (the start offset is ±0.010 m), so unlike "
                        "Tables 4.1 and 4.3 this y is independent evidence.")
            elif a == "z":
                why += (f" z is the climb from the ground to 1.5 m, like the step's z (ours/thesis "
                        f"{step_ratio['z']:.3f} there): the plant and takeoff difference again.")
            else:
                why += (" The evasion starts at t_0 on the ground, i.e. in the takeoff that section "
                        "4.2.2 says the thesis's model does differently.")
            rows.append((f"drone {drone_id}", f"p_{drone_id},e,{a}", f"{dt}", f4(ours[a]),
                         f4(thesis[a]), f4(r), why))
    lines += table(("drone", "quantity", "Δt [s]", "ours", "thesis sim", "ours/thesis",
                    "why it differs"), rows)
    return lines


def section_thesis_consistency(runs):
    """The thesis's own numbers against the 1/Dt scaling of (4.15)."""
    t41, dt41 = THESIS_T41
    t43, dt43 = THESIS_T43["virtual-k5-0"]
    (t44a, dta), (t44b, dtb) = THESIS_T44[1], THESIS_T44[2]
    run = runs[("crossing-k5-0.5", "agent")]
    ours_a, ours_b = run.rms(1, dta), run.rms(2, dtb)
    lines = ["## (4.15) in the thesis's own numbers", "",
             "(4.15) at a fixed trajectory whose error has died out scales as 1/Δt. The thesis's "
             "simulated values follow that to their printed precision, which confirms both the "
             "formula and the Δt of each row:", ""]
    rows = []
    for a in AXES:
        rows.append((f"Table 4.3 k5 = 0 / Table 4.1, {a}", f4(t43[a] / t41[a]), f"{dt41 / dt43:.4f}",
                     "the k5 = 0 virtual-drone run is the step run (k5 = 0)"))
    for a in AXES:
        rows.append((f"Table 4.4 drone 1 / drone 2, {a}", f4(t44a[a] / t44b[a]), f"{dtb / dta:.4f}",
                     f"the two mirror-image drones are one trajectory; ours: "
                     f"{ours_a[a] / ours_b[a]:.4f}"))
    lines += table(("ratio", "thesis", "Δt ratio", "meaning"), rows)
    return lines


def section_feedforward(runs):
    lines = ["## Feedforward: agent vs full information", "",
             "Every scenario run twice: `--feedforward agent` (derivatives for (3.119)/(3.125) "
             "from what an agent really has) and `--feedforward full` (oracle). (4.15) over each "
             "scenario's own duration; \"max |Δ (4.15)|\" is over all flying drones and axes.", ""]
    rows, thesis_d, thesis_rms = [], 0.0, 0.0
    for name in SCENARIOS:
        a, f = runs[(name, "agent")], runs[(name, "full")]
        if not name.startswith("swap8"):
            thesis_d = max([thesis_d] + [abs(f.pairs[p]["min"] - a.pairs[p]["min"]) for p in a.pairs])
            thesis_rms = max([thesis_rms] + [abs(f.rms(i)[ax] - a.rms(i)[ax])
                                             for i in a.flying for ax in AXES])
        if a.pairs:
            pa, pf = a.min_pair(), f.min_pair()
            ma, mf = a.pairs[pa]["min"], f.pairs[pf]["min"]
            md = (f"{f4(ma)} ({pa[0]}-{pa[1]})", f"{f4(mf)} ({pf[0]}-{pf[1]})", f"{mf - ma:+.2e}")
        else:
            md = ("single drone", "single drone", "")
        first = a.flying[0]
        ra, rf = a.rms(first), f.rms(first)
        worst = max(abs(f.rms(i)[ax] - a.rms(i)[ax]) for i in a.flying for ax in AXES)
        rows.append((name, *md,
                     " / ".join(f4(ra[ax]) for ax in AXES), " / ".join(f4(rf[ax]) for ax in AXES),
                     f"{worst:.2e}"))
    lines += table(("scenario", "min d agent [m]", "min d full [m]", "full - agent [m]",
                    "(4.15) x/y/z drone 1, agent", "(4.15) x/y/z drone 1, full", "max |Δ (4.15)|"),
                   rows)
    lines += [f"Over the thesis's scenarios the two modes differ by at most {thesis_d * 1000:.2f} mm "
              f"in a min d and {thesis_rms:.1e} in a (4.15) value: the feedforward choice, as "
              f"implemented, explains none of the differences to the thesis above.", ""]
    lines += ["Ablation: the same scenarios with `--feedforward none` (w_d = w_d' = 0 in (3.125)), "
              "which shows what the feedforward is worth at all:", ""]
    rows = []
    for name in SCENARIOS:
        if (name, ABLATION) not in runs or not runs[(name, "agent")].pairs:
            continue
        a, z = runs[(name, "agent")], runs[(name, ABLATION)]
        ma, mz = a.pairs[a.min_pair()]["min"], z.pairs[z.min_pair()]["min"]
        rows.append((name, f4(ma), f4(mz), f"{(mz - ma) / ma:+.1%}",
                     "yes" if any(v["episodes"] for v in z.pairs.values()) else "no"))
    lines += table(("scenario", "min d agent [m]", "min d none [m]", "none vs agent",
                    "collision with none"), rows)
    return lines


def section_swap8(runs):
    lines = ["## Eight drones swap across a circle (ours; no thesis value)", "",
             "Eight drones on a circle of radius 1 m fly to the antipodal point, all paths crossing "
             "near the centre (scenario files `swap8-k0`, `swap8-kavoid`). Collisions: pairs with "
             "d < 2 r = 0.18 m at some tick, and the number of separate episodes.", ""]
    rows = []
    for name in ("swap8-k0", "swap8-kavoid"):
        for mode in MODES:
            run = runs[(name, mode)]
            p = run.min_pair()
            colliding = [q for q, v in run.pairs.items() if v["episodes"]]
            episodes = sum(len(v["episodes"]) for v in run.pairs.values())
            final = max(math.sqrt(sum(run.drones[i][f"p_e_{a}"][-1] ** 2 for a in AXES))
                        for i in run.flying)
            gains = ", ".join(f"{k:g}" for k in run.k_avoid)
            rows.append((name, gains, mode, f4(run.pairs[p]["min"]), f"{p[0]}-{p[1]}",
                         f"{run.times[run.pairs[p]['k_min']]:.3f}",
                         f"{len(colliding)} of {len(run.pairs)}", episodes, f"{final:.1e}"))
    lines += table(("scenario", "k_avoid", "feedforward", "min d [m]", "pair", "at t [s]",
                    "colliding pairs",
                    "episodes", "max final |p_e| [m]"), rows)
    return lines


def run_stress(swarm, tmp):
    """The 4.3 crossing over the thesis-tcp link, STRESS_SEEDS seeds each, through `swarm sweep`."""
    out = {}
    for name, _, _ in STRESS:
        scenario = os.path.join(REPO, "scenarios", "stress", f"{name}.yaml")
        if not os.path.isfile(scenario):
            raise InputError(f"{scenario}: no such file")
        d = os.path.join(tmp, f"sweep-{name}")
        cmd = [swarm, "sweep", scenario, "--seeds", str(STRESS_SEEDS), "--out", d]
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise RuntimeError(f"`{' '.join(cmd)}` exited {proc.returncode}:\n{proc.stderr.strip()}")
        with open(os.path.join(d, "sweep.csv"), newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        out[name] = sorted(float(r["min_distance"]) for r in rows if r["status"] != "failed")
    return out


def section_stress(stress):
    lines = ["## Under the thesis's TCP link: our model beside the thesis's EXPERIMENTS", "",
             f"The 4.3 crossing with `links: {{default: thesis-tcp}}` (docs/NETEM.md: 0.25 s delay, "
             f"start-up instability read as zeros, occasional dropouts), seeds 1..{STRESS_SEEDS}, "
             f"run by `swarm sweep scenarios/stress/NAME.yaml --seeds {STRESS_SEEDS}`. The thesis's "
             f"values here are its experimental (estimated) min d_12, not simulations.", ""]
    rows = []
    for name, thesis, outcome in STRESS:
        v = stress[name]
        n_col = sum(1 for d in v if d < 0.18)
        rows.append((name, f4(v[0]), f4(v[len(v) // 2]), f4(v[-1]), f"{n_col} of {len(v)}",
                     f"{thesis:.3f} ({outcome})", f"{v[len(v) // 2] / thesis:.3f}"))
    lines += table(("scenario", "min d min [m]", "median", "max", "collided",
                    "thesis experiment [m]", "median / thesis"), rows)
    lines += ["With k5 = 0.5 our model collides where the real drones did not. Our drones react to "
              "the delayed, partly zeroed neighbour data at full strength from the first tick; the "
              "real ones took off with the firmware's own behaviour and had state-estimator errors, "
              "and the thesis reports one run per setting without saying how it was chosen. "
              "docs/STRESS.md has the margins "
              "(the smallest constant delay at which the crossing first collides) and the "
              "initial approach the thesis describes, with numbers.", ""]
    return lines


def section_cross_check(runs):
    bad = [(name, mode, *b) for (name, mode), run in sorted(runs.items()) for b in run.cross_check()]
    lines = ["## Cross-check against metrics.json", ""]
    if not bad:
        lines += [f"All min d per pair, collision episode counts, (4.15) over the run and first "
                  f"reach times computed here from trajectories.csv agree with each run's "
                  f"metrics.json (relative tolerance {CROSS_CHECK_TOL:g}).", ""]
    else:
        lines += ["**These values computed here from trajectories.csv disagree with metrics.json "
                  "(a bug on one side):**", ""]
        lines += table(("scenario", "feedforward", "what", "from csv", "metrics.json"),
                       [(n, m, w, o, j) for n, m, w, o, j in bad])
    return lines, bad


TESTS_PROSE = """\
## What the tests check

`ctest -L scripts` runs two tests on this report and on docs/STRESS.md:

- `scripts_validation` (tests/scripts/test_validation.py) regenerates this report into the build
  tree and fails, with a diff, when it differs from the committed docs/VALIDATION.md (rerun
  `scripts/validation.py --write` and commit the result). From the values behind the report
  (`--json`) it asserts, against a table transcribed from this page rather than from this
  script, each comparison's verdict: agrees (within 0.5%), within 10% or a large difference, and
  its sign; and the facts the explanations rest on: the k5 = 0 virtual-drone run is the step run,
  Table 4.1's y ratio follows x, our first reach in z is the thesis's 1.1 s to its rounding, our
  drone leaves the ground on the first tick, the evasion adds to the step's difference in
  Table 4.3, crossing-k5-0 collides and crossing-k5-0.5 is closest at t_0, the thesis's (4.15)
  ratios match the Δt ratios within their printed precision, every run starts on the ground,
  `--feedforward full` brings no differing value a tenth closer to the thesis, and every
  thesis-tcp k5 = 0.5 seed collides.
- `scripts_stress` (tests/scripts/test_stress.py) runs the `swarm sweep` commands of
  docs/STRESS.md section 3 and asserts its tables and conclusions from `sweep.csv`,
  `summary.csv` and trajectories.csv: the 20-seed figures, the per-seed table, the initial
  approach, the "what breaks it" grid and both delay margins (the margin brackets re-run as sweep
  points).
"""


def report(runs, stress):
    lines = ["<!-- GENERATED FILE: do not edit by hand. Regenerate with scripts/validation.py --write. -->",
             "# Validation against the thesis's simulations", "",
             "Generated by `scripts/validation.py` from the build's `swarm`.",
             "**Do not edit by hand**: change scripts/validation.py and rerun it with --write.", "",
             f"Runs: `swarm run scenarios/thesis/NAME.yaml --feedforward MODE` (inproc backend, "
             f"ideal links) for every scenario in {', '.join(f'`{s}`' for s in SCENARIOS)}. Thesis "
             f"values are its SIMULATED ones (de Jonge 2020, 4.2.2 and 4.3); tables compare the "
             f"`agent` feedforward runs (the scenarios' own setting).", ""]
    lines += DEFINITIONS_PROSE.splitlines() + [""]
    lines += MODEL_PROSE.splitlines() + [""]
    for section in (section_min_d, section_t41, section_t42, section_t43, section_t44,
                    section_thesis_consistency, section_feedforward, section_swap8):
        lines += section(runs)
    lines += section_stress(stress)
    check_lines, bad = section_cross_check(runs)
    lines += check_lines
    lines += TESTS_PROSE.splitlines()
    return "\n".join(lines).rstrip() + "\n", bad


# ---------------------------------------------------------------- the values behind the report

def measurements(runs, stress, bad):
    """The report's values as one JSON object (what --json writes):

    comparisons: one row per compared value, {table: "min d" | "4.1" | "4.2" | "4.3" | "4.4",
        scenario, quantity (e.g. "min d_12", "p_1,e,x", "first reach x"), dt (the (4.15) Δt [s],
        else null), ours (agent feedforward), full (the same with --feedforward full), thesis,
        ratio (ours / thesis)}; values null where never reached.
    min_d: {scenario: {t_min, tick_min, d_t0, min_after_t0, collision_episodes, first_collision}}
        of pair 1-2 of the agent runs [m, s].
    step_single: {liftoff (first tick with z < 0), first_tick (the tick after t = 0)} [s].
    virtual_k5_0_vs_step: the largest |difference| of drone 1's x, y, z, p_e_x, p_e_y, p_e_z
        between virtual-k5-0 and step-single over the ticks both have [m].
    start_max_abs_z: the largest |z(0)| of a flying drone over every run [m].
    stress: {scenario: {seeds, min_d (per seed, ascending) [m]}}.
    cross_check_disagreements: values of trajectories.csv that disagree with metrics.json.
    """
    rows = []

    def add(table_name, scenario, quantity, dt, ours, full, thesis):
        rows.append({"table": table_name, "scenario": scenario, "quantity": quantity, "dt": dt,
                     "ours": ours, "full": full, "thesis": thesis, "ratio": ratio(ours, thesis)})

    min_d = {}
    for name, thesis in THESIS_MIN_D.items():
        a, f = runs[(name, "agent")].pairs[(1, 2)], runs[(name, "full")].pairs[(1, 2)]
        add("min d", name, "min d_12", None, a["min"], f["min"], thesis)
        run = runs[(name, "agent")]
        min_d[name] = {"t_min": run.times[a["k_min"]], "tick_min": a["k_min"], "d_t0": a["d"][0],
                       "min_after_t0": min(a["d"][1:]), "collision_episodes": len(a["episodes"]),
                       "first_collision": a["episodes"][0][0] if a["episodes"] else None}
    thesis, dt = THESIS_T41
    for ax in AXES:
        add("4.1", "step-single", f"p_1,e,{ax}", dt, runs[("step-single", "agent")].rms(1, dt)[ax],
            runs[("step-single", "full")].rms(1, dt)[ax], thesis[ax])
    for name, thesis in THESIS_T42.items():
        ours, full = runs[(name, "agent")].reach(1), runs[(name, "full")].reach(1)
        for ax in AXES:
            add("4.2", name, f"first reach {ax}", None, ours[ax], full[ax], thesis[ax])
    for name, (thesis, dt) in THESIS_T43.items():
        ours, full = runs[(name, "agent")].rms(1, dt), runs[(name, "full")].rms(1, dt)
        for ax in AXES:
            add("4.3", name, f"p_1,e,{ax}", dt, ours[ax], full[ax], thesis[ax])
    for drone_id, (thesis, dt) in THESIS_T44.items():
        ours = runs[("crossing-k5-0.5", "agent")].rms(drone_id, dt)
        full = runs[("crossing-k5-0.5", "full")].rms(drone_id, dt)
        for ax in AXES:
            add("4.4", "crossing-k5-0.5", f"p_{drone_id},e,{ax}", dt, ours[ax], full[ax], thesis[ax])
    step, virtual = runs[("step-single", "agent")], runs[("virtual-k5-0", "agent")]
    n = min(len(step.times), len(virtual.times))
    same = max(abs(step.drones[1][c][k] - virtual.drones[1][c][k])
               for c in ("x", "y", "z", "p_e_x", "p_e_y", "p_e_z") for k in range(n))
    return {
        "comparisons": rows,
        "min_d": min_d,
        "step_single": {"liftoff": step.liftoff(1), "first_tick": step.times[1]},
        "virtual_k5_0_vs_step": same,
        "start_max_abs_z": max(abs(run.drones[i]["z"][0]) for run in runs.values()
                               for i in run.flying),
        "stress": {name: {"seeds": STRESS_SEEDS, "min_d": v} for name, v in stress.items()},
        "cross_check_disagreements": len(bad),
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--swarm", default=os.path.join(REPO, "build", "orchestrator", "swarm"),
                        help="the swarm executable (default: build/orchestrator/swarm)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--write", action="store_true",
                       help="write the report to docs/VALIDATION.md (default: print it on stdout)")
    where.add_argument("--out", metavar="FILE", help="write the report to FILE (default: print it on stdout)")
    parser.add_argument("--json", metavar="FILE",
                        help="also write the values behind the report as JSON (measurements())")
    args = parser.parse_args(argv)
    swarm = os.path.abspath(args.swarm)
    if not (os.path.isfile(swarm) and os.access(swarm, os.X_OK)):
        print(f"validation.py: {args.swarm}: no such executable (build the `swarm` target or pass "
              f"--swarm PATH)", file=sys.stderr)
        return 2
    runs = {}
    with tempfile.TemporaryDirectory(prefix="swarmsim-validation-") as tmp:
        try:
            for name in SCENARIOS:
                for mode in MODES:
                    runs[(name, mode)] = run_swarm(swarm, name, mode, tmp)
                if not name.startswith("swap8"):
                    runs[(name, ABLATION)] = run_swarm(swarm, name, ABLATION, tmp)
            stress = run_stress(swarm, tmp)
        except InputError as e:
            print(f"validation.py: {e}", file=sys.stderr)
            return 2
        except RuntimeError as e:
            print(f"validation.py: {e}", file=sys.stderr)
            return 1
    text, bad = report(runs, stress)
    out = os.path.join(REPO, "docs", "VALIDATION.md") if args.write else args.out
    if out is None:
        sys.stdout.write(text)
    outputs = [(out, text)] if out is not None else []
    if args.json:
        outputs.append((args.json, json.dumps(measurements(runs, stress, bad), indent=1) + "\n"))
    for path, content in outputs:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(content)
        print(f"validation.py: wrote {path}")
    if bad:
        print(f"validation.py: {len(bad)} values disagree with metrics.json (see the report)",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
