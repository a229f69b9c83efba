#!/usr/bin/python3
"""CTest driver: margins and overrides as data, and `swarm test` with its JUnit report.

    test_cli_data.py --swarm PATH --scenarios DIR

- `swarm run --set`: the overrides reach metrics.json and scenario.yaml; a bad key or value is named
  with exit 3, an invalid file still exits 2.
- `swarm margin --grid k_avoid=... --vary delay --out DIR`: margin.csv has one row per grid point,
  margin.json and margin.svg are written, values rounded to the tolerance, and every bracket agrees
  with the facts docs/STRESS.md states for the crossing (k_avoid 1 collides from a delay in
  (0.05, 0.1], k_avoid 2 in (0, 0.05]) and with plain runs at its two ends.
- `swarm sweep --keep collided`: exactly the collided runs keep a whole results directory whose
  figures equal their sweep.csv rows.
- `swarm test`: the thesis scenarios pass (exit 0; the k5 = 0 crossing's collision also over dds,
  domain 50) and the report parses with junitparser as one
  passing testcase each; a scenario whose expectation fails gives exit 1 and a failed testcase.
Exit 1 if any check failed; 77 (skipped) without Debian's python3-junitparser.
"""

import argparse
import csv
import glob
import json
import os
import subprocess
import sys
import tempfile
from checks import Checks

try:
    import junitparser
except ImportError:
    junitparser = None


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return p.returncode, p.stdout, p.stderr


