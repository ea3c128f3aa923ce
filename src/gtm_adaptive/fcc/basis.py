"""Basis functions beta(x) of the adaptive signal u_ad = W' beta (paper eq 7).

``rates_angles``: a single-layer, linear-in-parameters network with a bias neuron and linear
neurons of the rates and of the trim-state deviations::

    beta = s * [1, k (p - p*), k (q - q*), k (r - r*), k (alpha - alpha*), k (beta - beta*),
                k (phi - phi*)]

with * the trim values (the trim's body rates are zero in level flight). The scale ``s`` sets
alpha0 (the window mean of beta'beta, eq 26), which the BLSA analysis multiplies with Gamma. The bias neuron dominates beta'beta (the rates and angle
deviations are a few hundredths of a radian), so alpha0 ~ s**2 changes little over a manoeuvre.
The default ``s = 0.6`` gives alpha0 ~ 0.37 on the damaged pitch doublet: the value at which the
paper's fixed Gamma = 1000 is its low-margin case (Gamma alpha0 ~ 370, phase margin ~ 21.5 deg).

The state weight ``k`` (default 1: rates in rad/s and angle deviations in rad as they are) sets
how much the state neurons weigh against the bias. With ``k = 0`` only the bias is left: u_ad is
an adaptive integrator of b'Pe and the BLSA linear equivalent of the adaptive law (eq 27,
d u_ad/dt = -Gamma alpha0 b'P e) holds exactly. With ``k > 0`` the weights of the state neurons
form an adapted state feedback that eq 27 leaves out (it is inside its bound Delta).

A basis is a kernel (:mod:`gtm_adaptive.jit`) of the signature of :func:`rates_angles` and a
class that names its size; :data:`BASES` lists them by the scenario's ``adaptation.basis``.
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.jit import kernel


@kernel
def rates_angles(omega, sigma, omega_trim, sigma_trim, scale, state_scale, beta):
    """The basis at the current step, ``beta`` written; returns ``beta' beta``.

    ``beta = s [1, k (p - p*), k (q - q*), k (r - r*), k (alpha - alpha*), k (beta - beta*),
    k (phi - phi*)]`` with ``s = scale``, ``k = state_scale`` and * the trim (the throttle,
    ``sigma[3]``, is not used). The sum of squares runs left to right.
    """
    sk = scale * state_scale
    beta[0] = scale
    for j in range(3):
        beta[1 + j] = (omega[j] - omega_trim[j]) * sk
    for j in range(3):
        beta[4 + j] = (sigma[j] - sigma_trim[j]) * sk
    acc = beta[0] * beta[0]
    for i in range(1, 7):
        acc += beta[i] * beta[i]
    return acc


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
    omega_trim : ndarray, shape (3,), optional
        Body rates at the trim (zero in level flight); the rate neurons take the deviations.

    Attributes
    ----------
    size : int
        Number of basis functions (7).
    kernel : function
        The kernel :func:`rates_angles` (the FCC's compiled step calls it).
    state_scale : float
        Parameter: the weight ``k`` of the state neurons.
    beta : ndarray, shape (7,)
        Output: the basis at the current step; ``values`` is it as a tuple.
    """

    size = 7
    kernel = staticmethod(rates_angles)

    def __init__(self, scale: float, sigma_trim, state_scale: float = 1.0,
                 omega_trim=None) -> None:
        self.scale = float(scale)
        self.state_scale = float(state_scale)
        self.sigma_trim = np.array(sigma_trim, dtype=float)
        self.omega_trim = np.zeros(3) if omega_trim is None else np.array(omega_trim, float)
        self.angles_trim = tuple(self.sigma_trim[:3].tolist())
        self.beta = np.zeros(self.size)
        self.beta[0] = self.scale

    @property
    def values(self) -> tuple[float, ...]:
        return tuple(self.beta.tolist())

    def output(self, omega, sigma) -> float:
        """Set ``beta`` for the current step; returns ``beta' beta`` (summed left to right)."""
        return float(rates_angles(np.asarray(omega, dtype=float), np.asarray(sigma, dtype=float),
                                  self.omega_trim, self.sigma_trim, self.scale,
                                  self.state_scale, self.beta))


#: The bases by name (``adaptation.basis``): each a class with ``size`` and its ``kernel``.
BASES = {"rates_angles": RatesAnglesBasis}


def make_basis(name: str, scale: float, sigma_trim, state_scale: float = 1.0,
               omega_trim=None) -> RatesAnglesBasis:
    try:
        cls = BASES[name]
    except KeyError:
        raise ValueError(f"unknown basis {name!r}; known: {', '.join(BASES)}") from None
    return cls(scale, sigma_trim, state_scale, omega_trim)
