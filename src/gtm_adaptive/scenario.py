"""Scenario files: what a flight is (trim, damage, commands, controller, outputs), in TOML.

A scenario is a TOML file under ``scenarios/`` (the keys, units, defaults and ranges are listed in
``scenarios/README.md``). :func:`load_scenario` reads one, fills in every default, checks every
key, type and range (and the checks that involve several keys), and returns a frozen
:class:`Scenario`. Any problem raises :class:`~gtm_adaptive.errors.ScenarioError` whose message
names the file, the full key (``controller.reference_model_rad_s[1]``), what was given and what is
allowed.

Human-facing angles and rates in the file are in degrees and deg/s with the unit in the key name
(``amplitude_deg_s``); the dataclasses also expose them in radians (``amplitude_rad_s``), converted
by :func:`deg_to_rad` only. Per-axis lists are always ordered ``[p, q, r]`` (roll, pitch, yaw).

Command-line overrides (``--set key.sub=value``) are strings ``dotted.key=value``; the value is read
as a TOML value (``0.1``, ``true``, ``"fixed"``, ``[1.0, 2.0]``) and text that is not TOML is taken
as a string (``adaptation.mode=fixed``). An element of a list is addressed by its index
(``adaptation.gamma[1]=500``, ``commands.q[0].amplitude_deg_s=5``). Overrides are applied to the
file's contents before validation, so they pass the same checks.
"""

from __future__ import annotations

import difflib
import json
import math
import re
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gtm_adaptive.delay import delay_steps
from gtm_adaptive.errors import ScenarioError, UserError
from gtm_adaptive.fcc.laws import DEFAULT_LAW, law_names
from gtm_adaptive.paths import aircraft_dir, scenarios_dir
from gtm_adaptive.plant.damage import DEFAULT_CASE, case_names

AXES = ("p", "q", "r")
DEFAULT_SCENARIO = "damaged_metrics_driven.toml"

_DEG = math.pi / 180.0
_REL_TOL_STEPS = 1e-9


def deg_to_rad(value: float) -> float:
    """Degrees (or deg/s) to radians (or rad/s): the one conversion used by scenario values."""
    return float(value) * _DEG


# ---------------------------------------------------------------------------------------------
# Schema
# ---------------------------------------------------------------------------------------------

_REQUIRED = object()  # default of a key that must be given
_UNSET = object()  # default of an optional key: absent means "not given" (None in the dataclass)


@dataclass(frozen=True)
class _Key:
    """One key of a table: its type, default, range and meaning.

    ``kind`` is one of ``float``, ``int``, ``bool``, ``str``, ``choice`` (a string from
    ``choices``), ``floats`` (a list of ``length`` floats, or of any length when ``length`` is
    None) and ``choices`` (a list of distinct strings from ``choices``). The range applies to the
    value, or to each item of a list: ``lo``/``hi`` with ``lo_open``/``hi_open`` for strict bounds.
    """

    name: str
    kind: str
    default: Any
    doc: str
    unit: str = ""
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    choices: tuple[str, ...] = ()
    length: int | None = None

    def range_text(self) -> str:
        if self.kind in ("choice", "choices"):
            return "one of " + ", ".join(json.dumps(c) for c in self.choices)
        parts = []
        if self.lo is not None and self.hi is not None:
            parts.append(
                f"{_num(self.lo)} {'<' if self.lo_open else '<='} x "
                f"{'<' if self.hi_open else '<='} {_num(self.hi)}"
            )
        elif self.lo is not None:
            parts.append(f"x {'>' if self.lo_open else '>='} {_num(self.lo)}")
        elif self.hi is not None:
            parts.append(f"x {'<' if self.hi_open else '<='} {_num(self.hi)}")
        return parts[0] if parts else "any value"

    def type_text(self) -> str:
        return {
            "float": "a number",
            "int": "an integer",
            "bool": "a boolean (true or false)",
            "str": "a string",
            "choice": "a string",
            "floats": (
                f"a list of {self.length} numbers [p, q, r]" if self.length == 3
                else "a list of numbers"
            ),
            "choices": "a list of strings",
        }[self.kind]


def _num(x: float) -> str:
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    return repr(x)


def _f(name, default, doc, unit="", lo=None, hi=None, lo_open=False, hi_open=False) -> _Key:
    return _Key(name, "float", default, doc, unit, lo, hi, lo_open, hi_open)


def _f3(name, default, doc, unit="", lo=None, hi=None, lo_open=False, hi_open=False) -> _Key:
    return _Key(name, "floats", default, doc, unit, lo, hi, lo_open, hi_open, length=3)


def _c(name, default, choices, doc) -> _Key:
    return _Key(name, "choice", default, doc, choices=tuple(choices))


_TOP = (
    _Key("name", "str", None, "Name of the flight, used in logs and output file names.",
         "", choices=()),
    _Key("description", "str", "", "Free text describing the scenario."),
    _f("duration_s", 40.0, "Length of the flight.", "s", 0.0, 3600.0, lo_open=True),
    _f("delay_s", 0.0, "Transport delay added between the FCC's surface commands and the "
       "aircraft's actuator inputs.", "s", 0.0, 1.0),
    _c("delay_mode", "exact", ("exact", "interpolate"),
       "exact: delay_s must be a whole number of steps (relative tolerance 1e-9), else the "
       "scenario is refused; interpolate: a delay between steps is linearly interpolated "
       "between the two neighbouring delayed commands."),
    _f("rate_hz", 120.0, "Simulation and FCC rate (one FCC step per JSBSim step).", "Hz",
       20.0, 1000.0),
)

