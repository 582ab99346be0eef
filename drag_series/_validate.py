"""Input checks shared by all problems: each raises ``ValueError`` naming the
parameter, its value and the condition it violates, before any long
computation.  Nothing is clipped or guessed.

Supported ranges (measured, see ``tests/test_probes.py``):

* :data:`MAGNITUDE`: every physical parameter (drag constants, gravity, the
  initial speed relative to the fluid, heights, shear rates, the speed of the
  fluid) is zero where the problem allows it, or of magnitude in
  ``[1/MAGNITUDE, MAGNITUDE]`` (a velocity component may be anything finite:
  only the speed is limited).  Measured by ``benchmarks/scale_range.py`` on a
  grid of alpha, g, u0 at ``10**(-20, -10, 0, 10, 20)`` and three angles: the
  radius and ``flight()`` are right (scaling law ``t ~ 1/sqrt(alpha g)``,
  ``v ~ sqrt(g/alpha)``) or raise; at ``alpha = g = 1e-50`` ``flight()`` was
  30% wrong without a warning, at ``1e+-100`` the radius overflows
  (``(g/u_x0)**2``).
* :data:`MAX_ORDER`: the truncation order of a series.  The engine costs
  ``O(order**2)`` per launch (about 0.5 s at 2000, float64, one launch; 7 s at
  ``dps=30``); float64 coefficients of a series of radius ``R`` grow like
  ``R**-order`` and leave the float64 range at ``order ~ 308/|log10 R|`` (about
  2800 for the paper's launch), which :meth:`Problem.coefficients` detects.
"""
from __future__ import annotations

import numbers

import mpmath
import numpy as np

MIN_DPS = 15
#: most decimal digits accepted (mpmath's cost grows faster than linearly with them)
MAX_DPS = 1000

#: largest truncation order accepted (cost grows as order**2)
MAX_ORDER = 2000

#: most samples of a grid that a function builds itself (e.g. ``n_times``)
MAX_SAMPLES = 10 ** 5

#: supported magnitude of the physical parameters: |x| in [1/MAGNITUDE, MAGNITUDE] or 0
MAGNITUDE = 1e20


