"""A doublet flown on the nonlinear aircraft beside its linear model, and the modes fitted to it.

GTM DesignSim's first example: trim, linearize, then fly the same small doublet on the nonlinear
simulation and on the linear model and lay the responses over each other. Here the nonlinear
aircraft is the JSBSim model flown open loop (no flight-control computer: the surface command
alone, through the aircraft's own actuators); the linear model is the full model of
:mod:`gtm_adaptive.plant.linear_model` behind first-order actuators of the aircraft's own
bandwidth (``fcs/actuator-bandwidth-rad_s``), simulated with python-control. Both start at the
same trim.

:func:`fit` fits the frequency and damping of a mode to the nonlinear response alone (a sum of
damped oscillations and exponentials, least squares over several outputs at once, by variable
projection: the linear coefficients are solved for each guess of the eigenvalues), to be held
against the linear model's eigenvalues. :data:`FITS` says which doublet and outputs show which
mode: the short period in alpha and q after the elevator doublet, the phugoid in Vt and theta
over the next 400 s, the Dutch roll in beta, phi, p and r after the rudder doublet, the roll
subsidence in p, phi, beta and r after the aileron doublet.

One thing the comparison shows that the linear model cannot: JSBSim integrates the body rates
with a rectangular (forward) Euler step (``simulation/integrator/rate/rotational`` = 1), which
moves an oscillatory mode's real part by about (omega^2 - sigma^2) dt / 2 toward instability.
At the flights' 120 Hz that takes about 6 % of the Dutch roll's damping; at 1,200 Hz 0.5 %.
:func:`fit_check` therefore takes the step as a parameter.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from gtm_adaptive.plant import model as aircraft
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.linear_model import STATES, FullModel, full_model_from_fdm
from gtm_adaptive.plant.model import FlightCondition
from gtm_adaptive.plant.trim import trim

#: The nonlinear aircraft's property of each state of the linear model, in its order.
STATE_PROPERTIES = {
    "vt_fps": "velocities/vt-fps", "alpha_rad": "aero/alpha-rad",
    "theta_rad": "attitude/theta-rad", "q_rad_s": "velocities/q-rad_sec",
    "beta_rad": "aero/beta-rad", "phi_rad": "attitude/phi-rad", "p_rad_s": "velocities/p-rad_sec",
    "psi_rad": "attitude/psi-rad", "r_rad_s": "velocities/r-rad_sec",
    "altitude_ft": "position/h-sl-ft",
}
assert tuple(STATE_PROPERTIES) == tuple(v[0] for v in STATES.values())
#: The command property and the linear model's input of each surface.
SURFACES = {"elevator": (aircraft.ELEVATOR_CMD, "elevator_rad"),
            "aileron": (aircraft.AILERON_CMD, "aileron_rad"),
            "rudder": (aircraft.RUDDER_CMD, "rudder_rad")}
BANDWIDTH = "fcs/actuator-bandwidth-rad_s"


@dataclass(frozen=True)
class Doublet:
    """A surface doublet: +amplitude for ``half_period_s`` from ``start_s``, then -amplitude.

    Attributes
    ----------
    surface : str
        ``elevator``, ``aileron`` or ``rudder``.
    amplitude_deg : float
        Of the surface command (deg).
    half_period_s, start_s, duration_s : float
    """

    surface: str
    amplitude_deg: float = 1.0
    half_period_s: float = 1.0
    start_s: float = 1.0
    duration_s: float = 20.0

    @property
    def end_s(self) -> float:
        return self.start_s + 2 * self.half_period_s

    def command_rad(self, t: np.ndarray) -> np.ndarray:
        """The command added to the trim (rad) at times ``t``."""
        a = math.radians(self.amplitude_deg)
        t = np.asarray(t, dtype=float)
        out = np.zeros_like(t)
        out[(t >= self.start_s) & (t < self.start_s + self.half_period_s)] = a
        out[(t >= self.start_s + self.half_period_s) & (t < self.end_s)] = -a
        return out


#: The three doublets of ``linearize --full --compare`` (small: 1 deg elevator, 2 deg aileron
#: and rudder, 1 s each way).
DOUBLETS = (Doublet("elevator", 1.0), Doublet("aileron", 2.0), Doublet("rudder", 2.0))


@dataclass
class Response:
    """One doublet on the nonlinear aircraft and on its linear model.

    Attributes
    ----------
    doublet : Doublet
    t : numpy.ndarray
        (n,) s.
    nonlinear, linear : numpy.ndarray
        (n, 10) the states' deviations from the trim, in the order of the model's states.
    command_rad : numpy.ndarray
        (n,) the doublet.
    states : tuple of str
    """

    doublet: Doublet
    t: np.ndarray
    nonlinear: np.ndarray
    linear: np.ndarray
    command_rad: np.ndarray
    states: tuple[str, ...]

    def column(self, state: str, which: str = "nonlinear") -> np.ndarray:
        return getattr(self, which)[:, self.states.index(state)]

    def rms_difference(self, state: str) -> float:
        """RMS of nonlinear - linear of one state over the flight."""
        d = self.column(state) - self.column(state, "linear")
        return float(np.sqrt(np.mean(d * d)))

    def peak(self, state: str) -> float:
        """Largest absolute deviation of one state on the nonlinear aircraft."""
        return float(np.max(np.abs(self.column(state))))


def fly_nonlinear(condition: FlightCondition, damage: Damage | None, doublet: Doublet, *,
                  dt: float = 1.0 / 120.0, properties=None) -> tuple[np.ndarray, np.ndarray]:
    """Fly ``doublet`` open loop on the JSBSim aircraft from its trim.

    Returns
    -------
    t, x : numpy.ndarray
        Times (s) and the states' deviations from the trim, (n, 10).
    """
    fdm = aircraft.load_fdm(dt)
    for name, value in dict(properties or {}).items():
        fdm[name] = value
    trim(fdm, condition, damage=damage)
    prop, _ = SURFACES[doublet.surface]
    scale = dict(zip((aircraft.AILERON_CMD, aircraft.ELEVATOR_CMD, aircraft.RUDDER_CMD),
                     aircraft.command_scales_rad(fdm)))[prop]
    n = round(doublet.duration_s / dt)
    t = np.arange(n + 1) * dt
    u = doublet.command_rad(t) / scale + fdm[prop]
    nodes = [fdm.get_property_manager().get_node(p, False) for p in STATE_PROPERTIES.values()]
    get = [node.get_double_value for node in nodes]
    x = np.empty((n + 1, len(get)))
    x[0] = [g() for g in get]
    for k in range(n):
        fdm[prop] = u[k]
        fdm.run()
        x[k + 1] = [g() for g in get]
    x -= x[0]
    psi = list(STATE_PROPERTIES).index("psi_rad")
    x[:, psi] = np.remainder(x[:, psi] + math.pi, 2 * math.pi) - math.pi
    return t, x


def fly_linear(model: FullModel, doublet: Doublet, t: np.ndarray,
               bandwidth_rad_s: float) -> np.ndarray:
    """The same doublet on the linear model behind first-order actuators (python-control's
    ``forced_response``); the states' deviations from the trim, (n, 10)."""
    import control

    n, j = len(model.states), model.input_index(SURFACES[doublet.surface][1])
    a = np.zeros((n + 1, n + 1))
    a[:n, :n] = model.A
    a[:n, n] = model.B[:, j]
    a[n, n] = -bandwidth_rad_s
    b = np.zeros((n + 1, 1))
    b[n, 0] = bandwidth_rad_s
    sys = control.ss(a, b, np.eye(n + 1)[:n], np.zeros((n, 1)))
    return np.asarray(control.forced_response(sys, T=t, U=doublet.command_rad(t)).outputs).T


