"""The flight-control computer: one small loop wiring its blocks (paper Fig 1).

Per step, with the rate command ``omega_c`` and the sensed ``omega``, ``sigma``::

    omega_e     = omega_m - omega                              (tracking error)
    u_e         = K_p omega_e + K_i z                          (PI, eq 21)
    u_ad        = W' beta(omega, sigma)                        (MRAC, eq 7)
    omega_dot_d = omega_m_dot + u_e - u_ad                     (eq 22)
    delta       = B*^-1 (omega_dot_d - A1* omega - A2* sigma)  (inversion, eq 23; with trim offsets)

then the states advance over the step: the reference model (exact for a held command), the PI
integral (Euler, held on saturated axes), the weights (Euler, eq 10) and the metrics tuner, which
at the end of each window sets the adaptive gain of its axis for the next window.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gtm_adaptive.fcc.basis import make_basis
from gtm_adaptive.fcc.inversion import DynamicInversion
from gtm_adaptive.fcc.mrac import MRAC
from gtm_adaptive.fcc.pi import PIController
from gtm_adaptive.fcc.reference_model import ReferenceModel

AXIS_INDEX = {"p": 0, "q": 1, "r": 2}


@dataclass(frozen=True)
class FCCParameters:
    """Everything the FCC needs, in radians and rad/s.

    Attributes
    ----------
    dt : float
        Step (s).
    reference_bandwidth : tuple of 3 float
        Reference-model bandwidths (rad/s).
    kp, ki : tuple of 3 float
        PI gains.
    lyapunov_q : tuple of 3 float
        ``Q_j = q_j I`` of each axis' Lyapunov equation.
    adaptation : str
        ``"off"``, ``"fixed"`` or ``"tuned"``.
    gamma : tuple of 3 float
        Fixed adaptive gains, or the tuned axes' initial gains.
    basis, basis_scale : str, float
        Basis choice and scale (see :mod:`gtm_adaptive.fcc.basis`).
    weight_limit : float
        Bound on each weight column's norm.
    tuned_axes : tuple of str
        Axes whose gain the metrics tuner sets (or, with fixed gains, whose margins it reports).
    gamma_apply_to : str
        ``"all"``: the axes not tuned follow the smallest tuned gain (one scalar Gamma, as in the
        paper's eq 10); ``"tuned"``: they keep their own gain.
    target_pm_deg, window_steps, gamma_min, gamma_max :
        Metrics-tuner settings.
    """

    dt: float
    reference_bandwidth: tuple[float, float, float]
    kp: tuple[float, float, float]
    ki: tuple[float, float, float]
    lyapunov_q: tuple[float, float, float]
    adaptation: str
    gamma: tuple[float, float, float]
    basis: str
    basis_scale: float
    weight_limit: float
    tuned_axes: tuple[str, ...]
    gamma_apply_to: str
    target_pm_deg: float
    window_steps: int
    gamma_min: float
    gamma_max: float


class FlightControlComputer:
    """Reference model, PI, dynamic inversion, MRAC and the metrics tuner, stepped together.

    Parameters
    ----------
    params : FCCParameters
    model : RateModel-like
        The nominal linear model with attributes ``A1``, ``A2``, ``B``, ``sigma_trim``,
        ``delta_trim_rad``.
    delta_max : array_like, shape (3,)
        Command limits (rad).

    Attributes
    ----------
    delta_cmd : ndarray, shape (3,)
        Output of the last step: surface command (rad).
    saturated : ndarray of bool, shape (3,)
        Output: axes whose command is at its limit.
    windows : list of (axis, record)
        Tuner windows that ended during the last step (usually empty).
    """

    def __init__(self, params: FCCParameters, model, delta_max) -> None:
        from gtm_adaptive import blsa

        self.params = params
        dt = params.dt
        self.ref = ReferenceModel(params.reference_bandwidth, dt)
        self.pi = PIController(params.kp, params.ki, dt)
        self.inversion = DynamicInversion(model.A1, model.A2, model.B, model.sigma_trim,
                                          model.delta_trim_rad, delta_max)
        self.basis = make_basis(params.basis, params.basis_scale, model.sigma_trim)
        p = [blsa.lyapunov_p(params.kp[j], params.ki[j], params.lyapunov_q[j]) for j in range(3)]
        self.p12 = np.array([pj[0, 1] for pj in p])
        self.p22 = np.array([pj[1, 1] for pj in p])
        gamma = np.zeros(3) if params.adaptation == "off" else np.array(params.gamma, float)
        self.adaptive = params.adaptation != "off"
        self.mrac = MRAC(self.basis.size, self.p12, self.p22, gamma, dt, params.weight_limit)
        self.tuners: list[tuple[str, int, object]] = []
        if self.adaptive and params.tuned_axes:
            from gtm_adaptive.fcc.tuner import FixedGain, MetricsTuner

            for axis in params.tuned_axes:
                j = AXIS_INDEX[axis]
                common = dict(kp=params.kp[j], ki=params.ki[j], p12=self.p12[j], p22=self.p22[j],
                              window_steps=params.window_steps, gamma_init=float(gamma[j]))
                if params.adaptation == "tuned":
                    tuner = MetricsTuner(target_pm_deg=params.target_pm_deg,
                                         gamma_min=params.gamma_min, gamma_max=params.gamma_max,
                                         **common)
                else:
                    tuner = FixedGain(**common)
                self.tuners.append((axis, j, tuner))
        tuned = {j for _, j, _ in self.tuners}
        self.followers = ([j for j in range(3) if j not in tuned]
                          if params.adaptation == "tuned" and params.gamma_apply_to == "all"
                          else [])
        self.omega_e = np.zeros(3)
        self.omega_dot_d = np.zeros(3)
        self.beta_sq = 0.0
        self.windows: list[tuple[str, object]] = []
        self.delta_cmd = self.inversion.delta
        self.saturated = self.inversion.saturated

    def reset(self) -> None:
        self.ref.reset()
        self.pi.reset()
        self.mrac.reset()
        self.mrac.gamma[:] = 0.0 if not self.adaptive else self.params.gamma
        for _, _, tuner in self.tuners:
            tuner.reset()

    def step(self, omega_c: np.ndarray, omega: np.ndarray, sigma: np.ndarray,
             fcc_row: np.ndarray, adaptive_row: np.ndarray) -> np.ndarray:
        """Compute this step's surface command and advance the FCC's states over the step.

        The step's signals are written into ``fcc_row`` and ``adaptive_row`` (layouts of
        ``flightdata.FCC`` and ``flightdata.ADAPTIVE``; the delayed command, columns 18:21 of
        the FCC row, is the caller's). The gain written is the one in effect during the step.
        """
        ref, pi, mrac, inv = self.ref, self.pi, self.mrac, self.inversion
        # outputs of the current step
        np.subtract(ref.omega_m, omega, out=self.omega_e)
        fcc_row[0:3] = omega_c
        fcc_row[3:6] = ref.omega_m
        fcc_row[6:9] = self.omega_e
        ref.output(omega_c)
        pi.output(self.omega_e)
        beta = self.basis.beta
        self.beta_sq = self.basis.output(omega, sigma)
        mrac.output(beta)
        d = self.omega_dot_d
        np.add(ref.omega_m_dot, pi.u_e, out=d)
        d -= mrac.u_ad
        inv.output(d, omega, sigma)
        fcc_row[9:12] = pi.u_e
        fcc_row[12:15] = mrac.u_ad
        fcc_row[15:18] = inv.delta
        adaptive_row[0:3] = mrac.gamma
        adaptive_row[3:6] = mrac.wnorm
        adaptive_row[6] = self.beta_sq
        # states over the step (the adaptive law uses this step's z before it advances)
        if self.adaptive:
            mrac.advance(beta, pi.z, self.omega_e)
        pi.advance(self.omega_e, inv.saturated)
        ref.advance(omega_c)
        windows = self.windows
        if windows:
            windows.clear()
        for axis, j, tuner in self.tuners:
            if tuner.update(self.beta_sq):
                mrac.gamma[j] = tuner.gamma
                windows.append((axis, tuner.last))
        if windows and self.followers:
            g = min(tuner.gamma for _, _, tuner in self.tuners)
            for j in self.followers:
                mrac.gamma[j] = g
        return inv.delta