_SECTIONS: dict[str, tuple[_Key, ...]] = {
    "aircraft": (
        _Key("model", "str", "gtm", "JSBSim model: a folder aircraft/<model>/<model>.xml."),
        _f("actuator_bandwidth_rad_s", 20.0, "First-order lag C of the primary-surface "
           "actuators, C/(s + C) (ailerons, roll spoilers, elevator, rudder): the aircraft's "
           "fcs/actuator-bandwidth-rad_s.", "rad/s", 1.0, 10000.0),
        _f("aileron_rate_limit_deg_s", 55.0, "Aileron actuator rate limit.", "deg/s", 1.0,
           100000.0),
        _f("spoiler_rate_limit_deg_s", 60.0, "Roll-spoiler actuator rate limit.", "deg/s", 1.0,
           100000.0),
        _f("elevator_rate_limit_deg_s", 40.0, "Elevator actuator rate limit.", "deg/s", 1.0,
           100000.0),
        _f("rudder_rate_limit_deg_s", 50.0, "Rudder actuator rate limit.", "deg/s", 1.0,
           100000.0),
    ),
    "trim": (
        _f("altitude_ft", 15000.0, "Trim altitude (pressure altitude above sea level).", "ft",
           1000.0, 45000.0),
        _f("mach", 0.6, "Trim Mach number. Give exactly one of mach and kcas; giving kcas drops "
           "the default mach.", "", 0.2, 0.9),
        _f("kcas", _UNSET, "Trim calibrated airspeed, instead of mach.", "kt", 100.0, 400.0),
    ),
    "damage": (
        _Key("enabled", "bool", False, "Whether the left wing tip is lost during the flight."),
        _f("time_s", 2.0, "Time of the damage; must be before the end (duration_s).", "s",
           0.0, None),
        _f("severity", 1.0, "Fraction of the damage: 1 is the loss of 25 % of the left wing "
           "(span), 0 none; aerodynamic and mass effects scale with it.", "", 0.0, 1.0),
        _c("case", DEFAULT_CASE, case_names(), "The damage case (gtm_adaptive.plant.damage)."),
    ),
    "controller": (
        _f3("reference_model_rad_s", (3.5, 2.5, 2.0), "First-order reference-model "
            "frequencies omega_m (eq 20) for [p, q, r].", "rad/s", 0.1, 20.0),
        _f("pi_zeta", 1.0 / math.sqrt(2.0), "Damping ratio of the PI error dynamics used to "
           "derive kp and ki.", "", 0.1, 2.0),
        _f3("pi_omega_n_rad_s", _UNSET, "Natural frequencies of the PI error dynamics for "
            "[p, q, r]; default: reference_model_rad_s.", "rad/s", 0.1, 20.0),
        _f3("kp", _UNSET, "Proportional gains (eq 21) for [p, q, r]; default 2 pi_zeta "
            "pi_omega_n_rad_s.", "1/s", 0.0, None, lo_open=True),
        _f3("ki", _UNSET, "Integral gains (eq 21) for [p, q, r]; default pi_omega_n_rad_s^2.",
            "1/s^2", 0.0, None, lo_open=True),
        _f3("lyapunov_q", (1.0, 1.0, 1.0), "Per-axis weight q_j of Q = q_j I (2x2) in the "
            "Lyapunov equation P A_c + A_c' P = -Q that defines P for the adaptive law.", "",
            0.0, None, lo_open=True),
    ),
    "adaptation": (
        _c("law", DEFAULT_LAW, law_names(), "The adaptive law (gtm_adaptive.fcc.laws)."),
        _c("mode", "tuned", ("off", "fixed", "tuned"),
           "off: baseline controller (no u_ad); fixed: MRAC with constant gamma; tuned: MRAC "
           "with gamma re-computed each tuner window to hold tuner.target_pm_deg."),
        _f3("gamma", (1000.0, 1000.0, 1000.0), "Adaptive gain per axis [p, q, r]: the constant "
            "value (fixed), or the value during the first tuner window for a tuned axis.", "",
            0.0, 1.0e6, lo_open=True),
        _c("basis", "rates_angles", ("rates_angles",),
           "Basis beta(x) of u_ad = W' beta: s [1, p, q, r, alpha - alpha_trim, "
           "beta - beta_trim, phi - phi_trim] (a bias and linear neurons)."),
        _f("basis_scale", 0.6, "Scale s of the basis beta. It sets alpha_0 = mean beta' beta "
           "(about s^2, the bias term dominates) and so the meaning of a fixed gamma: 0.6 gives "
           "alpha_0 about 0.37 on the damaged pitch doublet, where gamma = 1000 is the paper's "
           "low-margin case (about 21.5 deg).", "", 0.0, None, lo_open=True),
        _f("basis_state_scale", 1.0, "Weight k of the state neurons against the bias neuron: "
           "beta = s [1, k p, k q, k r, k (alpha - alpha_trim), ...]. 1 takes the rates (rad/s) "
           "and angle deviations (rad) as they are; 0 leaves the bias alone, for which the BLSA "
           "linear equivalent (eq 27) is exact. The README's basis study shows how it moves the "
           "tolerated delay.", "", 0.0, 1.0e3),
        _f("weight_limit", 1000.0, "Projection bound on the norm of each axis' weight vector "
           "W_j (inf: no bound).", "", 0.0, math.inf, lo_open=True),
        _c("integration", "euler", ("euler",),
           "Integration of the adaptive law dW/dt = -gamma beta e' P b over a step: forward "
           "Euler, W(k+1) = W(k) + dt dW/dt(k), with u_ad(k) from W(k)."),
    ),
    "tuner": (
        _f("target_pm_deg", 45.0, "Phase margin of the ideal open loop (eq 30) that the tuner "
           "holds; must be reachable with the axis' PI gains (about 65.5 deg with the default "
           "pitch gains).", "deg", 0.0, 90.0, lo_open=True, hi_open=True),
        _f("window_s", 0.65, "Tuner window T (eq 26): alpha_0 is the mean of beta' beta over "
           "round(window_s rate_hz) steps; at least two steps.", "s", 0.0, 60.0, lo_open=True),
        _Key("axes", "choices", ("q",), "Axes the BLSA analysis runs on (their gamma is tuned "
             "and, with fixed gains, their margins are estimated); distinct, at least one.",
             choices=AXES),
        _c("apply_to", "all", ("all", "tuned"),
           "all: the tuned gamma is the one scalar gamma of the adaptive law (eq 10), so the "
           "axes not analysed follow it (the smallest of the tuned axes' gammas), as in the "
           "paper, which analyses pitch only; tuned: only the analysed axes change, the others "
           "keep adaptation.gamma."),
        _f("gamma_min", 1.0, "Lower clamp of the tuned gamma.", "", 0.0, None, lo_open=True),
        _f("gamma_max", 1.0e5, "Upper clamp of the tuned gamma; above gamma_min.", "", 0.0,
           None, lo_open=True),
    ),
    "sensors": (
        _Key("noise", "bool", False, "Add seeded white noise to the measurements."),
        _Key("seed", "int", 0, "Seed of the noise generator.", "", 0, 2**63 - 1),
        _f("rate_noise_rad_s", 1.0e-4, "Standard deviation of the body-rate noise.", "rad/s",
           0.0, 1.0),
        _f("angle_noise_rad", 1.0e-4, "Standard deviation of the angle (alpha, beta, bank) "
           "noise.", "rad", 0.0, 1.0),
    ),
    "limits": (
        _f("max_rate_deg_s", 60.0, "Departure when any |p|, |q|, |r| exceeds this.", "deg/s",
           0.0, 360.0, lo_open=True),
        _f("max_bank_deg", 75.0, "Departure when |bank angle| exceeds this.", "deg", 0.0, 180.0,
           lo_open=True),
        _f("max_pitch_deg", 45.0, "Departure when |pitch angle| exceeds this.", "deg", 0.0,
           90.0, lo_open=True),
        _f("max_alpha_deg", 20.0, "Departure when the angle of attack exceeds this.", "deg",
           0.0, 90.0, lo_open=True),
        _f("min_alpha_deg", -10.0, "Departure when the angle of attack falls below this.",
           "deg", -90.0, 0.0, hi_open=True),
        _f("min_altitude_ft", 500.0, "Departure below this altitude; below trim.altitude_ft.",
           "ft", 0.0, None),
        _f("max_beta_deg", 20.0, "Departure when |sideslip| exceeds this.", "deg", 0.0, 90.0,
           lo_open=True),
    ),
    "outputs": (
        _Key("mcap", "bool", True, "Record the flight to an MCAP file."),
        _Key("directory", "str", "flights", "Folder for recordings (relative to the current "
             "folder unless absolute)."),
        _c("rerun", "off", ("off", "spawn", "serve", "save"),
           "Rerun viewer: off, spawn a viewer, serve to a web viewer, or save an .rrd file."),
    ),
}

