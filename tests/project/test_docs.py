"""The documentation site (``docs/``): it builds with warnings as errors, its results are the
committed reproduction run's, its numbers come from the project's sources, and its examples run.

The default suite builds the site without the API reference (``GTM_DOCS_FAST=1``: the pages
that import every module); ``test_the_whole_site_builds`` (slow) builds it all.
"""

from __future__ import annotations

import html
import importlib.util
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
sys.path.insert(0, str(DOCS / "_ext"))

import gtm_docs

#: Pages whose figures are measurements of a machine, not results of the project's sources.
MEASUREMENT_PAGES = {"changelog.md"}


def build(out: Path, fast: bool, *flags: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, GTM_DOCS_FAST="1" if fast else "0")
    return subprocess.run(
        [sys.executable, "-m", "sphinx", *(flags or ("-W",)), "--keep-going", "-q", "-b", "html",
         "-d", str(out / ".doctrees"), str(DOCS), str(out / "html")],
        check=False, capture_output=True, text=True, env=env, cwd=ROOT, timeout=900)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("docs")
    run = build(out, fast=True)
    return run, out / "html"


def plain_text(text: str) -> str:
    """``text`` with runs of white space as one space and Sphinx's curly quotes straight."""
    text = text.replace("\u2019", "'").replace("\u2018", "'")
    return " ".join(text.replace("\u201c", '"').replace("\u201d", '"').split())


def rendered(cell: str) -> str:
    """A Markdown cell's text as it reads once rendered: code marks and emphasis dropped."""
    cell = cell.replace("`", "").replace("**", "")
    return plain_text(re.sub(r"(?<!\w)\*(?=\S)(.+?)(?<=\S)\*(?!\w)", r"\1", cell))


def text_of(page: Path) -> str:
    """The visible text of a built page (tags dropped, entities read, white space folded)."""
    body = page.read_text(encoding="utf-8")
    body = re.sub(r"<(script|style)\b.*?</\1>", " ", body, flags=re.DOTALL)
    body = re.sub(r"</?(span|code|em|strong|a)\b[^>]*>", "", body)
    return plain_text(html.unescape(re.sub(r"<[^>]+>", " ", body)))


@pytest.mark.slow
def test_the_site_builds_without_warnings(site):
    run, out = site
    assert run.returncode == 0, run.stderr[-4000:]
    assert run.stderr.strip() == "", run.stderr[-4000:]
    for page in ("index", "tutorials/first-flight", "tutorials/reproducing-the-paper",
                 "tutorials/campaign", "how-to/new-law", "how-to/new-damage-case",
                 "how-to/cluster-campaign", "how-to/replay-and-refly", "reference/cli",
                 "reference/scenario", "reference/flight-log", "reference/summary",
                 "reference/exit-codes", "reference/aircraft", "reference/campaign-file",
                 "explanation/method", "explanation/eq30-eq32", "explanation/delay-ratio",
                 "explanation/laws", "explanation/damage-cases", "explanation/flight-dynamics",
                 "explanation/stability-criterion", "explanation/disturbed-laws",
                 "how-to/delay-margin", "how-to/disturbed-flight", "how-to/modes", "how-to/rerun",
                 "reference/campaign-folder", "explanation/performance",
                 "explanation/aircraft-checks", "explanation/limitations",
                 "explanation/documentation", "citing",
                 "changelog"):
        assert (out / f"{page}.html").is_file(), page
    assert (out / "_images" / "first-flight.png").is_file()


@pytest.mark.slow
def test_the_cli_reference_has_every_subcommand_and_flag(site):
    from gtm_adaptive.cli import build_parser

    _, out = site
    text = text_of(out / "reference" / "cli.html")
    parser = build_parser(every=True)
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    assert len(sub.choices) >= 9
    for name, p in sub.choices.items():
        assert f"gtm-adaptive {name}" in text, name
        for action in p._actions:
            for flag in action.option_strings:
                assert flag in text, (name, flag)
            if action.help and action.help != "==SUPPRESS==" and action.dest != "help":
                help_text = rendered(p._get_formatter()._expand_help(action))
                assert help_text in text, (name, help_text)  # <name> in a help is not a tag


