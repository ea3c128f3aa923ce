"""The scenario schema, declared once: every table, its keys, its derived values, its checks.

Each table is a frozen dataclass declared with :func:`gtm_adaptive.parameters.table`: one field
per key, whose :class:`~gtm_adaptive.parameters.Key` (name, kind, default, unit, range, doc) says
how it is checked, defaulted and documented, beside the methods of what is derived from the values
(``Controller.kp_resolved``, ``Commands.rate_command_array``) and the table's cross-key checks.
Two tables read registries when a scenario is checked, so that a new entry there needs no change
here:

- ``damage.case`` is one of :func:`gtm_adaptive.plant.damage.case_names`;
- ``adaptation.law`` is one of :func:`gtm_adaptive.fcc.laws.law_names`, and each law's own keys
  (``law_module(name).PARAMETERS``, keys of the same type) form the table ``[adaptation.<law>]``.

The ranges are what the values mean physically, so that no accepted value overflows in the FCC or
the analysis; each range is stated in ``scenarios/README.md``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gtm_adaptive.delay import delay_steps
from gtm_adaptive.errors import UserError
from gtm_adaptive.parameters import (
    FILE_STEM,
    UNSET,
    Derived,
    Key,
    Registered,
    Settings,
    Table,
    TableObject,
    choice,
    choices,
    flag,
    number,
    numbers,
    subtable,
    table,
    text,
)
from gtm_adaptive.scenario.air_tables import (  # noqa: F401  (re-exported)
    SEVERITIES,
    TURBULENCE_MODELS,
    Atmosphere,
    Gust,
    Turbulence,
    Wind,
)
from gtm_adaptive.scenario.command_tables import (
    CommandElement,
    Commands,
)
from gtm_adaptive.scenario.constants import AXES, MAX_DURATION_S
from gtm_adaptive.scenario.sensor_tables import (  # noqa: F401  (re-exported)
    INSTRUMENT_KEYS,
    SIGNAL_NAMES,
    Sensors,
)
from gtm_adaptive.tomltext import number_text, to_toml

DEFAULT_SCENARIO = "damaged_metrics_driven.toml"
_REL_TOL_STEPS = 1e-9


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


DAMAGE_CASES = Registered(_case_names, _default_case, "the damage cases of gtm_adaptive.plant.damage")
LAWS = Registered(_law_names, _default_law, "the adaptive laws of gtm_adaptive.fcc.laws")


def law_tables() -> tuple[Table, ...]:
    """The table ``[adaptation.<law>]`` of every registered law, from its ``PARAMETERS``.

    Raises
    ------
    ValueError
        For a law whose declaration cannot make a table (its name is also a key of
        ``[adaptation]``, a parameter is not a :class:`~gtm_adaptive.parameters.Key`, is declared
        twice, or has a default outside its range): a fault of the law module, named in the
        message.
    """
    from gtm_adaptive.fcc import laws

    shared = set(Adaptation.__table__.key_names)
    out = []
    for name in laws.law_names():
        module = laws.law_module(name)
        where = f"adaptive law {name!r} ({module.__name__})"
        if name in shared:
            raise ValueError(f"{where}: its name is also a key of [adaptation]; a law's name "
                             f"must differ from {', '.join(sorted(shared))}")
        keys = tuple(getattr(module, "PARAMETERS", ()))
        for key in keys:
            if not isinstance(key, Key) or not key.name:
                raise ValueError(f"{where}: PARAMETERS holds {key!r}; each must be a named "
                                 "gtm_adaptive.parameters.Key")
            if key.is_number and key.kind != "floats" and (
                    not (math.isfinite(key.default) or key.default in (key.lo, key.hi))
                    or not key.in_range(key.default)):
                raise ValueError(f"{where}: parameter {key.name} has the default "
                                 f"{number_text(key.default)}, outside its range "
                                 f"{key.range_text()}")
            if key.kind in ("choice",) and key.default not in key.allowed:
                raise ValueError(f"{where}: parameter {key.name} has the default "
                                 f"{key.default!r}, not one of {key.range_text()}")
        names = [k.name for k in keys]
        if len(set(names)) != len(names):
            raise ValueError(f"{where}: a parameter is declared twice: {', '.join(names)}")
        out.append(Table(f"adaptation.{name}", getattr(module, "TITLE", name), keys))
    return tuple(out)


# ---------------------------------------------------------------------------------------------
# [aircraft]
# ---------------------------------------------------------------------------------------------


def aircraft_models() -> list[str]:
    """The JSBSim models in the project's ``aircraft/`` folder (``aircraft/<m>/<m>.xml``)."""
    from gtm_adaptive.paths import aircraft_dir

    try:
        root = aircraft_dir()
    except FileNotFoundError:
        return []
    return sorted(d.name for d in root.iterdir() if (d / f"{d.name}.xml").is_file())


