"""The angular-rate model of the trimmed aircraft (paper eq 18/19), from JSBSim's linearization.

    omega_dot = A1 (omega - omega*) + A2 (sigma - sigma*) + B (delta - delta*)

about the trim (*), with omega = [p, q, r] (rad/s), sigma = [alpha, beta, phi, delta_T] (rad, rad, rad, throttle
norm) and delta = [delta_a, delta_e, delta_r] in radians of the flight-control computer's
commands (the command norm times the aircraft's ``fcs/*-cmd-max-rad``). The trim rates omega*
(:attr:`RateModel.omega_trim`) are zero in straight flight and those of the turn in a turning
trim, where the matrices are JSBSim's linearization about the turn.

The matrices are rows P, Q, R of ``jsbsim.FGLinearization``'s system and input matrices. JSBSim
evaluates each perturbed derivative with the model in trim mode, in which the actuators pass
their command straight through (no lag, no rate limit) and the engines settle at the perturbed
throttle; B is therefore the static control effectiveness of the surfaces, not zero. The
project's tests cross-check A1 and B against finite differences of
``accelerations/[pqr]dot-rad_sec2`` with the actuators settled.

In a banked trim ``FGLinearization`` (JSBSim 1.3.3) does not finish: it perturbs the angle of
attack through the initial condition, which cannot set it at that bank ("Cannot modify angle
'alpha'"), and it loops. There the rows come from :func:`rate_derivatives` instead: central
differences of the same accelerations in the same trim mode, each perturbed state written as
body velocities and rates of the initial condition. At straight trims the two agree to better
than 1e-4 of each matrix's largest entry (a test checks it), so the method is JSBSim's own
evaluation with a state setter that works at any bank.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import jsbsim
import numpy as np

from gtm_adaptive.errors import TrimError
from gtm_adaptive.plant import model
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.trim import TrimResult, trim, trim_rates_rad_s

RATE_STATES = ("P", "Q", "R")
SIGMA_STATES = ("Alpha", "Beta", "Phi")
THROTTLE_INPUT = "ThtlCmd"
CONTROL_INPUTS = ("DaCmd", "DeCmd", "DrCmd")

UNITS = {
    "omega": ["rad/s", "rad/s", "rad/s"],
    "omega_trim": "rad/s",
    "omega_names": ["p", "q", "r"],
    "sigma": ["rad", "rad", "rad", "norm"],
    "sigma_names": ["alpha", "beta", "phi", "throttle"],
    "delta": ["rad", "rad", "rad"],
    "delta_names": ["aileron", "elevator", "rudder"],
    "A1": "1/s",
    "A2": "rad/s^2 per sigma unit",
    "B": "1/s^2 (rad/s^2 per rad of command)",
    "delta_convention": "aileron > 0 rolls right; elevator > 0 trailing edge down; "
    "rudder > 0 as fcs/rudder-cmd-norm (CY > 0, Cn < 0)",
}


@dataclass(frozen=True)
class RateModel:
    """Linear angular-rate model at a trim point (paper eq 19).

    Attributes
    ----------
    A1 : numpy.ndarray
        (3, 3) d(omega_dot)/d(omega), 1/s.
    A2 : numpy.ndarray
        (3, 4) d(omega_dot)/d(sigma), sigma = [alpha, beta, phi, throttle].
    B : numpy.ndarray
        (3, 3) d(omega_dot)/d(delta), delta in radians of the commands.
    trim : TrimResult
        The trim the model was taken at.
    sigma_trim : numpy.ndarray
        (4,) sigma at the trim.
    delta_trim_rad : numpy.ndarray
        (3,) the trim commands in the flight-control computer's radians.
    command_scale_rad : numpy.ndarray
        (3,) radians per unit command norm (aileron, elevator, rudder).
    omega_trim : numpy.ndarray
        (3,) the body rates p, q, r at the trim (rad/s): exactly zero in straight flight, those
        of the turn in a turning trim.
    """

    A1: np.ndarray
    A2: np.ndarray
    B: np.ndarray
    trim: TrimResult
    sigma_trim: np.ndarray
    delta_trim_rad: np.ndarray
    command_scale_rad: np.ndarray
    omega_trim: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def as_dict(self) -> dict[str, object]:
        """JSON-ready dictionary: matrices as nested lists, the trim, and the units."""
        return {
            "A1": self.A1.tolist(),
            "A2": self.A2.tolist(),
            "B": self.B.tolist(),
            "sigma_trim": self.sigma_trim.tolist(),
            "delta_trim_rad": self.delta_trim_rad.tolist(),
            "command_scale_rad": self.command_scale_rad.tolist(),
            "omega_trim": self.omega_trim.tolist(),
            "trim": self.trim.as_dict(),
            "units": UNITS,
        }


_ACCELERATIONS = ("accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2",
                  "accelerations/rdot-rad_sec2")
_STATE = {"h": "position/h-sl-ft", "phi": "attitude/phi-rad", "theta": "attitude/theta-rad",
          "psi": "attitude/psi-rad", "p": "velocities/p-rad_sec", "q": "velocities/q-rad_sec",
          "r": "velocities/r-rad_sec", "vt": "velocities/vt-fps", "alpha": "aero/alpha-rad",
          "beta": "aero/beta-rad"}
#: Central-difference steps: rates (rad/s), angles (rad), throttle and commands (norm).
_STEP_STATE = 1e-3
_STEP_COMMAND = 0.01


def rate_derivatives(fdm: jsbsim.FGFDMExec) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A1, A2 and B (commands in norm) of a trimmed model by central differences.

    Each side of a difference writes the trimmed state, one of its components perturbed, as an
    initial condition (attitude, body velocities from airspeed, alpha and beta, body rates) and
    runs it with the model in JSBSim's trim mode until the rotational accelerations settle (as
    ``FGTrim`` evaluates an axis): actuators pass their command through and the engines settle
    at the throttle. The model is left at its trimmed state, out of trim mode.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The aircraft at its trim, in still air.

    Returns
    -------
    A1 : ndarray, shape (3, 3)
        d(omega_dot)/d(omega).
    A2 : ndarray, shape (3, 4)
        d(omega_dot)/d(sigma), sigma = [alpha, beta, phi, throttle].
    B : ndarray, shape (3, 3)
        d(omega_dot)/d(command norm), commands [aileron, elevator, rudder].
    """
    state = {k: fdm[p] for k, p in _STATE.items()}
    commands = (model.AILERON_CMD, model.ELEVATOR_CMD, model.RUDDER_CMD)
    trimmed = {c: fdm[c] for c in (*commands, *model.THROTTLE_CMDS)}

    def accelerations(change=(), command=None, throttle=0.0) -> np.ndarray:
        x = {**state, **dict(change)}
        for name, value in trimmed.items():
            fdm[name] = value
        if command is not None:
            fdm[command[0]] = trimmed[command[0]] + command[1]
        for name in model.THROTTLE_CMDS:
            fdm[name] = trimmed[name] + throttle
        a, b, vt = x["alpha"], x["beta"], x["vt"]
        fdm["ic/h-sl-ft"] = x["h"]
        fdm["ic/phi-rad"] = x["phi"]
        fdm["ic/theta-rad"] = x["theta"]
        fdm["ic/psi-true-rad"] = x["psi"]
        fdm["ic/u-fps"] = vt * math.cos(a) * math.cos(b)
        fdm["ic/v-fps"] = vt * math.sin(b)
        fdm["ic/w-fps"] = vt * math.sin(a) * math.cos(b)
        for axis in ("p", "q", "r"):
            fdm[f"ic/{axis}-rad_sec"] = x[axis]
        last = None
        for _ in range(100):
            with model.quiet():
                fdm.run_ic()
            now = np.array([fdm[name] for name in _ACCELERATIONS])
            if last is not None and np.max(np.abs(now - last)) < 1e-12:
                break
            last = now
        return now

    h, hc = _STEP_STATE, _STEP_COMMAND
    fdm.set_trim_status(True)
    try:
        def column(name):
            return (accelerations({name: state[name] + h})
                    - accelerations({name: state[name] - h})) / (2.0 * h)

        a1 = np.column_stack([column(n) for n in ("p", "q", "r")])
        thr = (accelerations(throttle=hc) - accelerations(throttle=-hc)) / (2.0 * hc)
        a2 = np.column_stack([column(n) for n in ("alpha", "beta", "phi")] + [thr])
        b = np.column_stack([(accelerations(command=(c, hc)) - accelerations(command=(c, -hc)))
                             / (2.0 * hc) for c in commands])
        accelerations()
    finally:
        fdm.set_trim_status(False)
    return a1, a2, b