@pytest.mark.slow
def test_the_generated_references_follow_the_code(site):
    from gtm_adaptive.fcc.laws import law_names
    from gtm_adaptive.flightdata import STEP_CHANNELS, TUNER_FIELDS
    from gtm_adaptive.flightlog.format import EVENT_KINDS
    from gtm_adaptive.plant.damage import case_names
    from gtm_adaptive.scenario.tables import TOP

    _, out = site
    log = text_of(out / "reference" / "flight-log.html")
    for spec in STEP_CHANNELS:
        assert spec.topic in log and all(f in log for f in spec.fields), spec.topic
    assert all(f in log for f in TUNER_FIELDS) and all(k in log for k in EVENT_KINDS)
    keys = text_of(out / "reference" / "scenario.html")
    assert all(k.name in keys for k in TOP.keys)
    laws = text_of(out / "explanation" / "laws.html")
    assert all(f"{name}" in laws for name in law_names())
    cases = text_of(out / "how-to" / "new-damage-case.html")
    assert all(c in cases for c in case_names())
    codes = text_of(out / "reference" / "exit-codes.html")
    assert "130" in codes and "gtm-adaptive delay-margin" in codes


@pytest.mark.slow
def test_the_result_tables_are_the_committed_results(site):
    """Every cell of the results file's tables that a page shows is on that page as built."""
    _, out = site
    doc = gtm_docs.results()
    shown = {"tutorials/reproducing-the-paper": ["paper/summary"],
             "explanation/delay-ratio": [
                 "paper/summary", "origin/where-the-delay-margin-beyond-the-estimate-comes-from"],
             "explanation/laws": [k for k in doc["tables"] if k.startswith("laws/")],
             "explanation/damage-cases": [k for k in doc["tables"]
                                          if k.startswith("damage_cases/")],
             "explanation/flight-dynamics": [k for k in doc["tables"] if k.startswith("modes/")],
             "explanation/disturbed-laws": [k for k in doc["tables"]
                                            if k.startswith("disturbed_laws/")],
             "explanation/stability-criterion": [k for k in doc["tables"]
                                                 if k.startswith("criterion/")]}
    for page, tables in shown.items():
        assert tables, page
        text = text_of(out / f"{page}.html")
        for key in tables:
            for row in doc["tables"][key]["rows"]:
                for cell in row:
                    assert rendered(cell) in text, (page, key, cell)
    checks = text_of(out / "tutorials" / "reproducing-the-paper.html")
    for c in doc["checks"]:
        assert rendered(c["value"]) in checks


# --- the pages' numbers -------------------------------------------------------------------------

NUMBER = re.compile(r"(?<![\w.\-])\d+\.\d+(?![\w.])")


def prose(markdown: str) -> str:
    """A page's own text: code blocks, directives, inline code, math and link targets left out."""
    text = re.sub(r"^(`{3,}|~{3,}|:{3,}).*?^\1\s*$", " ", markdown, flags=re.DOTALL | re.MULTILINE)
    text = re.sub(r"\$\$.*?\$\$", " ", text, flags=re.DOTALL)
    text = re.sub(r"\$[^$\n]+\$", " ", text)
    text = re.sub(r"`[^`\n]+`", " ", text)
    return re.sub(r"\]\([^)]*\)", "]", text)


def sources_of_facts() -> set[float]:
    """The numbers the project's sources state: the results file, the paper's values and
    claims, the scenario schema, the command line's help, the aircraft's and the campaign
    files' documentation, the package's metadata."""
    from gtm_adaptive.cli import build_parser

    texts = [json.dumps(gtm_docs.results(), ensure_ascii=False),
             (ROOT / "src/gtm_adaptive/reproduce/paper.py").read_text(encoding="utf-8"),
             gtm_docs.scenario_keys(),
             (ROOT / "aircraft/gtm/README.md").read_text(encoding="utf-8"),
             (ROOT / "scenarios/campaigns/README.md").read_text(encoding="utf-8"),
             (ROOT / "pyproject.toml").read_text(encoding="utf-8")]
    parser = build_parser(every=True)
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    texts += [p.format_help() for p in sub.choices.values()]
    return {float(n) for t in texts for n in NUMBER.findall(t)}


def numbers_not_in(markdown: str, facts: set[float]) -> list[str]:
    return [n for n in NUMBER.findall(prose(markdown))
            if not any(math.isclose(float(n), f, rel_tol=0, abs_tol=1e-12) for f in facts)]


def test_every_number_a_page_states_comes_from_the_projects_sources():
    """A number written by hand in a page (not in its code) must be one the results file or
    another source states: after a new reproduction run, a sentence with an old result fails."""
    facts = sources_of_facts()
    pages = [p for p in DOCS.rglob("*.md")
             if "_build" not in p.parts and p.name not in MEASUREMENT_PAGES]
    assert len(pages) > 20
    stray = {str(p.relative_to(DOCS)): found for p in pages
             if (found := numbers_not_in(p.read_text(encoding="utf-8"), facts))}
    assert stray == {}


def test_a_number_the_results_do_not_hold_is_found():
    facts = sources_of_facts()
    doc = gtm_docs.results()
    tolerated = doc["results"]["paper"]["dm_adj"]["tolerated_delay_s"]
    page = (f"The adjusted gain tolerates {tolerated + 0.0123:.4f} s.\n\n"
            "```sh\ngtm-adaptive fly --set delay_s=0.7777\n```\n`--set x=0.8888`\n")
    assert numbers_not_in(page, facts) == [f"{tolerated + 0.0123:.4f}"]


