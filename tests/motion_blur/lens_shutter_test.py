"""Lens and shutter together (issue 24): a path with both `f_stop`/`focus` and `shutter`
renders each sub-frame through the lens (POV-Ray: every sub-frame's camera has its focal
blur; Blender: the engine blurs motion and focus in one render), and
  1. streak: the camera yawing at 120 deg/s over the ball it is focused on, the streak is
     still rate x shutter / fps within 1 px (tests/motion_blur/streak_measure.py);
  2. disc: on a static camera with the shutter open, a ball out of focus is still the
     thin-lens circle of confusion within 15 % (tests/lens/blur_disc_test.py's model);
  3. hash: changing the focus, the f-stop or the shutter makes the frame stale
     (`flypath status`), and nothing else does.

  lens_shutter_test.py povray|blender FLYPATH OUTDIR

Exits 77 without the renderer, numpy or PIL. Prints expected and measured figures."""

import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "lens"))
try:
    import blur_disc_test as lens  # noqa: E402
    from disc_measure import disc_diameter  # noqa: E402
    from streak_measure import FRAME, expected_streak, measured_streak, streak_path  # noqa: E402
except ImportError as e:
    print("SKIPPED: needs numpy and PIL (apt-get install python3-numpy python3-pil): %s" % e)
    sys.exit(77)

MOTION_SAMPLES = 16
# In focus on the streak's ball (10 units ahead): the lens must not lengthen the streak.
STREAK_LENS = ", focus: 10, f_stop: 2"
LENS_TOP = "metres_per_unit: %s\ndof_samples: %%d\n" % lens.METRES_PER_UNIT


def engine_options(renderer):
    return ["--engine", "cycles", "--samples", "128"] if renderer == "blender" else []


def render(flypath, renderer, path, out, frame):
    subprocess.run([flypath, "render", path, "-o", out, "--frames", str(frame), "--no-assemble",
                    "--no-report", "--progress", "none"] + engine_options(renderer), check=True)
    return os.path.join(out, "frames", "frame_%04d.png" % frame)


def status(flypath, renderer, out):
    return subprocess.run([flypath, "status", out] + engine_options(renderer),
                          stdout=subprocess.DEVNULL).returncode


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def streak_case(flypath, renderer, folder, scene):
    """1 and 3: the focused streak, then the hash."""
    samples = 16 if renderer == "povray" else 64
    top = LENS_TOP % samples
    sharp_path = os.path.join(folder, "sharp.yaml")
    write(sharp_path, top + streak_path(scene, "", STREAK_LENS))
    sharp = render(flypath, renderer, sharp_path, os.path.join(folder, "sharp"), FRAME)
    blurred_path = os.path.join(folder, "blurred.yaml")
    shutter = "shutter: 0.5\nmotion_samples: %d\n" % MOTION_SAMPLES
    write(blurred_path, top + streak_path(scene, shutter, STREAK_LENS))
    out = os.path.join(folder, "blurred")
    blurred = render(flypath, renderer, blurred_path, out, FRAME)
    expected = expected_streak(0.5)
    measured = measured_streak(blurred, sharp, MOTION_SAMPLES if renderer == "povray" else None)
    ok = abs(measured - expected) < 1.0
    print("lens and shutter (%s): streak in focus (f/2, focus 10), shutter 0.5: expected %.3f px,"
          " measured %.3f px %s" % (renderer, expected, measured, "ok" if ok else "FAILED"))
    failures = 0 if ok else 1
    # The hash: unchanged is done; the focus, the f-stop or the shutter changed is stale.
    changes = [("unchanged", top + streak_path(scene, shutter, STREAK_LENS), 0),
               ("focus 12", top + streak_path(scene, shutter, ", focus: 12, f_stop: 2"), 1),
               ("f_stop 4", top + streak_path(scene, shutter, ", focus: 10, f_stop: 4"), 1),
               ("shutter 1", top + streak_path(scene, shutter.replace("0.5", "1"), STREAK_LENS),
                1),
               ("no lens", streak_path(scene, shutter), 1)]
    for name, text, want in changes:
        write(blurred_path, text)
        got = status(flypath, renderer, out)
        failures += 0 if got == want else 1
        print("lens and shutter (%s): %s: status exits %d %s"
              % (renderer, name, got, "ok" if got == want else "FAILED, want %d" % want))
    return failures


def disc_case(flypath, renderer, folder):
    """2: a static camera, the shutter open, the ball out of focus: the thin-lens disc."""
    f_stop, distance = 2.0, 20.0
    c = lens.circle_of_confusion(f_stop, distance)
    radius, strength = lens.ball_for(c, distance)
    scene = lens.write_scene(renderer, folder, distance, radius, strength)
    path = os.path.join(folder, "disc.yaml")
    samples = 400 if renderer == "povray" else 512
    write(path, "shutter: 0.5\nmotion_samples: 4\n" +
          lens.path_text(os.path.basename(scene), f_stop, samples))
    out = os.path.join(folder, "disc")
    subprocess.run([flypath, "render", path, "-o", out, "--frames", "0", "--no-assemble",
                    "--no-report", "--progress", "none"] +
                   (["--engine", "cycles", "--samples", "64"] if renderer == "blender" else []),
                   check=True)
    measured, _ = disc_diameter(os.path.join(out, "frames", "frame_0000.png"),
                                1 if renderer == "blender" else 0)
    ok = abs(measured - c) <= lens.TOLERANCE * c
    print("lens and shutter (%s): static camera, shutter 0.5, f/%g ball at %g, focus %g: "
          "expected %.2f px, measured %.2f px (%+.1f %%) %s"
          % (renderer, f_stop, distance, lens.FOCUS, c, measured, 100.0 * (measured / c - 1.0),
             "ok" if ok else "FAILED"))
    return 0 if ok else 1


def main():
    renderer, flypath, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
    if shutil.which(renderer) is None:
        print("SKIPPED: needs %s (apt-get install %s)" % (renderer, renderer))
        return 77
    shutil.rmtree(outdir, ignore_errors=True)
    streak = os.path.join(outdir, "streak")
    disc = os.path.join(outdir, "disc")
    os.makedirs(streak)
    os.makedirs(disc)
    # The streak's ball: 0.05 units across at 10 units, emissive, on black.
    scene = lens.write_scene(renderer, streak, 10.0, 0.05, 1.0)
    failures = streak_case(flypath, renderer, streak, os.path.basename(scene))
    failures += disc_case(flypath, renderer, disc)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
