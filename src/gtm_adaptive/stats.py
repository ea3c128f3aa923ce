"""Small statistics shared by the summary, the stability criterion and the reports.

Plain functions over numpy arrays; non-finite values (a diverged flight's NaN) are left out of
medians and ranges so that one bad window does not hide the others.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["finite", "finite_median", "finite_range", "rms", "tail_rms"]


def finite(values) -> np.ndarray:
    """The finite entries of ``values`` as a flat float array."""
    a = np.asarray(values, dtype=float).ravel()
    return a[np.isfinite(a)]


def finite_median(values) -> float:
    """Median of the finite entries of ``values``; nan when there are none."""
    a = finite(values)
    return float(np.median(a)) if a.size else math.nan


def finite_range(values) -> dict | None:
    """``{"min", "median", "max"}`` of the finite entries of ``values``; None when there are none."""
    a = finite(values)
    if not a.size:
        return None
    return {"min": float(a.min()), "median": float(np.median(a)), "max": float(a.max())}


def rms(values) -> float:
    """Root mean square over every entry of ``values`` (nan for an empty array)."""
    a = np.asarray(values, dtype=float)
    return float(np.sqrt(np.mean(a ** 2))) if a.size else math.nan


def tail_rms(values, n: int, offset: int = 0) -> float:
    """RMS over the ``n`` rows that end ``offset`` rows before the last (``offset=0``: the tail).

    Parameters
    ----------
    values : array_like, shape (N, ...)
        A history, oldest row first.
    n : int
        Rows in the stretch, >= 1.
    offset : int
        Rows between the end of the stretch and the end of the history.
    """
    a = np.asarray(values, dtype=float)
    end = len(a) - offset
    return rms(a[end - n:end])

