#!/usr/bin/python3
"""CTest driver: scripts/validation.py, and the claims docs/VALIDATION.md makes.

    test_validation.py --swarm PATH --script PATH --doc PATH --out DIR

Runs validation.py --out DIR/VALIDATION.md --json DIR/validation.json and checks:
  1. the script exits 0 (every run succeeded, trajectories.csv agrees with metrics.json);
  2. every comparison with a thesis value has the verdict the committed page states, by the
     page's own bands (agrees: within 0.5%; within 10%; large: beyond 10%) and sign; VERDICTS
     below is transcribed from the page, not from the script's verdict(), so a changed result
     fails here even after the page is regenerated;
  3. the facts the page's explanations rest on (FACTS below);
  4. the regenerated page equals the committed one (a diff otherwise).
Every failed check is printed with what differed; exit 1 if any failed.
"""

import argparse
import difflib
import json
import math
import os
import subprocess
import sys
from checks import Checks

COLLISION_M = 0.18  # 2 r, the Mambo's 0.18 x 0.18 m body (docs/VALIDATION.md, "How each ...")
AGREE = 0.005       # "agrees (within 0.5%)"
LARGE = 0.10        # "Large means more than 10% either way"
THESIS_HALF_UNIT = 0.5e-4  # the thesis prints its (4.15) values and min d to 4 decimals
THESIS_REACH_HALF_UNIT = 0.005  # Table 4.2 is rounded to 0.01 s

# The verdict column of docs/VALIDATION.md, row by row: "agrees", "+within 10%", "-within 10%",
# "+large", "-large" (ours above / below the thesis's simulated value).
VERDICTS = {
    # Minimum inter-agent distance (sections 4.2.2 and 4.3)
    ("min d", "virtual-k5-0", "min d_12"): "+within 10%",   # +9.9%, 3.3 cm
    ("min d", "virtual-k5-1", "min d_12"): "+within 10%",   # +2.9%
    ("min d", "crossing-k5-0", "min d_12"): "+within 10%",  # +1.3%
    ("min d", "crossing-k5-0.5", "min d_12"): "agrees",     # both are d_12(t_0)
    # Table 4.1: the step, a large difference explained by plant and takeoff
    ("4.1", "step-single", "p_1,e,x"): "-large",
    ("4.1", "step-single", "p_1,e,y"): "-large",
    ("4.1", "step-single", "p_1,e,z"): "-large",
    # Table 4.2: first reach
    ("4.2", "step-single", "first reach x"): "-within 10%",
    ("4.2", "step-single", "first reach y"): "-within 10%",
    ("4.2", "step-single", "first reach z"): "agrees",
    ("4.2", "virtual-k5-0", "first reach x"): "-within 10%",
    ("4.2", "virtual-k5-0", "first reach y"): "-within 10%",
    ("4.2", "virtual-k5-0", "first reach z"): "agrees",
    ("4.2", "virtual-k5-1", "first reach x"): "agrees",
    ("4.2", "virtual-k5-1", "first reach y"): "-within 10%",
    ("4.2", "virtual-k5-1", "first reach z"): "-within 10%",
    # Table 4.3: large, the step's difference (k5 = 0) and more with the evasion (k5 = 1)
    ("4.3", "virtual-k5-0", "p_1,e,x"): "-large",
    ("4.3", "virtual-k5-0", "p_1,e,y"): "-large",
    ("4.3", "virtual-k5-0", "p_1,e,z"): "-large",
    ("4.3", "virtual-k5-1", "p_1,e,x"): "-large",
    ("4.3", "virtual-k5-1", "p_1,e,y"): "-large",
    ("4.3", "virtual-k5-1", "p_1,e,z"): "-large",
    # Table 4.4: the evasion within 10% (y within 1%), the climb z large
    ("4.4", "crossing-k5-0.5", "p_1,e,x"): "-within 10%",
    ("4.4", "crossing-k5-0.5", "p_1,e,y"): "-within 10%",
    ("4.4", "crossing-k5-0.5", "p_1,e,z"): "-large",
    ("4.4", "crossing-k5-0.5", "p_2,e,x"): "-within 10%",
    ("4.4", "crossing-k5-0.5", "p_2,e,y"): "-within 10%",
    ("4.4", "crossing-k5-0.5", "p_2,e,z"): "-large",
}


def verdict_class(r):
    """The page's bands applied to ours / thesis (independent of validation.py's verdict())."""
    p = r - 1.0
    if abs(p) < AGREE:
        return "agrees"
    sign = "+" if p > 0 else "-"
    return f"{sign}within 10%" if abs(p) <= LARGE else f"{sign}large"


