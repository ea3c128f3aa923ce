"""The full linear model of the rigid aircraft at its trim, from JSBSim's ``FGLinearization``.

    x_dot = A (x - x0) + B (u - u0),    y = C (x - x0) + D (u - u0) + y0

``jsbsim.FGLinearization`` perturbs each state and input of the trimmed aircraft (central
differences, with the model in trim mode: the actuators pass their command straight through
and the engines settle at the perturbed throttle) and gives the matrices of its twelve states.
This model keeps ten of them, in JSBSim's order and named with their units (:data:`STATES`):

    vt_fps, alpha_rad, theta_rad, q_rad_s, beta_rad, phi_rad, p_rad_s, psi_rad, r_rad_s,
    altitude_ft

JSBSim's latitude and longitude are left out: nothing in the dynamics depends on them (gravity
changes by about 3e-4 ft/s^2 per radian of latitude, 6,400 km). The inputs are the throttle (norm,
both engines) and the three surface commands in radians of the flight-control computer's
``delta`` (JSBSim's command norm times the aircraft's ``fcs/*-cmd-max-rad``), so that the rate
rows of this model are the rate model of eq 19 (:mod:`gtm_adaptive.plant.linearize`). The
outputs are the states: ``C = I`` and ``D = 0`` exactly (JSBSim's output is its state too; its
finite-difference output matrices are those to 2e-5).

The longitudinal states (``vt_fps``, ``alpha_rad``, ``theta_rad``, ``q_rad_s``, ``altitude_ft``;
inputs throttle and elevator) and the lateral-directional ones (``beta_rad``, ``phi_rad``,
``p_rad_s``, ``psi_rad``, ``r_rad_s``; aileron and rudder) decouple for the undamaged aircraft in
wings-level flight: the blocks between them are zero to JSBSim's finite-difference noise.
:meth:`FullModel.subsystem` gives either axis alone and :meth:`FullModel.cross_coupling` the
blocks that an asymmetric damage case puts between them (how much those move the modes is
:mod:`gtm_adaptive.modes`' business).

``FGLinearization`` sets every perturbed state through the executive's initial-condition object,
which JSBSim's trim leaves at the trim's first guess (wings level, no sideslip, alpha 4 deg). Where
the trim banks or sideslips (the asymmetric damage cases) that made its speed column wrong: for
the left outboard flap X_u = -0.196 1/s, where the same derivative with the initial condition at
the trim, and the one regressed from a nonlinear flight, are -0.0122 and -0.0126 1/s (the
phugoid's damping ratio 0.30 instead of the 0.045 the nonlinear aircraft flies). So the trimmed
state is first written into the initial condition (:func:`hold_trim_as_initial_condition`,
which leaves the state and its residual accelerations as they are); every other entry, and the
rate rows of eq 19, move by less than 3e-8.

``FGLinearization`` leaves the executive it linearized with its integration suspended and its
step at zero; :func:`linearize_full` therefore linearizes an executive of its own.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import jsbsim
import numpy as np

from gtm_adaptive.errors import TrimError
from gtm_adaptive.plant import model
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.trim import TrimResult, trim

#: JSBSim's state name -> (this model's name, unit, meaning), in the model's order.
STATES = {
    "Vt": ("vt_fps", "ft/s", "true airspeed"),
    "Alpha": ("alpha_rad", "rad", "angle of attack"),
    "Theta": ("theta_rad", "rad", "pitch attitude"),
    "Q": ("q_rad_s", "rad/s", "pitch rate"),
    "Beta": ("beta_rad", "rad", "sideslip"),
    "Phi": ("phi_rad", "rad", "bank"),
    "P": ("p_rad_s", "rad/s", "roll rate"),
    "Psi": ("psi_rad", "rad", "heading"),
    "R": ("r_rad_s", "rad/s", "yaw rate"),
    "Alt": ("altitude_ft", "ft", "altitude above sea level"),
}
#: JSBSim's input name -> (this model's name, unit, meaning).
INPUTS = {
    "ThtlCmd": ("throttle_norm", "norm", "throttle of both engines"),
    "DaCmd": ("aileron_rad", "rad", "aileron command, > 0 rolls right"),
    "DeCmd": ("elevator_rad", "rad", "elevator command, > 0 trailing edge down"),
    "DrCmd": ("rudder_rad", "rad", "rudder command, as fcs/rudder-cmd-norm"),
}
#: JSBSim's states this model leaves out (see the module text).
DROPPED = ("Latitude", "Longitude")
#: The surface inputs, in the FCC's order (aileron, elevator, rudder).
SURFACE_INPUTS = ("aileron_rad", "elevator_rad", "rudder_rad")

#: The states and inputs of each axis.
AXES = {
    "longitudinal": (("vt_fps", "alpha_rad", "theta_rad", "q_rad_s", "altitude_ft"),
                     ("throttle_norm", "elevator_rad")),
    "lateral": (("beta_rad", "phi_rad", "p_rad_s", "psi_rad", "r_rad_s"),
                ("aileron_rad", "rudder_rad")),
}


@dataclass(frozen=True)
class FullModel:
    """The linear model of the rigid aircraft at a trim (see the module text).

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        System (n, n), input (n, m), output (p, n) and feedthrough (p, m) matrices, in the units
        of :attr:`state_units` and :attr:`input_units` (per second for ``A`` and ``B``).
    x0 : numpy.ndarray
        (n,) the states at the trim.
    u0 : numpy.ndarray
        (m,) the inputs at the trim.
    states, inputs, outputs : tuple of str
        Names, each with its unit (``alpha_rad``).
    state_units, input_units, output_units : tuple of str
    trim : TrimResult or None
        The trim the model was taken at.
    command_scale_rad : numpy.ndarray
        (3,) radians per unit command norm (aileron, elevator, rudder).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    x0: np.ndarray
    u0: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    state_units: tuple[str, ...]
    input_units: tuple[str, ...]
    output_units: tuple[str, ...]
    trim: TrimResult | None = None
    command_scale_rad: np.ndarray | None = None

    def state_index(self, name: str) -> int:
        """Index of state ``name`` (``KeyError`` naming the states for an unknown one)."""
        try:
            return self.states.index(name)
        except ValueError:
            raise KeyError(f"unknown state {name!r}; states: {', '.join(self.states)}") from None

    def input_index(self, name: str) -> int:
        """Index of input ``name``."""
        try:
            return self.inputs.index(name)
        except ValueError:
            raise KeyError(f"unknown input {name!r}; inputs: {', '.join(self.inputs)}") from None

    def subsystem(self, axis: str) -> FullModel:
        """The ``"longitudinal"`` or ``"lateral"`` states and inputs alone (:data:`AXES`): the
        model an engineer takes where the axes decouple; the blocks left out are
        :meth:`cross_coupling`'s."""
        if axis not in AXES:
            raise KeyError(f"unknown axis {axis!r}; allowed: {', '.join(AXES)}")
        xs, us = AXES[axis]
        i = [self.state_index(s) for s in xs]
        j = [self.input_index(u) for u in us]
        io = [self.outputs.index(s) for s in xs]
        return FullModel(
            A=self.A[np.ix_(i, i)], B=self.B[np.ix_(i, j)], C=self.C[np.ix_(io, i)],
            D=self.D[np.ix_(io, j)], x0=self.x0[i], u0=self.u0[j], states=tuple(xs),
            inputs=tuple(us), outputs=tuple(self.outputs[k] for k in io),
            state_units=tuple(self.state_units[k] for k in i),
            input_units=tuple(self.input_units[k] for k in j),
            output_units=tuple(self.output_units[k] for k in io), trim=self.trim,
            command_scale_rad=self.command_scale_rad)

    def cross_coupling(self) -> dict[str, np.ndarray]:
        """The blocks between the axes: ``A_lon_lat`` (longitudinal rows, lateral columns),
        ``A_lat_lon``, ``B_lon_lat`` (longitudinal rows, aileron and rudder) and ``B_lat_lon``
        (lateral rows, throttle and elevator), in the model's units. Zero where the axes
        decouple."""
        (lx, lu), (tx, tu) = AXES["longitudinal"], AXES["lateral"]
        ix = {k: [self.state_index(s) for s in v] for k, v in (("lon", lx), ("lat", tx))}
        iu = {k: [self.input_index(u) for u in v] for k, v in (("lon", lu), ("lat", tu))}
        return {"A_lon_lat": self.A[np.ix_(ix["lon"], ix["lat"])],
                "A_lat_lon": self.A[np.ix_(ix["lat"], ix["lon"])],
                "B_lon_lat": self.B[np.ix_(ix["lon"], iu["lat"])],
                "B_lat_lon": self.B[np.ix_(ix["lat"], iu["lon"])]}

    def to_statespace(self, name: str = "gtm"):
        """The model as a python-control ``StateSpace`` with its states, inputs and outputs
        named (deviations from the trim :attr:`x0`, :attr:`u0`)."""
        import control

        return control.ss(self.A, self.B, self.C, self.D, states=list(self.states),
                          inputs=list(self.inputs), outputs=list(self.outputs), name=name)

    def as_dict(self) -> dict[str, object]:
        """JSON-ready: the matrices as nested lists, the trim point, names, units and the
        trim."""
        return {
            "A": self.A.tolist(), "B": self.B.tolist(), "C": self.C.tolist(),
            "D": self.D.tolist(), "x0": self.x0.tolist(), "u0": self.u0.tolist(),
            "states": list(self.states), "inputs": list(self.inputs),
            "outputs": list(self.outputs), "state_units": list(self.state_units),
            "input_units": list(self.input_units), "output_units": list(self.output_units),
            "command_scale_rad": (None if self.command_scale_rad is None
                                  else np.asarray(self.command_scale_rad).tolist()),
            "trim": self.trim.as_dict() if self.trim is not None else None,
            "equation": "x_dot = A (x - x0) + B (u - u0); y = C (x - x0) + D (u - u0) + x0",
            "axes": {k: {"states": list(v[0]), "inputs": list(v[1])} for k, v in AXES.items()},
        }

    def save_npz(self, path: str | Path) -> None:
        """Write the model to a ``.npz``: the arrays ``A``, ``B``, ``C``, ``D``, ``x0``, ``u0``,
        ``command_scale_rad``, the names and units as string arrays, and ``trim`` as JSON
        text (:meth:`load_npz` reads it back)."""
        trim_text = json.dumps(self.trim.as_dict() if self.trim is not None else None)
        with open(path, "wb") as fh:
            np.savez(fh, A=self.A, B=self.B, C=self.C, D=self.D, x0=self.x0, u0=self.u0,
                     command_scale_rad=(np.full(3, np.nan) if self.command_scale_rad is None
                                        else np.asarray(self.command_scale_rad)),
                     states=np.array(self.states), inputs=np.array(self.inputs),
                     outputs=np.array(self.outputs), state_units=np.array(self.state_units),
                     input_units=np.array(self.input_units),
                     output_units=np.array(self.output_units), trim=np.array(trim_text))

    @classmethod
    def load_npz(cls, path: str | Path) -> FullModel:
        """The model :meth:`save_npz` wrote."""
        with np.load(path, allow_pickle=False) as z:
            trim_dict = json.loads(str(z["trim"]))
            scale = z["command_scale_rad"]
            return cls(A=z["A"], B=z["B"], C=z["C"], D=z["D"], x0=z["x0"], u0=z["u0"],
                       states=tuple(str(s) for s in z["states"]),
                       inputs=tuple(str(s) for s in z["inputs"]),
                       outputs=tuple(str(s) for s in z["outputs"]),
                       state_units=tuple(str(s) for s in z["state_units"]),
                       input_units=tuple(str(s) for s in z["input_units"]),
                       output_units=tuple(str(s) for s in z["output_units"]),
                       trim=TrimResult(**trim_dict) if trim_dict else None,
                       command_scale_rad=None if np.isnan(scale).all() else scale)


