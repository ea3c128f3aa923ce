"""The cases of the report's prose test (tests/reproduce/test_report_prose.py): each study's stored result
from the committed ``docs/_data/reproduce-results.json``, and variants of it that take the other
branches of its sentences (no law, one law, several; a claim that holds, in part, not at all; a
ranking that holds or changes).

Each case is ``name -> function(stored result object) -> result object``; the fixtures in
``tests/data/report_prose/`` are the sections the report wrote for them
(``python tests/support/report_prose_cases.py`` writes them again: only when a change of the
report's wording is meant).
"""

from __future__ import annotations

import copy
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "docs" / "_data" / "reproduce-results.json"
FIXTURES = ROOT / "tests" / "data" / "report_prose"

#: Each study's figures, as the report names them.
#: The key of each study's result in ``results.json`` (its module's name, unless given here).
KEYS = {"margin_origin": "origin", "paper_figures": "paper"}

FIGURES = {"laws": {"laws": "laws.png"}, "window": {"window study": "window_study.png"},
           "criterion": {}, "tuned_axes": {}, "actuators": {}, "margin_origin": {},
           "differences": {},
           "modes": {"modes poles": "modes_poles.png", "modes doublets": "modes_doublets.png"},
           "disturbed_laws": {"disturbed laws": "disturbed_laws.png"},
           "damage_cases": {"damage cases delay": "damage_cases_delay.png",
                            "damage cases yaw": "damage_cases_yaw.png",
                            **{f"damage case {c}": f"damage_case_{c}.png" for c in (
                                "rudder", "vertical_tail", "left_outboard_flap",
                                "left_wingtip", "left_elevator", "left_stabilizer")}}}


# -- the laws study ---------------------------------------------------------------------------------

def _set_bracket(s, setup, law, tuning, bracket, keys=""):
    r = s.row(setup, law, tuning, keys)
    s.rows[s.rows.index(r)] = replace(r, bracket=tuple(bracket))


def laws_one_below(s):
    """Only sigma tolerates less than MRAC at fixed Γ = 1000 (k = 1); emod's bias-only
    flight tolerates less than MRAC's; only sigma's weights stay small at MRAC's delay."""
    mrac = s.row("paper", "mrac", "fixed").bracket
    for law in ("emod", "projection", "ocm"):
        _set_bracket(s, "paper", law, "fixed", mrac)
    s.bias_only["emod"] = (0.008333333333333333, 0.016666666666666666)
    for law in ("emod", "projection"):
        s.probes[law] = replace(s.probes[law], stable=True)
    return s


def laws_none_below(s):
    """No modification tolerates less than MRAC at k = 1, none settles at MRAC's delay, every
    bias-only flight below MRAC's; no projection bounds, no baseline."""
    mrac = s.row("paper", "mrac", "fixed").bracket
    for law in ("sigma", "emod", "projection", "ocm"):
        _set_bracket(s, "paper", law, "fixed", (mrac[0] + 1 / 120, mrac[1] + 1 / 120))
        s.bias_only[law] = (0.0, 0.008333333333333333)
    for law, p in s.probes.items():
        s.probes[law] = replace(p, stable=False)
    s.bounds = {}
    s.baseline = {}
    return s


def laws_claims_mixed(s):
    """A claim that holds in part, one that holds, a transport flight alive among the dead,
    estimates all conservative."""
    mrac = s.row("paper", "mrac", "fixed").bracket
    _set_bracket(s, "paper", "sigma", "fixed", (mrac[0] + 0.05, mrac[1] + 0.05))
    _set_bracket(s, "transport", "emod", "fixed", (0.025, 0.03333333333333333))
    s.high[("emod", "")] = (0.1, 0.10833333333333334)
    s.high[("emod", "mu=10")] = (0.1, 0.10833333333333334)
    for i, r in enumerate(s.rows):
        if r.bracket[0] is not None and r.est == r.est:
            s.rows[i] = replace(r, est=min(r.est, r.bracket[0]))
    return s


