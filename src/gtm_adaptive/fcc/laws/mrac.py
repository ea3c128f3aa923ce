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

from math import sqrt

import numpy as np

from gtm_adaptive.fcc.laws.base import AdaptiveLaw, AxisAnalysis

NAME = "mrac"
TITLE = "MRAC (the paper's eq 10)"
PARAMETERS: tuple = ()


class MRAC(AdaptiveLaw):
    """Eq 10 with forward Euler and the optional norm clip (see the module docstring)."""

    name = NAME

    def __init__(self, n_basis, loops, gamma, dt, weight_limit, settings=None) -> None:
        super().__init__(n_basis, loops, gamma, dt, weight_limit, settings)
        self.p12_t = loops.column("p12")
        self.p22_t = loops.column("p22")
        self._c = self.p12_t + self.p22_t + (-self.dt, self.weight_limit)
        if self.n_basis != 7:
            self.fused_update = self._update_any_size

    def fused_update(self, w, beta, e, z, gamma):
        """Eq 10 over one step for the 7-neuron basis, then the clip (plain floats)."""
        p12p, p12q, p12r, p22p, p22q, p22r, mdt, limit = self._c
        s, b1, b2, b3, b4, b5, b6 = beta
        ep, eq, er = e
        zp, zq, zr = z
        gp, gq, gr = gamma
        (w0p, w0q, w0r, w1p, w1q, w1r, w2p, w2q, w2r, w3p, w3q, w3r, w4p, w4q, w4r,
         w5p, w5q, w5r, w6p, w6q, w6r) = w
        # W += -dt Gamma beta (P12 z + P22 omega_e), per axis
        sp_ = ((p12p * zp + p22p * ep) * gp) * mdt
        sq_ = ((p12q * zq + p22q * eq) * gq) * mdt
        sr_ = ((p12r * zr + p22r * er) * gr) * mdt
        w = (w0p + s * sp_, w0q + s * sq_, w0r + s * sr_,
             w1p + b1 * sp_, w1q + b1 * sq_, w1r + b1 * sr_,
             w2p + b2 * sp_, w2q + b2 * sq_, w2r + b2 * sr_,
             w3p + b3 * sp_, w3q + b3 * sq_, w3r + b3 * sr_,
             w4p + b4 * sp_, w4q + b4 * sq_, w4r + b4 * sr_,
             w5p + b5 * sp_, w5q + b5 * sq_, w5r + b5 * sr_,
             w6p + b6 * sp_, w6q + b6 * sq_, w6r + b6 * sr_)
        w0p, w0q, w0r, w1p, w1q, w1r, w2p, w2q, w2r, w3p, w3q, w3r, w4p, w4q, w4r, \
            w5p, w5q, w5r, w6p, w6q, w6r = w
        norms = (sqrt(w0p * w0p + w1p * w1p + w2p * w2p + w3p * w3p + w4p * w4p + w5p * w5p
                      + w6p * w6p),
                 sqrt(w0q * w0q + w1q * w1q + w2q * w2q + w3q * w3q + w4q * w4q + w5q * w5q
                      + w6q * w6q),
                 sqrt(w0r * w0r + w1r * w1r + w2r * w2r + w3r * w3r + w4r * w4r + w5r * w5r
                      + w6r * w6r))
        if norms[0] > limit or norms[1] > limit or norms[2] > limit:
            return clip(w, norms, limit)
        return w, norms

    def _update_any_size(self, w, beta, e, z, gamma):
        """:meth:`fused_update` for a basis of any length (loops; not the hot path)."""
        mdt = -self.dt
        a = [((p12 * zj + p22 * ej) * g) * mdt
             for p12, zj, p22, ej, g in zip(self.p12_t, z, self.p22_t, e, gamma)]
        w = list(w)
        for i, b in enumerate(beta):
            for j in range(3):
                w[3 * i + j] += b * a[j]
        norms = tuple(sqrt(sum(w[3 * i + j] ** 2 for i in range(len(beta)))) for j in range(3))
        if any(n > self.weight_limit for n in norms):
            return clip(tuple(w), norms, self.weight_limit)
        return tuple(w), norms

    def reference_update(self, W, beta, z, e, gamma):
        """Eq 10 and the clip with numpy: ``W - dt beta (Gamma (P12 z + P22 e))'``."""
        W = np.asarray(W, dtype=float)
        epb = np.asarray(self.p12_t) * np.asarray(z) + np.asarray(self.p22_t) * np.asarray(e)
        W = W - self.dt * np.outer(beta, np.asarray(gamma) * epb)
        norms = np.linalg.norm(W, axis=0)
        over = norms > self.weight_limit
        W[:, over] *= self.weight_limit / norms[over]
        return W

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


def clip(w: tuple, norms: tuple, limit: float) -> tuple[tuple, tuple]:
    """Scale each weight column whose norm exceeds ``limit`` back onto the bound."""
    w = list(w)
    norms = list(norms)
    n_basis = len(w) // 3
    for j in range(3):
        if norms[j] > limit:
            f = limit / norms[j]
            for i in range(n_basis):
                w[3 * i + j] *= f
            norms[j] = limit
    return tuple(w), tuple(norms)


LAW = MRAC
