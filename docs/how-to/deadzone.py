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

from gtm_adaptive.fcc.laws.base import AdaptiveLaw
from gtm_adaptive.jit import kernel
from gtm_adaptive.parameters import Key

NAME = "deadzone"
TITLE = "MRAC with a dead zone on the rate error (Peterson and Narendra)"
PARAMETERS = (
    Key("width_deg_s", "float", 0.05, "Dead zone of the rate error: an axis adapts only while "
        "|omega_e| exceeds it.", "deg/s", 0.0, 10.0),
)


@kernel
def update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state):
    """One forward-Euler step of the law, in place (``settings = [width_rad_s]``); the FCC
    clips the weights' norms after it."""
    width = settings[0]
    n = W.shape[0]
    for j in range(3):
        if abs(e[j]) <= width:
            continue                              # inside the zone: the weights hold
        k = (epb[j] * gamma[j]) * -dt
        for i in range(n):
            W[i, j] = W[i, j] + beta[i] * k


class DeadZone(AdaptiveLaw):
    """MRAC's forward-Euler update, held on each axis whose rate error is inside the zone."""

    name = NAME
    parameters = PARAMETERS
    update = staticmethod(update)

    def configure(self) -> None:
        self.width_rad_s = math.radians(self.settings["width_deg_s"])  # the FCC works in rad/s

    def update_settings(self) -> tuple[float, ...]:
        return (self.width_rad_s,)


def equation(law, W, beta, z, e, gamma):
    """The same step as the law's equation with numpy, then the clip: the test oracle of
    :func:`update`."""
    W = np.asarray(W, dtype=float)
    e = np.asarray(e, dtype=float)
    a = law.p12 * np.asarray(z) + law.p22 * e
    adapting = np.abs(e) > law.width_rad_s
    W = W - law.dt * np.outer(beta, np.asarray(gamma) * a * adapting)
    norms = np.linalg.norm(W, axis=0)
    over = norms > law.weight_limit
    W[:, over] *= law.weight_limit / norms[over]
    return W


LAW = DeadZone