def respond(condition: FlightCondition, damage: Damage | None = None, doublets=DOUBLETS, *,
            dt: float = 1.0 / 120.0, model: FullModel | None = None) -> list[Response]:
    """Each doublet on the nonlinear aircraft and on its linear model (taken at the same trim
    unless given)."""
    if model is None:
        fdm = aircraft.load_fdm(dt)
        model = full_model_from_fdm(fdm, trim(fdm, condition, damage=damage))
    bandwidth = aircraft.load_fdm(dt)[BANDWIDTH]
    out = []
    for d in doublets:
        t, xn = fly_nonlinear(condition, damage, d, dt=dt)
        out.append(Response(d, t, xn, fly_linear(model, d, t, bandwidth), d.command_rad(t),
                            model.states))
    return out


# ---------------------------------------------------------------------------------------------
# Fitting modes to a response


@dataclass(frozen=True)
class Fitted:
    """Eigenvalues fitted to a response.

    Attributes
    ----------
    oscillatory : tuple of complex
        sigma + j omega of each damped oscillation.
    real : tuple of float
        The real exponents (1/s).
    residual : float
        RMS misfit over the (normalised) outputs: 0 is a perfect fit.
    """

    oscillatory: tuple[complex, ...]
    real: tuple[float, ...]
    residual: float


