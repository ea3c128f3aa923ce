"""The stability criterion of the delay-margin searches, and whether the flights are long enough.

States the criterion (:data:`gtm_adaptive.outcome.CRITERION`) and the searches' resolution; the
full run also searches both paper cases with 30, 40 and 80 s flights, to show that the verdicts
do not depend on the flight's length (an undecided flight is flown on up to the cap).
"""

from __future__ import annotations

from dataclasses import dataclass

from gtm_adaptive.outcome import CRITERION
from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, Experiments
from gtm_adaptive.reproduce.study import Results, Study

#: Flight lengths of the full run (s); the quick run has none.
DURATIONS = (30.0, 40.0, 80.0)


@dataclass
class Criterion:
    """The searches' criterion and resolution, and the brackets by flight length.

    Attributes
    ----------
    resolution_s : float
        Width of the searches' final bracket (whole steps).
    rows : list of dict
        Per flight length: ``duration_s``, and the ``adj`` and ``fix`` brackets (s).
    """

    resolution_s: float
    rows: list


def from_json(d: dict) -> Criterion:
    """The study's result from its form in ``results.json`` (``results["criterion"]``): the same
    section is written from it as from the run that stored it."""
    return Criterion(float(d["resolution_s"]), [dict(r) for r in d["rows"]])


def run(ex: Experiments, done: Results) -> Criterion:
    resolution = ex.delay_margin("adjusted Gamma", ADJUSTED).resolution_s
    rows = []
    shipped = ex.scenario(ADJUSTED).duration_s
    for dur in () if ex.options.quick else DURATIONS:
        ov = [] if dur == shipped else [f"duration_s={dur:g}"]
        rows.append({
            "duration_s": dur,
            "adj": ex.delay_margin(f"adjusted, {dur:g} s", ADJUSTED, ov).bracket_s,
            "fix": ex.delay_margin(f"fixed, {dur:g} s", FIXED, ov).bracket_s})
    return Criterion(resolution, rows)


def write(r: Criterion, figures) -> dict[str, list[str]]:
    """The section *Stability criterion of the delay-margin search*: ``templates/criterion.md``
    filled with the criterion, the resolution and the brackets by flight length."""
    from gtm_adaptive.reproduce.prose import render

    same = all(row["adj"] == r.rows[0]["adj"] and row["fix"] == r.rows[0]["fix"]
               for row in r.rows)
    return {"criterion": render("criterion.md", criterion=CRITERION,
                                resolution_s=r.resolution_s, rows=r.rows, same=same)}


STUDY = Study(key="criterion", title="the stability criterion and the flight length", run=run,
              write=write)
