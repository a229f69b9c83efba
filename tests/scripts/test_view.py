#!/usr/bin/python3
"""CTest driver: `swarm view` pages opened in real headless Chromium (Debian's chromium,
chromium-driver, python3-selenium).

    test_view.py --swarm PATH --scenarios DIR --artefacts DIR

For the crossing without repulsion (scenarios/thesis/crossing-k5-0.yaml, 8 s: it collides), the 8-drone swap
(swap8-kavoid.yaml, 6 s) and the link outage (scenarios/faults/crossing-outage.yaml, with
--link-record) and the point masses' 2D swap (ch3-double-2d.yaml, 6 s), each page: loads from disk without a console error or warning, draws (every canvas
has ink), the drones it places on the top view lie where trajectories.csv puts them (read with
scripts/swarmsim_results.py, mapped through the view's scale), and moving the slider with the
keyboard moves them; the outage page's link timeline has the lane 1 -> 2 and shows the 2 s hole
(held) at its time. Screenshots go to DIR/view-<name>.png (the test's artefacts).
Then: a run whose scenario name would end or change the page's script (it starts, the title shows the
name), the crossing with every position NaN from t = 0.5 s (no drone placed, no distance drawn or
read as 0, "non-finite" in readout and summary), a 200 000-frame run drawn with --every 1, and the
three broken runs of checks.broken_runs (an agent lost, non-finite, flipped): the verdict band shows
metrics.json's status and each reason (and the recorded ticks when the run is not whole), and at 12
frames and the first and last non-finite one each drone is placed exactly when trajectories.csv has
it finite, the readout's closest distance is the finite pairs' minimum from trajectories.csv.
Exits 77 (CTest SKIP_RETURN_CODE) with the reason when Chromium, its driver or selenium are missing
or Chromium cannot start; with CI set (not 0/false) that is a failure instead.
"""

import argparse
import base64
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__))))
from checks import Checks, broken_runs, missing  # noqa: E402

RUNS = (  # name, scenario (relative to --scenarios), duration override, extra swarm run arguments
    ("crossing", "thesis/crossing-k5-0.yaml", 8.0, []),
    ("swap8", "thesis/swap8-kavoid.yaml", 6.0, []),
    ("outage", "faults/crossing-outage.yaml", None, ["--link-record"]),
    ("ch3-double-2d", "thesis/ch3-double-2d.yaml", 6.0, []),  # a point mass (docs/POINT_MASS.md)
)


