"""MRAC with a dead zone: no adaptation while an axis' rate error is small (Peterson and Narendra).

The law, per axis ``j`` in the signs of eq 10 (``a_j = P12_j z_j + P22_j omega_e_j``)::

    W_dot_j = -Gamma_j beta a_j    if |omega_e_j| > width
    W_dot_j = 0                    otherwise

Below the dead zone's width the weights hold, so noise and small errors do not make them drift.
Outside it the law is MRAC's, and its BLSA linear equivalent is MRAC's (eq 27, the
:class:`~gtm_adaptive.fcc.laws.base.AdaptiveLaw` default): the tuner's margin is the one of the
adapting law.

Source: B. B. Peterson and K. S. Narendra, "Bounded error adaptive control", IEEE Transactions
on Automatic Control 27(6), 1982.
"""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.fcc.laws.base import AdaptiveLaw, clip_array, clipped, columns
from gtm_adaptive.parameters import Key

NAME = "deadzone"
TITLE = "MRAC with a dead zone on the rate error (Peterson and Narendra)"
PARAMETERS = (
    Key("width_deg_s", "float", 0.05, "Dead zone of the rate error: an axis adapts only while "
        "|omega_e| exceeds it.", "deg/s", 0.0, 10.0),
)


class DeadZone(AdaptiveLaw):
    """MRAC's forward-Euler update, held on each axis whose rate error is inside the zone."""

    name = NAME
    parameters = PARAMETERS

    def __init__(self, n_basis, loops, gamma, dt, weight_limit, settings=None) -> None:
        super().__init__(n_basis, loops, gamma, dt, weight_limit, settings)
        self.width_rad_s = math.radians(self.settings["width_deg_s"])  # the FCC works in rad/s
        self.p12_t = loops.column("p12")
        self.p22_t = loops.column("p22")

    def fused_update(self, w, beta, e, z, gamma):
        """One step of the law on plain floats (the hot path), then the clip."""
        mdt, width = -self.dt, self.width_rad_s
        out = []
        for col, p12, zj, p22, ej, g in zip(columns(w), self.p12_t, z, self.p22_t, e, gamma):
            if abs(ej) <= width:
                out.append(col)
                continue
            a = ((p12 * zj + p22 * ej) * g) * mdt
            out.append(tuple(x + b * a for x, b in zip(col, beta)))
        return clipped(out, self.weight_limit)

    def reference_update(self, W, beta, z, e, gamma):
        """The same step as the law's equation with numpy (the test oracle)."""
        W = np.asarray(W, dtype=float)
        e = np.asarray(e, dtype=float)
        a = np.asarray(self.p12_t) * np.asarray(z) + np.asarray(self.p22_t) * e
        adapting = np.abs(e) > self.width_rad_s
        W = W - self.dt * np.outer(beta, np.asarray(gamma) * a * adapting)
        return clip_array(W, self.weight_limit)


LAW = DeadZone
