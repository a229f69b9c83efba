#!/usr/bin/python3
"""CTest driver: the Python consumers of the run verdict on the three broken runs of checks.py
(non-finite, flipped, agent lost; tests/support/broken_runs.hpp).

    test_verdict.py --swarm PATH --scripts DIR

swarmsim_results.verdict() of a directory, a metrics.json path and a metrics dict agree, is_safe() is
false for each, and a metrics.json without a verdict (or with a key missing) is an InputError naming
the file and key; plot.py's title is the verdict's status and first reason. Exits 77 (CTest
SKIP_RETURN_CODE) when this interpreter has no numpy (the loader needs it); the title without
matplotlib.
"""

import argparse
import importlib.util
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks, broken_runs  # noqa: E402

SKIP = 77
EXPECTED = {"non-finite": ("unphysical", "non_finite_state 2"), "flipped": ("unphysical", "flip"),
            "agent-lost": ("incomplete", "agent 2 lost at t = ")}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--scripts", required=True)
    args = parser.parse_args()
    if importlib.util.find_spec("numpy") is None:
        print(f"SKIPPED: {sys.executable} has no numpy (install python3-numpy)")
        return SKIP
    sys.path.insert(0, args.scripts)
    import swarmsim_results as sr
    import plot

    check = Checks()
    with tempfile.TemporaryDirectory(prefix="swarmsim-verdict-test-") as tmp:
        runs = broken_runs(args.swarm, tmp)
        for name, (status, reason) in EXPECTED.items():
            d = runs[name]
            path = os.path.join(d, "metrics.json")
            with open(path, encoding="utf-8") as f:
                metrics = json.load(f)
            v = sr.verdict(d)
            check(v == sr.verdict(path) == sr.verdict(metrics), f"{name}: verdict() of dir, path and dict agree")
            check(v["status"] == status, f"{name}: status {v['status']}, want {status}")
            check(not sr.is_safe(v), f"{name}: not safe")
            check(any(reason in r for r in v["reasons"]), f"{name}: a reason says '{reason}': {v['reasons']}")
            run = sr.load(d)
            check(run.verdict == v, f"{name}: Run.verdict is the verdict")
            t = plot.title(sr, run).splitlines()
            check(t[0].endswith(f": {status}, NOT safe") and reason in t[1], f"{name}: plot title {t}")
        lost = sr.verdict(runs["agent-lost"])
        check(lost["lost"][0]["who"] == "agent" and lost["lost"][0]["id"] == 2 and not lost["whole"],
              f"agent-lost: agent 2 lost, not whole: {lost['lost']}")

        # is_safe on its own terms: beyond actuator limits and under-resolved do not make a run unsafe.
        ok = dict(sr.verdict(runs["flipped"]), whole=True, collisions=0, left_physics=0, beyond_actuator_limits=3,
                  under_resolved=True)
        check(sr.is_safe(ok), "whole, no collision, nothing left physics: safe despite actuator limits")
        check(not sr.is_safe(dict(ok, whole=False)), "not whole: not safe")

        old = os.path.join(tmp, "old.json")
        with open(old, "w", encoding="utf-8") as f:
            json.dump({"scenario": "x", "run_status": "complete"}, f)
        try:
            sr.verdict(old)
            check(False, "a metrics.json without a verdict is refused")
        except sr.InputError as e:
            check(old in str(e) and "verdict" in str(e), f"the error names the file: {e}")
        broken = dict(sr.verdict(runs["flipped"]))
        del broken["left_physics"]
        try:
            sr.verdict({"verdict": broken})
            check(False, "a verdict without left_physics is refused")
        except sr.InputError as e:
            check("verdict.left_physics" in str(e), f"the error names the key: {e}")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
