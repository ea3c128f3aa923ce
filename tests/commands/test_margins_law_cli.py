"""``gtm-adaptive margins --law``: each law's margins against its own gain, checked against
python-control's ``stability_margins`` on the loop built here from the law's equation."""

from __future__ import annotations

import json
import math

import control
import numpy as np
import pytest
from scipy.linalg import solve_continuous_lyapunov

from gtm_adaptive import margins
from gtm_adaptive.cli import main
from gtm_adaptive.errors import UserError

SCENARIO = "scenarios/damaged_metrics_driven.toml"
S = control.tf("s")


def run_json(capsys, *argv):
    assert main(["margins", "--json", *argv]) == 0
    return json.loads(capsys.readouterr().out)


def lyapunov(kp, ki, q):
    """P of P A_c + A_c' P = -q I, and c = b' P A_c^-1 b (the optimal control modification's)."""
    a_c = np.array([[0.0, 1.0], [-ki, -kp]])
    p = solve_continuous_lyapunov(a_c.T, -q * np.eye(2))
    b = np.array([0.0, 1.0])
    return p[0, 1], p[1, 1], float(b @ p @ np.linalg.solve(a_c, b))


def leakage(law, settings, gamma, alpha0, c, abs_epb):
    """The leakage of each law's linear equivalent, from its equation."""
    if law == "sigma":       # dW/dt = -Gamma (beta e'Pb + sigma W)
        return settings["sigma"] * gamma
    if law == "emod":        # dW/dt = -Gamma (beta e'Pb + mu |e'Pb| W)
        return settings["mu"] * gamma * abs_epb
    if law == "ocm":         # dW/dt = -Gamma beta (e'Pb - nu u_ad b'P A_c^-1 b)
        return settings["nu"] * gamma * alpha0 * abs(c)
    return 0.0               # mrac, and projection inside its bound


def open_loop(law, row, gains, settings, alpha0, abs_epb):
    """The loop from omega_e to omega on the ideal plant (omega_dot = u), built from its parts."""
    kp, ki, q = gains["kp"], gains["ki"], gains["q"]
    k = kp + ki / S
    if law == "l1":          # L0 = (K + C s) / (s (1 - C)), C = omega_c / (s + omega_c)
        wc = row["omega_c_rad_s"]
        if wc == 0.0:
            return k / S
        c = wc / (S + wc)
        return control.minreal((k + c * S) / (S * (1 - c)), verbose=False)
    p12, p22, c = lyapunov(kp, ki, q)
    gamma = row["gamma"]
    lam = leakage(law, settings, gamma, alpha0, c, abs_epb)
    adaptive = gamma * alpha0 * (p22 * S + p12) / (S * (S + lam))
    return control.minreal((k + adaptive) / S, verbose=False)


CASES = [
    ("mrac", []),
    ("sigma", []),
    ("sigma", ["--set", "adaptation.sigma.sigma=0.01"]),
    ("emod", ["--abs-epb", "0.004"]),
    ("emod", ["--set", "adaptation.emod.mu=5", "--abs-epb", "0.02"]),
    ("projection", []),
    ("ocm", []),
    ("ocm", ["--set", "adaptation.ocm.nu=1"]),
    ("l1", []),
]


@pytest.mark.parametrize("law, extra", CASES)
def test_each_law_table_is_python_controls_margins_of_its_loop(capsys, law, extra):
    grid = "0,0.5,3.558,20,100" if law == "l1" else "20,155,1000,3000"
    out = run_json(capsys, SCENARIO, "--law", law, "--gammas", grid, *extra)
    assert out["law"] == law
    settings = out["law_settings"]
    alpha0 = out["alpha0"]
    abs_epb = out["abs_epb"] or 0.0
    assert len(out["rows"]) == len(grid.split(","))
    for row in out["rows"]:
        tf = open_loop(law, row, out["gains"], settings, alpha0, abs_epb)
        _gm, pm, _sm, _wpc, wgc, _wms = control.stability_margins(tf)
        assert row["pm_deg"] == pytest.approx(float(pm), abs=1e-4), row
        assert row["wg_rad_s"] == pytest.approx(float(wgc), rel=1e-5), row
        assert row["tdm_s"] == pytest.approx(math.radians(pm) / wgc, rel=1e-5), row


