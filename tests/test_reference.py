"""The reference solvers agree with each other and with closed forms."""
import numpy as np
import pytest

import drag_series as ds


def test_three_methods_agree():
    p = ds.QuadraticDrag.from_launch(1.0, 60.0)
    t = np.linspace(0, 1.5, 7)
    a = ds.reference.solve(p, t, method="DOP853")
    b = ds.reference.solve(p, t, method="mpmath", dps=25)
    c = ds.reference.solve(p, t, method="RK4", dt=1e-3)
    for comp in ("x", "y", "vx", "vy"):
        # DOP853 at rtol 1e-12 vs a 25-digit Taylor integrator
        np.testing.assert_allclose(getattr(a, comp), getattr(b, comp), atol=1e-11)
        # RK4 with h = 1e-3: global error O(h^4) ~ 1e-12
        np.testing.assert_allclose(getattr(c, comp), getattr(b, comp), atol=1e-10)


def test_rk4_is_fourth_order():
    p = ds.QuadraticDrag.from_launch(1.0, 45.0)
    exact = ds.reference.solve(p, [1.0], method="mpmath", dps=25)
    errs = [abs(ds.reference.solve(p, [1.0], method="RK4", dt=h).vy[0] - exact.vy[0])
            for h in (0.025, 0.0125)]
    order = np.log2(errs[0] / errs[1])
    assert 3.8 < order < 4.4  # fourth order, still approaching the asymptotic 2^4 ratio


def test_vacuum_parabola_closed_form():
    p = ds.QuadraticDrag(0.5, 2.0, alpha=0.0, g=9.81)
    t = np.linspace(0, 0.4, 5)
    for method in ("DOP853", "RK4", "mpmath"):
        s = ds.reference.solve(p, t, method=method)
        np.testing.assert_allclose(s.y, 2.0 * t - 9.81 * t ** 2 / 2, atol=1e-12)
        np.testing.assert_allclose(s.vx, 0.5, atol=1e-14)


def test_batch_shapes_and_bad_input():
    p = ds.QuadraticDrag(np.array([1.0, 2.0]), np.array([0.0, 1.0]))
    s = ds.reference.solve(p, np.linspace(0, 1, 3))
    assert s.x.shape == (2, 3)
    with pytest.raises(ValueError, match="method must be one of"):
        ds.reference.solve(p, [1.0], method="euler")
    with pytest.raises(ValueError, match="non-decreasing"):
        ds.reference.solve(p, [1.0, 0.5])
    with pytest.raises(ValueError, match="t must be finite"):
        ds.reference.solve(p, [np.inf])


def test_flight_events_vacuum_closed_form():
    """alpha = 0: apex at uy0/g, height uy0^2/(2g), landing at 2 uy0/g."""
    p = ds.QuadraticDrag(np.array([0.5, 1.5]), np.array([2.0, 1.0]), alpha=0.0, g=9.81)
    f = ds.reference.flight_events(p)
    uy0 = np.array([2.0, 1.0])
    np.testing.assert_allclose(f.apex_time, uy0 / 9.81, rtol=1e-12)
    np.testing.assert_allclose(f.apex_height, uy0 ** 2 / (2 * 9.81), rtol=1e-12)
    np.testing.assert_allclose(f.time, 2 * uy0 / 9.81, rtol=1e-12)
    np.testing.assert_allclose(f.range, np.array([0.5, 1.5]) * 2 * uy0 / 9.81, rtol=1e-12)
    with pytest.raises(ValueError, match="does not land"):
        ds.reference.flight_events(ds.QuadraticDrag(1.0, 1.0), t_max=0.1)