def check_verdicts(check, rows):
    have = {(r["table"], r["scenario"], r["quantity"]): r for r in rows}
    for key in sorted(set(VERDICTS) - set(have)):
        check(False, f"docs/VALIDATION.md claims a verdict for {key}, the script compares no such "
                     f"value")
    for key in sorted(set(have) - set(VERDICTS)):
        check(False, f"the script compares {key} (ratio {have[key]['ratio']}), "
                     f"test_validation.py VERDICTS has no claim for it")
    for key in sorted(set(VERDICTS) & set(have)):
        r = have[key]
        if not check(r["ratio"] is not None, f"{key}: no ours/thesis ratio (ours = {r['ours']})"):
            continue
        got = verdict_class(r["ratio"])
        check(got == VERDICTS[key],
              f"{key}: docs/VALIDATION.md says '{VERDICTS[key]}', measured ours/thesis = "
              f"{r['ratio']:.4f} ({(r['ratio'] - 1) * 100:+.2f}%: '{got}'); ours {r['ours']}, "
              f"thesis {r['thesis']}")


def within_printed(num, den, value, half):
    """value lies in the interval of num/den given num and den rounded to +-half."""
    return (num - half) / (den + half) <= value <= (num + half) / (den - half)


def check_facts(check, m):
    rows = {(r["table"], r["scenario"], r["quantity"]): r for r in m["comparisons"]}

    def row(*key):
        return rows[key]

    # Minimum distance: crossing-k5-0 "both runs are collisions".
    d, ours = m["min_d"]["crossing-k5-0"], row("min d", "crossing-k5-0", "min d_12")["ours"]
    check(d["collision_episodes"] >= 1 and ours < COLLISION_M,
          f"crossing-k5-0: the page says ours collides; {d['collision_episodes']} collision episodes, "
          f"min d_12 {ours:.4f} m (2 r = {COLLISION_M} m)")
    # crossing-k5-0.5: "In both it is d_12(t_0) = 2 sqrt(0.1375^2 + 0.010^2) ... closest at t_0".
    d = m["min_d"]["crossing-k5-0.5"]
    d0 = 2 * math.hypot(0.1375, 0.010)
    check(abs(d["d_t0"] - d0) < 1e-12,
          f"crossing-k5-0.5: d_12(t_0) = {d['d_t0']!r}, the page says 2 sqrt(0.1375² + 0.010²) = "
          f"{d0!r}")
    check(d["tick_min"] == 0 and d["min_after_t0"] >= d["d_t0"],
          f"crossing-k5-0.5: the page says ours is closest at t_0 and never closer later; closest "
          f"at t = {d['t_min']} s, after t_0 down to {d['min_after_t0']!r} m vs d_12(t_0) = "
          f"{d['d_t0']!r} m")
    thesis = row("min d", "crossing-k5-0.5", "min d_12")["thesis"]
    check(abs(thesis - d0) <= THESIS_HALF_UNIT,
          f"crossing-k5-0.5: the thesis's {thesis} m is not d_12(t_0) = {d0:.5f} m to its 4 decimals")

    # Table 4.1 y "follows x by construction" (the start offset was inferred from y/x).
    rx, ry = (row("4.1", "step-single", f"p_1,e,{ax}")["ratio"] for ax in ("x", "y"))
    check(abs(ry / rx - 1) < AGREE,
          f"Table 4.1: the page says y's ratio follows x's; y {ry:.4f}, x {rx:.4f} differ by "
          f"{(ry / rx - 1) * 100:+.2f}% (more than 0.5%)")
    # Table 4.1 z: "leaves the ground at once", "first reaches 1.5 m at 1.100 s, as the thesis's 1.1 s".
    s = m["step_single"]
    check(s["liftoff"] == s["first_tick"],
          f"step-single: the page says the drone leaves the ground at once (z < 0 on the first tick, "
          f"t = {s['first_tick']} s); it does at t = {s['liftoff']} s")
    z = row("4.2", "step-single", "first reach z")
    check(z["ours"] is not None and abs(z["ours"] - z["thesis"]) <= THESIS_REACH_HALF_UNIT,
          f"step-single: the page says ours first reaches z as the thesis's {z['thesis']} s (rounded "
          f"to 0.01 s); ours {z['ours']} s")
    # Table 4.2: the thesis's y comes after x; "that order is not reproduced".
    x, y = (row("4.2", "step-single", f"first reach {ax}")["ours"] for ax in ("x", "y"))
    check(x is not None and y is not None and y <= x,
          f"step-single: the page says ours does not reproduce the thesis's y-after-x order; ours "
          f"reaches x at {x} s, y at {y} s")
    # Tables 4.2 and 4.3: "Identical to the step run ... with k5 = 0 the virtual drone has no effect".
    check(m["virtual_k5_0_vs_step"] == 0.0,
          f"virtual-k5-0: the page says drone 1 flies the step run (k5 = 0); its trajectory differs "
          f"by up to {m['virtual_k5_0_vs_step']!r} m from step-single's")
    # Table 4.3 k5 = 1: "the evasion adds N percentage points to the difference" (x and z).
    for ax in ("x", "z"):
        r1 = row("4.3", "virtual-k5-1", f"p_1,e,{ax}")["ratio"]
        r0 = row("4.1", "step-single", f"p_1,e,{ax}")["ratio"]
        check(r1 < r0, f"Table 4.3 virtual-k5-1 {ax}: the page says the evasion adds to the step's "
                       f"difference; ours/thesis {r1:.4f} is not below the step's {r0:.4f}")

    # "(4.15) in the thesis's own numbers": the thesis's ratios equal the Δt ratios to their
    # printed precision, and ours for the mirror-image drones of Table 4.4 equals it too.
    for ax in ("x", "y", "z"):
        a, b = row("4.3", "virtual-k5-0", f"p_1,e,{ax}"), row("4.1", "step-single", f"p_1,e,{ax}")
        dt_ratio = b["dt"] / a["dt"]
        check(within_printed(a["thesis"], b["thesis"], dt_ratio, THESIS_HALF_UNIT),
              f"thesis Table 4.3 k5 = 0 / Table 4.1, {ax}: {a['thesis']} / {b['thesis']} = "
              f"{a['thesis'] / b['thesis']:.4f} is not Δt ratio {dt_ratio:.4f} to its printed "
              f"precision")
        a, b = (row("4.4", "crossing-k5-0.5", f"p_{i},e,{ax}") for i in (1, 2))
        dt_ratio = b["dt"] / a["dt"]
        check(within_printed(a["thesis"], b["thesis"], dt_ratio, THESIS_HALF_UNIT),
              f"thesis Table 4.4 drone 1 / drone 2, {ax}: {a['thesis']} / {b['thesis']} = "
              f"{a['thesis'] / b['thesis']:.4f} is not Δt ratio {dt_ratio:.4f} to its printed "
              f"precision")
        ours = a["ours"] / b["ours"]
        check(abs(ours / dt_ratio - 1) < 1e-4,
              f"Table 4.4 drone 1 / drone 2, {ax}: the page says the mirror-image drones are one "
              f"trajectory; ours {ours:.5f}, Δt ratio {dt_ratio:.5f}")

    # "Every run here starts on the ground".
    check(m["start_max_abs_z"] == 0.0,
          f"the page says every run starts on the ground; a flying drone starts at |z| = "
          f"{m['start_max_abs_z']} m")
    # Feedforward: "explains none of the differences to the thesis above": no compared value that
    # differs from the thesis comes a tenth closer to it with --feedforward full.
    for key, r in sorted(rows.items()):
        if r["ratio"] is None or abs(r["ratio"] - 1) < AGREE:
            continue
        gap, gap_full = abs(r["ours"] - r["thesis"]), abs(r["full"] - r["thesis"])
        check(gap_full >= 0.9 * gap,
              f"{key}: the page says the feedforward choice explains none of the differences; "
              f"--feedforward full closes {(1 - gap_full / gap) * 100:.0f}% of it (agent {r['ours']}, "
              f"full {r['full']}, thesis {r['thesis']})")
    # Under thesis-tcp: "With k5 = 0.5 our model collides where the real drones did not".
    v = m["stress"]["crossing-tcp-k5-0.5"]["min_d"]
    n = sum(1 for d in v if d < COLLISION_M)
    check(n == len(v), f"crossing-tcp-k5-0.5: the page says our model collides; {n} of {len(v)} seeds "
                       f"do (min d_12 {', '.join(f'{d:.4f}' for d in v)} m)")


