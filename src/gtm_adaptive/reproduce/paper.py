"""The paper's values and claims, as data, and the checks of those claims.

:data:`PAPER` holds the paper's numbers (paper §III-VII); :data:`FIGURES` what the paper shows
in each figure (the "the paper's value" column of the report's table); :data:`CHECKS` the claims
the simulation must bear out. Each :class:`Check` names the claim it tests and where the paper
makes it, the paper's figures, how this project measures it, and a function that gives its
:class:`Verdict` from the studies' results.

The tolerated-delay ratio is checked as the paper words it ("up to 3 times more robust"): the
trend, that the adjusted gain tolerates at least twice the fixed gain's delay, with the paper's
0.22 s / 0.07 s beside this project's figures and the basis study that explains the difference.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gtm_adaptive.reproduce.experiments import estimate_standing, tolerated
from gtm_adaptive.reproduce.study import Results
from gtm_adaptive.reproduce.text import fmt, ratio, ratio_text
from gtm_adaptive.stats import finite_range

# The paper's numbers (paper.md §III-VII).
PAPER = {
    "pm_adjusted_deg": 45.0,
    "pm_fixed_deg": 21.5,
    "tdm_adjusted_s": 0.16,
    "tdm_fixed_s": 0.04,
    "tolerated_adjusted_s": 0.22,
    "tolerated_fixed_s": 0.07,
    "pm_limit_deg": 65.0,
    "window_s": 0.65,
    "robustness_factor": 3.0,
}

#: The smallest ratio of tolerated delays, adjusted over fixed, that bears out the paper's trend.
TREND_RATIO = 2.0
#: Band of the adjusted gain's margin estimate around its target (deg).
PM_TOLERANCE_DEG = 1.0
#: Band of the fixed gain's median margin estimate (deg), around the paper's 21.5°.
PM_FIXED_BAND_DEG = (15.0, 28.0)

_P = PAPER

#: What the paper shows in each figure: (figure, subject, the paper's value), in table order.
FIGURES = (
    ("Fig 2", "margins against Γ", "Γ = 50 has up to 3× the margins of Γ = 700"),
    ("Fig 3", "doublet, Γ = 50 vs 700", "Γ = 700 tracks the pitch doublet better than Γ = 50"),
    ("Fig 4", "margin limit", f"no solution above {_P['pm_limit_deg']:g}°"),
    ("Fig 6", "α₀ and adjusted Γ",
     f"α₀ per T = {_P['window_s']:g} s window; Γ adjusted each window"),
    ("Fig 7", "φm estimate",
     f"{_P['pm_adjusted_deg']:g}° adjusted, {_P['pm_fixed_deg']:g}° fixed Γ = 1000"),
    ("Fig 8", "rate tracking", "pitch alike; roll and yaw track worse with adjusted Γ"),
    ("Fig 9", "u_ad", "u_ad less oscillatory with adjusted Γ"),
    ("Fig 10 left", "tolerated delay",
     f"{_P['tolerated_adjusted_s']:g} s adjusted, {_P['tolerated_fixed_s']:g} s fixed (ratio ≈ "
     f"{_P['tolerated_adjusted_s'] / _P['tolerated_fixed_s']:.1f})"),
    ("Fig 10 right", "BLSA TDM estimate",
     f"{_P['tdm_adjusted_s']:g} s adjusted, {_P['tdm_fixed_s']:g} s fixed"),
    ("Fig 11", "rates at the tolerated delay",
     f"stable with {_P['tolerated_adjusted_s']:g} s added"),
    ("Fig 12", "u_ad at the tolerated delay",
     f"u_ad bounded with {_P['tolerated_adjusted_s']:g} s added"),
    ("Fig 13", "tracking error at that delay",
     f"adjusted stable at {_P['tolerated_adjusted_s']:g} s; fixed unstable from "
     f"{_P['tolerated_fixed_s']:g} s"),
)


@dataclass(frozen=True)
class Verdict:
    """The outcome of one :class:`Check`.

    Attributes
    ----------
    claim, source, paper, measure : str
        As in the check.
    ok : bool
        Whether the simulation bears the claim out.
    value : str
        What was measured.
    note : str
        Why it holds only in part, or why it fails ("" when there is nothing to add).
    """

    claim: str
    source: str
    paper: str
    measure: str
    ok: bool
    value: str
    note: str = ""


@dataclass(frozen=True)
class Check:
    """One claim of the paper and how the simulation tests it.

    Attributes
    ----------
    claim : str
        The paper's claim, in its terms.
    source : str
        Where the paper makes it.
    paper : str
        The paper's figures for it.
    measure : str
        How this project measures it and what counts as bearing it out.
    evaluate : callable
        ``evaluate(results) -> (ok, value, note)`` from the studies' results.
    needs : tuple of str
        The studies whose results ``evaluate`` needs (others it cites when they ran, as the
        ratio check cites the margin-origin study).
    """

    claim: str
    source: str
    paper: str
    measure: str
    evaluate: Callable[[Results], tuple[bool, str, str]]
    needs: tuple[str, ...] = ("paper",)

    def verdict(self, results: Results) -> Verdict:
        ok, value, note = self.evaluate(results)
        return Verdict(self.claim, self.source, self.paper, self.measure, bool(ok), value, note)


def _adjusted_margin(results: Results):
    pm = results["paper"].pm_adj
    r = finite_range(pm)
    if r is None:
        return False, "no tuner window after the first", "the adjusted flight has no estimate"
    ok = bool(np.all(np.abs(pm - _P["pm_adjusted_deg"]) <= PM_TOLERANCE_DEG))
    lo, hi = _P["pm_adjusted_deg"] - PM_TOLERANCE_DEG, _P["pm_adjusted_deg"] + PM_TOLERANCE_DEG
    return (ok, f"{r['min']:.2f}° to {r['max']:.2f}° over {pm.size} windows (median "
                f"{r['median']:.2f}°)",
            "" if ok else f"Why: some window is outside {lo:g}–{hi:g}°")


def _fixed_margin(results: Results):
    r = finite_range(results["paper"].pm_fix)
    if r is None:
        return False, "no tuner window after the first", "the fixed flight has no estimate"
    lo, hi = PM_FIXED_BAND_DEG
    ok = lo <= r["median"] <= hi
    return (ok, f"median {r['median']:.2f}° ({r['min']:.2f}° to {r['max']:.2f}°)",
            "" if ok else f"Why: outside {lo:g}–{hi:g}°")


def _ratio(results: Results):
    p = results["paper"]
    hi_a, hi_f = p.dm_adj.bracket_s[1], p.dm_fix.bracket_s[1]
    ta, tf = tolerated(p.dm_adj.bracket_s), tolerated(p.dm_fix.bracket_s)
    r = ratio(ta, tf)
    span = (f"; from the brackets between {ta / hi_f:.2f} and {(hi_a or ta) / tf:.2f}"
            if hi_f and tf else "")
    paper_ratio = _P["tolerated_adjusted_s"] / _P["tolerated_fixed_s"]
    value = (f"{ta:.3f} s / {tf:.3f} s = {ratio_text(ta, tf, '.2f')}{span}; the paper's "
             f"{_P['tolerated_adjusted_s']:g} s / {_P['tolerated_fixed_s']:g} s = "
             f"{paper_ratio:.1f}")
    ok = r >= TREND_RATIO
    note = (f"The trend holds; the factor of {_P['robustness_factor']:g} is not reached. "
            if ok and r < _P["robustness_factor"] else "" if ok else
            f"Why: the adjusted gain tolerates less than {TREND_RATIO:g} times the fixed "
            "gain's delay. ")
    if r < _P["robustness_factor"]:
        note += (f"The fixed-gain flight tolerates {fmt(tf / p.est_fix, '.1f')}× its BLSA "
                 f"estimate ({tf:.3f} s against {p.est_fix:.3f} s), the adjusted flight "
                 f"{fmt(ta / p.est_adj, '.2f')}× its own ({ta:.3f} s against "
                 f"{p.est_adj:.3f} s), so the ratio of the tolerated delays stays below that "
                 f"of the estimates ({p.est_adj / p.est_fix:.2f}).")
        note += _origin_text(results.get("origin"))
    return ok, value, note.strip()


def _origin_text(origin) -> str:
    """The margin-origin study's explanation of the ratio, in one sentence."""
    if origin is None:
        return ""
    by_k = {r["k"]: r for r in origin.rows}
    if 0.0 not in by_k or 1.0 not in by_k:
        return ""
    r0, r1 = by_k[0.0], by_k[1.0]
    i0 = ratio_text(tolerated(r0["adj"]["nominal"]), tolerated(r0["fix"]["nominal"]))
    i1 = ratio_text(tolerated(r1["adj"]["nominal"]), tolerated(r1["fix"]["nominal"]))
    return (" The study 'Where the delay margin beyond the estimate comes from' finds the "
            "surplus in the basis' state neurons, not in the aircraft: on the ideal plant the "
            f"ratio is {i0} with the bias neuron alone and {i1} with the state neurons.")


