"""Basis functions beta(x) of the adaptive signal u_ad = W' beta (paper eq 7).

``rates_angles``: a single-layer, linear-in-parameters network with a bias neuron and linear
neurons of the rates and of the trim-state deviations::

    beta = s * [1, k p, k q, k r, k (alpha - alpha*), k (beta - beta*), k (phi - phi*)]

with * the trim values. The scale ``s`` sets alpha0 (the window mean of beta'beta, eq 26), which
the BLSA analysis multiplies with Gamma. The bias neuron dominates beta'beta (the rates and angle
deviations are a few hundredths of a radian), so alpha0 ~ s**2 changes little over a manoeuvre.
The default ``s = 0.6`` gives alpha0 ~ 0.37 on the damaged pitch doublet: the value at which the
paper's fixed Gamma = 1000 is its low-margin case (Gamma alpha0 ~ 370, phase margin ~ 21.5 deg).

The state weight ``k`` (default 1: rates in rad/s and angle deviations in rad as they are) sets
how much the state neurons weigh against the bias. With ``k = 0`` only the bias is left: u_ad is
an adaptive integrator of b'Pe and the BLSA linear equivalent of the adaptive law (eq 27,
d u_ad/dt = -Gamma alpha0 b'P e) holds exactly. With ``k > 0`` the weights of the state neurons
form an adapted state feedback that eq 27 leaves out (it is inside its bound Delta).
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
    state_scale : float
        Weight ``k`` of the state neurons against the bias neuron (0: bias only).

    Attributes
    ----------
    angles_trim : tuple of 3 float
        Parameter: alpha, beta, phi at the trim.
    state_scale : float
        Parameter: the weight ``k`` of the state neurons.
    values : tuple of 7 float
        Output: the basis at the current step; ``beta`` is it as an array.
    """

    size = 7

    def __init__(self, scale: float, sigma_trim, state_scale: float = 1.0) -> None:
        self.scale = float(scale)
        self.state_scale = float(state_scale)
        self.sigma_trim = np.array(sigma_trim, dtype=float)
        self.angles_trim = tuple(self.sigma_trim[:3].tolist())
        self.values = (self.scale,) + (0.0,) * 6

    @property
    def beta(self) -> np.ndarray:
        return np.array(self.values)

    def output(self, omega, sigma) -> float:
        """Set ``values`` for the current step; returns ``beta' beta`` (summed left to right)."""
        s = self.scale
        sk = s * self.state_scale
        b = (s, *(float(w) * sk for w in omega),
             *((float(x) - t) * sk for x, t in zip(sigma, self.angles_trim)))
        self.values = b
        acc = b[0] * b[0]
        for x in b[1:]:
            acc += x * x
        return acc


def make_basis(name: str, scale: float, sigma_trim,
               state_scale: float = 1.0) -> RatesAnglesBasis:
    if name == "rates_angles":
        return RatesAnglesBasis(scale, sigma_trim, state_scale)
    raise ValueError(f"unknown basis {name!r}; known: {', '.join(BASES)}")
