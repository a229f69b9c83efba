#!/usr/bin/python3
"""CTest driver: `swarm test` and its JUnit report as a CI job meets them (docs/SCENARIO.md, expect).

    test_swarm_test.py --swarm PATH

- The report is well-formed XML in UTF-8 (read by expat, which refuses anything else) whatever bytes the
  file names and error messages hold: a byte that is not UTF-8 and a control character appear as \\xHH.
- It is written under a name of its own beside the target and renamed: a symlink planted at
  REPORT.partial is not followed, two concurrent runs to one report both succeed, nothing is left over.
- A bad --junit (a directory, a missing directory, an empty name) and a --set key no file has are bad
  command lines: one line, exit 3, before any scenario runs.
- A directory argument runs its *.yaml files in name order; the classname keeps the relative path's
  structure (swarm.inproc.a.b for a/b/x.yaml).
Exit 1 if any check failed.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from checks import Checks

# Two drones 1 m apart hovering for 0.2 s: passes `collision: false` in well under a second.
PASSING = """name: {name}
duration: 0.2
drones:
  - {{id: 1, reference: [0, 0, -1], start: {{position: [0, 0, 0]}}}}
  - {{id: 2, reference: [1, 0, -1], start: {{position: [1, 0, 0]}}}}
expect:
  collision: false
"""


def run(cmd, cwd=None):
    p = subprocess.run(cmd, capture_output=True, cwd=cwd)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def write(path, text):
    with open(path, "wb") as f:
        f.write(text.encode() if isinstance(text, str) else text)


def parse(path):
    """The report's testcases, or None if it is not well-formed XML."""
    try:
        return ET.parse(path).getroot().findall(".//testcase")
    except ET.ParseError as e:
        print(f"{path}: {e}")
        return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--swarm", required=True)
    swarm = ap.parse_args().swarm
    check = Checks()
    with tempfile.TemporaryDirectory(prefix="swarmsim-test-cmd-") as tmp:
        good = os.path.join(tmp, "good.yaml")
        write(good, PASSING.format(name="good"))

        # Bytes that are not UTF-8 and control characters, in a file name and in an error message.
        bad_name = os.path.join(os.fsencode(tmp), b"bad-\xff\x01.yaml")
        write(bad_name, "name: bad\nduration: -1\ndrones: []\n")
        bad_key = os.path.join(tmp, "bad-key.yaml")
        write(bad_key, PASSING.format(name="badkey").encode() + b"k\xfe\x02: 1\n")
        report = os.path.join(tmp, "r.xml")
        rc, out, err = run([swarm, "test", good, bad_name, bad_key, "--junit", report])
        check(rc == 1, f"two invalid files: exit {rc} (want 1)\n{out}{err}")
        cases = parse(report) if os.path.exists(report) else None
        check(cases is not None and len(cases) == 3, "the report of files with non-UTF-8 names is well-formed XML")
        if cases:
            files = [c.get("file") for c in cases]
            check("\\xff\\x01" in files[1], f"the bad bytes of a file name are visible as \\xHH: {files[1]!r}")
            check([c.find("error") is not None for c in cases] == [False, True, True],
                  "the invalid files are errors, the good one is not")

        # A symlink planted at the old fixed temporary name is not followed.
        victim = os.path.join(tmp, "victim.txt")
        write(victim, "keep")
        planted = os.path.join(tmp, "p", "r.xml")
        os.makedirs(os.path.dirname(planted))
        os.symlink(victim, planted + ".partial")
        rc, out, err = run([swarm, "test", good, "--junit", planted])
        check(rc == 0, f"--junit beside a planted symlink: exit {rc}\n{out}{err}")
        with open(victim) as f:
            check(f.read() == "keep", "the symlink's target is not written")
        check(not os.path.islink(planted) and parse(planted) is not None, "the report is a file of its own, well-formed")
        check(sorted(os.listdir(os.path.dirname(planted))) == ["r.xml", "r.xml.partial"], "nothing else left beside it")

        # Two concurrent runs to one report.
        shared = os.path.join(tmp, "c", "r.xml")
        os.makedirs(os.path.dirname(shared))
        procs = [subprocess.Popen([swarm, "test", good, "--junit", shared], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE) for _ in range(2)]
        rcs = [p.wait(timeout=120) for p in procs]
        for p in procs:
            p.stdout.close()
            p.stderr.close()
        check(rcs == [0, 0], f"two concurrent runs to one report: exits {rcs}")
        check(parse(shared) is not None and os.listdir(os.path.dirname(shared)) == ["r.xml"],
              f"one well-formed report, nothing left over: {os.listdir(os.path.dirname(shared))}")

        # Bad command lines: exit 3, one line, nothing run.
        for junit, needle in ((tmp, "is a directory"), ("/nonexistent-swarmsim/dir/r.xml", "does not exist"),
                              ("", "no file name")):
            rc, out, err = run([swarm, "test", good, "--junit", junit])
            check(rc == 3 and needle in err and out == "" and err.count("\n") == 1,
                  f"--junit {junit!r}: exit {rc} (want 3), stdout {out!r}, stderr {err!r}")
        rc, out, err = run([swarm, "test", good, good, "--set", "no_such_key=1"])
        check(rc == 3 and "no_such_key" in err and out == "" and err.count("\n") == 1,
              f"--set of a key no file has: exit {rc} (want 3), stdout {out!r}, stderr {err!r}")

        # A directory: its *.yaml files in name order, not its subdirectories nor other files.
        d = os.path.join(tmp, "dir")
        os.makedirs(os.path.join(d, "sub"))
        for name in ("b", "a"):
            write(os.path.join(d, name + ".yaml"), PASSING.format(name="dir-" + name))
        write(os.path.join(d, "sub", "c.yaml"), PASSING.format(name="dir-c"))
        write(os.path.join(d, "notes.txt"), "not a scenario")
        rc, out, err = run([swarm, "test", d])
        names = [line.split()[1] for line in out.splitlines() if line.startswith("PASS")]
        check(rc == 0 and names == ["dir-a", "dir-b"], f"swarm test DIR: exit {rc}, ran {names}\n{out}{err}")
        empty = os.path.join(tmp, "empty")
        os.makedirs(empty)
        rc, out, err = run([swarm, "test", empty])
        check(rc == 3 and "is a directory without *.yaml files" in err, f"swarm test EMPTY_DIR: exit {rc}, {err!r}")

        # The classname keeps a relative path's structure.
        os.makedirs(os.path.join(tmp, "cls", "ci"))
        write(os.path.join(tmp, "cls", "ci", "x.yaml"), PASSING.format(name="x"))
        rc, out, err = run([swarm, "test", "cls/ci/x.yaml", "--junit", "cls.xml"], cwd=tmp)
        cases = parse(os.path.join(tmp, "cls.xml")) if rc == 0 else None
        check(cases and cases[0].get("classname") == "swarm.inproc.cls.ci",
              f"classname of cls/ci/x.yaml: {cases[0].get('classname') if cases else (rc, out, err)}")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
