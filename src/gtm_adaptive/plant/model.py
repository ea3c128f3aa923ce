"""The JSBSim model of the GTM-like twin-jet: loading, flight conditions, damage, coefficients.

The aircraft itself lives in ``aircraft/gtm/`` (JSBSim XML); this module loads it quietly and
names the properties the rest of the package reads and writes. Command properties are the
JSBSim standard ones (``fcs/aileron-cmd-norm`` ...), so JSBSim's trim and linearization drive
the same inputs as the flight-control computer.
"""

from __future__ import annotations

import contextlib
import ctypes
import io
import math
import os
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import jsbsim
import numpy as np

from gtm_adaptive.errors import UserError
from gtm_adaptive.paths import jsbsim_root
from gtm_adaptive.plant import damage

AIRCRAFT = "gtm"

# Commands written by the flight-control computer (norm, -1..1; throttles 0..1).
AILERON_CMD = "fcs/aileron-cmd-norm"  # > 0 rolls right
ELEVATOR_CMD = "fcs/elevator-cmd-norm"  # > 0 trailing edge down (nose down)
RUDDER_CMD = "fcs/rudder-cmd-norm"  # > 0 as the figures' rudder derivatives (CY > 0, Cn < 0)
PITCH_TRIM_CMD = "fcs/pitch-trim-cmd-norm"  # stabilizer, > 0 trailing edge down
THROTTLE_CMDS = ("fcs/throttle-cmd-norm[0]", "fcs/throttle-cmd-norm[1]")

# Radians that a command of norm 1 means (read from the aircraft, not duplicated here).
AILERON_MAX = "fcs/aileron-cmd-max-rad"
ELEVATOR_MAX = "fcs/elevator-cmd-max-rad"
RUDDER_MAX = "fcs/rudder-cmd-max-rad"
STABILIZER_MAX = "fcs/stabilizer-cmd-max-rad"

# Surface positions, radians.
SURFACES = (
    "fcs/left-aileron-pos-rad",
    "fcs/right-aileron-pos-rad",
    "fcs/left-spoiler-pos-rad",
    "fcs/right-spoiler-pos-rad",
    "fcs/elevator-pos-rad",
    "fcs/stabilizer-pos-rad",
    "fcs/rudder-pos-rad",
)
LEFT_AILERON_TEST_OFFSET = "fcs/left-aileron-test-offset-rad"

# Damage (computed inside the aircraft from the simulation time): the arming properties of
# gtm_adaptive.plant.damage, and the state of the case the aircraft arms by default.
DAMAGE_TRIGGER = damage.TRIGGER_TIME
DAMAGE_SEVERITY = damage.SEVERITY_CMD
DAMAGE_STATE = damage.CASES[damage.DEFAULT_CASE].state_property
NEVER = damage.NEVER_S

# Aerodynamic reference point (25 % MAC) in the structural frame, inches: gtm.xml's AERORP.
AERORP_IN = np.array([1100.0, 0.0, 0.0])

# Limits of the flight-condition input (the envelope the aero data are meant for).
ALTITUDE_RANGE_FT = (0.0, 50000.0)
MACH_RANGE = (0.1, 0.9)
KCAS_RANGE = (60.0, 450.0)
# Bank and flight-path angle of a manoeuvring trim (JSBSim's turn trim takes |bank| < 89.4 deg).
BANK_RANGE_DEG = (-80.0, 80.0)
GAMMA_RANGE_DEG = (-20.0, 20.0)


@contextmanager
def quiet() -> Iterator[list[str]]:
    """Silence JSBSim's console output (C++ ``stdout``/``stderr``) for the block.

    Yields
    ------
    list of str
        Filled, when the block ends, with the non-empty lines JSBSim printed, so that a caller
        can put them into an error message.
    """
    captured: list[str] = []
    sys.stdout.flush()
    sys.stderr.flush()
    libc = ctypes.CDLL(None)
    saved = (os.dup(1), os.dup(2))
    # JSBSim's binding prints some of its messages through Python's sys.stdout, the C++ core
    # through file descriptors 1 and 2: catch both.
    py_out = io.StringIO()
    with tempfile.TemporaryFile(mode="w+b") as sink:
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)
        try:
            with contextlib.redirect_stdout(py_out), contextlib.redirect_stderr(py_out):
                yield captured
        finally:
            libc.fflush(None)
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
            sink.seek(0)
            text = py_out.getvalue() + sink.read().decode(errors="replace")
            captured.extend(line.strip() for line in text.splitlines() if line.strip())


