r"""The radius of convergence of the series of the resolvent (the paper's open
problem, paragraph after ``eq:u_y-terms``: "it was so far not possible to
analytically determine such an expression for the convergence radius from the
recursion formula ``eq:basicproblempowerseriesphi``").

The radius :math:`R` of :math:`\Phi(t) = \sum_n a_n t^n` is the distance from
:math:`t = 0` to the nearest singularity of :math:`\Phi` in the complex
:math:`t`-plane.  This module finds it in two independent ways.

**From the coefficients** (generic: any :class:`~drag_series.problem.Problem`
with ``.coefficients(order, dps=...)``):

* :func:`root_test` and :func:`ratio_test`, the textbook estimates
  :math:`|a_n|^{-1/n}` and :math:`|a_{n-1}/a_n|`;
* :func:`domb_sykes`: the Domb-Sykes plot generalised to a complex-conjugate
  pair of singularities (Mercer & Roberts 1990): with
  :math:`D_n = a_n^2 - a_{n-1}a_{n+1}`, :math:`B_n^2 = D_n/D_{n-1}` tends to
  :math:`R^{-2}` linearly in :math:`1/n`, the slope giving the exponent;
* :func:`recurrence_fit`: least-squares fit, over a window of the last
  coefficients, of the linear recurrence
  :math:`a_m = \sum_{j=1}^{J}\bigl(\sum_{k=0}^{K} P_{jk} m^{-k}\bigr) a_{m-j}`
  that the Darboux asymptotics :math:`a_n \simeq \sum_{\pm} t_\pm^{-n}
  n^{-1-s}(c_0 + c_1/n + \dots)` of :math:`J` singularities :math:`t_\pm` obey
  to :math:`O(m^{-K-1})`; the roots of :math:`\zeta^J = \sum_j P_{j0}\zeta^{J-j}`
  are :math:`\zeta = 1/t_\pm` (for :math:`J = 2`:
  :math:`P_{20} = -1/R^2`, :math:`P_{10} = 2\cos\vartheta/R`, and
  :math:`P_{21}/P_{20} = -2(1+s)`);
* :func:`dlog_pade`: poles and residues of Padé approximants of the
  logarithmic derivative of :math:`\ddot\Phi` (Baker's "Dlog Padé"): a
  singularity :math:`\ddot\Phi \sim (t-t_*)^{\sigma}` is a simple pole with
  residue :math:`\sigma`; :func:`pade_poles` gives the poles of the plain Padé
  approximant for comparison.

**From the equation** (quadratic drag, ``eq:basicproblemreducephi``).  In
Parker's variable :math:`w = (g\Phi - u_{y,0})/u_{x,0}` (``eq:basicproblemreducew``)
:math:`\ddot w = \alpha g\sqrt{1+w^2}` whose right-hand side is analytic except
at :math:`w = \pm i`, i.e. where :math:`u_{x,0}^2 + (u_{y,0}-g\Phi)^2 = 0`, where
the complex speed :math:`u_x^2+u_y^2` vanishes.  Since
:math:`|\sqrt{1+w^2}| \le 1 + |w|`, :math:`w` stays bounded along every finite
path (Gronwall), so these branch points are the only singularities.  There
:math:`\dot w = p_* \ne 0` (the first integral), hence
:math:`\sqrt{1+w^2} \propto (t-t_*)^{1/2}`, :math:`\ddot\Phi \propto (t-t_*)^{1/2}`,
:math:`\Phi = \text{analytic} + K (t-t_*)^{5/2}`: the exponent is
:math:`s = 5/2` and :math:`a_n \sim n^{-7/2} R^{-n}\cos(n\vartheta + c)`.

* :func:`parker_singularity`: the first integral
  :math:`\dot w^2 = C + \alpha g F(w)`, :math:`F(w) = w\sqrt{1+w^2} + \operatorname{arsinh} w`,
  :math:`C = g^2/u_{x,0}^2 - \alpha g F(w_0)` (the sign in front of
  :math:`\alpha g` is printed as a minus in ``eq:parkermess``, a misprint; see
  the module :mod:`drag_series.parker`), integrated as the quadrature
  :math:`t_* = \int_{w_0}^{i} d\omega/\sqrt{C + \alpha g F(\omega)}` along the
  straight segment of the complex :math:`w`-plane;
* :func:`velocity_pole`: the real zero :math:`t_z < 0` of :math:`\phi` (where
  :math:`\dot w = 0`; backwards in time the speed blows up).  :math:`\Phi` is
  analytic there, but :math:`u_x = u_{x,0}/\phi` has a pole, and since the
  autonomous equation is reversible about :math:`t_z`, the singularities come
  in mirror images :math:`2t_z - \bar t_*` (:func:`mirror_singularity`);
* :func:`continue_resolvent`, :func:`continued_singularity`: Taylor stepping of
  ``eq:basicproblemreducephi`` in complex time with the engine (mpmath
  ``mpc`` coefficients), finished by local inversion of the first integral;
* :func:`original_singularity`: the zero of the complex speed squared of the
  ORIGINAL equations of motion integrated along a complex-time segment with
  scipy's DOP853 (independent of the resolvent and of the series; any problem).

:func:`radius` and :func:`singularity` are the entry points;
:func:`reference_flight_times` gives the apex and landing times (DOP853 events)
that the radius is compared with.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
import numpy as np
from scipy.integrate import solve_ivp

from . import _validate as check
from . import taylor
from .drag_laws import QUADRATIC
from .drag_laws import QUADRATIC_SHEAR as SHEAR
from .special import parker_F

__all__ = [
    "Estimate",
    "METHODS",
    "radius",
    "singularity",
    "series_coefficients",
    "velocity_coefficients",
    "root_test",
    "ratio_test",
    "domb_sykes",
    "recurrence_fit",
    "dlog_pade",
    "pade_poles",
    "coefficient_amplitude",
    "parker_singularity",
    "velocity_pole",
    "mirror_singularity",
    "direct_singularity",
    "continue_resolvent",
    "continued_singularity",
    "local_amplitude",
    "original_singularity",
    "velocity_radius",
    "reference_flight_times",
    "partial_sum_errors",
]

#: methods accepted by :func:`radius` and :func:`singularity`
METHODS = ("auto", "direct", "parker", "continuation", "original", "recurrence",
           "dlog-pade", "domb-sykes")


@dataclass
class Estimate:
    """A located singularity ``t*`` (``Im t* >= 0``; its conjugate is implied).

    ``radius = |t*|``; ``exponent`` is ``s`` in ``Phi ~ (t - t*)^s`` (nan if the
    method does not give it); ``error`` an estimate of the absolute error of
    the radius (difference of two nearby variants of the method).
    """

    singularity: complex
    radius: float
    exponent: float
    error: float
    method: str


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------
def _quadratic(problem, who):
    """Check that ``problem`` is quadratic drag in a uniform fluid (its
    ``drag_law``) with ``alpha > 0``; return it."""
    if not _is_quadratic(problem):
        raise ValueError(f"{who} is specific to QuadraticDrag (the first integral of "
                         f"eq:basicproblemreducew), got {type(problem).__name__}; use a "
                         f"coefficient method (recurrence, dlog-pade, domb-sykes)")
    alpha = float(problem.alpha)
    if alpha == 0:
        raise ValueError("alpha must be > 0: for alpha = 0, Phi = t is entire "
                         "(no singularity, infinite radius)")
    return problem


def _upper(z):
    """The member of the pair ``z, conj(z)`` with ``Im >= 0``."""
    return z if z.imag >= 0 else z.conjugate()


def _mp_list(a):
    """Coefficients as mpmath numbers (exact conversion of floats)."""
    return [x if isinstance(x, (mpmath.mpf, mpmath.mpc)) else mpmath.mpf(float(x))
            for x in a]


def _check_coefficients(a, minimum, who):
    a = list(a)
    if len(a) < minimum:
        raise ValueError(f"{who} needs at least {minimum} coefficients, got {len(a)}")
    return a


def series_coefficients(problem, order: int = 400, dps: int = 60) -> list:
    """Coefficients ``0..order`` of the resolvent series of a single launch
    (``problem.coefficients(order, dps)``; mpmath numbers for ``dps`` given)."""
    check.single_launch(problem, "series_coefficients")
    return list(problem.coefficients(order, dps=dps))


def velocity_coefficients(problem, order: int = 200, dps: int = 60) -> list:
    r"""Taylor coefficients of :math:`u_x = u_{x,0}/\phi` (``eq:basicproblemxcompform``)
    by series division in the engine: the plain power series of the velocity,
    as opposed to the paper's ratio of series ``eq:u_x-terms``."""
    check.single_launch(problem, "velocity_coefficients")
    if problem.drag_law == SHEAR:
        raise ValueError("velocity_coefficients needs a resolvent Phi with u_x = ux0/phi "
                         "(QuadraticDrag, PowerLinearDrag); ShearFlow has u_x = gamma g Psi/Psi''")
    a = problem.coefficients(order + 1, dps=dps)
    ux0 = float(problem.ux0)
    with mpmath.workdps(dps or 15):
        phi = taylor.derivative(taylor.from_coefficients(list(a)))
        num = mpmath.mpf(ux0) if dps else ux0
        return list(taylor.divide([num] + [0 * num] * order, phi.coefficients(order)))


