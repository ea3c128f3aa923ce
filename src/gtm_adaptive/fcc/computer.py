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
``omega_m + omega*``. Then the states advance over the step: the reference model (exact for a
held command), the PI integral (Euler, held on saturated axes), the weights (the adaptive law of
``adaptation.law``, :mod:`gtm_adaptive.fcc.laws`; MRAC's eq 10 by default) and the metrics
tuner, which at the end of each window sets the adaptive gain of its axis for the next window.

The step is the kernel :func:`family_step`, which calls the blocks' own kernels
(:mod:`~gtm_adaptive.fcc.reference_model`, :mod:`~gtm_adaptive.fcc.pi`,
:mod:`~gtm_adaptive.fcc.basis`, :mod:`~gtm_adaptive.fcc.inversion`) and the law's ``update``,
bound to it per law and basis (:func:`gtm_adaptive.jit.bind`), for any basis size. The flight
compiles it with numba (:mod:`gtm_adaptive.jit`); the blocks' classes run the same kernels on
their own arrays, and in an FCC those arrays are the FCC's memory (one buffer, :data:`MEMORY`).
Every sum runs left to right in IEEE double precision, without fused multiply-adds, so a flight
is reproduced bit for bit on any machine, compiled or not.

This is one :class:`~gtm_adaptive.fcc.controller.Controller`; an FCC of another structure (an
L1 adaptive controller) is another class with the same interface.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gtm_adaptive.fcc.basis import make_basis, rates_angles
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
from gtm_adaptive.fcc.laws import law_module
from gtm_adaptive.fcc.laws.base import adaptive_output, clip_columns, error_projection
from gtm_adaptive.fcc.laws.mrac import update as mrac_update
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.pi import PIController, pi_advance, pi_output
from gtm_adaptive.fcc.reference_model import ReferenceModel, reference_advance, reference_output
from gtm_adaptive.fcc.tuner import make_tuners, window_add
from gtm_adaptive.jit import Layout, bind, kernel, matrix, scalar, vector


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


#: The FCC's memory: parameters, states and this step's signals, one named field each
#: (``n_basis`` the basis size; ``n_settings``, ``n_state`` the law's numbers).
MEMORY = Layout("FlightControlComputer", (
    # outputs (the first two fields of every controller)
    ("out", OUTPUT_SIZE), ("sat", 3),
    # parameters
    ("bandwidth", 3), ("decay", 3), ("kp", 3), ("ki", 3), ("p12", 3), ("p22", 3),
    ("omega_trim", 3), ("sigma_trim", 4), ("delta_trim", 3), ("delta_max", 3),
    ("a1", (3, 3)), ("a2", (3, 4)), ("b_inv", (3, 3)),
    ("dt", 1), ("scale", 1), ("state_scale", 1), ("weight_limit", 1), ("adaptive", 1),
    ("window_steps", 1), ("law_settings", "n_settings"),
    # states
    ("m", 3), ("z", 3), ("w", ("n_basis", 3)), ("gamma", 3), ("norms", 3),
    ("law_state", "n_state"), ("window", 2),
    # signals of the step
    ("cmd", 3), ("m_dot", 3), ("e", 3), ("ue", 3), ("beta", "n_basis"), ("uad", 3), ("v", 3),
    ("x", 3), ("delta", 3), ("epb", 3),
))
F = MEMORY.fields

#: The kernels :func:`family_step` calls by these names; :func:`gtm_adaptive.jit.bind` binds
#: the flown law's update and basis (these are the defaults).
law_update = mrac_update
basis = rates_angles


@kernel
def family_step(omega_c, omega, sigma, mem):
    """One step of the FCC with an adaptive law of the MRAC family (the module docstring).

    Parameters
    ----------
    omega_c : array, shape (3,)
        Rate command (rad/s).
    omega, sigma : array, shape (3,) and (4,)
        Sensed body rates, and alpha, beta, phi (rad) and throttle (norm).
    mem : array
        The FCC's memory (:data:`MEMORY`): its ``out`` and ``sat`` are written, its states
        advanced over the step.

    Returns
    -------
    int
        :data:`~gtm_adaptive.fcc.controller.WINDOW_ENDED` if the step filled the tuners' window,
        and the saturated axes in bits 1-3.
    """
    out = vector(mem, F.out)
    omega_trim = vector(mem, F.omega_trim)
    sigma_trim = vector(mem, F.sigma_trim)
    cmd = vector(mem, F.cmd)
    m = vector(mem, F.m)
    m_dot = vector(mem, F.m_dot)
    e = vector(mem, F.e)
    z = vector(mem, F.z)
    ue = vector(mem, F.ue)
    beta = vector(mem, F.beta)
    w = matrix(mem, F.w)
    uad = vector(mem, F.uad)
    v = vector(mem, F.v)
    delta = vector(mem, F.delta)
    sat = vector(mem, F.sat)
    gamma = vector(mem, F.gamma)
    norms = vector(mem, F.norms)
    # -- outputs of the current step -------------------------------------------------------------
    for j in range(3):
        cmd[j] = omega_c[j] + omega_trim[j]      # the command flown, logged
        e[j] = m[j] - (omega[j] - omega_trim[j])  # omega_e = omega_m - omega, about the trim
    reference_output(omega_c, m, vector(mem, F.bandwidth), m_dot)                  # eq 20
    pi_output(e, z, vector(mem, F.kp), vector(mem, F.ki), ue)                      # eq 21
    beta_sq = basis(omega, sigma, omega_trim, sigma_trim, scalar(mem, F.scale),
                    scalar(mem, F.state_scale), beta)
    adaptive_output(w, beta, uad)                                                  # eq 7
    for j in range(3):
        v[j] = (m_dot[j] + ue[j]) - uad[j]                                         # eq 22
    bits = inversion_output(v, omega, sigma, matrix(mem, F.a1), matrix(mem, F.a2),
                            matrix(mem, F.b_inv), omega_trim, sigma_trim,
                            vector(mem, F.delta_trim), vector(mem, F.delta_max),
                            vector(mem, F.x), delta, sat)                          # eq 23
    for j in range(3):
        out[COL_CMD + j] = cmd[j]
        out[COL_REF + j] = m[j] + omega_trim[j]
        out[COL_ERR + j] = e[j]
        out[COL_UE + j] = ue[j]
        out[COL_UAD + j] = uad[j]
        out[COL_COMMAND + j] = delta[j]
        out[COL_GAIN + j] = gamma[j]
        out[COL_WNORM + j] = norms[j]
    out[OUT_BETA_SQ] = beta_sq
    # -- states over the step (the adaptive law uses this step's z before it advances) ----------
    dt = scalar(mem, F.dt)
    if scalar(mem, F.adaptive) != 0.0:
        epb = vector(mem, F.epb)
        error_projection(z, e, vector(mem, F.p12), vector(mem, F.p22), epb)
        law_update(w, beta, z, e, epb, uad, gamma, dt, vector(mem, F.law_settings),
                   vector(mem, F.law_state))
        clip_columns(w, scalar(mem, F.weight_limit), norms)
    pi_advance(e, sat, dt, z)                    # PI integral, held on saturated axes
    reference_advance(omega_c, m, vector(mem, F.decay))
    code = bits << 1
    steps = scalar(mem, F.window_steps)
    if steps > 0.0 and window_add(vector(mem, F.window), beta_sq, steps):
        code |= WINDOW_ENDED
    return code


class FlightControlComputer(CompiledController):
    """Reference model, PI, dynamic inversion, MRAC and the metrics tuner, stepped together.

    Parameters
    ----------
    params : FCCParameters
    model : RateModel-like
        The nominal linear model with attributes ``A1``, ``A2``, ``B``, ``sigma_trim``,
        ``delta_trim_rad`` and, optionally, ``omega_trim`` (the trim's body rates, rad/s; zero
        when absent).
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
    kernel : function
        The step, :func:`family_step` bound to the law's update and the basis.
    mem, v : ndarray, namedtuple
        The FCC's memory (:data:`MEMORY`) and its fields as views; the blocks (``ref``, ``pi``,
        ``inversion``, ``basis``, ``law``) work on these views.
    """

    def __init__(self, params: FCCParameters, model, delta_max) -> None:
        super().__init__()
        self.params = params
        dt = params.dt
        self.omega_trim = omega_trim = trim_rates(model)
        self.ref = ReferenceModel(params.reference_bandwidth, dt)
        self.pi = PIController(params.kp, params.ki, dt)
        self.inversion = DynamicInversion(model.A1, model.A2, model.B, model.sigma_trim,
                                          model.delta_trim_rad, delta_max, omega_trim)
        self.basis = make_basis(params.basis, params.basis_scale, model.sigma_trim,
                                params.basis_state_scale, omega_trim)
        self.loops = loops = LoopConstants.from_gains(params.kp, params.ki, params.lyapunov_q)
        self.p12 = np.array(loops.column("p12"))
        self.p22 = np.array(loops.column("p22"))
        gamma = np.zeros(3) if params.adaptation == "off" else np.array(params.gamma, float)
        self.adaptive = params.adaptation != "off"
        law_class = law_module(params.law).LAW
        self.law = law = law_class(self.basis.size, loops, gamma, dt, params.weight_limit,
                                   dict(params.law_settings))
        self.tuners, self.followers = make_tuners(params, law.analysis, lambda j: gamma[j])
        self.kernel = bind(family_step, law_update=law.update, basis=self.basis.kernel)
        self.mem = MEMORY.allocate(n_basis=self.basis.size, n_settings=len(law.update_vector),
                                   n_state=law.state_size)
        self.v = v = MEMORY.views(self.mem)
        share(self.ref, bandwidth=v.bandwidth, decay=v.decay, m=v.m, m_dot=v.m_dot)
        share(self.pi, kp=v.kp, ki=v.ki, z=v.z, ue=v.ue)
        inv = self.inversion
        share(inv, a1=v.a1, a2=v.a2, b_inv=v.b_inv, omega_trim=v.omega_trim,
              sigma_trim=v.sigma_trim, delta_trim=v.delta_trim, delta_max=v.delta_max, x=v.x,
              delta=v.delta, sat_flags=v.sat)
        share(self.basis, beta=v.beta, omega_trim=v.omega_trim, sigma_trim=v.sigma_trim)
        share(law, W=v.w, gamma=v.gamma, norm=v.norms, u_ad=v.uad, state=v.law_state,
              update_vector=v.law_settings, p12=v.p12, p22=v.p22)
        v.dt[0] = dt
        v.scale[0] = self.basis.scale
        v.state_scale[0] = self.basis.state_scale
        v.weight_limit[0] = law.weight_limit
        v.adaptive[0] = 1.0 if self.adaptive else 0.0
        v.window_steps[0] = params.window_steps if self.tuners else 0

    def set_gain(self, axis: int, gain: float) -> None:
        self.law.gamma[axis] = gain

    def reset(self) -> None:
        self.ref.reset()
        self.pi.reset()
        self.law.reset()
        self.law.gamma[:] = [0.0] * 3 if not self.adaptive else list(self.params.gamma)
        for _, _, tuner in self.tuners:
            tuner.reset()
        self.v.out[:] = 0.0
        self.v.sat[:] = 0.0
        self.v.window[:] = 0.0
        self.windows.clear()
