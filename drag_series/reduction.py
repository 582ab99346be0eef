r"""The reduction principle (section "A reduction principle for certain coupled
systems of ordinary differential equations" of Ray & Fröhlich 2015).

For a system (``eq:abstractodesimple``)

.. math::
    \frac{d\mathbf X}{dt} + P(\mathbf X; t)\,\mathbf X = \mathbf Q(\mathbf X; t),
    \qquad \mathbf X(0) = \mathbf X_0,

with a *scalar* :math:`P` and a :math:`\mathbf Q` whose Jacobian
:math:`\nabla_{\mathbf X}\mathbf Q` is strictly lower triangular (possibly after a
renumbering of the components), the resolvent
:math:`\phi = \exp\int_0^t P\,d\tau` (``eq:abstractodedefphi``) determines every
component through the maps (``eq:abstractodeconstruction``)

.. math::
    f_i(\phi) = \frac1\phi\Bigl(X_{i,0} + \int_0^t
        Q_i\bigl(f_1(\phi), \dots, f_{i-1}(\phi); \tau\bigr)\,\phi\,d\tau\Bigr),

and :math:`\phi` solves the resolvent equation (``eq:abstractodefinal``)

.. math::
    \frac{d f_1(\phi)}{dt} + P\bigl(\mathbf f(\phi)\bigr) f_1(\phi) = Q_1(t).

This module implements the construction for *any* such system given as sympy
expressions:

* :func:`triangular_order` finds the renumbering (a topological order of the
  dependency graph of :math:`\mathbf Q`) or refuses a cycle / self-dependence;
* :func:`reduce_system` builds the :math:`f_i` (sympy, with nested
  ``sympy.Integral`` over dummy variables), the resolvent equation in the
  paper's form and in the equivalent form :math:`\dot\phi = P(\mathbf f(\phi); t)\phi`;
* :func:`in_terms_of_antiderivative` rewrites everything in terms of an
  :math:`m`-fold antiderivative of :math:`\phi` (the paper's :math:`\Phi` for
  quadratic drag, ``eq:basicproblemreducephi``, and :math:`\Psi` for the shear
  flow, ``eq:velprofred``);
* :func:`solve_resolvent_numerically` integrates :math:`\phi` together with the
  running integrals that the :math:`f_i` need and rebuilds :math:`\mathbf X`;
* :func:`series_solution` gives the Taylor coefficients of :math:`\phi` and of
  the :math:`f_i` from the resolvent equation written on the power-series engine.

A remark on ``eq:abstractodefinal``: inserting :math:`f_1` gives
:math:`\frac{d f_1}{dt} + P f_1 - Q_1 = f_1\,(P - \dot\phi/\phi)`, so the paper's
form is equivalent to :math:`\dot\phi = P\phi` only where :math:`f_1 \ne 0`; it is
vacuous when :math:`X_{1,0} = 0` and :math:`Q_1 = 0`.  The numerical solver
therefore integrates the equivalent form :math:`\dot\phi = P(\mathbf f(\phi); t)\,\phi`,
which is the derivative of the definition ``eq:abstractodedefphi``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy
from scipy.integrate import solve_ivp

from . import _validate as check
from . import taylor

__all__ = [
    "Reduction",
    "ResolventSolution",
    "dependency_graph",
    "triangular_order",
    "reduce_system",
    "in_terms_of_antiderivative",
    "solve_resolvent_numerically",
    "series_solution",
]


# ---------------------------------------------------------------------------
# the triangular structure
# ---------------------------------------------------------------------------
def _as_symbols(X):
    X = tuple(X)
    if not X:
        raise ValueError("X must contain at least one component symbol")
    for x in X:
        if not isinstance(x, sympy.Symbol):
            raise ValueError(f"X must be a sequence of sympy Symbols, got {x!r}")
    if len(set(X)) != len(X):
        raise ValueError(f"X must not repeat a symbol, got {X!r}")
    return X


def _depends(expr, x) -> bool:
    """Whether ``d expr / d x`` is not identically zero."""
    if x not in expr.free_symbols:
        return False
    return sympy.simplify(sympy.diff(expr, x)) != 0


def dependency_graph(Q, X) -> dict:
    r"""``{i: set of j}`` with ``j`` in the set iff :math:`\partial Q_i/\partial X_j \not\equiv 0`."""
    X = _as_symbols(X)
    Q = tuple(sympy.sympify(q) for q in Q)
    if len(Q) != len(X):
        raise ValueError(f"Q must have one component per symbol of X ({len(X)}), got {len(Q)}")
    return {i: {j for j, x in enumerate(X) if _depends(q, x)} for i, q in enumerate(Q)}


def triangular_order(Q, X) -> tuple:
    r"""A renumbering of the components that makes :math:`\nabla_{\mathbf X}\mathbf Q`
    strictly lower triangular (the condition of ``eq:abstractodeconstruction``).

    Returns a tuple ``perm`` of original indices: component ``perm[0]`` is
    solved first, and :math:`Q_{\mathrm{perm}[k]}` depends only on components
    ``perm[0..k-1]``.  The order is a topological order of the dependency graph
    (Kahn's algorithm; among ready components the lowest original index goes
    first, so an already triangular system keeps its numbering).

    Raises ``ValueError`` if some :math:`Q_i` depends on :math:`X_i` itself
    (a nonzero diagonal) or if the dependencies contain a cycle (then no
    renumbering is triangular).

    >>> ux, uy, gamma, g = sympy.symbols("u_x u_y gamma g")
    >>> triangular_order([-gamma * uy, -g], [ux, uy])   # the shear flow
    (1, 0)
    """
    X = _as_symbols(X)
    graph = dependency_graph(Q, X)
    for i, deps in graph.items():
        if i in deps:
            raise ValueError(
                f"Q[{i}] depends on its own component {X[i]} (dQ_{i}/d{X[i]} != 0): the "
                f"Jacobian of Q has a nonzero diagonal, so it is not strictly lower "
                f"triangular in any order")
    remaining = {i: set(d) for i, d in graph.items()}
    order = []
    while remaining:
        ready = sorted(i for i, d in remaining.items() if not d)
        if not ready:
            cyc = sorted(remaining)
            raise ValueError(
                "the dependencies of Q on X contain a cycle (among, or upstream of, the "
                f"components {[str(X[i]) for i in cyc]}): no renumbering makes the "
                "Jacobian of Q strictly lower triangular")
        i = ready[0]
        order.append(i)
        del remaining[i]
        for d in remaining.values():
            d.discard(i)
    return tuple(order)


# ---------------------------------------------------------------------------
# the construction
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Reduction:
    r"""The result of :func:`reduce_system`.

    Its fields are

    * ``X, t, P, Q, X0``: the system ``eq:abstractodesimple`` as given;
    * ``permutation``: original indices in solving order (see
      :func:`triangular_order`);
    * ``phi``: the resolvent :math:`\phi(t)` (an undefined sympy function
      applied to ``t``);
    * ``f``: ``f[i]`` is :math:`X_i = f_i(\phi)` (original numbering) as a
      sympy expression in ``phi`` and nested integrals over dummy variables
      (``eq:abstractodeconstruction``);
    * ``resolvent_equation``: ``eq:abstractodefinal`` for the first solved
      component, :math:`\frac{d f_1}{dt} + P(\mathbf f) f_1 = Q_1`, a ``sympy.Eq``;
    * ``phi_equation``: the equivalent form
      :math:`\dot\phi = P(\mathbf f(\phi); t)\,\phi`, a ``sympy.Eq``.
    """

    X: tuple
    t: sympy.Symbol
    P: sympy.Expr
    Q: tuple
    X0: tuple
    permutation: tuple
    phi: sympy.Expr
    f: tuple
    resolvent_equation: sympy.Eq
    phi_equation: sympy.Eq

    @property
    def substitution(self) -> dict:
        r"""``{X_i: f_i(phi)}``: the map :math:`\mathbf X = \mathbf f(\phi)` (``eq:abstractodetoughsol``)."""
        return dict(zip(self.X, self.f))

    def residuals(self) -> list:
        r"""The residuals :math:`\frac{d f_i}{dt} + P(\mathbf f) f_i - Q_i(\mathbf f; t)`
        of the original system after eliminating :math:`\dot\phi` with
        :math:`\dot\phi = P\phi`, simplified; all zero iff
        :math:`\mathbf X = \mathbf f(\phi)` solves ``eq:abstractodesimple``."""
        sub = self.substitution
        Pf = self.P.subs(sub, simultaneous=True)
        dphi = sympy.Derivative(self.phi, self.t)
        out = []
        for fi, qi in zip(self.f, self.Q):
            r = sympy.diff(fi, self.t) + Pf * fi - qi.subs(sub, simultaneous=True)
            r = r.subs(dphi, Pf * self.phi)
            out.append(sympy.simplify(r))
        return out


def reduce_system(P, Q, X, t, X0=None, phi=None) -> Reduction:
    r"""Apply the reduction principle to :math:`\dot{\mathbf X} + P\mathbf X = \mathbf Q`
    (``eq:abstractodesimple``).

    Parameters
    ----------
    P : sympy expression
        The scalar :math:`P(\mathbf X; t)`.
    Q : sequence of sympy expressions
        :math:`\mathbf Q(\mathbf X; t)`, one per component.
    X : sequence of sympy Symbols
        The component symbols :math:`X_1, \dots, X_n`.
    t : sympy Symbol
        The independent variable.
    X0 : sequence, optional
        Initial values :math:`\mathbf X(0)` (symbols or numbers); default
        symbols ``X_i0`` named after the components.
    phi : sympy function class, optional
        The name of the resolvent; default ``sympy.Function("phi")``.

    Returns
    -------
    Reduction
        The permutation, the maps :math:`f_i` (``eq:abstractodeconstruction``),
        the resolvent equation (``eq:abstractodefinal``) and its equivalent form
        :math:`\dot\phi = P(\mathbf f(\phi))\,\phi`.

    Each integral of the construction gets its own dummy variable, so that
    :math:`f_j` evaluated at the integration variable :math:`\tau` nests
    correctly inside :math:`f_i`.
    """
    X = _as_symbols(X)
    if not isinstance(t, sympy.Symbol):
        raise ValueError(f"t must be a sympy Symbol, got {t!r}")
    P = sympy.sympify(P)
    if isinstance(P, (sympy.MatrixBase, tuple, list)) or not isinstance(P, sympy.Expr):
        raise ValueError(f"P must be a scalar sympy expression, got {P!r}")
    Q = tuple(sympy.sympify(q) for q in Q)
    if X0 is None:
        X0 = tuple(sympy.Symbol(f"{x.name}0") for x in X)
    X0 = tuple(sympy.sympify(x0) for x0 in X0)
    if len(X0) != len(X):
        raise ValueError(f"X0 must have one value per component ({len(X)}), got {len(X0)}")
    phi_func = phi if phi is not None else sympy.Function("phi")
    perm = triangular_order(Q, X)

    phi_t = phi_func(t)
    f = [None] * len(X)
    solved = {}
    for k, i in enumerate(perm):
        tau = sympy.Dummy(f"tau{k + 1}")
        # Q_i(f_1(phi), ..., f_{i-1}(phi); tau): earlier f's evaluated at tau
        qi = Q[i].subs({x: solved[x] for x in solved}, simultaneous=True)
        integrand = (qi * phi_t).subs(t, tau)
        if integrand == 0:
            fi = X0[i] / phi_t
        else:
            fi = (X0[i] + sympy.Integral(integrand, (tau, 0, t))) / phi_t
        f[i] = fi
        solved[X[i]] = fi
    f = tuple(f)
    sub = dict(zip(X, f))
    first = perm[0]
    Pf = P.subs(sub, simultaneous=True)
    resolvent = sympy.Eq(sympy.diff(f[first], t) + Pf * f[first], Q[first])
    phi_eq = sympy.Eq(sympy.Derivative(phi_t, t), Pf * phi_t)
    return Reduction(X=X, t=t, P=P, Q=Q, X0=X0, permutation=perm, phi=phi_t, f=f,
                     resolvent_equation=resolvent, phi_equation=phi_eq)


# ---------------------------------------------------------------------------
# the resolvent in terms of an antiderivative of phi (Phi, Psi)
# ---------------------------------------------------------------------------
def _initial_derivative_order(expr, Psi):
    """``k`` if ``expr`` is the k-th derivative of ``Psi`` at 0, else None."""
    if isinstance(expr, sympy.core.function.AppliedUndef) and expr.func == Psi:
        return 0 if expr.args == (0,) else None
    if isinstance(expr, sympy.Subs):
        inner, variables, points = expr.args
        if (len(variables) == 1 and tuple(points) == (0,)
                and isinstance(inner, sympy.Derivative) and inner.expr.func == Psi
                and inner.expr.args == tuple(variables)):
            return sum(c for _, c in inner.variable_count)
    return None


def in_terms_of_antiderivative(reduction: Reduction, m: int, initial_values,
                               name: str = "Psi", positive=()):
    r"""Rewrite the reduction with :math:`\phi = d^m\Psi/dt^m`.

    With the integration constants ``initial_values`` =
    :math:`(\Psi(0), \dot\Psi(0), \dots, \Psi^{(m-1)}(0))` (and
    :math:`\Psi^{(m)}(0) = \phi(0) = 1`), every integral of :math:`\phi` in the
    :math:`f_i` is evaluated by the fundamental theorem of calculus and the
    resolvent equation :math:`\dot\phi = P(\mathbf f)\phi` becomes an ordinary
    differential equation of order :math:`m+1` for :math:`\Psi`.  For quadratic
    drag (``m = 1``, :math:`\Phi(0) = 0`) this is ``eq:basicproblemreducephi``;
    for the shear flow (``m = 2``, :math:`\Psi(0) = u_{x,0}/(g\gamma)`,
    :math:`\dot\Psi(0) = -u_{y,0}/g`) it is ``eq:velprofred``.

    ``positive`` lists extra expressions in :math:`\Psi` and its derivatives to
    treat as positive while simplifying (:math:`\Psi^{(m)} = \phi > 0` always is).

    Returns ``(equation, X)``: a ``sympy.Eq`` with the highest derivative on
    the left, and the tuple of :math:`X_i` in terms of :math:`\Psi`.
    """
    if isinstance(m, bool) or not isinstance(m, int) or m < 1:
        raise ValueError(f"m must be an integer >= 1, got {m!r}")
    initial_values = tuple(sympy.sympify(v) for v in initial_values)
    if len(initial_values) != m:
        raise ValueError(f"initial_values must give Psi(0) .. Psi^({m - 1})(0): {m} values, "
                         f"got {len(initial_values)}")
    t = reduction.t
    Psi = sympy.Function(name)
    phi_func = reduction.phi.func
    values = dict(enumerate(initial_values))
    values[m] = sympy.Integer(1)  # phi(0) = exp(0) = 1

    def rewrite(expr):
        expr = expr.replace(phi_func, lambda arg: sympy.Derivative(Psi(arg), (arg, m)))
        expr = expr.doit()
        expr = expr.replace(lambda e: _initial_derivative_order(e, Psi) is not None,
                            lambda e: values[_initial_derivative_order(e, Psi)])
        return expr

    X = tuple(rewrite(fi) for fi in reduction.f)
    # simplify with Psi^(m) = phi > 0 (and any requested positive expressions)
    top = sympy.Derivative(Psi(t), (t, m))
    proxies = {top: sympy.Dummy("phi", positive=True)}
    for k, e in enumerate(positive):
        proxies[sympy.sympify(e)] = sympy.Dummy(f"pos{k}", positive=True)
    back = {v: k for k, v in proxies.items()}

    def simplify(expr):
        return sympy.simplify(expr.subs(proxies)).subs(back)

    X = tuple(simplify(x) for x in X)
    rhs = reduction.P.subs(dict(zip(reduction.X, X)), simultaneous=True) * top
    equation = sympy.Eq(sympy.Derivative(Psi(t), (t, m + 1)), simplify(rhs))
    return equation, X


# ---------------------------------------------------------------------------
# numerics: phi together with the running integrals of the f_i
# ---------------------------------------------------------------------------
def _parameter_map(parameters, exprs) -> dict:
    """``{symbol: value}``; string keys are matched by name against the free
    symbols of ``exprs`` (so assumptions such as ``positive=True`` need not be
    repeated)."""
    free = set().union(*(sympy.sympify(e).free_symbols for e in exprs))
    by_name = {}
    for sym in free:
        by_name.setdefault(sym.name, []).append(sym)
    out = {}
    for key, value in (parameters or {}).items():
        if isinstance(key, str):
            for sym in by_name.get(key, [sympy.Symbol(key)]):
                out[sym] = value
        else:
            out[key] = value
    return out


@dataclass
class ResolventSolution:
    r"""Output of :func:`solve_resolvent_numerically`.

    ``phi`` has shape ``shape(t)``; ``integrals[i]`` is
    :math:`J_i(t) = \int_0^t Q_i(f_1, \dots, f_{i-1}; \tau)\,\phi\,d\tau`
    (original numbering, zero where :math:`Q_i \equiv 0`); ``X[i]`` is
    :math:`f_i(\phi) = (X_{i,0} + J_i)/\phi`.
    """

    t: np.ndarray
    phi: np.ndarray
    integrals: np.ndarray
    X: np.ndarray


def solve_resolvent_numerically(reduction: Reduction, X0, t, parameters=None,
                                rtol: float = 1e-12, atol: float = 1e-14) -> ResolventSolution:
    r"""Solve the resolvent equation numerically and rebuild :math:`\mathbf X = \mathbf f(\phi)`.

    The resolvent equation is an integro-differential equation for
    :math:`\phi`; the integrals it contains are carried along as extra
    unknowns.  In solving order, with :math:`J_i` the integral inside
    :math:`f_i` (``eq:abstractodeconstruction``),

    .. math::
        \dot\phi = P(\mathbf f; t)\,\phi,\quad
        \dot J_i = Q_i(f_1, \dots, f_{i-1}; t)\,\phi,\quad
        f_i = (X_{i,0} + J_i)/\phi,

    with :math:`\phi(0) = 1`, :math:`J_i(0) = 0`.  Each :math:`f_i` is computed
    from :math:`\phi` and :math:`J_i` alone and each :math:`\dot J_i` only uses
    the :math:`f_j` solved before it — exactly the triangular construction.
    Integrated with scipy's DOP853.

    Parameters
    ----------
    reduction : Reduction from :func:`reduce_system`.
    X0 : sequence of float
        Numerical initial values (original numbering).
    t : array_like
        Output times, non-decreasing, ``>= 0``.
    parameters : dict, optional
        Values of the other symbols of :math:`P` and :math:`\mathbf Q`, keyed
        by the symbols or by their names (e.g. ``{"alpha": 1.0, "g": 1.0}``).
    """
    X = reduction.X
    n = len(X)
    X0 = check.real_array("X0", X0)
    if X0.shape != (n,):
        raise ValueError(f"X0 must have shape ({n},), got {X0.shape}")
    t_arr = check.times("t", t)
    flat = t_arr.ravel()
    if flat.size and (np.any(flat < 0) or np.any(np.diff(flat) < 0)):
        raise ValueError("t must be non-decreasing and >= 0")
    params = _parameter_map(parameters, [reduction.P, *reduction.Q])
    tt = reduction.t
    allowed = set(X) | {tt}

    def compile_(expr, what):
        expr = sympy.sympify(expr).subs(params)
        missing = expr.free_symbols - allowed
        if missing:
            raise ValueError(f"parameters must give values for {sorted(map(str, missing))} "
                             f"(free symbols of {what})")
        return sympy.lambdify((tt, *X), expr, modules="numpy")

    P = compile_(reduction.P, "P")
    Q = [compile_(q, f"Q[{i}]") for i, q in enumerate(reduction.Q)]
    perm = reduction.permutation

    def components(phi, J):
        return (X0 + J) / phi

    def rhs(s, y):
        phi, J = y[0], y[1:]
        Xv = components(phi, J)
        dJ = np.empty(n)
        for i in perm:
            dJ[i] = Q[i](s, *Xv) * phi
        return np.concatenate([[P(s, *Xv) * phi], dJ])

    y0 = np.concatenate([[1.0], np.zeros(n)])
    if flat.size == 0 or flat[-1] == 0:
        Y = np.tile(y0[:, None], (1, flat.size))
    else:
        sol = solve_ivp(rhs, (0.0, float(flat[-1])), y0, method="DOP853", t_eval=flat,
                        rtol=rtol, atol=atol)
        if not sol.success:  # pragma: no cover - reported, not hidden
            raise RuntimeError(f"DOP853 failed on the resolvent system: {sol.message}")
        Y = sol.y
    phi = Y[0]
    J = Y[1:]
    Xs = (X0[:, None] + J) / phi[None, :]
    shape = t_arr.shape
    return ResolventSolution(t=t_arr, phi=phi.reshape(shape),
                             integrals=J.reshape((n,) + shape), X=Xs.reshape((n,) + shape))


# ---------------------------------------------------------------------------
# the resolvent as a power series, on the one engine
# ---------------------------------------------------------------------------
def _time_series(expr, t, order):
    """Taylor coefficients 0..order about t = 0 of an expression in t alone."""
    expansion = sympy.series(expr, t, 0, order + 1).removeO()
    return [float(expansion.coeff(t, k)) for k in range(order + 1)]


def _to_series(expr, env, t, order):
    """Translate a sympy expression in the component symbols (keys of ``env``,
    whose values are taylor Series) and ``t`` into a taylor Series."""
    if not (expr.free_symbols & set(env)):
        if t not in expr.free_symbols:
            return taylor.constant(float(expr))
        return taylor.from_coefficients(_time_series(expr, t, order))
    if expr in env:
        return env[expr]
    args = expr.args
    if isinstance(expr, sympy.Add):
        out = _to_series(args[0], env, t, order)
        for a in args[1:]:
            out = out + _to_series(a, env, t, order)
        return out
    if isinstance(expr, sympy.Mul):
        out = _to_series(args[0], env, t, order)
        for a in args[1:]:
            out = out * _to_series(a, env, t, order)
        return out
    if isinstance(expr, sympy.Pow):
        base, e = _to_series(args[0], env, t, order), args[1]
        if e.free_symbols:
            return taylor.exp(_to_series(args[1] * sympy.log(args[0]), env, t, order))
        if e == sympy.Rational(1, 2):
            return taylor.sqrt(base)
        if e.is_Integer and e > 0:
            out = base
            for _ in range(int(e) - 1):
                out = out * base
            return out
        if e.is_Integer and e < 0:
            return 1.0 / _to_series(args[0] ** (-e), env, t, order)
        return taylor.power(base, float(e))
    if isinstance(expr, sympy.exp):
        return taylor.exp(_to_series(args[0], env, t, order))
    if isinstance(expr, sympy.log):
        return taylor.log(_to_series(args[0], env, t, order))
    raise ValueError(
        f"series_solution supports +, *, powers, exp, log of the components and any "
        f"function of t alone; got {expr.func.__name__}({', '.join(map(str, args))})")


def series_solution(reduction: Reduction, X0, order: int, parameters=None):
    r"""Taylor coefficients of :math:`\phi` and of :math:`\mathbf X = \mathbf f(\phi)`
    about :math:`t = 0`, from the resolvent equation written on the power-series
    engine (:mod:`drag_series.taylor`):

    .. math::
        \phi = 1 + \int_0^t P(\mathbf f(\phi); \tau)\,\phi\,d\tau, \qquad
        f_i = \Bigl(X_{i,0} + \int_0^t Q_i(f_1, \dots, f_{i-1}; \tau)\,\phi\,d\tau\Bigr)/\phi

    (``eq:abstractodedefphi``, ``eq:abstractodeconstruction``).  Because each
    integral shifts the index, coefficient :math:`n` of :math:`\phi` only needs
    lower coefficients and the recursion is well founded.  :math:`P` and
    :math:`Q_i` may use ``+``, ``*``, powers, ``exp`` and ``log`` of the
    components, and any function of :math:`t` alone (expanded by sympy).

    Returns ``(phi, X)``: a float64 array of ``order + 1`` coefficients and an
    array of shape ``(n, order + 1)`` (original numbering).
    """
    order = check.order(order)
    n = len(reduction.X)
    X0 = check.real_array("X0", X0)
    if X0.shape != (n,):
        raise ValueError(f"X0 must have shape ({n},), got {X0.shape}")
    params = _parameter_map(parameters, [reduction.P, *reduction.Q])
    allowed = set(reduction.X) | {reduction.t}
    P = reduction.P.subs(params)
    Q = [q.subs(params) for q in reduction.Q]
    missing = set().union(P.free_symbols, *(q.free_symbols for q in Q)) - allowed
    if missing:
        raise ValueError(f"parameters must give values for {sorted(map(str, missing))}")
    t = reduction.t

    def build(phi):
        env = {}
        for i in reduction.permutation:
            integrand = _to_series(Q[i], env, t, order) * phi
            env[reduction.X[i]] = (float(X0[i]) + taylor.integral(integrand, 0.0)) / phi
        build.env = env
        return taylor.integral(_to_series(P, env, t, order) * phi, 1.0)

    phi = taylor.Series.recursive(build)
    phi_c = np.array(phi.coefficients(order), dtype=float)
    X = np.array([build.env[x].coefficients(order) for x in reduction.X], dtype=float)
    return phi_c, X
