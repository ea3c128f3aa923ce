"""Each adaptive law flies the default damaged scenario on the JSBSim aircraft, metrics-driven
and with a fixed gain."""

from __future__ import annotations

import numpy as np
import pytest

from gtm_adaptive import blsa
from gtm_adaptive.fcc.laws import law_module, law_names
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import ADAPTIVE, FCC
from gtm_adaptive.scenario import load_scenario

SCENARIO = "scenarios/damaged_metrics_driven.toml"


def fly(law: str, *overrides: str) -> Flight:
    sc = load_scenario(SCENARIO, [f"adaptation.law={law}", "duration_s=15.0", *overrides])
    flight = Flight(sc)
    flight.run()
    return flight


@pytest.mark.slow
@pytest.mark.parametrize("law", law_names())
def test_the_metrics_driven_flight_of_each_law_holds_its_target(law):
    flight = fly(law)
    assert flight.status.status == "completed", flight.status
    windows = [r for _, r in flight.data.windows["q"]]
    assert len(windows) == 23
    after = windows[1:]
    q = flight.fcc.loops.q
    if hasattr(law_module(law), "LAW"):
        assert flight.fcc.law.name == law
        pm = np.array([r["pm_est_deg"] for r in after])
        assert np.all(np.abs(pm - 45.0) <= 1.0), pm
    else:   # L1 holds the time-delay margin of G* at the target phase margin
        want = blsa.solve_gamma_alpha0(45.0, q.kp, q.ki, q.p12, q.p22).tdm_s
        tdm = np.array([r["tdm_est_s"] for r in after])
        assert np.allclose(tdm, want, rtol=1e-6), tdm
        assert np.all(np.array([r["alpha0"] for r in windows]) == 1.0)
    gamma = flight.data.column(ADAPTIVE, "gamma_p")
    assert gamma[-1] == after[-1]["gamma_next"]   # the roll axis follows the pitch gain
    err = flight.data.column(FCC, "err_q_rad_s")
    assert np.all(np.isfinite(err)) and np.max(np.abs(err)) < np.radians(1.0)


@pytest.mark.parametrize("law", law_names())
def test_the_fixed_gain_flight_of_each_law_completes(law):
    flight = fly(law, "adaptation.mode=fixed")
    assert flight.status.status == "completed", flight.status
    gamma = flight.data.column(ADAPTIVE, "gamma_q")
    fixed = 20.0 if law == "l1" else 1000.0
    assert np.all(gamma == fixed)
    uad = flight.data.column(FCC, "uad_p_rad_s2")
    assert np.max(np.abs(uad)) > 0.1   # the law compensates the roll moment of the damage


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["tuned", "fixed"])
@pytest.mark.parametrize("law", law_names())
def test_fly_and_replay_each_law_from_the_command_line(tmp_path, capsys, law, mode):
    """``gtm-adaptive fly --set adaptation.law=LAW`` completes a short flight for every law,
    with the law's own BLSA estimate in its summary, and ``replay`` reads it back from the log."""
    import json

    from gtm_adaptive.cli import main
    from gtm_adaptive.fcc.laws import axis_analysis
    from gtm_adaptive.fcc.loop import LoopConstants
    from gtm_adaptive.flightlog.reader import read_flight

    log = tmp_path / f"{law}-{mode}.mcap"
    rc = main(["fly", "--set", f"adaptation.law={law}", "--set", f"adaptation.mode={mode}",
               "--set", "duration_s=4", "--mcap", str(log), "--json"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["status"] == "completed"
    est = summary["tdm_estimate_s"]["q"]
    assert 0.0 < est["min"] <= est["median"] <= est["max"] < 0.3
    rec = read_flight(log)
    assert rec.scenario_resolved["adaptation"]["law"] == law
    windows = rec.windows["q"]
    assert len(windows) == 6
    sc = load_scenario(SCENARIO, [f"adaptation.law={law}"])
    if law != "emod":   # e-modification's leakage takes the window's mean |e'Pb|, not logged
        analysis = axis_analysis(law, LoopConstants.from_controller(sc.controller), 1,
                                 sc.adaptation.law_settings(law))
        for w in windows:
            assert w["tdm_est_s"] == pytest.approx(
                analysis.margins(w["gamma"], w["alpha0"]).tdm_s, rel=1e-9)
    if mode == "fixed":
        assert {w["gamma"] for w in windows} == {20.0 if law == "l1" else 1000.0}
    assert main(["replay", str(log), "--json"]) == 0
    replayed = json.loads(capsys.readouterr().out)
    assert replayed["status"] == "completed"
    assert replayed["tdm_estimate_s"] == summary["tdm_estimate_s"]
    assert replayed["rms_error_dps"] == summary["rms_error_dps"]
    assert main(["replay", str(log)]) == 0
    assert "BLSA estimate, q axis" in capsys.readouterr().out
