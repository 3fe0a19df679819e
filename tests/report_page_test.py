#!/usr/bin/env python3
"""Browser tests of the report page (docs/report-page.md), in headless Chromium.

  report_page_test.py CASE FLYPATH DATA_DIR OUTPUT_DIR

CASE is `compare` (a 3-mode compare of tests/data/compare_tiny.yaml, opened at
#frame=5&modes=squad,euler), `render` (tests/data/render/tiny.yaml, frames 0-4
of 10) or `no-render` (compare --no-render). The expected frame times come from
`flypath sample`, the expected files from OUTDIR, never from the page. Exits 77
(skipped) without chromium, or without povray for the cases that render.
"""

import csv
import io
import os
import shutil
import subprocess
import sys
import time
import urllib.parse
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_browser  # noqa: E402

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def close(a, b, tolerance=1e-6):
    return a is not None and b is not None and abs(a - b) <= tolerance


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("exit %d: %s\n%s%s" % (result.returncode, " ".join(command), result.stdout,
                                       result.stderr))
    return result.stdout


def frame_times(flypath, path_file):
    """frame -> time, from `flypath sample`."""
    rows = csv.DictReader(io.StringIO(run([flypath, "sample", path_file])))
    return {int(r["frame"]): float(r["time"]) for r in rows}


def file_of(url):
    """The local file a file:// URL names."""
    return os.path.realpath(urllib.request.url2pathname(urllib.parse.urlparse(url).path))


def frame_number(file):
    """frame_0005.png -> 5."""
    name = os.path.basename(file)
    return int(name[len("frame_"):-len(".png")]) if name.startswith("frame_") else None


PAGE_STATE = """(() => {
  const rect = (e) => { const r = e.getBoundingClientRect();
    return {left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width}; };
  return {
    frame: document.documentElement.dataset.frame,
    hash: location.hash,
    label: document.getElementById('frame-label').textContent,
    images: [...document.images].map((i) => ({src: i.src, complete: i.complete, hidden: i.hidden,
      width: i.naturalWidth, height: i.naturalHeight})),
    panels: [...document.querySelectorAll('#frames figure')].map((f) => ({
      mode: f.dataset.mode, kind: f.classList.contains('heatmap') ? 'heatmap' : 'frame',
      src: f.querySelector('img').src, imageHidden: f.querySelector('img').hidden,
      missingShown: !f.querySelector('.missing').hidden, rect: rect(f)})),
    plots: [...document.querySelectorAll('svg[data-t-min]')].map((s) => ({
      tMin: +s.dataset.tMin, tMax: +s.dataset.tMax, xLeft: +s.dataset.xLeft,
      xRight: +s.dataset.xRight, viewWidth: s.viewBox.baseVal.width, rect: rect(s),
      cursor: +s.querySelector('.cursor').getAttribute('x1'),
      keys: [...s.querySelectorAll('.keys line')].map((l) => +l.dataset.time),
      curves: [...s.querySelectorAll('.curve')].map((c) => c.dataset.mode)})),
    clearance: [...document.querySelectorAll('#clearance-plot .curve, #clearance-plot .dot')]
      .map((c) => ({mode: c.dataset.mode,
                    points: c.tagName === 'circle' ? 1 : c.getAttribute('points').split(' ').length})),
    mapTooClose: document.querySelectorAll('#map .too-close line').length,
    mapCamera: !!document.querySelector('#map .camera'),
    mapArrows: [...document.querySelectorAll('#map .direction')].map((l) => l.dataset.mode),
    summaryRows: document.querySelectorAll('#summary tbody tr').length,
    pathText: document.getElementById('path-text').textContent,
    checkText: document.getElementById('check-text').textContent,
    links: [...document.querySelectorAll('#links a')].map((a) => a.href),
    note: document.getElementById('frames-note').hidden ? '' :
          document.getElementById('frames-note').textContent,
    scrollWidth: document.scrollingElement.scrollWidth, innerWidth: window.innerWidth,
  };
})()"""

READY = ("document.documentElement.dataset.ready === 'true' && "
         "[...document.images].every((i) => i.hidden || i.complete)")


def check_page_basics(state, browser, path_file):
    check(browser.errors() == [], "no console errors, exceptions or failed loads: %s" %
          browser.errors())
    broken = [i["src"] for i in state["images"]
              if not i["hidden"] and (not i["complete"] or i["width"] == 0)]
    check(broken == [], "every image shown has loaded: broken %s" % broken)
    with open(path_file, encoding="utf-8") as f:
        check(state["pathText"] == f.read(), "the path file's text is shown as written")
    check("valid" in state["checkText"] and "peak angular speed" in state["checkText"],
          "check's output is shown")
    check(state["mapCamera"], "the map marks the camera")
    check(state["scrollWidth"] <= state["innerWidth"],
          "no horizontal scrolling (%d <= %d)" % (state["scrollWidth"], state["innerWidth"]))