# ---------------------------------------------------------------------------
# estimates from the coefficients (generic)
# ---------------------------------------------------------------------------
def root_test(a):
    r"""``(n, |a_n|^{-1/n})`` for the non-zero coefficients ``n >= 1``
    (Cauchy-Hadamard: :math:`1/R = \limsup |a_n|^{1/n}`; converges like
    :math:`(1+s)\ln n/n`)."""
    a = _mp_list(a)
    n = np.array([k for k in range(1, len(a)) if a[k] != 0])
    r = np.array([float(abs(a[k]) ** (-mpmath.mpf(1) / k)) for k in n])
    return n, r


def ratio_test(a):
    r"""``(n, |a_{n-1}/a_n|)``: d'Alembert's ratio, which converges to
    :math:`R` only if a single real singularity dominates; for a
    complex-conjugate pair it oscillates forever."""
    a = _mp_list(a)
    n = np.array([k for k in range(2, len(a)) if a[k] != 0])
    r = np.array([float(abs(a[k - 1] / a[k])) for k in n])
    return n, r


def domb_sykes(a, degree: int = 2, start: float = 0.5):
    r"""Domb-Sykes plot for a complex-conjugate pair (Mercer & Roberts 1990).

    With :math:`D_n = a_n^2 - a_{n-1}a_{n+1}` (free of the oscillation
    :math:`\cos(n\vartheta + c)`),
    :math:`B_n^2 = D_n/D_{n-1} = R^{-2}\,(1 - 2(1+s)/n + O(n^{-2}))` and
    :math:`\cos\vartheta_n = \tfrac12(a_{n-1}B_n/a_n + a_{n+1}/(a_n B_n))`.

    Returns ``(n, R_n, cos_n, estimate)`` with :math:`R_n = 1/B_n` and an
    :class:`Estimate` from a polynomial fit (``degree``) of :math:`R_n` in
    :math:`1/n` over the last ``1 - start`` of the range: intercept :math:`R`,
    :math:`R_n \approx R(1 + (1+s)/n)` gives :math:`s`.
    """
    a = _check_coefficients(_mp_list(a), 12, "domb_sykes")
    ns, Rn, cn = [], [], []
    for n in range(3, len(a) - 1):
        num = a[n + 1] * a[n - 1] - a[n] ** 2
        den = a[n] * a[n - 2] - a[n - 1] ** 2
        if den == 0 or a[n] == 0:
            continue
        B2 = num / den
        if not (B2 > 0):
            continue
        B = mpmath.sqrt(B2)
        ns.append(n)
        Rn.append(float(1 / B))
        cn.append(float((a[n - 1] * B / a[n] + a[n + 1] / (a[n] * B)) / 2))
    ns, Rn, cn = np.array(ns), np.array(Rn), np.array(cn)
    if len(ns) < degree + 4:
        raise ValueError("domb_sykes: too few coefficients with a positive B_n^2 "
                         "(the dominant singularities are not one conjugate pair)")

    def fit(lo, deg):
        sel = ns >= lo
        x = 1.0 / ns[sel]
        cR = np.polynomial.polynomial.polyfit(x, Rn[sel], deg)
        cc = np.polynomial.polynomial.polyfit(x, cn[sel], deg)
        return cR, cc

    lo = ns[0] + start * (ns[-1] - ns[0])
    cR, cc = fit(lo, degree)
    cR2, _ = fit(lo, degree + 1)
    R = float(cR[0])
    cos = float(np.clip(cc[0], -1, 1))
    t = complex(R * cos, R * math.sqrt(max(0.0, 1 - cos * cos)))
    est = Estimate(t, R, float(cR[1] / cR[0] - 1), float(abs(cR2[0] - cR[0])), "domb-sykes")
    return ns, Rn, cn, est


