r"""Beyond the radius: the whole flight from the series, by re-expansion.

The paper's series for the resolvent (``eq:Phiterms``) converges only in a disk
:math:`|t| < R` of the complex time plane, whose radius is set by the nearest
complex singularity of the motion (a branch point of
:math:`\|\mathbf u\| = \sqrt{u_x^2+u_y^2}`, where :math:`u_y/u_x = \pm i`).  A
whole flight usually lasts longer than :math:`R`.  This module continues the
solution analytically, the way Taylor integrators do (Jorba & Zou 2005,
heyoka): step from :math:`t_k` to :math:`t_{k+1} = t_k + h_k` *inside* the disk
of the current series, and restart the series there.

Restart
    The equations of motion of a uniform fluid are autonomous in
    :math:`\mathbf u`: the motion after :math:`t_k` is a new launch with
    :math:`\mathbf u_0 = \mathbf u(t_k)`, whose resolvent starts again at
    :math:`\Phi = 0`, :math:`\phi = 1` (``eq:basicproblemreducephi``).  Each
    problem class says how to restart through the hooks
    ``Problem._restart_values`` and ``Problem._state_series``.

Series of one step
    :math:`\Phi` from its resolvent equation, then by Taylor division
    :math:`u_x = u_{x,0}/\phi`, :math:`u_y = (u_{y,0}-g\Phi)/\phi`
    (``eq:basicproblemxcompform``, ``eq:basicproblemycompform``),
    :math:`v = u + V`, and the position by term-wise integration
    :math:`x = x_k + \int_0^\tau v_x`, :math:`y = y_k + \int_0^\tau v_y`.
    This is what the ``dps`` path and the float64 path of problems without a
    compiled stepper do (:func:`state_coefficients`).

The compiled stepper (quadratic drag in float64)
    A problem whose :meth:`~drag_series.problem.Problem.kernel_parameters`
    is not None runs in float64 on :mod:`drag_series.kernels.quadratic`: the
    resolvent's series only, the velocity as the paper's ratio of series,
    the position by Gauss-Legendre quadrature, and a step control that also
    knows the distance to the nearest branch point of the speed.  Its default
    order is :func:`resolvent_order` (20 at ``rtol = 1e-12``).

Step size (from the last two coefficients)
    For every group of series :math:`G` that is evaluated (position
    :math:`(x, y)`, velocity :math:`(v_x, v_y)`, and the resolvent through
    :math:`\phi = \dot\Phi`, the series the velocity is divided by, truncated
    where the velocity uses it) and
    :math:`n \in \{N-1, N\}` the step must satisfy
    :math:`\|G_n\| h^n \le \varepsilon \max(\|G_0\|, \|G_1\| h)`, i.e. the last
    terms are below the relative tolerance of the value *or* of its change
    over the step (so that a velocity passing through zero does not stall the
    step).  Solving for :math:`h` and taking a safety factor :data:`SAFETY`
    gives :func:`step_size`.  The order is Jorba & Zou's
    :math:`N = \lceil -\ln\varepsilon/2 + 1\rceil` (:func:`default_order`):
    15 for :math:`\varepsilon = 10^{-12}`, 30 for :math:`10^{-25}`.

Batch
    ``M`` launches (arrays of shape ``(M,)``) are integrated in one vectorized
    pass: every launch has its own step sizes, all launches take their
    :math:`k`-th step together, and a launch leaves the pass when it is done.

Precision
    ``dps=None`` works in float64 and returns float64 arrays.  ``dps=d`` runs
    the same algorithm on mpmath numbers at ``d`` digits, launch by launch
    (the problem's ``_mp_state_coefficients``: for quadratic drag the
    recurrences on lists with the sums by ``mpmath.fdot``, for the others
    the lazy engine), and returns numpy
    *object* arrays of ``mpmath.mpf``.  These carry ``d`` digits; print or
    combine them inside ``mpmath.workdps(d)`` to see or keep them all.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import mpmath
import numpy as np

from . import _validate as check
from . import taylor
from .kernels import KAPPA

__all__ = [
    "trajectory",
    "flight",
    "Flight",
    "default_order",
    "step_size",
    "resolvent_order",
    "state_coefficients",
    "pade_state",
    "step_times",
    "reference_flight",
    "SAFETY",
    "CHUNK",
]

#: safety factor on the step size of :func:`step_size`
SAFETY = 0.9
#: launches per vectorized block of the float64 path without a compiled
#: stepper (keeps the coefficient arrays of a block in the CPU cache)
CHUNK = 4096
_TINY = np.finfo(float).tiny
_LOG_SAFETY = math.log(SAFETY)
#: up to this many digits, the ``dps`` trajectory of a problem with a compiled
#: stepper runs on its double-double version (:mod:`drag_series.kernels.quadratic_dd`,
#: about 31 digits), above it on mpmath
DOUBLE_DOUBLE_DPS = 30
#: components of the state, in this order
STATE = ("x", "y", "vx", "vy")
_MAX_STEPS = 100_000


# ---------------------------------------------------------------------------
# input checks
# ---------------------------------------------------------------------------
def _check_rtol(rtol, dps):
    try:
        value = float(rtol)
    except (TypeError, ValueError):
        raise ValueError(f"rtol must be a real number in (0, 1), got {rtol!r}") from None
    if not (0 < value < 1):
        raise ValueError(f"rtol must lie in (0, 1), got {rtol!r}")
    floor = 1e-15 if dps is None else 10.0 ** (1 - dps)
    if value < floor:
        where = "float64" if dps is None else f"dps={dps}"
        raise ValueError(f"rtol must be >= {floor:g} at {where} (the working precision "
                         f"cannot honour a smaller tolerance), got {rtol!r}")
    return value


def default_order(rtol: float) -> int:
    r"""Jorba & Zou's optimal order :math:`N = \lceil -\ln\varepsilon/2 + 1\rceil`
    (cost per unit time :math:`\propto N^2\varepsilon^{-1/N}`, minimal near
    :math:`N = -\ln\varepsilon/2`)."""
    rtol = _check_rtol(rtol, 10 ** 6)
    return int(math.ceil(-math.log(rtol) / 2 + 1))


def resolvent_order(rtol: float) -> int:
    r"""Default order :math:`N = \lceil 0.72\,\ln(1/\varepsilon)\rceil` of the
    compiled stepper (20 for :math:`\varepsilon = 10^{-12}`).

    Its step costs :math:`\approx N^2/2` multiply-adds per launch for the
    series plus terms linear in :math:`N` (node evaluation, step control), so
    the optimum lies above Jorba & Zou's :math:`-\ln\varepsilon/2` (which
    assumes a cost :math:`\propto N^2` only).  The factor is the measured
    optimum of ``benchmarks/bench_trajectory.py`` (times within 3 % for
    :math:`N = 18..22` at :math:`\varepsilon = 10^{-12}`)."""
    rtol = _check_rtol(rtol, 10 ** 6)
    return max(4, int(math.ceil(0.72 * -math.log(rtol))))


def _has_kernel(problem, dps) -> bool:
    """Whether the float64 path of ``problem`` runs on a compiled stepper
    (the problem's :meth:`~drag_series.problem.Problem.kernel_parameters`)."""
    return dps is None and problem.kernel_parameters() is not None


def _check_order(order, rtol, resolvent: bool = False):
    if order is None:
        return resolvent_order(rtol) if resolvent else default_order(rtol)
    order = check.order(order)
    if order < 4:
        raise ValueError(f"order must be an integer >= 4 (the step size uses the "
                         f"coefficients N-1 and N), got {order!r}")
    return order


# ---------------------------------------------------------------------------
# the series of one step (any problem, through its hooks)
# ---------------------------------------------------------------------------
def state_coefficients(problem, values: dict, x0, y0, order: int):
    r"""Taylor coefficients of one step from the lazy engine (any problem class).

    ``values`` are the problem's parameter values (float64 arrays of shape
    ``(M,)``) of the launch that starts at :math:`(x_0, y_0)`; the series are
    those of the problem's ``_state_series`` hook.  Returns ``(Z, R)``: ``Z``
    of shape ``(order+1, 4, M)`` holds the coefficients of ``(x, y, vx, vy)``,
    ``R`` of shape ``(order+1, 1, M)`` those of :math:`\phi = \dot\Phi`.
    """
    series = problem._state_series(values, x0, y0)
    m = np.shape(x0)[0]

    def stack(s):
        return np.stack([np.broadcast_to(np.asarray(c, dtype=float), (m,))
                         for c in s.coefficients(order)])

    Z = np.stack([stack(series[name]) for name in STATE], axis=1)
    R = stack(series["phi"])[:, None, :]
    return Z, R


# ---------------------------------------------------------------------------
# step size
# ---------------------------------------------------------------------------
def step_size(Z, R, rtol: float):
    r"""Per-launch step sizes from the last two coefficients of every series.

    ``Z`` (``(N+1, 4, M)``: x, y, vx, vy) and ``R`` (``(N+1, c, M)``: the
    resolvent's :math:`\phi`) are the coefficients of one step.  For each group
    ``G`` -- position ``(x, y)``, velocity ``(vx, vy)``, :math:`\phi` -- with max-norms
    :math:`a_j = \|G_j\|`, and :math:`n \in \{N-1, N\}`, the step satisfies
    :math:`a_n h^n \le \varepsilon\max(a_0, a_1 h)`, i.e.

    .. math::
        h \le \max\Bigl(\bigl(\tfrac{\varepsilon a_0}{a_n}\bigr)^{1/n},
                        \bigl(\tfrac{\varepsilon a_1}{a_n}\bigr)^{1/(n-1)}\Bigr),

    and the result is :data:`SAFETY` times the smallest bound (Jorba & Zou 2005,
    with the last terms of the series as the error estimate).  A group whose
    last coefficients vanish (an exact polynomial) sets no bound: the result is
    ``inf`` when no group sets one.
    """
    N = Z.shape[0] - 1
    rows = [0, 1, N - 1, N]
    m = Z.shape[2]
    norms = np.empty((4, 3, m))                                   # (coefficient, group, M)
    sel = Z[rows]
    np.abs(sel, out=sel)
    np.max(sel.reshape(4, 2, 2, m), axis=2, out=norms[:, 0:2])    # position, velocity
    np.max(np.abs(R[rows]), axis=1, out=norms[:, 2])              # phi
    unbounded = ~np.any(norms[2:] > 0, axis=(0, 1))               # exact polynomials
    # a vanishing norm becomes the smallest normal number: its bound is then
    # ~ exp(708/n) times the others, i.e. no bound
    logs = np.log(np.maximum(norms, np.finfo(float).tiny))
    log_an = logs[2:]                                             # (2, 3, M)
    n = np.array([N - 1.0, N])[:, None, None]
    log_eps = math.log(rtol)
    log_h = np.fmax((log_eps + logs[0] - log_an) / n, (log_eps + logs[1] - log_an) / (n - 1))
    h = SAFETY * np.exp(log_h.min(axis=(0, 1)))
    h[unbounded] = np.inf
    return h


def _evaluate(Z, tau):
    """Horner evaluation of coefficient arrays ``(N+1, c, P)`` at per-lane ``tau`` (P,)."""
    acc = Z[-1].copy()
    for k in range(Z.shape[0] - 2, -1, -1):
        acc *= tau
        acc += Z[k]
    return acc


def _evaluate_with_derivative(c, tau):
    """Value and derivative of polynomials ``c`` (N+1, P) at ``tau`` (P,)."""
    f = c[-1].copy()
    df = np.zeros_like(f)
    for k in range(c.shape[0] - 2, -1, -1):
        df *= tau
        df += f
        f *= tau
        f += c[k]
    return f, df


# ---------------------------------------------------------------------------
# the float64 batch driver
# ---------------------------------------------------------------------------
class _Launches:
    """Parameter values, state and time of a (compacted) set of launches."""

    def __init__(self, problem):
        self.problem = problem
        M = _batch_size(problem)
        self.M = M
        self.values = {k: np.broadcast_to(np.asarray(v, dtype=float), (M,)).copy()
                       for k, v in problem._values().items()}
        self.state = np.stack([np.broadcast_to(np.asarray(c, dtype=float), (M,))
                               for c in problem.initial_state()]).astype(float)
        self.restart = problem._restart_values

        def coefficients(values, state, order):
            return state_coefficients(problem, values, state[0], state[1], order)
        self.coefficients = coefficients


class _ApexBranch:
    r"""The branch points of the speed near the apex of the relative motion, for
    the step control of the drivers on state series (uniform fluids).

    As in the compiled stepper (:mod:`drag_series.kernels.quadratic`): near the
    apex :math:`t_a` of the relative motion (:math:`u_y = 0`, where
    :math:`\dot u_y = -g` for any drag along :math:`-\mathbf u`) the speed has
    branch points at :math:`t_a \pm i|u_x(t_a)|/g`, which the decay of the last
    coefficients does not see when :math:`u_x` is small; a step is at most
    :data:`~drag_series.kernels.KAPPA` times their distance.  ``lib`` is numpy
    (arrays of lanes) or mpmath (one launch)."""

    def __init__(self, problem, state, lib):
        # a uniform fluid (a problem that does not depend on the position)
        self.active = bool(problem.translation_invariant)
        if not self.active:
            return
        self.V = problem.fluid_velocity
        ux, uy = state[2] - self.V[0], state[3] - self.V[1]
        self.lib = lib
        if lib is np:
            self.g = float(problem.g)
            down = uy <= 0
            self.t_apex = np.where(down, uy / self.g, np.nan)   # behind: gravity alone
            self.delta = np.where(down, np.abs(ux) / self.g, 0.0)
        else:
            self.g = mpmath.mpf(float(problem.g))
            self.t_apex = uy / self.g if uy <= 0 else None
            self.delta = abs(ux) / self.g

    def bound(self, t, h, Z):
        """The step sizes ``h`` cut to KAPPA times the distance to the branch points
        (``Z``: the step's coefficients of x, y, vx, vy)."""
        if not self.active:
            return h
        Vx, Vy = self.V
        if self.lib is np:
            reach = h / KAPPA
            uy = Z[:, 3].copy()
            uy[0] -= Vy
            near = (uy[0] > 0) & np.isfinite(reach)
            if near.any():
                near &= _evaluate(uy[:, None, :], reach)[0] <= 0
            if near.any():
                i = np.nonzero(near)[0]
                tau = _first_root(uy[:, i], reach[i])
                ux = _evaluate(Z[:, 2:3, i], tau)[0] - Vx
                self.t_apex[i] = t[i] + tau
                self.delta[i] = np.abs(ux) / self.g
            known = np.isfinite(self.t_apex)
            d = np.hypot(self.t_apex - t, self.delta)
            return np.where(known & (self.delta > 0), np.minimum(h, KAPPA * d), h)
        uy = [Z[3][0] - Vy] + list(Z[3][1:])
        reach = h / KAPPA
        if uy[0] > 0 and reach < mpmath.inf and taylor.horner(uy, reach) <= 0:
            tau = _first_root_mp(uy, reach)
            self.t_apex = t + tau
            self.delta = abs(taylor.horner(Z[2], tau) - Vx) / self.g
        if self.t_apex is None or self.delta == 0:
            return h
        return min(h, KAPPA * mpmath.hypot(self.t_apex - t, self.delta))

    def keep(self, mask):
        """Drop the lanes that are done (numpy)."""
        if self.active:
            self.t_apex, self.delta = self.t_apex[mask], self.delta[mask]


def _march(launches, t_end, order, rtol, on_step):
    """Step all launches from t = 0 until ``t_end`` (per launch, may be inf) or
    until ``on_step`` says a launch is done.

    ``on_step(lanes, t0, t1, Z, start, end)`` is called for every step with the
    original indices ``lanes`` of the launches in the step, the step's time
    interval ``[t0, t1]``, its coefficients ``Z`` (``(N+1, 4, m)``), and the
    states at both ends; it returns a boolean mask of launches that are done
    (or None).  Launches are processed in blocks of :data:`CHUNK`.
    """
    M = launches.M
    t_end = np.broadcast_to(np.asarray(t_end, dtype=float), (M,))
    for lo in range(0, M, CHUNK):
        idx = np.arange(lo, min(M, lo + CHUNK))
        lanes = idx[t_end[idx] > 0]
        values = {k: v[lanes] for k, v in launches.values.items()}
        state = launches.state[:, lanes]
        t = np.zeros(lanes.size)
        tend = t_end[lanes]
        branch = _ApexBranch(launches.problem, state, np)
        steps = 0
        while lanes.size:
            Z, R = launches.coefficients(values, state, order)
            h = branch.bound(t, step_size(Z, R, rtol), Z)
            remaining = tend - t
            if np.isinf(remaining).any():
                # no end time: an exact polynomial step (no bound) is capped by
                # four times the time scale |v| / |dv/dt| of the velocity
                cap = 4 * (np.abs(Z[0, 2:4]).max(axis=0) / np.abs(Z[1, 2:4]).max(axis=0))
                h = np.where(np.isinf(h), cap, h)
            last = h >= remaining
            h = np.where(last, remaining, h)
            t1 = np.where(last, tend, t + h)
            bad = ~(h > 0) | ~np.isfinite(h) | ~(t1 > t)
            if bad.any():
                i = int(np.argmax(bad))
                raise RuntimeError(f"continuation stalled for launch {lanes[i]} at t = "
                                   f"{t[i]!r} (step size {h[i]!r})")
            end = _evaluate(Z, h)
            done = on_step(lanes, t, t1, Z, state, end)
            done = last if done is None else (last | done)
            state, t = end, t1
            values = launches.restart(values, state)
            if done.any():
                keep = ~done
                lanes, t, tend, state = lanes[keep], t[keep], tend[keep], state[:, keep]
                values = {k: v[keep] for k, v in values.items()}
                branch.keep(keep)
            steps += 1
            if steps > _MAX_STEPS:
                raise RuntimeError(
                    f"{lanes.size} launches unfinished after {_MAX_STEPS} steps (t = "
                    f"{t.min():g}); raise the order, or give flight() a t_max")


def _sample_pairs(first, count):
    """Lane and sample index of every (lane, sample) pair, where lane ``i``
    owns the samples ``first[i] .. first[i] + count[i] - 1``."""
    sel = np.nonzero(count)[0]
    rep = np.repeat(sel, count[sel])
    offset = np.repeat(np.cumsum(count[sel]) - count[sel], count[sel])
    return rep, first[rep] + (np.arange(rep.size) - offset)


def _trajectory_float(problem, T, rtol, order, threads=None):
    if _has_kernel(problem, None):
        return _trajectory_kernel(problem, T, rtol, order, threads)
    launches = _Launches(problem)
    M, K = launches.M, T.size
    out = np.empty((4, M, K))
    zeros = int(np.searchsorted(T, 0.0, side="right"))
    out[:, :, :zeros] = launches.state[:, :, None]
    if zeros == K:
        return out

    def on_step(lanes, t0, t1, Z, start, end):
        lo = np.searchsorted(T, t0, side="right")
        hi = np.searchsorted(T, t1, side="right")
        count = hi - lo
        if count.any():
            rep, j = _sample_pairs(lo, count)
            out[:, lanes[rep], j] = _evaluate(Z[:, :, rep], T[j] - t0[rep])
        return None

    _march(launches, T[-1], order, rtol, on_step)
    return out


# ---------------------------------------------------------------------------
# the float64 path of problems with a compiled stepper (quadratic drag)
# ---------------------------------------------------------------------------
def _kernel_launches(problem, height=0.0):
    """The problem's compiled-stepper data (see :meth:`Problem.kernel_parameters`)
    and the contiguous arrays the kernel takes."""
    spec = problem.kernel_parameters()
    M = _batch_size(problem)
    ux0 = np.ascontiguousarray(np.broadcast_to(np.asarray(spec["ux0"], dtype=float), (M,)))
    uy0 = np.ascontiguousarray(np.broadcast_to(np.asarray(spec["uy0"], dtype=float), (M,)))
    y0 = np.ascontiguousarray(np.broadcast_to(np.asarray(height, dtype=float), (M,)))
    return spec, ux0, uy0, y0


def _batch_size(problem) -> int:
    return int(np.prod(problem.batch_shape, dtype=int)) if problem.batch_shape else 1


def _report_failures(status, what):
    """Warn about the launches the kernel could not compute (their results are NaN)."""
    from .kernels.quadratic import STATUS
    bad = np.nonzero(status)[0]
    if bad.size:
        reasons = ", ".join(sorted({STATUS[int(c)] for c in status[bad]}))
        shown = ", ".join(str(int(i)) for i in bad[:10]) + (", ..." if bad.size > 10 else "")
        warnings.warn(f"{what}: {bad.size} of {status.size} launches could not be computed "
                      f"({reasons}); their entries are NaN (launch indices {shown})",
                      RuntimeWarning, stacklevel=4)


def _trajectory_kernel(problem, T, rtol, order, threads):
    from .kernels import quadratic as kernel
    spec, ux0, uy0, y0 = _kernel_launches(problem)
    out, status = kernel.run("trajectory", ux0, uy0, y0, spec["alpha"], spec["g"],
                             spec["fluid_velocity"], rtol, order, T=T, threads=threads)
    _report_failures(status, "trajectory")
    return out


# ---------------------------------------------------------------------------
# root finding on the polynomial of a step (for flight)
# ---------------------------------------------------------------------------
def _first_root(c, h):
    r"""The root in :math:`(0, h]` of each polynomial ``c[:, i]`` (``(N+1, P)``)
    with ``f(0) > 0 >= f(h)``: Newton's method safeguarded by bisection on the
    bracket, to full float64 precision."""
    lo = np.zeros_like(h)
    hi = h.copy()
    f0 = c[0]
    fh = _evaluate(c[:, None, :], h)[0]
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.where(f0 - fh > 0, h * f0 / (f0 - fh), 0.5 * h)
    for _ in range(200):
        f, df = _evaluate_with_derivative(c, tau)
        pos = f > 0
        lo = np.where(pos, tau, lo)
        hi = np.where(pos, hi, tau)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = tau - f / df
        ok = (newton > lo) & (newton < hi)
        new = np.where(ok, newton, 0.5 * (lo + hi))
        new = np.where(f == 0, tau, new)
        if np.all(np.abs(new - tau) <= 2 * np.finfo(float).eps * np.abs(tau)) or \
                np.all(hi - lo <= 2 * np.finfo(float).eps * hi):
            tau = new
            break
        tau = new
    return tau


def _deflated(c, ground):
    """Coefficients of ``(f(t) - f(0)) / t`` where ``ground`` (f(0) == 0 exactly)."""
    if not ground.any():
        return c
    c = c.copy()
    shifted = np.concatenate([c[1:], np.zeros_like(c[:1])])
    c[:, ground] = shifted[:, ground]
    return c


@dataclass
class Flight:
    r"""Landing and apex of a flight (see :func:`flight`).

    ``time``: landing time (``y = 0``, ``y`` decreasing); ``range``: ``x`` at
    landing; ``apex_time``, ``apex_height``, ``apex_x``: time, ``y`` (above
    the ground) and ``x`` where ``vy = 0`` (``vy`` decreasing);
    ``apex_speed``: the speed :math:`\|\mathbf v\|` there; ``impact_speed``,
    ``impact_angle``: the speed and the angle of the velocity below the
    horizontal at landing (degrees, negative when descending).  Arrays of the
    batch shape (float64, or object arrays of ``mpmath.mpf`` when ``dps`` is
    set); NaN where no landing was found before ``t_max``.
    """

    time: np.ndarray
    range: np.ndarray
    apex_time: np.ndarray
    apex_height: np.ndarray
    apex_x: np.ndarray
    apex_speed: np.ndarray
    impact_speed: np.ndarray
    impact_angle: np.ndarray


def _flight_fields(land_t, land_x, apex_t, apex_y, apex_x, apex_vx, impact_vx, impact_vy, lib):
    """The :class:`Flight` fields (as a list) from the event values; ``lib``
    is numpy for float64 arrays, mpmath for one launch in mpmath numbers."""
    if lib is np:
        with np.errstate(invalid="ignore"):
            speed = np.hypot(impact_vx, impact_vy)
            angle = np.degrees(np.arctan2(impact_vy, impact_vx))
        return [land_t, land_x, apex_t, apex_y, apex_x, np.abs(apex_vx), speed, angle]
    nan = mpmath.nan
    if land_t is None:
        land = [nan, nan, nan, nan]
    else:
        land = [land_t, land_x, mpmath.hypot(impact_vx, impact_vy),
                mpmath.degrees(mpmath.atan2(impact_vy, impact_vx))]
    if apex_t is None:
        apex = [nan, nan, nan, nan]
    else:
        apex = [apex_t, apex_y, apex_x, abs(apex_vx)]
    return land[:2] + apex + land[2:]


def _check_height(problem, height):
    height = check.nonnegative("height", height, scalar=True)
    if height and not problem.translation_invariant:
        raise ValueError(f"height must be 0 for {type(problem).__name__}: its equations "
                         f"depend on y, so the launch height is a parameter of the "
                         f"problem itself, got height = {height!r}")
    return height


def _flight_float(problem, rtol, order, t_max, height, threads=None):
    if _has_kernel(problem, None):
        return _flight_kernel(problem, rtol, order, t_max, height, threads)
    launches = _Launches(problem)
    M = launches.M
    launches.state[1] += height
    x0, y0, vx0, vy0 = launches.state
    if np.any(y0 < 0):
        raise ValueError("flight needs a launch at or above the ground y = 0")
    nan = np.full(M, np.nan)
    ev = {k: nan.copy() for k in ("land_t", "land_x", "apex_t", "apex_y", "apex_x",
                                  "apex_vx", "impact_vx", "impact_vy")}
    down = vy0 <= 0
    ev["apex_t"][down], ev["apex_y"][down] = 0.0, y0[down]
    ev["apex_x"][down] = x0[down]
    ev["apex_vx"][down] = np.hypot(vx0, vy0)[down]
    grounded = (y0 == 0) & down
    ev["land_t"][grounded], ev["land_x"][grounded] = 0.0, x0[grounded]
    ev["impact_vx"][grounded], ev["impact_vy"][grounded] = vx0[grounded], vy0[grounded]

    def on_step(lanes, t0, t1, Z, start, end):
        h = t1 - t0
        # apex: vy from > 0 to <= 0 inside the step
        up = np.isnan(ev["apex_t"][lanes]) & (start[3] > 0) & (end[3] <= 0)
        if up.any():
            i = np.nonzero(up)[0]
            tau = _first_root(Z[:, 3, i], h[i])
            at = _evaluate(Z[:, :, i], tau)
            k = lanes[i]
            ev["apex_t"][k] = t0[i] + tau
            ev["apex_x"][k], ev["apex_y"][k], ev["apex_vx"][k] = at[0], at[1], at[2]
        # landing: airborne at the start, y <= 0 at the end
        airborne = (start[1] > 0) | ((start[1] == 0) & (start[3] > 0))
        hit = airborne & (end[1] <= 0)
        if hit.any():
            i = np.nonzero(hit)[0]
            c = _deflated(Z[:, 1, i], start[1, i] == 0)
            tau = _first_root(c, h[i])
            at = _evaluate(Z[:, :, i], tau)
            k = lanes[i]
            ev["land_t"][k] = t0[i] + tau
            ev["land_x"][k], ev["impact_vx"][k], ev["impact_vy"][k] = at[0], at[2], at[3]
        return hit

    t_end = np.where(grounded, 0.0, np.inf if t_max is None else t_max)
    _march(launches, t_end, order, rtol, on_step)
    missing = np.isnan(ev["land_t"])
    if missing.any():
        warnings.warn(f"{int(missing.sum())} of {M} launches did not land before "
                      f"t_max = {t_max}; their entries are NaN", RuntimeWarning, stacklevel=3)
        for k in ("land_x", "impact_vx", "impact_vy"):
            ev[k][missing] = np.nan
    return _flight_fields(*ev.values(), lib=np)


def _flight_kernel(problem, rtol, order, t_max, height, threads):
    from .kernels import quadratic as kernel
    spec, ux0, uy0, y0 = _kernel_launches(problem, height)
    out, status = kernel.run("flight", ux0, uy0, y0, spec["alpha"], spec["g"],
                             spec["fluid_velocity"], rtol, order,
                             t_max=math.inf if t_max is None else t_max, threads=threads)
    not_landed = status == 3
    if not_landed.any():
        warnings.warn(f"{int(not_landed.sum())} of {status.size} launches did not land "
                      f"before t_max = {t_max}; their entries are NaN", RuntimeWarning,
                      stacklevel=3)
    _report_failures(np.where(not_landed, 0, status), "flight")
    return _flight_fields(*out, lib=np)


# ---------------------------------------------------------------------------
# the mpmath driver (launch by launch, lazy engine)
# ---------------------------------------------------------------------------
def _mp_state(problem, i, dps):
    values = problem._element(i)
    state = [float(np.broadcast_to(np.asarray(c, dtype=float), problem.batch_shape)[i]
                   if i is not None else np.asarray(c, dtype=float))
             for c in problem.initial_state()]
    with mpmath.workdps(dps):
        return ({k: mpmath.mpf(v) for k, v in values.items()},
                [mpmath.mpf(s) for s in state])


def _mp_norm(cs):
    return max(abs(c) for c in cs)


def _mp_step(problem, values, state, order, rtol):
    """Coefficients (lists per component of x, y, vx, vy) and step size of one
    mp step, at the current working precision."""
    Z, R = problem._mp_state_coefficients(values, state[0], state[1], order)
    N = order
    h = mpmath.inf
    for group in ((Z[0], Z[1]), (Z[2], Z[3]), (R,)):
        a = [_mp_norm([G[j] for G in group]) for j in (0, 1, N - 1, N)]
        for n, an in ((N - 1, a[2]), (N, a[3])):
            if an == 0:
                continue
            ha = (rtol * a[0] / an) ** (mpmath.mpf(1) / n) if a[0] > 0 else mpmath.mpf(0)
            hb = (rtol * a[1] / an) ** (mpmath.mpf(1) / (n - 1)) if a[1] > 0 else mpmath.mpf(0)
            h = min(h, max(ha, hb))
    return Z, SAFETY * h


def _mp_march(problem, values, state, t_end, order, rtol, on_step):
    """Scalar analogue of :func:`_march` for one launch in mpmath."""
    restart = problem._restart_values
    t = mpmath.mpf(0)
    branch = _ApexBranch(problem, state, mpmath)
    steps = 0
    while t < t_end:
        Z, h = _mp_step(problem, values, state, order, rtol)
        h = branch.bound(t, h, Z)
        remaining = t_end - t
        if h == mpmath.inf:
            if remaining == mpmath.inf:
                h = 4 * max(abs(Z[2][0]), abs(Z[3][0])) / max(abs(Z[2][1]), abs(Z[3][1]))
            else:
                h = remaining
        if not h > 0:
            raise RuntimeError(f"continuation stalled at t = {t}")
        last = h >= remaining
        if last:
            h = remaining
        t1 = t_end if last else t + h
        end = [taylor.horner(c, h) for c in Z]
        done = on_step(t, t1, Z, state, end)
        state, t = end, t1
        values = restart(values, state)
        steps += 1
        if done:
            break
        if steps > _MAX_STEPS:
            raise RuntimeError(f"launch unfinished after {_MAX_STEPS} steps (t = {t}); "
                               f"raise the order, or give flight() a t_max")


def _trajectory_mp(problem, T, rtol, order, dps):
    M = _batch_size(problem)
    K = T.size
    out = np.empty((4, M, K), dtype=object)
    with mpmath.workdps(dps):
        Tmp = [mpmath.mpf(float(tt)) for tt in T]
        for i in range(M):
            values, state = _mp_state(problem, i if problem.batch_shape else None, dps)
            j0 = int(np.searchsorted(T, 0.0, side="right"))
            for j in range(j0):
                out[:, i, j] = state
            pointer = [j0]

            def on_step(t0, t1, Z, start, end):
                j = pointer[0]
                while j < K and Tmp[j] <= t1:
                    out[:, i, j] = [taylor.horner(c, Tmp[j] - t0) for c in Z]
                    j += 1
                pointer[0] = j
                return False

            if j0 < K:
                _mp_march(problem, values, state, Tmp[-1], order, rtol, on_step)
    return out


def _first_root_mp(c, h):
    """Scalar safeguarded Newton for the root in (0, h] of the polynomial c."""
    lo, hi = mpmath.mpf(0), h
    f0, fh = c[0], taylor.horner(c, h)
    tau = h * f0 / (f0 - fh) if f0 - fh > 0 else h / 2
    dc = [k * c[k] for k in range(1, len(c))]
    eps = mpmath.mpf(2) ** (-mpmath.mp.prec + 2)
    for _ in range(400):
        f = taylor.horner(c, tau)
        df = taylor.horner(dc, tau)
        if f > 0:
            lo = tau
        else:
            hi = tau
        if f == 0:
            return tau
        new = tau - f / df if df != 0 else (lo + hi) / 2
        if not (lo < new < hi):
            new = (lo + hi) / 2
        if abs(new - tau) <= eps * abs(tau) or hi - lo <= eps * hi:
            return new
        tau = new
    return tau


def _flight_mp(problem, rtol, order, dps, t_max, height):
    M = _batch_size(problem)
    res = np.empty((8, M), dtype=object)
    missing = 0
    with mpmath.workdps(dps):
        for i in range(M):
            values, state = _mp_state(problem, i if problem.batch_shape else None, dps)
            state[1] += mpmath.mpf(height)
            x0, y0, vx0, vy0 = state
            if y0 < 0:
                raise ValueError("flight needs a launch at or above the ground y = 0")
            r = {"land": None, "apex": None}
            if vy0 <= 0:
                r["apex"] = (mpmath.mpf(0), x0, y0, mpmath.hypot(vx0, vy0))
            if y0 == 0 and vy0 <= 0:
                r["land"] = (mpmath.mpf(0), x0, vx0, vy0)
            else:
                def on_step(t0, t1, Z, start, end):
                    h = t1 - t0
                    if r["apex"] is None and start[3] > 0 and end[3] <= 0:
                        tau = _first_root_mp(Z[3], h)
                        at = [taylor.horner(c, tau) for c in Z]
                        r["apex"] = (t0 + tau, at[0], at[1], at[2])
                    airborne = start[1] > 0 or (start[1] == 0 and start[3] > 0)
                    if airborne and end[1] <= 0:
                        c = Z[1][1:] + [0 * Z[1][0]] if start[1] == 0 else Z[1]
                        tau = _first_root_mp(c, h)
                        at = [taylor.horner(c, tau) for c in Z]
                        r["land"] = (t0 + tau, at[0], at[2], at[3])
                        return True
                    return False

                t_end = mpmath.inf if t_max is None else mpmath.mpf(t_max)
                _mp_march(problem, values, state, t_end, order, rtol, on_step)
            missing += r["land"] is None
            land = r["land"] or (None,) * 4
            apex = r["apex"] or (None,) * 4
            res[:, i] = _flight_fields(land[0], land[1], apex[0], apex[2], apex[1], apex[3],
                                       land[2], land[3], lib=mpmath)
    if missing:
        warnings.warn(f"{missing} of {M} launches did not land before t_max = {t_max}; "
                      f"their entries are NaN", RuntimeWarning, stacklevel=3)
    return res


# ---------------------------------------------------------------------------
# public API
# ---------------------------------------------------------------------------
def trajectory(problem, t, rtol: float = 1e-12, dps: int | None = None,
               order: int | None = None, threads: int | None = None):
    r"""The state ``(x, y, vx, vy)`` of ``problem`` at the times ``t``, for all
    ``t >= 0``, by analytic continuation of the paper's series.

    The first step is the paper's series about the launch (``eq:Phiterms``,
    ``eq:u_x-terms``, ``eq:u_y-terms``); every further step re-expands about
    the state reached (see the module docstring), with step sizes that keep
    the local error below ``rtol``.

    Parameters
    ----------
    problem : QuadraticDrag, PowerLinearDrag, ShearFlow, ...
        A single launch or a batch of ``M`` launches.
    t : array_like
        Times ``>= 0`` (finite), any shape, in any order.
    rtol : float
        Relative tolerance per step, ``0 < rtol < 1``; at least ``1e-15`` in
        float64, at least ``10**(1-dps)`` with ``dps``.
    dps : int or None
        None: float64, vectorized over the batch.  An integer ``>= 15``:
        ``dps`` digits, launch by launch, the results numpy object arrays of
        ``mpmath.mpf``; on a compiled stepper up to :data:`DOUBLE_DOUBLE_DPS`
        digits in double-double arithmetic (``order`` then defaults to its own),
        else in mpmath.
    order : int or None
        Truncation order of each step (``>= 4``); default :func:`resolvent_order`
        on a compiled stepper, else :func:`default_order`.
    threads : int or None
        Threads of the compiled stepper (default: one per core); ``threads=1``
        and batches of at most
        :data:`drag_series.kernels.quadratic.SERIAL_LAUNCHES` launches run in
        the calling thread.

    Returns
    -------
    x, y, vx, vy : arrays of shape ``batch + shape(t)``

    Notes
    -----
    Problems with a compiled stepper (:meth:`Problem.kernel_parameters`:
    quadratic drag) run in float64 on :mod:`drag_series.kernels.quadratic`.
    A launch it cannot compute gets NaN entries and a ``RuntimeWarning``
    naming it; the other launches are unaffected.
    """
    t_in = check.times("t", t)
    if np.any(t_in < 0):
        raise ValueError(f"t must be >= 0, got min(t) = {t_in.min()!r}")
    dps = check.dps(dps)
    rtol = _check_rtol(rtol, dps)
    double_double = dps is not None and dps <= DOUBLE_DOUBLE_DPS and _has_kernel(problem, None)
    order_given = order
    order = _check_order(order, rtol, _has_kernel(problem, dps))
    threads = _check_threads(threads)
    shape = problem.batch_shape + t_in.shape
    flat = t_in.ravel()
    if flat.size and np.all(flat[1:] > flat[:-1]):
        T, inverse = flat, None              # sorted and unique: no copy of the output
    else:
        T, inverse = np.unique(flat, return_inverse=True)
    if T.size == 0:
        empty = np.empty(shape, dtype=float if dps is None else object)
        return tuple(empty.copy() for _ in range(4))
    if dps is None:
        out = _trajectory_float(problem, T, rtol, order, threads)
    elif double_double:
        from .kernels import quadratic_dd
        out = quadratic_dd.trajectory_mp(problem, T, rtol, order_given, dps)
    else:
        out = _trajectory_mp(problem, T, rtol, order, dps)
    if inverse is not None:
        out = out[:, :, inverse.ravel()]
    return tuple(out[c].reshape(shape) for c in range(4))


def _check_threads(threads):
    if threads is None:
        return None
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"threads must be a positive integer or None, got {threads!r}")
    return int(threads)