def load_fdm(dt: float = 1.0 / 120.0) -> jsbsim.FGFDMExec:
    """Load the GTM-like twin-jet into a new JSBSim executive, quietly.

    Parameters
    ----------
    dt : float
        Integration step, s (default 1/120 s).

    Returns
    -------
    jsbsim.FGFDMExec
        The executive with the aircraft loaded, debug level 0 and no output files; set initial
        conditions (``ic/...``) and call ``run_ic()`` next, or use :func:`set_condition`.
    """
    if not (0.0 < dt <= 0.1):
        raise UserError(f"dt: the integration step must be in (0, 0.1] s, got {dt!r}")
    with quiet():
        fdm = jsbsim.FGFDMExec(str(jsbsim_root()), None)
        fdm.set_debug_level(0)
        fdm.disable_output()
        if not fdm.load_model(AIRCRAFT):
            raise RuntimeError(
                f"JSBSim could not load the aircraft '{AIRCRAFT}' from {jsbsim_root()}")
        fdm.set_dt(dt)
    return fdm


@dataclass(frozen=True)
class FlightCondition:
    """A steady flight condition to trim at: straight and level unless a bank or a flight-path
    angle is given.

    Parameters
    ----------
    altitude_ft : float
        Pressure altitude above sea level, ft, in [0, 50,000].
    mach : float or None
        Mach number in [0.1, 0.9]; give exactly one of ``mach`` and ``kcas``.
    kcas : float or None
        Calibrated airspeed, kt, in [60, 450].
    bank_deg : float
        Bank angle of a steady coordinated turn, deg, in [-80, 80] (> 0 right wing down,
        turning right); 0: no turn.
    gamma_deg : float
        Flight-path angle, deg, in [-20, 20] (> 0 climbing); 0: level.
    """

    altitude_ft: float = 15000.0
    mach: float | None = 0.6
    kcas: float | None = None
    bank_deg: float = 0.0
    gamma_deg: float = 0.0

    def __post_init__(self) -> None:
        _check_range("altitude_ft", self.altitude_ft, ALTITUDE_RANGE_FT, "ft")
        if (self.mach is None) == (self.kcas is None):
            raise UserError(
                "mach/kcas: give exactly one of mach and kcas "
                f"(got mach={self.mach!r}, kcas={self.kcas!r})"
            )
        if self.mach is not None:
            _check_range("mach", self.mach, MACH_RANGE, "")
        else:
            _check_range("kcas", self.kcas, KCAS_RANGE, "kt")
        _check_range("bank_deg", self.bank_deg, BANK_RANGE_DEG, "deg")
        _check_range("gamma_deg", self.gamma_deg, GAMMA_RANGE_DEG, "deg")

    @property
    def manoeuvring(self) -> bool:
        """Whether the trim is a turn or a climb/descent (not straight and level)."""
        return self.bank_deg != 0.0 or self.gamma_deg != 0.0

    def describe(self) -> str:
        """A short text such as ``15,000 ft, Mach 0.60`` (``, 45 deg bank, 3 deg climb``)."""
        speed = f"Mach {self.mach:.2f}" if self.mach is not None else f"{self.kcas:.0f} KCAS"
        text = f"{self.altitude_ft:,.0f} ft, {speed}"
        if self.bank_deg != 0.0:
            text += f", {self.bank_deg:g} deg bank"
        if self.gamma_deg != 0.0:
            text += (f", {self.gamma_deg:g} deg climb" if self.gamma_deg > 0
                     else f", {-self.gamma_deg:g} deg descent")
        return text


def _check_range(name: str, value: object, bounds: tuple[float, float], unit: str) -> None:
    lo, hi = bounds
    suffix = f" {unit}" if unit else ""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise UserError(f"{name}: must be a number in [{lo:g}, {hi:g}]{suffix}, got {value!r}")
    if not lo <= value <= hi:
        raise UserError(f"{name}: {value:g}{suffix} is outside the allowed range "
                        f"[{lo:g}, {hi:g}]{suffix}")


def set_damage(fdm: jsbsim.FGFDMExec, *, trigger_time_s: float | None,
               severity: float = 1.0) -> None:
    """Schedule (or cancel) the left wing-tip loss.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded aircraft.
    trigger_time_s : float or None
        Simulation time of the loss, s; ``None`` means never. A time at or before the current
        simulation time makes the aircraft damaged from the next step on.
    severity : float
        Size of the loss, 0..1 (1 is the 25 % wing-tip case of the figures).
    """
    if not 0.0 <= severity <= 1.0:
        raise UserError(f"severity: must be in [0, 1], got {severity!r}")
    fdm[DAMAGE_TRIGGER] = NEVER if trigger_time_s is None else float(trigger_time_s)
    fdm[DAMAGE_SEVERITY] = float(severity)


