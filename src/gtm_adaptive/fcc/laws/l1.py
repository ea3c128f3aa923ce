"""L1 adaptive control, the piecewise-constant form (Cao and Hovakimyan), as an FCC of its own.

The same reference model (eq 20), PI (eq 21) and dynamic inversion on the nominal model (eqs 22,
23) as the MRAC family, with the adaptive signal from an L1 adaptive element instead of
``W' beta``. Through the inversion each rate axis is ``omega_dot = v + sigma(t)``: ``v`` the
acceleration the FCC commands, ``sigma`` every mismatch (the damage, the model error, the delay).
Per axis, with the predictor pole ``a = -a_s < 0`` and ``x_tilde = omega_hat - omega``:

state predictor (of the rate dynamics)::

    omega_hat_dot = a x_tilde + v_applied + sigma_hat

``v_applied`` is what the nominal model says the surface command gives,
``A1* omega + A2* (sigma - sigma*) + B* (delta - delta*)``: ``v`` itself unless a surface is at its
limit. Integrated exactly over the step for the held inputs:
``omega_hat(k+1) = e^{a dt} omega_hat(k) + Phi(dt) (v_applied + sigma_hat - a omega(k))``, with
``Phi(T) = (e^{a T} - 1) / a``.

adaptation law (piecewise constant, every ``T_s``)::

    sigma_hat(i T_s) = -Phi(T_s)^-1 e^{a T_s} x_tilde(i T_s)

the value that would bring ``x_tilde`` to zero at the next sample with no uncertainty; it is held
between samples. ``T_s`` is the FCC step by default (``sample_time_s = 0``); a longer one is
rounded to whole steps.

control law::

    u_ad = C(s) sigma_hat,     C(s) = omega_c / (s + omega_c)

exact for ``sigma_hat`` held over the step:
``u_ad(k+1) = e^{-omega_c dt} u_ad(k) + (1 - e^{-omega_c dt}) sigma_hat(k)``, and, as for MRAC,
``omega_dot_d = omega_m_dot + u_e - u_ad`` (eq 22). The low-pass filter is what decouples the
estimation (fast, ``1/T_s``) from the control channel (bandwidth ``omega_c``).

Margin. In the fast-adaptation limit ``sigma_hat = s omega - v`` and the loop broken at the
plant input is :func:`gtm_adaptive.blsa.l1_open_loop` (derived there)::

    L0(s) = [(k_p s + k_i)(s + omega_c) + omega_c s^2] / s^3

whose time-delay margin bounds that of the L1 closed loop from below (Cao and Hovakimyan 2010).
It falls from the PI loop's 0.294 s (``omega_c -> 0``, the paper's pitch gains) as ``omega_c``
grows, while the phase margin of ``L0`` stays above 64 deg and tends to 90 deg: for L1 the phase
margin is no measure of the delay it tolerates, the time-delay margin is. The metrics tuner
therefore tunes ``omega_c`` (in place of Gamma) to hold a *time-delay margin* of ``L0``:
``target_tdm_s``, by default the one eq 30's ``G*`` has at ``tuner.target_pm_deg`` (0.167 s at
45 deg), so that the metrics-driven L1 and the metrics-driven MRAC are held to the same delay
estimate. A target above the ``omega_c -> 0`` limit is refused before the flight.
``L0`` leaves out the sample-and-hold and the one-sample lag of the estimate (it is a bound for
fast adaptation), as ``G*`` leaves them out for MRAC.

Log columns. The FCC output has the layout of :mod:`gtm_adaptive.fcc.controller`; where the MRAC
family has a quantity L1 has not, it stands in for it:

- ``uad_*``: ``u_ad``, the filtered estimate (rad/s^2), with MRAC's sign;
- ``gamma_*`` (``/adaptive``): the filter bandwidth ``omega_c`` of the axis (rad/s), 0 when
  adaptation is off;
- ``wnorm_*``: ``|sigma_hat|`` of the axis (rad/s^2), the unfiltered estimate;
- ``beta_sq``: ``x_tilde' x_tilde``, the predictor's error (rad^2/s^2);
- ``/tuner/<axis>``: ``gamma`` and ``gamma_alpha0`` are ``omega_c``, ``alpha0`` is 1, and the
  margins are those of ``L0``.

``adaptation.gamma``, ``basis*`` and ``weight_limit`` do not apply to L1.

Sources: C. Cao and N. Hovakimyan, "Design and analysis of a novel L1 adaptive control
architecture with guaranteed transient performance", *IEEE TAC* 53(2), 2008, and "Stability
margins of L1 adaptive control architecture", *IEEE TAC* 55(2), 2010; N. Hovakimyan and C. Cao,
*L1 Adaptive Control Theory* (SIAM, 2010), the piecewise-constant adaptive law of §3.3 (its
``Phi(T_s)`` and ``e^{A_s T_s}``); I. M. Gregory, C. Cao, E. Xargay, N. Hovakimyan and X. Zou,
"L1 adaptive control design for NASA AirSTAR flight test vehicle", AIAA Guidance, Navigation and
Control Conference, 2009 (AIAA 2009-5738), the law flown on the AirSTAR GTM.
"""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.fcc.controller import OUTPUT_SIZE
from gtm_adaptive.fcc.inversion import DynamicInversion, trim_rates
from gtm_adaptive.fcc.laws.base import AxisAnalysis, resolve_settings
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.pi import PIController
from gtm_adaptive.fcc.reference_model import ReferenceModel
from gtm_adaptive.fcc.tuner import make_tuners
from gtm_adaptive.parameters import Key