def _aircraft_dir_text() -> str:
    from gtm_adaptive.paths import aircraft_dir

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


@table("aircraft", "which JSBSim model flies, and its actuators.", checks=(_check_model,))
class Aircraft(TableObject):
    model: str = text("gtm", "JSBSim model: a folder aircraft/<model>/<model>.xml.")
    actuator_bandwidth_rad_s: float = number(
        20.0, "First-order lag C of the primary-surface actuators, C/(s + C) (ailerons, roll "
        "spoilers, elevator, rudder): the aircraft's `fcs/actuator-bandwidth-rad_s`.", "rad/s",
        1.0, 10000.0)
    aileron_rate_limit_deg_s: float = number(55.0, "Aileron actuator rate limit.", "deg/s", 1.0,
                                             100000.0)
    spoiler_rate_limit_deg_s: float = number(60.0, "Roll-spoiler actuator rate limit.", "deg/s",
                                             1.0, 100000.0)
    elevator_rate_limit_deg_s: float = number(40.0, "Elevator actuator rate limit.", "deg/s",
                                              1.0, 100000.0)
    rudder_rate_limit_deg_s: float = number(50.0, "Rudder actuator rate limit.", "deg/s", 1.0,
                                            100000.0)

    def jsbsim_properties(self) -> dict[str, float]:
        """The aircraft properties these settings write (SI / radians)."""
        return {
            "fcs/actuator-bandwidth-rad_s": self.actuator_bandwidth_rad_s,
            "fcs/aileron-rate-limit-rad_s": self.aileron_rate_limit_rad_s,
            "fcs/spoiler-rate-limit-rad_s": self.spoiler_rate_limit_rad_s,
            "fcs/elevator-rate-limit-rad_s": self.elevator_rate_limit_rad_s,
            "fcs/rudder-rate-limit-rad_s": self.rudder_rate_limit_rad_s,
        }


# ---------------------------------------------------------------------------------------------
# [trim]
# ---------------------------------------------------------------------------------------------


def _check_one_speed(sc, ctx) -> None:
    if ctx.given("trim.mach") and ctx.given("trim.kcas"):
        raise ctx.error("trim.kcas", "trim.mach and trim.kcas are both given; allowed: exactly "
                        "one of them (mach 0.2..0.9 or kcas 100..400 kt)")


def _check_bank_limit(sc, ctx) -> None:
    bank, limit = sc.trim.bank_deg, sc.limits.max_bank_deg
    if abs(bank) >= limit:
        raise ctx.error("trim.bank_deg", f"{number_text(bank)} deg is not inside the departure "
                        f"bound limits.max_bank_deg = {number_text(limit)} deg; allowed: "
                        "|trim.bank_deg| < limits.max_bank_deg")


_TRIMS: dict = {}