def real_array(name: str, value) -> np.ndarray:
    """``value`` as a float64 array (scalar -> shape ()), required finite."""
    if np.iscomplexobj(value):
        raise ValueError(f"{name} must be real, got {value!r}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of real numbers, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


def complex_scalar(name: str, value):
    """``value`` as a finite complex number (a complex time, a guess); an
    mpmath number is returned unchanged (its digits kept)."""
    if isinstance(value, (mpmath.mpf, mpmath.mpc)):
        if not mpmath.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")
        return value
    try:
        z = complex(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a complex number, got {value!r}") from None
    if not (np.isfinite(z.real) and np.isfinite(z.imag)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return z


def real_scalar(name: str, value) -> float:
    arr = real_array(name, value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got an array of shape {arr.shape}")
    return float(arr)


def positive(name: str, value, scalar: bool = False):
    arr = real_scalar(name, value) if scalar else real_array(name, value)
    if not np.all(np.asarray(arr) > 0):
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return arr


def nonnegative(name: str, value, scalar: bool = False):
    arr = real_scalar(name, value) if scalar else real_array(name, value)
    if not np.all(np.asarray(arr) >= 0):
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return arr


def magnitude(name: str, value, zero_allowed: bool = True):
    """``value`` (checked finite) unchanged, or ``ValueError`` if an entry is
    not 0 (when allowed) and not of magnitude in ``[1/MAGNITUDE, MAGNITUDE]``."""
    arr = np.abs(np.asarray(value, dtype=float))
    inside = (arr >= 1 / MAGNITUDE) & (arr <= MAGNITUDE)
    if zero_allowed:
        inside |= arr == 0
    if not np.all(inside):
        zero = "0 or " if zero_allowed else ""
        flat = np.ravel(np.asarray(value, dtype=float))
        i = int(np.argmin(np.ravel(inside)))
        where = f" at index {i}" if np.ndim(value) else ""
        raise ValueError(f"{name} must be {zero}of magnitude in [{1 / MAGNITUDE:g}, {MAGNITUDE:g}] "
                         f"(the range the float64 formulas support), got {flat[i]:g}{where}")
    return value


def order(value, name: str = "order") -> int:
    """A truncation order: an integer in ``[0, MAX_ORDER]``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer >= 0, got {value!r}")
    if value < 0:
        raise ValueError(f"{name} must be an integer >= 0, got {value!r}")
    if value > MAX_ORDER:
        raise ValueError(f"{name} must be <= {MAX_ORDER} (the cost grows as {name}**2 and "
                         f"float64 coefficients overflow beyond about 2800), got {value!r}")
    return int(value)


def count(name: str, value, minimum: int = 1, maximum: int = MAX_SAMPLES) -> int:
    """A number of samples: an integer in ``[minimum, maximum]`` (the memory of
    the arrays it sizes grows with it)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) \
            or not minimum <= value <= maximum:
        raise ValueError(f"{name} must be an integer in [{minimum}, {maximum}], got {value!r}")
    return int(value)


def tolerance(name: str, value) -> float:
    """A tolerance or step: a finite real number > 0."""
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    value = real_scalar(name, value)
    if not value > 0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return value


def pair(name: str, value) -> tuple:
    """A pair of finite real numbers, e.g. ``fluid_velocity = (Vx, Vy)``."""
    try:
        shape = np.shape(value)
    except ValueError:   # a ragged sequence
        shape = None
    if value is None or isinstance(value, (str, bytes)) or shape != (2,):
        raise ValueError(f"{name} must be a pair of real numbers (x, y), got {value!r}")
    return tuple(real_scalar(f"{name}[{i}]", v) for i, v in enumerate(value))


def dps(value):
    """Decimal digits for mpmath: None (float64) or an integer in
    ``[MIN_DPS, MAX_DPS]``."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) \
            or not MIN_DPS <= value <= MAX_DPS:
        raise ValueError(f"dps must be an integer in [{MIN_DPS}, {MAX_DPS}] (or None for "
                         f"float64), got {value!r}")
    return int(value)


def single_launch(problem, who: str):
    """``problem`` itself, or ``ValueError`` if it is a batch (``who`` names the
    function that needs one launch)."""
    if problem.batch_shape != ():
        raise ValueError(f"{who} needs a single launch, got a batch of shape "
                         f"{problem.batch_shape}; loop over problem.launches()")
    return problem


def times(name: str, value) -> np.ndarray:
    """Times as a finite float array."""
    return real_array(name, value)


def broadcast(**arrays):
    """Broadcast named arrays to a common batch shape (at most 1-D)."""
    try:
        out = np.broadcast_arrays(*arrays.values())
    except ValueError:
        shapes = {k: np.shape(v) for k, v in arrays.items()}
        raise ValueError(f"launch parameters must broadcast to one batch shape, got shapes {shapes}") from None
    shape = out[0].shape
    if len(shape) > 1:
        raise ValueError(f"launch parameters must be scalars or 1-D arrays of shape (M,), got shape {shape}")
    return [np.array(a, dtype=float) for a in out]


def float64_coefficients(coefficients, order: int, first: int = 0,
                         underflow: bool = False) -> np.ndarray:
    """``coefficients`` (float64, last axis the index n from ``first`` on)
    unchanged, or ``ValueError`` naming ``order`` and the first index whose
    coefficient left the normal float64 range: overflow (inf/nan,
    ``|a_n| > 1.8e308``) or underflow (a nonzero ``|a_n| < 2.2e-308``, whose
    digits are lost, or ``underflow=True``: the computation of the first
    coefficient given underflowed, e.g. to 0).  The coefficients of a series of
    radius R behave like ``R**-n``."""
    a = np.abs(np.asarray(coefficients, dtype=float))
    tiny = np.finfo(float).tiny
    bad = ~np.isfinite(a) | ((a > 0) & (a < tiny))
    if underflow:
        bad[..., 0] = True
    if np.any(bad):
        i = int(np.argmax(np.any(bad.reshape(-1, a.shape[-1]), axis=0)))
        kind = "overflows" if not np.all(np.isfinite(a[..., i])) else "underflows"
        n = first + i
        raise ValueError(
            f"order = {order} is too high for float64 here: coefficient {n} {kind} "
            f"(coefficients grow like R**-n for a radius of convergence R); use an order "
            f"below {n}, or dps=... for mpmath coefficients, or rescale the units")
    return coefficients