NAME = "l1"
TITLE = "L1 adaptive control, piecewise constant (Cao and Hovakimyan)"
PARAMETERS = (
    Key("omega_c_rad_s", "float", 20.0, "Bandwidth omega_c of the filter C(s) = omega_c / (s + "
              "omega_c) of u_ad: the fixed value (adaptation.mode = fixed) or the first tuner "
              "window's (tuned; the tuner then sets it, between tuner.gamma_min and "
              "tuner.gamma_max).", "rad/s", 0.0, 1.0e4, lo_open=True),
    Key("sample_time_s", "float", 0.0, "Period T_s of the piecewise-constant adaptation law "
              "sigma_hat = -Phi(T_s)^-1 e^(A_s T_s) x_tilde, rounded to whole FCC steps; 0: every "
              "FCC step.", "s", 0.0, 1.0),
    Key("predictor_pole_rad_s", "float", 10.0, "a_s of the state predictor's error dynamics "
              "A_s = -a_s.", "rad/s", 0.0, 1.0e4, lo_open=True),
    Key("target_tdm_s", "float", 0.0, "Time-delay margin of the loop L0(s) that the metrics tuner "
              "holds with omega_c; 0: the time-delay margin of eq 30's G* at "
              "tuner.target_pm_deg (0.167 s at 45 deg).", "s", 0.0, 10.0),
)



def make_controller(params, model, delta_max) -> L1Controller:
    """The L1 FCC of ``params`` (an :class:`~gtm_adaptive.fcc.computer.FCCParameters` with
    ``law = "l1"``) on the nominal ``model``, with command limits ``delta_max`` (rad)."""
    return L1Controller(params, model, delta_max)


def analysis(loops, axis: int, settings=None) -> L1Analysis:
    """The analysis of ``L0`` on ``axis`` without an FCC (for a scenario's target check)."""
    from types import SimpleNamespace

    owner = SimpleNamespace(name=NAME, loops=loops,
                            settings=resolve_settings(NAME, PARAMETERS, settings))
    return L1Analysis(owner, axis)


