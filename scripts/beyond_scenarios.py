#!/usr/bin/env python3
"""Writes scenarios/beyond/*.yaml: the thesis scenarios with one section 5.2 recommendation (or
delay compensation) switched on, for docs/BEYOND.md. Each file is its thesis file, its links line
replaced and an `agents:` section appended; rerun after changing a thesis file:

    scripts/beyond_scenarios.py            # rewrites scenarios/beyond/
"""
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
THESIS = ROOT / "scenarios" / "thesis"
OUT = ROOT / "scenarios" / "beyond"

AGENTS = {
    "": "",
    "extrapolate": "agents:\n  default:\n    compensation: extrapolate\n",
    "model": "agents:\n  default:\n    compensation: model\n",
    "gate": "agents:\n  default:\n    start: {gate: true}\n",
}
LINKS = {
    "ideal": "links:\n  default: ideal          # the thesis's simulations have no channel\n",
    "tcp": "links:\n  default: thesis-tcp     # measured TCP (docs/NETEM.md): 0.25 s, start-up loss, stale = zero\n",
    "tcp-hold": "links:\n  default: {preset: thesis-tcp, stale: hold}  # thesis-tcp, a stalled link read as its last sample\n",
}
# (thesis file, links, agents part)
CASES = [
    ("crossing-k5-0.5", "ideal", "extrapolate"),
    ("crossing-k5-0.5", "ideal", "model"),
    ("crossing-k5-0.5", "tcp", ""),
    ("crossing-k5-0.5", "tcp", "extrapolate"),
    ("crossing-k5-0.5", "tcp", "gate"),
    ("crossing-k5-0.5", "tcp-hold", ""),
    ("crossing-k5-0.5", "tcp-hold", "extrapolate"),
    ("crossing-k5-0.5", "tcp-hold", "model"),
    ("swap8-kavoid", "tcp", ""),
    ("swap8-kavoid", "tcp", "extrapolate"),
    ("swap8-kavoid", "tcp", "gate"),
    ("swap8-kavoid", "tcp-hold", ""),
    ("swap8-kavoid", "tcp-hold", "extrapolate"),
    ("swap8-kavoid", "tcp-hold", "model"),
]


def main():
    OUT.mkdir(exist_ok=True)
    for base, links, agents in CASES:
        text = (THESIS / f"{base}.yaml").read_text()
        name = "-".join(x for x in (base, links if links != "ideal" else "", agents) if x)
        text = re.sub(r"^name: .*$", f"name: {name}", text, count=1, flags=re.M)
        head, sep, _ = text.partition("\nlinks:")
        assert sep, f"{base}: no links section"
        header = (f"# Written by scripts/beyond_scenarios.py from scenarios/thesis/{base}.yaml (docs/BEYOND.md):\n"
                  f"# links {links}, agents: {agents or 'off'}.\n")
        (OUT / f"{name}.yaml").write_text(header + head + "\n" + LINKS[links] + AGENTS[agents])
        print(OUT / f"{name}.yaml")


if __name__ == "__main__":
    main()
