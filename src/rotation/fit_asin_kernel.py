#!/usr/bin/env python3
"""Derives the asin kernel of trig.h: P(t) = (asin(sqrt t) - sqrt t) / t^(3/2)
on [0, 1/4], a Chebyshev fit with 12 coefficients (degree 11), computed at 50
digits with mpmath (Debian: python3-mpmath). Prints the coefficients, lowest
degree first, as trig.h writes them, and the largest error of acos built from
them in double precision on a grid over [-1, 1].

    python3 src/rotation/fit_asin_kernel.py
"""
import math

import mpmath as mp

mp.mp.dps = 50


def p_exact(t):
    if t == 0:
        return mp.mpf(1) / 6
    y = mp.sqrt(t)
    return (mp.asin(y) - y) / (t * y)


poly, error = mp.chebyfit(p_exact, [0, mp.mpf(1) / 4], 12, error=True)
coefficients = [float(c) for c in reversed(poly)]
print("fit error in P:", mp.nstr(error, 3))
for degree, c in enumerate(coefficients):
    print(f"p{degree} = {c!r}")


def asin_small(y, t):
    p = 0.0
    for c in reversed(coefficients):
        p = p * t + c
    return y + y * t * p


def arc_cos(c):
    if abs(c) <= 0.5:
        return math.pi / 2 - asin_small(c, c * c)
    t = (1.0 - abs(c)) * 0.5
    twice = 2.0 * asin_small(math.sqrt(t), t)
    return twice if c > 0 else math.pi - twice


worst = max(abs(arc_cos(c) - float(mp.acos(c))) for c in (-1 + i / 10000 for i in range(20001)))
print("largest acos error on the grid:", worst)
