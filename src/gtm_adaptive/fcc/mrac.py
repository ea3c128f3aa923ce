"""Model reference adaptive control with a neural-net basis (paper eqs 7, 10, 24).

The adaptive signal ``u_ad = W' beta(x)`` (one column of ``W`` per axis) compensates the
tracking error left by dynamic inversion on the nominal model. With the error vector
``e = [z, omega_e]`` (``z`` the PI integral) and ``A_c = [[0, I], [-K_i, -K_p]]``,
``b = [0; I]``, the law is ``W_dot = -Gamma beta e' P b`` with ``P A_c + A_c' P = -Q``. The axes
decouple: ``P`` is block-diagonal with the 2x2 blocks ``P_j`` of each axis, and column ``j`` of
``e' P b`` is ``P12_j z_j + P22_j omega_e_j``.

Integration: forward Euler over the step, ``W(k+1) = W(k) + dt W_dot(k)`` (``u_ad(k)`` uses
``W(k)``). An optional bound on each column's norm (a projection) keeps weights finite.

The weights are held as one flat tuple of plain floats, row by row (``W[i, j]`` at
``3 i + j``); sums run left to right over the basis index.
"""

from __future__ import annotations

import math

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
    weights : tuple of float, length 3 n_basis
        State: the weights, row-major; ``w`` is them as an ``(n_basis, 3)`` array.
    gamma : list of 3 float
        Parameter that the metrics tuner may change between windows.
    norms : tuple of 3 float
        Output of the last advance: Frobenius norm of each weight column; ``wnorm`` as an array.
    uad : tuple of 3 float
        Output: the adaptive signal (rad/s²); ``u_ad`` is it as an array.
    """

    def __init__(self, n_basis: int, p12, p22, gamma, dt: float, weight_limit: float) -> None:
        self.n_basis = int(n_basis)
        self.p12_t = tuple(np.asarray(p12, dtype=float).tolist())
        self.p22_t = tuple(np.asarray(p22, dtype=float).tolist())
        self.gamma = [float(g) for g in np.asarray(gamma, dtype=float)]
        self.dt = float(dt)
        self.weight_limit = float(weight_limit)
        self.weights = (0.0,) * (3 * self.n_basis)
        self.uad = (0.0, 0.0, 0.0)
        self.norms = (0.0, 0.0, 0.0)

    @property
    def w(self) -> np.ndarray:
        return np.array(self.weights).reshape(self.n_basis, 3)

    @property
    def wnorm(self) -> np.ndarray:
        return np.array(self.norms)

    @property
    def u_ad(self) -> np.ndarray:
        return np.array(self.uad)

    def reset(self) -> None:
        self.weights = (0.0,) * (3 * self.n_basis)
        self.uad = (0.0, 0.0, 0.0)
        self.norms = (0.0, 0.0, 0.0)

    def output(self, beta) -> tuple[float, float, float]:
        """``u_ad = W' beta`` for the current step."""
        w = self.weights
        beta = [float(b) for b in beta]
        self.uad = tuple(_column_dot(beta, w, j) for j in range(3))
        return self.uad

    def advance(self, beta, z, omega_e) -> None:
        """One Euler step of ``W_dot = -Gamma beta (P12 z + P22 omega_e)`` per axis."""
        mdt = -self.dt
        s = [((p12 * zj + p22 * ej) * g) * mdt
             for p12, zj, p22, ej, g in zip(self.p12_t, z, self.p22_t, omega_e, self.gamma)]
        w = list(self.weights)
        for i, b in enumerate(beta):
            for j in range(3):
                w[3 * i + j] += float(b) * s[j]
        self.weights = tuple(w)
        self.norms = tuple(math.sqrt(_column_dot([w[3 * i + j] for i in range(self.n_basis)], w, j))
                           for j in range(3))
        self.project()

    def project(self) -> None:
        """Scale each weight column whose norm exceeds ``weight_limit`` back onto the bound."""
        limit = self.weight_limit
        norms = list(self.norms)
        if not any(n > limit for n in norms):
            return
        w = list(self.weights)
        for j in range(3):
            if norms[j] > limit:
                f = limit / norms[j]
                for i in range(self.n_basis):
                    w[3 * i + j] *= f
                norms[j] = limit
        self.weights = tuple(w)
        self.norms = tuple(norms)


def _column_dot(v, w, j: int) -> float:
    """``sum_i v_i W[i, j]`` summed left to right (``w`` flat, row-major, 3 columns)."""
    s = v[0] * w[j]
    for i in range(1, len(v)):
        s += v[i] * w[3 * i + j]
    return s
