"""``fly``'s exit code says how the flight ended and, for a completed flight, whether the
stability criterion judges it unstable (3), as its help and the exit-code reference say."""

from __future__ import annotations

import json

import pytest

from gtm_adaptive import cli
from gtm_adaptive.commands import fly
from gtm_adaptive.outcome import KINDS
from gtm_adaptive.paths import scenarios_dir

DAMAGED = str(scenarios_dir() / "damaged_metrics_driven.toml")


@pytest.mark.parametrize("kind", KINDS + ("not judged",))
def test_a_completed_flight_exits_3_only_when_judged_unstable(kind):
    code = fly.exit_code("completed", {"kind": kind, "stable": kind == "settled"})
    assert code == (3 if kind in ("growing", "limit cycle") else 0)
    # a departure or an interruption keeps its own code whatever the verdict
    assert fly.exit_code("departed", {"kind": kind}) == 1
    assert fly.exit_code("interrupted", {"kind": kind}) == 130
    assert fly.exit_code("completed", None) == 0


@pytest.mark.parametrize("delay_s, kind, code", [(0.0, "settled", 0), (0.3, "limit cycle", 3)])
def test_fly_exits_3_for_a_limit_cycle_and_0_for_a_settled_flight(capsys, delay_s, kind, code):
    """The damaged aircraft on the linear rate model: stable without added delay, a limit
    cycle within the limits with 0.3 s of it."""
    got = cli.main(["fly", DAMAGED, "--set", f"delay_s={delay_s}", "--set", "duration_s=20",
                    "--plant", "linear-damaged", "--no-log", "--json", "--quiet"])
    summary = json.loads(capsys.readouterr().out)
    assert summary["status"] == "completed"
    assert summary["verdict"]["kind"] == kind
    assert got == code


def test_fly_help_and_the_exit_code_reference_give_code_3(capsys):
    import sys
    from pathlib import Path

    with pytest.raises(SystemExit):
        cli.main(["fly", "--help"])
    help_text = " ".join(capsys.readouterr().out.split())
    assert "3 the flight completed but the stability criterion judges it unstable" in help_text
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "docs" / "_ext"))
    try:
        import gtm_docs
    finally:
        sys.path.pop(0)
    page = gtm_docs.exit_codes()  # the reference page's table: the general codes and fly's
    general = dict(gtm_docs.exit_code_rows(gtm_docs._exit_paragraph(cli.__doc__)))
    assert general["3"].startswith("a flight that completed but the stability criterion")
    assert sorted(general) == ["0", "1", "130", "2", "3"]
    rows = dict(gtm_docs.exit_code_rows(gtm_docs._exit_paragraph(fly.__doc__)))
    assert sorted(rows) == ["0", "1", "130", "2", "3"]
    assert "judges it unstable" in rows["3"] and "judges it unstable" in page