def _check_manoeuvre(sc, ctx) -> None:
    """A manoeuvring trim (a bank or a flight-path angle) must be one the aircraft can hold:
    JSBSim trims it now (once per condition and process) and a trim it cannot reach is refused
    here, with JSBSim's reason, before any flight."""
    tr = sc.trim
    if tr.bank_deg == 0.0 and tr.gamma_deg == 0.0:
        return
    from gtm_adaptive.errors import TrimError
    from gtm_adaptive.plant import FlightCondition, load_fdm, trim

    condition = FlightCondition(altitude_ft=tr.altitude_ft, mach=tr.mach, kcas=tr.kcas,
                                bank_deg=tr.bank_deg, gamma_deg=tr.gamma_deg)
    if condition not in _TRIMS:
        try:
            trim(load_fdm(), condition)
            _TRIMS[condition] = ""
        except TrimError as exc:
            _TRIMS[condition] = str(exc)
    reason = _TRIMS[condition]
    if reason:
        key = "trim.bank_deg" if tr.bank_deg != 0.0 else "trim.gamma_deg"
        raise ctx.error(key, f"{number_text(getattr(tr, key.split('.')[1]))} deg cannot be "
                        f"trimmed: {reason}; allowed: a bank and flight path the aircraft can "
                        "hold at this altitude and speed (a smaller trim.bank_deg or "
                        "trim.gamma_deg, or another speed)")


@table("trim", "the flight condition the aircraft is trimmed at; one of mach and kcas is set. "
       "A bank, a flight-path angle or both make it a steady turn, climb or climbing turn "
       "(JSBSim's FGTrim).", checks=(_check_one_speed, _check_bank_limit, _check_manoeuvre))
class Trim(TableObject):
    altitude_ft: float = number(15000.0, "Trim altitude (pressure altitude above sea level).",
                                "ft", 1000.0, 45000.0)
    mach: float | None = number(
        Derived("`0.6`, or not set when kcas is given",
                lambda v: None if v["kcas"] is not None else 0.6),
        "Trim Mach number. Give at most one of mach and kcas; giving kcas drops the default "
        "mach.", "", 0.2, 0.9)
    kcas: float | None = number(UNSET, "Trim calibrated airspeed, instead of mach.", "kt", 100.0,
                                400.0)
    flight_phase: str = choice("cruise", ("cruise", "approach"),
                               "Flight phase of the condition, for the handling-quality levels "
                               "of `gtm-adaptive modes`: MIL-F-8785C Category B (cruise) or C "
                               "(approach).")
    bank_deg: float = number(0.0, "Bank of a steady coordinated turn (> 0 right wing down, "
                             "turning right), trimmed by JSBSim's turn trim; 0: no turn. The "
                             "trim's body rates are the FCC's trim rates: its rate commands are "
                             "changes from them.", "deg", -80.0, 80.0)
    gamma_deg: float = number(0.0, "Flight-path angle (> 0 climbing); 0: level. With bank_deg, "
                              "a climbing or descending turn.", "deg", -20.0, 20.0)


# ---------------------------------------------------------------------------------------------
# [damage]
# ---------------------------------------------------------------------------------------------


def _check_damage_time(sc, ctx) -> None:
    d = sc.damage
    if d.enabled and d.time_s >= sc.duration_s:
        raise ctx.error("damage.time_s", f"{number_text(d.time_s)} s is not before the end of "
                        f"the flight; allowed: 0 <= damage.time_s < duration_s = "
                        f"{number_text(sc.duration_s)} s")


@table("damage", "the damage the aircraft suffers in flight.", checks=(_check_damage_time,))
class Damage(TableObject):
    enabled: bool = flag(False, "Whether the damage (damage.case) happens during the flight.")
    time_s: float = number(2.0, "Time of the damage; must be before the end (duration_s).", "s",
                           0.0, MAX_DURATION_S)
    severity: float = number(1.0, "Fraction of the damage, for every case: it scales every "
                             "increment of the case (aerodynamic and mass effects); 1 is the "
                             "full case, 0 none.", "", 0.0, 1.0)
    case: str = choice(None, DAMAGE_CASES, "Which damage: a case the aircraft carries "
                       "(registered in `gtm_adaptive.plant.damage`); `left_wingtip` is the loss "
                       "of 25 % of the left wing (span) with its aileron.")


# ---------------------------------------------------------------------------------------------
# [controller]
# ---------------------------------------------------------------------------------------------


