"""First-order reference model of the rate command (paper eq 20).

Per axis ``i``: ``d(omega_m)/dt = w_i (omega_c - omega_m)``, i.e. ``A_m = -diag(w)`` and
``B_m = -A_m`` so that ``omega_m`` follows ``omega_c`` with unit DC gain.
"""

from __future__ import annotations

import numpy as np


class ReferenceModel:
    """Filters the rate command ``omega_c`` into the reference rate ``omega_m``.

    Discretised exactly for a command held over the step (zero-order hold), so the model's
    bandwidth does not depend on the step.

    Parameters
    ----------
    bandwidth_rad_s : array_like, shape (3,)
        ``w`` of roll, pitch and yaw (rad/s); the paper's transport values are 3.5, 2.5, 2.0.
    dt : float
        Step (s).

    Attributes
    ----------
    omega_m : ndarray, shape (3,)
        State: reference rate at the current step (rad/s).
    omega_m_dot : ndarray, shape (3,)
        Output: reference acceleration at the current step (rad/s²).
    """

    def __init__(self, bandwidth_rad_s, dt: float) -> None:
        self.bandwidth = np.asarray(bandwidth_rad_s, dtype=float).copy()
        if self.bandwidth.shape != (3,) or np.any(self.bandwidth <= 0):
            raise ValueError("reference model bandwidths must be three positive numbers")
        self._decay = np.exp(-self.bandwidth * dt)
        self.omega_m = np.zeros(3)
        self.omega_m_dot = np.zeros(3)

    def reset(self, omega0=None) -> None:
        """Start at ``omega0`` (default zero)."""
        self.omega_m[:] = 0.0 if omega0 is None else omega0
        self.omega_m_dot[:] = 0.0

    def output(self, omega_c: np.ndarray) -> None:
        """Compute ``omega_m_dot`` for the current step's command."""
        np.subtract(omega_c, self.omega_m, out=self.omega_m_dot)
        self.omega_m_dot *= self.bandwidth

    def advance(self, omega_c: np.ndarray) -> None:
        """Move the state to the next step, the command held over the step."""
        # omega_m(k+1) = omega_c + (omega_m(k) - omega_c) * exp(-w dt)
        self.omega_m -= omega_c
        self.omega_m *= self._decay
        self.omega_m += omega_c