_COMMAND_KEYS = (
    _c("kind", _REQUIRED, ("doublet", "step"),
       "doublet: +amplitude for half_period_s then -amplitude for half_period_s; step: "
       "amplitude from start_s on (for duration_s if given)."),
    _f("start_s", 0.0, "Start time of the element.", "s", 0.0, None),
    _f("amplitude_deg_s", _REQUIRED, "Rate command amplitude (sign gives the direction; for a "
       "doublet, the first half).", "deg/s", -30.0, 30.0),
    _f("half_period_s", _REQUIRED, "Doublet only: length of each half.", "s", 0.0, 30.0,
       lo_open=True),
    _f("duration_s", _UNSET, "Step only: how long the step is held; absent: to the end.", "s",
       0.0, None, lo_open=True),
)
_COMMAND_KEYS_BY_KIND = {
    "doublet": ("kind", "start_s", "amplitude_deg_s", "half_period_s"),
    "step": ("kind", "start_s", "amplitude_deg_s", "duration_s"),
}
_DEFAULT_COMMANDS: dict[str, tuple[dict[str, Any], ...]] = {
    "p": (),
    "q": ({"kind": "doublet", "start_s": 5.0, "amplitude_deg_s": 3.0, "half_period_s": 2.5},),
    "r": (),
}

_TABLE_ORDER = ("aircraft", "trim", "damage", "commands", "controller", "adaptation", "tuner",
                "sensors", "limits", "outputs")


def schema() -> dict[str, tuple[_Key, ...]]:
    """The keys of every table, for documentation and checks.

    Returns
    -------
    dict
        ``""`` for the top-level keys, each table's name for its keys, and ``"commands.<axis>"``
        for the keys of a command element.
    """
    out: dict[str, tuple[_Key, ...]] = {"": _TOP}
    out.update(_SECTIONS)
    out["commands.<axis>"] = _COMMAND_KEYS
    return out


# ---------------------------------------------------------------------------------------------
# The scenario dataclasses
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Aircraft:
    """``[aircraft]``: which JSBSim model flies, and its actuators."""

    model: str
    actuator_bandwidth_rad_s: float
    aileron_rate_limit_deg_s: float
    spoiler_rate_limit_deg_s: float
    elevator_rate_limit_deg_s: float
    rudder_rate_limit_deg_s: float

    def jsbsim_properties(self) -> dict[str, float]:
        """The aircraft properties these settings write (SI / radians)."""
        return {
            "fcs/actuator-bandwidth-rad_s": self.actuator_bandwidth_rad_s,
            "fcs/aileron-rate-limit-rad_s": deg_to_rad(self.aileron_rate_limit_deg_s),
            "fcs/spoiler-rate-limit-rad_s": deg_to_rad(self.spoiler_rate_limit_deg_s),
            "fcs/elevator-rate-limit-rad_s": deg_to_rad(self.elevator_rate_limit_deg_s),
            "fcs/rudder-rate-limit-rad_s": deg_to_rad(self.rudder_rate_limit_deg_s),
        }


@dataclass(frozen=True)
class Trim:
    """``[trim]``: the flight condition the aircraft is trimmed at; one of mach and kcas is set."""

    altitude_ft: float
    mach: float | None
    kcas: float | None


@dataclass(frozen=True)
class Damage:
    """``[damage]``: the damage case, its time and severity."""

    enabled: bool
    time_s: float
    severity: float
    case: str