@table("controller", "reference model, PI gains (always filled in) and the Lyapunov weights.")
class Controller(TableObject):
    reference_model_rad_s: tuple[float, float, float] = numbers(
        (3.5, 2.5, 2.0), "First-order reference-model frequencies omega_m (eq 20) for [p, q, r].",
        "rad/s", 0.1, 20.0)
    pi_zeta: float = number(1.0 / math.sqrt(2.0), "Damping ratio of the PI error dynamics used to "
                            "derive kp and ki.", "", 0.1, 2.0)
    pi_omega_n_rad_s: tuple[float, float, float] = numbers(
        Derived("reference_model_rad_s", lambda v: v["reference_model_rad_s"]),
        "Natural frequencies of the PI error dynamics for [p, q, r].", "rad/s", 0.1, 20.0)
    # kp = 2 zeta omega_n and ki = omega_n^2 span [0.02, 80] and [0.01, 400] over the ranges
    # above; the bounds keep P (eq 29's Lyapunov matrix, P22 ~ q / (2 ki kp)) finite.
    kp: tuple[float, float, float] = numbers(
        Derived("2 pi_zeta pi_omega_n_rad_s",
                lambda v: tuple(2.0 * v["pi_zeta"] * w for w in v["pi_omega_n_rad_s"])),
        "Proportional gains (eq 21) for [p, q, r].", "1/s", 0.01, 100.0)
    ki: tuple[float, float, float] = numbers(
        Derived("pi_omega_n_rad_s²", lambda v: tuple(w * w for w in v["pi_omega_n_rad_s"])),
        "Integral gains (eq 21) for [p, q, r].", "1/s^2", 0.001, 1000.0)
    lyapunov_q: tuple[float, float, float] = numbers(
        (1.0, 1.0, 1.0), "Per-axis weight q_j of Q = q_j I (2x2) in the Lyapunov equation "
        "P A_c + A_c' P = -Q that defines P for the adaptive law; P, and so the adaptation rate, "
        "scales with it.", "", 0.001, 1000.0)

    @property
    def kp_resolved(self) -> tuple[float, float, float]:
        """The proportional gains in use (the same as ``kp``, which is always filled in)."""
        return self.kp

    @property
    def ki_resolved(self) -> tuple[float, float, float]:
        """The integral gains in use (the same as ``ki``, which is always filled in)."""
        return self.ki


# ---------------------------------------------------------------------------------------------
# [adaptation]
# ---------------------------------------------------------------------------------------------


@table("adaptation", "the adaptive law, its gain and its basis.", nested=law_tables,
       nested_field="laws")
