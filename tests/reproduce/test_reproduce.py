"""``gtm-adaptive reproduce --quick``: the report, its table and every figure."""

from __future__ import annotations

import re

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.reproduce.paper import CHECKS

FIGURES = ("Fig 2", "Fig 3", "Fig 4", "Fig 6", "Fig 7", "Fig 8", "Fig 9", "Fig 10", "Fig 11",
           "Fig 12", "Fig 13")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    rc = main(["reproduce", "--quick", "--out", str(out), "--workers", "2", "--quiet"])
    return rc, out, (out / "report.md").read_text(encoding="utf-8")


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
def test_checks_name_the_claim_the_measure_and_the_verdict(quick_run):
    _, _, text = quick_run
    checks = [line for line in text.splitlines() if line.startswith(("- **PASS**", "- **FAIL**"))]
    assert len(checks) == len(CHECKS)
    for line, check in zip(checks, CHECKS):
        assert check.claim in line and check.source in line
        assert f"the paper: {check.paper}" in line and f"Measure: {check.measure}" in line
        assert "This project: " in line
    assert all(c.startswith("- **PASS**") for c in checks), checks
    assert re.search(r"whole run took \*\*\d+ s\*\*", text)


@pytest.mark.slow
def test_ratio_check_is_the_trend_beside_the_papers_figures(quick_run):
    _, _, text = quick_run
    line = next(c for c in text.splitlines() if "times more robust" in c)
    ratio = re.search(r"= (\d+\.\d+); from the brackets", line)
    assert ratio and float(ratio.group(1)) >= 2.0
    assert "the paper's 0.22 s / 0.07 s = 3.1" in line
    # the basis study that explains the difference, with its numbers
    assert "'Where the delay margin beyond the estimate comes from'" in line
    assert re.search(r"ratio is [\d.]+ with the bias neuron alone and [\d.]+ with the state", line)


@pytest.mark.slow
def test_beyond_the_paper_sections(quick_run):
    _, _, text = quick_run
    for title in ("### The tuner window T", "### The tuner on all three axes",
                  "### Actuator dynamics",
                  "### Where the delay margin beyond the estimate comes from"):
        assert title in text
    assert "Stability criterion" in text and "no departure" in text


@pytest.mark.slow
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


@pytest.mark.slow
def test_results_file_holds_every_table_and_check_of_the_report(quick_run):
    """``results.json`` beside the report: the same tables, cell for cell, and the same checks."""
    from gtm_adaptive.reproduce import results

    _, out, text = quick_run
    doc = results.load(out / "results.json")
    assert doc["quick"] is True and doc["versions"]["gtm_adaptive"]
    report_rows = [results.cells(line) for line in text.splitlines() if line.startswith("|")]
    file_rows = [r for t in doc["tables"].values() for r in (t["columns"], *t["rows"])]
    body = [r for r in report_rows if not all(set(c) <= set("-: ") for c in r)]
    assert sorted(body) == sorted(file_rows)
    for table in doc["tables"].values():  # no cell split by an unescaped "|"
        assert all(len(r) == len(table["columns"]) for r in table["rows"]), table["heading"]
    fig12 = next(r for r in doc["tables"]["paper/summary"]["rows"] if r[0].startswith("Fig 12"))
    assert "max |u_ad| p " in fig12[2]
    assert [c["claim"] for c in doc["checks"]] == [c.claim for c in CHECKS]
    assert all(c["ok"] for c in doc["checks"])
    paper = doc["results"]["paper"]
    assert paper["dm_adj"]["tolerated_delay_s"] > paper["dm_fix"]["tolerated_delay_s"] > 0
    assert "data" not in paper["adj"] and paper["adj"]["summary"]["status"] == "completed"


def test_a_table_cell_keeps_its_bars():
    from gtm_adaptive.reproduce.results import cells, tables_of
    from gtm_adaptive.reproduce.text import cell

    row = f"| a | {cell('max |u_ad| 0.6')} | `{cell('x || y')}` |"
    assert cells(row) == ["a", "max |u_ad| 0.6", "`x || y`"]
    found = tables_of("s", "beyond", ["### A b", "", "| x | y |", "|---|---|", "| 1 | 2 |",
                                      "", "| x | y |", "|---|---|", "| 3 | 4 |"], {})
    assert list(found) == ["s/a-b", "s/a-b-2"]
    assert found["s/a-b-2"]["rows"] == [["3", "4"]]


