"""``gtm-adaptive reproduce --quick``: the report, its table and every figure."""

from __future__ import annotations

import re

import pytest

from gtm_adaptive.cli import main

FIGURES = ("Fig 2", "Fig 3", "Fig 4", "Fig 6", "Fig 7", "Fig 8", "Fig 9", "Fig 10", "Fig 11",
           "Fig 12", "Fig 13")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    rc = main(["reproduce", "--quick", "--out", str(out), "--workers", "2", "--quiet"])
    return rc, out, (out / "report.md").read_text(encoding="utf-8")


def test_writes_the_report_and_every_png(quick_run):
    rc, out, text = quick_run
    assert rc == 0
    images = re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", text)
    assert len(images) >= len(FIGURES)
    for name in images:
        data = (out / name).read_bytes()
        assert data[:8] == PNG_MAGIC and len(data) > 10_000, name
    for fig in FIGURES:
        assert f"![{fig}]" in text


def test_table_has_every_figure_row_with_a_command(quick_run):
    _, _, text = quick_run
    header = "| paper figure | the paper's value | this project's value | command |"
    assert header in text
    rows = [line for line in text.splitlines() if line.startswith("| Fig ")]
    for fig in FIGURES:
        row = next((r for r in rows if r.startswith(f"| {fig} ")), None)
        assert row is not None, fig
        assert "`gtm-adaptive " in row
    assert any("gtm-adaptive delay-margin scenarios/damaged_metrics_driven.toml" in r
               for r in rows)


def test_checks_are_stated_and_the_trends_hold(quick_run):
    _, _, text = quick_run
    checks = [line for line in text.splitlines() if line.startswith(("- **PASS**", "- **FAIL**"))]
    assert len(checks) == 5
    by_item = {c.split("**", 2)[2].strip()[:30]: c for c in checks}
    assert any("45° ± 1°" in c and c.startswith("- **PASS**") for c in checks), by_item
    assert any("between 15° and 28°" in c and c.startswith("- **PASS**") for c in checks)
    assert any("stays stable for the whole scenario" in c and c.startswith("- **PASS**")
               for c in checks)
    ratio = re.search(r"= (\d+\.\d+); from the brackets", text)
    assert ratio and float(ratio.group(1)) > 1.5  # adjusted tolerates clearly more delay
    assert re.search(r"whole run took \*\*\d+ s\*\*", text)


def test_beyond_the_paper_sections(quick_run):
    _, _, text = quick_run
    for title in ("### The tuner window T", "### The tuner on all three axes",
                  "### Actuator dynamics",
                  "### Where the delay margin beyond the estimate comes from"):
        assert title in text
    assert "Stability criterion" in text and "no departure" in text


def test_margin_origin_study_separates_control_law_from_aircraft(quick_run):
    _, _, text = quick_run
    rows = {}
    for line in text.splitlines():
        m = re.match(r"\| (\d+(?:\.\d+)?)(?: \(default\))? \| [\d.]+ / [\d.]+ \| (.*) \|$", line)
        if m:
            cells = [re.match(r"([\d.]+) / ([\d.]+)", c.strip()).groups()
                     for c in m.group(2).split(" | ")]
            rows[float(m.group(1))] = [(float(a), float(f)) for a, f in cells]
    assert set(rows) == {0.0, 1.0}
    # every cell: the adjusted gain tolerates more delay than the fixed one
    assert all(a > f for cells in rows.values() for a, f in cells)
    # the state neurons add margin to the fixed gain on the ideal plant (column 2)
    assert rows[1.0][1][1] > rows[0.0][1][1]


def test_bad_out_is_a_clear_error(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["reproduce", "--quick", "--out", str(f)]) == 2
    assert "--out" in capsys.readouterr().err