def _recurrence_solve(a, J, K, window, end):
    rows, rhs = [], []
    for m in range(end - window + 1, end + 1):
        if a[m] == 0:
            continue
        scale = 1 / abs(a[m])
        inv = [mpmath.mpf(m) ** (-k) for k in range(K + 1)]
        rows.append([a[m - j] * scale * inv[k] for j in range(1, J + 1) for k in range(K + 1)])
        rhs.append(a[m] * scale)
    if len(rows) < J * (K + 1):
        raise ValueError("recurrence_fit: the window holds fewer non-zero coefficients "
                         "than unknowns; increase window")
    x, _ = mpmath.qr_solve(mpmath.matrix(rows), mpmath.matrix(rhs))
    P = [[x[(j - 1) * (K + 1) + k] for k in range(K + 1)] for j in range(1, J + 1)]
    # characteristic polynomial zeta^J - sum_j P_j0 zeta^(J-j): roots zeta = 1/t
    poly = [mpmath.mpf(1)] + [-P[j][0] for j in range(J)]
    if J == 1:
        zetas = [P[0][0]]
    elif J == 2:
        disc = mpmath.sqrt(P[0][0] ** 2 + 4 * P[1][0])
        zetas = [(P[0][0] + disc) / 2, (P[0][0] - disc) / 2]
    else:
        zetas = _polyroots(poly[::-1])
    ts = [1 / z for z in zetas if z != 0]
    t = min(ts, key=abs)
    exponent = mpmath.nan
    if J == 1 and K >= 1:
        exponent = -P[0][1] / P[0][0] - 1          # a_m/a_{m-1} = zeta (1 - (1+s)/m)
    elif J == 2 and K >= 1 and abs(mpmath.im(t)) > 0:
        exponent = -P[1][1] / (2 * P[1][0]) - 1    # P_2(m) = -R^-2 (1 - 2(1+s)/m)
    return complex(t), float(mpmath.re(exponent)), [complex(z) for z in ts]


def recurrence_fit(a, terms: int = 5, window: int = 40, singularities="auto",
                   end: int | None = None, dps: int | None = None) -> Estimate:
    r"""Singularity from a windowed least-squares fit of the linear recurrence
    :math:`a_m = \sum_{j=1}^{J}\sum_{k=0}^{K} P_{jk}\, m^{-k}\, a_{m-j}`.

    ``singularities`` is :math:`J` (2 for one complex-conjugate pair, 1 for a
    single real singularity, 3 for a pair and a real one, 4 for two pairs), a
    tuple of candidates for :math:`J` (the fit with the smallest relative
    error estimate is kept), or ``"auto"`` = ``(2, 1)``.  ``terms`` is
    :math:`K`; the window is the ``window`` coefficients ending at ``end``
    (default: the last).  Each equation is scaled by :math:`1/|a_m|`.  The fit
    is solved by QR in mpmath at ``dps`` digits (default: the current
    precision, at least 60: the columns :math:`m^{-k}a_{m-j}` are nearly
    collinear).  The error estimate is the change of the radius when
    ``terms`` is lowered by one and the window moved back by ``window // 2``.
    The exponent ``s`` of :math:`(t-t_*)^s` is returned for :math:`J \le 2`
    (:math:`P_{21}/P_{20} = -2(1+s)` for a pair, :math:`P_{11}/P_{10} = -(1+s)`
    for a real singularity).

    Limitations: a pair close to the real axis (period :math:`2\pi/\vartheta`
    longer than the window) and a second pair of nearly the same modulus (fast,
    steep downward launches) make the fit ill-conditioned; the error estimate
    then is large, and :func:`dlog_pade` or a longer window is the remedy.
    """
    a = _mp_list(a)
    for name, value, lo in (("terms", terms, 0), ("window", window, 1)):
        if isinstance(value, bool) or not isinstance(value, int) or value < lo:
            raise ValueError(f"{name} must be an integer >= {lo}, got {value!r}")
    if singularities == "auto":
        singularities = (2, 1)
    if isinstance(singularities, tuple):
        fits = []
        for J in singularities:
            try:
                fits.append(recurrence_fit(a, terms, window, J, end, dps))
            except (ValueError, ZeroDivisionError):
                continue
        if not fits:
            raise ValueError(f"recurrence_fit: no fit with J in {singularities} succeeded")
        return min(fits, key=lambda e: e.error / e.radius)
    if isinstance(singularities, bool) or not isinstance(singularities, int) or singularities < 1:
        raise ValueError(f"singularities must be an integer >= 1 or 'auto', got {singularities!r}")
    end = len(a) - 1 if end is None else int(end)
    need = window + singularities + window // 2
    if end < need or end > len(a) - 1:
        raise ValueError(f"recurrence_fit needs end in [{need}, {len(a) - 1}] "
                         f"(1.5 windows + singularities coefficients), got end = {end}")
    with mpmath.workdps(dps or max(60, mpmath.mp.dps)):
        t, s, _ = _recurrence_solve(a, singularities, terms, window, end)
        t2, _, _ = _recurrence_solve(a, singularities, max(terms - 1, 0), window,
                                     end - window // 2)
    t = _upper(t)
    return Estimate(t, abs(t), s, abs(abs(t2) - abs(t)), "recurrence")


def _polyroots(q):
    """Roots of sum_k q[k] t^k: numpy's companion-matrix roots polished by
    Newton's method in mpmath (mpmath.polyroots is slow at degree 20+)."""
    q = list(q)
    while q and q[-1] == 0:
        q.pop()
    desc = q[::-1]
    scale = max(abs(c) for c in desc)
    approx = np.roots(np.array([complex(c / scale) for c in desc]))
    out = []
    for r in approx:
        z = mpmath.mpc(complex(r))
        for _ in range(60):
            f, df = mpmath.polyval(desc, z, derivative=True)
            if df == 0:
                break
            dz = f / df
            z -= dz
            if abs(dz) <= abs(z) * mpmath.mpf(2) ** (-mpmath.mp.prec + 8):
                break
        out.append(z)
    return out


def _log_derivative_coefficients(a, m, count):
    b = taylor.from_coefficients(a)
    for _ in range(m):
        b = taylor.derivative(b)
    if b[0] == 0:
        raise ValueError(f"dlog_pade: derivative {m} of the series vanishes at t = 0; "
                         f"choose another derivative")
    return taylor.derivative(taylor.log(b)).coefficients(count - 1)


def pade_poles(a, degree: int = 20, derivative: int = 0, dps: int | None = None):
    """Poles (sorted by modulus) of the ``[degree/degree]`` Padé approximant
    (``mpmath.pade``) of the ``derivative``-th derivative of the series.  For a
    branch point they line up along a cut ending at the singularity."""
    a = _check_coefficients(_mp_list(a), 2 * degree + derivative + 1, "pade_poles")
    with mpmath.workdps(dps or max(30, mpmath.mp.dps)):
        b = taylor.from_coefficients(a)
        for _ in range(derivative):
            b = taylor.derivative(b)
        c = b.coefficients(2 * degree)
        _, q = _pade_in_scaled_time(c, degree)
        roots = _polyroots(q)
    return sorted((complex(r) for r in roots), key=abs)


def _scale(c):
    """A time scale rho ~ the radius (root test on the last coefficient), so
    that the rescaled coefficients c_n rho^n are of order one."""
    last = next((abs(x) ** (-mpmath.mpf(1) / n) for n, x in
                 reversed(list(enumerate(c))) if n > 0 and x != 0), mpmath.mpf(1))
    return last


def _pade_in_scaled_time(c, degree):
    """Padé approximant of sum c_n t^n computed in tau = t/rho; returns the
    numerator and denominator coefficients in t."""
    rho = _scale(c)
    cs = [x * rho ** n for n, x in enumerate(c)]
    p, q = mpmath.pade(cs, degree, degree)
    return [x / rho ** n for n, x in enumerate(p)], [x / rho ** n for n, x in enumerate(q)]


def _dlog_pade(a, degree, derivative):
    c = _log_derivative_coefficients(a, derivative, 2 * degree + 1)
    p, q = _pade_in_scaled_time(c, degree)
    roots = _polyroots(q)
    dq = [k * q[k] for k in range(len(q) - 1, 0, -1)]
    out = []
    for r in roots:
        res = mpmath.polyval(p[::-1], r) / mpmath.polyval(dq, r)
        out.append((complex(r), complex(res)))
    return sorted(out, key=lambda z: abs(z[0]))


def dlog_pade(a, degree: int = 20, derivative: int = 2, min_residue: float = 0.05,
              dps: int | None = None):
    r"""Dlog-Padé estimate of the nearest singularity.

    The ``[degree/degree]`` Padé approximant of
    :math:`\frac{d}{dt}\log \Phi^{(m)}(t)` (``m = derivative``) has a simple
    pole at each singularity :math:`\Phi^{(m)} \sim (t-t_*)^{\sigma}` with
    residue :math:`\sigma`, so the exponent of :math:`\Phi` is
    :math:`s = \sigma + m`.  Poles with ``|residue| < min_residue`` (Froissart
    doublets, cut-approximating poles) and poles with a residue within
    ``1e-3`` of a positive integer (zeros of :math:`\Phi^{(m)}`, not
    singularities) are skipped.  The singular factor must be multiplicative
    (:math:`\Phi^{(m)} = (t-t_*)^\sigma \times` analytic): true for
    :math:`\ddot\Phi` of quadratic drag, not for an additive
    :math:`\beta\phi` (power + linear drag), where :func:`recurrence_fit` is
    the method.  Returns
    ``(estimate, poles)`` where ``poles`` is a list of ``(pole, residue)``
    sorted by modulus; the error estimate compares ``degree`` with
    ``degree - 2``.
    """
    a = _check_coefficients(_mp_list(a), 2 * degree + derivative + 2, "dlog_pade")
    if degree < 4:
        raise ValueError(f"degree must be >= 4, got {degree!r}")
    with mpmath.workdps(dps or max(30, mpmath.mp.dps)):
        poles = _dlog_pade(a, degree, derivative)
        poles2 = _dlog_pade(a, degree - 2, derivative)

    def nearest(ps):
        good = [(t, r) for t, r in ps if abs(r) >= min_residue
                and not (round(r.real) >= 1 and abs(r - round(r.real)) < 1e-3)]
        if not good:
            raise ValueError("dlog_pade: no pole with |residue| >= min_residue")
        return good[0]

    t, res = nearest(poles)
    t2, _ = nearest(poles2)
    t = _upper(t)
    est = Estimate(t, abs(t), res.real + derivative, abs(abs(t2) - abs(t)), "dlog-pade")
    return est, poles


def coefficient_amplitude(a, t_star: complex, exponent: float = 2.5, terms: int = 4,
                          window: int = 80):
    r"""Amplitude :math:`A` and phase :math:`c` of the Darboux asymptotics
    :math:`a_n \approx A\, n^{-(1+s)} R^{-n}\cos(n\vartheta - c)`, with
    :math:`t_* = R e^{i\vartheta}` and ``s = exponent`` given: linear least
    squares of :math:`a_n n^{1+s} R^n` on
    :math:`\{\cos n\vartheta, \sin n\vartheta\}\times\{1, n^{-1}, \dots\}`
    over the last ``window`` coefficients."""
    a = _check_coefficients(_mp_list(a), window + 2, "coefficient_amplitude")
    t_star = check.complex_scalar("t_star", t_star)
    R, th = abs(t_star), math.atan2(t_star.imag, t_star.real)
    N = len(a) - 1
    rows, rhs = [], []
    for n in range(N - window + 1, N + 1):
        rows.append([f(n * th) * n ** (-k) for k in range(terms) for f in (math.cos, math.sin)])
        rhs.append(float(a[n] * mpmath.mpf(n) ** (1 + exponent) * mpmath.mpf(R) ** n))
    x = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)[0]
    A = math.hypot(x[0], x[1])
    return A, math.atan2(x[1], x[0])


