"""Proportional-integral rate feedback with windup protection (paper eq 21).

``u_e = K_p omega_e + K_i z`` with ``z = integral of omega_e``. The integrator of an axis holds
its value while that axis' control surface is saturated. The integral ``z`` is also the first half
of the adaptive law's error vector ``e = [z, omega_e]`` (eq 24).

State and signals are plain Python floats, one per axis; the array attributes are copies for
inspection.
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
    kp_t, ki_t : tuple of 3 float
        Parameters: the gains (``kp``, ``ki`` are them as arrays).
    state : tuple of 3 float
        State: integral of the tracking error (rad); ``z`` is it as an array.
    ue : tuple of 3 float
        Output: the PI acceleration command (rad/s²); ``u_e`` is it as an array.
    """

    def __init__(self, kp, ki, dt: float) -> None:
        kp = np.asarray(kp, dtype=float)
        ki = np.asarray(ki, dtype=float)
        if kp.shape != (3,) or ki.shape != (3,):
            raise ValueError("PI gains must be three numbers each")
        self.kp_t = tuple(kp.tolist())
        self.ki_t = tuple(ki.tolist())
        self.dt = float(dt)
        self.state = (0.0, 0.0, 0.0)
        self.ue = (0.0, 0.0, 0.0)

    @property
    def kp(self) -> np.ndarray:
        return np.array(self.kp_t)

    @property
    def ki(self) -> np.ndarray:
        return np.array(self.ki_t)

    @property
    def z(self) -> np.ndarray:
        return np.array(self.state)

    @property
    def u_e(self) -> np.ndarray:
        return np.array(self.ue)

    def reset(self) -> None:
        self.state = (0.0, 0.0, 0.0)
        self.ue = (0.0, 0.0, 0.0)

    def output(self, omega_e) -> tuple[float, float, float]:
        """``u_e = kp * omega_e + ki * z`` for the current step."""
        self.ue = tuple(kp * e + ki * z
                        for kp, e, ki, z in zip(self.kp_t, omega_e, self.ki_t, self.state))
        return self.ue

    def advance(self, omega_e, saturated) -> None:
        """Integrate the error over the step, except on saturated axes (anti-windup)."""
        dt = self.dt
        self.state = tuple(z if s else z + e * dt
                           for z, e, s in zip(self.state, omega_e, saturated))
