"""Each adaptive law's update written as its equation with numpy: the oracles the laws' kernels
(``update`` in each module of :mod:`gtm_adaptive.fcc.laws`) are checked against.

One function per law, ``(law, W, beta, z, e, gamma) -> W one step later`` with ``W`` of shape
``(n_basis, 3)``, ``z`` and ``e`` the PI integral and the tracking error, then the norm clip of
``adaptation.weight_limit``. A new law adds its equation here (the tests of ``tests/fcc/test_laws.py``
take it from :data:`EQUATIONS` by the law's name).
"""

from __future__ import annotations

import numpy as np


def clip_array(W, limit: float):
    """Each column of ``W`` whose norm exceeds ``limit`` scaled back onto it."""
    W = np.array(W, dtype=float)
    norms = np.linalg.norm(W, axis=0)
    over = norms > limit
    W[:, over] *= limit / norms[over]
    return W


def _epb(law, z, e):
    return law.p12 * np.asarray(z) + law.p22 * np.asarray(e)


def mrac(law, W, beta, z, e, gamma):
    """Eq 10 and the clip: ``W - dt beta (Gamma (P12 z + P22 e))'``."""
    W = np.asarray(W, dtype=float)
    W = W - law.dt * np.outer(beta, np.asarray(gamma) * _epb(law, z, e))
    return clip_array(W, law.weight_limit)


def sigma(law, W, beta, z, e, gamma):
    """``W - dt (beta a' + sigma W) Gamma``, then the clip."""
    W = np.asarray(W, dtype=float)
    g = np.asarray(gamma, dtype=float)
    W = W - law.dt * (np.outer(beta, _epb(law, z, e)) + law.sigma * W) * g
    return clip_array(W, law.weight_limit)


def emod(law, W, beta, z, e, gamma):
    """``W - dt (beta a' + mu W diag|a|) Gamma`` (``|a|`` each axis' own or the norm over the
    axes), then the clip."""
    W = np.asarray(W, dtype=float)
    a = _epb(law, z, e)
    g = np.asarray(gamma, dtype=float)
    size = np.full(3, np.linalg.norm(a)) if law.norm_all else np.abs(a)
    W = W - law.dt * (np.outer(beta, a) + law.mu * W * size) * g
    return clip_array(W, law.weight_limit)


def projection(law, W, beta, z, e, gamma):
    """The smooth projection (Lavretsky and Wise, §11.4), one column at a time, each column
    kept inside its bound, then the clip."""
    W = np.array(W, dtype=float)
    beta = np.asarray(beta, dtype=float)
    a = _epb(law, z, e)
    b2 = law.bound ** 2
    new = W.copy()
    for j in range(3):
        wj = W[:, j]
        y = -beta * a[j]
        f = ((1.0 + law.epsilon) * (wj @ wj) - b2) / (law.epsilon * b2)
        grad = 2.0 * (1.0 + law.epsilon) * wj / (law.epsilon * b2)
        if f > 0.0 and y @ grad > 0.0:
            y = y - f * grad * (grad @ y) / (grad @ grad)
        wj = wj + law.dt * gamma[j] * y
        n = np.linalg.norm(wj)
        new[:, j] = wj * (law.bound / n) if n > law.bound else wj
    return clip_array(new, law.weight_limit)


def ocm(law, W, beta, z, e, gamma):
    """``W - dt beta (Gamma (a - nu c u_ad))'`` with ``u_ad = W' beta``, then the clip."""
    W = np.asarray(W, dtype=float)
    u_ad = W.T @ np.asarray(beta)
    W = W - law.dt * np.outer(beta, np.asarray(gamma) * (_epb(law, z, e)
                                                         - law.nu * np.asarray(law.c) * u_ad))
    return clip_array(W, law.weight_limit)


#: The equation of each law of the MRAC family, by its registry name.
EQUATIONS = {"mrac": mrac, "sigma": sigma, "emod": emod, "projection": projection, "ocm": ocm}


def update(law, W, beta, z, e, gamma):
    """The equation of ``law`` (an :class:`~gtm_adaptive.fcc.laws.base.AdaptiveLaw`)."""
    try:
        equation = EQUATIONS[law.name]
    except KeyError:
        raise AssertionError(f"the {law.name} law has no equation in tests/support/law_equations.py to "
                             "check its update against") from None
    return equation(law, W, beta, z, e, gamma)
