#!/usr/bin/python3
"""CTest driver: the `swarm` help texts against the options and the docs.

    test_help.py --swarm PATH --root REPO

- every option a subcommand's --help lists is documented (README.md or docs/*.md names it);
- every option README.md or docs/*.md gives a `swarm SUB` command line is in SUB's --help;
- no help text or doc says a built feature is not available ("once built", "not available yet");
- `swarm margin --help`'s default tol for delay is the tol a margin without --tol uses.
Exit 1 if any check failed.
"""

import argparse
import glob
import os
import re
import subprocess
import sys
from checks import Checks

SUBCOMMANDS = ("check", "run", "sweep", "margin", "test", "echo")
OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def help_options(swarm, sub):
    out = subprocess.run([swarm, sub, "--help"], capture_output=True, text=True).stdout
    opts = set()
    for line in out.splitlines():
        s = line.strip()
        if s.startswith("-"):
            opts.update(OPTION.findall(s.split("  ")[0]))  # the option column, not its description
    return out, opts - {"--help"}


def doc_commands(root):
    """(file, SUB, options) of every `swarm SUB ...` command line in the docs."""
    found = []
    for path in [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md"))):
        with open(path, encoding="utf-8") as f:
            text = f.read().replace("\\\n", " ")  # a shell line continued
        for line in text.splitlines():
            for part in re.split(r"[`|;]|&&", line):  # one command per code span, pipe or chain
                m = re.search(r"(?:^|[\s/(])swarm (" + "|".join(SUBCOMMANDS) + r")\b(?!:)(.*)", part)  # not a message "swarm run: ..."
                if m:
                    found.append((os.path.relpath(path, root), m.group(1), set(OPTION.findall(m.group(2)))))
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--swarm", required=True)
    ap.add_argument("--root", required=True)
    args = ap.parse_args()
    check = Checks()
    docs = ""
    for path in [os.path.join(args.root, "README.md")] + glob.glob(os.path.join(args.root, "docs", "*.md")):
        with open(path, encoding="utf-8") as f:
            docs += f.read()
    helps = {}
    for sub in SUBCOMMANDS:
        text, opts = help_options(args.swarm, sub)
        helps[sub] = (text, opts)
        check(opts, f"swarm {sub} --help lists options")
        for o in sorted(opts):
            check(re.search(re.escape(o) + r"(?![a-z-])", docs), f"swarm {sub} {o}: in --help but in no doc")
        for phrase in ("once built", "not available yet", "not yet"):
            check(phrase not in text, f"swarm {sub} --help says '{phrase}'")
    for phrase in ("not available yet", "once built"):
        for path in glob.glob(os.path.join(args.root, "docs", "*.md")) + [os.path.join(args.root, "README.md")]:
            with open(path, encoding="utf-8") as f:
                check(phrase not in f.read(), f"{os.path.relpath(path, args.root)} says '{phrase}'")
    for path, sub, opts in doc_commands(args.root):
        for o in sorted(opts - helps[sub][1] - {"--help"}):
            check(False, f"{path}: `swarm {sub} ... {o}`: swarm {sub} has no {o}")

    # margin's default tol for delay: what --help says is what a run uses.
    m = re.search(r"default: delay ([0-9.]+) s", helps["margin"][0].replace("\n", " "))
    check(m, "swarm margin --help states the default tol for delay")
    crossing = os.path.join(args.root, "scenarios", "thesis", "crossing-k5-0.5.yaml")
    p = subprocess.run([args.swarm, "margin", crossing, "--vary", "delay", "--set", "duration=0.05", "--probe", "0"],
                       capture_output=True, text=True)
    used = re.search(r"\], tol ([0-9.]+),", p.stdout)
    check(p.returncode == 0 and used, f"swarm margin ran: {p.returncode} {p.stderr.strip()}")
    if m and used:
        check(float(m.group(1)) == float(used.group(1)), f"margin tol: --help says {m.group(1)}, run used {used.group(1)}")
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
