"""The modes as a campaign measure and as a study of the report."""

from __future__ import annotations

import json

import campaign_support as support
import pytest

from gtm_adaptive.campaign import engine
from gtm_adaptive.campaign.measures import run_case
from gtm_adaptive.campaign.spec import flatten, load_campaign
from gtm_adaptive.cli import main


def test_the_modes_measure_is_the_modes_command_of_the_cases_aircraft(tmp_path, capsys):
    path = support.write_campaign(tmp_path / "c.toml", """
measure = ["modes"]
[[axes]]
key = "damage.case"
values = ["vertical_tail", "left_wingtip"]
""", ["duration_s=5"])
    campaign = load_campaign(path)
    cases = campaign.cases()
    rows = [run_case(engine.payload(c, campaign)) for c in cases]
    for case, row in zip(("vertical_tail", "left_wingtip"), rows):
        assert row["case.status"] == "ok", row["case.error"]
        assert row["modes.case"] == case and row["modes.category"] == "B"
        assert main(["modes", str(support.BASE), "--case", case, "--json"]) == 0
        point = json.loads(capsys.readouterr().out)["points"][0]
        assert row["modes.dutch_roll.wn_rad_s"] == point["modes"]["dutch_roll"]["wn_rad_s"] or (
            row["modes.dutch_roll.split"])
        assert row["modes.levels.dutch_roll_damping"] == point["levels"][
            "dutch_roll_damping"]["level"]
        assert row["modes.derivatives.N_beta"] == point["derivatives"]["N_beta"]
        assert row["modes.worst_level"] == point["worst_level"]
    assert rows[0]["modes.dutch_roll.split"] is True and rows[0]["modes.worst_level"] == 4
    assert rows[1]["modes.spiral.coupled"] is True
    assert all(isinstance(k, str) for k in flatten(rows[0]))


def test_a_case_that_does_not_trim_is_a_failed_row_with_the_trims_message(tmp_path):
    path = support.write_campaign(tmp_path / "c.toml", 'measure = ["modes"]\n',
                                  ["duration_s=5", "trim.altitude_ft=35000", "trim.mach=0.4"])
    campaign = load_campaign(path)
    row = run_case(engine.payload(campaign.cases()[0], campaign))
    assert row["case.status"] == "failed"
    assert row["case.error"].startswith("TrimError: linearize: cannot trim the damaged")


@pytest.mark.slow
def test_the_report_section_reads_the_modes_and_the_flights(tmp_path):
    from gtm_adaptive.reproduce import reproduce
    from gtm_adaptive.reproduce.studies import STUDIES, modes

    assert [s.key for s in STUDIES].index("modes") > [s.key for s in STUDIES].index(
        "damage_cases")
    rep = reproduce(tmp_path, quick=True, studies=[modes.STUDY])
    text = rep.path.read_text(encoding="utf-8")
    assert "### The flight dynamics of the damaged aircraft" in text
    for case in modes.QUICK_CASES:
        assert f"\n| {case} |" in text
    assert "its N_β is -1.05 1/s²" in text and "doubles every 0.9 s" in text
    assert (tmp_path / rep.figures["modes poles"]).stat().st_size > 10_000
    result = rep.results["modes"]
    assert result.case("vertical_tail").named["dutch_roll"].split
    assert result.fits == {}  # the quick run fits nothing
