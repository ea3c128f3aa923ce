"""Trim over the envelope a transport flies, nominal and every damage case (a coarse grid)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from gtm_adaptive.plant.damage import case_names

ROOT = Path(__file__).resolve().parents[2]


def _tool():
    spec = importlib.util.spec_from_file_location("trim_envelope", ROOT / "tools" /
                                                  "trim_envelope.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def grid():
    return _tool().envelope(altitudes=(5000.0, 25000.0, 35000.0), machs=(0.4, 0.6, 0.8))


@pytest.mark.slow
def test_every_configuration_trims_where_the_wing_has_lift_to_spare(grid):
    configs = {"nominal", *case_names()}
    for row in grid:
        assert set(row["trims"]) == configs
        if row["cl_required"] < 0.7:
            for name, t in row["trims"].items():
                assert t["ok"], (row["altitude_ft"], row["mach"], name, t)
                assert 0.0 < t["alpha_deg"] < 12.0 and 0.0 < t["throttle"] < 1.0


@pytest.mark.slow
def test_trim_fails_for_lack_of_lift_and_says_so(grid):
    """Beyond the table's CL max (about 0.99) no configuration can hold level flight."""
    slow = [row for row in grid if row["cl_required"] > 1.0]
    assert slow, "the grid has a condition beyond CL max"
    for row in slow:
        for name, t in row["trims"].items():
            assert not t["ok"] and t["reason"] == "no trim: lift (beyond CL max)", (name, t)
            assert f"{row['altitude_ft']:,.0f} ft" in t["message"]


@pytest.mark.slow
def test_damage_costs_lift_or_thrust(grid):
    """The wing-tip loss needs more alpha than the undamaged aircraft at the same condition."""
    for row in grid:
        nom, tip = row["trims"]["nominal"], row["trims"]["left_wingtip"]
        if nom["ok"] and tip["ok"]:
            assert tip["alpha_deg"] > nom["alpha_deg"]
