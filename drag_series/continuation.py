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
    This is what :func:`flight`, the ``dps`` path and the problems other than
    quadratic drag do.

The float64 trajectory of quadratic drag (:class:`ResolventStepper`)
    A step computes the resolvent's series only
    (:func:`resolvent_coefficients`, one square root per order); the velocity
    anywhere in the step is the paper's *ratio* of two polynomials (no Taylor
    division), and the displacement is the Gauss-Legendre quadrature of that
    ratio, all node values coming from one matrix product.  This does a third
    of the work per order of the state series, so the default order is
    higher (:func:`resolvent_order`: 20 at ``rtol = 1e-12``, against 15) and
    the steps longer.  Launches run through a work queue of :data:`CHUNK`
    lanes: a lane whose launch is done takes the next one.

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
    :class:`ResolventStepper` bounds the relative error of the velocity's
    denominator :math:`\dot\omega` instead (:meth:`ResolventStepper.step_size`).

Batch
    ``M`` launches (arrays of shape ``(M,)``) are integrated in one vectorized
    pass: every launch has its own step sizes, all launches take their
    :math:`k`-th step together, and a launch leaves the pass when it is done.
    For :class:`~drag_series.quadratic.QuadraticDrag` in :func:`flight` the
    coefficients of a step come from a vectorized kernel
    (:func:`quadratic_state_coefficients`) that
    runs the engine's recurrences (:func:`drag_series.taylor.mul_coefficient`,
    ``sqrt_coefficient``, ``div_coefficient``) on 2-D arrays of shape
    ``(order+1, M)``, with the inner sum :math:`\sum_k a_k b_{n-k}` as one
    ``einsum`` (:func:`dot_rows`) instead of a Python loop over ``k``; other
    problems use the lazy engine itself (:func:`state_coefficients`).

Precision
    ``dps=None`` works in float64 and returns float64 arrays.  ``dps=d`` runs
    the same algorithm on mpmath numbers at ``d`` digits, launch by launch
    (quadratic drag: the same recurrences on lists, the sums by
    ``mpmath.fdot``; other problems: the lazy engine), and returns numpy
    *object* arrays of ``mpmath.mpf``.  These carry ``d`` digits; print or
    combine them inside ``mpmath.workdps(d)`` to see or keep them all.
"""
from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass

import mpmath
import numpy as np

from . import _validate as check
from . import taylor

try:   # numpy's C einsum without the Python-level argument parsing (same result)
    from numpy._core.multiarray import c_einsum as _einsum
except ImportError:  # pragma: no cover - other numpy layouts
    _einsum = np.einsum

__all__ = [
    "trajectory",
    "flight",
    "Flight",
    "default_order",
    "step_size",
    "dot_rows",
    "quadratic_state_coefficients",
    "resolvent_coefficients",
    "ResolventStepper",
    "quadrature_nodes",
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
#: launches per vectorized block of the float64 path, and the width of the
#: work queue of :class:`ResolventStepper` (keeps the coefficient arrays of a
#: block in the CPU cache; measured best at 4096 of 2048 - 8192, see benchmarks/)
CHUNK = 4096
_TINY = np.finfo(float).tiny
_LOG_SAFETY = math.log(SAFETY)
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
    :class:`ResolventStepper` (20 for :math:`\varepsilon = 10^{-12}`).

    Its step costs :math:`\approx N^2/2` multiply-adds per launch for the
    series plus terms linear in :math:`N` (node evaluation, step control), so
    the optimum lies above Jorba & Zou's :math:`-\ln\varepsilon/2` (which
    assumes a cost :math:`\propto N^2` only).  The factor is the measured
    optimum of ``benchmarks/bench_trajectory.py`` (times within 3 % for
    :math:`N = 18..22` at :math:`\varepsilon = 10^{-12}`)."""
    rtol = _check_rtol(rtol, 10 ** 6)
    return max(4, int(math.ceil(0.72 * -math.log(rtol))))


def _uses_resolvent_stepper(problem, dps) -> bool:
    from .quadratic import QuadraticDrag
    return dps is None and type(problem) is QuadraticDrag


def _check_order(order, rtol, resolvent: bool = False):
    if order is None:
        return resolvent_order(rtol) if resolvent else default_order(rtol)
    order = check.order(order)
    if order < 4:
        raise ValueError(f"order must be an integer >= 4 (the step size uses the "
                         f"coefficients N-1 and N), got {order!r}")
    return order


# ---------------------------------------------------------------------------
# vectorized recurrences (thin wrappers of drag_series.taylor over 2-D arrays)
# ---------------------------------------------------------------------------
def dot_rows(a, b, lo: int, hi: int, n: int, out=None):
    r""":math:`\sum_{k=lo}^{hi} a_k b_{n-k}` over the first axis of 2-D arrays.

    The same sum as the engine's ``taylor._dot`` (used by
    :func:`~drag_series.taylor.mul_coefficient`, ``div_coefficient``,
    ``sqrt_coefficient``), for coefficient arrays of shape ``(order+1, M)``:
    one ``einsum`` over ``k`` replaces the Python loop, which is what makes the
    batch path fast (one call per coefficient instead of ``n``).
    """
    if hi < lo:
        zero = np.zeros(a.shape[1:])
        if out is not None:
            out[...] = zero
            return out
        return zero
    rows, cols = a[lo:hi + 1], b[n - hi:n - lo + 1][::-1]
    if out is None:
        return _einsum("km,km->m", rows, cols)
    return _einsum("km,km->m", rows, cols, out=out)


