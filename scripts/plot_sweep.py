#!/usr/bin/python3
"""Plot one `swarm sweep` directory (docs/STRESS.md) as PNG files.

    scripts/plot_sweep.py SWEEP_DIR [--out DIR]

Reads SWEEP_DIR/summary.csv (and collision_radius from SWEEP_DIR/scenario.yaml) and writes, for
each of the keys `delay` and `loss` that the sweep varied, DIR/sweep-vs-<key>.png (default DIR:
SWEEP_DIR/plots): top row min d_ij (median over the seeds, the band from min to max) with the
collision distance 2 r, bottom row the collision probability with its Wilson 95 % interval; one
line per k_avoid value, one column per combination of the other swept keys.
Needs Debian's python3-matplotlib (Agg backend); nothing else beyond the standard library.
Exit codes: 0 done, 2 bad input (names the file), 3 matplotlib missing.

The functions (read_summary, plot_against, plot_sweep_dir) are meant to be imported by plot.py.
"""

import argparse
import csv
import itertools
import os
import re
import sys

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

# Columns of summary.csv after the swept keys (written by orchestrator/sweep/src/sweep.cpp).
SUMMARY_COLUMNS = ("runs", "failed", "collided", "p_collision", "p_collision_lo95", "p_collision_hi95",
                   "min_distance_min", "min_distance_median", "min_distance_max", "unphysical")
X_KEYS = ("delay", "loss")
LINE_KEY = "k_avoid"
UNITS = {"delay": "s", "loss": "probability", "k_avoid": "m^4/s^2"}


class InputError(Exception):
    """A sweep file is missing or malformed; the message names the file."""


def read_summary(path):
    """summary.csv -> (swept keys, rows); a row maps every column to a float, or None if empty."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise InputError(f"{path}: empty file")
        if "runs" not in header:
            raise InputError(f"{path}: no 'runs' column: not a summary.csv")
        keys = header[:header.index("runs")]
        if tuple(header[len(keys):]) != SUMMARY_COLUMNS:
            raise InputError(f"{path}: columns after the keys must be {','.join(SUMMARY_COLUMNS)}")
        rows = []
        for line_no, cells in enumerate(reader, start=2):
            if len(cells) != len(header):
                raise InputError(f"{path}:{line_no}: {len(cells)} cells, header has {len(header)}")
            row = {}
            for name, text in zip(header, cells):
                try:
                    row[name] = float(text) if text != "" else None
                except ValueError:
                    raise InputError(f"{path}:{line_no}: {name}: '{text}' is not a number") from None
            rows.append(row)
    return keys, rows


def read_collision_distance(sweep_dir):
    """2 r from scenario.yaml (the scenario as run), or None if it is not there."""
    path = os.path.join(sweep_dir, "scenario.yaml")
    if not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8") as f:
        m = re.search(r"^collision_radius:\s*([0-9.eE+-]+)", f.read(), re.MULTILINE)
    return 2.0 * float(m.group(1)) if m else None


def values_of(rows, key):
    return sorted({r[key] for r in rows})


def label_of(key, value):
    return f"{key} = {value:g}"


def plot_against(ax_d, ax_p, rows, x_key, line_key, collision_distance=None):
    """Min distance (ax_d) and collision probability (ax_p) against x_key, one line per line_key value."""
    groups = values_of(rows, line_key) if line_key else [None]
    for g in groups:
        sel = sorted((r for r in rows if line_key is None or r[line_key] == g), key=lambda r: r[x_key])
        label = label_of(line_key, g) if line_key else None
        d = [r for r in sel if r["min_distance_median"] is not None]
        if d:
            xs = [r[x_key] for r in d]
            line, = ax_d.plot(xs, [r["min_distance_median"] for r in d], marker="o", ms=3, label=label)
            ax_d.fill_between(xs, [r["min_distance_min"] for r in d], [r["min_distance_max"] for r in d],
                              color=line.get_color(), alpha=0.15, linewidth=0)
        p = [r for r in sel if r["p_collision"] is not None]
        if p:
            xs = [r[x_key] for r in p]
            ps = [r["p_collision"] for r in p]
            err = [[v - r["p_collision_lo95"] for v, r in zip(ps, p)], [r["p_collision_hi95"] - v for v, r in zip(ps, p)]]
            ax_p.errorbar(xs, ps, yerr=err, marker="o", ms=3, capsize=2, label=label)
    if collision_distance is not None:
        ax_d.axhline(collision_distance, color="red", linestyle="--", linewidth=0.8, label="2 r (collision)")
    ax_d.set_ylabel("min d_ij [m] (median, min-max)")
    ax_p.set_ylabel("P(collision), Wilson 95 %")
    ax_p.set_ylim(-0.05, 1.05)
    ax_p.set_xlabel(f"{x_key} [{UNITS.get(x_key, '')}]")
    for ax in (ax_d, ax_p):
        ax.grid(True, alpha=0.3)


def plot_sweep_dir(sweep_dir, out_dir=None):
    """Writes sweep-vs-delay.png / sweep-vs-loss.png for the keys the sweep varied; returns the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys, rows = read_summary(os.path.join(sweep_dir, "summary.csv"))
    out_dir = out_dir or os.path.join(sweep_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    collision_distance = read_collision_distance(sweep_dir)
    line_key = LINE_KEY if LINE_KEY in keys else None
    written = []
    for x_key in X_KEYS:
        if x_key not in keys or len(values_of(rows, x_key)) < 2:
            continue
        others = [k for k in keys if k not in (x_key, line_key)]
        combos = list(itertools.product(*[values_of(rows, k) for k in others])) or [()]
        fig, axes = plt.subplots(2, len(combos), figsize=(4.2 * len(combos), 6.5), squeeze=False, sharex=True)
        for c, combo in enumerate(combos):
            sel = [r for r in rows if all(r[k] == v for k, v in zip(others, combo))]
            plot_against(axes[0][c], axes[1][c], sel, x_key, line_key, collision_distance)
            axes[0][c].set_title(", ".join(label_of(k, v) for k, v in zip(others, combo)) or os.path.basename(sweep_dir))
        axes[0][0].legend(fontsize="small")
        fig.tight_layout()
        path = os.path.join(out_dir, f"sweep-vs-{x_key}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("sweep_dir", help="a directory written by `swarm sweep`")
    ap.add_argument("--out", help="output directory (default SWEEP_DIR/plots)")
    args = ap.parse_args(argv)
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("plot_sweep.py: matplotlib is missing (Debian: apt-get install python3-matplotlib)", file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    try:
        written = plot_sweep_dir(args.sweep_dir, args.out)
    except InputError as e:
        print(f"plot_sweep.py: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not written:
        print(f"plot_sweep.py: {args.sweep_dir}: the sweep varied neither delay nor loss (nothing to plot)",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