#: The state properties the initial condition is written from, with their ``ic/`` names, in the
#: order they are written.
_IC_OF_STATE = (
    ("position/h-sl-ft", "ic/h-sl-ft"), ("velocities/vt-fps", "ic/vt-fps"),
    ("aero/alpha-rad", "ic/alpha-rad"), ("aero/beta-rad", "ic/beta-rad"),
    ("attitude/phi-rad", "ic/phi-rad"), ("attitude/theta-rad", "ic/theta-rad"),
    ("attitude/psi-rad", "ic/psi-true-rad"), ("velocities/p-rad_sec", "ic/p-rad_sec"),
    ("velocities/q-rad_sec", "ic/q-rad_sec"), ("velocities/r-rad_sec", "ic/r-rad_sec"),
)


def hold_trim_as_initial_condition(fdm: jsbsim.FGFDMExec) -> None:
    """Write the aircraft's current (trimmed) state into its initial condition and initialize
    from it, so that ``FGLinearization`` perturbs the trim and not the trim's first guess (see
    the module text).

    Raises
    ------
    RuntimeError
        If the state after initializing differs from the one written (it does not, to 1e-12).
    """
    before = [fdm[prop] for prop, _ in _IC_OF_STATE]
    for value, (_, ic) in zip(before, _IC_OF_STATE):
        fdm[ic] = value
    with model.quiet():
        fdm.run_ic()
    after = [fdm[prop] for prop, _ in _IC_OF_STATE]
    worst = max(abs(a - b) / max(1.0, abs(b)) for a, b in zip(after, before))
    if worst > 1e-9:
        raise RuntimeError(f"the trimmed state did not survive its initial condition "
                           f"(relative change {worst:.2g})")


