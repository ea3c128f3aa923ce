"""The Foxglove layout of a flight: the panels of the Rerun blueprint (:mod:`.blueprint`).

The layout is shipped as ``foxglove_layout.json`` beside this module; in Foxglove, *Layouts ->
Import from file*. Tracking on the left (rate command, reference and actual per axis, and what
the FCC measured when the flight logs it; the tracking errors), adaptation in the middle (u_ad,
surfaces, Gamma, alpha0), margins and the 3D view on the right (the phase-margin estimate with
the tuner's target as a second line, ``/pm_target``, and the time-delay-margin estimate; the
aircraft's shape in the ``aircraft`` frame, followed, its control surfaces deflected
``/surfaces``, with the air's arrows ``/air``; tabs with the attitude angles, the air
(turbulence, gust and wind velocities, the turbulence rates), the log of events and the
scenario, ``/scenario`` in a Raw Messages panel). A panel of a channel the flight does not log
(the air of a flight in still air, the target of a flight without a tuner) stays empty. Angles and rates are plotted in degrees (Foxglove's
``@degrees`` path modifier on the radian fields).

``python -m gtm_adaptive.viewer.foxglove_layout --write`` regenerates the file.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from gtm_adaptive.flightdata import AXES

# the log's topics of :mod:`gtm_adaptive.flightlog.format` (this layer does not import it; the
# tests check that they agree)
SCENE_TOPIC, SURFACES_TOPIC, AIR_TOPIC = "/scene", "/surfaces", "/air"
SCENARIO_TOPIC, PM_TARGET_TOPIC = "/scenario", "/pm_target"

LAYOUT_PATH = Path(__file__).with_name("foxglove_layout.json")
TUNED_AXIS = "q"  # the tuner's axis in the shipped scenarios
COLOURS = {"p": "#e65050", "q": "#50b450", "r": "#5078e6"}
AXIS_NAMES = {"p": "roll rate p", "q": "pitch rate q", "r": "yaw rate r"}
DIRECTION_COLOURS = {"north": "#e65050", "east": "#50b450", "down": "#5078e6"}


def _series(path: str, label: str, colour: str | None = None, degrees: bool = True) -> dict:
    s = {"value": path + (".@degrees" if degrees else ""), "enabled": True,
         "timestampMethod": "receiveTime", "label": label}
    if colour:
        s["color"] = colour
    return s


def _plot(title: str, series: list[dict]) -> dict:
    return {"paths": series, "foxglovePanelTitle": title, "showXAxisLabels": True,
            "showYAxisLabels": True, "showLegend": True, "legendDisplay": "floating",
            "showPlotValuesInLegend": False, "isSynced": True, "xAxisVal": "timestamp",
            "sidebarDimension": 240}


def _column(ids: list[str]) -> dict | str:
    """Panels stacked top to bottom in equal heights."""
    if len(ids) == 1:
        return ids[0]
    return {"direction": "column", "first": ids[0], "second": _column(ids[1:]),
            "splitPercentage": 100.0 / len(ids)}


def layout() -> dict:
    """The layout, as Foxglove's layout JSON."""
    cfg: dict[str, dict] = {}
    tracking = []
    for a in AXES:
        pid = f"Plot!rate{a}"
        cfg[pid] = _plot(f"{AXIS_NAMES[a]}: command, reference, actual (deg/s)", [
            _series(f"/fcc.cmd_{a}_rad_s", "command", "#969696"),
            _series(f"/fcc.ref_{a}_rad_s", "reference", "#3c78e6"),
            _series(f"/aircraft.{a}_rad_s", "actual", "#f58c1e"),
            _series(f"/measured.{a}_rad_s", "measured", "#b4b4b4")])
        tracking.append(pid)
    cfg["Plot!error"] = _plot("tracking error omega_m - omega (deg/s)", [
        _series(f"/fcc.err_{a}_rad_s", a, COLOURS[a]) for a in AXES])
    tracking.append("Plot!error")
    cfg["Plot!uad"] = _plot("adaptive signal u_ad (deg/s^2)", [
        _series(f"/fcc.uad_{a}_rad_s2", a, COLOURS[a]) for a in AXES])
    surfaces = ("aileron_left", "aileron_right", "spoiler_left", "spoiler_right", "elevator",
                "stabilizer", "rudder")
    cfg["Plot!surfaces"] = _plot("surface deflections (deg)", [
        _series(f"/aircraft.{s}_rad", s.replace("_", " ")) for s in surfaces])
    cfg["Plot!gamma"] = _plot("adaptive gain Gamma", [
        _series(f"/adaptive.gamma_{a}", a, COLOURS[a], degrees=False) for a in AXES])
    cfg["Plot!alpha0"] = _plot("tuner window alpha0", [
        _series(f"/tuner/{TUNED_AXIS}.alpha0", TUNED_AXIS, degrees=False)])
    cfg["Plot!pm"] = _plot("phase-margin estimate and target (deg)", [
        _series(f"/tuner/{TUNED_AXIS}.pm_est_deg", TUNED_AXIS, degrees=False),
        _series(f"{PM_TARGET_TOPIC}.target_pm_deg", "target", "#969696", degrees=False)])
    cfg["Plot!tdm"] = _plot("time-delay-margin estimate (s)", [
        _series(f"/tuner/{TUNED_AXIS}.tdm_est_s", TUNED_AXIS, degrees=False)])
    cfg["Plot!attitude"] = _plot("alpha, beta, phi, theta (deg)", [
        _series(f"/aircraft.{f}_rad", f) for f in ("alpha", "beta", "phi", "theta")])
    cfg["Plot!air_velocity"] = _plot(
        "air velocity: turbulence, gust, wind (ft/s, north-east-down)",
        [_series(f"/atmosphere.{what}_{d}_fps", f"{label} {d}", DIRECTION_COLOURS[d],
                 degrees=False)
         for what, label in (("turb", "turbulence"), ("gust", "gust"), ("wind", "wind"))
         for d in ("north", "east", "down")])
    cfg["Plot!air_rates"] = _plot("turbulence rates (deg/s)", [
        _series(f"/atmosphere.{a}_turb_rad_s", a, COLOURS[a]) for a in AXES])
    cfg["3D!attitude"] = {
        "foxglovePanelTitle": "aircraft", "followTf": "aircraft", "followMode": "follow-pose",
        "cameraState": {"distance": 90, "perspective": True, "phi": 65, "thetaOffset": 200,
                        "target": [0, 0, 0], "targetOffset": [0, 0, 0],
                        "targetOrientation": [0, 0, 0, 1], "fovy": 45, "near": 0.5,
                        "far": 20000},
        "scene": {"enableStats": False},
        "topics": {topic: {"visible": True} for topic in (SCENE_TOPIC, SURFACES_TOPIC, AIR_TOPIC)},
        "transforms": {"frame:world": {"visible": True}, "frame:aircraft": {"visible": True}},
        "layers": {"grid": {"layerId": "foxglove.Grid", "visible": True, "frameId": "world",
                            "size": 4000, "divisions": 40, "lineWidth": 1,
                            "color": "#248eff66", "position": [0, 0, 0],
                            "rotation": [0, 0, 0], "order": 1}},
    }
    cfg["RosOut!events"] = {"foxglovePanelTitle": "events", "topicToRender": "/log",
                            "minLogLevel": 1, "searchTerms": []}
    cfg["RawMessages!scenario"] = {"foxglovePanelTitle": "scenario",
                                   "topicPath": SCENARIO_TOPIC, "diffEnabled": False,
                                   "diffMethod": "custom", "diffTopicPath": "",
                                   "showFullMessageForDiff": False, "expansion": "all"}
    cfg["Tab!more"] = {"activeTabIdx": 0, "tabs": [
        {"title": "attitude", "layout": "Plot!attitude"},
        {"title": "air", "layout": _column(["Plot!air_velocity", "Plot!air_rates"])},
        {"title": "events", "layout": "RosOut!events"},
        {"title": "scenario", "layout": "RawMessages!scenario"}]}
    adaptation = ["Plot!uad", "Plot!surfaces", "Plot!gamma", "Plot!alpha0"]
    margins = ["Plot!pm", "Plot!tdm", "3D!attitude", "Tab!more"]
    mosaic = {"direction": "row", "first": _column(tracking),
              "second": {"direction": "row", "first": _column(adaptation),
                         "second": _column(margins), "splitPercentage": 50},
              "splitPercentage": 100 / 3}
    return {"configById": cfg, "globalVariables": {}, "userNodes": {},
            "playbackConfig": {"speed": 1}, "layout": mosaic}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="Write the Foxglove layout of a flight.")
    p.add_argument("--write", action="store_true", help=f"write {LAYOUT_PATH.name}")
    a = p.parse_args(argv)
    text = json.dumps(layout(), indent=1) + "\n"
    if a.write:
        LAYOUT_PATH.write_text(text)
        print(f"written {LAYOUT_PATH}")
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
