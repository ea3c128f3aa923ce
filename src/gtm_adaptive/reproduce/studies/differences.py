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
from gtm_adaptive.reproduce.text import fmt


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


def _origin_summary(rows) -> str:
    """One sentence on the ideal plant against the aircraft, from the margin-origin study."""
    by_k = {r["k"]: r for r in rows}
    if 0.0 not in by_k or 1.0 not in by_k:
        return ""
    (a0, f0), (a1, f1) = ((tolerated(by_k[k]["adj"][p]), tolerated(by_k[k]["fix"][p]))
                          for k, p in ((0.0, "nominal"), (1.0, "nominal")))
    j1a, j1f = tolerated(by_k[1.0]["adj"]["jsbsim"]), tolerated(by_k[1.0]["fix"]["jsbsim"])
    return (f" The same control law flown against the ideal plant (a linear model that the "
            f"inversion cancels exactly) tolerates {a1:.3f} s and {f1:.3f} s, against the "
            f"aircraft's {j1a:.3f} s and {j1f:.3f} s. With the bias neuron alone, for which "
            f"eq 27 is exact, it tolerates {a0:.3f} s and {f0:.3f} s, less than the estimates, "
            "because the sampling and the actuators are not in G*.")


def write(d: Differences, figures) -> dict[str, list[str]]:
    lo_a, lo_f, est_a, est_f = d.tolerated_adj, d.tolerated_fix, d.est_adj, d.est_fix
    text = [
        "## Where this aircraft differs from the paper, and why",
        "",
        (f"- **The BLSA estimates match the paper** ({est_a:.3f} s and {est_f:.3f} s against "
         "0.16 s and 0.04 s; 45° and ≈ 21.9° against 45° and 21.5°): they come from the same "
         "ideal open loop G* (eq 30) with the paper's PI gains, and the basis is scaled so that "
         "α₀ ≈ 0.36, where Γ = 1000 is the paper's low-margin case."),
        (f"- **The tolerated delays differ**: {lo_a:.3f} s adjusted and {lo_f:.3f} s fixed "
         "against the paper's 0.22 s and 0.07 s. The fixed gain tolerates "
         f"{fmt(lo_f / est_f, '.1f')}× its estimate, the adjusted gain "
         f"{fmt(lo_a / est_a, '.2f')}×, i.e. about exactly its estimate. The study *Where the "
         "delay margin beyond the estimate comes from* (below) isolates the cause."
         + _origin_summary(d.origin)
         + " What lifts the fixed gain far above its estimate is the basis' state neurons. "
         "They are an adapted state feedback outside eq 27, and at Γ = 1000 it adapts about six "
         "times faster than at the adjusted Γ ≈ 160."),
        (f"- **So the ratio is {fmt(lo_a / lo_f if lo_f else float('inf'), '.1f')}, not 3**: "
         f"the estimates' ratio is {est_a / est_f:.1f} (paper 4), and the state neurons add "
         "margin to the fixed gain "
         "that they do not add to the adjusted one. The paper's trends hold: the adjusted "
         "gain tolerates far more delay, and the estimate is conservative for the fixed gain. "
         "The factor of 3 does not hold with the default state weight. The study shows how "
         "the factor depends on that weight, which the paper does not give."),
        ("- **The roll axis** shares the one scalar Γ (eq 10, `tuner.apply_to = \"all\"`). With "
         "its faster PI (ω_n = 3.5 rad/s) its own estimate at the adjusted Γα₀ is "
         f"{d.roll_tdm:.3f} s, next to the pitch estimate, and the adjusted flight's first "
         "unstable delay shows its largest error in roll. Roll is not what sets the limit, "
         "though: with the roll PI designed at 2.0 or 2.5 rad/s instead, the search gives the "
         "same tolerated delay (`--set 'controller.pi_omega_n_rad_s=[2.5, 2.5, 2.5]'`), so the "
         "limit is that of the pitch loop the tuner analyses."),
        "- **Stable is not benign for the fixed gain.** The criterion asks only that the error "
        "settles by the end of the flight. The largest 1 s RMS tracking error (deg/s, all axes) "
        "of the flights: " + ", ".join(f"{k} {val:.2f}" for k, val in d.transient.items())
        + ". At its tolerated delay the fixed-gain flight rides through a large oscillation "
        "before it settles; a criterion that also bounded the transient would give the fixed "
        "gain less delay and raise the ratio. The project keeps the criterion above, which "
        "follows the paper's Fig 13 (settling against growth), and reports this instead.",
        ("- **Actuators**: the paper's loop has none. The shipped paper scenarios use fast "
         "actuators without rate limits; with the aircraft's transport actuators (20 rad/s lag, "
         "40–60 deg/s rate limits) the high-gain fixed case loses nearly all its delay margin "
         "(rate limits turn its fast adaptive oscillation into a departure) while the adjusted "
         "case keeps most of its own: see the actuator study. There the ratio exceeds 3 but the "
         "estimate is no longer conservative for the fixed gain."),
    ]
    return {"discussion": [*text, ""]}


STUDY = Study(key="differences", title="where this aircraft differs from the paper", run=run,
              write=write, needs=("paper", "origin"))
