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
from gtm_adaptive.reproduce.text import fmt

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
    L = ["## Stability criterion of the delay-margin search", "",
         (f"{CRITERION}. Departure means leaving the scenario's `[limits]` (rates beyond "
          "60 deg/s, bank beyond 75°, …). Each verdict gives its reason (departed, growing at "
          "X per second, settled, limit cycle of amplitude A, undecided at the cap). This is "
          "the distinction of the paper's Fig 13: within the tolerated delay the tracking error "
          "settles after the doublet; beyond it the error grows or locks into a sustained "
          "oscillation until the aircraft departs. Each probe is a whole flight; the delay is "
          f"bisected over whole steps down to {r.resolution_s * 1000:.1f} ms."), ""]
    if r.rows:
        L += ["Flight length: the same searches with "
              + ", ".join(f"{row['duration_s']:g} s" for row in r.rows[:-1])
              + f" and {r.rows[-1]['duration_s']:g} s flights (each probe judged at its end, "
              "then flown on while undecided):", "",
              ("| flight length | adjusted Γ: tolerated / first unstable (s) | fixed Γ = 1000 "
              "(s) |"), "|---|---|---|"]
        for row in r.rows:
            L.append(f"| {row['duration_s']:g} s | {fmt(row['adj'][0])} / {fmt(row['adj'][1])} "
                     f"| {fmt(row['fix'][0])} / {fmt(row['fix'][1])} |")
        same = all(row["adj"] == r.rows[0]["adj"] and row["fix"] == r.rows[0]["fix"]
                   for row in r.rows)
        L += ["", ("Every length gives the same brackets: a flight still decaying or not yet "
                   "showing its growth at its end is flown on until the criterion decides, so "
                   "the verdict is the flight's, not its length's." if same else
                   "The brackets differ with the flight length: a flight decided at its own end "
                   "(a verdict the flying on never revisits) can differ from a longer one's; "
                   "the shipped 40 s are the reference."), ""]
    return {"criterion": L}


STUDY = Study(key="criterion", title="the stability criterion and the flight length", run=run,
              write=write)
