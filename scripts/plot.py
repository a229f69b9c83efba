#!/usr/bin/python3
"""Plot one `swarm run` results directory (docs/RESULTS.md) as one figure.

    scripts/plot.py RESULTS_DIR [--out FILE.png]

Writes one PNG (default RESULTS_DIR/plots/run.png) with
  3D paths (altitude up), top view (y east right, x north up), side view (x north right, altitude up);
  d_ij(t) of every pair with the collision distance 2 r;
  |p_e|(t) of every flying drone;
  the link timeline: what each receiver read of each link at every tick (link_record.csv, written
  by `swarm run --link-record`; without it the panel says so);
collisions (red), episodes of states that left physics (orange) and of thrust beyond actuator limits
(purple) marked on every view, processes the run lost (black, dashed) and the span not recorded (grey)
on the time axes, outages (stretches of stale or no reads) on the timeline; the title is the run's
verdict (metrics.json "verdict": its status and what is not ok). Frames: W is NED (x north, y east, z down) [m]; altitude h = -z.
Reads the directory with scripts/swarmsim_results.py. Needs Debian's python3-matplotlib and
python3-numpy. Exit codes: 0 done, 2 bad input (names the file), 3 matplotlib or numpy missing.
"""

import argparse
import os
import sys

EXIT_BAD_INPUT = 2
EXIT_MISSING_MODULE = 3

READ_COLOURS = ("#3a9d4a", "#e0a030", "#d9c030", "#d03030", "#9a9a9a")  # fresh held predicted zeroed none


def import_modules():
    try:
        import matplotlib
        import numpy  # noqa: F401  (swarmsim_results needs it)
    except ImportError as e:
        print(f"plot.py: {e.name} is not importable by {sys.executable}; install Debian's python3-matplotlib "
              "and python3-numpy and run with /usr/bin/python3", file=sys.stderr)
        sys.exit(EXIT_MISSING_MODULE)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import swarmsim_results
    return plt, swarmsim_results


LEFT_PHYSICS = ("flip", "non_finite_state", "ground_strike", "left_arena")  # the verdict's left_physics kinds
MARK_COLOURS = {"collision": "red", "left_physics": "orange", "actuator": "purple", "other": "goldenrod"}


def sanity_kind(event):
    """The mark of a sanity episode: left_physics, actuator (beyond actuator limits) or other."""
    kind = event.get("event")
    return "left_physics" if kind in LEFT_PHYSICS else "actuator" if kind == "beyond_actuator_limits" else "other"


def space_marks(run):
    """[(drone index, tick row, kind)] of every collision (both drones, at its closest) and sanity event."""
    index = {d: j for j, d in enumerate(run.ids)}
    row = lambda t: int(min(range(len(run.t)), key=lambda k: abs(run.t[k] - t)))
    marks = []
    for c in run.metrics.get("collisions", []):
        marks += [(index[i], row(c["t_min"]), "collision") for i in c["pair"] if i in index]
    for e in run.metrics.get("sanity", {}).get("events", []):
        if e.get("id") in index:
            marks.append((index[e["id"]], row(e["t"]), sanity_kind(e)))
    return marks


def time_marks(ax, run):
    for c in run.metrics.get("collisions", []):
        ax.axvspan(c["t"], max(c["t_min"], c["t"] + run.tick_s), color="red", alpha=0.25, lw=0)
    for e in run.metrics.get("sanity", {}).get("events", []):
        ax.axvspan(e["t"], e["t"] + e.get("ticks", 1) * run.tick_s, color=MARK_COLOURS[sanity_kind(e)], alpha=0.25, lw=0)
    v = run.verdict
    for p in v["lost"]:
        if p.get("t") is not None:
            ax.axvline(p["t"], color="black", ls="--", lw=1)
    if v["ticks_recorded"] < v["ticks_planned"] and len(run.t):  # what was never recorded
        ax.axvspan(run.t[-1] + run.tick_s, v["ticks_planned"] * run.tick_s, color="grey", alpha=0.2, lw=0)


