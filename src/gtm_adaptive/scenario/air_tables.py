"""The scenario tables of the air: ``[atmosphere]`` with its turbulence, wind and gusts (JSBSim's
FGWinds, written by :mod:`gtm_adaptive.plant.atmosphere`)."""

from __future__ import annotations

from gtm_adaptive.parameters import (
    REQUIRED,
    UNSET,
    Derived,
    TableObject,
    choice,
    elements,
    integer,
    level,
    number,
    subtable,
    table,
)
from gtm_adaptive.scenario.constants import MAX_DURATION_S
from gtm_adaptive.tomltext import number_text

TURBULENCE_MODELS = ("none", "dryden", "tustin")
SEVERITIES = ("light", "moderate", "severe")


def _w20_default(values) -> float:
    from gtm_adaptive.plant.atmosphere import default_w20_kt

    return default_w20_kt(values["severity"])


@table("atmosphere.turbulence", "JSBSim's Dryden turbulence (FGWinds, MIL-F-8785C), from the "
       "trim on.")
class Turbulence(TableObject):
    model: str = choice("none", TURBULENCE_MODELS,
                        "none: still air; dryden: FGWinds' milspec model (turb-type 3, "
                        "MIL-HDBK-1797A's difference equations of the Dryden filters); tustin: "
                        "its Tustin transforms of the same filters (turb-type 4). Both take the "
                        "scale lengths and intensities of MIL-F-8785C for the altitude.")
    severity: str | int = level("moderate", SEVERITIES, 1, 7,
                                "The level: MIL-F-8785C's probability of exceedance, by name "
                                "(light 1e-2, moderate 1e-3, severe 1e-5: rows 3, 4 and 6 of "
                                "its figure 7, as FGWinds defines them) or by its row 1..7 "
                                "(2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6). At 15,000 ft light, "
                                "moderate and severe give sigma_u = sigma_v = sigma_w = 4.6, 8.0 "
                                "and 22.1 ft/s.")
    w20_kt: float = number(Derived("15, 30 or 45 kt for light, moderate or severe (MIL-F-8785C "
                                   "3.7.3); for a row, linear in it through 0 at 0 and those",
                                   _w20_default),
                           "The wind at 20 ft, which sets the intensity below 1,000 ft "
                           "(sigma_w = 0.1 W20; interpolated to the table's up to 2,000 ft).",
                           "kt", 0.0, 100.0)
    seed: int = integer(0, "Seed of the turbulence's noise (JSBSim's atmosphere/randomseed): the "
                        "same seed flies the same air.", "", 0, 2**31 - 1)

    @property
    def index(self) -> int:
        """The probability-of-exceedance row (3, 4, 6 for light, moderate, severe)."""
        from gtm_adaptive.plant.atmosphere import severity_index

        return severity_index(self.severity)


@table("atmosphere.wind", "a steady wind, and a ramp of it in time (a shear met in flight).")
class Wind(TableObject):
    from_deg: float = number(0.0, "Direction the wind blows from (true; 270: from the west).",
                             "deg", 0.0, 360.0)
    speed_kt: float = number(0.0, "Wind speed. The aircraft is trimmed in it (its air-relative "
                             "state is that of still air): a steady wind changes only its "
                             "ground track.", "kt", 0.0, 200.0)
    ramp_start_s: float | None = number(UNSET, "Start of a ramp of the wind to ramp_to_speed_kt "
                                        "from ramp_to_from_deg (the velocity changes linearly); "
                                        "not set: no ramp.", "s", 0.0, MAX_DURATION_S)
    ramp_duration_s: float | None = number(
        Derived("`5.0` with a ramp", lambda v: None if v["ramp_start_s"] is None else 5.0),
        "Length of the ramp (0: a step); only with ramp_start_s.", "s", 0.0, MAX_DURATION_S)
    ramp_to_speed_kt: float | None = number(
        Derived("speed_kt, with a ramp",
                lambda v: None if v["ramp_start_s"] is None else v["speed_kt"]),
        "Wind speed at the end of the ramp; only with ramp_start_s.", "kt", 0.0, 200.0)
    ramp_to_from_deg: float | None = number(
        Derived("from_deg, with a ramp",
                lambda v: None if v["ramp_start_s"] is None else v["from_deg"]),
        "Wind direction (from) at the end of the ramp; only with ramp_start_s.", "deg", 0.0,
        360.0)


@table("atmosphere.gusts", "one 1 - cos gust (FGWinds' cosine gust): it rises as 1 - cos over "
       "rise_s, holds, and decays over decay_s.")