def _conservative(results: Results):
    p = results["paper"]
    parts, ok_all, why = [], True, []
    for name, est, dm in (("adjusted", p.est_adj, p.dm_adj), ("fixed", p.est_fix, p.dm_fix)):
        lo, hi = tolerated(dm.bracket_s), dm.bracket_s[1]
        standing = estimate_standing(est, dm.bracket_s)
        flown = p.est_flight_stable.get(name)
        if standing == "below":
            parts.append(f"{name}: estimate {est:.4f} s below the tolerated {lo:.4f} s")
        elif standing == "bracket" and flown:
            parts.append(f"{name}: estimate {est:.4f} s inside the final bracket "
                         f"[{lo:.4f}, {fmt(hi, '.4f')}] s; the flight flown with exactly "
                         "that delay (interpolated) is stable, so the estimate is still at or "
                         "below the tolerated delay, with no margin to spare")
        else:
            ok_all = False
            flight = (" and the flight with exactly the estimated delay is unstable"
                      if standing == "bracket" else "")
            parts.append(f"{name}: estimate {est:.4f} s, tolerated {lo:.4f} s{flight}")
            why.append(f"the {name} estimate is above the delay the flight tolerates")
    return ok_all, "; ".join(parts), ("Why: " + "; ".join(why)) if why else ""