@dataclass(frozen=True)
class CommandElement:
    """One element of a rate command: a doublet or a step (amplitude in deg/s in the file).

    A doublet is +amplitude on [start_s, start_s + half_period_s) and -amplitude on
    [start_s + half_period_s, start_s + 2 half_period_s); a step is amplitude on
    [start_s, start_s + duration_s), or from start_s on when ``duration_s`` is None.
    """

    kind: str
    start_s: float
    amplitude_deg_s: float
    half_period_s: float | None = None
    duration_s: float | None = None

    @property
    def amplitude_rad_s(self) -> float:
        return deg_to_rad(self.amplitude_deg_s)

    @property
    def end_s(self) -> float:
        """Time after which the element is zero (inf for a step held to the end)."""
        if self.kind == "doublet":
            return self.start_s + 2.0 * float(self.half_period_s)
        return math.inf if self.duration_s is None else self.start_s + self.duration_s

    def value_rad_s(self, t: np.ndarray) -> np.ndarray:
        """The element's command at times ``t`` (s), in rad/s."""
        t = np.asarray(t, dtype=float)
        a = self.amplitude_rad_s
        on = (t >= self.start_s) & (t < self.end_s)
        if self.kind == "doublet":
            first = t < self.start_s + float(self.half_period_s)
            return np.where(on, np.where(first, a, -a), 0.0)
        return np.where(on, a, 0.0)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "start_s": self.start_s,
                               "amplitude_deg_s": self.amplitude_deg_s}
        if self.half_period_s is not None:
            out["half_period_s"] = self.half_period_s
        if self.duration_s is not None:
            out["duration_s"] = self.duration_s
        return out


@dataclass(frozen=True)
class Commands:
    """``[commands]``: the pilot rate commands per axis, each the sum of its elements."""

    p: tuple[CommandElement, ...] = ()
    q: tuple[CommandElement, ...] = ()
    r: tuple[CommandElement, ...] = ()

    def axis(self, name: str) -> tuple[CommandElement, ...]:
        return {"p": self.p, "q": self.q, "r": self.r}[name]

    def rate_command(self, t: float) -> tuple[float, float, float]:
        """The rate command ``(p, q, r)`` in rad/s at time ``t`` (s)."""
        out = []
        for elements in (self.p, self.q, self.r):
            total = 0.0
            for e in elements:
                if e.start_s <= t < e.end_s:
                    if e.kind == "doublet" and t >= e.start_s + float(e.half_period_s):
                        total -= e.amplitude_rad_s
                    else:
                        total += e.amplitude_rad_s
            out.append(total)
        return (out[0], out[1], out[2])

    def rate_command_array(self, t: np.ndarray) -> np.ndarray:
        """The rate commands at times ``t`` (s, shape (N,)), in rad/s, shape (N, 3): [p, q, r]."""
        t = np.asarray(t, dtype=float).reshape(-1)
        out = np.zeros((t.size, 3))
        for j, elements in enumerate((self.p, self.q, self.r)):
            for e in elements:
                out[:, j] += e.value_rad_s(t)
        return out


@dataclass(frozen=True)
class Controller:
    """``[controller]``: reference model, PI gains (always filled in) and the Lyapunov weights."""

    reference_model_rad_s: tuple[float, float, float]
    pi_zeta: float
    pi_omega_n_rad_s: tuple[float, float, float]
    kp: tuple[float, float, float]
    ki: tuple[float, float, float]
    lyapunov_q: tuple[float, float, float]

    @property
    def kp_resolved(self) -> tuple[float, float, float]:
        """The proportional gains in use (the same as ``kp``, which is always filled in)."""
        return self.kp

    @property
    def ki_resolved(self) -> tuple[float, float, float]:
        """The integral gains in use (the same as ``ki``, which is always filled in)."""
        return self.ki


@dataclass(frozen=True)
class Adaptation:
    """``[adaptation]``: the adaptive law."""

    law: str
    mode: str
    gamma: tuple[float, float, float]
    basis: str
    basis_scale: float
    basis_state_scale: float
    weight_limit: float
    integration: str

    @property
    def enabled(self) -> bool:
        return self.mode != "off"

    def law_settings(self, name: str | None = None) -> dict[str, float]:
        """The values of a law's own keys (default: the selected law); none are declared yet."""
        return {}


@dataclass(frozen=True)
class Tuner:
    """``[tuner]``: the metrics-driven gain tuner (used when ``adaptation.mode = "tuned"``)."""

    target_pm_deg: float
    window_s: float
    axes: tuple[str, ...]
    apply_to: str
    gamma_min: float
    gamma_max: float

    @property
    def target_pm_rad(self) -> float:
        return deg_to_rad(self.target_pm_deg)

    @property
    def axis_indices(self) -> tuple[int, ...]:
        return tuple(AXES.index(a) for a in self.axes)


@dataclass(frozen=True)
class Sensors:
    """``[sensors]``: measurement noise."""

    noise: bool
    seed: int
    rate_noise_rad_s: float
    angle_noise_rad: float


@dataclass(frozen=True)
class Limits:
    """``[limits]``: departure bounds (degrees and feet in the file; radians as properties)."""

    max_rate_deg_s: float
    max_bank_deg: float
    max_pitch_deg: float
    max_alpha_deg: float
    min_alpha_deg: float
    min_altitude_ft: float
    max_beta_deg: float

    @property
    def max_rate_rad_s(self) -> float:
        return deg_to_rad(self.max_rate_deg_s)

    @property
    def max_bank_rad(self) -> float:
        return deg_to_rad(self.max_bank_deg)

    @property
    def max_pitch_rad(self) -> float:
        return deg_to_rad(self.max_pitch_deg)

    @property
    def max_alpha_rad(self) -> float:
        return deg_to_rad(self.max_alpha_deg)

    @property
    def min_alpha_rad(self) -> float:
        return deg_to_rad(self.min_alpha_deg)

    @property
    def max_beta_rad(self) -> float:
        return deg_to_rad(self.max_beta_deg)


