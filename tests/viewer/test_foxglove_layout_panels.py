"""The shipped Foxglove layout has every panel of the Rerun blueprint: the phase-margin plot
with the tuner's target as its second series (``/pm_target``), the scenario tab (``/scenario``
in a Raw Messages panel), and a log carries what those panels show."""

from __future__ import annotations

import json

import pytest

from gtm_adaptive.flightlog import format as fmt
from gtm_adaptive.viewer import foxglove_layout
from gtm_adaptive.viewer.foxglove_layout import LAYOUT_PATH


def shipped() -> dict:
    return json.loads(LAYOUT_PATH.read_text())


def titles(layout: dict) -> set[str]:
    """Every panel's title and every tab's title of a layout."""
    out = set()
    for panel in layout["configById"].values():
        if "foxglovePanelTitle" in panel:
            out.add(panel["foxglovePanelTitle"])
        out |= {tab["title"] for tab in panel.get("tabs", ())}
    return out


def blueprint_names(node) -> list[str]:
    """The names of the blueprint's views and tabs (not of its containers)."""
    contents = getattr(node, "contents", None)
    if not (hasattr(node, "kind") and isinstance(contents, (list, tuple))):  # a view
        return [node.name]
    names = [name for child in contents for name in blueprint_names(child)]
    if type(node).__name__ == "Tabs":
        names += [child.name for child in contents]
    return names


def test_every_view_and_tab_of_the_rerun_blueprint_is_a_foxglove_panel():
    pytest.importorskip("rerun")
    from gtm_adaptive.viewer.blueprint import flight_blueprint

    names = set(blueprint_names(flight_blueprint(air=True).root_container))
    assert {"phase-margin estimate and target (deg)", "scenario", "events", "air"} <= names
    have = titles(shipped())
    # the 3D view is "attitude" in Rerun, "aircraft" in Foxglove (a tab has the angles)
    missing = sorted(names - have - {"attitude"})
    assert not missing, f"the Foxglove layout lacks {missing}"


def test_the_phase_margin_plot_draws_the_target_and_the_scenario_tab_shows_the_scenario():
    layout = shipped()
    cfg = layout["configById"]
    pm = [s["value"] for s in cfg["Plot!pm"]["paths"]]
    assert pm == ["/tuner/q.pm_est_deg", f"{fmt.PM_TARGET_TOPIC}.target_pm_deg"]
    raw = cfg["RawMessages!scenario"]
    assert raw["topicPath"] == fmt.SCENARIO_TOPIC
    tabs = {t["title"]: t["layout"] for t in cfg["Tab!more"]["tabs"]}
    assert tabs["scenario"] == "RawMessages!scenario"
    # the layout's topics are the log's
    assert (foxglove_layout.SCENE_TOPIC, foxglove_layout.SURFACES_TOPIC,
            foxglove_layout.AIR_TOPIC, foxglove_layout.SCENARIO_TOPIC,
            foxglove_layout.PM_TARGET_TOPIC) == (fmt.SCENE_TOPIC, fmt.SURFACES_TOPIC,
                                                  fmt.AIR_TOPIC, fmt.SCENARIO_TOPIC,
                                                  fmt.PM_TARGET_TOPIC)


@pytest.mark.parametrize("background", [False, True])
def test_a_log_carries_the_scenario_and_the_target_of_each_window(tmp_path, background):
    from mcap.reader import make_reader

    from gtm_adaptive.flight import Flight
    from gtm_adaptive.flightlog import McapSink
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario(scenarios_dir() / "damaged_metrics_driven.toml",
                       ["duration_s=3.5", "tuner.target_pm_deg=50"])
    path = tmp_path / "flight.mcap"
    flight = Flight(sc, sinks=[McapSink(path, background=background)])
    flight.run()
    with open(path, "rb") as fh:
        reader = make_reader(fh)
        summary = reader.get_summary()
        topics = {c.topic: c for c in summary.channels.values()}
        for topic in (fmt.SCENARIO_TOPIC, fmt.PM_TARGET_TOPIC):
            c = topics[topic]
            assert (c.message_encoding, summary.schemas[c.schema_id].encoding) == (
                "json", "jsonschema")
        got = {t: [json.loads(m.data) for _, _, m in reader.iter_messages(topics=[t])]
               for t in (fmt.SCENARIO_TOPIC, fmt.PM_TARGET_TOPIC)}
    (scenario,) = got[fmt.SCENARIO_TOPIC]
    assert scenario["name"] == sc.name and scenario["text"] == sc.source_text
    assert scenario["target_pm_deg"] == 50.0 and scenario["tuned_axes"] == ["q"]
    assert scenario["resolved"]["tuner"]["target_pm_deg"] == 50.0
    targets = got[fmt.PM_TARGET_TOPIC]
    windows = [t for t, _ in flight.data.windows["q"]]
    assert len(windows) >= 2
    assert [m["t_s"] for m in targets] == pytest.approx([0.0, *windows])
    assert {m["target_pm_deg"] for m in targets} == {50.0}


def test_a_flight_without_a_tuner_has_no_target_channel(tmp_path):
    from mcap.reader import make_reader

    from gtm_adaptive.flight import Flight
    from gtm_adaptive.flightlog import McapSink
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario(scenarios_dir() / "damaged_fixed_gain.toml", ["duration_s=2.5"])
    path = tmp_path / "fixed.mcap"
    Flight(sc, sinks=[McapSink(path, background=False)]).run()
    with open(path, "rb") as fh:
        topics = {c.topic for c in make_reader(fh).get_summary().channels.values()}
    assert fmt.SCENARIO_TOPIC in topics and fmt.PM_TARGET_TOPIC not in topics
