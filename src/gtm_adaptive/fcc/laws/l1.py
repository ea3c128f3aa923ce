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

from gtm_adaptive.fcc.controller import (
    COL_CMD,
    COL_COMMAND,
    COL_ERR,
    COL_GAIN,
    COL_REF,
    COL_UAD,
    COL_UE,
    COL_WNORM,
    OUT_BETA_SQ,
    OUTPUT_SIZE,
    WINDOW_ENDED,
    CompiledController,
    share,
)
from gtm_adaptive.fcc.inversion import DynamicInversion, inversion_output, trim_rates
from gtm_adaptive.fcc.laws.base import AxisAnalysis, resolve_settings
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.pi import PIController, pi_advance, pi_output
from gtm_adaptive.fcc.reference_model import ReferenceModel, reference_advance, reference_output
from gtm_adaptive.fcc.tuner import make_tuners, window_add
from gtm_adaptive.jit import Layout, kernel, matrix, scalar, vector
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


#: The L1 FCC's memory: parameters, states and this step's signals.
MEMORY = Layout("L1Controller", (
    # outputs (the first two fields of every controller)
    ("out", OUTPUT_SIZE), ("sat", 3),
    # parameters
    ("bandwidth", 3), ("decay", 3), ("kp", 3), ("ki", 3),
    ("omega_trim", 3), ("sigma_trim", 4), ("delta_trim", 3), ("delta_max", 3),
    ("a1", (3, 3)), ("a2", (3, 4)), ("b_inv", (3, 3)), ("b", (3, 3)),
    ("dt", 1), ("adaptive", 1), ("window_steps", 1), ("sample_steps", 1),
    ("pred_a", 1), ("pred_decay", 1), ("pred_phi", 1), ("adapt_gain", 1),
    ("omega_c", 3), ("filter_decay", 3),
    # states
    ("m", 3), ("z", 3), ("omega_hat", 3), ("sigma_hat", 3), ("uad", 3), ("k", 1),
    ("started", 1), ("window", 2),
    # signals of the step
    ("cmd", 3), ("m_dot", 3), ("e", 3), ("ue", 3), ("v", 3), ("x", 3), ("delta", 3),
    ("x_tilde", 3), ("dev", 3),
))
F = MEMORY.fields


@kernel
def nominal_acceleration(delta, omega, sigma, a1, a2, b, omega_trim, sigma_trim, delta_trim,
                         acc):
    """``A1* (omega - omega*) + A2* (sigma - sigma*) + B* (delta - delta*)``: the acceleration
    the nominal model gives for the (clipped) command (``acc`` written)."""
    for i in range(3):
        rates = a1[i, 0] * (omega[0] - omega_trim[0])
        for j in range(1, 3):
            rates += a1[i, j] * (omega[j] - omega_trim[j])
        trim_state = a2[i, 0] * (sigma[0] - sigma_trim[0])
        for j in range(1, 4):
            trim_state += a2[i, j] * (sigma[j] - sigma_trim[j])
        surfaces = b[i, 0] * (delta[0] - delta_trim[0])
        for j in range(1, 3):
            surfaces += b[i, j] * (delta[j] - delta_trim[j])
        acc[i] = (rates + trim_state) + surfaces