@dataclass(frozen=True)
class Outputs:
    """``[outputs]``: recording and viewing."""

    mcap: bool
    directory: str
    rerun: str


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: every default filled in.

    ``source`` (the file, or ``"<string>"``) and ``source_text`` (the file's text as read) are
    kept for logs and do not take part in comparisons; ``overrides`` lists the ``--set``
    strings applied. Build one with :func:`load_scenario` or :func:`parse_scenario` (the schema
    holds the defaults: ``parse_scenario("")`` is the all-defaults scenario).
    """

    name: str
    description: str
    duration_s: float
    delay_s: float
    delay_mode: str
    rate_hz: float
    aircraft: Aircraft
    trim: Trim
    damage: Damage
    commands: Commands
    controller: Controller
    adaptation: Adaptation
    tuner: Tuner
    sensors: Sensors
    limits: Limits
    outputs: Outputs
    source: str = field(default="<string>", compare=False)
    source_text: str = field(default="", compare=False, repr=False)
    overrides: tuple[str, ...] = field(default=(), compare=False)

    @property
    def source_name(self) -> str:
        """The file name of the source (``"<string>"`` for text)."""
        return Path(self.source).name if self.source != "<string>" else self.source

    @property
    def dt_s(self) -> float:
        """The step, 1 / rate_hz."""
        return 1.0 / self.rate_hz

    @property
    def n_steps(self) -> int:
        """Number of steps in the flight: round(duration_s rate_hz)."""
        return round(self.duration_s * self.rate_hz)

    @property
    def delay_steps(self) -> float:
        """The added delay in steps, delay_s rate_hz (a whole number in exact mode)."""
        return delay_steps(self.delay_s, self.dt_s, exact=self.delay_mode == "exact")

    @property
    def window_steps(self) -> int:
        """Steps per tuner window: round(tuner.window_s rate_hz), at least 2."""
        return round(self.tuner.window_s * self.rate_hz)

    def resolved(self) -> dict[str, Any]:
        """The scenario as plain data with every default filled in (same layout as the file).

        Written as TOML (:func:`to_toml`) and loaded again it gives an equal :class:`Scenario`.
        """
        out: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
            "duration_s": self.duration_s,
            "delay_s": self.delay_s,
            "delay_mode": self.delay_mode,
            "rate_hz": self.rate_hz,
        }
        for table in _TABLE_ORDER:
            value = getattr(self, table)
            if table == "commands":
                out[table] = {a: [e.to_dict() for e in value.axis(a)] for a in AXES}
                continue
            section = {}
            for key in _SECTIONS[table]:
                v = getattr(value, key.name)
                if v is None:
                    continue
                section[key.name] = list(v) if isinstance(v, tuple) else v
            out[table] = section
        return out

    def to_toml(self) -> str:
        """The resolved scenario as TOML text."""
        return to_toml(self.resolved())


# ---------------------------------------------------------------------------------------------
# Loading
# ---------------------------------------------------------------------------------------------


def default_scenario_path() -> Path:
    """The default scenario: ``scenarios/damaged_metrics_driven.toml``."""
    return scenarios_dir() / DEFAULT_SCENARIO


def load_scenario(path: str | Path, overrides: Sequence[str] = ()) -> Scenario:
    """Read, check and complete a scenario file.

    Parameters
    ----------
    path : str or Path
        The TOML file.
    overrides : sequence of str
        ``dotted.key=value`` strings (``--set``), applied in order before validation.

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioError
        The file is missing or unreadable, is not valid TOML, or a key, type, range or
        combination of values is not allowed.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(
            f"scenario file {str(p)!r} does not exist; shipped scenarios are in "
            f"{scenarios_dir()}: {', '.join(shipped_scenarios())}"
        ) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"scenario file {str(p)!r} cannot be read: {exc}") from None
    return parse_scenario(text, source=str(p), overrides=overrides)


def shipped_scenarios() -> list[str]:
    """File names of the scenarios shipped in ``scenarios/``."""
    try:
        return sorted(f.name for f in scenarios_dir().glob("*.toml"))
    except FileNotFoundError:
        return []


def parse_scenario(
    text: str, *, source: str = "<string>", overrides: Sequence[str] = ()
) -> Scenario:
    """Check and complete a scenario given as TOML text.

    Parameters
    ----------
    text : str
        The TOML text.
    source : str
        Where the text came from (for messages); its stem is the default ``name``.
    overrides : sequence of str
        ``dotted.key=value`` strings, applied in order before validation.

    Returns
    -------
    Scenario
    """
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{source}: not valid TOML: {exc}") from None
    ctx = _Context(source)
    for item in overrides:
        _apply_override(raw, item, ctx)
    scenario = _build(raw, ctx, text, tuple(overrides))
    return scenario


# ---------------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------------