def laws_other_branches(s):
    """Every transport flight tolerates some delay, a claim that holds in full, and an
    estimate above its bracket that is neither a fixed gain's nor on the transport actuators."""
    for r in s.table("transport"):
        if r.tuning == "fixed" and not r.keys:
            _set_bracket(s, "transport", r.law, "fixed", (0.025, 0.03333333333333333))
    for keys in ("", "nu=1"):
        for setup in ("paper", "transport"):
            if s.row(setup, "ocm", "fixed", keys) is not None:
                _set_bracket(s, setup, "ocm", "fixed", (0.3, 0.30833333333333335), keys)
        s.high[("ocm", keys)] = (0.3, 0.30833333333333335)
    r = s.row("paper", "mrac", "tuned")
    s.rows[s.rows.index(r)] = replace(r, est=1.0, est_lagged=1.0)
    return s


def laws_quick(s):
    """The quick run's laws: MRAC, σ and L1, MRAC alone metrics-driven, no stronger keys, no
    Γ = 10⁴, no bias-only flights (every elevator peak the same)."""
    keep = ("mrac", "sigma", "l1")
    s.laws = keep
    s.rows = [r for r in s.rows if r.law in keep and not r.keys
              and (r.tuning == "fixed" or r.law == "mrac")]
    s.high = {}
    s.bias_only = {}
    s.probes = {}
    s.bounds = {}
    s.baseline = {}
    s.quick = True
    return s


def laws_single(s):
    """MRAC alone: no comparison, no claims."""
    s.laws = ("mrac",)
    s.rows = [r for r in s.rows if r.law == "mrac" and not r.keys]
    s.high = {k: v for k, v in s.high.items() if k[0] == "mrac"}
    s.bias_only = {"mrac": s.bias_only["mrac"]}
    s.probes = {"mrac": s.probes["mrac"]}
    return s


# -- the disturbed-laws study -----------------------------------------------------------------------

def _growth(s, law, value):
    c = s.cell(law, "fixed", "turbulent")
    c.activity["wnorm_growth"]["q"]["median"] = value


def disturbed_none_below(s):
    """Every modification's weights grow as MRAC's; no L1; metrics-driven passes more noise."""
    m = s.cell("mrac", "fixed", "turbulent").figure("wnorm_growth", "q")
    for law in ("sigma", "emod", "projection", "ocm"):
        _growth(s, law, m)
    s.laws = tuple(x for x in s.laws if x != "l1")
    s.cells = [c for c in s.cells if c.law != "l1"]
    tuned = s.cell("mrac", "tuned", "turbulent")
    tuned.activity["uad_hf_rms"]["q"]["median"] = 1.0
    return s


def disturbed_one_below(s):
    """One modification held below MRAC's growth, none drifting; the ranking the same in both
    airs (ties in both); metrics-driven less noisy on both counts but with far less elevator."""
    m = s.cell("mrac", "fixed", "turbulent").figure("wnorm_growth", "q")
    for law in ("emod", "projection", "ocm"):
        _growth(s, law, float("nan"))
    _growth(s, "sigma", 0.5 * m)
    for tuning in ("fixed", "tuned"):
        for air in ("still", "turbulent"):
            for i, law in enumerate(s.laws):
                c = s.cell(law, tuning, air)
                c.median_s = 0.1 if i < 2 else 0.05 - 0.001 * i
    fixed = s.cell("mrac", "fixed", "turbulent").figure("rms_surface_rate_deg_s", "elevator")
    s.cell("mrac", "tuned", "turbulent").activity["rms_surface_rate_deg_s"]["elevator"][
        "median"] = 0.5 * fixed
    return s


def disturbed_quick(s):
    """The quick run's laws (MRAC and σ), two seeds."""
    s.laws = ("mrac", "sigma")
    s.cells = [replace(c, seeds=2 if c.air == "turbulent" else 1) for c in s.cells
               if c.law in s.laws]
    return s


def disturbed_no_mrac(s):
    """No MRAC among the laws: no noise paragraph, no weights paragraph."""
    s.laws = ("sigma", "ocm")
    s.cells = [c for c in s.cells if c.law in s.laws]
    return s


# -- the damage-case study --------------------------------------------------------------------------

def _case(s, name):
    return next(c for c in s.cases if c.case == name)