def quadratic_state_coefficients(ux0, uy0, alpha, g, fluid_velocity, x0, y0, order: int):
    r"""Taylor coefficients of one step of quadratic drag, for a batch (float64).

    For the launches :math:`\mathbf u_0 = (u_{x,0}, u_{y,0})` from
    :math:`(x_0, y_0)` (arrays of shape ``(M,)``; ``alpha``, ``g`` scalars):

    * the resolvent from :func:`resolvent_coefficients`, as
      :math:`w = u_{y,0} - g\Phi = s_0\,\omega` and
      :math:`-\phi_n = -(n+1)\Phi_{n+1} = (n+1)\,w_{n+1}/g`;
    * :math:`u_x = u_{x,0}/\phi`, :math:`u_y = w/\phi` by Taylor division
      (the engine's ``div_coefficient`` with :math:`\phi_0 = 1`;
      ``eq:basicproblemxcompform``, ``eq:basicproblemycompform``), each sum
      :math:`\sum_k \phi_k u_{n-k}` one :func:`dot_rows` over the batch;
    * :math:`v = u + V`, :math:`x = x_0 + \int v_x`, :math:`y = y_0 + \int v_y`.

    Returns ``(Z, R)``: ``Z`` of shape ``(order+1, 4, M)`` holds the
    coefficients of ``(x, y, vx, vy)``, ``R`` of shape ``(order+1, 1, M)``
    those of :math:`\phi = \dot\Phi`.  Equal (to rounding) to the lazy engine's
    :func:`state_coefficients`; this is the fast path of :func:`flight`, whose
    roots need the polynomials of the position and the velocity.
    """
    N = order
    ux0 = np.asarray(ux0, dtype=float)
    uy0 = np.asarray(uy0, dtype=float)
    m = ux0.shape[0]
    W, s0 = resolvent_coefficients(ux0, uy0, alpha, g, N)
    W *= s0                         # w = uy0 - g Phi
    W[0], W[1] = uy0, -g            # exactly (Phi_0 = 0, Phi_1 = 1)
    psi = np.empty((N + 1, m))      # -phi, so that the division is one sum
    psi[0] = -1.0
    np.multiply(W[2:N + 2], (np.arange(2, N + 2) / g)[:, None], out=psi[1:])
    Z = np.empty((N + 1, 4, m))
    UX, UY = Z[:, 2], Z[:, 3]       # u = v - V (V is added at the end)
    UX[0] = ux0
    UY[0] = uy0
    for n in range(1, N + 1):
        # u_n = a_n - sum_{k=1}^n phi_k u_{n-k}  (a = ux0 for u_x, a = w for u_y)
        dot_rows(psi, UX, 1, n, n, out=UX[n])
        dot_rows(psi, UY, 1, n, n, out=UY[n])
        UY[n] += W[n]
    Vx, Vy = fluid_velocity
    Z[0, 2] += Vx
    Z[0, 3] += Vy
    Z[0, 0] = x0
    Z[0, 1] = y0
    np.multiply(Z[:-1, 2:4], (1.0 / np.arange(1, N + 1))[:, None, None], out=Z[1:, 0:2])
    R = np.negative(psi)[:, None, :]
    return Z, R


def _mp_dot_rows(a, b, lo, hi, n):
    """mpmath analogue of :func:`dot_rows` for lists of mpf (``mpmath.fdot``)."""
    if hi < lo:
        return mpmath.mpf(0)
    return mpmath.fdot(a[lo:hi + 1], b[n - hi:n - lo + 1][::-1])


def _quadratic_state_coefficients_mp(ux0, uy0, alpha, g, fluid_velocity, x0, y0, order):
    r"""The recurrences of :func:`quadratic_state_coefficients` for one launch in
    mpmath numbers (lists), with the sums by ``mpmath.fdot`` (four times faster
    than the engine's Python loop at 30 digits).  Returns the four coefficient
    lists of ``(x, y, vx, vy)`` and that of :math:`\phi`."""
    N = order
    dot = _mp_dot_rows
    zero = mpmath.mpf(0)
    W = [zero] * (N + 2)
    S = [zero] * N
    psi = [zero] * (N + 1)
    UX = [zero] * (N + 1)
    UY = [zero] * (N + 1)
    W[0], W[1] = uy0, -g
    S[0] = s0 = mpmath.hypot(ux0, uy0)
    inv2s0 = 1 / (2 * s0)
    W[2] = -g * alpha * s0 / 2
    psi[0], psi[1] = mpmath.mpf(-1), 2 * W[2] / g
    UX[0], UY[0] = ux0, uy0
    for n in range(1, N + 1):
        if n <= N - 1:
            S[n] = (dot(W, W, 0, n, n) - dot(S, S, 1, n - 1, n)) * inv2s0
            W[n + 2] = -g * alpha * S[n] / ((n + 1) * (n + 2))
            psi[n + 1] = (n + 2) * W[n + 2] / g
        UX[n] = dot(psi, UX, 1, n, n)
        UY[n] = dot(psi, UY, 1, n, n) + W[n]
    Vx, Vy = fluid_velocity
    vx = [UX[0] + Vx] + UX[1:]
    vy = [UY[0] + Vy] + UY[1:]
    x = [x0] + [vx[n - 1] / n for n in range(1, N + 1)]
    y = [y0] + [vy[n - 1] / n for n in range(1, N + 1)]
    return [x, y, vx, vy], [-p for p in psi]


