"""First-order reference model of the rate command (paper eq 20).

Per axis ``i``: ``d(omega_m)/dt = w_i (omega_c - omega_m)``, i.e. ``A_m = -diag(w)`` and
``B_m = -A_m`` so that ``omega_m`` follows ``omega_c`` with unit DC gain.

The state and signals are plain Python floats, one per axis (the FCC's hot path works on three
floats, not on arrays); the array attributes are views for inspection.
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
    bandwidth, decay : tuple of 3 float
        Parameters: ``w`` and ``exp(-w dt)``.
    m : tuple of 3 float
        State: reference rate at the current step (rad/s).
    m_dot : tuple of 3 float
        Output: reference acceleration at the current step (rad/s²).
    omega_m, omega_m_dot : ndarray, shape (3,)
        ``m`` and ``m_dot`` as arrays (copies).
    """

    def __init__(self, bandwidth_rad_s, dt: float) -> None:
        bw = np.asarray(bandwidth_rad_s, dtype=float).copy()
        if bw.shape != (3,) or np.any(bw <= 0):
            raise ValueError("reference model bandwidths must be three positive numbers")
        self.bandwidth = tuple(bw.tolist())
        self.decay = tuple(np.exp(-bw * dt).tolist())
        self.m = (0.0, 0.0, 0.0)
        self.m_dot = (0.0, 0.0, 0.0)

    @property
    def omega_m(self) -> np.ndarray:
        return np.array(self.m)

    @property
    def omega_m_dot(self) -> np.ndarray:
        return np.array(self.m_dot)

    def reset(self, omega0=None) -> None:
        """Start at ``omega0`` (default zero)."""
        self.m = (0.0, 0.0, 0.0) if omega0 is None else tuple(float(x) for x in omega0)
        self.m_dot = (0.0, 0.0, 0.0)

    def output(self, omega_c) -> tuple[float, float, float]:
        """``m_dot = w (omega_c - omega_m)`` for the current step's command."""
        self.m_dot = tuple((c - m) * w for c, m, w in zip(omega_c, self.m, self.bandwidth))
        return self.m_dot

    def advance(self, omega_c) -> None:
        """Move the state to the next step, the command held over the step."""
        # omega_m(k+1) = omega_c + (omega_m(k) - omega_c) * exp(-w dt)
        self.m = tuple((m - c) * d + c for m, c, d in zip(self.m, omega_c, self.decay))
