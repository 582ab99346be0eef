"""Input checks shared by all problems: each raises ``ValueError`` naming the
parameter and the condition it violates.  Nothing is clipped or guessed."""
from __future__ import annotations

import numbers

import numpy as np

MIN_DPS = 15


def real_array(name: str, value) -> np.ndarray:
    """``value`` as a float64 array (scalar -> shape ()), required finite."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of real numbers, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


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


def order(value) -> int:
    """A truncation order: an integer >= 0."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"order must be an integer >= 0, got {value!r}")
    if value < 0:
        raise ValueError(f"order must be an integer >= 0, got {value!r}")
    return int(value)


def dps(value):
    """Decimal digits for mpmath: None (float64) or an integer >= MIN_DPS."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"dps must be an integer >= {MIN_DPS} (or None for float64), got {value!r}")
    if value < MIN_DPS:
        raise ValueError(f"dps must be an integer >= {MIN_DPS} (or None for float64), got {value!r}")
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