def state_coefficients(problem, values: dict, x0, y0, order: int):
    r"""Taylor coefficients of one step from the lazy engine (any problem class).

    ``values`` are the problem's parameter values (float64 arrays of shape
    ``(M,)``) of the launch that starts at :math:`(x_0, y_0)`; the series are
    those of the problem's ``_state_series`` hook.  Returns ``(Z, R)`` with
    shapes ``(order+1, 4, M)`` and ``(order+1, 1, M)`` as
    :func:`quadratic_state_coefficients`.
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
        M = int(np.prod(problem.batch_shape, dtype=int)) if problem.batch_shape else 1
        self.M = M
        self.values = {k: np.broadcast_to(np.asarray(v, dtype=float), (M,)).copy()
                       for k, v in problem._values().items()}
        self.state = np.stack([np.broadcast_to(np.asarray(c, dtype=float), (M,))
                               for c in problem.initial_state()]).astype(float)
        self.restart = problem._restart_values
        from .quadratic import QuadraticDrag
        if type(problem) is QuadraticDrag:
            alpha, g = float(problem.alpha), float(problem.g)
            fv = problem.fluid_velocity

            def coefficients(values, state, order):
                return quadratic_state_coefficients(values["ux0"], values["uy0"], alpha, g,
                                                    fv, state[0], state[1], order)
        else:
            def coefficients(values, state, order):
                return state_coefficients(problem, values, state[0], state[1], order)
        self.coefficients = coefficients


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
        steps = 0
        while lanes.size:
            Z, R = launches.coefficients(values, state, order)
            h = step_size(Z, R, rtol)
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


def _trajectory_float(problem, T, rtol, order):
    if _uses_resolvent_stepper(problem, None):
        return _trajectory_resolvent(problem, T, rtol, order)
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
# the float64 path of quadratic drag: the resolvent's series only
# ---------------------------------------------------------------------------
def resolvent_coefficients(ux0, uy0, alpha: float, g: float, order: int, work=None):
    r"""Taylor coefficients of the paper's resolvent for a batch, normalised.

    For the launches :math:`\mathbf u_0 = (u_{x,0}, u_{y,0})` (float64 arrays of
    shape ``(M,)``, :math:`u_{x,0} > 0`; ``alpha``, ``g`` scalars) returns
    ``(W, s0)``: ``s0`` is :math:`s_0 = \|\mathbf u_0\|` and ``W`` (shape
    ``(order+2, M)``) holds the coefficients :math:`\omega_0..\omega_{N+1}` of

    .. math::
        \omega(t) = \frac{u_{y,0} - g\Phi(t)}{s_0},\qquad
        \ddot\omega = -\alpha g\,\sigma,\qquad
        \sigma = \sqrt{\beta^2 + \omega^2},\quad \beta = u_{x,0}/s_0,

    i.e. the paper's ``eq:basicproblemreducephi``,
    :math:`\ddot\Phi = \alpha\sqrt{u_{x,0}^2 + (u_{y,0}-g\Phi)^2}`, in units of
    :math:`s_0` (so that :math:`\sigma_0 = 1` and no coefficient needs a
    division).  The recurrences are those of the engine
    (:func:`~drag_series.taylor.mul_coefficient`, ``sqrt_coefficient``):
    :math:`\sigma_n = \tfrac12\bigl(\sum_{k=0}^{n}\omega_k\omega_{n-k}
    - \sum_{k=1}^{n-1}\sigma_k\sigma_{n-k}\bigr)`, each symmetric sum over half
    its terms, and :math:`\omega_{n+2} = -\alpha g\,\sigma_n/((n+1)(n+2))`.
    Each sum is one ``einsum`` over the batch.  ``work`` (optional): three
    arrays of shapes ``(order+2, >= M)``, ``(order+1, >= M)`` and
    ``((order+1)//2, >= M)`` to write into (the returned ``W`` is then a view
    of the first).  The velocity is the paper's
    ratio (``eq:basicproblemxcompform``, ``eq:basicproblemycompform``) with
    :math:`\phi = \dot\Phi = -s_0\dot\omega/g`:
    :math:`u_x = -g\beta/\dot\omega`, :math:`u_y = -g\,\omega/\dot\omega`.
    """
    N = order
    ux0 = np.asarray(ux0, dtype=float)
    uy0 = np.asarray(uy0, dtype=float)
    m = ux0.shape[0]
    top = (N - 1) // 2                  # the largest middle index n/2 used below
    if work is None:
        W, S, D = np.empty((N + 2, m)), np.empty((N + 1, m)), np.empty((top + 1, m))
    else:
        W, S, D = (a[:, :m] for a in work)
    tmp = S[N]
    s0 = np.hypot(ux0, uy0)
    inv = 1.0 / s0
    mul, sub, add = np.multiply, np.subtract, np.add
    mul(uy0, inv, out=W[0])
    mul(inv, -g, out=W[1])
    S[0] = 1.0
    ag = -alpha * g
    W[2] = 0.5 * ag
    for n in range(1, N):
        # sigma_n: the pairs (k, n-k) with k < n/2 once each (the sums are
        # symmetric, hence no factor 1/2), the middle (w_m^2 - s_m^2)/2 from D
        sn = S[n]
        half = (n - 1) // 2
        _einsum("km,km->m", W[0:half + 1], W[n - half:n + 1][::-1], out=sn)
        if half:
            _einsum("km,km->m", S[1:half + 1], S[n - half:n][::-1], out=tmp)
            sub(sn, tmp, out=sn)
        if n % 2 == 0:
            add(sn, D[n // 2], out=sn)
        if n <= top:
            d = D[n]
            mul(W[n], W[n], out=d)
            mul(sn, sn, out=tmp)
            sub(d, tmp, out=d)
            mul(d, 0.5, out=d)
        mul(sn, ag / ((n + 1) * (n + 2)), out=W[n + 2])
    return W, s0


@functools.lru_cache(maxsize=None)
def _gauss_legendre(K: int):
    """Gauss-Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(K)
    return (x + 1) / 2, w / 2