def _basis(t: np.ndarray, n_osc: int, theta) -> np.ndarray:
    cols = [np.ones_like(t), t]
    for i in range(n_osc):
        s, w = theta[2 * i], theta[2 * i + 1]
        e = np.exp(s * t)
        cols += [e * np.cos(w * t), e * np.sin(w * t)]
    cols += [np.exp(lam * t) for lam in theta[2 * n_osc:]]
    return np.column_stack(cols)


def fit_exponentials(t: np.ndarray, y: np.ndarray, n_osc: int, n_real: int,
                     grid) -> Fitted:
    """Fit ``y(t) = c0 + c1 t + sum of damped oscillations and real exponentials``.

    Every output (column of ``y``, scaled to unit spread) shares the eigenvalues and has its
    own coefficients; the coefficients are solved by least squares for each eigenvalue guess
    (variable projection), the eigenvalues by ``scipy.optimize.least_squares`` from the best
    point of ``grid``. The offset and slope take the modes far slower than the window.

    Parameters
    ----------
    t : numpy.ndarray
        (n,) s, starting near 0.
    y : numpy.ndarray
        (n,) or (n, k) the outputs.
    n_osc, n_real : int
        Number of damped oscillations and of real exponentials.
    grid : sequence of sequences
        The starting values tried: for each oscillation its sigma values and its omega values
        (rad/s), then for each real exponent its values (1/s).

    Returns
    -------
    Fitted
    """
    from scipy.optimize import least_squares

    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float).reshape(len(t), -1)
    y = (y - y.mean(axis=0)) / np.where(y.std(axis=0) > 0, y.std(axis=0), 1.0)

    def residual(theta):
        X = _basis(t, n_osc, theta)
        c, *_ = np.linalg.lstsq(X, y, rcond=None)
        return (X @ c - y).ravel()

    starts = itertools.product(*grid)
    best = min(starts, key=lambda th: float(np.sum(residual(th) ** 2)))
    sol = least_squares(residual, np.array(best, dtype=float), xtol=1e-13, ftol=1e-13,
                        gtol=1e-13)
    th = sol.x
    osc = tuple(complex(th[2 * i], abs(th[2 * i + 1])) for i in range(n_osc))
    return Fitted(osc, tuple(float(v) for v in th[2 * n_osc:]),
                  float(np.sqrt(np.mean(sol.fun ** 2))))


@dataclass(frozen=True)
class FitPlan:
    """Which doublet shows a mode, in which outputs and over which window."""

    mode: str
    doublet: Doublet
    outputs: tuple[str, ...]
    window_s: tuple[float, float]
    n_osc: int
    n_real: int
    grid: tuple = field(repr=False)
    every_s: float = 1.0 / 30.0


_SIG_FAST = tuple(np.linspace(-3.0, -0.05, 12))
_W_FAST = tuple(np.linspace(0.3, 5.0, 16))
_LATERAL_GRID = (tuple(np.linspace(-1.0, -0.02, 8)), tuple(np.linspace(0.5, 4.0, 10)),
                 (-0.5, -1.0, -2.0, -4.0))
#: After a doublet, the fit waits this long for the actuators to settle (s).
SETTLE_S = 0.3
_SP = Doublet("elevator", 1.0, duration_s=14.0)
_PH = Doublet("elevator", 1.0, duration_s=400.0)
_DR = Doublet("rudder", 1.0, duration_s=30.0)
_RO = Doublet("aileron", 1.0, half_period_s=0.5, duration_s=30.0)
#: The fits of :func:`fit_check`: short period, phugoid, Dutch roll, roll subsidence.
FITS = (
    FitPlan("short_period", _SP, ("alpha_rad", "q_rad_s"), (_SP.end_s + SETTLE_S, 14.0), 1, 0,
            (_SIG_FAST, _W_FAST)),
    FitPlan("phugoid", _PH, ("vt_fps", "theta_rad"), (20.0, 400.0), 1, 1,
            (tuple(np.linspace(-0.1, -0.001, 12)), tuple(np.linspace(0.02, 0.12, 12)),
             (-0.002, -0.01, -0.05)), every_s=0.5),
    FitPlan("dutch_roll", _DR, ("beta_rad", "phi_rad", "p_rad_s", "r_rad_s"), (5.0, 30.0),
            1, 1, _LATERAL_GRID),
    FitPlan("roll", _RO, ("p_rad_s", "phi_rad", "beta_rad", "r_rad_s"),
            (_RO.end_s + SETTLE_S, 30.0), 1, 1, _LATERAL_GRID),
)


