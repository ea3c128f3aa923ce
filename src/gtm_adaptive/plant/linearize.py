"""The angular-rate model of the trimmed aircraft (paper eq 18/19), from JSBSim's linearization.

    omega_dot = A1 omega + A2 sigma + B delta

with omega = [p, q, r] (rad/s), sigma = [alpha, beta, phi, delta_T] (rad, rad, rad, throttle
norm) and delta = [delta_a, delta_e, delta_r] in radians of the flight-control computer's
commands (the command norm times the aircraft's ``fcs/*-cmd-max-rad``).

The matrices are rows P, Q, R of ``jsbsim.FGLinearization``'s system and input matrices. JSBSim
evaluates each perturbed derivative with the model in trim mode, in which the actuators pass
their command straight through (no lag, no rate limit) and the engines settle at the perturbed
throttle; B is therefore the static control effectiveness of the surfaces, not zero. The
project's tests cross-check A1 and B against finite differences of
``accelerations/[pqr]dot-rad_sec2`` with the actuators settled.
"""

from __future__ import annotations

from dataclasses import dataclass

import jsbsim
import numpy as np

from gtm_adaptive.errors import TrimError
from gtm_adaptive.plant import model
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.trim import TrimResult, trim

RATE_STATES = ("P", "Q", "R")
SIGMA_STATES = ("Alpha", "Beta", "Phi")
THROTTLE_INPUT = "ThtlCmd"
CONTROL_INPUTS = ("DaCmd", "DeCmd", "DrCmd")

UNITS = {
    "omega": ["rad/s", "rad/s", "rad/s"],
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
    """

    A1: np.ndarray
    A2: np.ndarray
    B: np.ndarray
    trim: TrimResult
    sigma_trim: np.ndarray
    delta_trim_rad: np.ndarray
    command_scale_rad: np.ndarray

    def as_dict(self) -> dict[str, object]:
        """JSON-ready dictionary: matrices as nested lists, the trim, and the units."""
        return {
            "A1": self.A1.tolist(),
            "A2": self.A2.tolist(),
            "B": self.B.tolist(),
            "sigma_trim": self.sigma_trim.tolist(),
            "delta_trim_rad": self.delta_trim_rad.tolist(),
            "command_scale_rad": self.command_scale_rad.tolist(),
            "trim": self.trim.as_dict(),
            "units": UNITS,
        }


def rate_model_from_fdm(fdm: jsbsim.FGFDMExec, trimmed: TrimResult) -> RateModel:
    """Linearize a model that has just been trimmed.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The aircraft at its trim (as :func:`gtm_adaptive.plant.trim` leaves it).
    trimmed : TrimResult
        That trim.

    Returns
    -------
    RateModel
    """
    scales = model.command_scales_rad(fdm)
    delta_trim = np.array([fdm[model.AILERON_CMD], fdm[model.ELEVATOR_CMD],
                           fdm[model.RUDDER_CMD]]) * scales
    sigma_trim = np.array([fdm["aero/alpha-rad"], fdm["aero/beta-rad"], fdm["attitude/phi-rad"],
                           fdm[model.THROTTLE_CMDS[0]]])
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
                     sigma_trim=sigma_trim, delta_trim_rad=delta_trim, command_scale_rad=scales)


def linearize(condition: model.FlightCondition, *, damage: Damage | None = None) -> RateModel:
    """Trim the aircraft at a flight condition and return its angular-rate model.

    Parameters
    ----------
    condition : FlightCondition
        Altitude and speed.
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
    return rate_model_from_fdm(fdm, trimmed)