# ---------------------------------------------------------------------------
# the singularity from the equation (quadratic drag)
# ---------------------------------------------------------------------------
def _parker_data(problem):
    ux0, uy0 = np.asarray(problem.ux0, float), np.asarray(problem.uy0, float)
    return ux0, uy0, float(problem.alpha), float(problem.g)


_GL16 = np.polynomial.legendre.leggauss(16)


def _gl(edges):
    """16-point Gauss-Legendre nodes and weights on consecutive panels;
    ``edges`` has shape (P+1,) + batch.  Returns arrays of shape (16 P,) + batch,
    ordered from the first edge to the last."""
    edges = np.asarray(edges, float)
    x, wt = _GL16
    a, b = edges[:-1], edges[1:]
    ext = (1, 16) + (1,) * (edges.ndim - 1)
    x, wt = x.reshape(ext), wt.reshape(ext)
    nodes = 0.5 * (a + b)[:, None] + 0.5 * (b - a)[:, None] * x
    wts = 0.5 * (b - a)[:, None] * wt
    shape = (-1,) + edges.shape[1:]
    return nodes.reshape(shape), wts.reshape(shape)


def _path_nodes(d, panels):
    r"""Nodes :math:`\lambda_k` and weights of :math:`\int_0^1 f(\lambda)\,d\lambda`
    for an integrand smooth in :math:`\mu = \sqrt{1-\lambda}` near
    :math:`\lambda = 1` (the branch point) and possibly with a singularity at
    a distance ~``d`` (batch array) from :math:`\lambda = 0` (the zero
    :math:`w_z` of :math:`\dot w^2` near :math:`w_0`): panels graded
    geometrically from ``d/4`` on :math:`[0, 1/2]`, uniform in :math:`\mu` on
    :math:`[1/2, 1]`."""
    d = np.clip(np.asarray(d, float) / 4, 1e-12, 0.5)
    G = 2 * panels
    ratio = (0.5 / d) ** (1.0 / G)
    k = np.arange(G + 1).reshape((-1,) + (1,) * d.ndim)
    edges = np.concatenate([np.zeros((1,) + d.shape), d * ratio ** k])
    lamA, wA = _gl(edges)
    muB, wB = _gl(np.linspace(math.sqrt(0.5), 0.0, panels + 1))
    lamB = 1 - muB ** 2
    wB = -2 * muB * wB          # d lambda = -2 mu d mu, mu decreasing
    lamB = np.broadcast_to(lamB.reshape((-1,) + (1,) * d.ndim), (len(lamB),) + d.shape)
    wB = np.broadcast_to(wB.reshape((-1,) + (1,) * d.ndim), lamB.shape)
    return np.concatenate([lamA, lamB]), np.concatenate([wA, wB])


