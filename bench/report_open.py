#!/usr/bin/env python3
"""How fast a large report page opens in headless Chromium (issue 16: "a 5,000-frame
report opens within a few seconds").

  bench/report_open.py FLYPATH [--frames 5000] [--runs 5] [-o OUTDIR]

Builds a fake compare report of FRAMES frames (320x240, squad, euler, slerp):
`flypath compare --no-render` writes the real report (motion.csv, map data, page),
then one 320x240 PNG (oiiotool) is hard-linked as every mode's frames and every heat
map, and the page's data is switched to "rendered". Then, RUNS times in a fresh
browser each: the time from Page.navigate until the page has built its plots, map
and tables and every image on screen has loaded (performance.now() at that point,
i.e. since the navigation started, and the wall time seen here), the size of
report-data.js, how many <img> elements the page holds, and the time of one step
(ArrowRight until the next frame's images are loaded), median of 20.
"""

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
import report_browser  # noqa: E402

READY = ("document.documentElement.dataset.ready === 'true' && "
         "[...document.images].every((i) => i.hidden || (i.complete && i.naturalWidth > 0))")


def write_path(file, frames, fps=25):
    duration = (frames - 1) / fps
    with open(file, "w") as f:
        f.write("fps: %d\nsize: [320, 240]\nkeys:\n" % fps)
        for i in range(5):
            f.write("  - time: %r\n    position: [%d, 1.6, %d]\n"
                    "    euler: {order: YXZ, degrees: [%d, %d, 0]}\n" %
                    (duration * i / 4, 3 * i, 5 * (i % 2), 80 * i, 50 * (i % 2)))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("flypath")
    parser.add_argument("--frames", type=int, default=5000)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("-o", "--output", default="/tmp/flypath-report-bench")
    args = parser.parse_args()
    chromium = report_browser.find_chromium()
    if not chromium or not shutil.which("oiiotool"):
        sys.exit("needs chromium and oiiotool")

    out = os.path.abspath(args.output)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    path_file = os.path.join(out, "big.yaml")
    write_path(path_file, args.frames)
    outdir = os.path.join(out, "compare")
    started = time.monotonic()
    subprocess.run([args.flypath, "compare", path_file, "--modes", "squad,euler,slerp",
                    "--no-render", "-o", outdir], check=True, stdout=subprocess.DEVNULL)
    print("flypath compare --no-render, %d frames, 3 modes: %.2f s" %
          (args.frames, time.monotonic() - started))
    picture = os.path.join(out, "frame.png")
    subprocess.run(["oiiotool", "--pattern", "checker:width=16:height=16", "320x240", "3", "-o",
                    picture], check=True)
    folders = [os.path.join(outdir, m, "frames") for m in ("squad", "euler", "slerp")]
    folders += [os.path.join(outdir, "heatmaps", m) for m in ("euler", "slerp")]
    width = max(4, len(str(args.frames - 1)))
    for folder in folders:
        os.makedirs(folder)
        # One copy per folder: a file takes at most 65,000 links (ext4).
        source = os.path.join(folder, "source.png")
        shutil.copyfile(picture, source)
        for frame in range(args.frames):
            os.link(source, os.path.join(folder, "frame_%0*d.png" % (width, frame)))
    data_file = os.path.join(outdir, "report", "report-data.js")
    with open(data_file) as f:
        data = f.read()
    with open(data_file, "w") as f:
        f.write(data.replace('"rendered":false', '"rendered":true', 1))
    print("report-data.js: %.2f MB" % (os.path.getsize(data_file) / 1e6))

    page = "file://" + os.path.join(outdir, "report", "index.html") + "#frame=%d" % (
        args.frames // 2)
    ready, wall, steps = [], [], []
    for _ in range(args.runs):
        with report_browser.Browser(chromium, timeout=60) as browser:
            started = time.monotonic()
            browser.open(page, READY)
            wall.append(time.monotonic() - started)
            ready.append(browser.evaluate("performance.now()") / 1000)
            images = browser.evaluate("document.images.length")
            for _ in range(20):
                frame = browser.evaluate("document.documentElement.dataset.frame")
                started = time.monotonic()
                browser.key("ArrowRight", "ArrowRight", 39)
                browser.wait_until("document.documentElement.dataset.frame !== '%s' && %s" %
                                   (frame, READY))
                steps.append(time.monotonic() - started)
            errors = browser.errors()
    print("open until plots, map, tables and the frame's images are there: median %.2f s "
          "(runs: %s), wall time from navigate: median %.2f s" %
          (statistics.median(ready), ", ".join("%.2f" % r for r in ready),
           statistics.median(wall)))
    print("<img> elements on the page: %d; one step (arrow key to images loaded): median "
          "%.0f ms" % (images, 1000 * statistics.median(steps)))
    print("console errors: %s" % (errors or "none"))


if __name__ == "__main__":
    main()
