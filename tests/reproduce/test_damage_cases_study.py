"""The report's study of the FCC against every damage case: its shape, and what the cases' physics
must show (the rudder's yaw authority, the vertical tail's directional divergence)."""

from __future__ import annotations

import re

import numpy as np
import pytest

from gtm_adaptive.flightdata import AIRCRAFT, FCC
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.plant.damage import case_names
from gtm_adaptive.reproduce.experiments import Experiments, Options
from gtm_adaptive.reproduce.studies import STUDIES, damage_cases
from gtm_adaptive.reproduce.studies.damage_cases import (
    CONTROLLERS,
    NO_ADAPTATION,
    UNDAMAGED,
    Plan,
    make_study,
)

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
ROOT = scenarios_dir().parent


def test_the_study_is_in_the_report_and_quick_flies_fewer_cases():
    assert damage_cases.STUDY in STUDIES
    assert set(damage_cases.PLAN_QUICK.cases) < set(damage_cases.PLAN_FULL.cases)
    assert damage_cases.PLAN_FULL.cases == (UNDAMAGED, *case_names())  # every registered case


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    """The study alone in quick mode on a small plan: two cases of 14 s flights."""
    from gtm_adaptive.reproduce import reproduce

    out = tmp_path_factory.mktemp("damage_cases")
    plan = Plan((UNDAMAGED, "rudder"), ("duration_s=14",))
    rep = reproduce(out, quick=True, workers=1, studies=[make_study(quick=plan)])
    return out, rep, rep.path.read_text(encoding="utf-8")


def _rows(text: str, header_start: str) -> list[list[str]]:
    """The body rows of the markdown table whose header starts with ``header_start``."""
    lines = text.splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith(header_start))
    rows = []
    for line in lines[i + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip("|").split(" | ")])
    return rows


@pytest.mark.slow
def test_the_section_has_a_row_per_case_and_controller(small_run):
    _out, _rep, text = small_run
    assert "## Beyond the paper\n\n### The FCC against every damage case" in text
    labels = [c.label for c in CONTROLLERS]
    for header in ("| case | controller | flight | RMS error roll",
                   "| case | controller | flight | RMS error yaw"):
        rows = _rows(text, header)
        assert [(r[0], r[1]) for r in rows] == [(case, label) for case in (UNDAMAGED, "rudder")
                                                for label in labels]
    doublet = _rows(text, "| case | controller | flight | RMS error roll")
    for r in doublet:
        assert r[2] in ("stable", "unstable (criterion)") or r[2].startswith("departed at")
        assert re.fullmatch(r"[\d.]+ / [\d.]+ / [\d.]+", r[3])
        assert re.match(r"[\d.]+ \(first unstable [\d.]+\)|0 \(unstable without delay\)", r[5])
    # the BLSA estimates only where there is a tuner: not without adaptation
    assert [r[4] == "–" for r in doublet] == [c.key == "none" for c in CONTROLLERS] * 2
    # the rudder case's explanation comes from its linear model and its flight
    for r in doublet[3:]:
        assert r[6].startswith("no yaw control left (rudder 0 % effective): rudder commanded up to")
    authority = _rows(text, "| case | control effectiveness")
    assert [r[0].split(":")[0] for r in authority] == [UNDAMAGED, "rudder"]
    assert authority[1][1].endswith(" / 0")


@pytest.mark.slow
def test_the_section_draws_a_figure_per_case_and_the_summaries(small_run):
    out, rep, text = small_run
    for name in ("damage_cases_delay.png", "damage_case_rudder.png", "damage_cases_yaw.png"):
        assert f"]({name})" in text
        data = (out / name).read_bytes()
        assert data[:8] == PNG_MAGIC and len(data) > 10_000, name
    assert not (out / f"damage_case_{UNDAMAGED}.png").exists()
    result = rep.results["damage_cases"]
    assert [c.case for c in result.cases] == [UNDAMAGED, "rudder"]


def test_the_linear_models_say_which_axis_each_case_weakens():
    """From each case's own trim: the rudder takes all yaw control, the vertical tail the yaw
    control and the weathercock stability, the left elevator half the pitch control."""
    ex = Experiments(ROOT, Options(), lambda m: None)
    rudder = damage_cases.authority(ex, "rudder")
    fin = damage_cases.authority(ex, "vertical_tail")
    elevator = damage_cases.authority(ex, "left_elevator")
    assert rudder.without_control() == ["r"] and fin.without_control() == ["r"]
    assert rudder.n_beta_nominal > rudder.n_beta > 0 > fin.n_beta
    assert elevator.without_control() == [] and elevator.reduced() == ["q"]
    assert 0.4 < elevator.effectiveness["q"] < 0.6
    assert damage_cases.authority(ex, UNDAMAGED).effectiveness == {"p": 1.0, "q": 1.0, "r": 1.0}


def _yaw_step(case: str | None):
    """6 s flights without adaptation, damage at 0.5 s, a 1 deg/s yaw-rate step from 1 s."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import load_scenario

    ov = ["duration_s=6", "damage.time_s=0.5", "commands.q=[]",
          'commands.r[0]={kind = "step", start_s = 1, amplitude_deg_s = 1}',
          "damage.enabled=false" if case is None else f"damage.case={case}"]
    flight = Flight(load_scenario(ROOT / NO_ADAPTATION, ov))
    assert flight.run().status == "completed"
    d = flight.data
    t = d.times()
    return (t, np.degrees(d.column(AIRCRAFT, "r_rad_s")),
            np.degrees(d.column(AIRCRAFT, "beta_rad")),
            np.degrees(d.column(FCC, "delta_r_cmd_rad")))


def test_without_its_rudder_the_aircraft_does_not_yaw_and_without_its_fin_it_diverges():
    """The undamaged aircraft follows a yaw-rate step with a few degrees of rudder. Without the
    rudder the yaw rate stays near zero however far the FCC moves the (ineffective) rudder, and
    the fin keeps the sideslip small; without the fin (N_β < 0) the sideslip grows by itself,
    more than doubling each second by the end."""
    t, r0, _beta0, dr0 = _yaw_step(None)
    _, r1, beta1, dr1 = _yaw_step("rudder")
    _, r2, beta2, _ = _yaw_step("vertical_tail")
    end, before = len(t) - 1, int(np.searchsorted(t, t[-1] - 1.0))
    assert abs(r0[end] - 1.0) < 0.05                       # undamaged: tracks the step
    assert abs(r1[end]) < 0.15 and abs(r2[end]) < 0.5      # no rudder: no yaw rate
    assert abs(dr1[end]) > 2.0 * abs(dr0[end])             # though the FCC asks for more
    assert np.max(np.abs(beta1)) < 0.05                    # the fin holds the sideslip
    assert abs(beta2[end]) > 2.0 * abs(beta2[before]) > 0.1  # no fin: divergence