def _stable_at_delay(results: Results):
    p = results["paper"]
    adj, fix = p.adj_td, p.fix_td
    ok = adj.stable and adj.status["status"] == "completed" and not fix.stable
    value = (f"delay {p.td:.3f} s: adjusted {adj.outcome} (tail RMS {adj.tail_rms_dps:.3g} "
             f"deg/s); fixed Γ = 1000 {fix.outcome}"
             + (f" ({fix.status['reason']})" if fix.status["reason"] else ""))
    return ok, value, "" if ok else "Why: see the value"


#: The paper's claims that the report checks, in the order it lists them.
CHECKS = (
    Check(claim="The adjusted Γ gives the pitch loop the phase margin it is tuned for",
          source="§VI, Fig 7", paper=f"{_P['pm_adjusted_deg']:g}°",
          measure=(f"the eq 30 estimate of every tuner window after the first, within "
                   f"{_P['pm_adjusted_deg']:g}° ± {PM_TOLERANCE_DEG:g}°"),
          evaluate=_adjusted_margin),
    Check(claim="With the fixed Γ = 1000 the phase margin is low",
          source="§VI, Fig 7", paper=f"{_P['pm_fixed_deg']:g}°",
          measure=("the median eq 30 estimate of the windows after the first, between "
                   f"{PM_FIXED_BAND_DEG[0]:g}° and {PM_FIXED_BAND_DEG[1]:g}°"),
          evaluate=_fixed_margin),
    Check(claim=("The adjusted Γ makes the system up to "
                 f"{_P['robustness_factor']:g} times more robust to time delay"),
          source="§VII, Fig 10 left",
          paper=(f"{_P['tolerated_adjusted_s']:g} s tolerated with the adjusted Γ, "
                 f"{_P['tolerated_fixed_s']:g} s with the fixed Γ = 1000"),
          measure=("the tolerated delay of the adjusted gain over that of the fixed gain "
                   f"(bisection over whole flights); the trend holds at {TREND_RATIO:g} or more"),
          evaluate=_ratio),
    Check(claim="The BLSA time-delay margin is a conservative estimate of the delay the system "
                "tolerates",
          source="§VI, Fig 10",
          paper=(f"estimates {_P['tdm_adjusted_s']:g} s and {_P['tdm_fixed_s']:g} s against "
                 f"{_P['tolerated_adjusted_s']:g} s and {_P['tolerated_fixed_s']:g} s "
                 "tolerated"),
          measure=("each gain's estimate (median over the windows) at or below its tolerated "
                   "delay, or inside the final bracket with a flight at exactly the estimate "
                   "(interpolated delay) stable"),
          evaluate=_conservative),
    Check(claim=("With the adjusted Γ the tracking error stays stable at its largest tolerated "
                 "delay, while with the fixed Γ = 1000 the system becomes unstable with far "
                 "less"),
          source="§VI, Fig 13",
          paper=(f"adjusted stable at {_P['tolerated_adjusted_s']:g} s, fixed unstable from "
                 f"{_P['tolerated_fixed_s']:g} s"),
          measure=("at the adjusted case's tolerated delay, the adjusted flight stable for the "
                   "whole scenario and the fixed-Γ flight at that delay not (the stability "
                   "criterion)"),
          evaluate=_stable_at_delay),
)


def evaluate(results: Results, checks=CHECKS) -> list[Verdict]:
    """The verdict of every check whose studies ran."""
    return [c.verdict(results) for c in checks if all(k in results for k in c.needs)]

