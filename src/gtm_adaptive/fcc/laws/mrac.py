"""Model reference adaptive control, the seed paper's law (eqs 7, 10, 24).

The adaptive signal ``u_ad = W' beta(x)`` (one column of ``W`` per axis) compensates the
tracking error left by dynamic inversion on the nominal model. With the error vector
``e = [z, omega_e]`` (``z`` the PI integral) and ``A_c = [[0, I], [-K_i, -K_p]]``,
``b = [0; I]``, the law is (eq 10)::

    W_dot = -Gamma beta e' P b,        P A_c + A_c' P = -Q

The axes decouple: ``P`` is block-diagonal with the 2x2 blocks ``P_j`` of each axis, and column
``j`` of ``e' P b`` is ``P12_j z_j + P22_j omega_e_j``.

Integration: forward Euler over the step, ``W(k+1) = W(k) + dt W_dot(k)`` (``u_ad(k)`` uses
``W(k)``). An optional bound on each column's norm (``adaptation.weight_limit``, a clip that
scales the column back onto the bound) keeps the weights finite.

Linear equivalent (BLSA, eqs 25-27): over a window with ``alpha0`` the mean of ``beta' beta``,
``d(u_ad)/dt = -Gamma alpha0 b' P e``: ``g = Gamma alpha0`` and no leakage, whose ideal open loop
is eq 30's ``G*``. Its margins and the gain for a target margin have closed forms
(:func:`gtm_adaptive.blsa.ideal_margins`, :func:`gtm_adaptive.blsa.solve_gamma_alpha0`).

Source: Bakhtiari-Nejad, Nguyen and Krishnakumar, *Adjustment of Adaptive Gain with Bounded Linear
Stability Analysis to Improve Time-Delay Margin for Metrics-Driven Adaptive Control* (NASA Ames),
eqs 7, 10, 25-30.
"""

from __future__ import annotations

from gtm_adaptive.fcc.laws.base import AdaptiveLaw, AxisAnalysis
from gtm_adaptive.jit import kernel

NAME = "mrac"
TITLE = "MRAC (the paper's eq 10)"
PARAMETERS: tuple = ()


@kernel
def update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state):
    """Eq 10 over one step: ``W += -dt Gamma beta (P12 z + P22 omega_e)``, per axis."""
    n = W.shape[0]
    for j in range(3):
        k = (epb[j] * gamma[j]) * -dt
        for i in range(n):
            W[i, j] = W[i, j] + beta[i] * k


class MRAC(AdaptiveLaw):
    """Eq 10 with forward Euler and the optional norm clip (see the module docstring)."""

    name = NAME
    update = staticmethod(update)

    def analysis(self, axis: int) -> MRACAnalysis:
        return MRACAnalysis(self, axis)


class MRACAnalysis(AxisAnalysis):
    """MRAC's margins in closed form: eq 30 and the solve of eqs 31-32 for a target."""

    def __init__(self, law, axis: int) -> None:
        super().__init__(law, axis)
        self._targets: dict[float, float] = {}

    def margins(self, gamma: float, alpha0: float):
        from gtm_adaptive import blsa

        kp, ki, p12, p22 = self.loop.gains
        return blsa._ideal_margins(kp, ki, gamma * alpha0, p12, p22)

    def check_target(self, target_pm_deg: float) -> None:
        self.gamma_alpha0_star(target_pm_deg)

    def gamma_alpha0_star(self, target_pm_deg: float) -> float:
        """``(Gamma alpha0)*`` of the target, solved once (raises for an unreachable target)."""
        from gtm_adaptive import blsa

        t = float(target_pm_deg)
        if t not in self._targets:
            self._targets[t] = blsa.solve_gamma_alpha0(t, *self.loop.gains).gamma_alpha0
        return self._targets[t]

    def gamma_for_target(self, target_pm_deg, alpha0, gamma_min, gamma_max) -> float:
        """``(Gamma alpha0)* / alpha0``, clamped to the bounds."""
        gamma = self.gamma_alpha0_star(target_pm_deg) / alpha0
        if gamma < gamma_min:
            return gamma_min
        if gamma > gamma_max:
            return gamma_max
        return gamma


LAW = MRAC
