"""The scenario schema, declared once: every table, its keys, its derived values, its checks.

Each table is declared here as a :class:`~gtm_adaptive.scenario.schema.Table` of
:class:`~gtm_adaptive.scenario.schema.Key` (name, kind, default, unit, range, doc), with the
cross-key checks that belong to it; the frozen class that holds its values (``Trim``,
``Adaptation``, ...) is built from that declaration, with a small base class for what is derived
from the values (``Controller.kp_resolved``, ``Commands.rate_command_array``). Two tables read
registries when a scenario is checked, so that a new entry there needs no change here:

- ``damage.case`` is one of :func:`gtm_adaptive.plant.damage.case_names`;
- ``adaptation.law`` is one of :func:`gtm_adaptive.fcc.laws.law_names`, and each law's own keys
  (``law_module(name).PARAMETERS``) form the table ``[adaptation.<law>]``.

The ranges are what the values mean physically, so that no accepted value overflows in the FCC or
the analysis; each range is stated in ``scenarios/README.md``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gtm_adaptive.delay import delay_steps
from gtm_adaptive.errors import UserError
from gtm_adaptive.paths import aircraft_dir
from gtm_adaptive.scenario.schema import (
    FILE_STEM,
    REQUIRED,
    UNSET,
    Derived,
    Key,
    Registry,
    Settings,
    Table,
    table_class,
)
from gtm_adaptive.scenario.writer import number_text, to_toml

AXES = ("p", "q", "r")
DEFAULT_SCENARIO = "damaged_metrics_driven.toml"

#: Longest flight, and so the latest time anything in a scenario can happen.
MAX_DURATION_S = 3600.0
_REL_TOL_STEPS = 1e-9


def _f(name, default, doc, unit="", lo=None, hi=None, lo_open=False, hi_open=False) -> Key:
    return Key(name, "float", default, doc, unit, lo, hi, lo_open, hi_open)


def _f3(name, default, doc, unit="", lo=None, hi=None, lo_open=False, hi_open=False) -> Key:
    return Key(name, "floats", default, doc, unit, lo, hi, lo_open, hi_open, length=3)


def _c(name, default, choices, doc) -> Key:
    return Key(name, "choice", default, doc, choices=choices)


# ---------------------------------------------------------------------------------------------
# Registries
# ---------------------------------------------------------------------------------------------


def _case_names() -> tuple[str, ...]:
    from gtm_adaptive.plant import damage

    return damage.case_names()


def _default_case() -> str:
    from gtm_adaptive.plant import damage

    return damage.DEFAULT_CASE


def _law_names() -> tuple[str, ...]:
    from gtm_adaptive.fcc import laws

    return laws.law_names()


def _default_law() -> str:
    from gtm_adaptive.fcc import laws

    return laws.DEFAULT_LAW


DAMAGE_CASES = Registry(_case_names, _default_case, "the damage cases of gtm_adaptive.plant.damage")
LAWS = Registry(_law_names, _default_law, "the adaptive laws of gtm_adaptive.fcc.laws")


def law_tables() -> tuple[Table, ...]:
    """The table ``[adaptation.<law>]`` of every registered law, from its ``PARAMETERS``.

    Raises
    ------
    ValueError
        For a law whose declaration cannot make a table (its name is also a key of
        ``[adaptation]``, or a parameter's default lies outside its range): a fault of the law
        module, named in the message.
    """
    from gtm_adaptive.fcc import laws

    shared = {k.name for k in ADAPTATION.keys}
    out = []
    for name in laws.law_names():
        module = laws.law_module(name)
        where = f"adaptive law {name!r} ({module.__name__})"
        if name in shared:
            raise ValueError(f"{where}: its name is also a key of [adaptation]; a law's name "
                             f"must differ from {', '.join(sorted(shared))}")
        keys = []
        for p in getattr(module, "PARAMETERS", ()):
            key = Key(p.name, "float", float(p.default), p.doc, p.unit, p.lo, p.hi, p.lo_open,
                      p.hi_open)
            if not (math.isfinite(key.default) or key.default in (key.lo, key.hi)) \
                    or not key.in_range(key.default):
                raise ValueError(f"{where}: parameter {p.name} has the default "
                                 f"{number_text(key.default)}, outside its range "
                                 f"{key.range_text()}")
            keys.append(key)
        names = [k.name for k in keys]
        if len(set(names)) != len(names):
            raise ValueError(f"{where}: a parameter is declared twice: {', '.join(names)}")
        out.append(Table(f"adaptation.{name}", getattr(module, "TITLE", name), tuple(keys)))
    return tuple(out)


# ---------------------------------------------------------------------------------------------
# The top level
# ---------------------------------------------------------------------------------------------


def _check_delay(sc, ctx) -> None:
    try:
        delay_steps(sc.delay_s, 1.0 / sc.rate_hz, exact=sc.delay_mode == "exact")
    except ValueError as exc:
        raise ctx.error("delay_s", str(exc)) from None


TOP = Table("", "A scenario: the top-level keys.", (
    Key("name", "name", FILE_STEM, "Name of the flight, used in logs and output file names: a "
        "file name, not a path."),
    Key("description", "str", "", "Free text describing the scenario."),
    _f("duration_s", 40.0, "Length of the flight.", "s", 0.0, MAX_DURATION_S, lo_open=True),
    _f("delay_s", 0.0, "Transport delay added between the FCC's surface commands and the "
       "aircraft's actuator inputs (paper §V).", "s", 0.0, 1.0),
    _c("delay_mode", "exact", ("exact", "interpolate"),
       "How a delay is applied: `exact` refuses a delay that is not a whole number of steps "
       "(relative tolerance 1e-9); `interpolate` interpolates linearly between the two "
       "neighbouring delayed commands."),
    _f("rate_hz", 120.0, "Simulation and FCC rate (one FCC step per JSBSim step).", "Hz",
       20.0, 1000.0),
), checks=(_check_delay,))


# ---------------------------------------------------------------------------------------------
# [aircraft]
# ---------------------------------------------------------------------------------------------


def aircraft_models() -> list[str]:
    """The JSBSim models in the project's ``aircraft/`` folder (``aircraft/<m>/<m>.xml``)."""
    try:
        root = aircraft_dir()
    except FileNotFoundError:
        return []
    return sorted(d.name for d in root.iterdir() if (d / f"{d.name}.xml").is_file())


def _aircraft_dir_text() -> str:
    try:
        return str(aircraft_dir())
    except FileNotFoundError:
        return "the aircraft folder"


def _check_model(sc, ctx) -> None:
    models = aircraft_models()
    model = sc.aircraft.model
    if model not in models:
        raise ctx.error("aircraft.model", f"{ctx.show(model)} is not a model in "
                        f"{_aircraft_dir_text()}; allowed: "
                        f"{', '.join(ctx.show(m) for m in models) or '(none found)'}")


class _AircraftDerived:
    def jsbsim_properties(self) -> dict[str, float]:
        """The aircraft properties these settings write (SI / radians)."""
        return {
            "fcs/actuator-bandwidth-rad_s": self.actuator_bandwidth_rad_s,
            "fcs/aileron-rate-limit-rad_s": self.aileron_rate_limit_rad_s,
            "fcs/spoiler-rate-limit-rad_s": self.spoiler_rate_limit_rad_s,
            "fcs/elevator-rate-limit-rad_s": self.elevator_rate_limit_rad_s,
            "fcs/rudder-rate-limit-rad_s": self.rudder_rate_limit_rad_s,
        }


AIRCRAFT = Table("aircraft", "which JSBSim model flies, and its actuators.", (
    Key("model", "str", "gtm", "JSBSim model: a folder aircraft/<model>/<model>.xml."),
    _f("actuator_bandwidth_rad_s", 20.0, "First-order lag C of the primary-surface actuators, "
       "C/(s + C) (ailerons, roll spoilers, elevator, rudder): the aircraft's "
       "`fcs/actuator-bandwidth-rad_s`.", "rad/s", 1.0, 10000.0),
    _f("aileron_rate_limit_deg_s", 55.0, "Aileron actuator rate limit.", "deg/s", 1.0, 100000.0),
    _f("spoiler_rate_limit_deg_s", 60.0, "Roll-spoiler actuator rate limit.", "deg/s", 1.0,
       100000.0),
    _f("elevator_rate_limit_deg_s", 40.0, "Elevator actuator rate limit.", "deg/s", 1.0,
       100000.0),
    _f("rudder_rate_limit_deg_s", 50.0, "Rudder actuator rate limit.", "deg/s", 1.0, 100000.0),
), checks=(_check_model,))


# ---------------------------------------------------------------------------------------------
# [trim]
# ---------------------------------------------------------------------------------------------


def _check_one_speed(sc, ctx) -> None:
    if ctx.given("trim.mach") and ctx.given("trim.kcas"):
        raise ctx.error("trim.kcas", "trim.mach and trim.kcas are both given; allowed: exactly "
                        "one of them (mach 0.2..0.9 or kcas 100..400 kt)")


TRIM = Table("trim", "the flight condition the aircraft is trimmed at; one of mach and kcas "
             "is set.", (
                 _f("altitude_ft", 15000.0, "Trim altitude (pressure altitude above sea level).",
                    "ft", 1000.0, 45000.0),
                 _f("mach", Derived("`0.6`, or not set when kcas is given",
                                    lambda v: None if v["kcas"] is not None else 0.6),
                    "Trim Mach number. Give at most one of mach and kcas; giving kcas drops the "
                    "default mach.", "", 0.2, 0.9),
                 _f("kcas", UNSET, "Trim calibrated airspeed, instead of mach.", "kt", 100.0,
                    400.0),
             ), checks=(_check_one_speed,))


# ---------------------------------------------------------------------------------------------
# [damage]
# ---------------------------------------------------------------------------------------------


def _check_damage_time(sc, ctx) -> None:
    d = sc.damage
    if d.enabled and d.time_s >= sc.duration_s:
        raise ctx.error("damage.time_s", f"{number_text(d.time_s)} s is not before the end of "
                        f"the flight; allowed: 0 <= damage.time_s < duration_s = "
                        f"{number_text(sc.duration_s)} s")


DAMAGE = Table("damage", "the damage the aircraft suffers in flight.", (
    Key("enabled", "bool", False, "Whether the damage (damage.case) happens during the flight."),
    _f("time_s", 2.0, "Time of the damage; must be before the end (duration_s).", "s", 0.0,
       MAX_DURATION_S),
    _f("severity", 1.0, "Fraction of the damage, for every case: it scales every increment of "
       "the case (aerodynamic and mass effects); 1 is the full case, 0 none.", "", 0.0, 1.0),
    Key("case", "choice", None, "Which damage: a case the aircraft carries (registered in "
        "`gtm_adaptive.plant.damage`); `left_wingtip` is the loss of 25 % of the left wing "
        "(span) with its aileron.", choices=DAMAGE_CASES),
), checks=(_check_damage_time,))


# ---------------------------------------------------------------------------------------------
# [commands]
# ---------------------------------------------------------------------------------------------


class _CommandElementDerived:
    """A doublet is +amplitude on [start_s, start_s + half_period_s) and -amplitude on
    [start_s + half_period_s, start_s + 2 half_period_s); a step is amplitude on
    [start_s, start_s + duration_s), or from start_s on when ``duration_s`` is None."""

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


COMMAND_ELEMENT = Table("commands.<axis>", "one element of a rate command: a doublet or a step "
                        "(amplitude in deg/s in the file).", (
    _c("kind", REQUIRED, ("doublet", "step"),
       "doublet: +amplitude for half_period_s then -amplitude for half_period_s; step: "
       "amplitude from start_s on (for duration_s if given)."),
    _f("start_s", 0.0, "Start time of the element.", "s", 0.0, MAX_DURATION_S),
    _f("amplitude_deg_s", REQUIRED, "Rate command amplitude (sign gives the direction; for a "
       "doublet, the first half).", "deg/s", -30.0, 30.0),
    _f("half_period_s", REQUIRED, "Doublet only: length of each half.", "s", 0.0, 30.0,
       lo_open=True),
    _f("duration_s", UNSET, "Step only: how long the step is held; absent: to the end.", "s",
       0.0, MAX_DURATION_S, lo_open=True),
), variants={
    "doublet": ("kind", "start_s", "amplitude_deg_s", "half_period_s"),
    "step": ("kind", "start_s", "amplitude_deg_s", "duration_s"),
})

_DEFAULT_DOUBLET = ({"kind": "doublet", "start_s": 5.0, "amplitude_deg_s": 3.0,
                     "half_period_s": 2.5},)


class _CommandsDerived:
    def axis(self, name: str) -> tuple:
        """The elements of axis ``name`` (``"p"``, ``"q"`` or ``"r"``)."""
        if name not in AXES:
            raise KeyError(f"unknown axis {name!r}; axes: p, q, r")
        return getattr(self, name)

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


COMMANDS = Table("commands", "the pilot rate commands per axis, each the sum of its elements.", (
    Key("p", "elements", (), "Roll-rate command elements.", element=COMMAND_ELEMENT),
    Key("q", "elements", _DEFAULT_DOUBLET, "Pitch-rate command elements.",
        element=COMMAND_ELEMENT),
    Key("r", "elements", (), "Yaw-rate command elements.", element=COMMAND_ELEMENT),
))


# ---------------------------------------------------------------------------------------------
# [controller]
# ---------------------------------------------------------------------------------------------


class _ControllerDerived:
    @property
    def kp_resolved(self) -> tuple[float, float, float]:
        """The proportional gains in use (the same as ``kp``, which is always filled in)."""
        return self.kp

    @property
    def ki_resolved(self) -> tuple[float, float, float]:
        """The integral gains in use (the same as ``ki``, which is always filled in)."""
        return self.ki


CONTROLLER = Table("controller", "reference model, PI gains (always filled in) and the Lyapunov "
                   "weights.", (
    _f3("reference_model_rad_s", (3.5, 2.5, 2.0), "First-order reference-model frequencies "
        "omega_m (eq 20) for [p, q, r].", "rad/s", 0.1, 20.0),
    _f("pi_zeta", 1.0 / math.sqrt(2.0), "Damping ratio of the PI error dynamics used to derive "
       "kp and ki.", "", 0.1, 2.0),
    _f3("pi_omega_n_rad_s", Derived("reference_model_rad_s",
                                    lambda v: v["reference_model_rad_s"]),
        "Natural frequencies of the PI error dynamics for [p, q, r].", "rad/s", 0.1, 20.0),
    # kp = 2 zeta omega_n and ki = omega_n^2 span [0.02, 80] and [0.01, 400] over the ranges
    # above; the bounds keep P (eq 29's Lyapunov matrix, P22 ~ q / (2 ki kp)) finite.
    _f3("kp", Derived("2 pi_zeta pi_omega_n_rad_s",
                      lambda v: tuple(2.0 * v["pi_zeta"] * w for w in v["pi_omega_n_rad_s"])),
        "Proportional gains (eq 21) for [p, q, r].", "1/s", 0.01, 100.0),
    _f3("ki", Derived("pi_omega_n_rad_s²",
                      lambda v: tuple(w * w for w in v["pi_omega_n_rad_s"])),
        "Integral gains (eq 21) for [p, q, r].", "1/s^2", 0.001, 1000.0),
    _f3("lyapunov_q", (1.0, 1.0, 1.0), "Per-axis weight q_j of Q = q_j I (2x2) in the Lyapunov "
        "equation P A_c + A_c' P = -Q that defines P for the adaptive law; P, and so the "
        "adaptation rate, scales with it.", "", 0.001, 1000.0),
))


# ---------------------------------------------------------------------------------------------
# [adaptation]
# ---------------------------------------------------------------------------------------------


class _AdaptationDerived:
    @property
    def enabled(self) -> bool:
        return self.mode != "off"

    def law_settings(self, name: str | None = None) -> Settings:
        """The values of one law's table ``[adaptation.<name>]`` (default: the selected law).

        Raises
        ------
        KeyError
            For a law that is not registered.
        """
        name = self.law if name is None else name
        try:
            return self.laws[name]
        except KeyError:
            raise KeyError(f"no adaptive law {name!r}; the scenario has the tables of "
                           f"{', '.join(self.laws) or '(none)'}") from None


ADAPTATION = Table("adaptation", "the adaptive law, its gain and its basis.", (
    Key("law", "choice", None, "The adaptive law (registered in `gtm_adaptive.fcc.laws`); "
        "`mrac` is the paper's MRAC (eq 10). Each law's own keys are in its table "
        "[adaptation.<law>].", choices=LAWS),
    _c("mode", "tuned", ("off", "fixed", "tuned"),
       "off: baseline controller (no u_ad); fixed: the adaptive law with constant gamma; "
       "tuned: the adaptive law with gamma re-computed each tuner window to hold "
       "tuner.target_pm_deg."),
    _f3("gamma", (1000.0, 1000.0, 1000.0), "Adaptive gain per axis [p, q, r]: the constant "
        "value (fixed), or the value during the first tuner window for a tuned axis.", "",
        0.0, 1.0e6, lo_open=True),
    _c("basis", "rates_angles", ("rates_angles",),
       "Basis beta(x) of u_ad = W' beta: s [1, p, q, r, alpha - alpha_trim, beta - beta_trim, "
       "phi - phi_trim] (a bias and linear neurons)."),
    _f("basis_scale", 0.6, "Scale s of the basis beta. It sets alpha_0 = mean beta' beta (about "
       "s^2, the bias term dominates) and so the meaning of a fixed gamma: 0.6 gives alpha_0 "
       "about 0.37 on the damaged pitch doublet, where gamma = 1000 is the paper's low-margin "
       "case (about 21.5 deg). From 0.001 (alpha_0 about 1e-6, the tuner's floor for a "
       "vanished excitation) to 10.", "", 0.001, 10.0),
    _f("basis_state_scale", 1.0, "Weight k of the state neurons against the bias neuron: "
       "beta = s [1, k p, k q, k r, k (alpha - alpha_trim), k (beta - beta_trim), "
       "k (phi - phi_trim)]. 1 takes the rates (rad/s) and angle deviations (rad) as they are; "
       "0 leaves the bias alone, for which the BLSA linear equivalent of the adaptive law "
       "(eq 27) is exact. The main README's basis study shows how it moves the tolerated "
       "delay.", "", 0.0, 1.0e3),
    _f("weight_limit", 1000.0, "Projection bound on the norm of each axis' weight vector W_j "
       "(inf: no bound).", "", 0.0, math.inf, lo_open=True),
    _c("integration", "euler", ("euler",),
       "Integration of the adaptive law dW/dt = -gamma beta e' P b over a step: forward Euler, "
       "W(k+1) = W(k) + dt dW/dt(k), with u_ad(k) from W(k)."),
), nested=law_tables, nested_field="laws")


# ---------------------------------------------------------------------------------------------
# [tuner]
# ---------------------------------------------------------------------------------------------


def _check_window(sc, ctx) -> None:
    window, rate = sc.tuner.window_s, sc.rate_hz
    if window * rate < 2.0 * (1.0 - _REL_TOL_STEPS):
        raise ctx.error("tuner.window_s", f"{number_text(window)} s is {window * rate:.3g} steps "
                        f"at rate_hz = {number_text(rate)}; allowed: at least two steps, "
                        f"tuner.window_s >= {2.0 / rate:.6g} s")


def _check_gamma_bounds(sc, ctx) -> None:
    t = sc.tuner
    if t.gamma_max <= t.gamma_min:
        raise ctx.error("tuner.gamma_max", f"{number_text(t.gamma_max)} is not above "
                        f"tuner.gamma_min = {number_text(t.gamma_min)}; allowed: "
                        "0 < gamma_min < gamma_max")


def _check_reachable(sc, ctx) -> None:
    """Each tuned axis' target must be reachable by the scenario's adaptive law with the axis'
    PI gains (the law's own BLSA analysis; for MRAC eqs 30-32), and by a gain inside
    ``[tuner.gamma_min, tuner.gamma_max]`` at the window mean ``alpha0 = basis_scale**2`` (the
    bias neuron's share of beta'beta, nearly all of it): a target the law reaches only far
    outside the bounds would fly at a bound and miss it."""
    if sc.adaptation.mode != "tuned":
        return
    from gtm_adaptive.fcc.laws import axis_analysis
    from gtm_adaptive.fcc.loop import LoopConstants

    c, t = sc.controller, sc.tuner
    law = sc.adaptation.law
    target = t.target_pm_deg
    alpha0 = sc.adaptation.basis_scale ** 2
    for axis in t.axes:
        j = AXES.index(axis)
        try:
            loops = LoopConstants.from_controller(c)
            analysis = axis_analysis(law, loops, j, sc.adaptation.law_settings(law),
                                     1.0 / sc.rate_hz)
            analysis.check_target(target)
            gain = analysis.gamma_for_target(target, alpha0, t.gamma_min, t.gamma_max)
            got, want = analysis.metric(gain, alpha0), analysis.target_value(target)
        except (UserError, ValueError, ArithmeticError, RuntimeError) as exc:
            raise ctx.error("tuner.target_pm_deg", f"{number_text(target)} deg cannot be "
                            f"reached by the {law} law on axis {axis} (kp = {c.kp[j]:.6g}, "
                            f"ki = {c.ki[j]:.6g}): {exc}; allowed: 1 <= tuner.target_pm_deg <= "
                            "that limit") from None
        if got < want - 0.02 * abs(want):
            raise ctx.error("tuner.target_pm_deg", f"{number_text(target)} deg: on axis {axis} "
                            f"the {law} law reaches it only with a gain outside [tuner.gamma_min, "
                            f"tuner.gamma_max] = [{number_text(t.gamma_min)}, "
                            f"{number_text(t.gamma_max)}] (at alpha0 = basis_scale^2 = "
                            f"{alpha0:.3g} the gain {gain:.4g} gives {got:.4g} against "
                            f"{want:.4g}); allowed: a target the law holds within the bounds "
                            "(lower it, or widen the bounds)")


class _TunerDerived:
    @property
    def axis_indices(self) -> tuple[int, ...]:
        return tuple(AXES.index(a) for a in self.axes)


TUNER = Table("tuner", "the metrics-driven gain tuner (used when adaptation.mode = \"tuned\").", (
    _f("target_pm_deg", 45.0, "Phase margin of the ideal open loop (eq 30, or the adaptive law's "
       "own linear equivalent) that the tuner holds; must be reachable by the law with the "
       "axis' PI gains (about 65.5 deg for MRAC with the default pitch gains).", "deg", 1.0,
       90.0, hi_open=True),
    _f("window_s", 0.65, "Tuner window T (eq 26): alpha_0 is the mean of beta' beta over "
       "round(window_s rate_hz) steps; at least two steps.", "s", 0.0, 60.0, lo_open=True),
    Key("axes", "choices", ("q",), "Axes the BLSA analysis runs on (their gamma is tuned and, "
        "with fixed gains, their margins are estimated); distinct, at least one.",
        choices=AXES, min_items=1),
    _c("apply_to", "all", ("all", "tuned"),
       "all: the tuned gamma is the one scalar gamma of the adaptive law (eq 10), so the axes "
       "not analysed follow it (the smallest of the tuned axes' gammas), as in the paper, which "
       "analyses pitch only; tuned: only the analysed axes change, the others keep "
       "adaptation.gamma."),
    _f("gamma_min", 1.0, "Lower clamp of the tuned gamma.", "", 0.0, 1.0e6, lo_open=True),
    _f("gamma_max", 1.0e5, "Upper clamp of the tuned gamma; above gamma_min.", "", 0.0, 1.0e6,
       lo_open=True),
), checks=(_check_window, _check_gamma_bounds, _check_reachable))


# ---------------------------------------------------------------------------------------------
# [sensors], [limits], [outputs]
# ---------------------------------------------------------------------------------------------


SENSORS = Table("sensors", "measurement noise.", (
    Key("noise", "bool", False, "Add seeded white noise to the measurements."),
    Key("seed", "int", 0, "Seed of the noise generator.", "", 0, 2**63 - 1),
    _f("rate_noise_rad_s", 1.0e-4, "Standard deviation of the body-rate noise.", "rad/s", 0.0,
       1.0),
    _f("angle_noise_rad", 1.0e-4, "Standard deviation of the angle (alpha, beta, bank) noise.",
       "rad", 0.0, 1.0),
))


def _check_min_altitude(sc, ctx) -> None:
    low, trim_alt = sc.limits.min_altitude_ft, sc.trim.altitude_ft
    if low >= trim_alt:
        raise ctx.error("limits.min_altitude_ft", f"{number_text(low)} ft is not below "
                        f"trim.altitude_ft = {number_text(trim_alt)} ft; allowed: "
                        "0 <= limits.min_altitude_ft < trim.altitude_ft")


LIMITS = Table("limits", "departure bounds (degrees and feet in the file; radians as "
               "properties).", (
    _f("max_rate_deg_s", 60.0, "Departure when any |p|, |q|, |r| exceeds this.", "deg/s", 0.0,
       360.0, lo_open=True),
    _f("max_bank_deg", 75.0, "Departure when |bank angle| exceeds this.", "deg", 0.0, 180.0,
       lo_open=True),
    _f("max_pitch_deg", 45.0, "Departure when |pitch angle| exceeds this.", "deg", 0.0, 90.0,
       lo_open=True),
    _f("max_alpha_deg", 20.0, "Departure when the angle of attack exceeds this.", "deg", 0.0,
       90.0, lo_open=True),
    _f("min_alpha_deg", -10.0, "Departure when the angle of attack falls below this.", "deg",
       -90.0, 0.0, hi_open=True),
    _f("min_altitude_ft", 500.0, "Departure below this altitude; below trim.altitude_ft.", "ft",
       0.0, 45000.0),
    _f("max_beta_deg", 20.0, "Departure when |sideslip| exceeds this.", "deg", 0.0, 90.0,
       lo_open=True),
), checks=(_check_min_altitude,))


OUTPUTS = Table("outputs", "recording and viewing.", (
    Key("mcap", "bool", True, "Record the flight to an MCAP file."),
    Key("directory", "path", "flights", "Folder for recordings (relative to the current folder "
        "unless absolute)."),
    _c("rerun", "off", ("off", "spawn", "serve", "save"),
       "Rerun viewer: off, spawn a viewer, serve to a web viewer, or save an .rrd file."),
))


#: The tables in the order of the file, of :meth:`Scenario.resolved` and of the documentation.
TABLES: tuple[Table, ...] = (AIRCRAFT, TRIM, DAMAGE, COMMANDS, CONTROLLER, ADAPTATION, TUNER,
                             SENSORS, LIMITS, OUTPUTS)


# ---------------------------------------------------------------------------------------------
# The table classes
# ---------------------------------------------------------------------------------------------

Aircraft = table_class(AIRCRAFT, "Aircraft", _AircraftDerived, module=__name__)
Trim = table_class(TRIM, "Trim", module=__name__)
Damage = table_class(DAMAGE, "Damage", module=__name__)
CommandElement = table_class(COMMAND_ELEMENT, "CommandElement", _CommandElementDerived,
                             module=__name__)
Commands = table_class(COMMANDS, "Commands", _CommandsDerived, module=__name__)
Controller = table_class(CONTROLLER, "Controller", _ControllerDerived, module=__name__)
Adaptation = table_class(ADAPTATION, "Adaptation", _AdaptationDerived, module=__name__)
Tuner = table_class(TUNER, "Tuner", _TunerDerived, module=__name__)
Sensors = table_class(SENSORS, "Sensors", module=__name__)
Limits = table_class(LIMITS, "Limits", module=__name__)
Outputs = table_class(OUTPUTS, "Outputs", module=__name__)

#: The class of each table, by table name.
TABLE_CLASSES: dict[str, type] = {
    t.name: cls for t, cls in zip(
        (*TABLES, COMMAND_ELEMENT),
        (Aircraft, Trim, Damage, Commands, Controller, Adaptation, Tuner, Sensors, Limits,
         Outputs, CommandElement))
}


class _ScenarioDerived:
    """``source`` (the file, or ``"<string>"``) and ``source_text`` (the file's text as read)
    are kept for logs and do not take part in comparisons; ``overrides`` lists the ``--set``
    strings applied. Build one with :func:`load_scenario` or :func:`parse_scenario` (the schema
    holds the defaults: ``parse_scenario("")`` is the all-defaults scenario)."""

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

        Written as TOML (:func:`to_toml`) and loaded again it gives an equal scenario.
        """
        out: dict[str, Any] = {k.name: getattr(self, k.name) for k in TOP.keys}
        for table in TABLES:
            out[table.name] = getattr(self, table.name).to_dict()
        return out

    def to_toml(self) -> str:
        """The resolved scenario as TOML text."""
        return to_toml(self.resolved())


def _scenario_class() -> type:
    fields: list[Any] = [(k.name, "float" if k.kind == "float" else "str") for k in TOP.keys]
    fields += [(t.name, TABLE_CLASSES[t.name].__name__) for t in TABLES]
    fields += [
        ("source", "str", dataclasses.field(default="<string>", compare=False)),
        ("source_text", "str", dataclasses.field(default="", compare=False, repr=False)),
        ("overrides", "tuple[str, ...]", dataclasses.field(default=(), compare=False)),
    ]
    cls = dataclasses.make_dataclass("Scenario", fields, bases=(_ScenarioDerived,), frozen=True)
    cls.__module__ = __name__
    cls.__doc__ = ("A validated scenario: every default filled in.\n\n"
                   + (_ScenarioDerived.__doc__ or "").strip() + "\n\nAttributes\n----------\n"
                   + "\n".join(f"{k.name} : {'float' if k.kind == 'float' else 'str'}\n    "
                               f"{k.doc}" for k in TOP.keys)
                   + "\n" + "\n".join(f"{t.name} : {TABLE_CLASSES[t.name].__name__}\n    "
                                      f"``[{t.name}]``: {t.title}" for t in TABLES))
    return cls


Scenario = _scenario_class()


def schema() -> dict[str, tuple[Key, ...]]:
    """The keys of every table, for documentation and checks.

    Returns
    -------
    dict
        ``""`` for the top-level keys, each table's name for its keys (``adaptation.<law>`` for
        each registered law's keys, after ``adaptation``), and ``"commands.<axis>"`` for the keys
        of a command element.
    """
    out: dict[str, tuple[Key, ...]] = {"": TOP.keys}
    for table in TABLES:
        out[table.name] = table.keys
        for sub in table.nested_tables():
            out[sub.name] = sub.keys
    out[COMMAND_ELEMENT.name] = COMMAND_ELEMENT.keys
    return out


def all_tables() -> tuple[Table, ...]:
    """Every table, registries read now: the top level, each table and its sub-tables, the
    command element."""
    out = [TOP]
    for table in TABLES:
        out.append(table)
        out.extend(table.nested_tables())
    out.append(COMMAND_ELEMENT)
    return tuple(out)


def max_nesting() -> int:
    """How deep the schema nests: the most levels of any key's path.

    ``commands.q[0].kind`` has four (the table, the axis' array, the element, its key), and no
    key nests deeper; a document that nests deeper cannot be a scenario.
    """
    def depth(key: Key) -> int:
        if key.kind in ("floats", "choices"):
            return 1
        if key.kind == "elements":
            return 2 + max(depth(k) for k in key.element.keys)
        return 0

    deepest = max(1 + depth(k) for k in TOP.keys)
    for table in TABLES:
        deepest = max(deepest, *(2 + depth(k) for k in table.keys))
        for sub in table.nested_tables():
            deepest = max(deepest, 2, *(3 + depth(k) for k in sub.keys))
    return deepest


def default_value(key: Key, table: Mapping[str, Any]) -> Any:
    """The default of ``key`` given the table's values so far (None for an unset optional key).

    Raises
    ------
    LookupError
        For a required key.
    """
    d = key.default_value
    if d is REQUIRED:
        raise LookupError(key.name)
    if d is UNSET:
        return None
    if isinstance(d, Derived):
        return d.compute(table)
    return d
