"""From a scenario to the blocks of a flight: FCC parameters, models, plant, controller, delay.

The one place that reads a :class:`~gtm_adaptive.scenario.Scenario` and builds what flies it, so
that the closed loop (:mod:`gtm_adaptive.flight`), the analyses (:mod:`gtm_adaptive.mimo`,
``margins``) and the reports all get the same FCC and the same models for a scenario.

The linear rate models come from trimming and linearizing the aircraft, which takes a fraction of
a second; they are cached per process by exactly what trim and linearize read: the flight
condition and the damage (case and severity).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from gtm_adaptive.delay import TransportDelay
from gtm_adaptive.errors import UserError
from gtm_adaptive.fcc.computer import FCCParameters, FlightControlComputer
from gtm_adaptive.fcc.laws import law_module
from gtm_adaptive.plant import FlightCondition, linearize
from gtm_adaptive.plant import atmosphere as air
from gtm_adaptive.plant.aircraft import JSBSimAircraft
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.instruments import Instruments
from gtm_adaptive.plant.linear import LinearRatePlant
from gtm_adaptive.plant.linear_full import LinearFullPlant
from gtm_adaptive.plant.linear_model import linearize_full
from gtm_adaptive.plant.sensors import Measurement
from gtm_adaptive.plant.stored import stored
from gtm_adaptive.registry import Registry, path_of

__all__ = ["PLANTS", "PlantEntry", "atmosphere_of", "damage_of", "damaged_model", "fcc_parameters",
           "flight_condition", "full_model", "instruments_of", "make_controller", "make_delay",
           "make_plant", "nominal_model", "plant_title", "rate_model", "register_plant"]


def fcc_parameters(scenario) -> FCCParameters:
    """The FCC's parameters from a scenario (radians and rad/s)."""
    c, a, t = scenario.controller, scenario.adaptation, scenario.tuner
    dt = 1.0 / scenario.rate_hz
    law = a.law
    return FCCParameters(
        dt=dt,
        reference_bandwidth=tuple(c.reference_model_rad_s),
        kp=tuple(c.kp_resolved), ki=tuple(c.ki_resolved),
        lyapunov_q=tuple(c.lyapunov_q),
        adaptation=a.mode, gamma=tuple(a.gamma), basis=a.basis, basis_scale=a.basis_scale,
        basis_state_scale=a.basis_state_scale,
        weight_limit=a.weight_limit, tuned_axes=tuple(t.axes), gamma_apply_to=t.apply_to,
        target_pm_deg=t.target_pm_deg, window_steps=scenario.window_steps,
        gamma_min=t.gamma_min, gamma_max=t.gamma_max,
        law=law, law_settings=tuple(sorted(a.law_settings(law).items())),
    )


def flight_condition(scenario) -> FlightCondition:
    """The scenario's trim condition (with its bank and flight-path angle)."""
    tr = scenario.trim
    return FlightCondition(altitude_ft=tr.altitude_ft, mach=tr.mach, kcas=tr.kcas,
                           bank_deg=tr.bank_deg, gamma_deg=tr.gamma_deg)


def atmosphere_of(scenario) -> air.Atmosphere:
    """The air of the scenario's ``[atmosphere]`` (still air when nothing is set)."""
    a = scenario.atmosphere
    t, w = a.turbulence, a.wind
    return air.Atmosphere(
        turbulence=air.Turbulence(t.model, t.index if t.model != "none" else 0, t.w20_kt,
                                  t.seed),
        gusts=tuple(air.Gust(g.start_s, g.rise_s, g.steady_s, g.decay_s, g.magnitude_fps,
                             g.frame, (g.x, g.y, g.z)) for g in a.gusts),
        wind=air.Wind(w.from_deg, w.speed_kt, w.ramp_start_s,
                      w.ramp_duration_s if w.ramp_duration_s is not None else 0.0,
                      w.ramp_to_speed_kt if w.ramp_to_speed_kt is not None else w.speed_kt,
                      w.ramp_to_from_deg if w.ramp_to_from_deg is not None else w.from_deg))


def instruments_of(scenario) -> Instruments | None:
    """The aircraft's instruments the scenario's FCC reads (None for ``sensors.model =
    "ideal"``: the truth)."""
    s = scenario.sensors
    if s.model == "ideal":
        return None
    noise, bias = s.instrument_figures()
    return Instruments.from_degrees(noise, bias, s.seed)


