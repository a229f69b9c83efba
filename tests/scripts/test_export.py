#!/usr/bin/python3
"""CTest driver: `swarm export RUN_DIR --mcap FILE` on a 3 s crossing (k5 = 0, which collides), read
back with the same MCAP library (tests/scripts/mcap_read.js, @mcap/core's indexed reader).

    test_export.py --swarm PATH --scenarios DIR --node-modules DIR

Expected, from the scenario and metrics.json alone: channels /scene (foxglove.SceneUpdate), one
/drone/ID/pose (foxglove.PoseInFrame) per drone and one /drone/ID/p_e (foxglove.Point3InFrame)
per flying drone, /events (foxglove.Log); T = ticks messages on each per-tick channel and on /events
one message for the verdict and one per collision and sanity episode; the statistics' counts equal the
messages iterated; every pose of every drone, at its tick's log time, is that tick's trajectories.csv
row transformed here on its own: the position (x, y, z)_W in NED as (y, x, -z) in ENU, bit for bit,
and the attitude q (FRD -> NED) as q_P q q_Q with q_P the half turn about (1, 1, 0)/sqrt 2 (NED -> ENU)
and q_Q the half turn about x (FLU -> FRD), to 1e-12 and up to sign. An existing --mcap file is
refused (exit 3). The three broken runs of checks.broken_runs (an agent lost, non-finite, flipped):
/events has "verdict: STATUS: reasons" at level error, every drone has one pose per row of
trajectories.csv whose state is finite (none for the others, no null), and a drone that went
non-finite has an /events message saying so. Exits 77 (SKIP_RETURN_CODE) when node or the npm packages are missing; with CI set
that is a failure.
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks, broken_runs, missing  # noqa: E402


def hamilton(a, b):
    """The quaternion product a b, (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


Q_ENU_NED = (0.0, math.sqrt(0.5), math.sqrt(0.5), 0.0)  # half turn about (1, 1, 0)/sqrt 2: x <-> y, z -> -z
Q_FRD_FLU = (0.0, 1.0, 0.0, 0.0)                        # half turn about x: y -> -y, z -> -z


def check_poses(check, got, rows):
    """Every /drone/ID/pose message against trajectories.csv rows {id: [row dict per tick]}."""
    for i, drone_rows in rows.items():
        msgs = next((c.get("all") for c in got["channels"] if c["topic"] == f"/drone/{i}/pose"), None)
        if not check(msgs is not None and len(msgs) == len(drone_rows),
                     f"drone {i}: {None if msgs is None else len(msgs)} poses for {len(drone_rows)} rows"):
            continue
        bad_pos, bad_q, bad_t = [], [], []
        for k, (m, r) in enumerate(zip(msgs, drone_rows)):
            if int(m["log_time_ns"]) != round(float(r["t"]) * 1e9):
                bad_t.append(k)
            p = m["message"]["pose"]["position"]
            if (p["x"], p["y"], p["z"]) != (float(r["y"]), float(r["x"]), -float(r["z"])):
                bad_pos.append(k)
            q = m["message"]["pose"]["orientation"]
            want = hamilton(hamilton(Q_ENU_NED, tuple(float(r[c]) for c in ("qw", "qx", "qy", "qz"))), Q_FRD_FLU)
            have = (q["w"], q["x"], q["y"], q["z"])
            if min(max(abs(a - b) for a, b in zip(have, want)), max(abs(a + b) for a, b in zip(have, want))) > 1e-12:
                bad_q.append(k)
        check(not bad_t, f"drone {i}: log times of poses {bad_t[:5]} are not their ticks' t")
        check(not bad_pos, f"drone {i}: positions of poses {bad_pos[:5]} (of {len(msgs)}) are not (y, x, -z) of their rows")
        check(not bad_q, f"drone {i}: orientations of poses {bad_q[:5]} (of {len(msgs)}) are not q_P q q_Q of their rows")


def check_broken(check, args, tmp, env):
    """The three broken runs: the export's /events says the verdict (status and reasons), and a drone whose
    state is not finite at a tick has no pose there (never a null or a number standing for it)."""
    try:
        os.makedirs(os.path.join(tmp, "broken"), exist_ok=True)
        runs = broken_runs(args.swarm, os.path.join(tmp, "broken"))
    except RuntimeError as e:
        check(False, f"broken runs: {e}")
        return
    for name, run_dir in runs.items():
        with open(os.path.join(run_dir, "metrics.json"), encoding="utf-8") as f:
            v = json.load(f)["verdict"]
        rows = {}
        with open(os.path.join(run_dir, "trajectories.csv"), encoding="utf-8", newline="") as f:
            for r in csv.DictReader(f):
                rows.setdefault(int(r["id"]), []).append(r)
        mcap = os.path.join(tmp, f"broken-{name}.mcap")
        proc = subprocess.run([args.swarm, "export", run_dir, "--mcap", mcap], capture_output=True, text=True)
        if not check(proc.returncode == 0, f"{name}: export exited {proc.returncode}: {proc.stderr}"):
            continue
        topics = ["/events"] + [f"/drone/{i}/pose" for i in rows]
        proc = subprocess.run(["node", os.path.join(os.path.dirname(os.path.abspath(__file__)), "mcap_read.js"), mcap, *topics],
                              capture_output=True, text=True, env=env)
        if not check(proc.returncode == 0, f"{name}: reading it back failed: {proc.stderr}"):
            continue
        got = {c["topic"]: c for c in json.loads(proc.stdout)["channels"]}
        logs = [m["message"] for m in got["/events"]["all"]]
        want = f"verdict: {v['status']}" + (": " + "; ".join(v["reasons"]) if v["reasons"] else "")
        check(any(m["message"] == want and m["level"] == 4 for m in logs),
              f"{name}: no /events message {want!r} (level 4) among {[m['message'] for m in logs][:4]}")
        for i, drone_rows in rows.items():
            keys = ("x", "y", "z", "qw", "qx", "qy", "qz")
            finite = [all(math.isfinite(float(r[c])) for c in keys) for r in drone_rows]
            poses = got[f"/drone/{i}/pose"].get("all", [])
            check(len(poses) == sum(finite), f"{name}: drone {i}: {len(poses)} poses, {sum(finite)} finite rows")
            check(all(isinstance(p["message"]["pose"]["position"][a], (int, float)) for p in poses for a in "xyz"),
                  f"{name}: drone {i}: a pose position that is not a number")
            if not all(finite):
                k = finite.index(False)
                check(any(m["message"].startswith(f"drone {i}: ") and "not finite" in m["message"] for m in logs),
                      f"{name}: drone {i} is not finite from row {k}, no /events message says so")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--scenarios", required=True)
    parser.add_argument("--node-modules", required=True)
    args = parser.parse_args()
    why_not = None
    if not shutil.which("node"):
        why_not = "no node on PATH (install nodejs)"
    elif not os.path.isdir(os.path.join(args.node_modules, "@mcap", "core")):
        why_not = f"no @mcap/core in {args.node_modules} (the build's npm step did not run or failed: BUILD/npm/npm-ci.log)"
    if why_not:
        return missing(why_not)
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
        proc = subprocess.run(["node", os.path.join(os.path.dirname(os.path.abspath(__file__)), "mcap_read.js"), mcap,
                               "/drone/1/pose", "/drone/2/pose"], capture_output=True, text=True, env=env)
        if not check(proc.returncode == 0, f"reading it back failed: {proc.stderr}"):
            return check.report()
        got = json.loads(proc.stdout)
        with open(os.path.join(run_dir, "metrics.json"), encoding="utf-8") as f:
            metrics = json.load(f)
        rows = {}
        with open(os.path.join(run_dir, "trajectories.csv"), encoding="utf-8", newline="") as f:
            for r in csv.DictReader(f):
                rows.setdefault(int(r["id"]), []).append(r)
        ticks = metrics["ticks"]
        ids = [1, 2]
        expected = {"/scene": ("foxglove.SceneUpdate", ticks), "/events": ("foxglove.Log", 1 + len(metrics["collisions"]) + len(metrics["sanity"]["events"]))}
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
        check_poses(check, got, rows)
        proc = subprocess.run([args.swarm, "export", run_dir, "--mcap", mcap], capture_output=True, text=True)
        check(proc.returncode == 3 and "already exists" in proc.stderr, f"an existing --mcap: exit {proc.returncode} {proc.stderr!r}")
        check_broken(check, args, tmp, env)
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
