"""From a scenario to its blocks: the model cache, the plants by name, the controller."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gtm_adaptive import assembly
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario


def _scenario(*overrides):
    return load_scenario(scenarios_dir() / "damaged_metrics_driven.toml", overrides=overrides)


def test_damaged_model_follows_the_severity():
    """The cache is keyed on what trim and linearize read: severity 0 is the nominal model and
    0.3 lies between it and the full damage."""
    nominal = assembly.nominal_model(_scenario())
    none = assembly.damaged_model(_scenario("damage.severity=0.0"))
    part = assembly.damaged_model(_scenario("damage.severity=0.3"))
    full = assembly.damaged_model(_scenario("damage.severity=1.0"))
    for m in ("A1", "B"):
        np.testing.assert_allclose(getattr(none, m), getattr(nominal, m), rtol=1e-9, atol=1e-12)
    # the damage's own effect: the trim aileron and the roll damping move monotonically
    d0, d3, d1 = (m.delta_trim_rad[0] for m in (none, part, full))
    assert d0 < d3 < d1 or d0 > d3 > d1
    a0, a3, a1 = (m.A1[0, 0] for m in (none, part, full))
    assert min(a0, a1) < a3 < max(a0, a1)


def test_cache_ignores_what_linearize_does_not_read():
    a = assembly.damaged_model(_scenario("rate_hz=120"))
    b = assembly.damaged_model(_scenario("rate_hz=240", "tuner.window_s=0.65"))
    assert a is b


def test_off_nominal_margins_follow_the_severity(capsys):
    from gtm_adaptive.cli import main

    plants = {}
    for sev in ("0.0", "1.0"):
        rc = main(["margins", str(scenarios_dir() / "damaged_metrics_driven.toml"),
                   "--off-nominal", "--set", f"damage.severity={sev}", "--json"])
        assert rc == 0
        plants[sev] = json.loads(capsys.readouterr().out)["off_nominal_plant"]
    p0, p1 = plants["0.0"], plants["1.0"]
    assert p0["a_true"] == pytest.approx(p0["a_nom"]) and p0["b_true"] == pytest.approx(p0["b_nom"])
    assert p1 != p0


@pytest.mark.parametrize("name", assembly.PLANTS)
def test_every_plant_by_name_flies_the_same_controller(name):
    from gtm_adaptive.flight import Flight

    flight = Flight(_scenario("duration_s=3"), plant=name)
    status = flight.run()
    assert status.status == "completed" and flight.plant.name == name
    assert flight.data.n == 3 * 120 + 1
    assert type(flight.fcc).__name__ == "FlightControlComputer"


def test_unknown_plant_names_the_allowed_ones():
    with pytest.raises(ValueError, match="jsbsim, linear-nominal, linear-damaged"):
        assembly.make_plant(_scenario(), "linear")


def test_the_scripting_api_is_the_package_top_level():
    import gtm_adaptive

    for name in gtm_adaptive.__all__:
        assert getattr(gtm_adaptive, name) is not None
    assert gtm_adaptive.Flight is __import__("gtm_adaptive.flight").flight.Flight
    with pytest.raises(AttributeError):
        gtm_adaptive.no_such_name  # noqa: B018
