#!/usr/bin/python3
"""Writes tests/data/spline-scipy.csv: scipy's RotationSpline on random keys.

Run from the repository root with Debian's interpreter: /usr/bin/python3 tests/data/make_spline_reference.py
(Debian's python3-scipy 1.10.1 made the committed file). Fixed seed, so the
output is the same on every run with the same scipy and numpy.

Rows: case, kind (key or sample), t, qw, qx, qy, qz. Quaternions are flypath's
[w, x, y, z]; scipy's as_quat is [x, y, z, w] of the same rotation (q rotates
camera-local axes into world axes in both).
"""
import csv
import sys

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline

rng = np.random.default_rng(20261216)


def random_case(n, largest_step, tiny=False):
    times = np.cumsum(np.concatenate(([rng.uniform(-1, 1)],
                                      np.exp(rng.uniform(np.log(0.05), np.log(2.0), n - 1)))))
    rotations = [Rotation.random(random_state=rng)]
    for _ in range(n - 1):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = rng.uniform(1e-6, 1e-4) if tiny else rng.uniform(0.0, largest_step)
        rotations.append(Rotation.from_rotvec(axis * angle) * rotations[-1])
    return times, Rotation.concatenate(rotations)


cases = []
for n in [2, 3, 3, 4, 5, 6, 8, 10, 12, 12]:
    cases.append(random_case(n, np.radians(150)))
for n in [3, 7, 12]:
    cases.append(random_case(n, np.radians(179)))  # near half turns
cases.append(random_case(5, 0.0, tiny=True))       # the small-angle series branches
# The uneven path: 0 -> 90 -> 100 degrees of yaw in 0.1 s then 1 s.
cases.append((np.array([0.0, 0.1, 1.1]),
              Rotation.from_euler("YXZ", [[0, 0, 0], [90, 0, 0], [100, 0, 0]], degrees=True)))

out = csv.writer(sys.stdout, lineterminator="\n")
out.writerow(["case", "kind", "t", "qw", "qx", "qy", "qz"])


def row(case, kind, t, r):
    x, y, z, w = r.as_quat()
    out.writerow([case, kind, repr(float(t)), repr(w), repr(x), repr(y), repr(z)])


for c, (times, rotations) in enumerate(cases):
    for t, r in zip(times, rotations):
        row(c, "key", t, r)
    spline = RotationSpline(times, rotations)
    samples = np.sort(np.concatenate((rng.uniform(times[0], times[-1], 40), times,
                                      (times[:-1] + times[1:]) / 2)))
    for t, r in zip(samples, spline(samples)):
        row(c, "sample", t, r)

print(f"# scipy {scipy.__version__}, numpy {np.__version__}", file=sys.stderr)
