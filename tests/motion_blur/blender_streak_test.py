"""Motion blur in Blender (issue 24): a static scene, a camera yawing at a constant rate;
the streak of a small emissive ball is rate x shutter / fps degrees long, in pixels through
the projection, within 1 px at 320x240, rendered by `flypath render` with the engine's own
motion blur (the camera keyed at the sub-frame times, docs/blender.md "Motion blur").

  blender_streak_test.py FLYPATH OUTDIR [ENGINE]

ENGINE: cycles (default), eevee, or workbench (sub-frames averaged by flypath). Except with
EEVEE, emit's render.sh of the shutter-0.5 path also renders render's frame (Cycles: pixel
for pixel; Workbench, its sub-frames averaged by oiiotool: within one code value). Exits 77
without Blender, numpy or PIL. Prints expected and measured streaks per shutter."""

import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
try:
    from streak_measure import (FRAME, expected_streak, measured_streak, profile,  # noqa: E402
                                streak_path)
except ImportError as e:
    print("SKIPPED: needs numpy and PIL (apt-get install python3-numpy python3-pil): %s" % e)
    sys.exit(77)

SAMPLES = {"cycles": 128, "eevee": 64, "workbench": 16}  # render samples: a stable measure
MOTION_SAMPLES = 16


def render(flypath, folder, name, engine, shutter_lines):
    path = os.path.join(folder, name + ".yaml")
    with open(path, "w") as f:
        f.write(streak_path("ball.blend", shutter_lines))
    out = os.path.join(folder, name)
    subprocess.run([flypath, "render", path, "-o", out, "--frames", str(FRAME), "--no-assemble",
                    "--no-report", "--progress", "none", "--engine", engine, "--samples",
                    str(SAMPLES[engine])], check=True)
    frames = os.listdir(os.path.join(out, "frames"))
    if frames != ["frame_%04d.png" % FRAME]:  # sub-frames never outlive their frame
        raise SystemExit("%s: frames/ holds %s" % (name, frames))
    return os.path.join(out, "frames", "frame_%04d.png" % FRAME)


def emit_renders_the_same(flypath, folder, name, engine, frame):
    """emit's render.sh renders render's blurred frame: the same driver (Cycles), or the same
    sub-frames averaged by oiiotool instead of the runner (Workbench: within one code value)."""
    import numpy as np
    from PIL import Image
    out = os.path.join(folder, name + "_emit")
    subprocess.run([flypath, "emit", os.path.join(folder, name + ".yaml"), "-o", out, "--frames",
                    str(FRAME), "--engine", engine, "--samples", str(SAMPLES[engine])],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([os.path.join(out, "render.sh")], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    a = np.asarray(Image.open(frame), dtype=int)
    b = np.asarray(Image.open(os.path.join(out, "frames", "frame_%04d.png" % FRAME)), dtype=int)
    difference = int(abs(a - b).max()) if a.shape == b.shape else 256
    left = sorted(os.listdir(os.path.join(out, "frames")))  # no sub-frame left behind
    ok = difference <= (1 if engine == "workbench" else 0) and left == ["frame_%04d.png" % FRAME]
    print("emit's render.sh (Blender %s, shutter 0.5): largest difference from render's frame "
          "%d, frames/ holds %s %s" % (engine, difference, left, "ok" if ok else "FAILED"))
    return ok


def main():
    flypath, outdir = sys.argv[1], sys.argv[2]
    engine = sys.argv[3] if len(sys.argv) > 3 else "cycles"
    if shutil.which("blender") is None:
        print("SKIPPED: needs blender (apt-get install blender)")
        return 77
    shutil.rmtree(outdir, ignore_errors=True)
    os.makedirs(outdir)
    # tests/lens's ball: 0.05 units across at 10 units, emissive, on black.
    subprocess.run(["blender", "-b", "--factory-startup", "-noaudio", "--python",
                    os.path.join(HERE, "..", "lens", "make_ball_blend.py"), "--",
                    os.path.join(outdir, "ball.blend"), "10", "0.05", "1"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    sharp = render(flypath, outdir, "sharp", engine, "")
    failures = 0
    for shutter in (0.5, 1.0):
        blurred = render(flypath, outdir, "shutter_%g" % shutter, engine,
                         "shutter: %g\nmotion_samples: %d\n" % (shutter, MOTION_SAMPLES))
        expected = expected_streak(shutter)
        measured = measured_streak(blurred, sharp,
                                   MOTION_SAMPLES if engine == "workbench" else None)
        shift = profile(blurred)[0] - profile(sharp)[0]
        ok = abs(measured - expected) < 1.0 and abs(shift) < 0.5  # centred on the frame
        failures += 0 if ok else 1
        print("motion blur streak (Blender %s, yaw 120 deg/s, shutter %g, %d motion samples, "
              "%d render samples): expected %.3f px, measured %.3f px, centre moved %.3f px %s"
              % (engine, shutter, MOTION_SAMPLES, SAMPLES[engine], expected, measured, shift,
                 "ok" if ok else "FAILED"))
        if shutter == 0.5 and engine != "eevee":
            failures += 0 if emit_renders_the_same(flypath, outdir, "shutter_0.5", engine,
                                                   blurred) else 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
