#!/usr/bin/python3
"""CTest driver: `swarm export RUN_DIR --mcap FILE` on a 3 s crossing (k5 = 0, which collides), read
back with the same MCAP library (tests/scripts/mcap_read.js, @mcap/core's indexed reader).

    test_export.py --swarm PATH --scenarios DIR --node-modules DIR

Expected, from the scenario and metrics.json alone: channels /scene (foxglove.SceneUpdate), one
/drone/ID/pose (foxglove.PoseInFrame) per drone and one /drone/ID/p_e (foxglove.Point3InFrame)
per flying drone, /events (foxglove.Log); T = ticks messages on each per-tick channel and one
/events message per collision and sanity episode; the statistics' counts equal the messages
iterated; drone 1's first pose is its first trajectories.csv position in ENU (x = y_W, y = x_W,
z = -z_W). An existing --mcap file is refused (exit 3). Exits 77 (SKIP_RETURN_CODE) when node or
the npm packages are missing; with CI set that is a failure.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

SKIP = 77


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--scenarios", required=True)
    parser.add_argument("--node-modules", required=True)
    args = parser.parse_args()
    ci = os.environ.get("CI", "") not in ("", "0", "false", "FALSE")
    missing = None
    if not shutil.which("node"):
        missing = "no node on PATH (install nodejs)"
    elif not os.path.isdir(os.path.join(args.node_modules, "@mcap", "core")):
        missing = f"no @mcap/core in {args.node_modules} (the build's npm step did not run or failed: BUILD/npm/npm-ci.log)"
    if missing:
        print(("FAILED: under CI the export test must run: " if ci else "SKIPPED: ") + missing)
        return 1 if ci else SKIP
    check = Checks("swarm export: ")
    with tempfile.TemporaryDirectory(prefix="swarmsim-export-test-") as tmp:
        scenario = os.path.join(tmp, "crossing.yaml")
        with open(os.path.join(args.scenarios, "thesis", "crossing-k5-0.yaml"), encoding="utf-8") as f:
            text = "\n".join("duration: 3" if l.startswith("duration:") else l for l in f.read().splitlines())
        with open(scenario, "w", encoding="utf-8") as f:
            f.write(text + "\n")
        run_dir = os.path.join(tmp, "run")
        proc = subprocess.run([args.swarm, "run", scenario, "--out", run_dir, "--quiet"], capture_output=True, text=True)
        if proc.returncode != 0:
            print(f"FAILED: swarm run exited {proc.returncode}: {proc.stderr}")
            return 1
        mcap = os.path.join(tmp, "crossing.mcap")
        proc = subprocess.run([args.swarm, "export", run_dir, "--mcap", mcap], capture_output=True, text=True)
        check(proc.returncode == 0 and os.path.isfile(mcap), f"exited {proc.returncode}: {proc.stderr}")
        if not os.path.isfile(mcap):
            return check.report()
        with open(mcap, "rb") as f:
            check(f.read(8) == b"\x89MCAP0\r\n", "the file does not start with the MCAP magic")
        env = dict(os.environ, NODE_PATH=args.node_modules)
        proc = subprocess.run(["node", os.path.join(os.path.dirname(os.path.abspath(__file__)), "mcap_read.js"), mcap],
                              capture_output=True, text=True, env=env)
        if not check(proc.returncode == 0, f"reading it back failed: {proc.stderr}"):
            return check.report()
        got = json.loads(proc.stdout)
        with open(os.path.join(run_dir, "metrics.json"), encoding="utf-8") as f:
            metrics = json.load(f)
        with open(os.path.join(run_dir, "trajectories.csv"), encoding="utf-8") as f:
            header = f.readline().strip().split(",")
            first = dict(zip(header, f.readline().strip().split(",")))
        ticks = metrics["ticks"]
        ids = [1, 2]
        expected = {"/scene": ("foxglove.SceneUpdate", ticks), "/events": ("foxglove.Log", len(metrics["collisions"]) + len(metrics["sanity"]["events"]))}
        for i in ids:
            expected[f"/drone/{i}/pose"] = ("foxglove.PoseInFrame", ticks)
            expected[f"/drone/{i}/p_e"] = ("foxglove.Point3InFrame", ticks)
        have = {c["topic"]: (c["schema"], c["count"]) for c in got["channels"]}
        check(have == expected, f"channels {have}, expected {expected}")
        check(len(metrics["collisions"]) >= 1, "the k5 = 0 crossing should collide within 3 s (an /events message)")
        check(all(c["schema_encoding"] == "jsonschema" and c["message_encoding"] == "json" for c in got["channels"]),
              "schema / message encodings are not jsonschema / json")
        total = sum(n for _, n in expected.values())
        check(got["statistics"]["messages"] == total == got["iterated"],
              f"statistics say {got['statistics']['messages']} messages, iterated {got['iterated']}, expected {total}")
        check(got["statistics"]["channels"] == len(expected) and got["statistics"]["schemas"] == 4,
              f"statistics: {got['statistics']}")
        check("@mcap/core" in got["library"], f"library {got['library']!r}")
        pose = next(c["first"] for c in got["channels"] if c["topic"] == "/drone/1/pose")
        p = pose["pose"]["position"]
        want = (float(first["y"]), float(first["x"]), -float(first["z"]))
        check(max(abs(a - b) for a, b in zip((p["x"], p["y"], p["z"]), want)) < 1e-3,
              f"drone 1's first pose {p}, expected ENU {want}")
        q = pose["pose"]["orientation"]
        check(abs(q["x"] ** 2 + q["y"] ** 2 + q["z"] ** 2 + q["w"] ** 2 - 1) < 1e-9, f"orientation not a unit quaternion: {q}")
        proc = subprocess.run([args.swarm, "export", run_dir, "--mcap", mcap], capture_output=True, text=True)
        check(proc.returncode == 3 and "already exists" in proc.stderr, f"an existing --mcap: exit {proc.returncode} {proc.stderr!r}")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