class Adaptation(TableObject):
    law: str = choice(None, LAWS, "The adaptive law (registered in `gtm_adaptive.fcc.laws`); "
                      "`mrac` is the paper's MRAC (eq 10). Each law's own keys are in its table "
                      "[adaptation.<law>].")
    mode: str = choice("tuned", ("off", "fixed", "tuned"),
                       "off: baseline controller (no u_ad); fixed: the adaptive law with "
                       "constant gamma; tuned: the adaptive law with gamma re-computed each "
                       "tuner window to hold tuner.target_pm_deg.")
    gamma: tuple[float, float, float] = numbers(
        (1000.0, 1000.0, 1000.0), "Adaptive gain per axis [p, q, r]: the constant value (fixed), "
        "or the value during the first tuner window for a tuned axis.", "", 0.0, 1.0e6,
        lo_open=True)
    basis: str = choice("rates_angles", ("rates_angles",),
                        "Basis beta(x) of u_ad = W' beta: s [1, p, q, r, alpha - alpha_trim, "
                        "beta - beta_trim, phi - phi_trim] (a bias and linear neurons).")
    basis_scale: float = number(
        0.6, "Scale s of the basis beta. It sets alpha_0 = mean beta' beta (about s^2, the bias "
        "term dominates) and so the meaning of a fixed gamma: 0.6 gives alpha_0 about 0.37 on "
        "the damaged pitch doublet, where gamma = 1000 is the paper's low-margin case (about "
        "21.5 deg). From 0.001 (alpha_0 about 1e-6, the tuner's floor for a vanished excitation) "
        "to 10.", "", 0.001, 10.0)
    basis_state_scale: float = number(
        1.0, "Weight k of the state neurons against the bias neuron: beta = s [1, k p, k q, k r, "
        "k (alpha - alpha_trim), k (beta - beta_trim), k (phi - phi_trim)]. 1 takes the rates "
        "(rad/s) and angle deviations (rad) as they are; 0 leaves the bias alone, for which the "
        "BLSA linear equivalent of the adaptive law (eq 27) is exact. The reproduction report's "
        "basis study shows how it moves the tolerated delay.", "", 0.0, 1.0e3)
    weight_limit: float = number(1000.0, "Projection bound on the norm of each axis' weight "
                                 "vector W_j (inf: no bound).", "", 0.0, math.inf, lo_open=True)
    integration: str = choice("euler", ("euler",),
                              "Integration of the adaptive law dW/dt = -gamma beta e' P b over a "
                              "step: forward Euler, W(k+1) = W(k) + dt dW/dt(k), with u_ad(k) "
                              "from W(k).")
    laws: Mapping[str, Settings] = Settings()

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
        limit = analysis.gamma_limit(alpha0)
        if got < want - 0.02 * abs(want) and gain >= limit * (1.0 - 1e-12) \
                and limit < t.gamma_max:
            raise ctx.error("tuner.target_pm_deg", f"{number_text(target)} deg: on axis {axis} "
                            f"the {law} law reaches it only with a gain beyond the stability "
                            f"limit of its stepped update at rate_hz = {number_text(sc.rate_hz)}"
                            f": {analysis.limit_text(alpha0)} (at alpha0 = basis_scale^2 = "
                            f"{alpha0:.3g} that gain gives {got:.4g} against {want:.4g}); "
                            "allowed: a target the law holds within the limit (lower it, or "
                            "raise rate_hz)")
        if got < want - 0.02 * abs(want):
            raise ctx.error("tuner.target_pm_deg", f"{number_text(target)} deg: on axis {axis} "
                            f"the {law} law reaches it only with a gain outside [tuner.gamma_min, "
                            f"tuner.gamma_max] = [{number_text(t.gamma_min)}, "
                            f"{number_text(t.gamma_max)}] (at alpha0 = basis_scale^2 = "
                            f"{alpha0:.3g} the gain {gain:.4g} gives {got:.4g} against "
                            f"{want:.4g}); allowed: a target the law holds within the bounds "
                            "(lower it, or widen the bounds)")


@table("tuner", "the metrics-driven gain tuner (used when adaptation.mode = \"tuned\").",
       checks=(_check_window, _check_gamma_bounds, _check_reachable))
class Tuner(TableObject):
    target_pm_deg: float = number(
        45.0, "Phase margin of the ideal open loop (eq 30, or the adaptive law's own linear "
        "equivalent) that the tuner holds; must be reachable by the law with the axis' PI gains "
        "(about 65.5 deg for MRAC with the default pitch gains).", "deg", 1.0, 90.0,
        hi_open=True)
    window_s: float = number(0.65, "Tuner window T (eq 26): alpha_0 is the mean of beta' beta "
                             "over round(window_s rate_hz) steps; at least two steps.", "s", 0.0,
                             60.0, lo_open=True)
    axes: tuple[str, ...] = choices(("q",), AXES, "Axes the BLSA analysis runs on (their gamma "
                                    "is tuned and, with fixed gains, their margins are "
                                    "estimated); distinct, at least one.", min_items=1)
    apply_to: str = choice("all", ("all", "tuned"),
                           "all: the tuned gamma is the one scalar gamma of the adaptive law "
                           "(eq 10), so the axes not analysed follow it (the smallest of the "
                           "tuned axes' gammas), as in the paper, which analyses pitch only; "
                           "tuned: only the analysed axes change, the others keep "
                           "adaptation.gamma.")
    gamma_min: float = number(1.0, "Lower clamp of the tuned gamma.", "", 0.0, 1.0e6,
                              lo_open=True)
    gamma_max: float = number(1.0e5, "Upper clamp of the tuned gamma; above gamma_min.", "", 0.0,
                              1.0e6, lo_open=True)

    @property
    def axis_indices(self) -> tuple[int, ...]:
        return tuple(AXES.index(a) for a in self.axes)


