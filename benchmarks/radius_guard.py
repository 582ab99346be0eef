"""Measurement (NOT a test): the cost of the radius guard of partial sums.

``series(10).velocity(t)`` on a batch of 10**4 launches (speeds 1..10,
angles -80..80 degrees, alpha = g = 1), guarded (the default) and with
``beyond_radius=True`` (no guard), at a time below every launch's cheap lower
bound of the radius (0.01) and at one above the bound of the slowest launches
(0.7), where the radius itself is computed for those launches.

    python benchmarks/radius_guard.py
"""
import time

import numpy as np

import drag_series as ds


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def main():
    rng = np.random.default_rng(0)
    M = 10 ** 4
    p = ds.QuadraticDrag.from_launch(rng.uniform(1, 10, M), rng.uniform(-80, 80, M))
    for t in (0.01, 0.7):
        guarded = timed(lambda: p.series(10).velocity(t))
        free = timed(lambda: p.series(10, beyond_radius=True).velocity(t))
        near = int(np.sum(t >= p.radius_lower_bound()))
        print(f"t = {t}: guarded {guarded:.3f} s, unguarded {free:.3f} s "
              f"({near} of {M} launches need the radius)")


if __name__ == "__main__":
    main()