def rate_model_from_fdm(fdm: jsbsim.FGFDMExec, trimmed: TrimResult,
                        condition: model.FlightCondition | None = None) -> RateModel:
    """Linearize a model that has just been trimmed.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The aircraft at its trim (as :func:`gtm_adaptive.plant.trim` leaves it).
    trimmed : TrimResult
        That trim.
    condition : FlightCondition, optional
        The condition trimmed at (a bank gives the trim its rates); default: straight flight.

    Returns
    -------
    RateModel
    """
    omega_trim = np.array(trim_rates_rad_s(fdm, condition or model.FlightCondition()))
    scales = model.command_scales_rad(fdm)
    delta_trim = np.array([fdm[model.AILERON_CMD], fdm[model.ELEVATOR_CMD],
                           fdm[model.RUDDER_CMD]]) * scales
    sigma_trim = np.array([fdm["aero/alpha-rad"], fdm["aero/beta-rad"], fdm["attitude/phi-rad"],
                           fdm[model.THROTTLE_CMDS[0]]])
    if condition is not None and condition.bank_deg != 0.0:
        a1, a2, b_norm = rate_derivatives(fdm)  # FGLinearization does not finish in a bank
    else:
        with model.quiet():
            lin = jsbsim.FGLinearization(fdm)
        a, b = np.asarray(lin.system_matrix), np.asarray(lin.input_matrix)
        x_index = {name: i for i, name in enumerate(lin.x_names)}
        u_index = {name: i for i, name in enumerate(lin.u_names)}
        rows = [x_index[n] for n in RATE_STATES]
        a1 = a[np.ix_(rows, rows)]
        a2 = np.column_stack([a[np.ix_(rows, [x_index[n] for n in SIGMA_STATES])],
                              b[rows, u_index[THROTTLE_INPUT]]])
        b_norm = b[np.ix_(rows, [u_index[n] for n in CONTROL_INPUTS])]
    return RateModel(A1=a1, A2=a2, B=b_norm / scales[np.newaxis, :], trim=trimmed,
                     sigma_trim=sigma_trim, delta_trim_rad=delta_trim, command_scale_rad=scales,
                     omega_trim=omega_trim)


def linearize(condition: model.FlightCondition, *, damage: Damage | None = None) -> RateModel:
    """Trim the aircraft at a flight condition and return its angular-rate model.

    Parameters
    ----------
    condition : FlightCondition
        Altitude and speed (and the bank and flight path of a manoeuvring trim).
    damage : Damage, optional
        Trim and linearize the aircraft with this damage (the paper's true plant, for the
        wing-tip case); without it, the nominal model A1*, A2*, B* of eq 19.

    Returns
    -------
    RateModel

    Raises
    ------
    TrimError
        When the aircraft cannot be trimmed at the condition.
    """
    fdm = model.load_fdm()
    try:
        trimmed = trim(fdm, condition, damage=damage)
    except TrimError as exc:
        raise TrimError(f"linearize: {exc}") from None
    return rate_model_from_fdm(fdm, trimmed, condition)