def damage_quick(s):
    """The quick run's cases (undamaged, the wing tip, the vertical tail), with its overrides."""
    s.cases = [c for c in s.cases if c.case in ("undamaged", "left_wingtip", "vertical_tail")]
    s.base = ["simulation.t_end_s=30", "delay_margin.resolution_s=0.02"]
    return s


def damage_no_reference(s):
    """No undamaged row: nothing to compare with (no yaw findings, no undamaged figures)."""
    s.cases = [c for c in s.cases if c.case != "undamaged"]
    return s


def damage_none_fly(s):
    """Every damaged case departs, under one controller only or all; one has no trim."""
    s.cases = [c for c in s.cases if c.case in ("undamaged", "vertical_tail", "rudder")]
    rudder = _case(s, "rudder")
    f = rudder.doublet["fixed"]
    rudder.doublet["fixed"] = replace(f, status="departed", reason="bank angle beyond 60 deg",
                                      outcome="departed at 14.2 s", t_end_s=14.2,
                                      bracket=(None, 0.0))
    tail = _case(s, "vertical_tail")
    tail.authority = replace(tail.authority, error="the trim did not converge")
    return s


def damage_adaptive_later(s):
    """On the case that departs, adaptation departs later than no adaptation, and the
    metrics-driven estimate is above the first unstable delay on one case that flies."""
    tail = _case(s, "vertical_tail")
    t0 = tail.doublet["none"].t_end_s
    for k in ("fixed", "adjusted"):
        tail.doublet[k] = replace(tail.doublet[k], t_end_s=t0 + 1.0)
        tail.doublet[k].saturations.pop("r", None)
    c = _case(s, "rudder")
    a = c.doublet["adjusted"]
    c.doublet["adjusted"] = replace(a, tdm_est_s=a.bracket[1] + 0.1)
    c.doublet["fixed"] = replace(c.doublet["fixed"], bracket=(None, 0.0))
    return s


# -- the smaller studies ----------------------------------------------------------------------------

def criterion_lengths_differ(r):
    """One flight length gives another bracket."""
    r.rows[0]["fix"] = [0.058333333333333334, 0.06666666666666667]
    return r


def criterion_quick(r):
    """The quick run: no flight lengths, a coarser bisection."""
    r.rows = []
    r.resolution_s = 0.02
    return r


def window_quick(rows):
    """The quick run's three windows, one without a tuned Γ after its first window."""
    rows = [r for r in rows if r["window_s"] in (0.2, 0.65, 2.0)]
    rows[-1]["gamma_range"] = [None, None]
    rows[-1]["pm_min_deg"] = None
    return rows


def tuned_axes_one(rows):
    """One case, its estimates on pitch only."""
    return rows[:1]


def actuators_quick(rows):
    """The quick run's two actuator cases."""
    return [rows[0], rows[-1]]


def origin_without_k0(r):
    """No k = 0 row: the table alone."""
    r.rows = [row for row in r.rows if row["k"] != 0.0]
    return r


def origin_no_predictions(r):
    """No three-axis predictions, and no weight for which the fixed estimate stays below."""
    r.predictions = {}
    for row in r.rows:
        row["fix"]["est"] = 1.0
    return r


def differences_no_origin(d):
    """Without the margin-origin study, the fixed gain unstable without delay."""
    d.origin = []
    d.tolerated_fix = 0.0
    return d


def modes_quick(r):
    """The quick run: its three cases, no fits, no doublets drawn."""
    r.cases = [c for c in r.cases if c.case in ("undamaged", "left_wingtip", "vertical_tail")]
    r.fits = {}
    r.departures = {k: v for k, v in r.departures.items() if k in ("undamaged", "left_wingtip",
                                                                    "vertical_tail")}
    return r


def modes_fits_beyond(r):
    """Fits beyond the tolerance at both rates, no damage-case study before it, and no
    undamaged case to compare with."""
    for rows in r.fits.values():
        rows[0]["error"] = {k: 0.2 for k in rows[0]["error"]}
    r.departures = {}
    return r


def modes_no_reference(r):
    """No undamaged case: nothing moved against it, and no Dutch-roll line of the fits."""
    r.cases = [c for c in r.cases if c.case != "undamaged"]
    return r


