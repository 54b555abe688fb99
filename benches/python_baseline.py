#!/usr/bin/env python3
"""The same work as benches/splines.rs in scipy, for comparison: build a 3-D
spline on 100000 keys and evaluate value, first and second derivative at
1000000 sorted samples. Prints milliseconds per run (best of 5).

Run: python3 benches/python_baseline.py   (numpy, scipy)
"""
import time

import numpy as np
from scipy.interpolate import Akima1DInterpolator, CubicSpline, PchipInterpolator

KEYS, SAMPLES = 100_000, 1_000_000
i = np.arange(KEYS)
t = i * 0.01 + (i % 7) * 1e-4
v = np.column_stack([np.sin(t * 0.37), np.cos(t * 0.11), t * 0.01])
x = np.linspace(t[0], t[-1], SAMPLES)


def run(make):
    best = float("inf")
    for _ in range(5):
        start = time.perf_counter()
        f = make()
        f(x), f(x, 1), f(x, 2)
        best = min(best, time.perf_counter() - start)
    return best * 1e3


for name, make in [
    ("cubic_spline_not_a_knot", lambda: CubicSpline(t, v)),
    ("cubic_spline_natural", lambda: CubicSpline(t, v, bc_type="natural")),
    ("monotone_pchip", lambda: PchipInterpolator(t, v)),
    ("monotone_makima", lambda: Akima1DInterpolator(t, v, method="makima")),
]:
    print(f"{name}: {run(make):.1f} ms")
