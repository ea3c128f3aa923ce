"""A flight's summary and its log say what was flown: the scenario, the law, the damage case."""

from __future__ import annotations

import json

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.flightlog import read_flight
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.plant.damage import CASES, case_names


@pytest.mark.slow
@pytest.mark.parametrize("case, law", [("rudder", "sigma"), ("left_stabilizer", "l1")])
def test_json_and_log_name_the_case_and_the_law(tmp_path, capsys, case, law):
    log = tmp_path / "f.mcap"
    rc = main(["fly", "--set", "duration_s=3", "--set", f"damage.case={case}",
               "--set", f"adaptation.law={law}", "--mcap", str(log), "--json", "--quiet"])
    assert rc == 0
    flown = json.loads(capsys.readouterr().out)["flown"]
    assert flown == {"scenario": "damaged_metrics_driven", "law": law, "adaptation": "tuned",
                     "damage": {"case": case, "severity": 1.0, "time_s": 2.0}}
    rec = read_flight(log)
    assert rec.scenario_resolved["damage"]["case"] == case
    assert rec.scenario_resolved["adaptation"]["law"] == law
    assert main(["replay", str(log), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["flown"] == flown


def test_an_undamaged_flight_says_so(capsys):
    assert main(["fly", str(scenarios_dir() / "nominal.toml"), "--set", "duration_s=2", "--no-log",
                 "--quiet"]) == 0
    assert "no damage" in capsys.readouterr().out


def test_every_case_is_registered_with_its_own_name():
    assert all(CASES[name].name == name for name in case_names())
