"""Basis functions beta(x) of the adaptive signal u_ad = W' beta (paper eq 7).

``rates_angles``: a single-layer, linear-in-parameters network with a bias neuron and linear
neurons of the rates and of the trim-state deviations::

    beta = s * [1, p, q, r, alpha - alpha_trim, beta - beta_trim, phi - phi_trim]

The scale ``s`` sets alpha0 (the window mean of beta'beta, eq 26), which the BLSA analysis
multiplies with Gamma. The bias neuron dominates beta'beta (the rates and angle deviations are a
few hundredths of a radian), so alpha0 ~ s**2 changes little over a manoeuvre. The default
``s = 0.6`` gives alpha0 ~ 0.37 on the damaged pitch doublet: the value at which the paper's fixed
Gamma = 1000 is its low-margin case (Gamma alpha0 ~ 370, phase margin ~ 21.5 deg).
"""

from __future__ import annotations

import numpy as np

BASES = ("rates_angles",)


class RatesAnglesBasis:
    """Bias + rates + trim-state deviations, scaled.

    Parameters
    ----------
    scale : float
        Overall scale ``s`` of the basis.
    sigma_trim : ndarray, shape (4,)
        Trim values of sigma = [alpha, beta, phi, throttle]; the throttle is not used.

    Attributes
    ----------
    angles_trim : tuple of 3 float
        Parameter: alpha, beta, phi at the trim.
    values : tuple of 7 float
        Output: the basis at the current step; ``beta`` is it as an array.
    """

    size = 7

    def __init__(self, scale: float, sigma_trim) -> None:
        self.scale = float(scale)
        self.sigma_trim = np.array(sigma_trim, dtype=float)
        self.angles_trim = tuple(self.sigma_trim[:3].tolist())
        self.values = (self.scale,) + (0.0,) * 6

    @property
    def beta(self) -> np.ndarray:
        return np.array(self.values)

    def output(self, omega, sigma) -> float:
        """Set ``values`` for the current step; returns ``beta' beta`` (summed left to right)."""
        s = self.scale
        b = (s, *(float(w) * s for w in omega),
             *((float(x) - t) * s for x, t in zip(sigma, self.angles_trim)))
        self.values = b
        acc = b[0] * b[0]
        for x in b[1:]:
            acc += x * x
        return acc


def make_basis(name: str, scale: float, sigma_trim) -> RatesAnglesBasis:
    if name == "rates_angles":
        return RatesAnglesBasis(scale, sigma_trim)
    raise ValueError(f"unknown basis {name!r}; known: {', '.join(BASES)}")