class _Context:
    """Where values came from, to name the file and the override in messages."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.origin: dict[str, str] = {}  # key path -> override text

    def where(self, path: str) -> str:
        for key, text in reversed(self.origin.items()):
            if (path == key or path.startswith((key + ".", key + "["))
                    or key.startswith((path + ".", path + "["))):
                return f"{self.source} (override --set {text})"
        return self.source

    def error(self, path: str, message: str) -> ScenarioError:
        return ScenarioError(f"{self.where(path)}: {path}: {message}")


def _toml_type(value: Any) -> str:
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, int):
        return "integer"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "string"
    if isinstance(value, list):
        return "array"
    if isinstance(value, dict):
        return "table"
    return "date/time"


def _given(value: Any) -> str:
    text = _toml_value(value) if _toml_type(value) != "date/time" else str(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{_toml_type(value)} {text}"


def _check_number(key: _Key, value: Any, path: str, ctx: _Context, integer: bool) -> float | int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (
        integer and not isinstance(value, int)
    ):
        wanted = "an integer" if integer else "a number"
        raise ctx.error(path, f"must be {wanted}, got {_given(value)}; allowed: {key.range_text()}"
                        + (f" ({key.unit})" if key.unit else ""))
    v: float | int = int(value) if integer else float(value)
    if isinstance(v, float) and math.isnan(v):
        raise ctx.error(path, f"must be a number, got nan; allowed: {key.range_text()}")
    low_bad = key.lo is not None and (v <= key.lo if key.lo_open else v < key.lo)
    high_bad = key.hi is not None and (v >= key.hi if key.hi_open else v > key.hi)
    if low_bad or high_bad:
        unit = f" {key.unit}" if key.unit else ""
        raise ctx.error(path, f"{_num(v)}{unit} is out of range; allowed: {key.range_text()}"
                        + (f" ({key.unit})" if key.unit else ""))
    return v


def _check_value(key: _Key, value: Any, path: str, ctx: _Context) -> Any:
    """The checked (and converted) value of one key; raises ScenarioError."""
    kind = key.kind
    if kind == "float":
        return _check_number(key, value, path, ctx, integer=False)
    if kind == "int":
        return _check_number(key, value, path, ctx, integer=True)
    if kind == "bool":
        if not isinstance(value, bool):
            raise ctx.error(path, f"must be a boolean (true or false), got {_given(value)}")
        return value
    if kind in ("str", "choice"):
        if not isinstance(value, str):
            allowed = f"; allowed: {key.range_text()}" if kind == "choice" else ""
            raise ctx.error(path, f"must be a string, got {_given(value)}{allowed}")
        if kind == "choice" and value not in key.choices:
            raise ctx.error(path, f"{json.dumps(value)} is not allowed; allowed: "
                            f"{key.range_text()}{_suggest(value, key.choices)}")
        return value
    if kind == "floats":
        if not isinstance(value, list) or (key.length is not None and len(value) != key.length):
            raise ctx.error(path, f"must be {key.type_text()}, got {_given(value)}; allowed for "
                            f"each: {key.range_text()}" + (f" ({key.unit})" if key.unit else ""))
        return tuple(
            _check_number(key, v, f"{path}[{i}]", ctx, integer=False) for i, v in enumerate(value)
        )
    if kind == "choices":
        if not isinstance(value, list):
            raise ctx.error(path, f"must be {key.type_text()}, got {_given(value)}; allowed "
                            f"items: {key.range_text()}")
        seen: list[str] = []
        for i, v in enumerate(value):
            if not isinstance(v, str) or v not in key.choices:
                raise ctx.error(f"{path}[{i}]", f"{_given(v)} is not allowed; allowed: "
                                f"{key.range_text()}")
            if v in seen:
                raise ctx.error(f"{path}[{i}]", f"{json.dumps(v)} is repeated; each axis at "
                                "most once")
            seen.append(v)
        return tuple(seen)
    raise AssertionError(kind)  # pragma: no cover


def _suggest(word: str, allowed: Sequence[str]) -> str:
    close = difflib.get_close_matches(word, list(allowed), n=1, cutoff=0.6)
    return f"; did you mean {json.dumps(close[0])}?" if close else ""


def _check_keys(table: Mapping[str, Any], allowed: Sequence[str], prefix: str, ctx: _Context,
                what: str, problem: str = "unknown key") -> None:
    for k in table:
        if k not in allowed:
            path = f"{prefix}.{k}" if prefix else k
            raise ctx.error(path, f"{problem}; allowed keys in {what}: {', '.join(allowed)}"
                            f"{_suggest(k, allowed)}")


def _table(raw: Mapping[str, Any], name: str, ctx: _Context) -> dict[str, Any]:
    value = raw.get(name, {})
    if not isinstance(value, dict):
        raise ctx.error(name, f"must be a table ([{name}]), got {_given(value)}")
    return value


def _section(table: Mapping[str, Any], keys: Sequence[_Key], prefix: str,
             ctx: _Context) -> dict[str, Any]:
    """Check the keys of one table and fill in its defaults (None for unset optional keys)."""
    out: dict[str, Any] = {}
    for key in keys:
        path = f"{prefix}.{key.name}" if prefix else key.name
        if key.name in table:
            out[key.name] = _check_value(key, table[key.name], path, ctx)
        elif key.default is _REQUIRED:
            raise ctx.error(path, f"is required: {key.type_text()}, {key.range_text()}")
        elif key.default is _UNSET:
            out[key.name] = None
        else:
            out[key.name] = key.default
    return out


def _aircraft_models() -> list[str]:
    try:
        root = aircraft_dir()
    except FileNotFoundError:
        return []
    return sorted(d.name for d in root.iterdir() if (d / f"{d.name}.xml").is_file())


def _build(raw: dict[str, Any], ctx: _Context, text: str, overrides: tuple[str, ...]) -> Scenario:
    top_names = [k.name for k in _TOP]
    _check_keys(raw, top_names + list(_TABLE_ORDER), "", ctx, "the top level")
    top = _section({k: v for k, v in raw.items() if k in top_names}, _TOP, "", ctx)
    if top["name"] is None:
        top["name"] = Path(ctx.source).stem if ctx.source != "<string>" else "scenario"

    sections: dict[str, dict[str, Any]] = {}
    for name, keys in _SECTIONS.items():
        table = _table(raw, name, ctx)
        _check_keys(table, [k.name for k in keys], name, ctx, f"[{name}]")
        sections[name] = _section(table, keys, name, ctx)

    # aircraft
    model = sections["aircraft"]["model"]
    models = _aircraft_models()
    if model not in models:
        raise ctx.error("aircraft.model", f"{json.dumps(model)} is not a model in "
                        f"{_aircraft_dir_text()}; allowed: "
                        f"{', '.join(json.dumps(m) for m in models) or '(none found)'}")

    # trim: exactly one of mach and kcas
    trim_raw = _table(raw, "trim", ctx)
    trim = sections["trim"]
    if "mach" in trim_raw and "kcas" in trim_raw:
        raise ctx.error("trim.kcas", "trim.mach and trim.kcas are both given; allowed: exactly "
                        "one of them (mach 0.2..0.9 or kcas 100..400 kt)")
    if trim["kcas"] is not None:
        trim["mach"] = None

    commands = _commands(_table(raw, "commands", ctx), ctx)
    controller = _controller(sections["controller"])

    duration = top["duration_s"]
    rate = top["rate_hz"]
    _check_delay(top["delay_s"], rate, top["delay_mode"], ctx)

    damage = sections["damage"]
    if damage["enabled"] and damage["time_s"] >= duration:
        raise ctx.error("damage.time_s", f"{_num(damage['time_s'])} s is not before the end of "
                        f"the flight; allowed: 0 <= damage.time_s < duration_s = "
                        f"{_num(duration)} s")

    tuner = sections["tuner"]
    if tuner["window_s"] * rate < 2.0 * (1.0 - _REL_TOL_STEPS):
        raise ctx.error("tuner.window_s", f"{_num(tuner['window_s'])} s is "
                        f"{tuner['window_s'] * rate:.3g} steps at rate_hz = {_num(rate)}; "
                        f"allowed: at least two steps, tuner.window_s >= {2.0 / rate:.6g} s")
    if not tuner["axes"]:
        raise ctx.error("tuner.axes", "is empty; allowed: one or more of \"p\", \"q\", \"r\" "
                        "(for no tuning use adaptation.mode = \"fixed\")")
    if tuner["gamma_max"] <= tuner["gamma_min"]:
        raise ctx.error("tuner.gamma_max", f"{_num(tuner['gamma_max'])} is not above "
                        f"tuner.gamma_min = {_num(tuner['gamma_min'])}; allowed: "
                        "0 < gamma_min < gamma_max")

    limits = sections["limits"]
    if limits["min_altitude_ft"] >= trim["altitude_ft"]:
        raise ctx.error("limits.min_altitude_ft", f"{_num(limits['min_altitude_ft'])} ft is not "
                        f"below trim.altitude_ft = {_num(trim['altitude_ft'])} ft; allowed: "
                        "0 <= limits.min_altitude_ft < trim.altitude_ft")

    scenario = Scenario(
        **top,
        aircraft=Aircraft(**sections["aircraft"]),
        trim=Trim(**trim),
        damage=Damage(**damage),
        commands=commands,
        controller=controller,
        adaptation=Adaptation(**sections["adaptation"]),
        tuner=Tuner(**tuner),
        sensors=Sensors(**sections["sensors"]),
        limits=Limits(**limits),
        outputs=Outputs(**sections["outputs"]),
        source=ctx.source,
        source_text=text,
        overrides=overrides,
    )
    if scenario.adaptation.mode == "tuned":
        _check_reachable(scenario, ctx)
    return scenario


def _aircraft_dir_text() -> str:
    try:
        return str(aircraft_dir())
    except FileNotFoundError:
        return "the aircraft folder"


def _check_delay(delay_s: float, rate_hz: float, mode: str, ctx: _Context) -> None:
    try:
        delay_steps(delay_s, 1.0 / rate_hz, exact=mode == "exact")
    except ValueError as exc:
        raise ctx.error("delay_s", str(exc)) from None


def _commands(table: Mapping[str, Any], ctx: _Context) -> Commands:
    _check_keys(table, AXES, "commands", ctx, "[commands]")
    axes: dict[str, tuple[CommandElement, ...]] = {}
    for axis in AXES:
        path = f"commands.{axis}"
        items = table.get(axis, list(_DEFAULT_COMMANDS[axis]))
        if not isinstance(items, list) or not all(isinstance(i, dict) for i in items):
            raise ctx.error(path, f"must be an array of tables ([[{path}]] entries, or [] for "
                            f"none), got {_given(items)}")
        axes[axis] = tuple(_command(item, f"{path}[{i}]", ctx) for i, item in enumerate(items))
    return Commands(**axes)


def _command(item: Mapping[str, Any], path: str, ctx: _Context) -> CommandElement:
    all_names = [k.name for k in _COMMAND_KEYS]
    _check_keys(item, all_names, path, ctx, "a command element")
    kind_key = _COMMAND_KEYS[0]
    if "kind" not in item:
        raise ctx.error(f"{path}.kind", f"is required; allowed: {kind_key.range_text()}")
    kind = _check_value(kind_key, item["kind"], f"{path}.kind", ctx)
    allowed = _COMMAND_KEYS_BY_KIND[kind]
    _check_keys(item, allowed, path, ctx, f"a {kind} element", problem=f"not used by a {kind}")
    values = _section(item, [k for k in _COMMAND_KEYS if k.name in allowed], path, ctx)
    return CommandElement(**values)


def _controller(values: dict[str, Any]) -> Controller:
    omega_m = values["reference_model_rad_s"]
    omega_n = values["pi_omega_n_rad_s"] or omega_m
    zeta = values["pi_zeta"]
    kp = values["kp"] or tuple(2.0 * zeta * w for w in omega_n)
    ki = values["ki"] or tuple(w * w for w in omega_n)
    return Controller(reference_model_rad_s=omega_m, pi_zeta=zeta, pi_omega_n_rad_s=omega_n,
                      kp=kp, ki=ki, lyapunov_q=values["lyapunov_q"])


def _check_reachable(scenario: Scenario, ctx: _Context) -> None:
    """Each tuned axis' target margin must be reachable with its PI gains (BLSA, eq 30-32)."""
    from gtm_adaptive import blsa

    c = scenario.controller
    target = scenario.tuner.target_pm_deg
    for axis in scenario.tuner.axes:
        j = AXES.index(axis)
        p = np.asarray(blsa.lyapunov_p(c.kp[j], c.ki[j], c.lyapunov_q[j]), dtype=float)
        try:
            blsa.solve_gamma_alpha0(target, c.kp[j], c.ki[j], float(p[0, 1]), float(p[1, 1]))
        except UserError as exc:
            raise ctx.error("tuner.target_pm_deg", f"{_num(target)} deg cannot be reached on "
                            f"axis {axis} (kp = {c.kp[j]:.6g}, ki = {c.ki[j]:.6g}): {exc}; "
                            "allowed: 0 < tuner.target_pm_deg <= that limit") from None