def with_duration(src, dst, duration):
    with open(src, encoding="utf-8") as f:
        lines = f.read().splitlines()
    out = [f"duration: {duration}" if line.startswith("duration:") else line for line in lines]
    with open(dst, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


def start_browser():
    """(driver, None) or (None, why not)."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        return None, f"{sys.executable} has no selenium (install python3-selenium)"
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_path = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if not chromium:
        return None, "no chromium on PATH (install chromium)"
    if not os.path.exists(driver_path):
        return None, "no chromedriver (install chromium-driver)"
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1200,1250", "--allow-file-access-from-files"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        return webdriver.Chrome(service=Service(driver_path), options=opts), None
    except Exception as e:  # noqa: BLE001 (why it could not start is the message)
        return None, f"Chromium did not start: {str(e).splitlines()[0] if str(e) else type(e).__name__}"


INK = """
const out = {};
for (const c of document.querySelectorAll('canvas')) {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] < 240 || d[i + 1] < 240 || d[i + 2] < 240)) ++n;
  out[c.id] = n / (c.width * c.height);
}
return out;
"""


def check_page(check, driver, name, page, run_dir, artefacts):
    import swarmsim_results as sr
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    run = sr.load(run_dir)
    driver.get_log("browser")  # drained: what the previous page's pixel reads by this test made Chromium say
    driver.get("file://" + os.path.abspath(page))
    ready = driver.execute_script("return !!(window.swarmView && window.swarmView.ready)")
    check(ready, f"{name}: the page did not start (window.swarmView.ready)")
    logs = [e for e in driver.get_log("browser") if e.get("level") in ("SEVERE", "WARNING")]
    check(not logs, f"{name}: console errors or warnings: {logs}")
    if not ready:
        return
    ink = driver.execute_script(INK)
    for canvas in ("view3d", "top", "side", "dist", "pe", "links"):
        check(ink.get(canvas, 0) > 0.002, f"{name}: canvas {canvas} looks blank ({ink.get(canvas, 0):.4f} inked)")
    frames = driver.execute_script("return window.swarmView.frames")
    check(frames == len(run.t), f"{name}: the page has {frames} frames, trajectories.csv {len(run.t)} ticks")

    # The top view at frame 0 places each drone at (y, x) through one scale and offset: fit them from two
    # drones, check every other one (the view's own scale is not read from the page).
    def screen():
        return driver.execute_script("return window.swarmView.screen().top")
    pos = run.position()
    first = screen()
    # keyboard: focus the slider, End goes to the last frame, Home back.
    slider = driver.find_element(By.ID, "slider")
    slider.send_keys(Keys.END)
    last_frame = driver.execute_script("return window.swarmView.frame()")
    check(last_frame == frames - 1, f"{name}: End on the slider went to frame {last_frame}, not {frames - 1}")
    last = screen()
    moved = max(abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(first, last))
    check(moved > 20, f"{name}: moving the slider moved no drone on the top view (at most {moved:.1f} px)")
    for k, s in ((0, first), (frames - 1, last)):
        sx = [(pos[k, j, 1], p[0]) for j, p in enumerate(s)]
        sy = [(pos[k, j, 0], p[1]) for j, p in enumerate(s)]
        (a0, p0), (a1, p1) = sx[0], max(sx, key=lambda q: abs(q[0] - sx[0][0]))
        if abs(a1 - a0) > 0.05:
            scale = (p1 - p0) / (a1 - a0)
            bad = [j for j, (a, p) in enumerate(sx) if abs(p0 + (a - a0) * scale - p) > 1.5]
            check(not bad, f"{name}: frame {k}: top view x pixels of drones {bad} not at their y from trajectories.csv")
            bad = [j for j, (a, p) in enumerate(sy) if abs(sy[0][1] - (a - sy[0][0]) * scale - p) > 1.5]
            check(not bad, f"{name}: frame {k}: top view y pixels of drones {bad} not at their x from trajectories.csv")
    slider.send_keys(Keys.HOME)
    check(driver.execute_script("return window.swarmView.frame()") == 0, f"{name}: Home did not go back to frame 0")

    if run.link_record is not None:
        lanes = driver.execute_script("return window.swarmView.lanes()")
        keys = [lane["key"] for lane in lanes]
        check(keys == [f"{a}\u2192{b}" for a, b in run.link_record.links] or
              sorted(keys) == sorted(f"{a}\u2192{b}" for a, b in run.link_record.links),
              f"{name}: link lanes {keys}, link_record.csv has {run.link_record.links}")
    if name == "outage":
        outages = run.link_record.outages((1, 2), min_ticks=10)
        check(len(outages) == 1 and abs(outages[0][0] - 3.0) < 1e-9 and abs(outages[0][1] - 5.0) < 1e-9,
              f"{name}: link 1 -> 2 outages from link_record.csv {outages}, expected one over [3, 5) s")
        # The held colour over the hole, fresh colour either side, on the lane of 1 -> 2.
        colours = driver.execute_script("""
          const c = document.getElementById('links'), g = c.getContext('2d');
          const keys = window.swarmView.lanes().map(l => l.key), n = keys.indexOf('1\u21922');
          const L = 44, R = 8, W = c.width, T0 = 18, laneH = 16;
          const t0 = window.swarmView.t0, t1 = window.swarmView.t1;
          const at = (t) => { const x = Math.round(L + (t - t0) / (t1 - t0) * (W - L - R));
                              return Array.from(g.getImageData(x, T0 + n * laneH + laneH / 2, 1, 1).data.slice(0, 3)); };
          return { lane: n, before: at(2.0), hole: at(4.0), after: at(6.0) };""")
        check(colours["lane"] >= 0, f"{name}: no lane 1 -> 2 on the timeline")
        check(colours["hole"] == [0xe0, 0xa0, 0x30], f"{name}: lane 1 -> 2 at t = 4 s is {colours['hole']}, not held")
        check(colours["before"] == [0x3a, 0x9d, 0x4a] and colours["after"] == [0x3a, 0x9d, 0x4a],
              f"{name}: lane 1 -> 2 at t = 2 s / 6 s is {colours['before']} / {colours['after']}, not fresh")
        driver.execute_script("window.swarmView.setFrame(window.swarmView.frameAt(4.0))")
    else:  # the first collision at its closest, else the middle of the run
        cols = run.metrics.get("collisions", [])
        t = cols[0]["t_min"] if cols else run.t[len(run.t) // 2]
        driver.execute_script(f"window.swarmView.setFrame(window.swarmView.frameAt({t}))")
    if run.metrics.get("collisions"):  # collisions are marked: red rings in the views (pixels of #d00)
        red = driver.execute_script("""
          const c = document.getElementById('top'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          let n = 0; for (let i = 0; i < d.length; i += 4) if (d[i] === 0xdd && d[i + 1] === 0 && d[i + 2] === 0) ++n; return n;""")
        check(red > 10, f"{name}: {len(run.metrics['collisions'])} collision(s) but no red mark on the top view ({red} pixels)")
    shot = os.path.join(artefacts, f"view-{name}.png")
    png = driver.execute_cdp_cmd("Page.captureScreenshot", {"captureBeyondViewport": True,
                                                             "clip": {"x": 0, "y": 0, "width": 1200, "height": 1250, "scale": 1}})
    with open(shot, "wb") as f:
        f.write(base64.b64decode(png["data"]))
    print(f"screenshot: {shot}")


def load_page(check, driver, name, page):
    """Opens the page; True when it started without a console error or warning."""
    driver.get_log("browser")
    driver.get("file://" + os.path.abspath(page))
    ready = driver.execute_script("return !!(window.swarmView && window.swarmView.ready)")
    check(ready, f"{name}: the page did not start (window.swarmView.ready)")
    logs = [e for e in driver.get_log("browser") if e.get("level") in ("SEVERE", "WARNING")]
    check(not logs, f"{name}: console errors or warnings: {logs}")
    return ready and not logs


def view(check, swarm, name, run_dir, page, extra=()):
    proc = subprocess.run([swarm, "view", run_dir, "--out", page, *extra], capture_output=True, text=True, check=False)
    return check(proc.returncode == 0 and os.path.isfile(page), f"{name}: swarm view exited {proc.returncode}: {proc.stderr}")


def edit_json(path, edit):
    with open(path, encoding="utf-8") as f:
        m = json.load(f)
    edit(m)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(m, f, ensure_ascii=False)


def check_escaping(check, driver, swarm, base, tmp):
    """Strings of the run that would end or change the page's <script> are shown as text."""
    name = "x</script> & <b>&amp;</b> \u2028\u2029 <!--<script>"  # <!--<script> unclosed: the script would run on
    run_dir = os.path.join(tmp, "escaping")
    shutil.copytree(base, run_dir)
    edit_json(os.path.join(run_dir, "metrics.json"), lambda m: m.update(scenario=name))
    page = os.path.join(tmp, "escaping.html")
    if not view(check, swarm, "escaping", run_dir, page):
        return
    with open(page, encoding="utf-8") as f:
        text = f.read()
    data = text[text.index('<script id="swarm-data"'):]
    data = data[data.index(">") + 1:data.index("</script>")]
    check(not any(c in data for c in "<>&\u2028\u2029"), "escaping: <, >, &, U+2028 or U+2029 left in the embedded JSON")
    if load_page(check, driver, "escaping", page):
        title = driver.execute_script("return document.getElementById('title').textContent")
        check(title == f"swarm view: {name} (inproc)", f"escaping: the title reads {title!r}")


def with_non_finite(run_dir, t_from):
    """trajectories.csv with every drone's position NaN from t_from on (a run that went non-finite)."""
    path = os.path.join(run_dir, "trajectories.csv")
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    head = lines[0].split(",")
    cols = [head.index(c) for c in ("x", "y", "z")]
    out = [lines[0]]
    for line in lines[1:]:
        f = line.split(",")
        if float(f[head.index("t")]) >= t_from - 1e-9:
            for c in cols:
                f[c] = "nan"
        out.append(",".join(f))
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


def pair_colour_in_column(driver, t):
    """Pixels of the first pair's colour (#1f77b4) in the d_ij plot's column at time t."""
    return driver.execute_script(f"""
      const c = document.getElementById('dist'), g = c.getContext('2d'), L = 44, R = 8;
      const x = Math.round(L + ({t} - window.swarmView.t0) / (window.swarmView.t1 - window.swarmView.t0) * (c.width - L - R));
      let n = 0;
      for (let dx = -1; dx <= 1; ++dx) {{
        const d = g.getImageData(x + dx, 0, 1, c.height).data;
        for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 0x1f) < 40 && Math.abs(d[i + 1] - 0x77) < 40 && Math.abs(d[i + 2] - 0xb4) < 40) ++n;
      }}
      return n;""")


def check_non_finite(check, driver, swarm, base, tmp):
    """Positions NaN from t = 0.5 s on: no drone drawn, no distance read as 0, the readout says non-finite."""
    run_dir = os.path.join(tmp, "non-finite")
    shutil.copytree(base, run_dir)
    with_non_finite(run_dir, 0.5)
    page = os.path.join(tmp, "non-finite.html")
    if not view(check, swarm, "non-finite", run_dir, page) or not load_page(check, driver, "non-finite", page):
        return
    driver.execute_script("window.swarmView.setFrame(window.swarmView.frameAt(0.8))")
    readout = driver.execute_script("return document.getElementById('readout').textContent")
    check("non-finite" in readout and "0.0000 m" not in readout and "drone 1 (since t = 0.500 s)" in readout,
          f"non-finite: at t = 0.8 s the readout says {readout!r}")
    top = driver.execute_script("return window.swarmView.screen().top")
    check(top == [None, None], f"non-finite: at t = 0.8 s the top view places the drones at {top}")
    summary = driver.execute_script("return document.getElementById('summary').textContent")
    check("non-finite positions: drone 1 from t = 0.500 s" in summary, f"non-finite: the summary says {summary!r}")
    check(pair_colour_in_column(driver, 0.8) == 0, "non-finite: d_12 is drawn at t = 0.8 s (a value for a NaN distance)")
    check(pair_colour_in_column(driver, 0.25) > 0, "non-finite: d_12 is not drawn at t = 0.25 s, where it is finite")
    driver.execute_script("window.swarmView.setFrame(window.swarmView.frameAt(0.25))")
    readout = driver.execute_script("return document.getElementById('readout').textContent")
    check("closest now: d_1,2 = " in readout and "non-finite position now" not in readout,
          f"non-finite: at t = 0.25 s the readout says {readout!r}")
    top = driver.execute_script("return window.swarmView.screen().top")
    check(all(p is not None for p in top), f"non-finite: at t = 0.25 s the top view places the drones at {top}")


def check_long_run(check, driver, swarm, base, tmp, frames=200_000):
    """A 200 000-frame run drawn with --every 1: the page starts and draws every frame."""
    run_dir = os.path.join(tmp, "long")
    os.makedirs(run_dir)
    shutil.copy(os.path.join(base, "scenario.yaml"), run_dir)
    with open(os.path.join(run_dir, "trajectories.csv"), "w", encoding="utf-8") as f:
        f.write("t,id,x,y,z,p_e_x,p_e_y,p_e_z\n")
        for k in range(frames):
            t = k * 0.005
            a = 2 * math.pi * k / frames
            f.write(f"{t:.3f},1,{math.cos(a):.4f},{math.sin(a):.4f},-1.5,0.01,0,0\n"
                    f"{t:.3f},2,{-math.cos(a):.4f},{-math.sin(a):.4f},-1.5,0.02,0,0\n")
    with open(os.path.join(base, "metrics.json"), encoding="utf-8") as f:
        m = json.load(f)
    m.update(ticks=frames, collisions=[], min_distance={"pair": [1, 2], "value": 2.0, "t": 0.0})
    m["sanity"]["events"] = []
    with open(os.path.join(run_dir, "metrics.json"), "w", encoding="utf-8") as f:
        json.dump(m, f)
    page = os.path.join(tmp, "long.html")
    if not view(check, swarm, "long", run_dir, page, ["--every", "1"]) or not load_page(check, driver, "long", page):
        return
    n = driver.execute_script("return window.swarmView.frames")
    check(n == frames, f"long: the page has {n} frames, expected {frames}")
    ink = driver.execute_script(INK)
    for canvas in ("view3d", "top", "side", "dist", "pe"):
        check(ink.get(canvas, 0) > 0.002, f"long: canvas {canvas} looks blank ({ink.get(canvas, 0):.4f} inked)")
    driver.execute_script(f"window.swarmView.setFrame({frames // 4})")
    readout = driver.execute_script("return document.getElementById('readout').textContent")
    check("closest now: d_1,2 = 2.0000 m" in readout, f"long: at a quarter the readout says {readout!r}")


def check_verdicts(check, driver, swarm, tmp):
    """The three broken runs (checks.broken_runs: an agent lost, non-finite, flipped): each page shows its
    verdict's status and every reason, and no drone is placed or distance read where a position is not finite."""
    import numpy as np
    import swarmsim_results as sr
    try:
        os.makedirs(os.path.join(tmp, "broken"), exist_ok=True)
        runs = broken_runs(swarm, os.path.join(tmp, "broken"))
    except RuntimeError as e:
        check(False, f"broken runs: {e}")
        return
    for name, run_dir in runs.items():
        run = sr.load(run_dir)
        v = run.metrics["verdict"]
        page = os.path.join(tmp, f"broken-{name}.html")
        if not view(check, swarm, name, run_dir, page) or not load_page(check, driver, name, page):
            continue
        band = driver.execute_script("""const e = document.getElementById('verdict');
          return { cls: e.className, head: e.querySelector('b').textContent,
                   reasons: Array.from(e.querySelectorAll('li')).map((li) => li.textContent), text: e.textContent };""")
        check(v["status"] != "ok" and band["head"] == f"verdict: {v['status']}" and band["cls"] == "bad",
              f"{name}: the verdict band says {band['head']!r} ({band['cls']}), metrics.json's status is {v['status']!r}")
        check(band["reasons"] == v["reasons"] and v["reasons"], f"{name}: the band lists {band['reasons']}, the verdict {v['reasons']}")
        if v["ticks_recorded"] < v["ticks_planned"]:
            want = f"recorded {v['ticks_recorded']} of {v['ticks_planned']} ticks"
            check(want in band["text"], f"{name}: the band does not say {want!r}: {band['text']!r}")
        if v["lost"]:
            want = "lost: " + ", ".join(l["who"] + ("" if l["id"] is None else f" {l['id']}") for l in v["lost"])
            check(want in band["text"], f"{name}: the band does not say {want!r}: {band['text']!r}")
        pos = run.position()
        finite = np.isfinite(pos).all(axis=2)  # (T, N)
        with np.errstate(invalid="ignore"):  # inf - inf of a drone gone non-finite
            pairs, d = run.distances()
        frames = driver.execute_script("return window.swarmView.frames")
        check(frames == len(run.t), f"{name}: {frames} frames, trajectories.csv {len(run.t)} ticks")
        bad_frames = [k for k in range(len(run.t)) if not finite[k].all()]
        if name == "non-finite":
            check(bad_frames, f"{name}: no position of the run is non-finite (the broken run is not broken)")
        sample = sorted(set(np.linspace(0, len(run.t) - 1, 12).astype(int).tolist() + bad_frames[:1] + bad_frames[-1:]))
        for k in sample:
            driver.execute_script(f"window.swarmView.setFrame({k})")
            top = driver.execute_script("return window.swarmView.screen().top")
            placed = [p is not None for p in top]
            check(placed == finite[k].tolist(), f"{name}: frame {k}: drones placed {placed}, finite in trajectories.csv {finite[k].tolist()}")
            readout = driver.execute_script("return document.getElementById('readout').textContent")
            for lost in v["lost"]:
                if lost["who"] == "agent" and lost["t"] is not None and run.t[k] > lost["t"]:
                    check(f"agent {lost['id']} lost at t = {lost['t']:.3f} s" in readout,
                          f"{name}: frame {k} (t = {run.t[k]} s): the readout does not say agent {lost['id']} is lost: {readout!r}")
            if not finite[k].all():
                check("non-finite position now" in readout, f"{name}: frame {k}: a non-finite position is not said: {readout!r}")
            fin = d[k][np.isfinite(d[k])]
            if len(pairs) and len(fin):
                m = re.search(r"closest now: d_\d+,\d+ = ([0-9.]+) m", readout)  # from positions rounded to 0.1 mm
                check(m and abs(float(m.group(1)) - fin.min()) < 5e-4,
                      f"{name}: frame {k}: closest {fin.min():.4f} m, the readout says {readout!r}")
            elif len(pairs):
                check("closest now: none" in readout, f"{name}: frame {k}: no finite pair, the readout says {readout!r}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--swarm", required=True)
    parser.add_argument("--scenarios", required=True)
    parser.add_argument("--artefacts", required=True)
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
    try:
        import numpy  # noqa: F401
    except ImportError:
        return missing(f"{sys.executable} has no numpy (install python3-numpy)")
    driver, why = start_browser()
    if driver is None:
        return missing(why)
    check = Checks("swarm view: ")
    os.makedirs(args.artefacts, exist_ok=True)
    try:
        with tempfile.TemporaryDirectory(prefix="swarmsim-view-test-") as tmp:
            for name, rel, duration, extra in RUNS:
                scenario = os.path.join(args.scenarios, rel)
                if duration is not None:
                    scenario_copy = os.path.join(tmp, f"{name}.yaml")
                    with_duration(scenario, scenario_copy, duration)
                    scenario = scenario_copy
                run_dir = os.path.join(tmp, name)
                proc = subprocess.run([args.swarm, "run", scenario, "--out", run_dir, "--quiet"] + extra,
                                      capture_output=True, text=True, check=False)
                if not check(proc.returncode == 0, f"{name}: swarm run exited {proc.returncode}: {proc.stderr}"):
                    continue
                page = os.path.join(tmp, f"{name}.html")
                proc = subprocess.run([args.swarm, "view", run_dir, "--out", page], capture_output=True, text=True, check=False)
                if not check(proc.returncode == 0 and os.path.isfile(page), f"{name}: swarm view exited {proc.returncode}: {proc.stderr}"):
                    continue
                with open(page, encoding="utf-8") as f:
                    text = f.read()
                check("http://" not in text and "https://" not in text and "<script src" not in text,
                      f"{name}: the page refers to something outside itself")
                check_page(check, driver, name, page, run_dir, args.artefacts)
            base = os.path.join(tmp, "crossing")
            if os.path.isdir(base):
                check_escaping(check, driver, args.swarm, base, tmp)
                check_non_finite(check, driver, args.swarm, base, tmp)
                check_long_run(check, driver, args.swarm, base, tmp)
            check_verdicts(check, driver, args.swarm, tmp)
            # A directory that is not a results directory: exit 2, naming the file.
            proc = subprocess.run([args.swarm, "view", tmp], capture_output=True, text=True, check=False)
            check(proc.returncode == 2 and "metrics.json" in proc.stderr,
                  f"swarm view of a non-results directory exited {proc.returncode}: {proc.stderr!r}")
    finally:
        driver.quit()
    return check.report()


if __name__ == "__main__":
    sys.exit(main())
