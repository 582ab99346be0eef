"""Shared checks of the unit tests."""

import numpy as np
import pytest

import drag_series as ds


def _partial_sum_vs_dop853(problem, order, t, atol, method="DOP853"):
    """Velocity and position of the order-``order`` partial sum of ``problem``
    at the times ``t`` against the ORIGINAL equations of motion integrated by
    ``reference.solve`` (DOP853 at rtol 1e-12), to ``atol`` absolute (rtol 0).
    Returns the partial sum and the reference solution for further checks."""
    s = problem.series(order)
    ref = ds.reference.solve(problem, t, method=method)
    vx, vy = s.velocity(t)
    x, y = s.position(t)
    for got, want in ((vx, ref.vx), (vy, ref.vy), (x, ref.x), (y, ref.y)):
        np.testing.assert_allclose(got, want, rtol=0, atol=atol)
    return s, ref


@pytest.fixture
def partial_sum_vs_dop853():
    """The check :func:`_partial_sum_vs_dop853` (a fixture, so that every test
    module uses the one definition)."""
    return _partial_sum_vs_dop853
