"""The per-axis constants of the adaptive loop: PI gains and the Lyapunov matrix (eqs 21, 24, 11).

Each axis ``j`` has the error dynamics ``e_j' = A_c,j e_j + b (u_ad,j - Delta_j)`` with
``e_j = [z_j, omega_e,j]``, ``A_c,j = [[0, 1], [-k_i,j, -k_p,j]]``, ``b = [0, 1]'``, and the
adaptive law uses ``P_j`` of ``P_j A_c,j + A_c,j' P_j = -q_j I``: its entries ``P12`` and ``P22``
weigh the integral and the error in ``e' P b = P12 z + P22 omega_e``. The flight-control
computer, the metrics tuner, the BLSA and three-axis analyses and the reports all take these
numbers from one :class:`LoopConstants`.
"""

from __future__ import annotations

from dataclasses import dataclass

from gtm_adaptive.blsa import lyapunov_p

AXES = ("p", "q", "r")


@dataclass(frozen=True)
class AxisLoop:
    """One axis' loop constants.

    Attributes
    ----------
    kp, ki : float
        PI gains (1/s, 1/s^2).
    q : float
        Lyapunov weight, ``Q = q I``.
    p11, p12, p22 : float
        Entries of ``P``.
    """

    kp: float
    ki: float
    q: float
    p11: float
    p12: float
    p22: float

    @classmethod
    def from_gains(cls, kp: float, ki: float, q: float = 1.0) -> AxisLoop:
        """Solve the Lyapunov equation for the gains (checked positive by ``lyapunov_p``)."""
        p = lyapunov_p(kp, ki, q)
        return cls(float(kp), float(ki), float(q), float(p[0, 0]), float(p[0, 1]),
                   float(p[1, 1]))

    @property
    def gains(self) -> tuple[float, float, float, float]:
        """``(kp, ki, p12, p22)``, the arguments of the :mod:`gtm_adaptive.blsa` functions."""
        return self.kp, self.ki, self.p12, self.p22


@dataclass(frozen=True)
class LoopConstants:
    """The three axes' loop constants, [p, q, r].

    Index it by axis name or number: ``loops["q"].p12``, ``loops[1].kp``.
    """

    p: AxisLoop
    q: AxisLoop
    r: AxisLoop

    @classmethod
    def from_gains(cls, kp, ki, lyapunov_q=(1.0, 1.0, 1.0)) -> LoopConstants:
        """From three PI gain pairs and Lyapunov weights."""
        return cls(*(AxisLoop.from_gains(kp[j], ki[j], lyapunov_q[j]) for j in range(3)))

    @classmethod
    def from_controller(cls, controller) -> LoopConstants:
        """From a scenario's ``[controller]`` table (``kp``, ``ki``, ``lyapunov_q``)."""
        return cls.from_gains(controller.kp, controller.ki, controller.lyapunov_q)

    def __getitem__(self, axis: str | int) -> AxisLoop:
        return getattr(self, axis if isinstance(axis, str) else AXES[axis])

    def __iter__(self):
        return iter((self.p, self.q, self.r))

    def column(self, name: str) -> tuple[float, float, float]:
        """One constant on every axis, e.g. ``column("p12")``."""
        return tuple(getattr(a, name) for a in self)

    def keywords(self) -> dict[str, list[float]]:
        """``kp``, ``ki``, ``p12``, ``p22`` per axis as keyword lists (for :mod:`gtm_adaptive.mimo`)."""
        return {k: list(self.column(k)) for k in ("kp", "ki", "p12", "p22")}
