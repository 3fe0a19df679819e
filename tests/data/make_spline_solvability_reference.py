#!/usr/bin/python3
"""Writes tests/data/spline-scipy-solvability.csv: where scipy's RotationSpline has a solution.

Run from the repository root with Debian's interpreter:
  /usr/bin/python3 tests/data/make_spline_solvability_reference.py > tests/data/spline-scipy-solvability.csv
(Debian's python3-scipy 1.10.1 and numpy 1.24.2 made the committed file). Fixed seed, so the
output is the same on every run with the same scipy and numpy.

Cases, in this order:
- 240 of issue 22's kind: 3 to 8 keys (uniform), each a uniformly random rotation, key
  intervals uniform in 0.3-2.0 s, the first key at 0 s.
- 60 harsh ones, where scipy's iteration for the rates often does not settle: 3 to 9 keys,
  each turned 60-170 degrees about a random axis from the last, 40 % of the intervals
  0.03-0.1 s beside others of 0.5-2.0 s.
- The keys of the three files known to diverge, read from them: tests/data/path/spline-diverges.yaml,
  tests/data/path/spline-diverges-own.yaml and fuzz/regressions/path_loader/spline-diverges.

scipy's outcome for each, from its own result (RotationSpline runs at most 10 iterations):
refused when constructing or evaluating it raises (on runaway rates it raises "Found zero norm
quaternions"), when a sample or a key's angular rate is not finite, or when the rates explode:
a key's angular rate (spline(times, 1)) above 10 times the fastest segment's mean rate
(|rotvec| / dt). Otherwise solved, with samples.

Rows: case, kind, t, qw, qx, qy, qz. kind is key or sample (t and the quaternion: flypath's
[w, x, y, z]; scipy's as_quat is [x, y, z, w] of the same rotation), or, once per case,
solved or refused with t = the largest key rate over the fastest mean rate (inf when not
finite or when scipy raised) and the quaternion columns 0.
"""
import csv
import sys

import numpy as np
import scipy
import yaml
from scipy.spatial.transform import Rotation, RotationSpline

EXPLODING_RATE_FACTOR = 10.0
DIVERGING_FILES = [
    "tests/data/path/spline-diverges.yaml",
    "tests/data/path/spline-diverges-own.yaml",
    "fuzz/regressions/path_loader/spline-diverges",
]

rng = np.random.default_rng(20261223)


def random_case():
    n = int(rng.integers(3, 9))
    times = np.concatenate(([0.0], np.cumsum(rng.uniform(0.3, 2.0, n - 1))))
    return times, Rotation.random(n, random_state=rng)


def harsh_case():
    n = int(rng.integers(3, 10))
    short = rng.uniform(size=n - 1) < 0.4
    intervals = np.where(short, rng.uniform(0.03, 0.1, n - 1), rng.uniform(0.5, 2.0, n - 1))
    times = np.concatenate(([0.0], np.cumsum(intervals)))
    rotations = [Rotation.random(random_state=rng)]
    for _ in range(n - 1):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = np.radians(rng.uniform(60.0, 170.0))
        rotations.append(Rotation.from_rotvec(axis * angle) * rotations[-1])
    return times, Rotation.concatenate(rotations)


def key_rotation(key):
    """A path file key's orientation, for the three forms these files use."""
    if "quaternion" in key:
        w, x, y, z = key["quaternion"]
        return Rotation.from_quat([x, y, z, w])
    if "euler" in key:
        return Rotation.from_euler(key["euler"]["order"], key["euler"]["degrees"], degrees=True)
    axis = np.array(key["axis_angle"]["axis"], dtype=float)
    angle = np.radians(key["axis_angle"]["degrees"])
    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle)


def file_case(name):
    with open(name) as f:
        keys = yaml.safe_load(f)["keys"]
    times = np.array([float(k["time"]) for k in keys])
    return times, Rotation.concatenate([key_rotation(k) for k in keys])


cases = [random_case() for _ in range(240)]
cases += [harsh_case() for _ in range(60)]
cases += [file_case(name) for name in DIVERGING_FILES]

out = csv.writer(sys.stdout, lineterminator="\n")
out.writerow(["case", "kind", "t", "qw", "qx", "qy", "qz"])


def row(case, kind, t, r):
    """Keys exactly (repr); samples to 15 digits, far below the test's 1e-9 degrees."""
    x, y, z, w = r.as_quat()
    number = repr if kind == "key" else (lambda v: f"{v:.15g}")
    out.writerow([case, kind, repr(float(t))] + [number(float(v)) for v in (w, x, y, z)])


def outcome(times, rotations, sample_times):
    """(rate ratio, samples or None when refused)."""
    mean_rates = np.linalg.norm((rotations[:-1].inv() * rotations[1:]).as_rotvec(), axis=1)
    fastest = np.max(mean_rates / np.diff(times))
    try:
        with np.errstate(all="ignore"):
            spline = RotationSpline(times, rotations)
            key_rates = np.linalg.norm(spline(times, 1), axis=1)
            samples = spline(sample_times)
    except ValueError:
        return float("inf"), None
    ratio = float(np.max(key_rates) / fastest)
    if not np.isfinite(ratio) or not np.all(np.isfinite(samples.as_quat())):
        return float("inf"), None
    return ratio, (samples if ratio <= EXPLODING_RATE_FACTOR else None)


for c, (times, rotations) in enumerate(cases):
    for t, r in zip(times, rotations):
        row(c, "key", t, r)
    sample_times = np.sort(np.concatenate((rng.uniform(times[0], times[-1], 3),
                                           (times[:-1] + times[1:]) / 2)))
    ratio, samples = outcome(times, rotations, sample_times)
    out.writerow([c, "solved" if samples is not None else "refused", repr(ratio), 0, 0, 0, 0])
    if samples is not None:
        for t, r in zip(sample_times, samples):
            row(c, "sample", t, r)

print(f"# scipy {scipy.__version__}, numpy {np.__version__}", file=sys.stderr)
