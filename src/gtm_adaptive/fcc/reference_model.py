"""First-order reference model of the rate command (paper eq 20).

Per axis ``i``: ``d(omega_m)/dt = w_i (omega_c - omega_m)``, i.e. ``A_m = -diag(w)`` and
``B_m = -A_m`` so that ``omega_m`` follows ``omega_c`` with unit DC gain.

The equations are the kernels :func:`reference_output` and :func:`reference_advance`
(:mod:`gtm_adaptive.jit`): the FCC's compiled step calls them, and :class:`ReferenceModel` runs
them on its own arrays.
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.jit import kernel


@kernel
def reference_output(omega_c, m, bandwidth, m_dot):
    """Output of eq 20 for the current step: ``m_dot = w (omega_c - omega_m)``.

    Parameters
    ----------
    omega_c : array, shape (3,)
        The command (rad/s).
    m : array, shape (3,)
        State: the reference rate ``omega_m`` (rad/s).
    bandwidth : array, shape (3,)
        ``w`` (rad/s).
    m_dot : array, shape (3,)
        Output, written: the reference acceleration (rad/s^2).
    """
    for j in range(3):
        m_dot[j] = (omega_c[j] - m[j]) * bandwidth[j]


@kernel
def reference_advance(omega_c, m, decay):
    """The state one step on, exact for the command held over the step:
    ``omega_m(k+1) = omega_c + (omega_m(k) - omega_c) exp(-w dt)`` (``decay = exp(-w dt)``)."""
    for j in range(3):
        m[j] = (m[j] - omega_c[j]) * decay[j] + omega_c[j]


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
    bandwidth, decay : ndarray, shape (3,)
        Parameters: ``w`` and ``exp(-w dt)``.
    m : ndarray, shape (3,)
        State: reference rate at the current step (rad/s).
    m_dot : ndarray, shape (3,)
        Output: reference acceleration at the current step (rad/s²).
    omega_m, omega_m_dot : ndarray, shape (3,)
        ``m`` and ``m_dot`` (copies).
    """

    def __init__(self, bandwidth_rad_s, dt: float) -> None:
        bw = np.array(bandwidth_rad_s, dtype=float)
        if bw.shape != (3,) or np.any(bw <= 0):
            raise ValueError("reference model bandwidths must be three positive numbers")
        self.bandwidth = bw
        self.decay = np.exp(-bw * dt)
        self.m = np.zeros(3)
        self.m_dot = np.zeros(3)

    @property
    def omega_m(self) -> np.ndarray:
        return self.m.copy()

    @property
    def omega_m_dot(self) -> np.ndarray:
        return self.m_dot.copy()

    def reset(self, omega0=None) -> None:
        """Start at ``omega0`` (default zero)."""
        self.m[:] = 0.0 if omega0 is None else np.asarray(omega0, dtype=float)
        self.m_dot[:] = 0.0

    def output(self, omega_c) -> tuple[float, float, float]:
        """``m_dot = w (omega_c - omega_m)`` for the current step's command."""
        reference_output(np.asarray(omega_c, dtype=float), self.m, self.bandwidth, self.m_dot)
        return tuple(self.m_dot.tolist())

    def advance(self, omega_c) -> None:
        """Move the state to the next step, the command held over the step."""
        reference_advance(np.asarray(omega_c, dtype=float), self.m, self.decay)
