"""The report's comparison of the adaptive laws (its quick run), and the lag correction it uses."""

from __future__ import annotations

import math
import re

import pytest

from gtm_adaptive import blsa, margins
from gtm_adaptive.reproduce import reproduce
from gtm_adaptive.reproduce.experiments import tolerated
from gtm_adaptive.reproduce.studies import STUDIES, laws

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("laws")
    rep = reproduce(out, quick=True, workers=2, studies=[laws.STUDY])
    return rep, rep.results["laws"], rep.path.read_text(encoding="utf-8")


def section(text: str) -> str:
    return text[text.index("### The adaptive laws compared"):]


def test_the_study_is_listed_once():
    assert [s.key for s in STUDIES].count("laws") == 1


@pytest.mark.slow
def test_one_row_per_law_tuning_and_actuators_and_the_figure(quick):
    rep, s, text = quick
    assert s.laws == laws.LAWS_QUICK
    for setup in laws.SETUPS:
        rows = s.table(setup.key)
        flown = {(r.law, r.tuning) for r in rows}
        assert flown == {(law, "fixed") for law in s.laws} | {(law, "tuned")
                                                               for law in laws.TUNED_QUICK}
    body = section(text)
    lines = [ln for ln in body.splitlines()
             if re.match(r"\| (mrac|sigma|l1)[^|]* \| (fixed|metrics-driven)", ln)]
    assert len(lines) == len(s.rows)
    for ln in lines:
        cells = [c.strip() for c in ln.strip("|").split("|")]
        assert len(cells) == 10
        assert re.match(r"(\d\.\d{3} \(\d\.\d{3}\)|0 \(unstable without delay\))$", cells[2])
    assert "![The adaptive laws](laws.png)" in body
    data = (rep.out_dir / "laws.png").read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 20_000


@pytest.mark.slow
def test_what_the_flights_show(quick):
    _, s, _ = quick
    fixed, tuned = s.row("paper", "mrac", "fixed"), s.row("paper", "mrac", "tuned")
    # the paper's finding: the metrics-driven gain tolerates more delay than the fixed one
    assert tuned.tolerated_s > fixed.tolerated_s > 0.0
    # with the transport actuators fixed-gain MRAC departs, and is unstable without delay
    tr = s.row("transport", "mrac", "fixed")
    assert tr.outcome.startswith("departed") and tr.bracket[0] is None
    # the state neurons add delay margin to fixed-gain MRAC (eq 27 is exact without them)
    assert tolerated(s.bias_only["mrac"]) < fixed.tolerated_s
    # flown at its own tolerated delay, fixed-gain MRAC is stable: the probe and the search
    # agree; the weights grow far beyond those of the flight without added delay
    probe = s.probes["mrac"]
    assert probe.delay_s == fixed.tolerated_s and probe.stable
    assert probe.wnorm_max["q"] > 5 * fixed.wnorm_max["q"]
    for r in s.rows:
        assert all(math.isfinite(r.rms[a]) and r.rms[a] > 0 for a in "pqr")
        assert all(v > 0 for v in r.rates.values())
        if math.isfinite(r.est_lagged):
            assert r.est_lagged < r.est


@pytest.mark.slow
def test_the_claims_are_checked_with_a_verdict(quick):
    _, s, text = quick
    body = section(text)
    claims = [ln for ln in body.splitlines() if ln.startswith("| ") and "**" in ln
              and ln.rstrip().endswith("|") and "hold" in ln]
    names = [law for law in s.laws if law != "mrac"]
    for law in names:
        row = next(ln for ln in claims if ln.startswith(f"| {law}: "))
        assert re.search(r"\*\*(holds|holds in part|does not hold)\*\*", row), row
        assert "MRAC: " in row
    blsa_row = next(ln for ln in claims if "the BLSA estimate of each law is conservative" in ln)
    above = [r for r in s.rows if not r.keys and r.standing == "above"]
    assert ("**does not hold**" in blsa_row) == bool(above)
    # the mechanism section names each modification flown, with both state weights
    assert "#### Why fixed-gain" in body
    for law in ("mrac", "sigma"):
        assert re.search(rf"\| {law} \| [\d.]+ \([\d.]+\) \| [\d.]+ \([\d.]+\) \|", body), law


def test_mrac_shares_the_other_studies_flights():
    """MRAC's rows carry no law override, so their flights and searches are the paper
    figures', the actuator study's and the basis study's (each run once)."""
    assert laws.law_overrides("mrac") == []
    assert laws.law_overrides("ocm") == ["adaptation.law=ocm"]
    from gtm_adaptive.reproduce.studies.actuators import CASES_FULL

    assert list(laws.SETUPS[1].overrides) == CASES_FULL[-1].overrides()


def test_lagged_tdm_takes_the_lags_off_the_margin():
    kp, ki = blsa.pi_gains(2.5)
    p = blsa.lyapunov_p(kp, ki)
    m = blsa.ideal_margins(kp, ki, 370.0, p[0, 1], p[1, 1])
    assert margins.lagged_tdm(m.pm_deg, m.wg_rad_s, math.inf, 0.0) == pytest.approx(m.tdm_s)
    hold = 1 / 240
    assert margins.lagged_tdm(m.pm_deg, m.wg_rad_s, math.inf, hold) == pytest.approx(
        m.tdm_s - hold)
    lag = math.atan(m.wg_rad_s / 100.0) / m.wg_rad_s
    assert margins.lagged_tdm(m.pm_deg, m.wg_rad_s, 100.0, hold) == pytest.approx(
        m.tdm_s - hold - lag)
    assert math.isnan(margins.lagged_tdm(45.0, math.nan, 100.0, hold))


def test_lagged_tdm_is_near_the_exact_margin_of_the_lagged_loop():
    """To first order: the exact delay margin of G* with a 100 rad/s actuator and the hold's
    delay (python-control) is within a millisecond of it."""
    import control

    kp, ki = blsa.pi_gains(2.5)
    p = blsa.lyapunov_p(kp, ki)
    for ga in (57.4, 370.0):
        m = blsa.ideal_margins(kp, ki, ga, p[0, 1], p[1, 1])
        loop = blsa.ideal_open_loop(kp, ki, ga, p[0, 1], p[1, 1]) * control.tf([100.0],
                                                                               [1.0, 100.0])
        _gm, pm, _sm, _wpc, wgc, _wms = control.stability_margins(loop)
        exact = (math.radians(pm) - wgc / 240) / wgc
        assert margins.lagged_tdm(m.pm_deg, m.wg_rad_s, 100.0, 1 / 240) == pytest.approx(
            exact, abs=1e-3)