def _start_distance(w0, C, alpha, g):
    """Distance, in lambda, from the start of the straight path to the nearest
    zero of C + alpha g F (linearised at w0)."""
    s0 = np.sqrt(1 + w0 * w0)
    return np.abs((C + alpha * g * parker_F(w0)) / (2 * alpha * g * s0)) / np.abs(1j - w0)


def _parker_float(ux0, uy0, alpha, g, panels):
    r"""float64 straight-path quadrature, vectorised over launches; the branch
    of sqrt(C + alpha g F) is continued node by node."""
    w0 = -uy0 / ux0
    C = (g / ux0) ** 2 - alpha * g * parker_F(w0)
    lam, wts = _path_nodes(_start_distance(w0, C, alpha, g), panels)
    total = np.zeros(np.shape(w0), complex)
    prev = (g / ux0).astype(complex)
    for lk, wk in zip(lam, wts):
        om = w0 + lk * (1j - w0)
        p = np.sqrt(C + alpha * g * parker_F(om))
        p = np.where((p * np.conj(prev)).real < 0, -p, p)
        total = total + wk * (1j - w0) / p
        prev = p
    return total


def _parker_mp(ux0, uy0, alpha, g, panels):
    ux0, uy0, alpha, g = (mpmath.mpf(v) for v in (ux0, uy0, alpha, g))
    w0 = -uy0 / ux0
    F = lambda w: w * mpmath.sqrt(1 + w * w) + mpmath.asinh(w)
    C = (g / ux0) ** 2 - alpha * g * F(w0)

    def p2(lam):
        return C + alpha * g * F(w0 + lam * (1j - w0))

    d = float(_start_distance(float(w0), float(C), float(alpha), float(g)))
    # break points: geometric near lambda = 0, then the branch-point end
    pts = [0.0]
    x = max(min(d / 4, 0.5), 1e-12)
    while x < 0.5:
        pts.append(x)
        x *= 4
    pts += [0.5, 1.0]
    # crossings of the cut of the principal sqrt (float scan, refined)
    grid = np.unique(np.concatenate([np.linspace(a, b, 33) for a, b in zip(pts[:-1], pts[1:])]))
    vals = [complex(p2(mpmath.mpf(v))) for v in grid]
    cuts = []
    for k in range(len(grid) - 1):
        v0, v1 = vals[k], vals[k + 1]
        if v0.real < 0 and v1.real < 0 and (v0.imag >= 0) != (v1.imag >= 0):
            cuts.append(mpmath.findroot(lambda lam: mpmath.im(p2(lam)),
                                        (mpmath.mpf(grid[k]), mpmath.mpf(grid[k + 1])),
                                        solver="anderson"))
    bounds = sorted([mpmath.mpf(v) for v in pts] + cuts)
    total, sign = mpmath.mpc(0), 1
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        if hi > lo:
            total += sign * mpmath.quad(lambda lam: (1j - w0) / mpmath.sqrt(p2(lam)), [lo, hi])
        if hi in cuts:
            sign = -sign
    return total


def parker_singularity(problem, dps: int | None = None, panels: int = 16):
    r"""The branch point :math:`t_*` (``Im >= 0``) from the first integral of
    Parker's equation ``eq:basicproblemreducew`` (``eq:parkermess`` with the
    sign corrected):

    .. math::
        t_* = \int_{w_0}^{\,i} \frac{d\omega}{\sqrt{C + \alpha g\,F(\omega)}},\quad
        F(\omega) = \omega\sqrt{1+\omega^2} + \operatorname{arsinh}\omega,\quad
        C = \frac{g^2}{u_{x,0}^2} - \alpha g F(w_0),\quad w_0 = -\frac{u_{y,0}}{u_{x,0}},

    along the straight segment :math:`\omega = w_0 + \lambda(i - w_0)`,
    :math:`\lambda = 1-\mu^2` (which makes the integrand smooth at the branch
    point).  On this segment :math:`1+\omega^2` stays in the right half plane,
    so :math:`\sqrt{1+\omega^2}` and :math:`\operatorname{arsinh}` are the
    principal branches; the branch of the outer root is continued from
    :math:`g/u_{x,0}` at :math:`\omega = w_0`.

    ``dps=None``: float64, vectorised over a batch (returns a complex array of
    the batch shape, or a complex); ``dps=d``: an mpmath ``mpc`` at ``d``
    digits (single launch).
    Whether this is the NEAREST singularity is checked by :func:`direct_singularity`
    (mirror images) and the coefficient methods.
    """
    _quadratic(problem, "parker_singularity")
    dps = check.dps(dps)
    ux0, uy0, alpha, g = _parker_data(problem)
    if dps is None:
        t = _parker_float(ux0, uy0, alpha, g, panels)
        return t if t.ndim else complex(t)
    check.single_launch(problem, "parker_singularity with dps")
    with mpmath.workdps(dps):
        return _parker_mp(float(ux0), float(uy0), alpha, g, panels)