class L1Controller:
    """Reference model, PI, the L1 adaptive element and dynamic inversion (module docstring).

    It has the :class:`~gtm_adaptive.fcc.controller.Controller` interface.

    Parameters
    ----------
    params : FCCParameters
        ``law_settings`` holds the keys of :data:`PARAMETERS` (defaults for those not given).
    model : RateModel-like
        The nominal linear model (``A1``, ``A2``, ``B``, ``sigma_trim``, ``delta_trim_rad``).
    delta_max : array_like, shape (3,)
        Command limits (rad).

    Attributes
    ----------
    omega_c : list of 3 float
        Parameter (set by the tuner between windows): the filter bandwidth per axis (rad/s).
    omega_hat, sigma_hat, uad : tuple of 3 float
        State: the predictor, the held estimate and the filter output.
    out, sat, windows, tuners :
        As :class:`~gtm_adaptive.fcc.controller.Controller`.
    """

    name = NAME

    def __init__(self, params, model, delta_max) -> None:
        self.params = params
        dt = self.dt = float(params.dt)
        self.settings = s = resolve_settings(NAME, PARAMETERS, dict(params.law_settings))
        self.ref = ReferenceModel(params.reference_bandwidth, dt)
        self.pi = PIController(params.kp, params.ki, dt)
        self.inversion = DynamicInversion(model.A1, model.A2, model.B, model.sigma_trim,
                                          model.delta_trim_rad, delta_max)
        self.b_rows = tuple(tuple(r) for r in np.asarray(model.B, dtype=float).tolist())
        # rates as deviations from the trim's, as in FlightControlComputer
        self.omega_trim = trim_rates(model)
        self.loops = LoopConstants.from_gains(params.kp, params.ki, params.lyapunov_q)
        self.adaptive = params.adaptation != "off"
        a = -s["predictor_pole_rad_s"]
        self.sample_steps = max(1, round(s["sample_time_s"] / dt)) if s["sample_time_s"] else 1
        ts = self.sample_steps * dt
        self.pred_decay = math.exp(a * dt)
        self.pred_phi = math.expm1(a * dt) / a
        self.pred_a = a
        # sigma_hat = -Phi(T_s)^-1 e^{a T_s} x_tilde
        self.adapt_gain = -math.exp(a * ts) / (math.expm1(a * ts) / a)
        self.omega_c0 = s["omega_c_rad_s"]
        self.tuners, self.followers = make_tuners(params, lambda j: L1Analysis(self, j),
                                                  lambda j: self.omega_c0)
        self.windows: list[tuple[str, object]] = []
        self.reset()

    def analysis(self, axis: int) -> L1Analysis:
        """The margins of ``L0`` on ``axis`` against ``omega_c``."""
        return L1Analysis(self, axis)

    def reset(self) -> None:
        self.ref.reset()
        self.pi.reset()
        self.omega_c = [self.omega_c0 if self.adaptive else 0.0] * 3
        self._filter_decay = [math.exp(-w * self.dt) for w in self.omega_c]
        self.omega_hat = None
        self.sigma_hat = (0.0, 0.0, 0.0)
        self.uad = (0.0, 0.0, 0.0)
        self._k = 0
        for _, _, tuner in self.tuners:
            tuner.reset()
        self.out: tuple[float, ...] = (0.0,) * OUTPUT_SIZE
        self.sat = (False, False, False)
        self.windows.clear()

    def set_omega_c(self, axis: int, omega_c: float) -> None:
        """Set the filter bandwidth of ``axis`` (rad/s), from the next step on."""
        self.omega_c[axis] = float(omega_c)
        self._filter_decay[axis] = math.exp(-float(omega_c) * self.dt)

    def compute(self, omega_c, omega, sigma) -> tuple[float, ...]:
        """This step's output (:mod:`gtm_adaptive.fcc.controller` layout) from the rate command,
        the sensed rates and ``sigma``; advances the states over the step."""
        ref, pi, inv = self.ref, self.pi, self.inversion
        tp, tq, tr = self.omega_trim
        omega = (float(omega[0]) - tp, float(omega[1]) - tq, float(omega[2]) - tr)
        cmd = tuple(float(x) for x in omega_c)
        m = ref.m
        e = tuple(mj - wj for mj, wj in zip(m, omega))
        m_dot = ref.output(cmd)
        u_e = pi.output(e)
        uad = self.uad
        v = tuple(a + b - u for a, b, u in zip(m_dot, u_e, uad))
        delta = inv.output(v, omega, sigma)
        self.sat = sat = inv.sat
        if self.omega_hat is None:
            self.omega_hat = omega
        x_tilde = tuple(h - w for h, w in zip(self.omega_hat, omega))
        xt_sq = x_tilde[0] * x_tilde[0] + x_tilde[1] * x_tilde[1] + x_tilde[2] * x_tilde[2]
        if self.adaptive and self._k % self.sample_steps == 0:
            g = self.adapt_gain
            self.sigma_hat = tuple(g * x for x in x_tilde)
        sh = self.sigma_hat
        gains = tuple(self.omega_c)
        self.out = out = (cmd[0] + tp, cmd[1] + tq, cmd[2] + tr, m[0] + tp, m[1] + tq,
                          m[2] + tr, *e, *u_e, *uad, *delta, *gains,
                          abs(sh[0]), abs(sh[1]), abs(sh[2]), xt_sq)
        # -- states over the step ----------------------------------------------------------------
        if self.adaptive:
            if sat[0] or sat[1] or sat[2]:
                v = self._applied(delta, omega, sigma)
            a, dec, phi = self.pred_a, self.pred_decay, self.pred_phi
            self.omega_hat = tuple(dec * h + phi * ((vj + s) - a * w)
                                   for h, vj, s, w in zip(self.omega_hat, v, sh, omega))
            self.uad = tuple(d * u + (1.0 - d) * s
                             for d, u, s in zip(self._filter_decay, uad, sh))
        pi.advance(e, sat)
        ref.advance(cmd)
        self._k += 1
        windows = self.windows
        if windows:
            windows.clear()
        for axis, j, tuner in self.tuners:
            if tuner.update(1.0):
                self.set_omega_c(j, tuner.gamma)
                windows.append((axis, tuner.last))
        if windows and self.followers:
            wc = min(tuner.gamma for _, _, tuner in self.tuners)
            for j in self.followers:
                self.set_omega_c(j, wc)
        return out

    def _applied(self, delta, omega, sigma) -> tuple[float, float, float]:
        """``A1* omega + A2* (sigma - sigma*) + B* (delta - delta*)``: the acceleration the
        nominal model gives for the (clipped) command."""
        inv = self.inversion
        dsig = [float(x) - t for x, t in zip(sigma, inv.sigma_trim_t)]
        dd = [d - d0 for d, d0 in zip(delta, inv.delta_trim_t)]
        out = []
        for a1, a2, b in zip(inv.a1_rows, inv.a2_rows, self.b_rows):
            acc = a1[0] * omega[0] + a1[1] * omega[1] + a1[2] * omega[2]
            acc += a2[0] * dsig[0] + a2[1] * dsig[1] + a2[2] * dsig[2] + a2[3] * dsig[3]
            acc += b[0] * dd[0] + b[1] * dd[1] + b[2] * dd[2]
            out.append(acc)
        return tuple(out)


