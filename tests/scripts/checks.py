"""A list of named checks for the script tests: each records whether it held; report() prints the
ones that failed and returns the exit status. broken_runs(): the three broken runs every consumer's
test feeds on."""

import os
import shutil
import subprocess


class Checks:
    def __init__(self, prefix=""):
        self.prefix = prefix  # what a failed message is about, e.g. "docs/STRESS.md: "
        self.results = []

    def __call__(self, condition, message):
        self.results.append((bool(condition), message))
        return bool(condition)

    def report(self):
        failed = [m for ok, m in self.results if not ok]
        for message in failed:
            print(f"FAILED: {self.prefix}{message}")
        print(f"{len(self.results) - len(failed)} checks passed, {len(failed)} failed")
        return 1 if failed else 0


# The three broken runs of tests/support/broken_runs.hpp, for the tests of every consumer of the verdict.
SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NON_FINITE_SCENARIO = """\
# Two quadcopters of mass 1e-9 kg in gusts of sigma 1e300 N: the acceleration overflows in the first
# tick, every state is NaN from then on (tests/support/broken_runs.hpp).
name: broken-non-finite
duration: 2
defaults:
  body: {mass: 1e-9}
drones:
  - {id: 1, reference: [0, 0, -1], start: {position: [0, 0, 0]}}
  - {id: 2, reference: [1, 0, -1], start: {position: [1, 0, 0]}}
gusts: {force_sigma: 1e300, correlation_time: 0.1}
"""


def broken_runs(swarm, tmp):
    """{"non-finite": dir, "flipped": dir, "agent-lost": dir}: results directories under tmp. non-finite and
    flipped (scenarios/stress/hexagon-swap-stale-zero.yaml for 2 s) are run now with `swarm run` (inproc);
    agent-lost is a copy of tests/data/broken_runs/agent-lost (a dds lockstep run whose agent 2 was killed)."""
    out = {}
    scenario = os.path.join(tmp, "broken-non-finite.yaml")
    with open(scenario, "w", encoding="utf-8") as f:
        f.write(NON_FINITE_SCENARIO)
    hexagon = os.path.join(SOURCE_DIR, "scenarios", "stress", "hexagon-swap-stale-zero.yaml")
    for name, file, sets in (("non-finite", scenario, []), ("flipped", hexagon, ["--set", "duration=2"])):
        out[name] = os.path.join(tmp, name)
        proc = subprocess.run([swarm, "run", file, *sets, "--out", out[name], "--quiet"], capture_output=True,
                              text=True, check=False)
        if proc.returncode != 0:
            raise RuntimeError(f"swarm run {file}: exit {proc.returncode}: {proc.stderr}")
    out["agent-lost"] = os.path.join(tmp, "agent-lost")
    shutil.copytree(os.path.join(SOURCE_DIR, "tests", "data", "broken_runs", "agent-lost"), out["agent-lost"])
    return out