def flight(problem, rtol: float = 1e-12, dps: int | None = None, order: int | None = None,
           t_max: float | None = None, height: float = 0.0,
           threads: int | None = None) -> Flight:
    r"""Landing and apex of every launch, from the continued series.

    The launch is from :math:`(0, h)`, ``h = height >= 0`` above the ground
    :math:`y = 0`.  The flight is continued step by step as in
    :func:`trajectory` until it lands.  Inside the step where ``vy`` changes
    sign from ``> 0`` to ``<= 0`` the apex is the root of ``vy`` of the step;
    inside the step where ``y`` changes from ``> 0`` (or from ``0`` with
    ``vy > 0``, the launch from the ground) to ``<= 0`` the landing is the
    root of ``y`` of the step.  Roots by Newton's method safeguarded by
    bisection, to working precision; no sampling.

    Conventions: a launch with ``vy0 <= 0`` has its apex at ``t = 0``
    (``apex_height = height``); a launch from the ground with ``vy0 <= 0``
    lands at ``t = 0``.  Launches that have not landed by ``t_max`` (e.g. in
    an updraft stronger than the terminal velocity) get NaN entries and a
    ``RuntimeWarning``; without ``t_max`` such a launch is given up after
    100,000 steps (NaN and a warning on a compiled stepper, else
    ``RuntimeError``).  ``height`` must be 0 for problems whose equations
    depend on ``y`` (:class:`~drag_series.shear.ShearFlow`: its ``y0``).

    Returns a :class:`Flight` of arrays of the batch shape.
    """
    dps = check.dps(dps)
    rtol = _check_rtol(rtol, dps)
    order = _check_order(order, rtol, _has_kernel(problem, dps))
    threads = _check_threads(threads)
    height = _check_height(problem, height)
    if t_max is not None:
        t_max = check.real_scalar("t_max", t_max)
        if not t_max > 0:
            raise ValueError(f"t_max must be > 0, got {t_max!r}")
    if dps is None:
        parts = _flight_float(problem, rtol, order, t_max, height, threads)
    else:
        parts = _flight_mp(problem, rtol, order, dps, t_max, height)
    shape = problem.batch_shape

    def finish(part):
        part = np.asarray(part, dtype=float if dps is None else object)
        return part.reshape(shape) if shape else part[0]

    return Flight(*(finish(p) for p in parts))


