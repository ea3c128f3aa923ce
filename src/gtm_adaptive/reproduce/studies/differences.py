"""Where this aircraft differs from the paper, and why: the estimates, the tolerated delays, roll.

Reads the paper's figures and the margin-origin study, adds the roll axis' own estimate at the
adjusted gain and the largest 1 s tracking error of four flights (the fixed case also at its own
tolerated delay), and writes the section that explains the differences.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from gtm_adaptive import margins
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    Experiments,
    delay_override,
    tolerated,
)
from gtm_adaptive.reproduce.measures import peak_rms_dps
from gtm_adaptive.reproduce.study import Results, Study


@dataclass
class Differences:
    """The numbers of the section.

    Attributes
    ----------
    tolerated_adj, tolerated_fix, est_adj, est_fix : float
        The paper cases' tolerated delays and BLSA estimates (s).
    roll_tdm : float
        The roll axis' estimate at the Γα₀ the pitch tuner holds (s).
    transient : dict
        Flight -> largest 1 s RMS tracking error (deg/s, all axes).
    origin : list of dict
        The margin-origin study's rows (empty without it).
    """

    tolerated_adj: float
    tolerated_fix: float
    est_adj: float
    est_fix: float
    roll_tdm: float
    transient: dict
    origin: list


def run(ex: Experiments, done: Results) -> Differences:
    p = done["paper"]
    td, tf = p.dm_adj.tolerated_delay_s, p.dm_fix.tolerated_delay_s
    fix_lo = ex.fly("fixed Gamma = 1000 at its tolerated delay", FIXED, [delay_override(tf)])
    transient = {
        "adjusted, no delay": peak_rms_dps(p.adj),
        f"adjusted, {td:.3f} s": peak_rms_dps(p.adj_td),
        "fixed, no delay": peak_rms_dps(p.fix),
        f"fixed, {tf:.3f} s": peak_rms_dps(fix_lo),
    }
    origin = done["origin"].rows if "origin" in done else []
    return Differences(td, tf, p.est_adj, p.est_fix,
                       margins.tuned_gain_tdm(ex.scenario(ADJUSTED), "p"), transient, origin)


def from_json(d: dict) -> Differences:
    """The study's result from its form in ``results.json`` (``results["differences"]``): the same
    section is written from it as from the run that stored it."""
    def number(v):
        return math.nan if v is None else float(v)

    return Differences(*(number(d[k]) for k in ("tolerated_adj", "tolerated_fix", "est_adj",
                                                 "est_fix", "roll_tdm")),
                       {k: number(v) for k, v in d["transient"].items()}, list(d["origin"]))


def numbers(d: Differences) -> dict:
    """What the section says: the paper cases' delays and estimates, the roll estimate, the
    transients, and from the margin-origin study (when it ran with k = 0 and k = 1) the ideal
    plant's delays against the aircraft's."""
    by_k = {r["k"]: r for r in d.origin}
    origin = None
    if 0.0 in by_k and 1.0 in by_k:
        origin = {f"{name}{k}": [tolerated(by_k[float(k)]["adj"][plant]),
                                 tolerated(by_k[float(k)]["fix"][plant])]
                  for k in (0, 1) for name, plant in (("ideal", "nominal"),
                                                      ("jsbsim", "jsbsim"))}
    return {"tolerated": [d.tolerated_adj, d.tolerated_fix], "est": [d.est_adj, d.est_fix],
            "roll_tdm_s": d.roll_tdm, "transient": dict(d.transient), "origin": origin}


def write(d: Differences, figures) -> dict[str, list[str]]:
    """The section *Where this aircraft differs from the paper, and why*:
    ``templates/differences.md`` filled with :func:`numbers`."""
    from gtm_adaptive.reproduce.prose import render

    return {"discussion": render("differences.md", **numbers(d))}


STUDY = Study(key="differences", title="where this aircraft differs from the paper", run=run,
              write=write, needs=("paper", "origin"))