class Gust(TableObject):
    start_s: float = number(REQUIRED, "Start of the gust; before the end of the flight and after "
                            "the end of the gust before (JSBSim runs one gust at a time).", "s",
                            0.0, MAX_DURATION_S)
    rise_s: float = number(0.5, "Rise time (1 - cos).", "s", 0.0, 600.0)
    steady_s: float = number(1.0, "Time at full magnitude.", "s", 0.0, 600.0)
    decay_s: float = number(0.5, "Decay time (1 - cos).", "s", 0.0, 600.0)
    magnitude_fps: float = number(REQUIRED, "Gust velocity (the air's, along the direction).",
                                  "ft/s", -200.0, 200.0)
    frame: str = choice("body", ("body", "wind", "local"),
                        "Axes of the direction: the aircraft's body or wind axes at the gust's "
                        "start, or local north-east-down.")
    x: float = number(0.0, "Direction, first component (body x forward, wind x along the "
                      "airspeed, or north); the direction is normalised.", "", -1.0, 1.0)
    y: float = number(0.0, "Direction, second component (right, or east).", "", -1.0, 1.0)
    z: float = number(1.0, "Direction, third component (down). The default, a body-z gust, is an "
                      "up/down gust: the air moving down (magnitude > 0) lowers alpha.", "",
                      -1.0, 1.0)

    @property
    def end_s(self) -> float:
        return self.start_s + self.rise_s + self.steady_s + self.decay_s


def _check_turbulence(sc, ctx) -> None:
    t = sc.atmosphere.turbulence
    if t.model != "none" and t.index == 0:  # pragma: no cover - the range starts at 1
        raise ctx.error("atmosphere.turbulence.severity", "0 is no turbulence")


def _check_gusts(sc, ctx) -> None:
    previous = None
    for i, g in enumerate(sc.atmosphere.gusts):
        where = f"atmosphere.gusts[{i}]"
        if g.end_s <= g.start_s:
            raise ctx.error(f"{where}.rise_s", f"the gust ends as it starts ({number_text(g.start_s)}"
                            " s): rise_s + steady_s + decay_s is 0; allowed: a total above 0 s")
        if g.start_s >= sc.duration_s:
            raise ctx.error(f"{where}.start_s", f"{number_text(g.start_s)} s is not before the end "
                            f"of the flight; allowed: start_s < duration_s = "
                            f"{number_text(sc.duration_s)} s")
        if g.x == 0.0 and g.y == 0.0 and g.z == 0.0:
            raise ctx.error(f"{where}.z", "the direction (x, y, z) is zero; allowed: a direction "
                            "with a non-zero component")
        if previous is not None and g.start_s < previous.end_s:
            raise ctx.error(f"{where}.start_s", f"{number_text(g.start_s)} s is before the end of "
                            f"atmosphere.gusts[{i - 1}] ({number_text(previous.end_s)} s); JSBSim "
                            "runs one 1 - cos gust at a time; allowed: gusts in time order, each "
                            f"starting at or after the end of the one before (start_s >= "
                            f"{number_text(previous.end_s)})")
        previous = g


def _check_wind(sc, ctx) -> None:
    w = sc.atmosphere.wind
    if w.ramp_start_s is None:
        for key in ("ramp_duration_s", "ramp_to_speed_kt", "ramp_to_from_deg"):
            if ctx.given(f"atmosphere.wind.{key}"):
                raise ctx.error(f"atmosphere.wind.{key}", "is given without "
                                "atmosphere.wind.ramp_start_s; allowed: with a ramp start")
    elif w.ramp_start_s >= sc.duration_s:
        raise ctx.error("atmosphere.wind.ramp_start_s", f"{number_text(w.ramp_start_s)} s is not "
                        f"before the end of the flight; allowed: ramp_start_s < duration_s = "
                        f"{number_text(sc.duration_s)} s")


@table("atmosphere", "the air the aircraft flies in, JSBSim's own models: turbulence, 1 - cos "
       "gusts and wind (all off by default: still air). They start after the trim.",
       checks=(_check_turbulence, _check_gusts, _check_wind))
class Atmosphere(TableObject):
    gusts: tuple = elements(Gust, (), "The 1 - cos gusts, in time order ([[atmosphere.gusts]] "
                            "entries; element keys below).")
    turbulence: Turbulence = subtable(Turbulence)
    wind: Wind = subtable(Wind)

    @property
    def still(self) -> bool:
        """No turbulence, gust or wind."""
        w = self.wind
        return (self.turbulence.model == "none" and not self.gusts and w.speed_kt == 0.0
                and w.ramp_start_s is None)


