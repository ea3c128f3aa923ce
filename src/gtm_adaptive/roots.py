"""Brent's root finder in plain Python, the very steps of scipy's ``brentq``.

:func:`gtm_adaptive.blsa.solve_gamma_alpha0` runs before every tuned flight (the scenario's
check that its target margin is reachable); importing :mod:`scipy.optimize` for its root finder
costs about a second of the command's start, more than the flight of a few seconds. This is
the algorithm of scipy's ``optimize/Zeros/brentq.c`` (Brent 1973, as Charles Harris wrote it
there), step for step and operation for operation in IEEE double precision, so it returns the
same root to the last bit (``tests/test_roots.py`` checks it against scipy).
"""

from __future__ import annotations

import math

__all__ = ["brentq"]


def brentq(f, xa: float, xb: float, xtol: float = 2e-12, rtol: float = 8.881784197001252e-16,
           maxiter: int = 100) -> float:
    """A root of ``f`` in ``[xa, xb]``, where ``f`` changes sign (scipy's ``brentq``).

    Parameters
    ----------
    f : callable
        ``f(x) -> float``.
    xa, xb : float
        The bracket.
    xtol, rtol : float
        The root is within ``xtol + rtol |x|`` of the returned value.
    maxiter : int
        Most iterations.

    Raises
    ------
    ValueError
        If ``f(xa)`` and ``f(xb)`` have the same sign, or ``f`` gives NaN (as scipy's does).
    RuntimeError
        If it does not converge in ``maxiter`` iterations.
    """
    xpre, xcur = float(xa), float(xb)
    xblk = fblk = spre = scur = 0.0
    fpre = _value(f, xpre)
    fcur = _value(f, xcur)
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    if math.copysign(1.0, fpre) == math.copysign(1.0, fcur):
        raise ValueError("f(xa) and f(xb) must have different signs")
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and math.copysign(1.0, fpre) != math.copysign(1.0, fcur):
            xblk = xpre
            fblk = fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:  # interpolate
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:  # extrapolate
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):  # a good short step
                spre = scur
                scur = stry
            else:  # bisect
                spre = sbis
                scur = sbis
        else:  # bisect
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = _value(f, xcur)
    raise RuntimeError(f"brentq did not converge in {maxiter} iterations")


def _value(f, x: float) -> float:
    fx = f(x)
    if math.isnan(fx):
        raise ValueError(f"the function value at x = {x!r} is NaN; the solver cannot continue")
    return fx
