"""Optimal control modification (Nguyen, Krishnakumar and Boskovic).

The law, per axis ``j`` in the signs of eq 10 (``a_j = P12_j z_j + P22_j omega_e_j``, column
``j`` of ``e' P b``; ``u_ad,j = W_j' beta``)::

    W_dot_j = -Gamma_j beta (a_j - nu u_ad,j c_j),      c_j = b' P_j A_c,j^-1 b

It comes from an optimal control problem that penalises the tracking error over a finite
horizon; the ``nu`` term is a damping of the weights along the basis, proportional to the
adaptive signal. ``nu = 0`` is MRAC.

The constant ``c_j``. With ``A_c = [[0, 1], [-k_i, -k_p]]`` and ``b = [0, 1]'``,
``A_c^-1 b = [-1 / k_i, 0]'``, so ``c_j = -P12_j / k_i,j`` (``-q / (2 k_i^2)`` for
``Q = q I``; -0.0128 with the paper's pitch gains). It is always negative: with
``y = A_c^-1 b``, ``b' P y = y' A_c' P y = -y' Q y / 2``. So ``-nu u_ad c`` is a leakage.

Integration: forward Euler with ``u_ad(k) = W(k)' beta(k)``, then the optional hard clip of
``adaptation.weight_limit``.

Linear equivalent (BLSA). Over a window ``d(u_ad)/dt = beta' W_dot = -Gamma alpha0 (b' P e -
nu c u_ad) = -g b' P e - nu g |c| u_ad``: eq 27 with the leakage ``lambda = nu Gamma alpha0 |c|``
(:func:`gtm_adaptive.blsa.loop_open_loop`)::

    L(s) = [(k_p s + k_i)(s + lambda) + g (P22 s + P12)] / [s^2 (s + lambda)],   g = Gamma alpha0

As ``Gamma -> inf`` (``lambda / g = nu |c|`` fixed) it tends to
``L_inf(s) = [(k_p s + k_i) + (P22 s + P12) / (nu |c|)] / s^2``, a PI loop with a finite margin
however large the gain (89.8 deg with ``nu = 0.1``, 87.3 deg with ``nu = 1`` on the pitch axis);
MRAC's margin goes to zero instead. The margin falls from the ``Gamma -> 0`` limit, dips and
rises to that of ``L_inf``: the largest reachable margin (:meth:`OCMAnalysis.max_phase_margin`)
is the larger of the two limits, and a target is met at the first crossing as the gain grows
(:meth:`~gtm_adaptive.fcc.laws.base.AxisAnalysis.gamma_for_target`). With the default
``nu = 0.1`` a 45 deg target is met at ``Gamma alpha0 = 59.06`` (MRAC: 57.4; the leakage
``nu g |c|`` is set by ``g`` alone, so the figure does not depend on alpha0). The stepped update
multiplies ``u_ad`` by ``1 - dt Gamma nu |c| beta'beta`` over a step: the tuner keeps
``dt Gamma nu |c| alpha0 <= 1``, half the stable limit, so a target that only the high-gain
branch reaches beyond it is refused before the flight.

Sources: N. T. Nguyen, K. Krishnakumar and J. Boskovic, "An optimal control modification to
model-reference adaptive control for fast adaptation", AIAA Guidance, Navigation and Control
Conference, 2008 (AIAA 2008-7283); N. T. Nguyen, "Optimal control modification for robust
adaptive control with large adaptive gain", *Systems & Control Letters* 61(4), 2012.
"""

from __future__ import annotations

import math

from gtm_adaptive.fcc.laws.base import AdaptiveLaw, AxisAnalysis, LinearEquivalent
from gtm_adaptive.jit import kernel
from gtm_adaptive.parameters import Key

NAME = "ocm"
TITLE = "optimal control modification (Nguyen, Krishnakumar and Boskovic)"
PARAMETERS = (
    Key("nu", "float", 0.1, "Modification weight nu of dW/dt = -Gamma beta (e'Pb - nu u_ad "
              "b'P A_c^-1 b) (Nguyen 2008); 0 is MRAC. Its BLSA leakage pole is "
              "nu Gamma alpha0 |b'P A_c^-1 b|.", "", 0.0, 100.0),
)


