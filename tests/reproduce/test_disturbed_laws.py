"""The laws compared in disturbed air: the activity figures, the seeded measure's columns and the
report section."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive import activity
from gtm_adaptive.campaign.measures import measure_delay_margin
from gtm_adaptive.campaign.spec import flatten, load_campaign
from gtm_adaptive.flight import Flight
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

DT = 1.0 / 120.0


def test_hf_rms_keeps_what_is_above_the_band_and_drops_what_is_below():
    t = np.arange(2400) * DT  # 20 s: whole periods of both sines
    fast, slow = 0.3 * np.sin(2 * np.pi * 5.0 * t), 2.0 * np.sin(2 * np.pi * 0.5 * t)
    assert activity.hf_rms(fast, DT) == pytest.approx(0.3 / math.sqrt(2), rel=1e-9)
    assert activity.hf_rms(slow, DT) == pytest.approx(0.0, abs=1e-9)
    assert activity.hf_rms(fast + slow + 7.0, DT) == pytest.approx(0.3 / math.sqrt(2), rel=1e-9)
    assert math.isnan(activity.hf_rms([1.0, 2.0], DT))


@pytest.fixture(scope="module")
def flight():
    sc = load_scenario(scenarios_dir() / "damaged_metrics_driven.toml",
                       overrides=["duration_s=8"])
    f = Flight(sc)
    f.run()
    return f


def test_surface_rates_are_the_rms_of_the_logged_surfaces_differences(flight):
    from gtm_adaptive.flightdata import AIRCRAFT

    got = activity.surface_rate_rms_deg_s(flight.data, flight.dt, 2.0, 8.0)
    t = flight.data.times()
    w = (t >= 2.0 - 1e-9) & (t <= 8.0 + 1e-9)
    elev = np.diff(flight.data.column(AIRCRAFT, "elevator_rad")[w]) / flight.dt
    assert got["elevator"] == pytest.approx(math.degrees(np.sqrt(np.mean(elev ** 2))))
    assert set(got) == set(activity.SURFACES) and all(v > 0 for v in got.values())


def test_activity_over_a_window_and_the_weights_growth_after_it(flight):
    whole = activity.activity(flight.data, flight.dt, 2.0, None)
    part = activity.activity(flight.data, flight.dt, 2.0, 5.0)
    assert whole["wnorm_growth"]["q"] == pytest.approx(1.0)  # the window ends at the end
    assert part["wnorm_end"] == whole["wnorm_end"]
    assert part["wnorm_growth"]["q"] == pytest.approx(whole["wnorm_end"]["q"]
                                                       / part["wnorm_window"]["q"])
    assert part["t_end_s"] == pytest.approx(8.0)
    assert part["rms_error_dps"]["q"] != whole["rms_error_dps"]["q"]


def test_the_seeded_measure_in_still_air_is_one_search_with_the_activity_columns():
    sc = load_scenario(scenarios_dir() / "damaged_metrics_driven.toml",
                       overrides=["duration_s=10"])
    d = measure_delay_margin(sc, 0.1, 0.2, seeds=5)
    assert d["n_seeds"] == 1 and d["median_s"] == d["p05_s"] == d["p95_s"]
    cols = flatten(d, "delay_margin")
    for col in ("delay_margin.activity.rms_surface_rate_deg_s.elevator.median",
                "delay_margin.activity.uad_hf_rms.q.p95",
                "delay_margin.activity.rms_error_dps.q.median"):
        assert isinstance(cols[col], float) and cols[col] > 0, col


def test_the_two_shipped_campaigns_measure_the_same_cases_in_the_two_airs():
    still = load_campaign(scenarios_dir() / "campaigns" / "laws_in_still_air.toml")
    turbulent = load_campaign(scenarios_dir() / "campaigns" / "laws_in_turbulence.toml")
    assert still.assignments() == turbulent.assignments() and len(still.assignments()) >= 12
    assert still.options == turbulent.options and turbulent.options["delay_margin"]["seeds"] >= 20
    a, b = still.base(), turbulent.base()
    assert b.atmosphere.turbulence.model == "dryden" and b.sensors.model == "gtm_t2"
    assert a.atmosphere.turbulence.model == "none" and a.sensors.model == "ideal"
    for table in ("damage", "commands", "tuner", "controller", "aircraft", "trim"):
        assert getattr(a, table) == getattr(b, table), table


@pytest.mark.slow
def test_the_report_section_compares_the_laws_in_both_airs(tmp_path):
    from gtm_adaptive.reproduce import reproduce
    from gtm_adaptive.reproduce.studies import disturbed_laws

    rep = reproduce(tmp_path, quick=True, studies=[disturbed_laws.STUDY])
    text = rep.path.read_text(encoding="utf-8")
    assert "### The laws in disturbed air" in text
    rows = [line for line in text.splitlines() if line.startswith("| mrac |")]
    assert len(rows) == 4  # fixed and metrics-driven, still and turbulent
    for phrase in ("**Noise into the surfaces.**", "**Weights under persistent disturbance.**",
                   "**Ranking by tolerated delay, fixed"):
        assert phrase in text
    assert (tmp_path / "disturbed_laws.png").stat().st_size > 10_000