def euler_shift(eigenvalue: complex, dt: float) -> float:
    """How far a rectangular (forward) Euler step ``dt`` moves an eigenvalue's real part:
    ``ln(1 + lambda dt) / dt - lambda`` to second order, ``(omega^2 - sigma^2) dt / 2`` (1/s;
    > 0 toward instability). JSBSim integrates the body rates that way."""
    return (eigenvalue.imag ** 2 - eigenvalue.real ** 2) * dt / 2.0


def fitted_mode(plan: FitPlan, fitted: Fitted) -> dict[str, float]:
    """The figures of ``plan.mode`` from a fit: ``wn_rad_s`` and ``zeta`` of its oscillation,
    or for the roll subsidence ``tau_s`` of its real exponent."""
    if plan.mode == "roll":
        lam = min(fitted.real)
        return {"tau_s": -1.0 / lam if lam < 0 else math.nan}
    lam = fitted.oscillatory[0]
    return {"wn_rad_s": abs(lam), "zeta": -lam.real / abs(lam)}


def fit_response(plan: FitPlan, t: np.ndarray, x: np.ndarray, states) -> Fitted:
    """Fit ``plan`` to a response (``x``: (n, 10) deviations, columns ``states``)."""
    lo, hi = plan.window_s
    keep = (t >= lo - 1e-9) & (t <= hi + 1e-9)
    if plan.every_s > 0:
        step = max(1, round(plan.every_s / (t[1] - t[0])))
        keep &= (np.arange(len(t)) % step) == 0
    cols = [list(states).index(s) for s in plan.outputs]
    return fit_exponentials(t[keep] - t[keep][0], x[keep][:, cols], plan.n_osc, plan.n_real,
                            plan.grid)


def fit_check(condition: FlightCondition, damage: Damage | None = None, *,
              dt: float = 1.0 / 120.0, plans=FITS) -> list[dict]:
    """The frequency and damping (roll: time constant) fitted to the nonlinear aircraft's
    doublet responses, beside the linear model's, flown with JSBSim step ``dt``.

    Returns
    -------
    list of dict
        Per mode: ``mode``, ``fitted`` and ``linear`` (dicts of :func:`fitted_mode`'s keys),
        ``error`` (relative, fitted / linear - 1, per key), ``residual``, the ``doublet`` and
        ``dt_s``.
    """
    from gtm_adaptive.modes.eigen import identify, modes_of

    fdm = aircraft.load_fdm(dt)
    model = full_model_from_fdm(fdm, trim(fdm, condition, damage=damage))
    named, _ = identify(modes_of(model.A, model.states))
    flown: dict[Doublet, tuple] = {}
    out = []
    for plan in plans:
        if plan.doublet not in flown:
            flown[plan.doublet] = fly_nonlinear(condition, damage, plan.doublet, dt=dt)
        t, x = flown[plan.doublet]
        fitted = fit_response(plan, t, x, model.states)
        got = fitted_mode(plan, fitted)
        m = named.get(plan.mode)
        lin = ({"tau_s": m.tau_s} if plan.mode == "roll" else
               {"wn_rad_s": m.wn_rad_s, "zeta": m.zeta}) if m is not None else {}
        err = {k: (got[k] / lin[k] - 1.0) if lin.get(k) else math.nan for k in got}
        out.append({"mode": plan.mode, "fitted": got, "linear": lin, "error": err,
                    "residual": fitted.residual, "dt_s": dt,
                    "doublet": {"surface": plan.doublet.surface,
                                "amplitude_deg": plan.doublet.amplitude_deg,
                                "half_period_s": plan.doublet.half_period_s},
                    "outputs": list(plan.outputs), "window_s": list(plan.window_s)})
    return out
