"""The launches where a step control that sees only the decay of the last
coefficients goes wrong: near-vertical and vertical launches, tail winds equal
to the horizontal speed, speeds from 1e-4 to 1e4 terminal velocities, launch
heights; against closed forms and independent solutions of the ORIGINAL
equations of motion (DOP853 event location, the 30-digit continuation)."""
import math

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import drag_series as ds
from conftest import ode
from drag_series import continuation as C


def vertical_relative_motion(ux0, uy0, alpha, g, t):
    r"""``(x, y, ux, uy)`` of the relative motion with ``|ux0| << uy0 > 0`` in
    closed form, to relative order ``(ux0/uy0)^2``: the vertical motion (rise
    :math:`u_y = v_t\tan(\theta - kt)`, fall :math:`u_y = -v_t\tanh(k(t-t_a))`,
    :math:`k = \sqrt{\alpha g}`), and :math:`u_x = u_{x,0} e^{-\alpha\ell}`
    with :math:`\ell` the vertical path length (from
    :math:`\dot u_x = -\alpha\|\mathbf u\|u_x`, :math:`\|\mathbf u\| = |u_y|`
    to that order), integrated in closed form for ``x``."""
    k, vt = math.sqrt(alpha * g), math.sqrt(g / alpha)
    t = np.asarray(t, dtype=float)
    th = math.atan(uy0 / vt)
    ta = th / k
    ya = -math.log(math.cos(th)) / alpha
    rise = t <= ta
    tr, tf = np.minimum(t, ta), np.maximum(t - ta, 0.0)

    def lsec(a):
        return np.log(1 / np.cos(a) + np.tan(a))

    y = np.where(rise, np.log(np.cos(th - k * tr) / math.cos(th)) / alpha,
                 ya - np.log(np.cosh(k * tf)) / alpha)
    uy = np.where(rise, vt * np.tan(th - k * tr), -vt * np.tanh(k * tf))
    c = ux0 * math.cos(th) / k
    x = np.where(rise, c * (lsec(th) - lsec(th - k * tr)),
                 c * lsec(th) + c * 2 * np.arctan(np.tanh(k * tf / 2)))
    ux = ux0 * np.exp(-alpha * np.where(rise, y, 2 * ya - y))
    return x, y, ux, uy