def check_cursor(state, times, frame):
    """Each plot's time axis spans the frames and its cursor sits at the frame's time."""
    t, t_first, t_last = times[frame], times[min(times)], times[max(times)]
    for plot in state["plots"]:
        check(close(plot["tMin"], t_first) and close(plot["tMax"], t_last),
              "plot axis from %g to %g s (page: %g to %g)" % (t_first, t_last, plot["tMin"],
                                                            plot["tMax"]))
        expected = plot["xLeft"] + (t - t_first) / (t_last - t_first) * (
            plot["xRight"] - plot["xLeft"])
        check(close(plot["cursor"], expected, 1e-3),
              "cursor at t = %g s: x %.3f (expected %.3f)" % (t, plot["cursor"], expected))


def check_row(panels):
    """The panels stand in one row, left to right, without overlapping."""
    tops = {round(p["rect"]["top"]) for p in panels}
    check(len(tops) == 1, "panels side by side (tops %s)" % sorted(tops))
    for a, b in zip(panels, panels[1:]):
        check(a["rect"]["right"] <= b["rect"]["left"],
              "%s %s left of %s %s" % (a["mode"], a["kind"], b["mode"], b["kind"]))
    check(all(p["rect"]["width"] >= 200 for p in panels), "panels at least 200 px wide")


def plot_point(plot, t, times):
    """Where time t is on screen in `plot`."""
    t_first, t_last = times[min(times)], times[max(times)]
    x = plot["xLeft"] + (t - t_first) / (t_last - t_first) * (plot["xRight"] - plot["xLeft"])
    scale = plot["rect"]["width"] / plot["viewWidth"]
    return plot["rect"]["left"] + x * scale, (plot["rect"]["top"] + plot["rect"]["bottom"]) / 2


def case_compare(browser, flypath, data, out):
    path_file = os.path.join(data, "compare_tiny.yaml")
    outdir = os.path.join(out, "compare")
    shutil.rmtree(outdir, ignore_errors=True)
    run([flypath, "compare", path_file, "--modes", "squad,euler,slerp", "-o", outdir, "--no-mp4"])
    times = frame_times(flypath, path_file)
    page = os.path.join(outdir, "report", "index.html")
    frame = 5
    browser.open("file://%s#frame=%d&modes=squad,euler" % (urllib.parse.quote(page), frame),
                 READY)
    state = browser.evaluate(PAGE_STATE)
    check(state["frame"] == str(frame), "the fragment selects frame %d (%s)" % (frame,
                                                                            state["frame"]))
    check_page_basics(state, browser, path_file)
    shown = [(p["kind"], p["mode"]) for p in state["panels"]]
    check(shown == [("frame", "squad"), ("frame", "euler"), ("heatmap", "euler")],
          "modes=squad,euler shows squad, euler and euler's heat map: %s" % shown)
    expected = [os.path.join(outdir, "squad", "frames"), os.path.join(outdir, "euler", "frames"),
                os.path.join(outdir, "heatmaps", "euler")]
    for panel, folder in zip(state["panels"], expected):
        file = file_of(panel["src"])
        check(os.path.dirname(file) == os.path.realpath(folder) and
              frame_number(file) == frame and os.path.isfile(file),
              "%s %s shows %s" % (panel["mode"], panel["kind"], file))
    for image in state["images"]:
        check((image["width"], image["height"]) == (32, 24),
              "%s is the path's 32x24" % image["src"])
    check(len(state["plots"]) == 2, "angular speed and deviation plots")
    check(state["plots"][0]["curves"] == ["squad", "euler", "slerp"] and
          state["plots"][1]["curves"] == ["euler", "slerp"], "a curve per mode")
    check(all(p["keys"] == [0.0, 2.0] for p in state["plots"]), "key times 0 and 2 s marked")
    check_cursor(state, times, frame)
    check(state["mapArrows"] == ["squad", "euler"], "the map shows the shown modes' directions")
    check(state["summaryRows"] == 3, "the summary table has a row per mode")
    links = [os.path.basename(file_of(link)) for link in state["links"]]
    check("compare.gif" in links and all(os.path.exists(file_of(l)) for l in state["links"]),
          "links to the GIF and other files that exist: %s" % links)
    check_row(state["panels"])
    plots_top = min(p["rect"]["top"] for p in state["plots"])
    check(plots_top >= max(p["rect"]["bottom"] for p in state["panels"]),
          "plots below the frames")
    browser.screenshot(os.path.join(out, "compare.png"))

    # The right arrow steps to the next frame, and the fragment follows.
    browser.key("ArrowRight", "ArrowRight", 39)
    browser.wait_until(READY)
    state = browser.evaluate(PAGE_STATE)
    check(state["frame"] == "6" and frame_number(file_of(state["panels"][0]["src"])) == 6,
          "the right arrow shows frame 6")
    check(state["hash"] == "#frame=6&modes=squad,euler", "the fragment follows: %s" % state["hash"])
    # A click on a plot jumps to the frame at that time.
    x, y = plot_point(state["plots"][0], times[2], times)
    browser.click(x, y)
    browser.wait_until(READY)
    state = browser.evaluate(PAGE_STATE)
    check(state["frame"] == "2", "a click on the plot at %g s shows frame 2 (%s)" % (
        times[2], state["frame"]))
    check_cursor(state, times, 2)
    # The space bar plays (the frame moves on by itself) and pauses (it stays,
    # and the fragment names it).
    browser.key(" ", "Space", 32)
    browser.wait_until("document.documentElement.dataset.frame !== '2'")
    browser.key(" ", "Space", 32)
    paused = browser.evaluate("document.documentElement.dataset.frame")
    time.sleep(0.6)  # more than two frames at 4 fps
    state = browser.evaluate(PAGE_STATE)
    check(state["frame"] == paused and state["hash"] == "#frame=%s&modes=squad,euler" % paused,
          "play, then pause at frame %s (%s, %s)" % (paused, state["frame"], state["hash"]))
    check(browser.errors() == [], "still no console errors: %s" % browser.errors())