def title(sr, run):
    """The figure's title: the run, its backend and its verdict, then what is not ok (at most 3 lines)."""
    v = run.verdict
    head = f"{run.name} ({run.metrics.get('backend', '')}): {v['status']}" + ("" if sr.is_safe(v) else ", NOT safe")
    reasons = v["reasons"][:3] + ([f"... {len(v['reasons']) - 3} more (metrics.json verdict)"] if len(v["reasons"]) > 3 else [])
    return "\n".join([head] + reasons)


def plot_run(plt, sr, run, out):
    import numpy as np
    pos = run.position()
    alt = -pos[..., 2]
    marks = space_marks(run)
    lanes = run.link_record.links if run.link_record else []
    fig = plt.figure(figsize=(15, 11 + 0.18 * max(0, len(lanes) - 4)))
    gs = fig.add_gridspec(3, 3, height_ratios=[1.25, 1, 0.35 + 0.06 * max(len(lanes), 1)])
    ax3 = fig.add_subplot(gs[0, 0], projection="3d")
    top = fig.add_subplot(gs[0, 1])
    side = fig.add_subplot(gs[0, 2])
    for j, drone in enumerate(run.ids):
        c = f"C{j % 10}"
        label = f"{run.kinds[j]} {drone}"
        if run.kinds[j] == "virtual":
            ax3.scatter([pos[0, j, 1]], [pos[0, j, 0]], [alt[0, j]], marker="*", s=120, color=c, label=label)
            top.plot(pos[0, j, 1], pos[0, j, 0], "*", color=c, ms=12)
            side.plot(pos[0, j, 0], alt[0, j], "*", color=c, ms=12)
            continue
        ax3.plot(pos[:, j, 1], pos[:, j, 0], alt[:, j], color=c, lw=1.2, label=label)
        top.plot(pos[:, j, 1], pos[:, j, 0], color=c, lw=1.2)
        side.plot(pos[:, j, 0], alt[:, j], color=c, lw=1.2)
        for ax, (a, b) in ((top, (pos[0, j, 1], pos[0, j, 0])), (side, (pos[0, j, 0], alt[0, j]))):
            ax.plot(a, b, "o", color=c, fillstyle="none", ms=8)
        top.plot(pos[-1, j, 1], pos[-1, j, 0], "s", color=c, ms=6)
        side.plot(pos[-1, j, 0], alt[-1, j], "s", color=c, ms=6)
    for j, k, kind in marks:
        style = dict(color="red", marker="x", s=90) if kind == "collision" else dict(color=MARK_COLOURS[kind], marker="^", s=60)
        ax3.scatter([pos[k, j, 1]], [pos[k, j, 0]], [alt[k, j]], zorder=5, **style)
        top.scatter([pos[k, j, 1]], [pos[k, j, 0]], zorder=5, **style)
        side.scatter([pos[k, j, 0]], [alt[k, j]], zorder=5, **style)
    ax3.set_xlabel("y east [m]")
    ax3.set_ylabel("x north [m]")
    ax3.set_zlabel("altitude [m]", labelpad=-2)
    ax3.set_title("3D (W, altitude up)")
    ax3.legend(loc="upper left", fontsize="x-small")
    top.set_xlabel("y (east) [m]")
    top.set_ylabel("x (north) [m]")
    top.set_aspect("equal", adjustable="datalim")
    top.set_title("top view (o start, s end)")
    side.set_xlabel("x (north) [m]")
    side.set_ylabel("altitude = -z [m]")
    side.set_aspect("equal", adjustable="datalim")
    side.set_title("side view, from the east")
    for ax in (top, side):
        ax.grid(True, alpha=0.3)
    top.scatter([], [], color="red", marker="x", label="collision (closest)")
    top.scatter([], [], color="orange", marker="^", label="left physics")
    top.scatter([], [], color="purple", marker="^", label="beyond actuator limits")
    top.legend(loc="best", fontsize="x-small")

    dist = fig.add_subplot(gs[1, 0:2])
    pairs, d = run.distances()
    if pairs:
        best = int(np.argmin(d.min(axis=0)))
        many = len(pairs) > 10
        for p, (i, j) in enumerate(pairs):
            if many and p != best:
                dist.plot(run.t, d[:, p], color="grey", lw=0.6, alpha=0.5)
            else:
                dist.plot(run.t, d[:, p], lw=1.5 if p == best else 1.0, label=f"d_{i},{j}")
        k = int(np.argmin(d[:, best]))
        dist.plot(run.t[k], d[k, best], "kv")
        dist.annotate(f"min d_{pairs[best][0]},{pairs[best][1]} = {d[k, best]:.4f} m at t = {run.t[k]:.3f} s",
                      (run.t[k], d[k, best]), textcoords="offset points", xytext=(10, 10), fontsize="small")
        if many:
            dist.plot([], [], color="grey", lw=0.6, label=f"the other {len(pairs) - 1} pairs")
    dist.axhline(run.collision_distance, color="red", ls="--", lw=1, label=f"2 r = {run.collision_distance:g} m")
    time_marks(dist, run)
    dist.set_ylim(bottom=0)
    dist.set_ylabel("d_ij [m]")
    dist.set_xlabel("t [s]")
    dist.grid(True, alpha=0.3)
    dist.legend(loc="best", fontsize="x-small")
    dist.set_title("inter-agent distances (red: collisions, orange: left physics, purple: beyond actuator limits)")

    pe = fig.add_subplot(gs[1, 2])
    if run.has("p_e_x"):
        e = np.linalg.norm(run.p_e(), axis=-1)
        for j in run.flying():
            pe.plot(run.t, e[:, j], color=f"C{j % 10}", lw=1, label=f"drone {run.ids[j]}")
        pe.legend(loc="best", fontsize="x-small")
    time_marks(pe, run)
    pe.set_xlabel("t [s]")
    pe.set_ylabel("|p_e| [m] (3.81a)")
    pe.grid(True, alpha=0.3)
    pe.set_title("position error per drone")

    tl = fig.add_subplot(gs[2, :])
    if run.link_record is None:
        tl.text(0.01, 0.5, "no per-tick link record (swarm run --link-record writes link_record.csv)",
                transform=tl.transAxes, va="center")
        tl.set_yticks([])
    else:
        rows = run.link_record.rows
        for n, link in enumerate(lanes):
            sel = np.nonzero((rows["from"] == link[0]) & (rows["to"] == link[1]))[0]
            spans = {}
            for i in sel:
                spans.setdefault(int(rows["read"][i]), []).append((rows["k"][i] * run.tick_s, rows["ticks"][i] * run.tick_s))
            for code, s in spans.items():
                tl.broken_barh(s, (n - 0.4, 0.8), color=READ_COLOURS[code], lw=0)
            for t0, t1 in run.link_record.outages(link, min_ticks=max(1, int(round(0.05 / run.tick_s)))):
                tl.annotate(f"{t1 - t0:.2f} s", ((t0 + t1) / 2, n), ha="center", va="center", fontsize="x-small")
        tl.set_yticks(range(len(lanes)))
        tl.set_yticklabels([f"{a}\u2192{b}" for a, b in lanes], fontsize="x-small")
        tl.set_ylim(-0.6, len(lanes) - 0.4)
        from matplotlib.patches import Patch
        tl.legend(handles=[Patch(color=READ_COLOURS[code], label=name) for code, name in enumerate(sr.READS)],
                  loc="upper right", fontsize="x-small", ncol=5)
    time_marks(tl, run)
    tl.set_xlim(run.t[0], run.t[-1] + run.tick_s)
    tl.set_xlabel("t [s]")
    tl.set_title("links: what each receiver read (outages of 50 ms or more labelled with their length)")
    fig.suptitle(title(sr, run))
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results_dir", metavar="RESULTS_DIR", help="a directory written by `swarm run`")
    parser.add_argument("--out", metavar="FILE", help="the PNG to write (default RESULTS_DIR/plots/run.png)")
    args = parser.parse_args(argv)
    plt, sr = import_modules()
    try:
        run = sr.load(args.results_dir)
    except sr.InputError as e:
        print(f"plot.py: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    out = args.out or os.path.join(args.results_dir, "plots", "run.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    print(plot_run(plt, sr, run, out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