def full_model_from_fdm(fdm: jsbsim.FGFDMExec, trimmed: TrimResult) -> FullModel:
    """Linearize an aircraft that has just been trimmed (its initial condition is set to the
    trim first, and the executive is left with its integration suspended: do not fly it
    afterwards).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The aircraft at its trim (as :func:`gtm_adaptive.plant.trim` leaves it).
    trimmed : TrimResult
        That trim.

    Returns
    -------
    FullModel
    """
    scales = model.command_scales_rad(fdm)
    hold_trim_as_initial_condition(fdm)
    with model.quiet():
        lin = jsbsim.FGLinearization(fdm)
    x_names, u_names, y_names = list(lin.x_names), list(lin.u_names), list(lin.y_names)
    missing = [n for n in (*STATES, *INPUTS) if n not in x_names + u_names]
    if missing:
        raise RuntimeError(f"FGLinearization gave no {', '.join(missing)} (states "
                           f"{x_names}, inputs {u_names})")
    ix = [x_names.index(n) for n in STATES]
    iu = [u_names.index(n) for n in INPUTS]
    if [y_names[i] for i in ix] != list(STATES):
        raise RuntimeError(f"FGLinearization's outputs {y_names} are not its states {x_names}")
    # per norm of command -> per radian of the FCC's command (the throttle stays in norm)
    per_unit = np.array([1.0, *(1.0 / scales)])
    a = np.asarray(lin.system_matrix)[np.ix_(ix, ix)]
    b = np.asarray(lin.input_matrix)[np.ix_(ix, iu)] * per_unit[np.newaxis, :]
    c, d = np.eye(len(ix)), np.zeros((len(ix), len(iu)))
    x0 = np.asarray(lin.x0, dtype=float)[ix]
    x0[list(STATES).index("Psi")] = math.remainder(x0[list(STATES).index("Psi")], 2 * math.pi)
    u0 = np.asarray(lin.u0, dtype=float)[iu] / per_unit
    names = [v[0] for v in STATES.values()]
    units = [v[1] for v in STATES.values()]
    return FullModel(A=a, B=b, C=c, D=d, x0=x0, u0=u0, states=tuple(names),
                     inputs=tuple(v[0] for v in INPUTS.values()), outputs=tuple(names),
                     state_units=tuple(units), input_units=tuple(v[1] for v in INPUTS.values()),
                     output_units=tuple(units), trim=trimmed, command_scale_rad=scales)


def linearize_full(condition: model.FlightCondition, *,
                   damage: Damage | None = None) -> FullModel:
    """Trim the aircraft at a flight condition and return its full linear model.

    Parameters
    ----------
    condition : FlightCondition
        Altitude and speed.
    damage : Damage, optional
        Trim and linearize the aircraft with this damage case at its severity.

    Returns
    -------
    FullModel

    Raises
    ------
    TrimError
        When the aircraft cannot be trimmed at the condition (the trim's own message).
    """
    fdm = model.load_fdm()
    try:
        trimmed = trim(fdm, condition, damage=damage)
    except TrimError as exc:
        raise TrimError(f"linearize: {exc}") from None
    return full_model_from_fdm(fdm, trimmed)