@kernel
def l1_step(omega_c, omega, sigma, mem):
    """One step of the L1 FCC (the module docstring); the signature and the returned code of
    :func:`gtm_adaptive.fcc.computer.family_step`, on :data:`MEMORY`."""
    out = vector(mem, F.out)
    omega_trim = vector(mem, F.omega_trim)
    sigma_trim = vector(mem, F.sigma_trim)
    cmd = vector(mem, F.cmd)
    m = vector(mem, F.m)
    m_dot = vector(mem, F.m_dot)
    e = vector(mem, F.e)
    z = vector(mem, F.z)
    ue = vector(mem, F.ue)
    uad = vector(mem, F.uad)
    v = vector(mem, F.v)
    delta = vector(mem, F.delta)
    sat = vector(mem, F.sat)
    omega_hat = vector(mem, F.omega_hat)
    sigma_hat = vector(mem, F.sigma_hat)
    x_tilde = vector(mem, F.x_tilde)
    gains = vector(mem, F.omega_c)
    # -- outputs of the current step -------------------------------------------------------------
    dev = vector(mem, F.dev)
    for j in range(3):
        cmd[j] = omega_c[j] + omega_trim[j]      # the command flown, logged
        dev[j] = omega[j] - omega_trim[j]        # the rates about the trim's
        e[j] = m[j] - dev[j]
    reference_output(omega_c, m, vector(mem, F.bandwidth), m_dot)                  # eq 20
    pi_output(e, z, vector(mem, F.kp), vector(mem, F.ki), ue)                      # eq 21
    for j in range(3):
        v[j] = (m_dot[j] + ue[j]) - uad[j]                                         # eq 22
    bits = inversion_output(v, omega, sigma, matrix(mem, F.a1), matrix(mem, F.a2),
                            matrix(mem, F.b_inv), omega_trim, sigma_trim,
                            vector(mem, F.delta_trim), vector(mem, F.delta_max),
                            vector(mem, F.x), delta, sat)                          # eq 23
    started = vector(mem, F.started)
    if started[0] == 0.0:                        # the predictor starts at the first measurement
        for j in range(3):
            omega_hat[j] = dev[j]
        started[0] = 1.0
    for j in range(3):
        x_tilde[j] = omega_hat[j] - dev[j]
    xt_sq = x_tilde[0] * x_tilde[0] + x_tilde[1] * x_tilde[1] + x_tilde[2] * x_tilde[2]
    adaptive = scalar(mem, F.adaptive) != 0.0
    k = vector(mem, F.k)
    if adaptive and int(k[0]) % int(scalar(mem, F.sample_steps)) == 0:
        g = scalar(mem, F.adapt_gain)            # sigma_hat = -Phi(T_s)^-1 e^{a T_s} x_tilde
        for j in range(3):
            sigma_hat[j] = g * x_tilde[j]
    for j in range(3):
        out[COL_CMD + j] = cmd[j]
        out[COL_REF + j] = m[j] + omega_trim[j]
        out[COL_ERR + j] = e[j]
        out[COL_UE + j] = ue[j]
        out[COL_UAD + j] = uad[j]
        out[COL_COMMAND + j] = delta[j]
        out[COL_GAIN + j] = gains[j]
        out[COL_WNORM + j] = abs(sigma_hat[j])
    out[OUT_BETA_SQ] = xt_sq
    # -- states over the step --------------------------------------------------------------------
    if adaptive:
        if bits:                                 # the acceleration the clipped command gives
            nominal_acceleration(delta, omega, sigma, matrix(mem, F.a1), matrix(mem, F.a2),
                                 matrix(mem, F.b), omega_trim, sigma_trim,
                                 vector(mem, F.delta_trim), v)
        a = scalar(mem, F.pred_a)
        dec = scalar(mem, F.pred_decay)
        phi = scalar(mem, F.pred_phi)
        fd = vector(mem, F.filter_decay)
        for j in range(3):
            omega_hat[j] = dec * omega_hat[j] + phi * ((v[j] + sigma_hat[j]) - a * dev[j])
        for j in range(3):                       # u_ad = C(s) sigma_hat, exact for a held input
            uad[j] = fd[j] * uad[j] + (1.0 - fd[j]) * sigma_hat[j]
    pi_advance(e, sat, scalar(mem, F.dt), z)
    reference_advance(omega_c, m, vector(mem, F.decay))
    k[0] += 1.0
    code = bits << 1
    steps = scalar(mem, F.window_steps)
    if steps > 0.0 and window_add(vector(mem, F.window), 1.0, steps):
        code |= WINDOW_ENDED
    return code