CASES = {
    "laws": {"stored": lambda s: s, "one_below": laws_one_below, "none_below": laws_none_below,
             "claims_mixed": laws_claims_mixed, "other_branches": laws_other_branches,
             "quick": laws_quick, "single": laws_single},
    "disturbed_laws": {"stored": lambda s: s, "none_below": disturbed_none_below,
                       "one_below": disturbed_one_below, "quick": disturbed_quick,
                       "no_mrac": disturbed_no_mrac},
    "criterion": {"stored": lambda r: r, "lengths_differ": criterion_lengths_differ,
                  "quick": criterion_quick},
    "window": {"stored": lambda r: r, "quick": window_quick},
    "tuned_axes": {"stored": lambda r: r, "one": tuned_axes_one},
    "actuators": {"stored": lambda r: r, "quick": actuators_quick},
    "margin_origin": {"stored": lambda r: r, "without_k0": origin_without_k0,
                      "no_predictions": origin_no_predictions},
    "differences": {"stored": lambda r: r, "no_origin": differences_no_origin},
    "modes": {"stored": lambda r: r, "quick": modes_quick, "fits_beyond": modes_fits_beyond,
              "no_reference": modes_no_reference},
    "damage_cases": {"stored": lambda s: s, "quick": damage_quick,
                     "no_reference": damage_no_reference, "none_fly": damage_none_fly,
                     "adaptive_later": damage_adaptive_later},
}


def results() -> dict:
    from gtm_adaptive.reproduce.results import load

    return load(RESULTS)


def result(study: str, case: str, doc: dict | None = None):
    """The result of ``study`` in ``case``: its stored result, changed as the case says."""
    from importlib import import_module

    doc = doc or results()
    module = import_module(f"gtm_adaptive.reproduce.studies.{study}")
    stored = doc["results"][KEYS.get(study, study)]
    return CASES[study][case](module.from_json(copy.deepcopy(stored)))


def section(study: str, case: str, doc: dict | None = None) -> dict[str, str]:
    """The study's markdown in ``case``, by report part, as the report writes it."""
    from importlib import import_module

    module = import_module(f"gtm_adaptive.reproduce.studies.{study}")
    parts = module.STUDY.write(result(study, case, doc), FIGURES[study])
    return {part: "\n".join(lines) for part, lines in parts.items()}


def fixture(study: str, case: str, part: str) -> Path:
    return FIXTURES / f"{study}.{case}.{part}.md"


# -- the whole report ---------------------------------------------------------------------------

def report(quick: bool, doc: dict | None = None) -> str:
    """The whole report.md of the committed run (or, ``quick``, as its quick run would head
    it), from its checks and the studies' sections as stored, in the runner's order."""
    from gtm_adaptive.reproduce.experiments import Options
    from gtm_adaptive.reproduce.paper import Verdict
    from gtm_adaptive.reproduce.report import Report, markdown
    from gtm_adaptive.reproduce.study import PARTS

    doc = doc or results()
    rep = Report(ROOT / "runs" / "paper", quick, elapsed_s=doc["elapsed_s"],
                 checks=[Verdict(**c) for c in doc["checks"]])
    sections: dict[str, list[str]] = {part: [] for part in PARTS}
    for parts in doc["sections"].values():
        for part, text in parts.items():
            sections[part].extend(text.split("\n"))
    return markdown(rep, sections, Options(quick=quick, workers=None if quick else 2))


def write_fixtures() -> list[Path]:
    """Write every case's sections into :data:`FIXTURES`."""
    FIXTURES.mkdir(parents=True, exist_ok=True)
    doc = results()
    written = []
    for study, cases in CASES.items():
        for case in cases:
            for part, text in section(study, case, doc).items():
                path = fixture(study, case, part)
                path.write_text(text, encoding="utf-8")
                written.append(path)
    for quick in (False, True):
        path = FIXTURES / f"report.{'quick' if quick else 'full'}.md"
        path.write_text(report(quick, doc), encoding="utf-8")
        written.append(path)
    return written


if __name__ == "__main__":
    for path in write_fixtures():
        print(path.relative_to(ROOT))