# ---------------------------------------------------------------------------------------------
# Overrides
# ---------------------------------------------------------------------------------------------

_SEGMENT = re.compile(r"([A-Za-z0-9_-]+)((?:\[\d+\])*)")
_BARE_TEXT_START = re.compile(r"""^\s*[\[{"']""")


def _parse_path(key: str) -> list[str | int] | None:
    parts: list[str | int] = []
    for segment in key.split("."):
        m = _SEGMENT.fullmatch(segment.strip())
        if not m:
            return None
        parts.append(m.group(1))
        parts.extend(int(i) for i in re.findall(r"\[(\d+)\]", m.group(2)))
    return parts


def _path_text(parts: Sequence[str | int]) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def _parse_override_value(text: str) -> Any:
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        if _BARE_TEXT_START.match(text) or not text.strip():
            raise
        return text.strip()


def _apply_override(raw: dict[str, Any], item: str, ctx: _Context) -> None:
    if "=" not in item:
        raise ScenarioError(f"{ctx.source}: override --set {item}: expected key=value, e.g. "
                            "duration_s=120 or adaptation.gamma[1]=500")
    key_text, value_text = item.split("=", 1)
    parts = _parse_path(key_text.strip())
    if not parts or not isinstance(parts[0], str):
        raise ScenarioError(f"{ctx.source}: override --set {item}: {key_text.strip()!r} is not a "
                            "key; use dotted names with optional [index], e.g. tuner.window_s "
                            "or controller.kp[1]")
    try:
        value = _parse_override_value(value_text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{ctx.source}: override --set {item}: the value {value_text!r} is "
                            f"not a TOML value ({exc}); e.g. 0.1, true, \"fixed\", [1.0, 2.0]"
                            ) from None
    path = _path_text(parts)
    node: Any = raw
    for depth, part in enumerate(parts[:-1]):
        nxt = parts[depth + 1]
        here = _path_text(parts[: depth + 1])
        if isinstance(part, str):
            if not isinstance(node, dict):
                raise ScenarioError(f"{ctx.source}: override --set {item}: "
                                    f"{_path_text(parts[:depth])} is not a table")
            if part not in node:
                if isinstance(nxt, int):
                    node[part] = _current_list(raw, parts[: depth + 1], ctx, item)
                else:
                    node[part] = {}
            node = node[part]
        else:
            node = _index(node, part, here, item, ctx, allow_append=isinstance(nxt, str))
    last = parts[-1]
    if isinstance(last, str):
        if not isinstance(node, dict):
            raise ScenarioError(f"{ctx.source}: override --set {item}: "
                                f"{_path_text(parts[:-1])} is not a table")
        if len(parts) == 2 and parts[0] == "trim" and last in ("mach", "kcas"):
            other = "kcas" if last == "mach" else "mach"
            if f"trim.{other}" not in ctx.origin:
                node.pop(other, None)  # an override of one replaces the file's other
        node[last] = value
    else:
        if not isinstance(node, list):
            raise ScenarioError(f"{ctx.source}: override --set {item}: "
                                f"{_path_text(parts[:-1])} is not a list")
        if last > len(node) or (last == len(node) and not isinstance(value, dict)):
            raise ScenarioError(f"{ctx.source}: override --set {item}: index {last} is out of "
                                f"range; {_path_text(parts[:-1])} has {len(node)} items "
                                f"(allowed: 0..{len(node) - 1})")
        if last == len(node):
            node.append(value)
        else:
            node[last] = value
    ctx.origin[path] = item.strip()


