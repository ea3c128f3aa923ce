"""Where the delay margin beyond the estimate comes from: the aircraft or the control law.

Two switches take G*'s two assumptions apart. The plant: the JSBSim aircraft, or the linear
rate model flown in its place, nominal (the ideal plant the inversion cancels) or damaged. The
basis: the weight k of its state neurons (k = 0 leaves the bias neuron alone, where eq 27 is
exact). Searches both paper cases for every k on every plant, predicts the k = 0 cases with the
three-axis analysis (:func:`gtm_adaptive.margins.three_axis_delay_margins`), and writes the
section *Where the delay margin beyond the estimate comes from*.
"""

from __future__ import annotations

from dataclasses import dataclass

from gtm_adaptive import margins
from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, Experiments, tolerated
from gtm_adaptive.reproduce.study import Results, Study

#: Weights k of the basis' state neurons (1 is the default).
STATE_SCALES_FULL = (0.0, 0.5, 1.0, 2.0)
STATE_SCALES_QUICK = (0.0, 1.0)
#: The plants of the cells: key -> delay-margin ``plant``.
PLANTS = {"jsbsim": "jsbsim", "nominal": "linear-nominal", "damaged": "linear-damaged"}


@dataclass
class MarginOrigin:
    """The study's cells and the three-axis predictions.

    Attributes
    ----------
    rows : list of dict
        Per weight: ``k``, ``overrides``, and for ``adj`` and ``fix`` the BLSA estimate
        ``est`` (s) and the bracket (s) on each plant of :data:`PLANTS`.
    predictions : dict
        ``{"adj": {"nominal": s, "damaged": s}, "fix": {...}}``: the three-axis delay margins
        of the two gains' linear-equivalent loops with the actuators and hold.
    """

    rows: list
    predictions: dict

    def by_k(self) -> dict:
        return {r["k"]: r for r in self.rows}


def run(ex: Experiments, done: Results) -> MarginOrigin:
    rows = []
    for k in STATE_SCALES_QUICK if ex.options.quick else STATE_SCALES_FULL:
        ov = [] if k == 1.0 else [f"adaptation.basis_state_scale={k:g}"]
        row = {"k": k, "overrides": ov}
        for key, path in (("adj", ADJUSTED), ("fix", FIXED)):
            label = f"{key}, state weight {k:g}"
            dm = ex.delay_margin(label, path, ov)
            row[key] = {"jsbsim": dm.bracket_s, "est": dm.tdm_estimate_s}
            for name, plant in PLANTS.items():
                if name != "jsbsim":
                    row[key][name] = ex.delay_margin(label, path, ov, plant).bracket_s
        rows.append(row)
    adj = ex.fly("adjusted Gamma", ADJUSTED)
    fix = ex.fly("fixed Gamma = 1000", FIXED)
    sc = ex.scenario(ADJUSTED)
    predictions = {
        "adj": margins.three_axis_delay_margins(sc, adj.window_median("gamma_alpha0")),
        "fix": margins.three_axis_delay_margins(sc, 1000.0 * fix.window_median("alpha0"))}
    return MarginOrigin(rows, predictions)


def from_json(d: dict) -> MarginOrigin:
    """The study's result from its form in ``results.json`` (``results["origin"]``): the same
    section is written from it as from the run that stored it."""
    return MarginOrigin([dict(r) for r in d["rows"]], dict(d["predictions"]))


def numbers(r: MarginOrigin) -> dict:
    """What the section says: per weight k the estimates and each plant's tolerated delays,
    and, with k = 0 and k = 1 both flown, the delays the findings compare."""
    rows = [{"k": row["k"], "est_adj": row["adj"]["est"], "est_fix": row["fix"]["est"],
             "cells": [[tolerated(row["adj"][p]), tolerated(row["fix"][p])] for p in PLANTS]}
            for row in r.rows]
    by_k = r.by_k()
    out = {"rows": rows, "findings": None}
    if 0.0 in by_k and 1.0 in by_k:
        r0, r1 = by_k[0.0], by_k[1.0]
        cons = [row for row in r.rows if row["fix"]["est"] is not None
                and tolerated(row["fix"]["jsbsim"]) >= row["fix"]["est"]]
        out["findings"] = {
            "est": [r1["adj"]["est"], r1["fix"]["est"]],
            **{f"{name}{k}": [tolerated(row["adj"][plant]), tolerated(row["fix"][plant])]
               for k, row in ((0, r0), (1, r1))
               for name, plant in (("ideal", "nominal"), ("jsbsim", "jsbsim"),
                                   ("damaged", "damaged"))},
            "brackets0": {p: [list(r0["adj"][p]), list(r0["fix"][p])]
                          for p in ("nominal", "damaged")},
            "predictions": r.predictions or None,
            "conservative_k": [row["k"] for row in cons],
            "conservative_ratios": [tolerated(row["adj"]["jsbsim"])
                                    / tolerated(row["fix"]["jsbsim"]) for row in cons]}
    return out


def write(r: MarginOrigin, figures) -> dict[str, list[str]]:
    """The section *Where the delay margin beyond the estimate comes from*:
    ``templates/margin_origin.md`` filled with :func:`numbers` (none without rows)."""
    from gtm_adaptive.reproduce.prose import render

    if not r.rows:
        return {}
    return {"beyond": render("margin_origin.md", **numbers(r))}


STUDY = Study(key="origin", title="where the delay margin comes from", run=run, write=write)
