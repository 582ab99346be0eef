"""drag-series: an executable reproduction of S. Ray and J. Fröhlich, "An analytic
solution to the equations of the motion of a point mass with quadratic resistance
and generalizations", Archive of Applied Mechanics (2015).

The package is one power-series engine (:mod:`drag_series.taylor`) under every
problem of the paper; each problem is its data plus its resolvent equation.
"""
from . import taylor, reference
from .quadratic import QuadraticDrag

__all__ = ["taylor", "reference", "QuadraticDrag"]
__version__ = "0.1.0"