class L1Analysis(AxisAnalysis):
    """The time-delay margin of ``L0(s)`` on one axis against the filter bandwidth.

    The tuner's "gain" is ``omega_c`` (its ``alpha0`` is 1 and unused). :meth:`margins` gives
    those of :func:`gtm_adaptive.blsa.l1_margins`; the tuner holds the time-delay margin
    :meth:`target_value` (see the module docstring).

    Parameters
    ----------
    controller : L1Controller
        Its ``loops``, ``name`` and ``settings`` are read.
    axis : int
    """

    def __init__(self, controller, axis: int) -> None:
        super().__init__(controller, axis)
        self.target_tdm_s = float(controller.settings["target_tdm_s"])

    def margins(self, gamma: float, alpha0: float):
        from gtm_adaptive import blsa

        return blsa.l1_margins(self.loop.kp, self.loop.ki, gamma)

    def metric(self, gamma: float, alpha0: float) -> float:
        """The time-delay margin of ``L0`` (s)."""
        return self.margins(gamma, alpha0).tdm_s

    def max_tdm_s(self) -> float:
        """The largest time-delay margin of ``L0``, its ``omega_c -> 0`` limit (s)."""
        return self.margins(0.0, 1.0).tdm_s

    def target_value(self, target_pm_deg: float) -> float:
        """The time-delay margin to hold (s): ``target_tdm_s``, or when it is 0 the one eq 30's
        ``G*`` has at the target phase margin."""
        from gtm_adaptive import blsa

        if self.target_tdm_s > 0.0:
            return self.target_tdm_s
        return blsa.solve_gamma_alpha0(target_pm_deg, *self.loop.gains).tdm_s

    def check_target(self, target_pm_deg: float) -> None:
        """Refuse a target phase margin eq 30 cannot have, or a time-delay margin above the
        ``omega_c -> 0`` limit of ``L0``."""
        from gtm_adaptive import blsa

        limit = self.max_tdm_s()
        try:
            t = self.target_value(target_pm_deg)
        except blsa.UnreachableMarginError as exc:
            raise blsa.UnreachableMarginError(
                f"the l1 law holds the time-delay margin that eq 30's G* has at the target "
                f"phase margin, and {exc}; or set adaptation.l1.target_tdm_s in "
                f"0 < target_tdm_s < {limit:.4f} s") from None
        if not (0.0 < t < limit):
            raise blsa.UnreachableMarginError(
                f"target time-delay margin {t:.4g} s cannot be reached by the l1 law on this "
                f"axis: allowed 0 < target < {limit:.4f} s (the omega_c -> 0 limit of L0 for "
                f"k_p = {self.loop.kp:.6g}, k_i = {self.loop.ki:.6g})")

    def max_phase_margin(self):
        """The margins of the ``omega_c -> 0`` limit (the PI loop)."""
        return self.margins(0.0, 1.0)