def velocity_pole(problem, dps: int | None = None):
    r"""The real zero :math:`t_z < 0` of :math:`\phi = \dot\Phi` (a simple pole
    of :math:`u_x = u_{x,0}/\phi`, ``eq:basicproblemxcompform``).

    Backwards in time :math:`w` decreases from :math:`w_0` while
    :math:`\dot w = \sqrt{C + \alpha g F(w)}` (real) decreases to 0 at the
    root :math:`w_z < w_0` of :math:`C + \alpha g F(w_z) = 0` (which exists
    because :math:`F(w)\to-\infty`), so

    .. math::
        t_z = -\int_{w_z}^{w_0}\frac{d\omega}{\sqrt{C + \alpha g F(\omega)}},

    evaluated with :math:`\omega = w_z + (w_0 - w_z)\nu^2`.  At :math:`t_z`
    the speed :math:`u = \sqrt{C+\alpha g F}\ldots/\phi` blows up (the time
    reversal of the deceleration of a fast projectile).
    ``dps=None``: float64 (batch allowed); ``dps=d``: mpmath (single launch).
    """
    _quadratic(problem, "velocity_pole")
    dps = check.dps(dps)
    ux0, uy0, alpha, g = _parker_data(problem)
    if dps is None:
        w0 = -uy0 / ux0
        C = (g / ux0) ** 2 - alpha * g * parker_F(w0)
        F = lambda w: C + alpha * g * parker_F(w)
        lo = w0 - 1.0
        for _ in range(200):
            bad = F(lo) > 0
            if not np.any(bad):
                break
            lo = np.where(bad, w0 - 2 * (w0 - lo), lo)
        hi = np.array(w0, dtype=float)
        for _ in range(200):  # bisection to rounding
            mid = 0.5 * (lo + hi)
            neg = F(mid) <= 0
            lo, hi = np.where(neg, mid, lo), np.where(neg, hi, mid)
        wz = lo
        nu, wts = _gl(np.linspace(0.0, 1.0, 17))
        total = np.zeros_like(w0)
        for n, wt in zip(nu, wts):
            om = wz + (w0 - wz) * n * n
            val = np.sqrt(np.maximum(F(om), 0.0))
            total = total + wt * 2 * (w0 - wz) * n / np.where(val > 0, val, np.inf)
        return -total if np.ndim(total) else float(-total)
    check.single_launch(problem, "velocity_pole with dps")
    with mpmath.workdps(dps):
        ux0, uy0, alpha, g = (mpmath.mpf(float(v)) for v in (ux0, uy0, alpha, g))
        w0 = -uy0 / ux0
        Fm = lambda w: w * mpmath.sqrt(1 + w * w) + mpmath.asinh(w)
        C = (g / ux0) ** 2 - alpha * g * Fm(w0)
        G = lambda w: C + alpha * g * Fm(w)
        lo = w0 - 1
        while G(lo) > 0:
            lo = w0 - 2 * (w0 - lo)
        wz = mpmath.findroot(G, (lo, w0), solver="anderson")
        L = w0 - wz
        # near nu = 0, G = 2 alpha g sqrt(1 + wz^2) L nu^2 (1 + O(nu^2)) cancels
        # catastrophically: use its limit there (relative error O(nu^2))
        limit = 2 * L / mpmath.sqrt(2 * alpha * g * mpmath.sqrt(1 + wz * wz) * L)
        tiny = mpmath.mpf(10) ** (-dps // 3)

        def integrand(n):
            if n < tiny:
                return limit
            return 2 * L * n / mpmath.sqrt(G(wz + L * n * n))

        return -mpmath.quad(integrand, [0, 1])


def mirror_singularity(problem):
    r"""The mirror image :math:`2t_z - \bar t_*` of the branch point (float64).

    :math:`\dot w(t_z) = 0` and ``eq:basicproblemreducew`` is autonomous and
    invariant under :math:`t\to -t`, so :math:`w(t_z+\tau) = w(t_z-\tau)`: every
    singularity :math:`t_*` has the image :math:`2t_z - t_*`.  It is nearer to
    0 than :math:`t_*` when :math:`\operatorname{Re} t_* < t_z`."""
    t = parker_singularity(problem)
    tz = velocity_pole(problem)
    return 2 * tz - np.conj(t)


def direct_singularity(problem, panels: int = 16):
    r"""The nearest singularity from the equation (float64, batch allowed):
    the nearer of :func:`parker_singularity` and its mirror image
    :func:`mirror_singularity`."""
    t = np.asarray(parker_singularity(problem, panels=panels))
    m = 2 * np.asarray(velocity_pole(problem)) - np.conj(t)
    out = np.where(np.abs(m) < np.abs(t), m, t)
    return out if out.ndim else complex(out)


def velocity_radius(problem):
    r"""Radius of the plain Taylor series of :math:`u_x = u_{x,0}/\phi`
    (:func:`velocity_coefficients`): :math:`\min(R, |t_z|)`, the nearer of the
    branch point of :math:`\Phi` (:func:`direct_singularity`, also a branch
    point of :math:`\phi`) and the real zero :math:`t_z` of :math:`\phi`
    (:func:`velocity_pole`), where :math:`u_x` has a pole.  The paper's ratio
    form ``eq:u_x-terms`` is limited by :math:`R` only.  float64, batch allowed."""
    R = np.abs(np.asarray(direct_singularity(problem)))
    out = np.minimum(R, np.abs(np.asarray(velocity_pole(problem))))
    return out if out.ndim else float(out)


def _local_resolvent(ux0, uy0, alpha, g, Phi_c, phi_c, root_c):
    """``eq:basicproblemreducephi`` re-expanded about a point ``t_c``:
    Phi(t_c) = Phi_c, phi(t_c) = phi_c, and the square root continued from its
    value ``root_c`` at ``t_c``."""
    return taylor.Series.recursive(lambda P: taylor.integral(taylor.integral(
        alpha * taylor.sqrt(ux0 ** 2 + (uy0 - g * P) ** 2, s0=root_c), phi_c), Phi_c))


def continue_resolvent(problem, t, dps: int = 30, order: int = 30):
    r"""Analytic continuation of :math:`\Phi` along the straight segment from 0
    to a complex time ``t`` by Taylor steps of ``eq:basicproblemreducephi``
    (the engine with mpmath ``mpc`` coefficients; the square root is continued
    step by step from :math:`\sqrt{u_{x,0}^2+u_{y,0}^2}` at ``t = 0``).

    The step is :math:`h = \min_{k\in\{N-1,N\}} (\varepsilon/|c_k|)^{1/k}`
    (Jorba & Zou), :math:`\varepsilon = 10^{-\mathrm{dps}}`, so steps shrink
    near a singularity.  Returns ``(Phi, phi, Phi'', steps)`` at ``t``
    (mpmath numbers).
    """
    _quadratic(problem, "continue_resolvent")
    check.single_launch(problem, "continue_resolvent")
    dps = check.dps(dps)
    order = check.order(order)
    if order < 4:
        raise ValueError(f"order must be >= 4, got {order}")
    t = check.complex_scalar("t", t)
    with mpmath.workdps(dps):
        ux0, uy0, alpha, g = (mpmath.mpf(float(v)) for v in _parker_data(problem))
        target = mpmath.mpc(t)
        eps = mpmath.mpf(10) ** (-dps)
        c = mpmath.mpc(0)
        Phi, phi = mpmath.mpc(0), mpmath.mpc(1)
        root = mpmath.mpc(mpmath.sqrt(ux0 ** 2 + uy0 ** 2))
        steps = 0
        while True:
            S = _local_resolvent(ux0, uy0, alpha, g, Phi, phi, root).coefficients(order)
            h = min((eps / abs(S[k])) ** (mpmath.mpf(1) / k)
                    for k in (order - 1, order) if S[k] != 0)
            rem = target - c
            last = abs(rem) <= h
            dt = rem if last else rem / abs(rem) * h
            Phi = taylor.horner(S, dt)
            phi = taylor.horner_derivative(S, dt, 1)
            root = taylor.horner_derivative(S, dt, 2) / alpha
            c += dt
            steps += 1
            if steps > 100000:  # pragma: no cover - a guard, never reached in tests
                raise RuntimeError("continue_resolvent: too many steps (singular path?)")
            if last:
                return +Phi, +phi, +(alpha * root), steps


def _local_inversion(ux0, uy0, alpha, g, c, Phi, phi, Phi2):
    """t* = c + int_{w_c}^{±i} dω / w'(ω) on the short straight segment."""
    wc = (g * Phi - uy0) / ux0
    pc = g * phi / ux0
    sc = Phi2 / (alpha * ux0)
    wt = mpmath.mpc(0, 1) if abs(wc - 1j) < abs(wc + 1j) else mpmath.mpc(0, -1)

    def integrand(mu):
        lam = 1 - mu * mu
        om = wc + lam * (wt - wc)
        s = sc * mpmath.sqrt(mu * mu * (om + wt) / (wc + wt))
        dF = om * s - wc * sc + mpmath.log((om + s) / (wc + sc))
        p = pc * mpmath.sqrt(1 + alpha * g * dF / pc ** 2)
        return 2 * mu * (wt - wc) / p

    return c + mpmath.quad(integrand, [0, 1]), wt


def continued_singularity(problem, guess=None, dps: int = 30, fraction: float = 0.9,
                          tol: float | None = None, max_iter: int = 8):
    r"""The branch point located by continuation in complex time.

    Starting from ``guess`` (default: :func:`direct_singularity`), repeat:
    continue :math:`\Phi` from 0 to :math:`c = \text{fraction}\cdot t_*`
    (:func:`continue_resolvent`) and invert the first integral locally,
    :math:`t_* = c + \int_{w(c)}^{\pm i} d\omega/\dot w(\omega)` with
    :math:`\dot w^2 = \dot w(c)^2 + \alpha g (F(\omega) - F(w(c)))` and all
    roots continued from their values at :math:`c` (a short segment, so the
    principal branches of the ratios apply).  This is Newton's method for
    :math:`u_{x,0}^2 + (u_{y,0} - g\Phi)^2 = 0` done exactly (the local series
    converges too slowly ON the circle through :math:`t_*` for a root finder).
    Returns the mpmath complex :math:`t_*` (``Im >= 0`` for the default guess).
    """
    _quadratic(problem, "continued_singularity")
    check.single_launch(problem, "continued_singularity")
    if not (0 < fraction < 1):
        raise ValueError(f"fraction must lie in (0, 1), got {fraction!r}")
    dps = check.dps(dps)
    if guess is None:
        t = complex(direct_singularity(problem))
    else:
        t = complex(check.complex_scalar("guess", guess))
    with mpmath.workdps(dps):
        ux0, uy0, alpha, g = (mpmath.mpf(float(v)) for v in _parker_data(problem))
        tol = mpmath.mpf(10) ** (-(dps - 5)) if tol is None else mpmath.mpf(tol)
        t = mpmath.mpc(t)
        for _ in range(max_iter):
            c = fraction * t
            Phi, phi, Phi2, _ = continue_resolvent(problem, c, dps=dps)
            new, _ = _local_inversion(ux0, uy0, alpha, g, c, Phi, phi, Phi2)
            done = abs(new - t) < tol * abs(new)
            t = new
            if done:
                break
        return t


def local_amplitude(problem, t_star=None, dps: int = 30):
    r"""The predicted Darboux amplitude of the coefficients of :math:`\Phi`.

    Near :math:`t_*`: :math:`w = i + p_*(t-t_*) + \dots`, so
    :math:`1 + w^2 \approx 2ip_*(t-t_*)` and integrating
    :math:`\ddot w = \alpha g\sqrt{1+w^2}` twice gives
    :math:`\Phi \ni \tfrac{4}{15}\alpha u_{x,0}\sqrt{2ip_*}\,(t-t_*)^{5/2}`.
    With :math:`[t^n](1-t/t_*)^{5/2} \approx n^{-7/2}t_*^{-n}/\Gamma(-5/2)` and the
    conjugate singularity, :math:`a_n \approx A n^{-7/2}R^{-n}\cos(n\vartheta - c)` with

    .. math::
        A = \frac{\alpha u_{x,0}\sqrt{2|p_*|}\,R^{5/2}}{\sqrt\pi},

    :math:`p_* = \dot w(t_*)` from the local inversion.  Returns ``A``.
    """
    _quadratic(problem, "local_amplitude")
    with mpmath.workdps(dps):
        ts = continued_singularity(problem, dps=dps) if t_star is None else mpmath.mpc(t_star)
        ux0, uy0, alpha, g = (mpmath.mpf(float(v)) for v in _parker_data(problem))
        c = mpmath.mpf("0.9") * ts
        Phi, phi, Phi2, _ = continue_resolvent(problem, c, dps=dps)
        wc, pc, sc = (g * Phi - uy0) / ux0, g * phi / ux0, Phi2 / (alpha * ux0)
        wt = mpmath.mpc(0, 1) if abs(wc - 1j) < abs(wc + 1j) else mpmath.mpc(0, -1)
        dF = -wc * sc + mpmath.log(wt / (wc + sc))
        p_star = pc * mpmath.sqrt(1 + alpha * g * dF / pc ** 2)
        R = abs(ts)
        return float(alpha * ux0 * mpmath.sqrt(2 * abs(p_star)) * R ** 2.5 / mpmath.sqrt(mpmath.pi))


def _speed_squared(problem, state, rate):
    """Squared speed relative to the fluid and its time derivative from the
    state ``(x, y, vx, vy)`` and its rate (uniform fluid velocity, or the
    shear flow ``V = (gamma y, 0)`` of :class:`~drag_series.shear.ShearFlow`)."""
    x, y, vx, vy = state
    _, _, dvx, dvy = rate
    if problem.drag_law == SHEAR:
        gamma = complex(np.asarray(problem.gamma))
        ux, dux = vx - gamma * y, dvx - gamma * vy
        uy, duy = vy, dvy
    else:
        Vx, Vy = problem.fluid_velocity
        ux, dux, uy, duy = vx - Vx, dvx, vy - Vy, dvy
    return ux * ux + uy * uy, 2 * (ux * dux + uy * duy)


def original_singularity(problem, guess, rtol: float = 1e-12, atol: float = 1e-14,
                         approach=(0.1, 0.03, 0.01, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5)):
    r"""Zero of the complex speed squared :math:`S = \|\mathbf v - \mathbf V\|^2`
    (relative to the fluid) of the ORIGINAL equations of motion
    (``problem.equations_of_motion``) continued to complex time.

    The state is integrated along :math:`t = \sigma t_1`, :math:`\sigma \in [0, 1]`,
    :math:`d/d\sigma = t_1\, d/dt`, with scipy's DOP853 in complex arithmetic.
    Since :math:`S` vanishes at a branch point of the solution, the root is
    approached from inside: with :math:`t_1 = (1-\delta)t` for the decreasing
    ``approach`` values :math:`\delta`, one Newton step
    :math:`t \leftarrow t_1 - S(t_1)/\dot S(t_1)` each (error
    :math:`O(\delta^2)`).  Independent of the resolvent and of the series.
    The drag law is evaluated with numpy's principal branches; a crossing of
    the cut (negative real :math:`S`) along the path raises ``ValueError``.
    Returns a complex.
    """
    check.single_launch(problem, "original_singularity")
    guess = check.complex_scalar("guess", guess)
    rtol, atol = check.tolerance("rtol", rtol), check.tolerance("atol", atol)
    x0 = np.array([complex(np.asarray(c)) for c in problem.initial_state()])

    def state_at(t1):
        def f(_, s):
            return t1 * np.array(problem.equations_of_motion(0.0, s, np), dtype=complex)

        sol = solve_ivp(f, (0.0, 1.0), x0, method="DOP853", rtol=rtol, atol=atol,
                        dense_output=True)
        if not sol.success:  # pragma: no cover - reported, not hidden
            raise RuntimeError(f"DOP853 failed: {sol.message}")
        sig = np.linspace(0, 1, 201)
        st = sol.sol(sig)
        S, _ = _speed_squared(problem, st, st)
        crossing = (S.real[:-1] < 0) & (S.real[1:] < 0) & \
            (np.sign(S.imag[:-1]) != np.sign(S.imag[1:]))
        if np.any(crossing):
            raise ValueError("original_singularity: the speed squared crosses the cut of "
                             "the principal branch along the path")
        end = sol.y[:, -1]
        return end, np.array(problem.equations_of_motion(0.0, end, np), dtype=complex)

    t = complex(guess)
    for delta in approach:
        t1 = (1 - delta) * t
        S, dS = _speed_squared(problem, *state_at(t1))
        t = t1 - S / dS
    return complex(t)


# ---------------------------------------------------------------------------
# entry points
# ---------------------------------------------------------------------------
def _estimate(problem, method, order, dps):
    if method == "auto":
        method = "direct" if _is_quadratic(problem) else "recurrence"
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if method == "direct":
        t = complex(direct_singularity(problem))
        return Estimate(_upper(t), abs(t), 2.5, float("nan"), "direct")
    if method == "parker":
        t = complex(parker_singularity(problem, dps=dps))
        return Estimate(_upper(t), abs(t), 2.5, float("nan"), "parker")
    if method == "continuation":
        t = complex(continued_singularity(problem, dps=min(dps, 40)))
        return Estimate(_upper(t), abs(t), 2.5, float("nan"), "continuation")
    if method == "original":
        if _is_quadratic(problem):
            guess = complex(direct_singularity(problem))
        else:
            guess = recurrence_fit(series_coefficients(problem, 160, 40), terms=3).singularity
        t = original_singularity(problem, guess)
        return Estimate(_upper(t), abs(t), float("nan"), float("nan"), "original")
    a = series_coefficients(problem, order, dps)
    if method == "recurrence":
        return recurrence_fit(a, dps=dps)
    if method == "dlog-pade":
        # the square root sits in the highest derivative of the resolvent equation
        return dlog_pade(a, derivative=3 if problem.drag_law == SHEAR else 2, dps=dps)[0]
    return domb_sykes(a)[3]


def _is_quadratic(problem):
    """Quadratic drag in a uniform fluid (the problem's ``drag_law``): the
    singularity locators of Parker's first integral apply."""
    return problem.drag_law == QUADRATIC


def _zero_drag(problem):
    """True if the resolvent equation is linear (alpha = 0, or k = 0 for the
    power law), so that its solution is entire (infinite radius)."""
    return float(problem.alpha) == 0 or float(getattr(problem, "k", 1.0)) == 0


def singularity(problem, method: str = "auto", order: int = 400, dps: int = 60):
    r"""The complex time :math:`t_*` (``Im >= 0``) of the singularity of the
    resolvent nearest to :math:`t = 0`; its conjugate is a singularity too.

    ``method``: ``"auto"`` (``"direct"`` for QuadraticDrag, ``"recurrence"``
    otherwise), ``"direct"`` (:func:`direct_singularity`), ``"parker"``
    (:func:`parker_singularity` at ``dps``), ``"continuation"``
    (:func:`continued_singularity`), ``"original"`` (:func:`original_singularity`),
    or a coefficient method on ``order`` coefficients at ``dps`` digits:
    ``"recurrence"`` (:func:`recurrence_fit`), ``"dlog-pade"``
    (:func:`dlog_pade`), ``"domb-sykes"`` (:func:`domb_sykes`).
    A batch returns a complex array (launch by launch).
    """
    if problem.batch_shape != ():
        return np.array([singularity(p, method, order, dps) for p in problem.launches()])
    if _zero_drag(problem):
        raise ValueError("alpha must be > 0 (and k > 0): otherwise the resolvent equation "
                         "is linear and its solution entire (no singularity, infinite radius)")
    return _estimate(problem, method, order, dps).singularity


def radius(problem, method: str = "auto", order: int = 400, dps: int = 60):
    r"""The radius of convergence :math:`R = |t_*|` of the series of the
    resolvent (``eq:basicproblempowerseriesphi``), see :func:`singularity` for
    ``method``.  ``inf`` when the resolvent equation is linear (``alpha = 0``,
    e.g. :math:`\Phi = t` without drag; Stokes drag).  A batch returns an
    array (``"direct"`` on QuadraticDrag: vectorised over the batch)."""
    if problem.batch_shape != ():
        if method in ("auto", "direct") and _is_quadratic(problem) and not _zero_drag(problem):
            return np.abs(np.asarray(direct_singularity(problem)))
        return np.array([radius(p, method, order, dps) for p in problem.launches()])
    if _zero_drag(problem):
        return math.inf
    return abs(singularity(problem, method, order, dps))


# ---------------------------------------------------------------------------
# what the radius is compared with
# ---------------------------------------------------------------------------
def reference_flight_times(problem, t_max: float = 1000.0, rtol: float = 1e-12,
                           atol: float = 1e-14):
    r"""``(t_apex, t_flight)``: the time of the apex (:math:`v_y = 0`) and of the
    landing at :math:`y = 0`, by DOP853 event location on the ORIGINAL
    equations of motion (:func:`drag_series.reference.flight_events`).  Both
    are ``nan`` for a launch with :math:`v_{y,0} \le 0` (no apex, no return).
    Batch: arrays of the batch shape."""
    from .reference import flight_events
    ev = flight_events(problem, t_max=t_max, rtol=rtol, atol=atol)
    up = np.asarray(problem.initial_state()[3]) > 0
    return np.where(up, ev.apex_time, np.nan), np.where(up, ev.time, np.nan)


def partial_sum_errors(problem, orders, t, position: bool = True):
    r"""Largest deviation over the times ``t`` of the paper's partial sums
    (``eq:Phiterms``, ``eq:u_x-terms``, ``eq:u_y-terms``) of each order from a
    DOP853 solution of the ORIGINAL equations: returns
    ``{order: (max |Phi_n - Phi|, max |x_n - x|, max |y_n - y|)}`` with
    :math:`\Phi` recovered from the reference velocities
    (``problem.resolvent_from_state``); the position errors are ``nan`` with
    ``position=False`` (they need a quadrature of the velocity).  Single launch."""
    check.single_launch(problem, "partial_sum_errors")
    t = check.times("t", t)
    from . import reference
    ref = reference.solve(problem, t)
    Phi, _ = problem.resolvent_from_state(ref.vx, ref.vy)
    out = {}
    for n in orders:
        s = problem.series(n, beyond_radius=True)   # the point is to see them diverge
        ePhi = float(np.max(np.abs(s.Phi(t) - Phi)))
        if position:
            x, y = s.position(t)
            out[n] = (ePhi, float(np.max(np.abs(x - ref.x))), float(np.max(np.abs(y - ref.y))))
        else:
            out[n] = (ePhi, math.nan, math.nan)
    return out