def _index(node: Any, i: int, here: str, item: str, ctx: _Context, allow_append: bool) -> Any:
    if not isinstance(node, list):
        raise ScenarioError(f"{ctx.source}: override --set {item}: {here} is not a list")
    if i == len(node) and allow_append:
        node.append({})
    if i >= len(node):
        raise ScenarioError(f"{ctx.source}: override --set {item}: index {i} is out of range; "
                            f"the list has {len(node)} items")
    return node[i]


def _current_list(raw: dict[str, Any], parts: Sequence[str | int], ctx: _Context,
                  item: str) -> list[Any]:
    """The value a list has before an indexed override, when the file leaves it to its default."""
    try:
        current: Any = _build(json.loads(json.dumps(raw)), ctx, "", ()).resolved()
    except ScenarioError as exc:
        raise ScenarioError(f"{ctx.source}: override --set {item} needs the current value of "
                            f"{_path_text(parts)}, but the scenario does not validate: {exc}"
                            ) from None
    for part in parts:
        try:
            current = current[part]
        except (KeyError, IndexError, TypeError):
            raise ScenarioError(f"{ctx.source}: override --set {item}: unknown key "
                                f"{_path_text(parts)}") from None
    if not isinstance(current, list):
        raise ScenarioError(f"{ctx.source}: override --set {item}: {_path_text(parts)} is not "
                            "a list")
    return json.loads(json.dumps(current))


# ---------------------------------------------------------------------------------------------
# TOML writer (plain data: str, bool, int, float, lists of those, tables, arrays of tables)
# ---------------------------------------------------------------------------------------------

_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


def _toml_key(key: str) -> str:
    return key if _BARE_KEY.fullmatch(key) else json.dumps(key, ensure_ascii=False)


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}"
                               for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {type(value).__name__} as TOML")


def _is_table_array(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def to_toml(data: Mapping[str, Any]) -> str:
    """Plain data (as from :meth:`Scenario.resolved`) as TOML text that ``tomllib`` reads back."""
    lines: list[str] = []
    _write_table(data, [], lines)
    return "\n".join(lines).lstrip("\n") + "\n"


def _write_table(data: Mapping[str, Any], prefix: list[str], lines: list[str]) -> None:
    nested: list[tuple[str, Any]] = []
    for k, v in data.items():
        if isinstance(v, dict) or _is_table_array(v):
            nested.append((k, v))
        else:
            lines.append(f"{_toml_key(k)} = {_toml_value(v)}")
    for k, v in nested:
        name = ".".join(_toml_key(p) for p in [*prefix, k])
        if isinstance(v, dict):
            lines.extend(["", f"[{name}]"])
            _write_table(v, [*prefix, k], lines)
        else:
            for element in v:
                lines.extend(["", f"[[{name}]]"])
                _write_table(element, [*prefix, k], lines)


__all__: list[str] = [
    "AXES", "Adaptation", "Aircraft", "CommandElement", "Commands", "Controller", "Damage",
    "Limits", "Outputs", "Scenario", "Sensors", "Trim", "Tuner", "default_scenario_path",
    "deg_to_rad", "load_scenario", "parse_scenario", "schema", "shipped_scenarios", "to_toml",
]