def test_the_law_defaults_to_the_scenarios_and_its_keys_come_from_the_scenario(capsys):
    out = run_json(capsys, SCENARIO, "--set", "adaptation.law=ocm", "--set",
                   "adaptation.ocm.nu=1", "--gammas", "1000")
    assert out["law"] == "ocm" and out["law_settings"] == {"nu": 1.0}
    weak = run_json(capsys, SCENARIO, "--law", "ocm", "--gammas", "1000")
    assert weak["law_settings"] == {"nu": 0.1}
    # a stronger modification leaks more and keeps more margin at the same gain
    assert out["rows"][0]["leakage_1_s"] == pytest.approx(10 * weak["rows"][0]["leakage_1_s"])
    assert out["rows"][0]["tdm_s"] > weak["rows"][0]["tdm_s"] > weak["rows"][0]["mrac_tdm_s"]
    # without --law and with the scenario's own mrac, the table is eq 30's G*, as before
    plain = run_json(capsys, SCENARIO, "--gammas", "1000")
    assert plain["law"] == "mrac"
    assert plain["rows"][0]["tdm_s"] == pytest.approx(weak["rows"][0]["mrac_tdm_s"])


@pytest.mark.parametrize("law", ["sigma", "emod", "projection", "ocm", "l1"])
def test_the_target_gain_is_the_tuners_and_holds_the_target(capsys, law):
    out = run_json(capsys, SCENARIO, "--law", law, "--target-pm", "40")
    t = out["target"]
    assert out["target"]["pm_deg"] == 40.0 and not t["every_gain"]
    if law == "l1":
        from gtm_adaptive import blsa

        g = out["gains"]
        want = blsa.solve_gamma_alpha0(40.0, g["kp"], g["ki"], g["p12"], g["p22"]).tdm_s
        assert t["holds"] == "tdm_s" and t["value"] == pytest.approx(want)
        assert t["margins"]["tdm_s"] == pytest.approx(want, rel=1e-6)
    else:
        assert t["holds"] == "pm_deg" and t["margins"]["pm_deg"] == pytest.approx(40.0, abs=1e-6)
        assert t["gamma_bounds"] == [1.0, 1.0e5]


def test_a_leakage_that_keeps_the_margin_above_the_target_is_said(capsys):
    out = run_json(capsys, "--law", "sigma", "--alpha0", "0.37")
    assert not out["target"]["every_gain"]
    strong = run_json(capsys, SCENARIO, "--law", "sigma", "--set", "adaptation.sigma.sigma=0.01",
                      "--alpha0", "0.37")
    # the tuner's gain is the dip's (Gamma alpha0 about 84), not gamma_max = 1e5
    assert strong["target"]["every_gain"] and 150.0 < strong["target"]["gain"] < 300.0
    assert main(["margins", SCENARIO, "--law", "sigma", "--set",
                 "adaptation.sigma.sigma=0.01"]) == 0
    assert "stays above the target for every Gamma" in capsys.readouterr().out


def test_a_table_against_gamma_alpha0_only_for_a_law_that_depends_on_the_product(capsys):
    by_product = run_json(capsys, "--law", "ocm", "--gamma-alpha0", "--gammas", "370")
    by_gamma = run_json(capsys, "--law", "ocm", "--alpha0", "0.37", "--gammas", "1000")
    assert by_product["abscissa"] == "gamma_alpha0"
    assert by_product["rows"][0]["tdm_s"] == pytest.approx(by_gamma["rows"][0]["tdm_s"])
    assert main(["margins", "--law", "sigma", "--gamma-alpha0"]) == 2
    err = capsys.readouterr().err
    assert "sigma law's linear equivalent depends on Gamma and alpha0 apart" in err