def ocm_constant(axis_loop) -> float:
    """``c = b' P A_c^-1 b = -P12 / k_i`` of one axis (:class:`~gtm_adaptive.fcc.loop.AxisLoop`)."""
    return -axis_loop.p12 / axis_loop.ki


@kernel
def update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state):
    """One Euler step: ``W += -dt Gamma beta (a - nu c u_ad)`` per axis, with
    ``settings = nu c`` per axis."""
    n = W.shape[0]
    for j in range(3):
        k = (epb[j] - settings[j] * u_ad[j]) * (gamma[j] * -dt)
        for i in range(n):
            W[i, j] = W[i, j] + beta[i] * k


class OptimalControlModification(AdaptiveLaw):
    """The optimal control modification with forward Euler and the optional norm clip.

    ``settings``: ``nu`` (:data:`PARAMETERS`).

    Attributes
    ----------
    c : tuple of 3 float
        Parameter: ``b' P A_c^-1 b`` per axis (negative).
    """

    name = NAME
    parameters = PARAMETERS
    update = staticmethod(update)

    def configure(self) -> None:
        self.nu = self.settings["nu"]
        self.c = tuple(ocm_constant(a) for a in self.loops)

    def update_settings(self) -> tuple[float, ...]:
        return tuple(self.nu * c for c in self.c)

    def linear_equivalent(self, axis: int, gamma: float, alpha0: float) -> LinearEquivalent:
        """``g = Gamma alpha0``, ``lambda = nu g |c|``."""
        g = gamma * alpha0
        return LinearEquivalent(g, self.nu * g * abs(self.c[axis]))

    #: Along ``beta`` the stepped update multiplies ``u_ad`` by ``1 - dt Gamma nu |c| beta'beta``
    #: (``beta'beta ~ alpha0`` over a window).
    STEPPED_LIMIT = "dt Gamma nu |c| alpha0 < 2"

    def analysis(self, axis: int) -> OCMAnalysis:
        return OCMAnalysis(self, axis)


class OCMAnalysis(AxisAnalysis):
    """The generic search on the linear equivalent, with the law's two limits of the margin."""

    def high_gain_limit(self):
        """Margins of ``L_inf`` (the ``Gamma -> inf`` limit); None for ``nu = 0`` (MRAC, whose
        margin goes to zero)."""
        from gtm_adaptive import blsa

        nuc = self.law.nu * abs(self.law.c[self.axis])
        if nuc == 0.0:
            return None
        kp, ki, p12, p22 = self.loop.gains
        return blsa.max_phase_margin(kp + p22 / nuc, ki + p12 / nuc, p12, p22)

    def max_phase_margin(self):
        """The larger of the ``Gamma -> 0`` and ``Gamma -> inf`` limits."""
        low = super().max_phase_margin()
        high = self.high_gain_limit()
        return high if high is not None and high.pm_deg > low.pm_deg else low

    def check_target(self, target_pm_deg: float) -> None:
        from gtm_adaptive import blsa

        low = super().max_phase_margin().pm_deg
        high = self.high_gain_limit()
        t = float(target_pm_deg)
        if high is None or high.pm_deg <= low:
            super().check_target(t)
            return
        if not (0.0 < t < high.pm_deg) or math.isnan(t):
            raise blsa.UnreachableMarginError(
                f"target phase margin {t:g} deg cannot be reached by the {self.law.name} law "
                f"(nu = {self.law.nu:g}) on this axis: allowed 0 < target < {high.pm_deg:.2f} "
                f"deg (its Gamma -> inf limit; the Gamma -> 0 limit is {low:.2f} deg) for "
                f"k_p = {self.loop.kp:.6g}, k_i = {self.loop.ki:.6g}")


LAW = OptimalControlModification
