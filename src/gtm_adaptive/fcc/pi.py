"""Proportional-integral rate feedback with windup protection (paper eq 21).

``u_e = K_p omega_e + K_i z`` with ``z = integral of omega_e``. The integrator of an axis holds
its value while that axis' control surface is saturated. The integral ``z`` is also the first half
of the adaptive law's error vector ``e = [z, omega_e]`` (eq 24).
"""

from __future__ import annotations

import numpy as np


class PIController:
    """Diagonal PI controller on the rate tracking error.

    Parameters
    ----------
    kp, ki : array_like, shape (3,)
        Proportional (1/s) and integral (1/s²) gains per axis; the default design is
        ``kp = 2 zeta w_n`` and ``ki = w_n**2``.
    dt : float
        Step (s); the integrator is forward Euler.

    Attributes
    ----------
    z : ndarray, shape (3,)
        State: integral of the tracking error (rad).
    u_e : ndarray, shape (3,)
        Output: the PI acceleration command (rad/s²).
    """

    def __init__(self, kp, ki, dt: float) -> None:
        self.kp = np.asarray(kp, dtype=float).copy()
        self.ki = np.asarray(ki, dtype=float).copy()
        if self.kp.shape != (3,) or self.ki.shape != (3,):
            raise ValueError("PI gains must be three numbers each")
        self.dt = float(dt)
        self.z = np.zeros(3)
        self.u_e = np.zeros(3)
        self._dz = np.zeros(3)

    def reset(self) -> None:
        self.z[:] = 0.0
        self.u_e[:] = 0.0

    def output(self, omega_e: np.ndarray) -> None:
        """``u_e = kp * omega_e + ki * z`` for the current step."""
        np.multiply(self.kp, omega_e, out=self.u_e)
        np.multiply(self.ki, self.z, out=self._dz)
        self.u_e += self._dz

    def advance(self, omega_e: np.ndarray, saturated: np.ndarray) -> None:
        """Integrate the error over the step, except on saturated axes (anti-windup)."""
        np.multiply(omega_e, self.dt, out=self._dz)
        self._dz[saturated] = 0.0
        self.z += self._dz