def reference_flight(problem, t_max: float = 100.0, rtol: float = 1e-12,
                     atol: float = 1e-14) -> Flight:
    """Landing and apex by DOP853 event location on the ORIGINAL equations of
    motion (:func:`drag_series.reference.flight_events`), as a :class:`Flight`
    (the fields that event location gives: time, range, apex time and height;
    the others NaN): the independent check of :func:`flight`, with the same
    conventions.  Raises ``ValueError`` if a launch does not land by ``t_max``."""
    from .reference import flight_events
    ev = flight_events(problem, t_max=t_max, rtol=rtol, atol=atol)
    scalar = problem.batch_shape == ()
    nan = np.full(np.shape(ev.time), np.nan)
    fields = (ev.time, ev.range, ev.apex_time, ev.apex_height, nan, nan, nan, nan)
    return Flight(*(np.float64(f) if scalar else f for f in fields))


def step_times(problem, t_end: float, rtol: float = 1e-12, order: int | None = None):
    r"""The times :math:`0 = t_0 < t_1 < \dots < t_K = t_{end}` at which
    :func:`trajectory` re-expands the series (float64), i.e. the centres of the
    successive series; the step sizes are their differences.

    Returns one array for a single launch, a list of arrays for a batch.
    """
    rtol = _check_rtol(rtol, None)
    order = _check_order(order, rtol, _has_kernel(problem, None))
    t_end = check.real_scalar("t_end", t_end)
    if not t_end > 0:
        raise ValueError(f"t_end must be > 0, got {t_end!r}")
    M = _batch_size(problem)
    if _has_kernel(problem, None):
        from .kernels import quadratic as kernel
        spec, ux0, uy0, y0 = _kernel_launches(problem)
        capacity = 64
        while True:
            _, status, record = kernel.run("trajectory", ux0, uy0, y0, spec["alpha"],
                                           spec["g"], spec["fluid_velocity"], rtol, order,
                                           T=np.array([t_end]), record_steps=capacity)
            _report_failures(status, "step_times")
            if np.all(np.isnan(record[:, -1])) or capacity >= kernel.MAX_STEPS:
                break
            capacity *= 8
        out = [np.concatenate([[0.0], r[np.isfinite(r)]]) for r in record]
    else:
        times = [[0.0] for _ in range(M)]

        def record_step(lanes, t0, t1, Z, start, end):
            for lane, t in zip(lanes, t1):
                times[lane].append(float(t))

        _march(_Launches(problem), t_end, order, rtol, record_step)
        out = [np.array(t) for t in times]
    return out if problem.batch_shape else out[0]