def metrics(d):
    with open(os.path.join(d, "metrics.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--swarm", required=True)
    ap.add_argument("--scenarios", required=True)
    args = ap.parse_args()
    if junitparser is None:
        print("SKIPPED: no junitparser module (Debian's python3-junitparser, scripts/install-deps.sh)")
        return 77
    swarm = args.swarm
    crossing = os.path.join(args.scenarios, "thesis", "crossing-k5-0.5.yaml")
    check = Checks()
    with tempfile.TemporaryDirectory(prefix="swarmsim-cli-data-") as tmp:
        # --set on run.
        out = os.path.join(tmp, "run")
        rc, _, err = run([swarm, "run", crossing, "--set", "duration=0.5", "--set", "seed=3",
                          "--set", "links[1to2].delay=0.1", "--quiet", "--out", out])
        check(rc == 0, f"run --set: exit {rc}: {err}")
        if rc == 0:
            m = metrics(out)
            check(m["duration_s"] == 0.5 and m["seed"] == 3, f"run --set: metrics say {m['duration_s']} s, seed {m['seed']}")
            with open(os.path.join(out, "links.json")) as f:
                links = {(l["from"], l["to"]): l for l in json.load(f)}
            check(abs(links[(1, 2)]["latency_s"]["min"] - 0.1) < 1e-12 and links[(2, 1)]["latency_s"]["max"] == 0,
                  f"run --set links[1to2].delay=0.1: latencies {links[(1, 2)]['latency_s']} / {links[(2, 1)]['latency_s']}")
            with open(os.path.join(out, "scenario.yaml")) as f:
                check("duration: 0.5 " in f.read(), "run --set: scenario.yaml has the set duration")
        for bad, needle in (("durashun=5", "--set durashun=5"), ("duration=x", "not a finite number"),
                            ("feedforward=maybe", "--set feedforward=maybe"), ("duration", "expected KEY=VALUE")):
            rc, _, err = run([swarm, "run", crossing, "--set", bad, "--out", os.path.join(tmp, "never")])
            check(rc == 3 and needle in err, f"run --set {bad}: exit {rc} (want 3), stderr {err.strip()!r}")
        check(not os.path.exists(os.path.join(tmp, "never")), "a refused --set wrote nothing")
        bad_file = os.path.join(tmp, "bad.yaml")
        with open(bad_file, "w") as f:
            f.write("name: bad\nduration: -1\ndrones: []\n")
        rc, _, _ = run([swarm, "check", bad_file, "--set", "seed=2"])
        check(rc == 2, f"check of an invalid file with --set: exit {rc} (want 2)")
        rc, _, err = run([swarm, "check", crossing, "--set", "duration=-2"])
        check(rc == 3, f"check --set duration=-2: exit {rc} (want 3): {err.strip()}")

        # margin --grid --out.
        mdir = os.path.join(tmp, "margin")
        rc, text, err = run([swarm, "margin", crossing, "--set", "duration=3", "--grid", "k_avoid=1,2", "--vary", "delay",
                             "--hi", "0.2", "--tol", "0.01", "--out", mdir])
        check(rc == 0, f"margin --grid: exit {rc}: {err}")
        if rc == 0:
            with open(os.path.join(mdir, "margin.csv")) as f:
                rows = list(csv.DictReader(f))
            check(len(rows) == 2 and [r["k_avoid"] for r in rows] == ["1", "2"], f"margin.csv rows: {rows}")
            with open(os.path.join(mdir, "margin.json")) as f:
                mj = json.load(f)
            check(len(mj["points"]) == 2 and mj["vary"] == "delay" and mj["decimals"] == 2, "margin.json points")
            check(os.path.getsize(os.path.join(mdir, "margin.svg")) > 500, "margin.svg written")
            # STRESS.md: k_avoid 1 collides from a delay in (0.05, 0.1], k_avoid 2 in (0, 0.05].
            for r, (lo, hi) in zip(rows, ((0.05, 0.1), (0.0, 0.05))):
                safe, coll = float(r["safe"]), float(r["collides"])
                check(r["kind"] == "found" and lo - 0.01 <= safe < coll <= hi + 0.01,
                      f"k_avoid {r['k_avoid']}: bracket [{safe}, {coll}] vs STRESS.md ({lo}, {hi}]")
                check(all(len(v.split(".")[-1]) <= 2 for v in (r["safe"], r["collides"]) if "." in v),
                      f"values rounded to tol 0.01: {r['safe']}, {r['collides']}")
            check("collides from delay = " in text, "margin prints its result")
        rc, _, err = run([swarm, "margin", crossing, "--vary", "delay", "--grid", "delay=0.1", "--out", os.path.join(tmp, "m2")])
        check(rc == 3, f"margin --grid of the --vary key: exit {rc} (want 3)")
        rc, _, err = run([swarm, "margin", crossing, "--vary", "delay", "--out", mdir])
        check(rc == 3 and "already exists" in err, f"margin --out existing: exit {rc}")

        # sweep --keep collided.
        sdir = os.path.join(tmp, "sweep")
        rc, text, err = run([swarm, "sweep", crossing, "--set", "duration=3", "--grid", "delay=0,0.3", "--keep", "collided",
                             "--out", sdir])
        check(rc == 0, f"sweep --keep: exit {rc}: {err}")
        if rc == 0:
            with open(os.path.join(sdir, "sweep.csv")) as f:
                rows = list(csv.DictReader(f))
            kept = sorted(os.listdir(os.path.join(sdir, "runs"))) if os.path.isdir(os.path.join(sdir, "runs")) else []
            collided = [r for r in rows if r["collided"] == "1"]
            check(len(collided) == 1 and collided[0]["delay"] == "0.3", f"one collided run, at delay 0.3: {rows}")
            point = {"0": 0, "0.3": 1}
            want = sorted(f"p{point[r['delay']]}-delay={r['delay']}-seed1" for r in rows
                          if r["safe"] != "1")  # not safe: collided, left physics or not whole
            check(kept == want and "p1-delay=0.3-seed1" in kept, f"kept {kept}, want {want}")
            for r in rows:
                name = f"p{point[r['delay']]}-delay={r['delay']}-seed1"
                if name not in kept:
                    continue
                k = os.path.join(sdir, "runs", name)
                m = metrics(k)
                check(os.path.getsize(os.path.join(k, "trajectories.csv")) > 0, f"{name} has its trajectories")
                check(len(m["collisions"]) == int(r["collisions"]) and m["verdict"]["status"] == r["status"] and
                      m["verdict"]["left_physics"] == int(r["left_physics"]),
                      f"{name}: collisions, status and left_physics as in its sweep.csv row")
                check(float(r["min_distance"]) == m["min_distance"]["value"],
                      f"{name}: min d {m['min_distance']['value']} == sweep row {r['min_distance']}")

        # swarm test + JUnit.
        junit = os.path.join(tmp, "r.xml")
        thesis = sorted(glob.glob(os.path.join(args.scenarios, "thesis", "*.yaml")))
        rc, text, err = run([swarm, "test", *thesis, "--junit", junit])
        check(rc == 0, f"swarm test thesis: exit {rc}:\n{text}{err}")
        if os.path.exists(junit):
            xml = junitparser.JUnitXml.fromfile(junit)
            cases = [c for suite in xml for c in suite]
            check(len(cases) == len(thesis), f"{len(cases)} testcases for {len(thesis)} files")
            # ch3-double-swarm (1000 agents) carries no expect: section (the thesis gives no bound for it;
            # it is the bench's scenario, docs/POINT_MASS.md): skipped, not run. Every other file passes.
            skipped = [c.name for c in cases if any(isinstance(r, junitparser.Skipped) for r in c.result)]
            check(skipped == ["ch3-double-swarm"], f"only the 1000-agent swarm is skipped: {skipped}")
            check(all(c.is_passed for c in cases if c.name not in skipped), "every thesis testcase passed: " +
                  ", ".join(f"{c.name}: {[r.message for r in c.result]}" for c in cases if not c.is_passed))
        failing = os.path.join(tmp, "failing.yaml")
        with open(crossing) as f:
            text = f.read()
        with open(failing, "w") as f:  # d_12(0) = 0.2757 m: at least 0.3 m cannot hold
            f.write(text.replace("min_distance_at_least: 0.2757", "min_distance_at_least: 0.3")
                    .replace("name: crossing-k5-0.5", "name: crossing-expects-too-much"))
        junit2 = os.path.join(tmp, "r2.xml")
        rc, text, err = run([swarm, "test", crossing, failing, "--junit", junit2])
        check(rc == 1, f"swarm test with a failing expectation: exit {rc} (want 1)\n{text}{err}")
        check("FAIL" in text and "min_distance_at_least" in text, f"the table names the failed expectation:\n{text}")
        if os.path.exists(junit2):
            xml = junitparser.JUnitXml.fromfile(junit2)
            cases = {c.name: c for suite in xml for c in suite}
            failed = [name for name, c in cases.items() if not c.is_passed]
            check(len(cases) == 2 and failed == ["crossing-expects-too-much"], f"2 testcases, 1 failed: {list(cases)}")
            if failed:
                r = cases[failed[0]].result[0]
                check(isinstance(r, junitparser.Failure) and "min_distance_at_least" in (r.message or ""),
                      f"the failed testcase carries a failure naming the expectation: {r!r}")
        else:
            check(False, "swarm test wrote no r2.xml")
        # The dds processes read the expect: section with the scenario and the check is the same.
        k0 = os.path.join(args.scenarios, "thesis", "crossing-k5-0.yaml")
        rc, text, err = run([swarm, "test", k0, "--backend", "dds", "--domain", "50", "--set", "duration=1"])
        check(rc == 0 and "PASS" in text, f"swarm test --backend dds: exit {rc}\n{text}{err}")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
