r"""Limiting cases of the quadratic-drag solution (section "Limiting behaviour").

* Flat (quasi-horizontal) trajectories after Lamb and Parker:
  :func:`flat_velocity` (``eq:Parker``) and :func:`flat_trajectory`
  (``eq:quasi-horizontal``), which follow from truncating :math:`\Phi` after
  the second-order term with :math:`u_0 \approx u_{x,0}`.
"""
from __future__ import annotations

import numpy as np

from . import _validate as check
from .problem import _expand

__all__ = ["flat_velocity", "flat_trajectory"]


def _require_still_air(problem, what):
    Vx, Vy = problem.fluid_velocity
    if Vx != 0 or Vy != 0:
        raise ValueError(f"{what} assumes a fluid at rest (V = 0, as Lamb and Parker do); "
                         f"got fluid_velocity={problem.fluid_velocity}")


def flat_velocity(problem, t):
    r"""Parker's flat-trajectory velocity (``eq:Parker``):

    .. math::
        u_x = \frac{u_{x,0}}{1+\alpha u_{x,0} t},\qquad
        u_y = \frac{u_{y,0} - g\,(t + \tfrac12\alpha u_{x,0} t^2)}{1+\alpha u_{x,0} t}.

    Returns ``(ux, uy)`` with shape ``batch + shape(t)`` (velocity relative to
    the fluid).
    """
    t = check.times("t", t)
    ux0 = _expand(problem.ux0, np.zeros(problem.batch_shape + t.shape))
    uy0 = _expand(problem.uy0, ux0)
    a, g = problem.alpha, problem.g
    den = 1 + a * ux0 * t
    return ux0 / den, (uy0 - g * (t + 0.5 * a * ux0 * t ** 2)) / den


def flat_trajectory(problem, x):
    r"""The quasi-horizontal trajectory :math:`y(x)` (``eq:quasi-horizontal``):

    .. math::
        y = \Bigl(\frac{u_{y,0}}{u_{x,0}} + \frac{g}{2\alpha u_{x,0}^2}\Bigr)x
            - \frac{g}{4\alpha^2 u_{x,0}^2}\bigl(e^{2\alpha x}-1\bigr),

    for a launch from the origin in still fluid (``V = 0``) with ``alpha > 0``.
    """
    _require_still_air(problem, "flat_trajectory")
    if not problem.alpha > 0:
        raise ValueError(f"flat_trajectory needs alpha > 0 (the formula divides by alpha), got {problem.alpha}")
    x = check.real_array("x", x)
    ux0 = _expand(problem.ux0, np.zeros(problem.batch_shape + x.shape))
    uy0 = _expand(problem.uy0, ux0)
    a, g = problem.alpha, problem.g
    return (uy0 / ux0 + g / (2 * a * ux0 ** 2)) * x - g / (4 * a ** 2 * ux0 ** 2) * np.expm1(2 * a * x)