# ---------------------------------------------------------------------------------------------
# [limits], [outputs]
# ---------------------------------------------------------------------------------------------


def _check_min_altitude(sc, ctx) -> None:
    low, trim_alt = sc.limits.min_altitude_ft, sc.trim.altitude_ft
    if low >= trim_alt:
        raise ctx.error("limits.min_altitude_ft", f"{number_text(low)} ft is not below "
                        f"trim.altitude_ft = {number_text(trim_alt)} ft; allowed: "
                        "0 <= limits.min_altitude_ft < trim.altitude_ft")


@table("limits", "departure bounds (degrees and feet in the file; radians as properties).",
       checks=(_check_min_altitude,))
class Limits(TableObject):
    max_rate_deg_s: float = number(60.0, "Departure when any |p|, |q|, |r| exceeds this.",
                                   "deg/s", 0.0, 360.0, lo_open=True)
    max_bank_deg: float = number(75.0, "Departure when |bank angle| exceeds this.", "deg", 0.0,
                                 180.0, lo_open=True)
    max_pitch_deg: float = number(45.0, "Departure when |pitch angle| exceeds this.", "deg", 0.0,
                                  90.0, lo_open=True)
    max_alpha_deg: float = number(20.0, "Departure when the angle of attack exceeds this.",
                                  "deg", 0.0, 90.0, lo_open=True)
    min_alpha_deg: float = number(-10.0, "Departure when the angle of attack falls below this.",
                                  "deg", -90.0, 0.0, hi_open=True)
    min_altitude_ft: float = number(500.0, "Departure below this altitude; below "
                                    "trim.altitude_ft.", "ft", 0.0, 45000.0)
    max_beta_deg: float = number(20.0, "Departure when |sideslip| exceeds this.", "deg", 0.0,
                                 90.0, lo_open=True)


@table("outputs", "recording and viewing.")
class Outputs(TableObject):
    mcap: bool = flag(True, "Record the flight to an MCAP file.")
    directory: str = text("flights", "Folder for recordings (relative to the current folder "
                          "unless absolute).", kind="path")
    rerun: str = choice("off", ("off", "spawn", "serve", "save"),
                        "Rerun viewer: off, spawn a viewer, serve to a web viewer, or save an "
                        ".rrd file.")


# ---------------------------------------------------------------------------------------------
# The scenario: the top level
# ---------------------------------------------------------------------------------------------


def _check_delay(sc, ctx) -> None:
    try:
        delay_steps(sc.delay_s, 1.0 / sc.rate_hz, exact=sc.delay_mode == "exact")
    except ValueError as exc:
        raise ctx.error("delay_s", str(exc)) from None