def damage_of(scenario) -> Damage | None:
    """The damage the scenario flies (None when ``damage.enabled`` is false)."""
    d = scenario.damage
    return Damage.named(d.case, d.severity) if d.enabled else None


_MODELS: dict = {}


def rate_model(condition: FlightCondition, damage: Damage | None = None):
    """The linear rate model of the aircraft trimmed at ``condition`` with ``damage`` (cached)."""
    key = (condition, damage)
    if key not in _MODELS:  # and on disk, between processes (gtm_adaptive.plant.stored)
        _MODELS[key] = stored("rate-model", lambda: linearize(condition, damage=damage),
                              condition, damage)
    return _MODELS[key]


_FULL_MODELS: dict = {}


def full_model(condition: FlightCondition, damage: Damage | None = None):
    """The full linear model of the aircraft trimmed at ``condition`` with ``damage`` (cached
    like :func:`rate_model`)."""
    key = (condition, damage)
    if key not in _FULL_MODELS:
        _FULL_MODELS[key] = linearize_full(condition, damage=damage)
    return _FULL_MODELS[key]


def nominal_model(scenario):
    """The undamaged aircraft's linear rate model at the scenario's trim: the inversion's model
    (A1*, A2*, B* of eq 19)."""
    return rate_model(flight_condition(scenario))


def damaged_model(scenario):
    """The damaged aircraft's linear rate model at the scenario's trim condition, with the
    scenario's case and severity (its damage as if enabled)."""
    d = scenario.damage
    return rate_model(flight_condition(scenario), Damage.named(d.case, d.severity))


@dataclass(frozen=True)
class PlantEntry:
    """What a plant name builds: the entry of :data:`PLANTS`.

    Attributes
    ----------
    title : str
        What flies, in a few words (``delay-margin``'s text says it: "plant: <title>").
    make : callable
        ``make(scenario) -> Plant``: the plant (:class:`gtm_adaptive.plant.base.Plant`) set up
        to fly the validated scenario; a scenario it cannot fly is refused with an error whose
        message names the key and what is allowed.
    """

    title: str
    make: Callable[[Any], Any]


def _check_plant(name: str, entry) -> None:
    if not isinstance(entry, PlantEntry):
        raise TypeError(f"plant {name!r}: an entry of gtm_adaptive.assembly.PLANTS is a "
                        f"gtm_adaptive.assembly.PlantEntry(title, make), got "
                        f"{type(entry).__name__}")


def _still_air(name: str, scenario) -> None:
    if not scenario.atmosphere.still or scenario.sensors.model != "ideal":
        raise UserError(f"plant {name}: the linear models fly neither the atmosphere nor "
                        "the aircraft's instruments; allowed: the jsbsim plant, or "
                        "atmosphere.turbulence.model = \"none\", no atmosphere.gusts or wind "
                        "and sensors.model = \"ideal\"")


def _jsbsim(scenario):
    return JSBSimAircraft(dt=scenario.dt_s, condition=flight_condition(scenario),
                          properties=scenario.aircraft.jsbsim_properties(),
                          damage=damage_of(scenario), damage_time_s=scenario.damage.time_s,
                          measurement=Measurement.of_scenario(scenario.sensors,
                                                              scenario.n_steps + 1),
                          atmosphere=atmosphere_of(scenario),
                          instruments=instruments_of(scenario))


def _linear_rate(scenario, name: str):
    _still_air(name, scenario)
    damage = damage_of(scenario)
    return LinearRatePlant(nominal_model(scenario), scenario.dt_s,
                           scenario.aircraft.actuator_bandwidth_rad_s,
                           damaged=damaged_model(scenario) if damage is not None else None,
                           damage_time_s=scenario.damage.time_s,
                           damaged_dynamics=name == "linear-damaged",
                           severity=damage.severity if damage is not None else 0.0,
                           measurement=Measurement.of_scenario(scenario.sensors,
                                                               scenario.n_steps + 1))


