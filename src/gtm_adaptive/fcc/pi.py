"""Proportional-integral rate feedback with windup protection (paper eq 21).

``u_e = K_p omega_e + K_i z`` with ``z = integral of omega_e``. The integrator of an axis holds
its value while that axis' control surface is saturated. The integral ``z`` is also the first half
of the adaptive law's error vector ``e = [z, omega_e]`` (eq 24).

The equations are the kernels :func:`pi_output` and :func:`pi_advance`; :class:`PIController`
runs them on its own arrays.
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.jit import kernel


@kernel
def pi_output(omega_e, z, kp, ki, u_e):
    """``u_e = kp omega_e + ki z`` for the current step (``u_e`` written)."""
    for j in range(3):
        u_e[j] = kp[j] * omega_e[j] + ki[j] * z[j]


@kernel
def pi_advance(omega_e, saturated, dt, z):
    """Integrate the error over the step (forward Euler), except on the axes whose surface is
    saturated (``saturated[j]`` nonzero): anti-windup."""
    for j in range(3):
        if not saturated[j]:
            z[j] = z[j] + omega_e[j] * dt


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
    kp, ki : ndarray, shape (3,)
        Parameters: the gains.
    z : ndarray, shape (3,)
        State: integral of the tracking error (rad); ``state`` is it as a tuple.
    ue : ndarray, shape (3,)
        Output: the PI acceleration command (rad/s²); ``u_e`` is a copy.
    """

    def __init__(self, kp, ki, dt: float) -> None:
        kp = np.array(kp, dtype=float)
        ki = np.array(ki, dtype=float)
        if kp.shape != (3,) or ki.shape != (3,):
            raise ValueError("PI gains must be three numbers each")
        self.kp = kp
        self.ki = ki
        self.dt = float(dt)
        self.z = np.zeros(3)
        self.ue = np.zeros(3)

    @property
    def state(self) -> tuple[float, float, float]:
        return tuple(self.z.tolist())

    @property
    def u_e(self) -> np.ndarray:
        return self.ue.copy()

    def reset(self) -> None:
        self.z[:] = 0.0
        self.ue[:] = 0.0

    def output(self, omega_e) -> tuple[float, float, float]:
        """``u_e = kp * omega_e + ki * z`` for the current step."""
        pi_output(np.asarray(omega_e, dtype=float), self.z, self.kp, self.ki, self.ue)
        return tuple(self.ue.tolist())

    def advance(self, omega_e, saturated) -> None:
        """Integrate the error over the step, except on saturated axes (anti-windup)."""
        pi_advance(np.asarray(omega_e, dtype=float), np.asarray(saturated, dtype=bool), self.dt,
                   self.z)
