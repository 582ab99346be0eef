"""Shared checks of the unit tests."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import drag_series as ds

#: standard gravity of the SI tests [m/s^2]
G = 9.81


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


# ---------------------------------------------------------------------------
# ballistics reference: DOP853 event location on the original equations, SI units
# ---------------------------------------------------------------------------
def rhs(alpha, g, wind=(0.0, 0.0), sensitivity=False):
    Vx, Vy = wind

    def f(_, s):
        x, y, vx, vy = s[:4]
        ux, uy = vx - Vx, vy - Vy
        w = math.hypot(ux, uy)
        out = [vx, vy, -alpha * w * ux, -alpha * w * uy - g]
        if sensitivity:   # d/dtheta of the state: the variational equations
            dx, dy, dvx, dvy = s[4:]
            dw = (ux * dvx + uy * dvy) / w
            out += [dvx, dvy, -alpha * (dw * ux + w * dvx), -alpha * (dw * uy + w * dvy)]
        return out
    return f


def ode(speed, angle, alpha, g=G, height=0.0, wind=(0.0, 0.0), x_target=None):
    """Flight by DOP853 event location; with ``x_target`` also (t, y) at x = x_target."""
    th = math.radians(angle)
    s0 = [0.0, height, speed * math.cos(th), speed * math.sin(th)]
    scale = max(speed, math.sqrt(g / alpha))

    def land(t, s):
        return s[1]
    land.terminal, land.direction = True, -1

    def apex(t, s):
        return s[3]
    apex.direction = -1

    def at_x(t, s):
        return s[0] - (x_target if x_target is not None else -1.0)
    at_x.direction = 1

    sol = solve_ivp(rhs(alpha, g, wind), (0.0, 1e4), s0, method="DOP853", rtol=1e-13,
                    atol=1e-14 * scale, events=(land, apex, at_x))
    T, end = sol.t_events[0][0], sol.y_events[0][0]
    if s0[3] > 0:
        ta, top = sol.t_events[1][0], sol.y_events[1][0]
    else:
        ta, top = 0.0, s0
    out = {"time": T, "range": end[0], "apex_time": ta, "apex_height": top[1],
           "apex_x": top[0], "apex_speed": math.hypot(top[2], top[3]),
           "impact_speed": math.hypot(end[2], end[3]),
           "impact_angle": math.degrees(math.atan2(end[3], end[2]))}
    if x_target is not None:
        out["at_x"] = (sol.t_events[2][0], sol.y_events[2][0][1]) if sol.t_events[2].size else None
    return out


def range_slope(speed, angle, alpha, g=G, height=0.0):
    """dR/dtheta [m/rad] from the variational equations at the landing event."""
    th = math.radians(angle)
    s0 = [0.0, height, speed * math.cos(th), speed * math.sin(th),
          0.0, 0.0, -speed * math.sin(th), speed * math.cos(th)]

    def land(t, s):
        return s[1]
    land.terminal, land.direction = True, -1
    sol = solve_ivp(rhs(alpha, g, sensitivity=True), (0.0, 1e4), s0, method="DOP853",
                    rtol=1e-13, atol=1e-14 * max(speed, 1.0), events=land)
    x, y, vx, vy, dx, dy, dvx, dvy = sol.y_events[0][0]
    return dx - vx * dy / vy   # dR = dx + vx dT, y(T) = 0 => dT = -dy/vy


def reference_optimal_angle(speed, alpha, g=G, height=0.0, guess=40.0):
    return brentq(lambda a: range_slope(speed, a, alpha, g, height), guess - 8, guess + 8,
                  xtol=1e-12)


