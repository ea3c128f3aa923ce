"""The flight-control computer: one small loop wiring its blocks (paper Fig 1).

Per step, with the rate command ``omega_c`` and the sensed ``omega``, ``sigma``::

    omega_e     = omega_m - omega                              (tracking error)
    u_e         = K_p omega_e + K_i z                          (PI, eq 21)
    u_ad        = W' beta(omega, sigma)                        (MRAC, eq 7)
    omega_dot_d = omega_m_dot + u_e - u_ad                     (eq 22)
    delta       = B*^-1 (omega_dot_d - A1* omega - A2* sigma)  (inversion, eq 23; with trim offsets)

with every rate a deviation from the trim rates ``omega* = model.omega_trim`` (zero in straight
flight, those of the turn in a turning trim): ``omega`` above is the sensed rate minus ``omega*``,
so the reference model follows ``omega_c`` as a change of rate from the trim (the command the
aircraft flies is ``omega_c + omega*``), the inversion works on ``omega - omega*`` and the basis
takes the rates as deviations; the logged command and reference are ``omega_c + omega*`` and
``omega_m + omega*``. Then the states advance over the step: the reference model (exact for a held command), the PI
integral (Euler, held on saturated axes), the weights (the adaptive law of ``adaptation.law``,
:mod:`gtm_adaptive.fcc.laws`; MRAC's eq 10 by default) and the metrics tuner, which at the end of
each window sets the adaptive gain of its axis for the next window.

The FCC is three axes of a few dozen multiply-adds: :meth:`FlightControlComputer.compute` does
them on plain Python floats, one fused pass over the blocks' parameters and states (the blocks
keep them, and their own ``output``/``advance`` methods compute the same equations one block at
a time); the law's weight update is its own fused function, called once per step. Every sum runs
left to right in IEEE double precision, so a flight is reproduced bit for bit on any machine.

This is one :class:`~gtm_adaptive.fcc.controller.Controller`; an FCC of another structure (an L1
adaptive controller) is another class with the same interface.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gtm_adaptive.fcc.basis import make_basis
from gtm_adaptive.fcc.controller import (
    OUT_ADAPTIVE,
    OUT_BETA_SQ,
    OUT_COMMAND,
    OUT_ERROR,
    OUT_FCC,
    OUTPUT_SIZE,
)
from gtm_adaptive.fcc.inversion import DynamicInversion, trim_rates
from gtm_adaptive.fcc.laws import law_module
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.pi import PIController
from gtm_adaptive.fcc.reference_model import ReferenceModel
from gtm_adaptive.fcc.tuner import make_tuners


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
    basis, basis_scale, basis_state_scale : str, float, float
        Basis choice, scale and weight of its state neurons (see :mod:`gtm_adaptive.fcc.basis`).
    weight_limit : float
        Bound on each weight column's norm.
    tuned_axes : tuple of str
        Axes whose gain the metrics tuner sets (or, with fixed gains, whose margins it reports).
    gamma_apply_to : str
        ``"all"``: the axes not tuned follow the smallest tuned gain (one scalar Gamma, as in the
        paper's eq 10); ``"tuned"``: they keep their own gain.
    target_pm_deg, window_steps, gamma_min, gamma_max :
        Metrics-tuner settings.
    law : str
        The adaptive law (a name of :data:`gtm_adaptive.fcc.laws.LAWS`).
    law_settings : tuple of (name, value)
        The law's own scenario keys.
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
    basis_state_scale: float = 1.0
    law: str = "mrac"
    law_settings: tuple[tuple[str, float], ...] = ()


class FlightControlComputer:
    """Reference model, PI, dynamic inversion, MRAC and the metrics tuner, stepped together.

    Parameters
    ----------
    params : FCCParameters
    model : RateModel-like
        The nominal linear model with attributes ``A1``, ``A2``, ``B``, ``sigma_trim``,
        ``delta_trim_rad`` and ``omega_trim`` (taken as zero if it has none).
    delta_max : array_like, shape (3,)
        Command limits (rad).

    Attributes
    ----------
    out : tuple of float
        Output of the last step, :data:`OUTPUT_SIZE` floats: the first 18 columns of the
        ``flightdata.FCC`` row (command, reference, error, u_e, u_ad, surface command), then the
        ``flightdata.ADAPTIVE`` row (gains, weight norms, beta'beta).
    sat : tuple of 3 bool
        Output: axes whose command is at its limit.
    delta_cmd, saturated, omega_e : ndarray, shape (3,)
        The last step's surface command, saturation flags and tracking error as arrays.
    beta_sq : float
        The last step's ``beta' beta``.
    windows : list of (axis, record)
        Tuner windows that ended during the last step (usually empty).
    """

    def __init__(self, params: FCCParameters, model, delta_max) -> None:
        self.params = params
        dt = params.dt
        self.ref = ReferenceModel(params.reference_bandwidth, dt)
        self.pi = PIController(params.kp, params.ki, dt)
        self.omega_trim = trim_rates(model)
        self.inversion = DynamicInversion(model.A1, model.A2, model.B, model.sigma_trim,
                                          model.delta_trim_rad, delta_max, self.omega_trim)
        self.basis = make_basis(params.basis, params.basis_scale, model.sigma_trim,
                                params.basis_state_scale)
        self.loops = loops = LoopConstants.from_gains(params.kp, params.ki, params.lyapunov_q)
        self.p12 = np.array(loops.column("p12"))
        self.p22 = np.array(loops.column("p22"))
        gamma = np.zeros(3) if params.adaptation == "off" else np.array(params.gamma, float)
        self.adaptive = params.adaptation != "off"
        law_class = law_module(params.law).LAW
        self.law = law_class(self.basis.size, loops, gamma, dt, params.weight_limit,
                             dict(params.law_settings))
        self.tuners, self.followers = make_tuners(params, self.law.analysis,
                                                  lambda j: gamma[j])
        self.windows: list[tuple[str, object]] = []
        self.out: tuple[float, ...] = (0.0,) * OUTPUT_SIZE
        self.sat = (False, False, False)
        self._constants()

    def _constants(self) -> None:
        """The blocks' parameters as flat tuples of floats, in the order :meth:`compute` uses."""
        ref, pi, inv, basis = self.ref, self.pi, self.inversion, self.basis
        self._c_ref = ref.bandwidth + ref.decay
        self._c_pi = pi.kp_t + pi.ki_t + (pi.dt,)
        self._c_basis = (basis.scale, basis.scale * basis.state_scale) + basis.angles_trim
        self._c_inv = (sum(inv.a1_rows, ()) + sum(inv.a2_rows, ()) + sum(inv.b_inv_rows, ())
                       + inv.sigma_trim_t + inv.delta_trim_t + inv.delta_max_t)
        self._update = self.law.fused_update

    @property
    def delta_cmd(self) -> np.ndarray:
        return np.array(self.out[OUT_COMMAND])

    @property
    def saturated(self) -> np.ndarray:
        return np.array(self.sat, dtype=bool)

    @property
    def omega_e(self) -> np.ndarray:
        return np.array(self.out[OUT_ERROR])

    @property
    def beta_sq(self) -> float:
        return self.out[OUT_BETA_SQ]

    def reset(self) -> None:
        self.ref.reset()
        self.pi.reset()
        self.law.reset()
        self.law.gamma[:] = [0.0] * 3 if not self.adaptive else list(self.params.gamma)
        for _, _, tuner in self.tuners:
            tuner.reset()
        self.out = (0.0,) * OUTPUT_SIZE
        self.sat = (False, False, False)

    def step(self, omega_c, omega, sigma, fcc_row: np.ndarray,
             adaptive_row: np.ndarray) -> np.ndarray:
        """:meth:`compute`, with the step's signals written into log rows.

        The signals go into ``fcc_row`` and ``adaptive_row`` (layouts of ``flightdata.FCC`` and
        ``flightdata.ADAPTIVE``; the delayed command, columns 18:21 of the FCC row, is the
        caller's). Returns the surface command (rad) as an array.
        """
        out = self.compute(omega_c, omega, sigma)
        fcc_row[OUT_FCC] = out[OUT_FCC]
        adaptive_row[:] = out[OUT_ADAPTIVE]
        return np.array(out[OUT_COMMAND])

    def compute(self, omega_c, omega, sigma) -> tuple[float, ...]:
        """Compute this step's surface command and advance the FCC's states over the step.

        Parameters
        ----------
        omega_c : sequence of 3 float
            Rate command (rad/s).
        omega : sequence of 3 float
            Sensed body rates p, q, r (rad/s).
        sigma : sequence of 4 float
            Sensed alpha, beta, phi (rad) and throttle (norm).

        Returns
        -------
        tuple of float
            :attr:`out`; the surface command is ``out[OUT_COMMAND]``. The gain and weight norms in it
            are the ones in effect during the step; :attr:`sat` holds the saturation flags.
        """
        ref, pi, inv, law, basis = self.ref, self.pi, self.inversion, self.law, self.basis
        cp, cq, cr = omega_c
        # rates as deviations from the trim's (exact in straight flight: x - 0.0 == x)
        tp, tq, tr = self.omega_trim
        p, q, r = omega
        p = p - tp
        q = q - tq
        r = r - tr
        al, be, ph, th = sigma
        # -- outputs of the current step ---------------------------------------------------------
        # tracking error omega_e = omega_m - omega
        mp, mq, mr = ref.m
        ep = mp - p
        eq = mq - q
        er = mr - r
        # reference model (eq 20): omega_m_dot = w (omega_c - omega_m)
        wp, wq, wr, dcp, dcq, dcr = self._c_ref
        mdp = (cp - mp) * wp
        mdq = (cq - mq) * wq
        mdr = (cr - mr) * wr
        # PI (eq 21): u_e = kp omega_e + ki z
        kpp, kpq, kpr, kip, kiq, kir, dt = self._c_pi
        zp, zq, zr = pi.state
        uep = kpp * ep + kip * zp
        ueq = kpq * eq + kiq * zq
        uer = kpr * er + kir * zr
        pi.ue = (uep, ueq, uer)
        # basis (eq 7): beta = s [1, k p, k q, k r, k (alpha - alpha*), k (beta - beta*), ...]
        s, sk, alt, bet, pht = self._c_basis
        b1 = p * sk
        b2 = q * sk
        b3 = r * sk
        b4 = (al - alt) * sk
        b5 = (be - bet) * sk
        b6 = (ph - pht) * sk
        basis.values = (s, b1, b2, b3, b4, b5, b6)
        beta_sq = s * s + b1 * b1 + b2 * b2 + b3 * b3 + b4 * b4 + b5 * b5 + b6 * b6
        # MRAC output (eq 7): u_ad = W' beta
        (w0p, w0q, w0r, w1p, w1q, w1r, w2p, w2q, w2r, w3p, w3q, w3r, w4p, w4q, w4r,
         w5p, w5q, w5r, w6p, w6q, w6r) = w = law.weights
        uap = s * w0p + b1 * w1p + b2 * w2p + b3 * w3p + b4 * w4p + b5 * w5p + b6 * w6p
        uaq = s * w0q + b1 * w1q + b2 * w2q + b3 * w3q + b4 * w4q + b5 * w5q + b6 * w6q
        uar = s * w0r + b1 * w1r + b2 * w2r + b3 * w3r + b4 * w4r + b5 * w5r + b6 * w6r
        law.uad = (uap, uaq, uar)
        # desired acceleration (eq 22) and dynamic inversion (eq 23)
        (a11, a12, a13, a21, a22, a23, a31, a32, a33,
         c11, c12, c13, c14, c21, c22, c23, c24, c31, c32, c33, c34,
         n11, n12, n13, n21, n22, n23, n31, n32, n33,
         sa0, sb0, sp0, st0, dp0, dq0, dr0, xp, xq, xr) = self._c_inv
        da = al - sa0
        db = be - sb0
        dh = ph - sp0
        dt_ = th - st0
        vp = (mdp + uep - uap) - ((a11 * p + a12 * q + a13 * r)
                                  + (c11 * da + c12 * db + c13 * dh + c14 * dt_))
        vq = (mdq + ueq - uaq) - ((a21 * p + a22 * q + a23 * r)
                                  + (c21 * da + c22 * db + c23 * dh + c24 * dt_))
        vr = (mdr + uer - uar) - ((a31 * p + a32 * q + a33 * r)
                                  + (c31 * da + c32 * db + c33 * dh + c34 * dt_))
        dp = (n11 * vp + n12 * vq + n13 * vr) + dp0
        dq = (n21 * vp + n22 * vq + n23 * vr) + dq0
        dr = (n31 * vp + n32 * vq + n33 * vr) + dr0
        sat_p = abs(dp) >= xp
        sat_q = abs(dq) >= xq
        sat_r = abs(dr) >= xr
        if sat_p or sat_q or sat_r:
            dp = min(max(dp, -xp), xp)
            dq = min(max(dq, -xq), xq)
            dr = min(max(dr, -xr), xr)
        inv.out = (dp, dq, dr)
        inv.sat = self.sat = (sat_p, sat_q, sat_r)
        gamma = law.gamma
        gp, gq, gr = gamma
        norms = law.norms
        self.out = out = (cp + tp, cq + tq, cr + tr, mp + tp, mq + tq, mr + tr, ep, eq, er,
                          uep, ueq, uer, uap, uaq, uar, dp, dq, dr, gp, gq, gr, *norms, beta_sq)
        # -- states over the step (the adaptive law uses this step's z before it advances) ------
        if self.adaptive:
            law.weights, law.norms = self._update(w, basis.values, (ep, eq, er), (zp, zq, zr),
                                                  gamma)
        # PI integral (Euler), held on saturated axes
        pi.state = (zp if sat_p else zp + ep * dt, zq if sat_q else zq + eq * dt,
                    zr if sat_r else zr + er * dt)
        # reference model, exact for the command held over the step
        ref.m = ((mp - cp) * dcp + cp, (mq - cq) * dcq + cq, (mr - cr) * dcr + cr)
        ref.m_dot = (mdp, mdq, mdr)
        # metrics tuner: at the end of a window it sets the gain for the next one
        windows = self.windows
        if windows:
            windows.clear()
        for axis, j, tuner in self.tuners:
            if tuner.update(beta_sq):
                gamma[j] = tuner.gamma
                windows.append((axis, tuner.last))
        if windows and self.followers:
            g = min(tuner.gamma for _, _, tuner in self.tuners)
            for j in self.followers:
                gamma[j] = g
        return out

