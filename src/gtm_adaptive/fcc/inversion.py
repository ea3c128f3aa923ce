"""Dynamic inversion on the nominal (undamaged) rate model (paper eq 23).

With the nominal model ``omega_dot = A1* omega + A2* sigma + B* delta`` linearised at the trim,
the surface command that yields the desired acceleration ``omega_dot_d`` is::

    delta = delta_trim + B*^-1 (omega_dot_d - A1* (omega - omega_trim) - A2* (sigma - sigma_trim))

``omega_trim`` is zero in straight flight and the turn's rates in a turning trim. Surfaces
saturate at ``delta_max``.

The matrices are held as rows of plain floats and every product is summed left to right in
IEEE double precision (no fused multiply-add), so the result is the same on every machine.
"""

from __future__ import annotations

import numpy as np


def trim_rates(model) -> tuple[float, float, float]:
    """The trim rates ``omega*`` (rad/s) of a nominal model: its ``omega_trim``, or zeros."""
    rates = getattr(model, "omega_trim", None)
    if rates is None:
        return (0.0, 0.0, 0.0)
    p, q, r = (float(v) for v in np.asarray(rates, dtype=float).reshape(3))
    return (p, q, r)


def _rows(m: np.ndarray) -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(row) for row in m.tolist())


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
    omega_trim : ndarray, shape (3,), optional
        Body rates at the trim (rad/s); default zero.

    Attributes
    ----------
    a1_rows, a2_rows, b_inv_rows : tuple of tuples of float
        Parameters: A1*, A2* and B*^-1 by rows.
    sigma_trim_t, delta_trim_t, delta_max_t, omega_trim_t : tuple of float
        Parameters: the trim and the limits.
    out : tuple of 3 float
        Output: the (clipped) command; ``delta`` is it as an array.
    sat : tuple of 3 bool
        Output: which axes hit their limit this step; ``saturated`` is it as an array.
    """

    def __init__(self, a1, a2, b, sigma_trim, delta_trim, delta_max, omega_trim=None) -> None:
        a1 = np.array(a1, dtype=float)
        a2 = np.array(a2, dtype=float)
        b = np.array(b, dtype=float)
        if a1.shape != (3, 3) or a2.shape != (3, 4) or b.shape != (3, 3):
            raise ValueError("nominal model must have A1 3x3, A2 3x4, B 3x3")
        if np.linalg.cond(b) > 1e8:
            raise ValueError("nominal control matrix B* is singular: cannot invert")
        self.a1 = a1
        self.a2 = a2
        self.b_inv = np.linalg.inv(b)
        self.a1_rows = _rows(self.a1)
        self.a2_rows = _rows(self.a2)
        self.b_inv_rows = _rows(self.b_inv)
        self.sigma_trim_t = tuple(np.array(sigma_trim, dtype=float).tolist())
        self.delta_trim_t = tuple(np.array(delta_trim, dtype=float).tolist())
        self.delta_max_t = tuple(np.array(delta_max, dtype=float).tolist())
        self.omega_trim_t = ((0.0, 0.0, 0.0) if omega_trim is None
                             else tuple(np.array(omega_trim, dtype=float).reshape(3).tolist()))
        self.out = self.delta_trim_t
        self.sat = (False, False, False)

    @property
    def sigma_trim(self) -> np.ndarray:
        return np.array(self.sigma_trim_t)

    @property
    def delta_trim(self) -> np.ndarray:
        return np.array(self.delta_trim_t)

    @property
    def delta_max(self) -> np.ndarray:
        return np.array(self.delta_max_t)

    @property
    def delta(self) -> np.ndarray:
        return np.array(self.out)

    @property
    def saturated(self) -> np.ndarray:
        return np.array(self.sat, dtype=bool)

    def output(self, omega_dot_d, omega, sigma) -> tuple[float, float, float]:
        """The clipped command for the desired acceleration ``omega_dot_d``."""
        omega = [float(x) - t for x, t in zip(omega, self.omega_trim_t)]
        dsig = [float(s) - t for s, t in zip(sigma, self.sigma_trim_t)]
        x = [float(d) - (_dot(a1, omega) + _dot(a2, dsig))
             for d, a1, a2 in zip(omega_dot_d, self.a1_rows, self.a2_rows)]
        delta = [_dot(bi, x) + d0 for bi, d0 in zip(self.b_inv_rows, self.delta_trim_t)]
        self.sat = tuple(abs(d) >= m for d, m in zip(delta, self.delta_max_t))
        self.out = tuple(min(max(d, -m), m) for d, m in zip(delta, self.delta_max_t))
        return self.out


def _dot(a, b) -> float:
    """``sum(a_i b_i)`` summed left to right."""
    s = a[0] * b[0]
    for x, y in zip(a[1:], b[1:]):
        s += x * y
    return s