@table("", "A scenario: the top-level keys.", checks=(_check_delay,))
class Scenario(TableObject):
    """A validated scenario: every default filled in.

    ``source`` (the file, or ``"<string>"``) and ``source_text`` (the file's text as read) are
    kept for logs and do not take part in comparisons; ``overrides`` lists the ``--set`` strings
    applied. Build one with :func:`load_scenario` or :func:`parse_scenario` (the schema holds the
    defaults: ``parse_scenario("")`` is the all-defaults scenario). Each table is an attribute
    (``scenario.trim.altitude_ft``), in the order of the file and of the documentation.
    """

    name: str = text(FILE_STEM, "Name of the flight, used in logs and output file names: a file "
                     "name, not a path.", kind="name")
    description: str = text("", "Free text describing the scenario.")
    duration_s: float = number(40.0, "Length of the flight.", "s", 0.0, MAX_DURATION_S,
                               lo_open=True)
    delay_s: float = number(0.0, "Transport delay added between the FCC's surface commands and "
                            "the aircraft's actuator inputs (paper §V).", "s", 0.0, 1.0)
    delay_mode: str = choice("exact", ("exact", "interpolate"),
                             "How a delay is applied: `exact` refuses a delay that is not a "
                             "whole number of steps (relative tolerance 1e-9); `interpolate` "
                             "interpolates linearly between the two neighbouring delayed "
                             "commands.")
    rate_hz: float = number(120.0, "Simulation and FCC rate (one FCC step per JSBSim step).",
                            "Hz", 20.0, 1000.0)
    aircraft: Aircraft = subtable(Aircraft)
    trim: Trim = subtable(Trim)
    damage: Damage = subtable(Damage)
    atmosphere: Atmosphere = subtable(Atmosphere)
    commands: Commands = subtable(Commands)
    controller: Controller = subtable(Controller)
    adaptation: Adaptation = subtable(Adaptation)
    tuner: Tuner = subtable(Tuner)
    sensors: Sensors = subtable(Sensors)
    limits: Limits = subtable(Limits)
    outputs: Outputs = subtable(Outputs)
    source: str = dataclasses.field(default="<string>", compare=False)
    source_text: str = dataclasses.field(default="", compare=False, repr=False)
    overrides: tuple[str, ...] = dataclasses.field(default=(), compare=False)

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
        return self.to_dict()

    def to_toml(self) -> str:
        """The resolved scenario as TOML text."""
        return to_toml(self.resolved())


#: The top level's table (its keys, nested tables and checks).
TOP: Table = Scenario.__table__
#: The top-level tables, in the order of the file, of :meth:`Scenario.resolved` and of the
#: documentation.
TABLES: tuple[Table, ...] = tuple(cls.__table__ for _, cls in TOP.subtables)
#: The table of one command element (``[[commands.<axis>]]``).
COMMAND_ELEMENT: Table = CommandElement.__table__
#: The table of one gust (``[[atmosphere.gusts]]``).
GUST_ELEMENT: Table = Gust.__table__
#: The class of each declared table, by table name.
TABLE_CLASSES: dict[str, type] = {t.name: t.cls for t in (*TOP.walk(registries=False),
                                                        COMMAND_ELEMENT, GUST_ELEMENT)}


def schema() -> dict[str, tuple[Key, ...]]:
    """The keys of every table, for documentation and checks.

    Returns
    -------
    dict
        ``""`` for the top-level keys, each table's full name for its keys (nested tables after
        their table: ``adaptation.<law>`` for each registered law's keys), and
        ``"commands.<axis>"`` for the keys of a command element.
    """
    out: dict[str, tuple[Key, ...]] = {t.name: t.keys for t in TOP.walk()}
    out[COMMAND_ELEMENT.name] = COMMAND_ELEMENT.keys
    return out


def all_tables() -> tuple[Table, ...]:
    """Every table, registries read now: the top level, each table and its sub-tables, the
    command element."""
    return (*TOP.walk(), COMMAND_ELEMENT)


def max_nesting() -> int:
    """How deep the schema nests: the most levels of any key's path.

    ``commands.q[0].kind`` has four (the table, the axis' array, the element, its key), and no
    key nests deeper; a document that nests deeper cannot be a scenario.
    """
    def depth(key: Key) -> int:
        if key.kind in ("floats", "choices"):
            return 1
        if key.kind == "elements":
            return 2 + max(depth(k) for k in key.element.__table__.keys)
        return 0

    def table_depth(t: Table, level: int) -> int:
        # a table at ``level`` (0 for the top) holds keys one level down
        deepest = max((level + 1 + depth(k) for k in t.keys), default=level)
        for _, cls in t.subtables:
            deepest = max(deepest, table_depth(cls.__table__, level + 1))
        for sub in t.nested_tables():
            deepest = max(deepest, level + 1, table_depth(sub, level + 1))
        return deepest

    return table_depth(TOP, 0)