def case_render(browser, flypath, data, out):
    path_file = os.path.join(data, "render", "tiny.yaml")
    outdir = os.path.join(out, "render")
    shutil.rmtree(outdir, ignore_errors=True)
    run([flypath, "render", path_file, "-o", outdir, "--frames", "0-4", "--no-assemble",
         "--progress", "none"])
    times = frame_times(flypath, path_file)
    page = os.path.join(outdir, "index.html")
    browser.open("file://%s#frame=3" % urllib.parse.quote(page), READY)
    state = browser.evaluate(PAGE_STATE)
    check_page_basics(state, browser, path_file)
    check([p["mode"] for p in state["panels"]] == ["squad"], "one panel: the path's mode")
    file = file_of(state["panels"][0]["src"])
    check(os.path.dirname(file) == os.path.realpath(os.path.join(outdir, "frames")) and
          frame_number(file) == 3, "frame 3 shows %s" % file)
    check(state["images"][0]["width"] == 64, "the frame is the path's 64 px wide")
    check(len(state["plots"]) == 1, "one plot (angular speed), no deviation for one mode")
    check_cursor(state, times, 3)
    # A new fragment moves the page (hashchange) to frame 7, which was not
    # rendered: a placeholder, no broken image.
    browser.evaluate("location.hash = '#frame=7'")
    browser.wait_until("document.documentElement.dataset.frame === '7' && " + READY)
    state = browser.evaluate(PAGE_STATE)
    check(state["panels"][0]["imageHidden"] and state["panels"][0]["missingShown"],
          "frame 7 (not rendered) shows 'not rendered'")
    check(browser.errors() == [], "no console errors: %s" % browser.errors())
    # --no-report: no page.
    quiet = os.path.join(out, "render-no-report")
    shutil.rmtree(quiet, ignore_errors=True)
    run([flypath, "render", path_file, "-o", quiet, "--frames", "0", "--no-assemble",
         "--progress", "none", "--no-report"])
    check(os.path.isfile(os.path.join(quiet, "frames", "frame_0000.png")) and
          not os.path.exists(os.path.join(quiet, "index.html")) and
          not os.path.exists(os.path.join(quiet, "report")), "--no-report writes no page")


