"""The tuner never picks a gain its law's stepped update cannot fly: tuned sigma-mod and
e-mod with a strong leakage fly to the end, and a target that needs a gain beyond the stepped
limit is refused before the flight, naming the limit."""

from __future__ import annotations

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.flight import Flight
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

ADJUSTED = scenarios_dir() / "damaged_metrics_driven.toml"


def test_a_target_beyond_the_stepped_limit_is_refused_naming_it(capsys):
    rc = main(["fly", "--set", "adaptation.law=ocm", "--set", "adaptation.ocm.nu=1",
               "--set", "tuner.target_pm_deg=85",
               "--no-log"])
    err = capsys.readouterr().err
    assert rc == 2 and "tuner.target_pm_deg" in err
    assert "stepped update" in err and "dt Gamma nu |c| alpha0 < 2" in err
    assert "Traceback" not in err


@pytest.mark.slow
@pytest.mark.parametrize("overrides, leak", [
    (["adaptation.law=sigma", "adaptation.sigma.sigma=0.01"], 0.01),   # departed at 6.5 s
    (["adaptation.law=emod", "adaptation.emod.mu=10"], None),          # departed at 6.8 s
])
def test_strong_leakage_tuned_flies_to_its_end(overrides, leak):
    sc = load_scenario(ADJUSTED, overrides=[*overrides, "duration_s=15"])
    flight = Flight(sc)
    status = flight.run()
    assert status.status == "completed", status.reason
    gammas = [r["gamma_next"] for _, r in flight.data.windows["q"]]
    assert max(gammas) < 1000.0  # the falling branch's end, not gamma_max = 1e5
    if leak is not None:
        assert max(flight.dt * g * leak for g in gammas) <= 1.0