def quadrature_nodes(order: int) -> int:
    r"""Number :math:`K = \lceil N/2\rceil` of Gauss-Legendre nodes per step for
    the position integrals of the order-``N`` step of :class:`ResolventStepper`.

    The rule is exact for polynomials of degree :math:`2K-1 \ge N-1`; on the
    integrand :math:`1/\dot\omega`, analytic in the disk of radius
    :math:`R > h/\varepsilon^{1/N}` about the start, its error is of the order
    of :math:`(h/R)^{2K} \lesssim \varepsilon` times the (small) Gauss
    constant.  Measured against 30-digit solutions (``N = 15..24``, the
    tests): below :math:`10^{-13}` of the state over whole trajectories; in
    development, two to four nodes fewer gave :math:`10^{-12}` to
    :math:`4\cdot10^{-11}` (``N = 20..28``)."""
    return (order + 1) // 2


class ResolventStepper:
    r"""One step of quadratic drag from the resolvent's series alone (float64).

    The step about :math:`t_k` computes only :math:`\omega` (the resolvent,
    :func:`resolvent_coefficients`); the velocity at any :math:`\tau` in the
    step is the paper's ratio of series, and the displacement is the
    Gauss-Legendre quadrature of that ratio on :math:`[0, \tau]` with
    :func:`quadrature_nodes` nodes,

    .. math::
        \Delta x = \int_0^\tau \Bigl(V_x - \frac{g\beta}{\dot\omega}\Bigr),\qquad
        \Delta y = \int_0^\tau \Bigl(V_y - \frac{g\,\omega}{\dot\omega}\Bigr),

    where all values of :math:`\omega, \dot\omega` at the nodes and at
    :math:`\tau` come from one matrix product of the scaled coefficients
    :math:`\omega_n\tau^n` with a fixed matrix of node powers.  Compared with
    the series of the whole state (:func:`quadratic_state_coefficients`) this
    saves the two Taylor divisions :math:`u = (\cdot)/\phi`, two thirds of the
    work per order, so that a higher order (more digits per step, larger
    steps) pays.

    Step size, the smaller of two bounds:

    * the series: the velocity's denominator :math:`\dot\omega` must be
      accurate to ``rtol`` relative (then so are :math:`u_x`, :math:`u_y`,
      because :math:`|\dot\omega|` only grows along a step), i.e. for
      :math:`n \in \{N, N+1\}`
      :math:`n|\omega_n| h^{n-1} \le \varepsilon|\omega_1|`, times
      :data:`SAFETY`;
    * the quadrature: the velocity, unlike the resolvent, has a pole where
      :math:`\phi = 0`, at the backward blow-up of the speed, a time
      :math:`d \ge \operatorname{arccot}(s_0/v_t)/\sqrt{\alpha g} \ge
      1/(\alpha(s_0 + v_t))` before the start (from
      :math:`-\mathrm d s/\mathrm dt \le \alpha s^2 + g` backwards;
      :math:`v_t = \sqrt{g/\alpha}`).  Gauss-Legendre with :math:`K` nodes on
      :math:`[0, h]` errs by :math:`\sim\rho^{-2K}` for a pole at distance
      :math:`d` behind, :math:`(\rho+\rho^{-1})/2 = 1 + 2d/h`; requiring
      :math:`\rho^{-2K} \le \varepsilon/100` gives :math:`h \le c_K d`
      (``quadrature_factor``, 1.25 for :math:`\varepsilon = 10^{-12}`,
      :math:`K = 10`).  This bound only binds for launches faster than about
      :math:`3v_t`; without it the position of a launch at :math:`10v_t`
      was off by :math:`4\cdot10^{-9}`, at :math:`100v_t` by :math:`10^{-3}`.
    """

    def __init__(self, alpha: float, g: float, fluid_velocity, order: int, rtol: float):
        self.alpha, self.g, self.order, self.rtol = float(alpha), float(g), order, rtol
        self.Vx, self.Vy = (float(v) for v in fluid_velocity)
        N = order
        K = quadrature_nodes(N)
        xi, w = _gauss_legendre(K)
        n = np.arange(N + 2)
        B = np.zeros((2 * K + 2, N + 2))
        B[:K] = xi[:, None] ** n                               # omega at the nodes
        B[K] = 1.0                                             # omega at tau
        B[K + 1:2 * K + 1] = n * xi[:, None] ** np.maximum(n - 1, 0)   # tau * omega'
        B[2 * K + 1] = n                                       # tau * omega'(tau)
        self.K, self.B, self.weights = K, B, w
        self._work = None                      # see workspace()
        self._log_bound = (math.log(rtol) - math.log(N), math.log(rtol) - math.log(N + 1))
        # the quadrature bound: Gauss-Legendre with K nodes on [0, h] has an error
        # ~ rho^(-2K) for a pole at distance d behind the start, where
        # (rho + 1/rho)/2 = 1 + 2d/h; rho^(-2K) <= rtol/100 gives h <= c_K d
        rho = (rtol / 100.0) ** (-1.0 / (2 * K))
        c_K = 2.0 / ((rho + 1.0 / rho) / 2.0 - 1.0)
        self.quadrature_factor = c_K
        if self.alpha > 0:
            self._v_terminal = math.sqrt(self.g / self.alpha)
            self._quadrature_reach = c_K / self.alpha

    def workspace(self, m: int):
        """Reusable arrays for batches of up to ``m`` lanes (no allocation per step)."""
        N = self.order
        self._work = (np.empty((N + 2, m)), np.empty((N + 1, m)),
                      np.empty(((N + 1) // 2, m)), np.empty((N + 2, m)),
                      np.empty((2 * self.K + 2, m)))

    def coefficients(self, ux, uy):
        """``(W, s0)`` of the step starting with relative velocity ``(ux, uy)``
        (``W`` is a view of the workspace when :meth:`workspace` was called)."""
        work = self._work
        if work is None or work[0].shape[1] < ux.shape[0]:
            return resolvent_coefficients(ux, uy, self.alpha, self.g, self.order)
        return resolvent_coefficients(ux, uy, self.alpha, self.g, self.order, work[:3])

    def step_size(self, W, s0=None):
        r"""Per-launch step sizes: the series bound (huge where the series is a
        polynomial, as for ``alpha = 0``: the caller cuts it at the end time),
        and, given the speeds ``s0``, the quadrature bound
        :math:`h \le c_K\,d` (see the class docstring)."""
        N = self.order
        a = np.abs(W[[1, N, N + 1]])
        np.maximum(a, _TINY, out=a)          # a vanishing coefficient sets no bound
        np.log(a, out=a)
        c0, c1 = self._log_bound
        b0 = np.subtract(a[0], a[1], out=a[1])
        b0 += c0
        b0 *= 1.0 / (N - 1)
        b1 = np.subtract(a[0], a[2], out=a[2])
        b1 += c1
        b1 *= 1.0 / N
        np.minimum(b0, b1, out=b0)
        b0 += _LOG_SAFETY
        h = np.exp(b0, out=b0)
        if s0 is not None and self.alpha > 0:
            # d >= 1 / (alpha (s0 + v_t)): the backward blow-up of the speed
            hq = np.add(s0, self._v_terminal)
            np.divide(self._quadrature_reach, hq, out=hq)
            np.minimum(h, hq, out=h)
        return h

    def advance(self, W, s0, state, tau, out=None):
        r"""The state ``(x, y, u_x, u_y)`` (rows of ``state``, shape ``(4, m)``;
        relative velocity) after ``tau`` (per lane, ``0 < tau <= h``), written
        into ``out`` (may be ``state`` itself; default a new array)."""
        N, K, g = self.order, self.K, self.g
        m = W.shape[1]
        work = self._work
        if work is not None and work[3].shape[1] >= m:
            H, V = work[3][:, :m], work[4][:, :m]
        else:
            H, V = np.empty_like(W), np.empty((2 * K + 2, m))
        if out is None:
            out = np.empty((4, m))
        # H_n = omega_n tau^n: the powers of tau by doubling, then one product
        H[0] = 1.0
        H[1] = tau
        k = 1                                # rows 0..k hold tau^0..tau^k
        while k < N + 1:
            c = min(k, N + 1 - k)
            np.multiply(H[1:1 + c], H[k], out=H[k + 1:k + 1 + c])   # tau^(k+j) = tau^k tau^j
            k += c
        np.multiply(H, W, out=H)
        np.matmul(self.B, H, out=V)
        R = V[K + 1:]
        np.reciprocal(R, out=R)              # 1 / (tau omega') at the nodes and at tau
        ix = self.weights @ R[:K]
        np.multiply(V[:K], R[:K], out=V[:K])
        iy = self.weights @ V[:K]
        gt = tau * -g
        beta = np.divide(state[2], s0)
        ix *= beta
        ix *= gt
        ix *= tau
        iy *= gt
        iy *= tau
        if self.Vx:
            ix += self.Vx * tau
        if self.Vy:
            iy += self.Vy * tau
        np.add(state[0], ix, out=out[0])
        np.add(state[1], iy, out=out[1])
        gR = np.multiply(R[K], gt, out=gt)
        np.multiply(gR, beta, out=out[2])
        np.multiply(gR, V[K], out=out[3])
        return out


def _trajectory_resolvent(problem, T, rtol, order, record=None):
    """Float64 :func:`trajectory` of a QuadraticDrag batch with the
    :class:`ResolventStepper`; ``record(lanes, t1)`` (if given) sees every
    step's end times."""
    M = int(np.prod(problem.batch_shape, dtype=int)) if problem.batch_shape else 1
    K = T.size
    Vx, Vy = problem.fluid_velocity
    stepper = ResolventStepper(problem.alpha, problem.g, problem.fluid_velocity, order, rtol)
    ux_all = np.broadcast_to(np.asarray(problem.ux0, dtype=float), (M,))
    uy_all = np.broadcast_to(np.asarray(problem.uy0, dtype=float), (M,))
    out = np.empty((4, M, K))
    zeros = int(np.searchsorted(T, 0.0, side="right"))
    out[0:2, :, :zeros] = 0.0
    out[2, :, :zeros] = (ux_all + Vx)[:, None]
    out[3, :, :zeros] = (uy_all + Vy)[:, None]
    if zeros == K:
        return out
    t_end = T[-1]
    block = 4 * CHUNK
    width = min(M, CHUNK)
    stepper.workspace(width)
    V = np.array([0.0, 0.0, Vx, Vy])[:, None]
    start = np.zeros((4, M))
    start[2], start[3] = ux_all, uy_all
    # a work queue: a lane that finishes takes the next launch, so that every
    # step runs on a full block of lanes (the step is a restart anyway)
    lanes = np.arange(width)                 # the launch in each lane
    pool = width                             # the next launch to start
    S = start[:, :width].copy()              # x, y, u_x, u_y of each lane
    t = np.zeros(width)
    nxt = np.full(width, zeros)              # the next sample not yet written
    steps, max_steps = 0, _MAX_STEPS * (1 + M // width)
    while lanes.size:
        W, s0 = stepper.coefficients(S[2], S[3])
        h = stepper.step_size(W, s0)
        remaining = t_end - t
        last = h >= remaining
        np.copyto(h, remaining, where=last)
        t1 = t + h
        np.copyto(t1, t_end, where=last)
        if not (t1 > t).all():               # also h = NaN, and h below an ulp of t
            i = int(np.argmin(t1 > t))
            raise RuntimeError(f"continuation stalled for launch {lanes[i]} at t = "
                               f"{t[i]!r} (step size {h[i]!r})")
        if K > 1:
            # samples inside (t, t1): the quadrature to each sample time
            e = np.searchsorted(T, t1, side="left")
            count = e - nxt
            if count.any():
                rep, j = _sample_pairs(nxt, count)
                for c0 in range(0, rep.size, block):
                    r, jj = rep[c0:c0 + block], j[c0:c0 + block]
                    inner = stepper.advance(W[:, r], s0[r], S[:, r], T[jj] - t[r])
                    inner += V
                    out[:, lanes[r], jj] = inner
        stepper.advance(W, s0, S, h, out=S)
        t = t1
        # the sample at the step's end, if any, is the new state
        if K > 1:
            hit = T[np.minimum(e, K - 1)] == t1
            nxt = e + hit
            i = np.nonzero(hit)[0]
            if i.size:
                out[:, lanes[i], e[i]] = S[:, i] + V
        if record is not None:
            record(lanes, t1)
        steps += 1
        if steps > max_steps:
            raise RuntimeError(f"launches unfinished after {_MAX_STEPS} steps each; "
                               f"raise the order")
        done = np.nonzero(last)[0]
        if done.size:
            if K == 1:
                out[:, lanes[done], 0] = S[:, done] + V
            k = min(done.size, M - pool)
            if k:                            # refill with the next launches
                f, new = done[:k], np.arange(pool, pool + k)
                pool += k
                lanes[f] = new
                S[:, f] = start[:, new]
                t[f] = 0.0
                if K > 1:
                    nxt[f] = zeros
            if k < done.size:                # the queue is empty: drop the rest
                keep = np.ones(lanes.size, dtype=bool)
                keep[done[k:]] = False
                lanes, t, S, nxt = lanes[keep], t[keep], S[:, keep], nxt[keep]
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
    """Landing and apex of a flight (see :func:`flight`).

    ``time``: landing time (``y = 0``, ``y`` decreasing); ``range``: ``x`` at
    landing; ``apex_time``, ``apex_height``: time and ``y`` where ``vy = 0``
    (``vy`` decreasing).  Arrays of the batch shape (float64, or object arrays
    of ``mpmath.mpf`` when ``dps`` is set); NaN where no landing was found
    before ``t_max``.
    """

    time: np.ndarray
    range: np.ndarray
    apex_time: np.ndarray
    apex_height: np.ndarray


def _flight_float(problem, rtol, order, t_max):
    launches = _Launches(problem)
    M = launches.M
    x0, y0, vx0, vy0 = launches.state
    if np.any(y0 < 0):
        raise ValueError("flight needs a launch at or above the ground y = 0")
    apex_t = np.where(vy0 <= 0, 0.0, np.nan)
    apex_h = np.where(vy0 <= 0, y0, np.nan)
    grounded = (y0 == 0) & (vy0 <= 0)
    land_t = np.where(grounded, 0.0, np.nan)
    land_x = np.where(grounded, x0, np.nan)

    def on_step(lanes, t0, t1, Z, start, end):
        h = t1 - t0
        # apex: vy from > 0 to <= 0 inside the step
        up = np.isnan(apex_t[lanes]) & (start[3] > 0) & (end[3] <= 0)
        if up.any():
            i = np.nonzero(up)[0]
            tau = _first_root(Z[:, 3, i], h[i])
            apex_t[lanes[i]] = t0[i] + tau
            apex_h[lanes[i]] = _evaluate(Z[:, 1:2, i], tau)[0]
        # landing: airborne at the start, y <= 0 at the end
        airborne = (start[1] > 0) | ((start[1] == 0) & (start[3] > 0))
        hit = airborne & (end[1] <= 0)
        if hit.any():
            i = np.nonzero(hit)[0]
            c = _deflated(Z[:, 1, i], start[1, i] == 0)
            tau = _first_root(c, h[i])
            land_t[lanes[i]] = t0[i] + tau
            land_x[lanes[i]] = _evaluate(Z[:, 0:1, i], tau)[0]
        return hit

    t_end = np.where(grounded, 0.0, np.inf if t_max is None else t_max)
    _march(launches, t_end, order, rtol, on_step)
    missing = np.isnan(land_t)
    if missing.any():
        warnings.warn(f"{int(missing.sum())} of {M} launches did not land before "
                      f"t_max = {t_max}; their entries are NaN", RuntimeWarning, stacklevel=3)
    return land_t, land_x, apex_t, apex_h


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
    from .quadratic import QuadraticDrag
    if type(problem) is QuadraticDrag:
        Z, R = _quadratic_state_coefficients_mp(values["ux0"], values["uy0"], values["alpha"],
                                                values["g"], problem.fluid_velocity,
                                                state[0], state[1], order)
    else:
        series = problem._state_series(values, state[0], state[1])
        Z = [series[name].coefficients(order) for name in STATE]
        R = series["phi"].coefficients(order)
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
    steps = 0
    while t < t_end:
        Z, h = _mp_step(problem, values, state, order, rtol)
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
    M = int(np.prod(problem.batch_shape, dtype=int)) if problem.batch_shape else 1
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


def _flight_mp(problem, rtol, order, dps, t_max):
    M = int(np.prod(problem.batch_shape, dtype=int)) if problem.batch_shape else 1
    res = np.empty((4, M), dtype=object)
    with mpmath.workdps(dps):
        for i in range(M):
            values, state = _mp_state(problem, i if problem.batch_shape else None, dps)
            x0, y0, vx0, vy0 = state
            if y0 < 0:
                raise ValueError("flight needs a launch at or above the ground y = 0")
            r = {"apex_t": None, "apex_h": None, "land_t": None, "land_x": None}
            if vy0 <= 0:
                r["apex_t"], r["apex_h"] = mpmath.mpf(0), y0
            if y0 == 0 and vy0 <= 0:
                r["land_t"], r["land_x"] = mpmath.mpf(0), x0
            else:
                def on_step(t0, t1, Z, start, end):
                    h = t1 - t0
                    if r["apex_t"] is None and start[3] > 0 and end[3] <= 0:
                        tau = _first_root_mp(Z[3], h)
                        r["apex_t"], r["apex_h"] = t0 + tau, taylor.horner(Z[1], tau)
                    airborne = start[1] > 0 or (start[1] == 0 and start[3] > 0)
                    if airborne and end[1] <= 0:
                        c = Z[1][1:] + [0 * Z[1][0]] if start[1] == 0 else Z[1]
                        tau = _first_root_mp(c, h)
                        r["land_t"], r["land_x"] = t0 + tau, taylor.horner(Z[0], tau)
                        return True
                    return False

                t_end = mpmath.inf if t_max is None else mpmath.mpf(t_max)
                _mp_march(problem, values, state, t_end, order, rtol, on_step)
            nan = mpmath.nan
            res[:, i] = [nan if r[k] is None else r[k]
                         for k in ("land_t", "land_x", "apex_t", "apex_h")]
    if any(v is mpmath.nan or (isinstance(v, mpmath.mpf) and mpmath.isnan(v)) for v in res[0]):
        warnings.warn(f"some launches did not land before t_max = {t_max}; their "
                      f"entries are NaN", RuntimeWarning, stacklevel=3)
    return res


# ---------------------------------------------------------------------------
# public API
# ---------------------------------------------------------------------------
def trajectory(problem, t, rtol: float = 1e-12, dps: int | None = None,
               order: int | None = None):
    r"""The state ``(x, y, vx, vy)`` of ``problem`` at the times ``t``, for all
    ``t >= 0``, by analytic continuation of the paper's series.

    The first step is the paper's series about the launch (``eq:Phiterms``,
    ``eq:u_x-terms``, ``eq:u_y-terms``, position by term-wise integration);
    every further step re-expands about the state reached (see the module
    docstring), with the step size from the last two coefficients so that the
    local error stays below ``rtol`` (:func:`step_size`,
    :meth:`ResolventStepper.step_size`).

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
        None: float64, vectorized over the batch.  An integer ``>= 15``: mpmath
        at ``dps`` digits, launch by launch; the results are then numpy object
        arrays of ``mpmath.mpf``.
    order : int or None
        Truncation order of each step (``>= 4``); default :func:`resolvent_order`
        for quadratic drag in float64, else :func:`default_order`.

    Returns
    -------
    x, y, vx, vy : arrays of shape ``batch + shape(t)``

    Notes
    -----
    For :class:`~drag_series.quadratic.QuadraticDrag` in float64 the steps are
    those of :class:`ResolventStepper` (the resolvent's series, the velocity as
    the ratio of series, the position by Gauss-Legendre quadrature; default
    order :func:`resolvent_order`).  Its node evaluation is one BLAS matrix
    product per step; a multithreaded BLAS gains nothing on it, so
    ``OPENBLAS_NUM_THREADS=1`` keeps the computation on one core.
    """
    t_in = check.times("t", t)
    if np.any(t_in < 0):
        raise ValueError(f"t must be >= 0, got min(t) = {t_in.min()!r}")
    dps = check.dps(dps)
    rtol = _check_rtol(rtol, dps)
    order = _check_order(order, rtol, _uses_resolvent_stepper(problem, dps))
    T, inverse = np.unique(t_in.ravel(), return_inverse=True)
    if T.size == 0:
        shape = problem.batch_shape + t_in.shape
        empty = np.empty(shape, dtype=float if dps is None else object)
        return tuple(empty.copy() for _ in range(4))
    if dps is None:
        out = _trajectory_float(problem, T, rtol, order)
    else:
        out = _trajectory_mp(problem, T, rtol, order, dps)
    out = out[:, :, inverse.ravel()]
    shape = problem.batch_shape + t_in.shape
    return tuple(out[c].reshape(shape) for c in range(4))


def flight(problem, rtol: float = 1e-12, dps: int | None = None, order: int | None = None,
           t_max: float | None = None) -> Flight:
    r"""Landing and apex of every launch, from the continued series.

    The flight is continued step by step as in :func:`trajectory` until it
    lands.  Inside the step where ``vy`` changes sign from ``> 0`` to ``<= 0``
    the apex is the root of the step's polynomial ``vy(t)``; inside the step
    where ``y`` changes from ``> 0`` (or from ``0`` with ``vy > 0``, the launch
    from the ground) to ``<= 0`` the landing is the root of the polynomial
    ``y(t)`` (divided by ``t - t_k`` when ``y(t_k) = 0``).  Roots by Newton's
    method safeguarded by bisection, to working precision; no sampling.

    Conventions: a launch with ``vy0 <= 0`` has its apex at ``t = 0``
    (``apex_height = y0``); a launch from the ground (``y0 = 0``) with
    ``vy0 <= 0`` lands at ``t = 0`` (``time = 0``, ``range = x0``).  Launches
    that have not landed by ``t_max`` (e.g. in an updraft stronger than the
    terminal velocity) get NaN entries and a ``RuntimeWarning``; without
    ``t_max`` such a launch raises ``RuntimeError`` after 100,000 steps.

    Returns a :class:`Flight` of arrays of the batch shape.
    """
    dps = check.dps(dps)
    rtol = _check_rtol(rtol, dps)
    order = _check_order(order, rtol)
    if t_max is not None:
        t_max = check.real_scalar("t_max", t_max)
        if not t_max > 0:
            raise ValueError(f"t_max must be > 0, got {t_max!r}")
    if dps is None:
        parts = _flight_float(problem, rtol, order, t_max)
    else:
        parts = _flight_mp(problem, rtol, order, dps, t_max)
    shape = problem.batch_shape

    def finish(part):
        part = np.asarray(part, dtype=float if dps is None else object)
        return part.reshape(shape) if shape else part[0]

    return Flight(*(finish(p) for p in parts))


def reference_flight(problem, t_max: float = 100.0, rtol: float = 1e-12,
                     atol: float = 1e-14) -> Flight:
    """Landing and apex by DOP853 event location on the ORIGINAL equations of
    motion (:func:`drag_series.reference.flight_events`), as a :class:`Flight`:
    the independent check of :func:`flight`, with the same conventions.
    Raises ``ValueError`` if a launch does not land by ``t_max``."""
    from .reference import flight_events
    ev = flight_events(problem, t_max=t_max, rtol=rtol, atol=atol)
    scalar = problem.batch_shape == ()
    fields = (ev.time, ev.range, ev.apex_time, ev.apex_height)
    return Flight(*(np.float64(f) if scalar else f for f in fields))


def step_times(problem, t_end: float, rtol: float = 1e-12, order: int | None = None):
    r"""The times :math:`0 = t_0 < t_1 < \dots < t_K = t_{end}` at which
    :func:`trajectory` re-expands the series (float64), i.e. the centres of the
    successive series; the step sizes are their differences.

    Returns one array for a single launch, a list of arrays for a batch.
    """
    rtol = _check_rtol(rtol, None)
    order = _check_order(order, rtol, _uses_resolvent_stepper(problem, None))
    t_end = check.real_scalar("t_end", t_end)
    if not t_end > 0:
        raise ValueError(f"t_end must be > 0, got {t_end!r}")
    M = int(np.prod(problem.batch_shape, dtype=int)) if problem.batch_shape else 1
    times = [[0.0] for _ in range(M)]

    def record(lanes, t1):
        for lane, t in zip(lanes, t1):
            times[lane].append(float(t))

    if _uses_resolvent_stepper(problem, None):
        _trajectory_resolvent(problem, np.array([t_end]), rtol, order, record=record)
    else:
        _march(_Launches(problem), t_end, order, rtol,
               lambda lanes, t0, t1, Z, start, end: record(lanes, t1))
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
