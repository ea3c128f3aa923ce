"""sigma-modification: MRAC with a constant leakage of the weights (Ioannou and Kokotovic).

The law, per axis ``j`` in the signs of eq 10 (``e = [z, omega_e]``, column ``j`` of
``e' P b`` is ``a_j = P12_j z_j + P22_j omega_e_j``)::

    W_dot_j = -Gamma_j (beta a_j + sigma W_j)

The leakage term ``-Gamma sigma W`` pulls the weights towards zero: with a persistent error
that the weights cannot remove (a disturbance outside the span of the basis, noise) MRAC's
weights drift without bound, while here ``W`` stays within ``|beta| |a| / sigma`` of the origin
(the price is a tracking error that no longer goes to zero for a constant uncertainty).

Integration: forward Euler over the step as for MRAC,
``W(k+1) = W(k) (1 - dt Gamma sigma) - dt Gamma beta a(k)``, then the optional hard clip of
``adaptation.weight_limit``. The discrete leakage is stable for ``dt Gamma sigma < 2`` (0.83 at
the default sigma, ``Gamma = 10^5`` and 120 Hz); beyond it the weights oscillate and grow.

Linear equivalent (BLSA). Over a window with ``beta`` slowly varying and ``beta' beta ~ alpha0``,
``d(u_ad)/dt = beta' W_dot = -Gamma alpha0 b' P e - Gamma sigma u_ad``, i.e. eq 27 with the
leakage pole ``lambda = sigma Gamma``. On the ideal plant ``u_ad = -g (P22 s + P12) /
(s (s + lambda)) omega_e`` (``g = Gamma alpha0``) and the open loop from ``omega_e`` to ``omega``
is (:func:`gtm_adaptive.blsa.loop_open_loop`)::

    L(s) = [(k_p s + k_i)(s + sigma Gamma) + Gamma alpha0 (P22 s + P12)] / [s^2 (s + sigma Gamma)]

whose ``s^3`` (eq 30) became ``s^2 (s + sigma Gamma)``. Both ``g`` and ``lambda`` grow with
``Gamma`` (``lambda = (sigma / alpha0) g``): as ``Gamma -> 0`` the margin tends to MRAC's limit
(the PI loop, 65.53 deg with the paper's pitch gains), and as ``Gamma -> inf`` to that of the
PI-like loop ``[(k_p + P22 alpha0 / sigma) s + (k_i + P12 alpha0 / sigma)] / s^2``, which is
finite. In between the margin dips, and for ``sigma / alpha0`` large enough the dip stays above
a target: that target then holds for every gain (with alpha0 = 0.37 and the paper's pitch
gains, sigma = 0.01 keeps the margin above 51 deg). The tuner's search
(:meth:`~gtm_adaptive.fcc.laws.base.AxisAnalysis.gamma_for_target`) stays on the falling branch,
where the delay margin falls with the phase margin: it takes the first crossing of the target as
the gain grows, or, for a target that holds for every gain, the gain of the dip (``sigma =
0.01``: ``Gamma alpha0 = 84``, 51.6 deg and 0.166 s at alpha0 = 0.36; beyond it the phase margin
recovers but the delay margin keeps falling, to 0.133 s at ``Gamma alpha0 = 370``). The default
``sigma = 0.001`` gives a dip to about 24 deg, so a 45 deg target is met at ``Gamma alpha0 =
61.15`` at alpha0 = 0.37 (61.27 at the flights' 0.36; MRAC: 57.4). The tuner never exceeds half
the stepped limit ``dt Gamma sigma < 2`` (:data:`SigmaModification.STEPPED_LIMIT`).

Sources: P. A. Ioannou and P. V. Kokotovic, *Adaptive Systems with Reduced Models* (Springer,
1983) and "Instability analysis and improvement of robustness of adaptive control",
*Automatica* 20(5), 1984; P. A. Ioannou and J. Sun, *Robust Adaptive Control* (Prentice Hall,
1996), §8.5.
"""

from __future__ import annotations

from gtm_adaptive.fcc.laws.base import AdaptiveLaw, LinearEquivalent
from gtm_adaptive.jit import kernel
from gtm_adaptive.parameters import Key

NAME = "sigma"
TITLE = "sigma-modification (Ioannou and Kokotovic)"
PARAMETERS = (
    Key("sigma", "float", 1.0e-3, "Leakage sigma of dW/dt = -Gamma (beta e'Pb + sigma W) "
              "(Ioannou); its BLSA leakage pole is sigma Gamma.", "", 0.0, 10.0),
)


@kernel
def update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state):
    """One Euler step: ``W(k+1) = W(k) (1 - dt Gamma sigma) - dt Gamma beta a`` per axis
    (``settings = [sigma]``)."""
    sigma = settings[0]
    n = W.shape[0]
    for j in range(3):
        k = gamma[j] * -dt
        f = 1.0 + k * sigma
        ka = epb[j] * k
        for i in range(n):
            W[i, j] = W[i, j] * f + beta[i] * ka


class SigmaModification(AdaptiveLaw):
    """sigma-modification with forward Euler and the optional norm clip (module docstring).

    ``settings``: ``sigma`` (:data:`PARAMETERS`).
    """

    name = NAME
    parameters = PARAMETERS
    update = staticmethod(update)

    def configure(self) -> None:
        self.sigma = self.settings["sigma"]

    def linear_equivalent(self, axis: int, gamma: float, alpha0: float) -> LinearEquivalent:
        """``g = Gamma alpha0``, ``lambda = sigma Gamma``."""
        return LinearEquivalent(gamma * alpha0, self.sigma * gamma)

    #: The factor ``1 - dt Gamma sigma`` of the stepped leakage must stay inside (-1, 1).
    STEPPED_LIMIT = "dt Gamma sigma < 2"


LAW = SigmaModification
