"""Bit-identical flights: the shipped scenarios' logged values and summaries against stored
digests.

The digests are produced by ``python tools/regression_digests.py --write`` and regenerated only
on purpose (a change meant to change flights says so in its commit). Refactoring the flight
loop, the FCC or the adaptive laws must leave them unchanged.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STORED = ROOT / "tests" / "data" / "regression_digests.json"


def _tool():
    spec = importlib.util.spec_from_file_location("regression_digests",
                                                  ROOT / "tools" / "regression_digests.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


STORED_DIGESTS = json.loads(STORED.read_text())


def test_every_shipped_scenario_has_a_digest():
    from gtm_adaptive.scenario import shipped_scenarios

    assert sorted(STORED_DIGESTS) == shipped_scenarios()


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(STORED_DIGESTS))
def test_flight_is_bit_identical(name):
    from gtm_adaptive.paths import scenarios_dir

    got = _tool().flight_digests(scenarios_dir() / name)
    assert got == STORED_DIGESTS[name], (
        f"{name}: the flight changed (status/steps/log values/summary). If that is meant, "
        "regenerate with `python tools/regression_digests.py --write` and say why in the commit")
