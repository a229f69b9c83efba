#!/usr/bin/python3
"""CTest driver: scripts/plot.py on the results of a 0.5 s run writes one PNG per figure.

    test_plot.py --swarm PATH --plot PATH

Checks that the files written are the figure set plot.py's docstring documents (positions-<id>.png
per flying drone, distances.png, topview.png), and that each PNG decodes (matplotlib's imread) to
the pixel size of its figure, is not blank, and shows the colours of its lines: drone and reference
in a positions plot, every pair and the collision band in distances.png, every drone in the top
view. Exits 77 (CTest SKIP_RETURN_CODE) when this interpreter has no matplotlib (python3-matplotlib).
"""

import argparse
import ast
import importlib.util
import os
import re
import subprocess
import sys
import tempfile

SKIP = 77

# Two flying drones and a virtual one: every figure kind, and the virtual drone in the pair plot.
SCENARIO = """\
name: plot-smoke
duration: 0.5
formation: {rho_f: [0, 0, -1.5]}
drones:
  - id: 1
    reference: [-0.5, 0, 0]
    start: {position: [0.3, -0.01, 0]}
  - id: 2
    reference: [0.5, 0, 0]
    start: {position: [-0.3, 0.01, 0]}
  - id: 3
    kind: virtual
    reference: [0, 1, 0]
"""
FLYING = (1, 2)
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
# (height, width) in pixels: plot.py's figsize [in] x its dpi 120.
PIXELS = {"positions": (840, 960), "distances": (600, 960), "topview": (840, 840)}
# matplotlib's default colour cycle as plot.py uses it; a colour counts as drawn with at least
# MIN_PIXELS pixels within COLOUR_TOL of it (a legend entry alone has fewer).
CYCLE = {"C0": (0x1f, 0x77, 0xb4), "C1": (0xff, 0x7f, 0x0e), "C2": (0x2c, 0xa0, 0x2c),
         "C3": (0xd6, 0x27, 0x28)}
BAND = (1.0, 0.85, 0.85)  # the collision band: red at alpha 0.15 over white
COLOURS = {  # figure kind -> [(what, colour)]
    "positions": [("the drone's position", "C0"), ("the reference (dashed)", "C3")],
    "distances": [("d_1,2", "C0"), ("d_1,3", "C1"), ("d_2,3", "C2"), ("the collision band", BAND)],
    "topview": [("drone 1's path", "C0"), ("drone 2's path", "C1"), ("virtual drone 3's star", "C2")],
}
MIN_PIXELS, COLOUR_TOL = 100, 0.02
MIN_COLOURS, MIN_INKED = 50, 0.02  # distinct colours; fraction of pixels that are not white


def documented_figures(plot_path, flying):
    """The PNG names plot.py's docstring lists, positions-<id>.png expanded for each flying id."""
    with open(plot_path, encoding="utf-8") as f:
        doc = ast.get_docstring(ast.parse(f.read())) or ""
    names = re.findall(r"^\s+(\S+\.png)\s", doc, re.MULTILINE)
    out = set()
    for name in names:
        out |= {name.replace("<id>", str(i)) for i in flying} if "<id>" in name else {name}
    return out


def check_image(results, path):
    """The PNG decodes to its figure's pixel size, is not blank and shows its lines' colours."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    import numpy

    kind = os.path.basename(path).split("-")[0].split(".")[0]
    if not check(results, kind in PIXELS and kind in COLOURS,
                 f"{path}: a figure kind test_plot.py has no size and colours for (add it)"):
        return
    try:
        image = matplotlib.image.imread(path)
    except Exception as e:  # noqa: BLE001 (any decoder error is the finding)
        check(results, False, f"{path}: does not decode as a PNG: {e}")
        return
    check(results, image.shape[:2] == PIXELS[kind],
          f"{path}: {image.shape[0]} x {image.shape[1]} pixels (height x width), expected "
          f"{PIXELS[kind][0]} x {PIXELS[kind][1]}")
    rgb = image[..., :3]
    colours = len(numpy.unique(rgb.reshape(-1, 3), axis=0))
    inked = float((rgb.min(axis=2) < 0.99).mean())
    check(results, colours >= MIN_COLOURS and inked >= MIN_INKED,
          f"{path}: looks blank: {colours} distinct colours, {inked:.1%} of the pixels not white "
          f"(expected at least {MIN_COLOURS} and {MIN_INKED:.0%})")
    for what, colour in COLOURS[kind]:
        rgb_ref = numpy.array([c / 255 for c in CYCLE[colour]] if colour in CYCLE else colour)
        n = int((numpy.abs(rgb - rgb_ref).max(axis=2) < COLOUR_TOL).sum())
        check(results, n >= MIN_PIXELS,
              f"{path}: {what} ({colour}) is not drawn: {n} pixels of its colour, expected at "
              f"least {MIN_PIXELS}")


def run(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    return proc.returncode, proc.stdout, proc.stderr


def check(results, condition, message):
    """Records one check: results holds (passed, message) of every check made."""
    results.append((bool(condition), message))
    return bool(condition)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--plot", required=True)
    args = parser.parse_args()
    if importlib.util.find_spec("matplotlib") is None:
        print(f"SKIPPED: {sys.executable} has no matplotlib (install python3-matplotlib)")
        return SKIP
    results = []
    with tempfile.TemporaryDirectory(prefix="swarmsim-plot-test-") as tmp:
        scenario = os.path.join(tmp, "plot-smoke.yaml")
        with open(scenario, "w", encoding="utf-8") as f:
            f.write(SCENARIO)
        results_dir = os.path.join(tmp, "results")
        rc, _, err = run([args.swarm, "run", scenario, "--out", results_dir, "--quiet"])
        if rc != 0:
            print(f"FAILED: swarm run exited {rc}: {err}")
            return 1

        expected = documented_figures(args.plot, FLYING)
        check(results, {"distances.png", "topview.png"} | {f"positions-{i}.png" for i in FLYING}
              <= expected, f"plot.py's docstring documents {sorted(expected)}: the positions, "
                           f"distances or topview figure is missing from it")
        out = os.path.join(tmp, "plots")
        rc, stdout, err = run([sys.executable, args.plot, results_dir, "--out", out])
        check(results, rc == 0, f"plot.py exited {rc}: {err}")
        printed = {os.path.basename(line) for line in stdout.splitlines() if line}
        check(results, printed == expected,
              f"plot.py printed {sorted(printed)}, its docstring documents {sorted(expected)}")
        written = set(os.listdir(out)) if os.path.isdir(out) else set()
        check(results, written == expected,
              f"plot.py wrote {sorted(written)} into {out}, its docstring documents {sorted(expected)}")
        for name in sorted(expected & written):
            path = os.path.join(out, name)
            with open(path, "rb") as f:
                head = f.read(len(PNG_MAGIC))
            if check(results, head == PNG_MAGIC, f"{path} is not a PNG (signature {head!r})"):
                check_image(results, path)

        # A results directory without trajectories.csv: exit 2, and the message names the file.
        os.remove(os.path.join(results_dir, "trajectories.csv"))
        rc, _, err = run([sys.executable, args.plot, results_dir, "--out", os.path.join(tmp, "none")])
        check(results, rc == 2, f"plot.py without trajectories.csv exited {rc}, expected 2")
        check(results, "trajectories.csv" in err, f"error does not name trajectories.csv: {err!r}")

    failed = [message for passed, message in results if not passed]
    for message in failed:
        print(f"FAILED: {message}")
    print(f"{len(results) - len(failed)} checks passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
