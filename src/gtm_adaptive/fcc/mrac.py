"""Model reference adaptive control with a neural-net basis (paper eqs 7, 10, 24).

The adaptive signal ``u_ad = W' beta(x)`` (one column of ``W`` per axis) compensates the
tracking error left by dynamic inversion on the nominal model. With the error vector
``e = [z, omega_e]`` (``z`` the PI integral) and ``A_c = [[0, I], [-K_i, -K_p]]``,
``b = [0; I]``, the law is ``W_dot = -Gamma beta e' P b`` with ``P A_c + A_c' P = -Q``. The axes
decouple: ``P`` is block-diagonal with the 2x2 blocks ``P_j`` of each axis, and column ``j`` of
``e' P b`` is ``P12_j z_j + P22_j omega_e_j``.

Integration: forward Euler over the step, ``W(k+1) = W(k) + dt W_dot(k)`` (``u_ad(k)`` uses
``W(k)``). An optional bound on each column's norm (a projection) keeps weights finite.
"""

from __future__ import annotations

import numpy as np


class MRAC:
    """Direct adaptive law, per-axis gains.

    Parameters
    ----------
    n_basis : int
        Length of the basis vector beta.
    p12, p22 : array_like, shape (3,)
        Off-diagonal and lower-right entries of each axis' Lyapunov matrix P_j.
    gamma : array_like, shape (3,)
        Adaptive gain per axis (0 turns adaptation off on that axis).
    dt : float
        Step (s).
    weight_limit : float
        Largest allowed Frobenius norm of each axis' weight column.

    Attributes
    ----------
    w : ndarray, shape (n_basis, 3)
        State: the weights.
    gamma : ndarray, shape (3,)
        Parameter that the metrics tuner may change between windows.
    u_ad : ndarray, shape (3,)
        Output: the adaptive signal (rad/s²).
    """

    def __init__(self, n_basis: int, p12, p22, gamma, dt: float, weight_limit: float) -> None:
        self.p12 = np.asarray(p12, dtype=float).copy()
        self.p22 = np.asarray(p22, dtype=float).copy()
        self.gamma = np.asarray(gamma, dtype=float).copy()
        self.dt = float(dt)
        self.weight_limit = float(weight_limit)
        self.w = np.zeros((n_basis, 3))
        self.u_ad = np.zeros(3)
        self._s = np.zeros(3)
        self._dw = np.zeros((n_basis, 3))
        self.wnorm = np.zeros(3)

    def reset(self) -> None:
        self.w[:] = 0.0
        self.u_ad[:] = 0.0
        self.wnorm[:] = 0.0

    def output(self, beta: np.ndarray) -> None:
        """``u_ad = W' beta`` for the current step."""
        np.dot(beta, self.w, out=self.u_ad)

    def advance(self, beta: np.ndarray, z: np.ndarray, omega_e: np.ndarray) -> None:
        """One Euler step of ``W_dot = -Gamma beta (P12 z + P22 omega_e)`` per axis."""
        s = self._s
        np.multiply(self.p12, z, out=s)
        s += self.p22 * omega_e
        s *= self.gamma
        s *= -self.dt
        np.multiply.outer(beta, s, out=self._dw)
        self.w += self._dw
        np.sqrt(np.einsum("ij,ij->j", self.w, self.w), out=self.wnorm)
        if np.any(self.wnorm > self.weight_limit):
            over = self.wnorm > self.weight_limit
            self.w[:, over] *= self.weight_limit / self.wnorm[over]
            self.wnorm[over] = self.weight_limit