class L1Controller(CompiledController):
    """Reference model, PI, the L1 adaptive element and dynamic inversion (module docstring).

    It has the :class:`~gtm_adaptive.fcc.controller.Controller` interface.

    Parameters
    ----------
    params : FCCParameters
        ``law_settings`` holds the keys of :data:`PARAMETERS` (defaults for those not given).
    model : RateModel-like
        The nominal linear model (``A1``, ``A2``, ``B``, ``sigma_trim``, ``delta_trim_rad``,
        optionally ``omega_trim``).
    delta_max : array_like, shape (3,)
        Command limits (rad).

    Attributes
    ----------
    omega_c : list of 3 float
        Parameter (set by the tuner between windows): the filter bandwidth per axis (rad/s).
    omega_hat, sigma_hat, uad : tuple of 3 float
        State: the predictor, the held estimate and the filter output.
    out, sat, windows, tuners, kernel, mem, v :
        As :class:`~gtm_adaptive.fcc.controller.Controller`; the step is :func:`l1_step`.
    """

    name = NAME
    kernel = staticmethod(l1_step)

    def __init__(self, params, model, delta_max) -> None:
        super().__init__()
        self.params = params
        dt = self.dt = float(params.dt)
        self.settings = s = resolve_settings(NAME, PARAMETERS, dict(params.law_settings))
        # rates as deviations from the trim's, as in FlightControlComputer
        self.omega_trim = omega_trim = trim_rates(model)
        self.ref = ReferenceModel(params.reference_bandwidth, dt)
        self.pi = PIController(params.kp, params.ki, dt)
        self.inversion = DynamicInversion(model.A1, model.A2, model.B, model.sigma_trim,
                                          model.delta_trim_rad, delta_max, omega_trim)
        self.loops = LoopConstants.from_gains(params.kp, params.ki, params.lyapunov_q)
        self.adaptive = params.adaptation != "off"
        a = -s["predictor_pole_rad_s"]
        self.sample_steps = max(1, round(s["sample_time_s"] / dt)) if s["sample_time_s"] else 1
        ts = self.sample_steps * dt
        self.omega_c0 = s["omega_c_rad_s"]
        self.tuners, self.followers = make_tuners(params, lambda j: L1Analysis(self, j),
                                                  lambda j: self.omega_c0)
        self.mem = MEMORY.allocate()
        self.v = v = MEMORY.views(self.mem)
        share(self.ref, bandwidth=v.bandwidth, decay=v.decay, m=v.m, m_dot=v.m_dot)
        share(self.pi, kp=v.kp, ki=v.ki, z=v.z, ue=v.ue)
        share(self.inversion, a1=v.a1, a2=v.a2, b_inv=v.b_inv, b=v.b, omega_trim=v.omega_trim,
              sigma_trim=v.sigma_trim, delta_trim=v.delta_trim, delta_max=v.delta_max, x=v.x,
              delta=v.delta, sat_flags=v.sat)
        v.dt[0] = dt
        v.adaptive[0] = 1.0 if self.adaptive else 0.0
        v.window_steps[0] = params.window_steps if self.tuners else 0
        v.sample_steps[0] = self.sample_steps
        v.pred_a[0] = a
        v.pred_decay[0] = math.exp(a * dt)
        v.pred_phi[0] = math.expm1(a * dt) / a
        # sigma_hat = -Phi(T_s)^-1 e^{a T_s} x_tilde
        v.adapt_gain[0] = -math.exp(a * ts) / (math.expm1(a * ts) / a)
        self.reset()

    @property
    def omega_c(self) -> list[float]:
        return self.v.omega_c.tolist()

    @property
    def omega_hat(self) -> tuple[float, float, float] | None:
        return tuple(self.v.omega_hat.tolist()) if self.v.started[0] else None

    @property
    def sigma_hat(self) -> tuple[float, float, float]:
        return tuple(self.v.sigma_hat.tolist())

    @property
    def uad(self) -> tuple[float, float, float]:
        return tuple(self.v.uad.tolist())

    def analysis(self, axis: int) -> L1Analysis:
        """The margins of ``L0`` on ``axis`` against ``omega_c``."""
        return L1Analysis(self, axis)

    def reset(self) -> None:
        v = self.v
        self.ref.reset()
        self.pi.reset()
        for j in range(3):
            self.set_omega_c(j, self.omega_c0 if self.adaptive else 0.0)
        for field in (v.omega_hat, v.sigma_hat, v.uad, v.k, v.started, v.window, v.out, v.sat):
            field[:] = 0.0
        for _, _, tuner in self.tuners:
            tuner.reset()
        self.windows.clear()

    def set_omega_c(self, axis: int, omega_c: float) -> None:
        """Set the filter bandwidth of ``axis`` (rad/s), from the next step on."""
        self.v.omega_c[axis] = float(omega_c)
        self.v.filter_decay[axis] = math.exp(-float(omega_c) * self.dt)

    set_gain = set_omega_c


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

    def metric_function(self, alpha0: float):
        """:meth:`metric` as a function of ``omega_c`` alone, bit for bit, with the gains
        checked once and the loop's closed form compiled when the process runs compiled kernels
        (:meth:`AxisAnalysis.metric_function`)."""
        from gtm_adaptive import jit
        from gtm_adaptive.blsa import l1 as blsa_l1
        from gtm_adaptive.blsa.loops import _positive

        kp, ki = _positive("kp", self.loop.kp), _positive("ki", self.loop.ki)
        cubic = jit.compiled(blsa_l1._cubic_loop) if jit.in_use() else blsa_l1._cubic_loop

        def metric(g: float) -> float:
            if not (0.0 < g < math.inf):
                return self.metric(g, alpha0)
            wc = float(g)
            return cubic(kp + wc, ki + kp * wc, ki * wc)[2]

        return metric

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
