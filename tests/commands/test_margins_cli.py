"""``gtm-adaptive margins``: the Fig 2 table, the Fig 4 limit, JSON and the plot."""

from __future__ import annotations

import json

import pytest

from gtm_adaptive import blsa
from gtm_adaptive.cli import main


def run_json(capsys, *argv):
    assert main(["margins", "--json", *argv]) == 0
    return json.loads(capsys.readouterr().out)


def test_json_has_the_limit_and_the_rows(capsys):
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    out = run_json(capsys)
    # without --alpha0: the default scenario's basis_scale^2, the alpha0 its flight measures
    a0 = load_scenario(default_scenario_path()).adaptation.basis_scale ** 2
    assert out["pm_max_deg"] == pytest.approx(65.53, abs=0.1)
    assert out["abscissa"] == "gamma" and out["alpha0"] == pytest.approx(a0)
    assert "basis_scale" in out["alpha0_source"]
    assert out["target"]["pm_deg"] == pytest.approx(45.0)
    assert out["target"]["gamma_alpha0"] == pytest.approx(57.4, abs=0.5)
    assert out["target"]["gamma"] == pytest.approx(out["target"]["gamma_alpha0"] / a0)
    rows = out["rows"]
    assert len(rows) >= 5
    gains = out["gains"]
    for r in rows:
        m = blsa.ideal_margins(gains["kp"], gains["ki"], r["gamma"] * a0, gains["p12"],
                               gains["p22"])
        assert r["pm_deg"] == pytest.approx(m.pm_deg)
        assert r["tdm_s"] == pytest.approx(m.tdm_s)
    pms = [r["pm_deg"] for r in rows]
    assert pms == sorted(pms, reverse=True)


def test_json_against_gamma_alpha0_and_chosen_values(capsys):
    out = run_json(capsys, "--gamma-alpha0", "--gammas", "0,57.4,374")
    assert out["abscissa"] == "gamma_alpha0" and out["alpha0"] is None
    pm = [r["pm_deg"] for r in out["rows"]]
    assert pm[0] == pytest.approx(out["pm_max_deg"])
    assert pm[1] == pytest.approx(45.0, abs=0.1)
    assert pm[2] == pytest.approx(21.5, abs=0.1)


def test_gain_flags_change_the_analysis(capsys):
    out = run_json(capsys, "--kp", "5", "--ki", "4", "--q", "2", "--alpha0", "1.0")
    g = out["gains"]
    assert (g["kp"], g["ki"], g["q"]) == (5.0, 4.0, 2.0)
    assert out["pm_max_deg"] == pytest.approx(blsa.max_phase_margin(5.0, 4.0, g["p12"],
                                                                    g["p22"]).pm_deg)
    assert g["p12"] == pytest.approx(2.0 / (2 * 4.0))
    roll = run_json(capsys, "--axis", "p")
    assert roll["gains"]["omega_n"] == 3.5


def test_text_output(capsys):
    assert main(["margins"]) == 0
    text = capsys.readouterr().out
    assert "65.53 deg" in text
    assert "Gamma*alpha0 = 57.40" in text
    assert "1000" in text


def test_unreachable_target_is_a_clear_error(capsys):
    assert main(["margins", "--target-pm", "70"]) == 2
    err = capsys.readouterr().err
    assert "--target-pm" in err and "65.53" in err and "Traceback" not in err


@pytest.mark.parametrize("argv, words", [
    (["--kp", "-1"], ["--kp: -1 1/s is out of range", "allowed: 0.01 <= x <= 100 (1/s)"]),
    (["--alpha0", "0"], ["--alpha0"]),
    (["--gammas", "1,x"], ["--gammas", "'x'"]),
    (["--gammas", "-5"], ["--gammas"]),
    (["--gamma-alpha0", "--alpha0", "0.3"], ["--alpha0", "--gamma-alpha0"]),
    (["--set", "tuner.window_s=0.5"], ["--set", "SCENARIO"]),
    (["--plot", "out.jpg"], ["--plot", ".png"]),
    (["/nonexistent/scenario.toml"], ["scenario.toml"]),
])
def test_bad_flags_are_refused(capsys, argv, words):
    assert main(["margins", *argv]) == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err
    assert "Traceback" not in err


@pytest.mark.parametrize("argv, flag", [
    (["--alpha0", "1e300"], "--alpha0"),
    (["--gammas", "1e300"], "--gammas"),
    (["--gamma-alpha0", "--gammas", "1e300"], "--gammas"),
    (["--kp", "1e300"], "--kp"),
    (["--ki", "1e300"], "--ki"),
    (["--q", "1e300"], "--q"),
    (["--omega-n", "1e300"], "--omega-n"),
    (["--zeta", "1e300"], "--zeta"),
    (["--target-pm", "1e-300"], "--target-pm"),
])
def test_values_that_overflow_are_refused_with_the_range(capsys, argv, flag):
    assert main(["margins", "--json", *argv]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert f"{flag}: " in captured.err and "is out of range; allowed: " in captured.err
    assert " x <" in captured.err and "Traceback" not in captured.err


def test_plot_writes_a_png(tmp_path, capsys):
    path = tmp_path / "margins.png"
    assert main(["margins", "--plot", str(path)]) == 0
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 50_000  # four panels of curves, not an empty canvas
    assert str(path) in capsys.readouterr().out


def test_scenario_gains_and_target_are_used(capsys):
    from gtm_adaptive.scenario import default_scenario_path

    path = str(default_scenario_path())
    out = run_json(capsys, path, "--set", "controller.pi_omega_n_rad_s=[3.5, 4.0, 2.0]",
                   "--set", "tuner.target_pm_deg=50")
    kp, ki = blsa.pi_gains(4.0)
    assert out["scenario"] == path
    assert out["gains"]["kp"] == pytest.approx(kp) and out["gains"]["ki"] == pytest.approx(ki)
    assert out["target"]["pm_deg"] == pytest.approx(50.0)
    # flags override the scenario
    out = run_json(capsys, path, "--kp", "4.0")
    assert out["gains"]["kp"] == 4.0 and out["gains"]["ki"] == pytest.approx(blsa.pi_gains(2.5)[1])


def test_off_nominal_margins_side_by_side(capsys):
    """Eq 29 with JSBSim's damaged linearization: beside G*, close to it for pitch."""
    from gtm_adaptive.cli import main

    assert main(["margins", "--off-nominal", "--json", "--gammas", "100,1000"]) == 0
    out = json.loads(capsys.readouterr().out)
    plant = out["off_nominal_plant"]
    # the damage changes pitch damping and elevator power by well under 5 %
    assert plant["a_true"] != plant["a_nom"] and abs(plant["b_true"] / plant["b_nom"] - 1) < 0.05
    for row in out["rows"]:
        assert row["pm_offnominal_deg"] != row["pm_deg"]
        assert abs(row["pm_offnominal_deg"] - row["pm_deg"]) < 1.0
    assert main(["margins", "--off-nominal", "--axis", "p", "--json", "--gammas", "100"]) == 0
    roll = json.loads(capsys.readouterr().out)["rows"][0]
    # roll loses damping and aileron power with the wing tip: eq 29 differs from G* there
    assert roll["pm_offnominal_deg"] < roll["pm_deg"] - 0.5