def test_bad_out_is_a_clear_error(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["reproduce", "--quick", "--out", str(f)]) == 2
    assert "--out" in capsys.readouterr().err


# --- the shape of a study and of a check (no flights) -----------------------------------------


def test_a_new_study_is_one_entry_in_the_list(tmp_path):
    """A study runs, draws and writes its section into its part; checks without their studies
    are left out."""
    from gtm_adaptive.plots import pyplot, save
    from gtm_adaptive.reproduce import reproduce
    from gtm_adaptive.reproduce.study import Study

    seen = {}

    def run(ex, done):
        seen["quick"] = ex.options.quick
        return {"x": 42.0}

    def draw(result, out):
        fig, ax = pyplot().subplots()
        ax.plot([0.0, 1.0], [0.0, result["x"]])
        return {"extra": save(fig, out / "extra.png")}

    def write(result, figures):
        return {"beyond": ["### An extra study", "", f"x = {result['x']:g}",
                           f"![extra]({figures['extra']})", ""]}

    rep = reproduce(tmp_path, quick=True,
                    studies=[Study(key="extra", title="an extra study", run=run, draw=draw,
                                   write=write)])
    text = rep.path.read_text(encoding="utf-8")
    assert "## Beyond the paper\n\n### An extra study\n\nx = 42\n![extra](extra.png)" in text
    assert rep.results == {"extra": {"x": 42.0}} and rep.figures == {"extra": "extra.png"}
    assert rep.checks == [] and "claims, checked" not in text
    assert (tmp_path / "extra.png").read_bytes()[:8] == PNG_MAGIC
    assert seen["quick"] is True


def test_a_study_runs_after_what_it_needs_and_writes_known_parts(tmp_path):
    from gtm_adaptive.reproduce import reproduce
    from gtm_adaptive.reproduce.study import Study

    late = Study(key="late", title="late", run=lambda ex, done: done["early"],
                 write=lambda r, f: {}, needs=("early",))
    with pytest.raises(ValueError, match="needs early"):
        reproduce(tmp_path, studies=[late])
    stray = Study(key="stray", title="stray", run=lambda ex, done: 0,
                  write=lambda r, f: {"appendix": ["x"]})
    with pytest.raises(ValueError, match="part 'appendix'"):
        reproduce(tmp_path, studies=[stray])


def _paper(adj, fix, est_adj=0.1669, est_fix=0.0455, flown=None):
    """The numbers of the paper study that the delay checks read."""
    from types import SimpleNamespace

    return SimpleNamespace(dm_adj=SimpleNamespace(bracket_s=adj),
                           dm_fix=SimpleNamespace(bracket_s=fix), est_adj=est_adj,
                           est_fix=est_fix, est_flight_stable=flown or {})


RATIO = next(c for c in CHECKS if "times more robust" in c.claim)
CONSERVATIVE = next(c for c in CHECKS if "conservative" in c.claim)


@pytest.mark.parametrize("fixed, ok, note", [
    ((0.0667, 0.075), True, "the factor of 3 is not reached"),   # 2.5: the trend, not 3
    ((0.0833, 0.0917), True, "the factor of 3 is not reached"),  # 2.0 exactly
    ((0.0500, 0.0583), True, ""),                                # 3.3: the factor itself
    ((0.0917, 0.1), False, "Why: the adjusted gain tolerates less than 2 times"),
])
def test_ratio_check_asks_for_the_trend_not_the_factor(fixed, ok, note):
    v = RATIO.verdict({"paper": _paper((0.1667, 0.175), fixed)})
    assert v.ok is ok
    assert note in v.note if note else v.note == ""
    assert "the paper's 0.22 s / 0.07 s = 3.1" in v.value


@pytest.mark.parametrize("est_adj, flown, ok", [
    (0.1600, {}, True),                    # below the tolerated delay
    (0.1669, {"adjusted": True}, True),    # inside the bracket, flown stable at it
    (0.1669, {"adjusted": False}, False),  # inside the bracket, flown unstable at it
    (0.1800, {"adjusted": True}, False),   # beyond the first unstable delay
])
def test_conservative_check(est_adj, flown, ok):
    v = CONSERVATIVE.verdict({"paper": _paper((0.1667, 0.175), (0.0667, 0.075), est_adj,
                                              flown=flown)})
    assert v.ok is ok
    assert v.value.startswith(f"adjusted: estimate {est_adj:.4f} s")
    assert "; fixed: estimate 0.0455 s below" in v.value and ("Why" in v.note) is not ok