def relative_error(got, want):
    """Per component: max |got - want| / |want| (velocities and x: relative to
    themselves, however small; y relative to max(1, |y|))."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    errs = []
    for c in range(4):
        scale = np.abs(want[c]) if c in (0, 2) else np.maximum(1.0, np.abs(want[c]))
        with np.errstate(divide="ignore", invalid="ignore"):
            e = np.where(want[c] == got[c], 0.0, np.abs(got[c] - want[c]) / scale)
        errs.append(np.max(e))
    return np.array(errs)


T = np.linspace(0.0, 2.0, 41)


@pytest.mark.parametrize("ratio", [1e-300, 1e-20, 1e-16, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7])
def test_near_vertical_launch_against_the_closed_form(ratio):
    """ux0/|u0| down to 1e-300 (before: ux0 = 1e-9 had vx off by 6 %, y by 7e-3):
    every component, the horizontal ones relative to themselves, to 1e-12."""
    p = ds.QuadraticDrag(ratio, 1.0)
    want = vertical_relative_motion(ratio, 1.0, 1.0, 1.0, T)
    assert relative_error(p.trajectory(T), want).max() < 1e-12
    f = p.flight()
    ta = math.pi / 4
    assert abs(f.apex_time - ta) < 1e-13 and abs(f.apex_height - math.log(2) / 2) < 1e-13
    tf = ta + math.acosh(math.exp(math.log(2) / 2))
    assert abs(f.time - tf) < 1e-12 * tf


@pytest.mark.parametrize("ratio", [1e-6, 1e-4, 1e-2, 0.3, 1.0])
def test_steep_launches_against_dop853(ratio):
    """ux0/|u0| from 1e-6 to 1 against DOP853 (rtol 1e-13) on the original
    equations, each component relative to itself."""
    ux0, uy0 = ratio, math.sqrt(1 - ratio ** 2) if ratio < 1 else 0.0
    p = ds.QuadraticDrag(ux0, uy0, alpha=1.3, g=0.7)
    sol = solve_ivp(lambda t, s: p.equations_of_motion(t, s), (0, 2.0), [0, 0, ux0, uy0],
                    method="DOP853", rtol=1e-13, atol=1e-22, t_eval=T)
    assert relative_error(p.trajectory(T), sol.y).max() < 2e-11   # DOP853's own error


@pytest.mark.parametrize("Vy", [0.0, 0.6, -0.4])
def test_vertical_launch_is_the_closed_form(Vy):
    """ux0 = 0 exactly (90 degrees), with and without vertical wind: the rise
    (arctan) and the fall (artanh) in closed form, the step ending exactly at
    the apex where the drag reverses; x stays 0."""
    alpha, g, v0 = 0.8, 1.7, 2.5
    p = ds.QuadraticDrag.from_launch(v0, 90.0, alpha=alpha, g=g, fluid_velocity=(0.0, Vy))
    assert p.ux0 == 0.0
    x, y, vx, vy = p.trajectory(T)
    _, yr, _, uyr = vertical_relative_motion(0.0, v0 - Vy, alpha, g, T)
    assert np.all(x == 0) and np.all(vx == 0)
    assert np.max(np.abs(y - (yr + Vy * T)) / np.maximum(1, np.abs(y))) < 1e-13
    assert np.max(np.abs(vy - (uyr + Vy)) / np.maximum(1, np.abs(vy))) < 1e-13
    f = p.flight()
    k = math.sqrt(alpha * g)
    th = math.atan((v0 - Vy) / math.sqrt(g / alpha))
    want = brentq(lambda t: vertical_relative_motion(0.0, v0 - Vy, alpha, g, [t])[1][0]
                  + Vy * t, th / k + 1e-9, 50.0, xtol=1e-15, rtol=1e-15)
    assert abs(f.time - want) < 1e-12 * want
    assert f.range == 0.0 and f.impact_angle == -90.0


@pytest.mark.parametrize("ux0", [1e-19, 1e-15, 1e-9])
def test_drop_with_a_vanishing_horizontal_speed(ux0):
    """Released at its apex (uy0 = 0) from a height with a horizontal speed far
    below the terminal velocity: the fall y = h - ln cosh(t) (alpha = g = 1),
    u_x = u_x0 / cosh(t) (path length ln cosh t), to rounding."""
    p = ds.QuadraticDrag(ux0, 0.0)
    t = np.linspace(0.0, 3.0, 31)
    x, y, vx, vy = p.trajectory(t)
    assert np.max(np.abs(y + np.log(np.cosh(t)))) < 1e-14
    assert np.max(np.abs(vx * np.cosh(t) / ux0 - 1)) < 1e-13
    assert np.max(np.abs(x / ux0 - 2 * np.arctan(np.tanh(t / 2)))) < 1e-13
    f = p.flight(height=1.0)
    assert abs(f.time - math.acosh(math.e)) < 1e-14


def test_vertical_launch_downwards_and_at_rest_in_the_fluid():
    """A launch straight down, and one at rest relative to the fluid (u0 = 0,
    sigma = -omega exactly): the fall in closed form."""
    alpha, g = 1.0, 1.0
    for v0 in (0.0, 0.5, 3.0):
        p = ds.QuadraticDrag(0.0, -v0, alpha=alpha, g=g)
        x, y, vx, vy = p.trajectory(T)
        # the fall from u_y = -v0: artanh
        a = math.atanh(min(v0, 1.0)) if v0 < 1 else None
        if a is not None:
            want_vy = -np.tanh(T + a)
            want_y = -(np.log(np.cosh(T + a)) - math.log(math.cosh(a)))
        else:    # faster than terminal: coth
            b = math.atanh(1 / v0)
            want_vy = -1 / np.tanh(T + b)
            want_y = -(np.log(np.sinh(T + b)) - math.log(math.sinh(b)))
        assert np.max(np.abs(vy - want_vy)) < 1e-13 and np.max(np.abs(y - want_y)) < 1e-13
        assert np.all(x == 0)


@pytest.mark.parametrize("offset", [-1e-9, 0.0, 1e-9])
def test_tail_wind_equal_to_the_horizontal_speed(offset):
    """A tail wind within 1e-9 of the horizontal speed (before: 5 cm off in a
    40 m/s throw): the relative motion is near vertical, plus the drift."""
    v0, angle, vt, g = 40.0, 45.0, 40.0, 9.81
    alpha = g / vt ** 2
    Vx = v0 * math.cos(math.radians(angle)) * (1 + offset)
    p = ds.QuadraticDrag.from_launch(v0, angle, alpha=alpha, g=g, fluid_velocity=(Vx, 0.0))
    t = np.linspace(0.0, 5.0, 26)
    ux0, uy0 = float(p.ux0), float(p.uy0)
    xr, yr, uxr, uyr = vertical_relative_motion(ux0, uy0, alpha, g, t)
    want = (xr + Vx * t, yr, uxr + Vx, uyr)
    got = p.trajectory(t)
    for c in range(4):
        assert np.max(np.abs(got[c] - want[c]) / np.maximum(1, np.abs(want[c]))) < 1e-12
    f = p.flight()
    fx = vertical_relative_motion(ux0, uy0, alpha, g, [f.time])[0][0] + Vx * f.time
    assert abs(f.range - fx) < 1e-12 * f.range


@pytest.mark.parametrize("speed", [1e-4, 1e-2, 1.0, 1e2, 1e4])
@pytest.mark.parametrize("angle", [5.0, 60.0, 89.0])
def test_speeds_from_1e_4_to_1e4_terminal_velocities(speed, angle):
    """v0/v_t from 1e-4 to 1e4 against the 30-digit continuation (the state
    series with Taylor division, another algorithm), over the whole flight."""
    p = ds.QuadraticDrag.from_launch(speed, angle)
    t = np.array([1e-4, 1e-2, 0.3, 1.0, 3.0])
    with mpmath.workdps(30):
        ref = np.array([[float(v) for v in c] for c in p.trajectory(t, rtol=1e-25, dps=30)])
    got = np.array(p.trajectory(t))
    err = np.abs(got - ref) / np.maximum(1.0, np.abs(ref)).max(axis=1, keepdims=True)
    assert err.max() < 1e-12


@pytest.mark.parametrize("height", [0.0, 0.4, 5.0])
@pytest.mark.parametrize("v0, angle, wind", [(1.2, 35.0, (0.0, 0.0)), (3.0, 70.0, (-0.4, 0.1)),
                                             (0.5, -20.0, (0.2, 0.0))])
def test_flight_from_a_height_against_dop853_events(height, v0, angle, wind):
    """Every field of the flight from a launch height, against DOP853 event
    location; the same numbers from the float64 and the 30-digit paths."""
    p = ds.QuadraticDrag.from_launch(v0, angle, alpha=1.1, g=0.9, fluid_velocity=wind)
    if height == 0.0 and angle < 0:
        return                                 # lands at once: see the conventions test
    f = p.flight(height=height)
    ref = ode(v0, angle, 1.1, g=0.9, height=height, wind=wind)   # DOP853 events
    for name, want in ref.items():
        got = getattr(f, name)
        assert abs(got - want) <= 1e-10 * max(1.0, abs(want)), name
    with mpmath.workdps(30):
        fm = p.flight(height=height, dps=30, rtol=1e-25)
        for name in ref:
            assert abs(float(getattr(fm, name)) - getattr(f, name)) <= 1e-12 * max(
                1.0, abs(getattr(f, name))), name


def test_a_lane_that_cannot_be_computed_does_not_spoil_the_batch():
    """A launch that has not landed by t_max gets NaN entries and a warning
    naming it; the other launches of the batch are computed as alone."""
    p = ds.QuadraticDrag.from_launch(np.array([0.5, 20.0, 1.0]), 45.0)
    with pytest.warns(RuntimeWarning, match="1 of 3 launches did not land"):
        f = p.flight(t_max=2.0)
    assert np.isnan(f.time[1]) and np.isnan(f.range[1]) and np.isnan(f.impact_speed[1])
    for i in (0, 2):
        alone = p.launch(i).flight()
        assert f.time[i] == alone.time and f.range[i] == alone.range


def test_power_linear_drag_near_vertical():
    """The generic path (lazy engine, PowerLinearDrag with k = 1/2, beta = 0:
    quadratic drag) near vertical (before: 7e-5 off), and the 30-digit path."""
    b = 1e-9
    p = ds.PowerLinearDrag(b, 1.0, alpha=1.0, beta=0.0, k=0.5)
    want = vertical_relative_motion(b, 1.0, 1.0, 1.0, T)
    assert relative_error(p.trajectory(T), want).max() < 1e-11
    q = ds.QuadraticDrag(b, 1.0)
    with mpmath.workdps(30):
        got = [[float(v) for v in c] for c in q.trajectory(T, rtol=1e-25, dps=30)]
    assert relative_error(got, want).max() < 1e-14


@pytest.mark.parametrize("speed, angle", [(0.5, 2.0), (0.3, 3.0), (1.0, 0.5), (0.1, 10.0)])
def test_flight_within_its_first_step(speed, angle):
    """Short, flat flights that land inside the first step (the root of the
    landing then starts from the ground at the step's start) against DOP853
    event location."""
    p = ds.QuadraticDrag.from_launch(speed, angle)
    f, ref = p.flight(), ode(speed, angle, 1.0, g=1.0)
    assert C.step_times(p, 10.0)[1] > f.time
    for name in ("time", "range", "impact_speed", "impact_angle", "apex_height"):
        assert abs(getattr(f, name) - ref[name]) <= 1e-10 * abs(ref[name]), name
