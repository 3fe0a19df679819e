"""The streak of a small light under a yawing camera, measured as tests/motion_blur_test.cpp
measures POV-Ray's: the horizontal variance (px^2) the blur adds to the frame's profile in
linear light. A continuous shutter (Blender's Cycles, EEVEE) spreads the light evenly over
the streak, adding L^2 / 12; N sub-frames averaged (POV-Ray, Workbench) add
L^2 (N^2 - 1) / (12 N^2). Shared by the motion-blur tests (tests/motion_blur/*.py)."""

import math

import numpy as np
from PIL import Image

WIDTH, HEIGHT, FOV, FPS = 320, 240, 40.0, 24.0
RATE = 120.0  # degrees a second
FRAME = 12  # t = 0.5 s: the camera looks straight at the ball


def streak_path(scene, shutter_lines, lens_lines=""):
    """The streak path (motion_blur_test.cpp's): the camera at the origin yawing at RATE
    (slerp between two keys: a constant rate), the ball ahead at t = 0.5 s."""
    keys = ""
    for time, degrees in ((0, -RATE / 2), (1, RATE / 2)):
        keys += ("  - {time: %d, position: [0, 0, 0], fov: %g, axis_angle: {axis: [0, 1, 0], "
                 "degrees: %g}%s}\n" % (time, FOV, degrees, lens_lines))
    return ("fps: %g\nsize: [%d, %d]\nscene: %s\n"
            "interpolation: {orientation: slerp, position: linear}\n%skeys:\n%s"
            % (FPS, WIDTH, HEIGHT, scene, shutter_lines, keys))


def profile(image):
    """(mean, variance, energy) of the frame's horizontal profile in linear light, the
    background (the frame's median) taken off."""
    v = np.asarray(Image.open(image).convert("RGB"), dtype=float) / 255.0
    v = np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4).sum(axis=2)
    v = v - np.median(v)
    x = np.arange(v.shape[1]) + 0.5
    w = v.sum(axis=0)
    energy = w.sum()
    mean = (w * x).sum() / energy
    return mean, (w * x * x).sum() / energy - mean * mean, energy


def measured_streak(blurred, sharp, samples=None):
    """The streak's length in pixels; `samples` for N averaged sub-frames, None for a
    continuous shutter."""
    added = profile(blurred)[1] - profile(sharp)[1]
    n2 = float(samples) ** 2 if samples else None
    return math.sqrt(12.0 * max(added, 0.0) * (n2 / (n2 - 1.0) if n2 else 1.0))


def expected_streak(shutter):
    """RATE x shutter / FPS degrees, through the projection (the ball crosses [-A/2, A/2])."""
    half = math.radians(RATE * shutter / FPS / 2.0)
    return WIDTH * math.tan(half) / math.tan(math.radians(FOV / 2.0))
