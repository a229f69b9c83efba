#!/usr/bin/python3
"""CTest driver: what `swarm view` and `swarm export` accept of a results directory (no browser).

    test_view_inputs.py --swarm PATH --scenarios DIR

From one 1 s crossing run, copies with one file changed:
- a run file that is a symbolic link (links.json -> a JSON file outside the run, metrics.json -> one
  inside), a FIFO (links.json: must not block), a file beyond the size bound (a sparse metrics.json
  of 300 MiB) and a trajectories.csv line beyond the line bound (10 MiB without a newline) are
  refused: exit 2, the message names the file, no page is written and the linked file's content
  appears nowhere;
- metrics.json keys of the wrong type or shape (collisions "x", events {}, a collision's t_min a
  string, ticks a string, the top level an array, a pair of three ids, sanity.events[0] without
  its event, no verdict, verdict.status a number) and a trajectories.csv field that is not a number: exit 2 naming the file and the key
  (or line), never a raw library message;
- swarm export (with node and the npm packages, else those checks are left out): the same refusals
  exit 2; an --mcap in a missing directory or one that exists: exit 3 before the run is read, no
  Node.js trace; a node that fails (SWARMSIM_NODE pointing at a failing script) and SIGINT during
  the export (a node that sleeps): no .mcap and no partial file left, exits 1 and 130, and the next
  export to that name succeeds.
"""

import argparse
import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

SECRET = "swarmsim-test-secret-7f3a"


def run(cmd, timeout=60, env=None):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, check=False)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return "timeout", f"did not end within {timeout} s"