def check_fresh(check, committed_path, fresh_path):
    with open(committed_path, encoding="utf-8") as f:
        committed = f.read().splitlines(keepends=True)
    with open(fresh_path, encoding="utf-8") as f:
        fresh = f.read().splitlines(keepends=True)
    diff = list(difflib.unified_diff(committed, fresh, "docs/VALIDATION.md (committed)",
                                     f"{fresh_path} (this build)"))
    shown = "".join(diff[:80]) + (f"... ({len(diff) - 80} more diff lines)\n" if len(diff) > 80 else "")
    check(not diff, f"docs/VALIDATION.md is stale: it differs from the report this build's swarm "
                    f"gives; rerun scripts/validation.py --write and commit docs/VALIDATION.md:\n{shown}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--script", required=True, help="scripts/validation.py")
    parser.add_argument("--doc", required=True, help="the committed docs/VALIDATION.md")
    parser.add_argument("--out", required=True, help="a directory for the regenerated report")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    report, values = os.path.join(args.out, "VALIDATION.md"), os.path.join(args.out, "validation.json")
    for path in (report, values):
        if os.path.exists(path):
            os.remove(path)
    proc = subprocess.run([sys.executable, args.script, "--swarm", args.swarm, "--out", report,
                           "--json", values], capture_output=True, text=True, check=False)
    check = Checks()
    check(proc.returncode == 0, f"validation.py exited {proc.returncode}: {proc.stderr.strip()}")
    if not os.path.isfile(values) or not os.path.isfile(report):
        check(False, f"validation.py wrote no {values} / {report}: {proc.stderr.strip()}")
        return check.report()
    with open(values, encoding="utf-8") as f:
        m = json.load(f)
    check(m["cross_check_disagreements"] == 0,
          f"{m['cross_check_disagreements']} values of trajectories.csv disagree with metrics.json "
          f"(table in {report})")
    check_verdicts(check, m["comparisons"])
    check_facts(check, m)
    check_fresh(check, args.doc, report)
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