def pade_state(problem, t, degree: int, dps: int = 30):
    r"""Padé resummation of the single series about ``t = 0``.

    The Taylor coefficients ``0..2L`` (``L = degree``) of ``x, y, vx, vy`` of
    the launch (the paper's series, computed at ``dps`` digits by the lazy
    engine) are turned into the diagonal Padé approximants
    :math:`[L/L] = P_L/Q_L` by ``mpmath.pade``, which are evaluated at ``t``.
    Padé approximants continue a series past the disk of convergence (up to
    the first singularity the rational function cannot mimic, or a spurious
    pole); this is the comparison for the re-expansion of :func:`trajectory`.

    Single launches only.  Returns float64 arrays ``(x, y, vx, vy)`` of
    ``shape(t)``.
    """
    check.single_launch(problem, "pade_state")
    degree = check.order(degree)
    if degree < 1:
        raise ValueError(f"degree must be an integer >= 1, got {degree!r}")
    dps = check.dps(dps)
    t_in = check.times("t", t)
    with mpmath.workdps(dps):
        values, state = _mp_state(problem, None, dps)
        series = problem._state_series(values, state[0], state[1])
        out = []
        for name in STATE:
            c = series[name].coefficients(2 * degree)
            p, q = mpmath.pade(c, degree, degree)
            pr, qr = p[::-1], q[::-1]
            vals = [float(mpmath.polyval(pr, mpmath.mpf(float(s))) /
                          mpmath.polyval(qr, mpmath.mpf(float(s)))) for s in t_in.ravel()]
            out.append(np.array(vals).reshape(t_in.shape))
    return tuple(out)
