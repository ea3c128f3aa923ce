"""Dynamic inversion on the nominal (undamaged) rate model (paper eq 23).

With the nominal model ``omega_dot = A1* omega + A2* sigma + B* delta`` linearised at the trim,
the surface command that yields the desired acceleration ``omega_dot_d`` is::

    delta = delta_trim + B*^-1 (omega_dot_d - A1* (omega - omega_trim) - A2* (sigma - sigma_trim))

``omega_trim`` is zero (straight and level trim). Surfaces saturate at ``delta_max``.
"""

from __future__ import annotations

import numpy as np


class DynamicInversion:
    """Maps a desired angular acceleration to surface commands [delta_a, delta_e, delta_r] (rad).

    Parameters
    ----------
    a1 : ndarray, shape (3, 3)
        Nominal rate-to-acceleration matrix A1* (1/s).
    a2 : ndarray, shape (3, 4)
        Nominal trim-state matrix A2* for sigma = [alpha, beta, phi, throttle].
    b : ndarray, shape (3, 3)
        Nominal control matrix B* (rad/s² per rad of command); must be invertible.
    sigma_trim : ndarray, shape (4,)
        sigma at the trim.
    delta_trim : ndarray, shape (3,)
        Surface commands at the trim (rad).
    delta_max : ndarray, shape (3,)
        Command limits (rad); the output is clipped to ``[-delta_max, delta_max]``.

    Attributes
    ----------
    delta : ndarray, shape (3,)
        Output: the (clipped) command.
    saturated : ndarray of bool, shape (3,)
        Output: which axes hit their limit this step.
    """

    def __init__(self, a1, a2, b, sigma_trim, delta_trim, delta_max) -> None:
        self.a1 = np.array(a1, dtype=float)
        self.a2 = np.array(a2, dtype=float)
        b = np.array(b, dtype=float)
        if self.a1.shape != (3, 3) or self.a2.shape != (3, 4) or b.shape != (3, 3):
            raise ValueError("nominal model must have A1 3x3, A2 3x4, B 3x3")
        if np.linalg.cond(b) > 1e8:
            raise ValueError("nominal control matrix B* is singular: cannot invert")
        self.b_inv = np.linalg.inv(b)
        self.sigma_trim = np.array(sigma_trim, dtype=float)
        self.delta_trim = np.array(delta_trim, dtype=float)
        self.delta_max = np.array(delta_max, dtype=float)
        self.delta = self.delta_trim.copy()
        self.saturated = np.zeros(3, dtype=bool)
        self._acc = np.zeros(3)
        self._dsig = np.zeros(4)

    def output(self, omega_dot_d: np.ndarray, omega: np.ndarray, sigma: np.ndarray) -> None:
        acc = self._acc
        np.dot(self.a1, omega, out=acc)
        np.subtract(sigma, self.sigma_trim, out=self._dsig)
        acc += self.a2 @ self._dsig
        np.subtract(omega_dot_d, acc, out=acc)
        np.dot(self.b_inv, acc, out=self.delta)
        self.delta += self.delta_trim
        np.greater_equal(np.abs(self.delta), self.delta_max, out=self.saturated)
        np.clip(self.delta, -self.delta_max, self.delta_max, out=self.delta)
