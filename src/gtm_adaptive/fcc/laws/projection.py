"""MRAC with the smooth projection operator (Pomet and Praly; Lavretsky and Wise).

The law, per axis ``j`` in the signs of eq 10 (``a_j = P12_j z_j + P22_j omega_e_j``)::

    W_dot_j = Gamma_j Proj(W_j, -beta a_j)

with the convex function of the bound ``W_max`` and the tolerance ``epsilon`` (Lavretsky and
Wise, §11.4)::

    f(W) = ((1 + epsilon) |W|^2 - W_max^2) / (epsilon W_max^2)

    Proj(W, y) = y - f(W) (grad f grad f' / |grad f|^2) y     if f(W) > 0 and y' grad f > 0
               = y                                           otherwise

``grad f = 2 (1 + epsilon) W / (epsilon W_max^2)`` is parallel to ``W``, so the correction removes
the fraction ``f`` of the outward radial part of ``y``: ``y - f (W' y / |W|^2) W``. ``f = 0`` on
``|W| = W_max / sqrt(1 + epsilon)`` and ``f = 1`` on ``|W| = W_max``: inside the inner ball the
law is MRAC, in the band the outward update is scaled down smoothly, and on the bound it is
tangent, so in continuous time ``|W_j| <= W_max`` for ever (from any start inside). The update
stays continuous in ``W`` (unlike the hard clip of ``adaptation.weight_limit``, which is
applied after it as for MRAC).

Integration: forward Euler, ``W(k+1) = W(k) + dt Gamma Proj(W(k), -beta a(k))``, and a step
that leaves the set ``f <= 1`` is scaled back onto ``|W_j| = W_max``. In continuous time the
set is invariant; an Euler step is not: a tangent step leaves the sphere by ``O(dt^2)``, and once
``dt Gamma |beta a|`` is comparable to ``W_max`` (high gains) the steps overshoot the band
altogether (with ``f > 1`` the projected update even points inward by more than it should, and
the discrete weights would oscillate outward). The scaling back is the discrete counterpart of
the invariance: ``|W_j| <= W_max`` holds at every step, exactly.

Linear equivalent (BLSA). Inside the bound the law is MRAC, and its linear equivalent is eq 27
(``g = Gamma alpha0``, no leakage): the margins and the gain for a target are MRAC's closed forms.
On the bound the weights stop growing outward, which the linear equivalent of the window does
not describe (a saturation of the adaptive state, outside the analysis like the clip).

Sources: J.-B. Pomet and L. Praly, "Adaptive nonlinear regulation: estimation from the Lyapunov
equation", *IEEE Transactions on Automatic Control* 37(6), 1992; E. Lavretsky and K. A. Wise,
*Robust and Adaptive Control with Aerospace Applications* (Springer, 2013), §11.4.
"""

from __future__ import annotations

import math

from gtm_adaptive.fcc.laws.base import AdaptiveLaw
from gtm_adaptive.fcc.laws.mrac import MRACAnalysis
from gtm_adaptive.jit import kernel
from gtm_adaptive.parameters import Key

NAME = "projection"
TITLE = "MRAC with the smooth projection operator (Lavretsky and Wise)"
PARAMETERS = (
    Key("bound", "float", 2.0, "Bound W_max on the norm of each axis' weight vector W_j "
              "(rad/s^2 per unit of beta): the projection keeps |W_j| <= W_max.", "", 0.0, 1.0e6,
              lo_open=True),
    Key("epsilon", "float", 0.1, "Tolerance epsilon of the projection: the update is MRAC's "
              "inside |W_j| = W_max / sqrt(1 + epsilon) and is scaled down over the band from "
              "there to W_max.", "", 0.0, 1.0, lo_open=True),
)


@kernel
def update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state):
    """One Euler step of the projected update per axis, scaled back onto the bound if it left
    it. ``settings = [(1 + eps) / (eps W_max^2), 1 / eps, W_max^2, W_max]``, so that
    ``f(W) = settings[0] |W|^2 - settings[1]``."""
    fa = settings[0]
    fb = settings[1]
    b2 = settings[2]
    bound = settings[3]
    n = W.shape[0]
    for j in range(3):
        a = epb[j]
        g = gamma[j]
        ka = a * (g * -dt)                        # dt Gamma y = beta ka, with y = -beta a
        n2 = 0.0
        wb = 0.0
        for i in range(n):
            n2 += W[i, j] * W[i, j]
            wb += W[i, j] * beta[i]
        f = fa * n2 - fb
        if f > 0.0 and -a * wb > 0.0:             # outward, in the band: W' y > 0
            rk = (f * (-a * wb) / n2) * (g * dt)  # dt Gamma f (W' y / |W|^2)
            for i in range(n):
                W[i, j] = W[i, j] + (beta[i] * ka - rk * W[i, j])
        else:
            for i in range(n):
                W[i, j] = W[i, j] + beta[i] * ka
        m2 = 0.0
        for i in range(n):
            m2 += W[i, j] * W[i, j]
        if m2 > b2:                               # a step that left {f <= 1}
            r = bound / math.sqrt(m2)
            for i in range(n):
                W[i, j] = W[i, j] * r


class Projection(AdaptiveLaw):
    """MRAC with the smooth projection, forward Euler and the optional norm clip.

    ``settings``: ``bound``, ``epsilon`` (:data:`PARAMETERS`).
    """

    name = NAME
    parameters = PARAMETERS
    update = staticmethod(update)

    def configure(self) -> None:
        self.bound = self.settings["bound"]
        self.epsilon = self.settings["epsilon"]
        b2 = self.bound * self.bound
        # f(W) = (1 + eps) / (eps W_max^2) |W|^2 - 1 / eps
        self._f_a = (1.0 + self.epsilon) / (self.epsilon * b2)
        self._f_b = 1.0 / self.epsilon
        self._b2 = b2

    def update_settings(self) -> tuple[float, ...]:
        return (self._f_a, self._f_b, self._b2, self.bound)

    def analysis(self, axis: int) -> MRACAnalysis:
        """MRAC's closed-form analysis: inside the bound the law is MRAC."""
        return MRACAnalysis(self, axis)

    def band(self) -> tuple[float, float]:
        """``(W_max / sqrt(1 + epsilon), W_max)``: where the projection starts and its bound."""
        return self.bound / math.sqrt(1.0 + self.epsilon), self.bound


LAW = Projection
