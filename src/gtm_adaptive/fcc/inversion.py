"""Dynamic inversion on the nominal (undamaged) rate model (paper eq 23).

With the nominal model ``omega_dot = A1* omega + A2* sigma + B* delta`` linearised at the trim,
the surface command that yields the desired acceleration ``omega_dot_d`` is::

    delta = delta_trim + B*^-1 (omega_dot_d - A1* (omega - omega_trim) - A2* (sigma - sigma_trim))

``omega_trim`` is the trim's body rates: zero in straight and level flight, the steady rates of
a turn or a climb otherwise. Surfaces saturate at ``delta_max``.

The equation is the kernel :func:`inversion_output` (every product summed left to right in
IEEE double precision, no fused multiply-add, so the result is the same on every machine);
:class:`DynamicInversion` runs it on its own arrays.
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.jit import kernel


def trim_rates(model) -> np.ndarray:
    """The trim rates ``omega*`` (rad/s) of a nominal model: its ``omega_trim``, or zeros."""
    rates = getattr(model, "omega_trim", None)
    if rates is None:
        return np.zeros(3)
    return np.array(rates, dtype=float).reshape(3)


@kernel
def inversion_output(omega_dot_d, omega, sigma, a1, a2, b_inv, omega_trim, sigma_trim,
                     delta_trim, delta_max, x, delta, saturated):
    """The clipped command for the desired acceleration ``omega_dot_d`` (eq 23).

    Parameters
    ----------
    omega_dot_d : array, shape (3,)
        Desired angular acceleration (rad/s^2).
    omega, sigma : array, shape (3,) and (4,)
        Measured body rates and ``[alpha, beta, phi, throttle]``.
    a1, a2, b_inv : array, shape (3, 3), (3, 4), (3, 3)
        A1*, A2* and B*^-1 of the nominal model.
    omega_trim, sigma_trim, delta_trim : array
        The trim the model is linearised at.
    delta_max : array, shape (3,)
        Command limits (rad).
    x : array, shape (3,)
        Scratch: ``omega_dot_d - A1* (omega - omega_trim) - A2* (sigma - sigma_trim)``.
    delta, saturated : array, shape (3,)
        Outputs, written: the command clipped to ``[-delta_max, delta_max]`` (rad), and 1.0 on
        the axes at their limit, 0.0 elsewhere.

    Returns
    -------
    int
        The saturated axes as bits: 1 roll, 2 pitch, 4 yaw.
    """
    for i in range(3):
        rates = a1[i, 0] * (omega[0] - omega_trim[0])
        for j in range(1, 3):
            rates += a1[i, j] * (omega[j] - omega_trim[j])
        trim_state = a2[i, 0] * (sigma[0] - sigma_trim[0])
        for j in range(1, 4):
            trim_state += a2[i, j] * (sigma[j] - sigma_trim[j])
        x[i] = omega_dot_d[i] - (rates + trim_state)
    bits = 0
    for i in range(3):
        d = b_inv[i, 0] * x[0]
        for j in range(1, 3):
            d += b_inv[i, j] * x[j]
        d = d + delta_trim[i]
        limit = delta_max[i]
        if abs(d) >= limit:
            bits |= 1 << i
            saturated[i] = 1.0
            d = limit if d > 0.0 else -limit
        else:
            saturated[i] = 0.0
        delta[i] = d
    return bits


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
        Body rates at the trim (rad/s); zero (level flight) unless given.

    Attributes
    ----------
    a1, a2, b_inv, sigma_trim, delta_trim, delta_max, omega_trim : ndarray
        Parameters.
    delta : ndarray, shape (3,)
        Output: the (clipped) command.
    saturated : ndarray of bool, shape (3,)
        Output: which axes hit their limit this step; ``sat`` is it as a tuple.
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
        self.b = b
        self.b_inv = np.linalg.inv(b)
        self.sigma_trim = np.array(sigma_trim, dtype=float)
        self.delta_trim = np.array(delta_trim, dtype=float)
        self.delta_max = np.array(delta_max, dtype=float)
        self.omega_trim = np.zeros(3) if omega_trim is None else np.array(omega_trim, float)
        self.x = np.zeros(3)
        self.delta = self.delta_trim.copy()
        self.sat_flags = np.zeros(3)

    @property
    def saturated(self) -> np.ndarray:
        return self.sat_flags != 0.0

    @property
    def sat(self) -> tuple[bool, bool, bool]:
        return tuple(bool(s) for s in self.sat_flags)

    def output(self, omega_dot_d, omega, sigma) -> tuple[float, float, float]:
        """The clipped command for the desired acceleration ``omega_dot_d``."""
        inversion_output(np.asarray(omega_dot_d, dtype=float), np.asarray(omega, dtype=float),
                         np.asarray(sigma, dtype=float), self.a1, self.a2, self.b_inv,
                         self.omega_trim, self.sigma_trim, self.delta_trim, self.delta_max,
                         self.x, self.delta, self.sat_flags)
        return tuple(self.delta.tolist())