@pytest.mark.parametrize("argv, words", [
    (["--law", "sigma", "--abs-epb", "0.1"], ["--abs-epb", "emod"]),
    (["--abs-epb", "0.1"], ["--abs-epb", "emod"]),
    (["--law", "emod", "--abs-epb", "50"], ["--abs-epb", "out of range", "<= 10"]),
    (["--law", "l1", "--alpha0", "0.4"], ["--alpha0", "omega_c"]),
    (["--law", "l1", "--gamma-alpha0"], ["--gamma-alpha0", "omega_c"]),
    (["--law", "l1", "--gammas", "1e5"], ["--gammas", "out of range", "omega_c_rad_s"]),
    (["--law", "sigma", "--off-nominal"], ["--off-nominal", "--law sigma"]),
    (["--law", "ocm", "--mimo"], ["--mimo", "--law ocm"]),
    (["--law", "ocm", "--target-pm", "89.9"], ["--target-pm", "89.77"]),
    (["--law", "l1", "--target-pm", "70"], ["--target-pm", "l1"]),
    ([SCENARIO, "--law", "sigma", "--set", "adaptation.sigma.sigma=-1"],
     ["adaptation.sigma.sigma", "out of range"]),
    (["--law", "nope"], ["--law", "mrac"]),
])
def test_bad_law_input_is_refused_naming_the_flag(capsys, argv, words):
    with pytest.raises(SystemExit) if "nope" in argv else _nothing():
        assert main(["margins", *argv]) == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err, (w, err)
    assert "Traceback" not in err


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_text_output_names_the_law_and_its_keys(capsys):
    assert main(["margins", SCENARIO, "--law", "projection"]) == 0
    text = capsys.readouterr().out
    assert "projection law's linear equivalent" in text and "bound = 2, epsilon = 0.1" in text
    assert "MRAC TDM" in text
    assert main(["margins", "--law", "l1"]) == 0
    text = capsys.readouterr().out
    assert "loop L0(s)" in text and "largest time-delay margin" in text and "0.2944 s" in text


@pytest.mark.slow
@pytest.mark.parametrize("law", ["ocm", "l1"])
def test_law_plot_writes_a_png(tmp_path, capsys, law):
    path = tmp_path / f"{law}.png"
    assert main(["margins", "--law", law, "--plot", str(path)]) == 0
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000


def test_the_library_refuses_what_the_command_refuses():
    g = margins.axis_gains("q")
    with pytest.raises(margins.MarginsError, match="not registered"):
        margins.law_axis(g, "nope")
    la = margins.law_axis(g, "emod", abs_epb=0.01)
    assert la.abs_epb == 0.01 and la.leakage(1000.0, 0.37) == pytest.approx(10.0)
    assert margins.law_axis(g, "emod").leakage(1000.0, 0.37) == 0.0
    with pytest.raises(margins.MarginsError, match="alpha0"):
        margins.law_table(margins.law_axis(g, "l1"), [1.0], 0.37)


def test_the_law_tables_at_the_corners_of_the_ranges_are_finite_or_refused():
    """At the corners of the ranges (the strongest leakage of each law's key range, the largest
    gain and alpha0) a law's table is finite, or refused by name; it never overflows. With the
    design gains and the flights' alpha0 it is finite up to the tuner's default gamma_max."""
    R = margins.RANGES
    strongest = (("sigma", {"sigma": 10.0}, {}), ("ocm", {"nu": 100.0}, {}),
                 ("emod", {"mu": 100.0}, {"abs_epb": R["abs_epb"].hi}))
    for kp, ki in ((R["kp"].lo, R["ki"].hi), (R["kp"].hi, R["ki"].lo), (3.5, 6.25)):
        g = margins.axis_gains("q", kp=kp, ki=ki)
        design = (kp, ki) == (3.5, 6.25)
        for law, settings, extra in strongest:
            la = margins.law_axis(g, law, settings, **extra)
            for a0 in (R["alpha0"].lo, 0.37, R["alpha0"].hi):
                for gamma in (0.0, 1.0, 1000.0, margins.DEFAULT_GAMMA_BOUNDS[1],
                              R["gamma"].hi):
                    try:
                        rows = margins.law_table(la, [gamma], a0)
                    except (UserError, ValueError) as exc:
                        assert not (design and a0 == 0.37
                                    and gamma <= margins.DEFAULT_GAMMA_BOUNDS[1]), exc
                        assert f"the {law} law's margins at" in str(exc)
                        continue
                    assert all(math.isfinite(rows[0][k]) for k in ("pm_deg", "tdm_s"))
        rows = margins.law_table(margins.law_axis(g, "l1"), [0.0, R["omega_c"].hi])
        assert all(math.isfinite(r["tdm_s"]) for r in rows)