def edited_metrics(path, edit):
    with open(path, encoding="utf-8") as f:
        m = json.load(f)
    edit(m)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(m, f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--swarm", required=True)
    ap.add_argument("--scenarios", required=True)
    ap.add_argument("--node-modules", default="")
    args = ap.parse_args()
    check = Checks("swarm view/export inputs: ")
    with tempfile.TemporaryDirectory(prefix="swarmsim-view-inputs-") as tmp:
        scenario = os.path.join(tmp, "crossing.yaml")
        with open(os.path.join(args.scenarios, "thesis", "crossing-k5-0.yaml"), encoding="utf-8") as f:
            text = "\n".join("duration: 1" if l.startswith("duration:") else l for l in f.read().splitlines())
        with open(scenario, "w", encoding="utf-8") as f:
            f.write(text + "\n")
        base = os.path.join(tmp, "base")
        rc, out = run([args.swarm, "run", scenario, "--out", base, "--quiet"])
        if rc != 0:
            print(f"FAILED: swarm run exited {rc}: {out}")
            return 1
        secret = os.path.join(tmp, "credentials.json")
        with open(secret, "w", encoding="utf-8") as f:
            json.dump([{"token": SECRET}], f)

        cases = []  # (name, prepare(run_dir), what the message must name)

        def case(name, must_name):
            def add(fn):
                cases.append((name, fn, must_name))
                return fn
            return add

        @case("links.json a link to a JSON file outside", ["links.json", "symbolic link"])
        def _(d):
            os.remove(os.path.join(d, "links.json"))
            os.symlink(secret, os.path.join(d, "links.json"))

        @case("metrics.json a link inside the run", ["metrics.json", "symbolic link"])
        def _(d):
            os.rename(os.path.join(d, "metrics.json"), os.path.join(d, "m.json"))
            os.symlink("m.json", os.path.join(d, "metrics.json"))

        @case("links.json a FIFO", ["links.json", "not a regular file"])
        def _(d):
            os.remove(os.path.join(d, "links.json"))
            os.mkfifo(os.path.join(d, "links.json"))

        @case("links.json a dangling link", ["links.json", "symbolic link"])
        def _(d):
            os.remove(os.path.join(d, "links.json"))
            os.symlink("/nonexistent/x.json", os.path.join(d, "links.json"))

        @case("metrics.json of 300 MiB", ["metrics.json", "MiB"])
        def _(d):
            with open(os.path.join(d, "metrics.json"), "r+b") as f:
                f.truncate(300 << 20)

        @case("trajectories.csv with a 10 MiB line", ["trajectories.csv", "line longer"])
        def _(d):
            with open(os.path.join(d, "trajectories.csv"), "ab") as f:
                f.write(b"1" * (10 << 20))

        def metrics_case(name, edit, must):
            case(name, ["metrics.json"] + must)(lambda d: edited_metrics(os.path.join(d, "metrics.json"), edit))

        metrics_case("collisions \"x\"", lambda m: m.update(collisions="x"), ["collisions", "an array"])
        metrics_case("events {}", lambda m: m.update(events={}), ["events", "an array"])
        metrics_case("a collision's t_min a string",
                     lambda m: m["collisions"][0].update(t_min="soon"), ["collisions[0].t_min", "a finite number"])
        metrics_case("a pair of three ids", lambda m: m["collisions"][0].update(pair=[1, 2, 3]), ["collisions[0].pair"])
        metrics_case("ticks a string", lambda m: m.update(ticks="200"), ["ticks", "an integer"])
        metrics_case("sanity.events[0] without event",
                     lambda m: m["sanity"].update(events=[{"id": 1, "t": 0.5, "ticks": 3}]), ["sanity.events[0].event", "missing"])
        metrics_case("no verdict", lambda m: m.pop("verdict"), ["verdict"])
        metrics_case("verdict.status a number", lambda m: m["verdict"].update(status=3), ["verdict", "status"])
        metrics_case("min_distance a number", lambda m: m.update(min_distance=0.1), ["min_distance", "an object"])

        @case("metrics.json an array", ["metrics.json", "(top level)", "an object"])
        def _(d):
            with open(os.path.join(d, "metrics.json"), "w", encoding="utf-8") as f:
                f.write("[1, 2]")

        @case("links.json an object", ["links.json", "an array"])
        def _(d):
            with open(os.path.join(d, "links.json"), "w", encoding="utf-8") as f:
                f.write("{\"a\": 1}")

        @case("trajectories.csv a word for a number", ["trajectories.csv:3", "'north' is not a number"])
        def _(d):
            p = os.path.join(d, "trajectories.csv")
            with open(p, encoding="utf-8") as f:
                lines = f.read().split("\n")
            head = lines[0].split(",")
            row = lines[2].split(",")
            row[head.index("x")] = "north"
            lines[2] = ",".join(row)
            with open(p, "w", encoding="utf-8") as f:
                f.write("\n".join(lines))

        has_node = bool(shutil.which("node")) and os.path.isdir(os.path.join(args.node_modules, "@mcap", "core"))
        for n, (name, prepare, must_name) in enumerate(cases):
            d = os.path.join(tmp, f"case{n}")
            shutil.copytree(base, d, symlinks=True)
            prepare(d)
            page = os.path.join(tmp, f"case{n}.html")
            t0 = time.monotonic()
            rc, out = run([args.swarm, "view", d, "--out", page], timeout=30)
            took = time.monotonic() - t0
            check(rc == 2, f"view, {name}: exit {rc}, expected 2: {out!r}")
            check(all(w in out for w in must_name), f"view, {name}: the message does not name {must_name}: {out!r}")
            check("nlohmann" not in out and "json.exception" not in out and "terminate" not in out,
                  f"view, {name}: a raw library message: {out!r}")
            check(len(out.strip().splitlines()) == 1 and len(out) < 400, f"view, {name}: not one short line: {out!r}")
            check(not os.path.exists(page), f"view, {name}: a page was written")
            check(took < 10, f"view, {name}: took {took:.1f} s (blocked?)")
            if has_node:
                mcap = os.path.join(tmp, f"case{n}.mcap")
                env = dict(os.environ, SWARMSIM_NODE_MODULES=args.node_modules)
                rc, out = run([args.swarm, "export", d, "--mcap", mcap], timeout=30, env=env)
                check(rc == 2 and all(w in out for w in must_name), f"export, {name}: exit {rc}: {out!r}")
                check(not os.path.exists(mcap), f"export, {name}: an .mcap was written")
        # The linked file's content went nowhere.
        for root, _, files in os.walk(tmp):
            for fn in files:
                p = os.path.join(root, fn)
                if p == secret or not stat.S_ISREG(os.lstat(p).st_mode) or os.path.getsize(p) > (50 << 20):
                    continue
                with open(p, "rb") as f:
                    check(SECRET.encode() not in f.read(), f"{p} holds the linked file's content")

        # A page of the unchanged run still is written (the checks refuse only what they should).
        rc, out = run([args.swarm, "view", base, "--out", os.path.join(tmp, "base.html")])
        check(rc == 0, f"view of the unchanged run: exit {rc}: {out!r}")

        if not has_node:
            print("export checks left out: no node or no @mcap/core in --node-modules")
            return check.report()
        env = dict(os.environ, SWARMSIM_NODE_MODULES=args.node_modules)
        # --mcap checked before the run is read: a missing directory, an existing file; exit 3, one line.
        for mcap, why in ((os.path.join(tmp, "no", "such", "dir", "x.mcap"), "no such directory"),
                          (os.path.join(tmp, "credentials.json"), "already exists")):
            rc, out = run([args.swarm, "export", os.path.join(tmp, "not-a-run"), "--mcap", mcap], env=env)
            check(rc == 3 and why in out and "    at " not in out and "node:" not in out,
                  f"export --mcap {mcap}: exit {rc}, expected 3 ({why}) before reading the run: {out!r}")
        target = os.path.join(tmp, "out.mcap")

        def leftovers():
            return [f for f in os.listdir(tmp) if f.startswith("out.mcap")]
        # A node that fails half way: exit 1, nothing left.
        failing = os.path.join(tmp, "failing-node.sh")
        with open(failing, "w", encoding="utf-8") as f:
            f.write("#!/bin/sh\nprintf 'MCAP half' > \"$3\"\nexit 1\n")
        os.chmod(failing, 0o755)
        rc, out = run([args.swarm, "export", base, "--mcap", target], env=dict(env, SWARMSIM_NODE=failing))
        check(rc == 1 and not leftovers(), f"export with a failing node: exit {rc}, left {leftovers()}: {out!r}")
        # SIGINT while node writes: exit 130, nothing left.
        slow = os.path.join(tmp, "slow-node.sh")
        with open(slow, "w", encoding="utf-8") as f:
            f.write("#!/bin/sh\nprintf 'MCAP half' > \"$3\"\nexec sleep 30\n")
        os.chmod(slow, 0o755)
        proc = subprocess.Popen([args.swarm, "export", base, "--mcap", target], env=dict(env, SWARMSIM_NODE=slow),
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for _ in range(200):  # until the partial file is there
            if leftovers():
                break
            time.sleep(0.05)
        check(leftovers(), "export with a slow node: no partial file appeared to interrupt")
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        check(proc.returncode == 130 and not leftovers(),
              f"export interrupted by SIGINT: exit {proc.returncode}, left {leftovers()}")
        # The next export to that name is not refused.
        rc, out = run([args.swarm, "export", base, "--mcap", target], env=env, timeout=120)
        check(rc == 0 and leftovers() == ["out.mcap"], f"export after the failures: exit {rc}, files {leftovers()}: {out!r}")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