# --- the examples -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def first_flight(tmp_path_factory):
    """A short default flight logged as the tutorial's ``first-flight.mcap``, and its tables
    exported as the tutorial exports them."""
    from gtm_adaptive.cli import main

    folder = tmp_path_factory.mktemp("first-flight")
    log = folder / "first-flight.mcap"
    assert main(["fly", "--set", "duration_s=4", "--mcap", str(log)]) == 0
    assert main(["replay", str(log), "--export", "parquet", "--export-dir",
                 str(folder / "first-flight")]) == 0
    return folder


def python_blocks(page: str) -> list[str]:
    text = (DOCS / page).read_text(encoding="utf-8")
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.DOTALL | re.MULTILINE)


@pytest.mark.slow
def test_the_first_flight_tutorials_code_runs(first_flight, monkeypatch, capsys):
    """Its numpy, pandas and DuckDB examples, on a log of the default flight."""
    blocks = [b for b in python_blocks("tutorials/first-flight.md") if "first-flight" in b]
    assert len(blocks) >= 3
    monkeypatch.chdir(first_flight)
    for code in blocks:
        exec(compile(code, "first-flight.md", "exec"), {})  # noqa: S102 - the page's own code
    out = capsys.readouterr().out
    assert "completed" in out and "err_q_rad_s" in out and "max(abs(q_rad_s))" in out


