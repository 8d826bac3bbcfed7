"""Errors measured in units of the solver tolerance (scipy.integrate's convention).

``e = |y - y_ref| / (atol * nominal + rtol * |y_ref|)``: ``e <= 1`` means the result is inside
one local tolerance of the reference; the tests accept a few units of global error.
"""

import numpy as np


def tol_units(y, y_ref, rtol: float, atol: float, nominal: float = 1.0) -> float:
    """Largest error of ``y`` against ``y_ref`` in units of the solver tolerance [-]."""
    y, y_ref = np.asarray(y, float), np.asarray(y_ref, float)
    return float(np.max(np.abs(y - y_ref) / (atol * nominal + rtol * np.abs(y_ref))))