def case_clearance(browser, flypath, data, out):
    """render --clearance: the curve on the page, one point per probe, the limit, the CSV."""
    gallery = os.path.join(data, "..", "..", "scenes", "gallery.pov")
    outdir = os.path.join(out, "clearance")
    shutil.rmtree(outdir, ignore_errors=True)
    os.makedirs(outdir)
    # Straight through the east wall (x from 6 to 6.3) of the gallery: clear, close,
    # inside, and out beyond it.
    path_file = os.path.join(outdir, "through.yaml")
    with open(path_file, "w", encoding="utf-8") as f:
        f.write("fps: 4\nsize: [32, 24]\nscene: %s\n"
                "interpolation: {position: linear, orientation: slerp}\nkeys:\n"
                "  - {time: 0, position: [4, 1.5, -4], quaternion: [1, 0, 0, 0]}\n"
                "  - {time: 2, position: [8, 1.5, -4], quaternion: [1, 0, 0, 0]}\n" % gallery)
    result = subprocess.run([flypath, "render", path_file, "-o", os.path.join(outdir, "out"),
                             "--frames", "0-2", "--no-assemble", "--progress", "none",
                             "--clearance", "0.1", "--clearance-steps", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    check(result.returncode == 0, "render --clearance renders (exit %d): %s" %
          (result.returncode, result.stderr))
    check("clearance below 0.1" in result.stdout and "inside an object" in result.stdout,
          "the run through the wall is reported before the frames: %s" % result.stdout)
    csv_file = os.path.join(outdir, "out", "report", "clearance.csv")
    with open(csv_file, encoding="utf-8") as f:
        rows = f.read().splitlines()
    check(rows[0] == "frame,time,distance,inside" and len(rows) == 1 + 9 + 8,
          "clearance.csv: the header and 17 points (9 frames, 1 between each): %d rows" %
          len(rows))
    page = os.path.join(outdir, "out", "index.html")
    browser.open("file://%s#frame=1" % urllib.parse.quote(page), READY)
    state = browser.evaluate(PAGE_STATE)
    check(browser.errors() == [], "no console errors: %s" % browser.errors())
    names = [c["mode"] for c in state["clearance"]]
    check("clearance" in names and "limit 0.1" in names and "inside an object" in names,
          "the clearance plot has the curve, the limit and the inside points: %s" % names)
    drawn = sum(c["points"] for c in state["clearance"] if c["mode"] != "limit 0.1")
    far = sum(1 for r in rows[1:] if r.split(",")[2] == "inf")
    check(drawn == 17 - far + sum(1 for r in rows[1:] if r.endswith(",1")),
          "every probed point is drawn once (and inside points again as dots), none where no "
          "ray met a surface: %d drawn, %d out of reach" % (drawn, far))
    check(any(l.endswith("/report/clearance.csv") for l in state["links"]),
          "the page links clearance.csv: %s" % state["links"])
    check(len(state["plots"]) == 2, "two plots: angular speed and clearance")
    below = sum(1 for r in rows[1:] if r.endswith(",1") or float(r.split(",")[2]) < 0.1)
    check(state["mapTooClose"] == below and below > 0,
          "the map marks each of the %d points closer than 0.1 in red (%d marks)" %
          (below, state["mapTooClose"]))
    check_cursor(state, frame_times(flypath, path_file), 1)


def case_no_render(browser, flypath, data, out):
    path_file = os.path.join(data, "compare_tiny.yaml")
    outdir = os.path.join(out, "no-render")
    shutil.rmtree(outdir, ignore_errors=True)
    run([flypath, "compare", path_file, "--modes", "squad,euler", "--no-render", "-o", outdir])
    times = frame_times(flypath, path_file)
    page = os.path.join(outdir, "report", "index.html")
    browser.open("file://%s#frame=8" % urllib.parse.quote(page), READY)
    state = browser.evaluate(PAGE_STATE)
    check_page_basics(state, browser, path_file)
    check(state["panels"] == [] and state["images"] == [], "no frames, no images")
    check("not rendered" in state["note"], "says the frames were not rendered")
    check_cursor(state, times, 8)


CASES = {"compare": (case_compare, True), "render": (case_render, True),
         "clearance": (case_clearance, True),
         "no-render": (case_no_render, False)}


def main():
    name, flypath, data, out = sys.argv[1:5]
    case, needs_povray = CASES[name]
    chromium = report_browser.find_chromium()
    if not chromium:
        print("SKIPPED: report page %s: needs chromium (apt-get install chromium)" % name)
        return report_browser.SKIP
    if needs_povray and not shutil.which("povray"):
        print("SKIPPED: report page %s: needs povray (apt-get install povray)" % name)
        return report_browser.SKIP
    os.makedirs(out, exist_ok=True)
    with report_browser.Browser(chromium) as browser:
        case(browser, os.path.abspath(flypath), os.path.abspath(data), os.path.abspath(out))
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