def _linear_full(scenario):
    _still_air("linear-full", scenario)
    damage = damage_of(scenario)
    condition = flight_condition(scenario)
    return LinearFullPlant(full_model(condition), scenario.dt_s,
                           scenario.aircraft.actuator_bandwidth_rad_s,
                           damaged=(full_model(condition, damage)
                                    if damage is not None else None),
                           damage_time_s=scenario.damage.time_s,
                           severity=damage.severity if damage is not None else 0.0,
                           measurement=Measurement.of_scenario(scenario.sensors,
                                                               scenario.n_steps + 1))


JSBSIM = PlantEntry("the JSBSim aircraft", _jsbsim)
LINEAR_NOMINAL = PlantEntry(
    "linear rate model with the undamaged dynamics, which the inversion cancels exactly (the "
    "ideal plant of eq 30), and the damage as its moment step",
    lambda scenario: _linear_rate(scenario, "linear-nominal"))
LINEAR_DAMAGED = PlantEntry("linear rate model, damaged from the damage time",
                            lambda scenario: _linear_rate(scenario, "linear-damaged"))
LINEAR_FULL = PlantEntry("full linear model of the rigid aircraft (all ten states), damaged "
                         "from the damage time", _linear_full)

#: What a flight can fly: the JSBSim aircraft, or the linear rate model (eq 18) with the
#: undamaged dynamics (the ideal plant of eq 30, the damage as its moment step only) or with the
#: damaged dynamics from the damage on (the paper's own setting), or the full linear model of
#: the rigid aircraft (all ten states, :mod:`gtm_adaptive.plant.linear_full`), damaged from the
#: damage on; and the plants of installed plugins (entry-point group ``gtm_adaptive.plants``,
#: each naming a :class:`PlantEntry` as ``module:attribute``) and those a script registers with
#: :func:`register_plant`. Iterating gives the names, the default (``jsbsim``) first.
PLANTS = Registry("gtm_adaptive.plants", {
    "jsbsim": "gtm_adaptive.assembly:JSBSIM",
    "linear-nominal": "gtm_adaptive.assembly:LINEAR_NOMINAL",
    "linear-damaged": "gtm_adaptive.assembly:LINEAR_DAMAGED",
    "linear-full": "gtm_adaptive.assembly:LINEAR_FULL",
}, "plant", _check_plant)


def register_plant(name: str, entry: str | PlantEntry) -> str:
    """Register a plant for this process and the worker processes it starts; returns ``name``.

    Parameters
    ----------
    name : str
        The plant's name (``--plant``, ``[delay_margin] plant``): letters, digits, ``_``, ``-``.
    entry : str or PlantEntry
        The dotted path ``module:attribute`` of a :class:`PlantEntry`, or the entry itself when
        its module holds it as a module-level attribute (found by identity), so that a worker
        process imports it by path.

    Raises
    ------
    TypeError
        For something that is not a :class:`PlantEntry`, or an entry not found in its module.
    ValueError
        For a name another plant already has.
    """
    PLANTS.register(name, entry if isinstance(entry, str) else path_of(entry, entry.make))
    return name


def plant_title(name: str) -> str:
    """What the plant ``name`` flies, in a few words."""
    return PLANTS.get(name).title


def make_plant(scenario, name: str = "jsbsim"):
    """The plant ``name`` (one of :data:`PLANTS`) set up to fly ``scenario``.

    Raises
    ------
    ValueError
        For a name not in :data:`PLANTS`.
    UserError
        For a linear plant and a scenario with an atmosphere or instruments, which it cannot fly.
    """
    if name not in PLANTS:
        raise ValueError(f"plant = {name!r}; allowed: {', '.join(PLANTS)}")
    return PLANTS.get(name).make(scenario)


def make_controller(scenario, model, delta_max, params: FCCParameters | None = None):
    """The scenario's flight-control computer on the nominal ``model``, with command limits
    ``delta_max`` (rad).

    A law module may bring an FCC of its own structure (``make_controller(params, model,
    delta_max)``, an L1 controller for instance); the others fly in
    :class:`~gtm_adaptive.fcc.computer.FlightControlComputer`.
    """
    params = params or fcc_parameters(scenario)
    module = law_module(params.law)
    build = getattr(module, "make_controller", None)
    if build is not None:
        return build(params, model, delta_max)
    return FlightControlComputer(params, model, delta_max)


def make_delay(scenario, model) -> TransportDelay:
    """The transport delay of the scenario, filled with the nominal trim command."""
    return TransportDelay(scenario.delay_steps, model.delta_trim_rad)