@pytest.mark.slow
def test_the_flight_picture_tool_draws_a_log(first_flight, capsys):
    import flight_plot

    out = first_flight / "picture.png"
    assert flight_plot.main([str(first_flight / "first-flight.mcap"), "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20_000
    assert flight_plot.main([str(ROOT / "pyproject.toml"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "flight_plot: error:" in err and "pyproject.toml" in err


def _deadzone(monkeypatch):
    """The how-to's law module, registered as a script registers one (for this test only)."""
    from gtm_adaptive.fcc import laws

    spec = importlib.util.spec_from_file_location("docs_howto_deadzone",
                                                  DOCS / "how-to" / "deadzone.py")
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, spec.name, module)
    spec.loader.exec_module(module)
    monkeypatch.setattr(laws.LAWS, "_added", dict(laws.LAWS._added))
    monkeypatch.setattr(laws.LAWS, "_loaded", dict(laws.LAWS._loaded))
    assert laws.register_law(spec.name) == module.NAME
    return module


def test_the_how_to_law_matches_its_equation(monkeypatch):
    from gtm_adaptive.fcc.loop import LoopConstants

    law_module = _deadzone(monkeypatch)
    loops = LoopConstants.from_gains([3.5] * 3, [6.25] * 3)
    rng = np.random.default_rng(7)
    law = law_module.LAW(7, loops, [800.0, 800.0, 800.0], 1 / 120, math.inf,
                         {"width_deg_s": 0.5})
    W = rng.normal(0, 0.3, (7, 3))
    held = adapted = 0
    for _ in range(200):
        beta = rng.normal(0, 0.5, 7)
        e, z = rng.normal(0, 0.02, 3), rng.normal(0, 0.05, 3)
        want = law_module.equation(law, W, beta, z, e, [800.0] * 3)
        got, norms = law.fused_update(tuple(W.ravel()), tuple(beta), tuple(e), tuple(z),
                                      [800.0] * 3)
        assert np.allclose(np.array(got).reshape(7, 3), want, rtol=1e-12, atol=1e-15)
        assert np.allclose(norms, np.linalg.norm(want, axis=0))
        inside = np.abs(e) <= math.radians(0.5)
        assert np.array_equal(want[:, inside], W[:, inside])  # held inside the dead zone
        assert np.all(want[:, ~inside] != W[:, ~inside])
        held += int(inside.sum())
        adapted += int((~inside).sum())
        W = want
    assert held > 50 and adapted > 50


@pytest.mark.slow
def test_the_how_to_law_flies_as_a_registered_law(monkeypatch):
    from gtm_adaptive import FCC, Flight, load_scenario
    from gtm_adaptive.paths import scenarios_dir

    _deadzone(monkeypatch)
    base = ["duration_s=3", "damage.time_s=0.5"]
    path = scenarios_dir() / "damaged_fixed_gain.toml"

    def uad(*overrides):
        flight = Flight(load_scenario(path, [*base, *overrides]))
        assert flight.run().status == "completed"
        return np.stack([flight.data.column(FCC, f"uad_{a}_rad_s2") for a in "pqr"])

    mrac = uad()
    zero_width = uad("adaptation.law=deadzone", "adaptation.deadzone.width_deg_s=0")
    wide = uad("adaptation.law=deadzone", "adaptation.deadzone.width_deg_s=10")
    assert np.abs(mrac).max() > 1e-3
    assert np.allclose(zero_width, mrac, rtol=0, atol=1e-12 * np.abs(mrac).max())
    assert np.all(wide == 0.0)  # the errors of this flight stay inside 10 deg/s


def test_every_module_is_on_an_api_page():
    import pkgutil

    import gtm_adaptive

    named = []
    for page in (DOCS / "reference" / "api").glob("*.md"):
        for line in re.findall(r"^```\{gtm-generated\} api (.*)$", page.read_text(), re.MULTILINE):
            for name in line.split():
                named += gtm_docs.modules_of(name)
    every = {m.name for m in pkgutil.walk_packages(gtm_adaptive.__path__, "gtm_adaptive.")
             if not m.name.endswith("__main__")}
    assert sorted(set(named)) == sorted(every)
    assert len(named) == len(set(named))  # each on one page


@pytest.mark.slow
def test_the_criterion_page_states_the_codes_criterion(site):
    from gtm_adaptive import outcome

    _, out = site
    text = text_of(out / "explanation" / "stability-criterion.html")
    assert plain_text(outcome.CRITERION) in text
    assert f"{outcome.CAP_S:g} s" in text and f"{outcome.SETTLED_DPS:g} deg/s" in text


# --- the README ---------------------------------------------------------------------------------

README = ROOT / "README.md"


def test_the_readme_is_short_and_keeps_the_two_commands():
    text = README.read_text(encoding="utf-8")
    assert len(text.splitlines()) < 200
    # .ci/run runs the second; the first is what a newcomer types
    assert ("python3 -m venv .venv && .venv/bin/pip install -e '.[test]' && "
            ".venv/bin/gtm-adaptive fly") in text
    assert "\n.venv/bin/python -m pytest\n" in text
    assert ".venv/bin/python -m pytest" in (ROOT / ".ci" / "run").read_text(encoding="utf-8")


def test_the_readmes_links_and_picture_exist():
    text = README.read_text(encoding="utf-8")
    targets = re.findall(r"\]\(([^)#\s]+)\)", text)
    local = [t for t in targets if "://" not in t]
    assert len(local) > 20
    assert [t for t in local if not (ROOT / t).exists()] == []
    picture = re.search(r"!\[[^\]]*\]\(([^)]+\.png)\)", text).group(1)
    assert picture.startswith("docs/") and (ROOT / picture).stat().st_size < 200_000
    # every page it links to is one the site builds
    pages = {str(p.relative_to(DOCS)) for p in DOCS.rglob("*.md") if "_build" not in p.parts}
    assert all(t.removeprefix("docs/") in pages for t in local if t.endswith(".md")
               and t.startswith("docs/"))


def test_the_readmes_bibtex_is_the_citing_pages():
    text = README.read_text(encoding="utf-8")
    bibtex = re.search(r"^```bibtex\n(.*?)^```", text, re.DOTALL | re.MULTILINE).group(1)
    software = gtm_docs.bibtex_software().removeprefix("```bibtex\n").removesuffix("\n```")
    assert software in bibtex
    citing = (DOCS / "citing.md").read_text(encoding="utf-8")
    paper = re.search(r"^```bibtex\n(.*?)^```", citing, re.DOTALL | re.MULTILINE).group(1)
    assert paper in bibtex


def test_the_citation_file_names_the_package_version():
    from gtm_adaptive import __version__

    cff = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    assert re.search(r'^version: "?([^"\n]+)"?$', cff, re.MULTILINE).group(1) == __version__
    assert "Bakhtiari-Nejad" in cff and "cff-version: 1.2.0" in cff


@pytest.mark.slow
def test_the_whole_site_builds(tmp_path):
    """With the API reference: every module's docstrings through autodoc and numpydoc, without
    a warning; and every cross-reference the pages make resolves (nitpicky: the docstrings'
    own type names need not)."""
    run = build(tmp_path, False, "-n")
    assert run.returncode == 0, run.stderr[-4000:]
    warnings = [w for w in run.stderr.splitlines() if "WARNING" in w or "ERROR" in w]
    assert [w for w in warnings if "reference target not found" not in w] == []
    assert [w for w in warnings if w.startswith(str(DOCS))] == []
    api = tmp_path / "html" / "reference" / "api"
    text = text_of(api / "fcc.html")
    assert "gtm_adaptive.fcc.laws.mrac" in text and "fused_update" in text
    assert "Parameters" in text and ":class:" not in text  # numpydoc rendered, roles resolved
    assert 'href="analysis.html#gtm_adaptive.blsa.' in (api / "fcc.html").read_text()