def set_condition(fdm: jsbsim.FGFDMExec, condition: FlightCondition, *,
                  alpha_deg: float = 4.0) -> None:
    """Write the initial condition and initialize the model (engines running).

    The bank is written before the flight-path angle: JSBSim's initial condition keeps the body
    velocities when the bank changes (so the flight path would tilt with it) and keeps the bank
    when the flight path changes.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded aircraft.
    condition : FlightCondition
        Altitude and speed.
    alpha_deg : float
        Initial angle of attack, deg (the trim's first guess).
    """
    fdm["ic/h-sl-ft"] = condition.altitude_ft
    if condition.mach is not None:
        fdm["ic/mach"] = condition.mach
    else:
        fdm["ic/vc-kts"] = condition.kcas
    fdm["ic/alpha-deg"] = alpha_deg
    fdm["ic/beta-deg"] = 0.0
    fdm["ic/gamma-deg"] = 0.0
    fdm["ic/phi-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    if condition.manoeuvring:
        fdm["ic/phi-deg"] = condition.bank_deg
        fdm["ic/gamma-deg"] = condition.gamma_deg
    for axis in ("p", "q", "r"):
        fdm[f"ic/{axis}-rad_sec"] = 0.0
    fdm["propulsion/set-running"] = -1
    with quiet():
        fdm.run_ic()


def command_scales_rad(fdm: jsbsim.FGFDMExec) -> np.ndarray:
    """Radians per unit norm of the [aileron, elevator, rudder] commands.

    Returns
    -------
    numpy.ndarray
        Shape (3,): the aircraft's ``fcs/*-cmd-max-rad`` properties.
    """
    return np.array([fdm[AILERON_MAX], fdm[ELEVATOR_MAX], fdm[RUDDER_MAX]])


@dataclass(frozen=True)
class AeroCoefficients:
    """Aerodynamic coefficients of the running model, about the 25 % MAC reference point.

    ``CL``, ``CD``, ``CY`` are the stability/wind-axis lift, drag and side-force coefficients
    (side force along body y, which equals the wind-axis value at beta = 0); ``CX``, ``CZ`` the
    body-axis force coefficients; ``Cl``, ``Cm``, ``Cn`` the body-axis moment coefficients.
    """

    CL: float
    CD: float
    CY: float
    CX: float
    CZ: float
    Cl: float
    Cm: float
    Cn: float

    def as_dict(self) -> dict[str, float]:
        """The coefficients by name."""
        return dict(self.__dict__)


def aero_coefficients(fdm: jsbsim.FGFDMExec) -> AeroCoefficients:
    """Read the aerodynamic coefficients from the model's forces and moments.

    The coefficients come from JSBSim's computed aerodynamic forces (``forces/f?x-aero-lbs``)
    and moments about the CG (``moments/?-aero-lbsft``), divided by q-bar, S and b or c-bar,
    with the moments transferred from the current CG to the 25 % MAC point. They are not read
    back from the aircraft's tables, so they check what JSBSim actually applies.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A model that has run at least one step (or ``run_ic``) at the state of interest.

    Returns
    -------
    AeroCoefficients
    """
    qbar = fdm["aero/qbar-psf"]
    s = fdm["metrics/Sw-sqft"]
    b = fdm["metrics/bw-ft"]
    cbar = fdm["metrics/cbarw-ft"]
    force = np.array([fdm["forces/fbx-aero-lbs"], fdm["forces/fby-aero-lbs"],
                      fdm["forces/fbz-aero-lbs"]])
    moment_cg = np.array([fdm["moments/l-aero-lbsft"], fdm["moments/m-aero-lbsft"],
                          fdm["moments/n-aero-lbsft"]])
    cg_in = np.array([fdm["inertia/cg-x-in"], fdm["inertia/cg-y-in"], fdm["inertia/cg-z-in"]])
    # Structural (x aft, y right, z up, in) to body (x fwd, y right, z down, ft).
    d = AERORP_IN - cg_in
    r_ref = np.array([-d[0], d[1], -d[2]]) / 12.0  # reference point relative to the CG, body ft
    moment_ref = moment_cg - np.cross(r_ref, force)
    alpha = fdm["aero/alpha-rad"]
    beta = fdm["aero/beta-rad"]
    qs = qbar * s
    cx, cy, cz = force / qs
    # Stability axes: lift and drag from the body forces at alpha (side force along body y).
    ca, sa = math.cos(alpha), math.sin(alpha)
    lift = -(cz * ca - cx * sa)
    drag_stab = -(cx * ca + cz * sa)
    drag = drag_stab * math.cos(beta) - cy * math.sin(beta)
    return AeroCoefficients(
        CL=lift, CD=drag, CY=cy, CX=cx, CZ=cz,
        Cl=moment_ref[0] / (qs * b), Cm=moment_ref[1] / (qs * cbar), Cn=moment_ref[2] / (qs * b),
    )
