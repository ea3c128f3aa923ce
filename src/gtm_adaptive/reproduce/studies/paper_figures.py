"""The paper's figures (Figs 2-4, 6-13): its two flights, Fig 3's two gains, the delay margins.

Runs the adjusted Γ against the fixed Γ = 1000 and the fixed Γ = 50 against Γ = 700, searches
both paper cases' tolerated delays and flies them at the adjusted case's tolerated delay (and
the fixed case at its first unstable one). Where the adjusted estimate falls inside its final
bracket it also flies exactly the estimated delay. Writes the report's table of paper figures
(``summary``) and the figures with their captions (``figures``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gtm_adaptive import margins
from gtm_adaptive.blsa import Margins
from gtm_adaptive.delay_margin import DelayMarginResult
from gtm_adaptive.flightdata import AXES
from gtm_adaptive.margins import AXIS_NAMES, AxisGains
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    Experiments,
    FlightRun,
    command,
    delay_override,
    estimate_standing,
)
from gtm_adaptive.reproduce.measures import uad_roughness
from gtm_adaptive.reproduce.paper import FIGURES, PAPER
from gtm_adaptive.reproduce.study import Results, Study
from gtm_adaptive.reproduce.text import cell, fmt, ratio_text
from gtm_adaptive.stats import finite_range

G50 = "adaptation.gamma=[50.0, 50.0, 50.0]"
G700 = "adaptation.gamma=[700.0, 700.0, 700.0]"
#: The gains of the Fig 2 row: the paper's two of Fig 3 and its fixed Γ.
FIG2_GAMMAS = (50.0, 700.0, 1000.0)


@dataclass
class PaperFigures:
    """What the paper's figures show here.

    Attributes
    ----------
    adj, fix, g50, g700 : FlightRun
        The adjusted and fixed (Γ = 1000) flights, and the fixed Γ = 50 and 700 of Fig 3.
    dm_adj, dm_fix : DelayMarginResult
        The two paper cases' tolerated delays.
    td : float
        The adjusted case's tolerated delay (s).
    adj_td, fix_td : FlightRun
        Both cases flown with ``td``.
    fix_hi : FlightRun or None
        The fixed case at its first unstable delay.
    est_adj, est_fix : float
        BLSA delay-margin estimates (s): the median of the windows after the first.
    est_flight_stable : dict
        Per case (``"adjusted"``, ``"fixed"``) whose estimate lies inside its final bracket:
        whether the flight with exactly the estimated delay is stable.
    pm_adj, pm_fix : ndarray
        The pitch margin estimates of the windows after the first (deg).
    alpha0 : float
        The adjusted flight's median α₀.
    gains : AxisGains
        The pitch loop of the adjusted scenario.
    limit, target : Margins
        Fig 4's limit and the target's margins.
    at_alpha0 : dict
        Γ -> :class:`~gtm_adaptive.blsa.Margins` at ``alpha0`` (Fig 2's gains).
    window_s : float
        The adjusted scenario's tuner window.
    base : list of str
        Overrides of every experiment (the quick run's).
    """

    adj: FlightRun
    fix: FlightRun
    g50: FlightRun
    g700: FlightRun
    dm_adj: DelayMarginResult
    dm_fix: DelayMarginResult
    td: float
    adj_td: FlightRun
    fix_td: FlightRun
    fix_hi: FlightRun | None
    est_adj: float
    est_fix: float
    est_flight_stable: dict
    pm_adj: np.ndarray
    pm_fix: np.ndarray
    alpha0: float
    gains: AxisGains
    limit: Margins
    target: Margins
    at_alpha0: dict
    window_s: float
    base: list


def run(ex: Experiments, done: Results) -> PaperFigures:
    adj = ex.fly("adjusted Gamma", ADJUSTED)
    fix = ex.fly("fixed Gamma = 1000", FIXED)
    g50 = ex.fly("fixed Gamma = 50", FIXED, [G50])
    g700 = ex.fly("fixed Gamma = 700", FIXED, [G700])
    est_adj = adj.window_median("tdm_est_s")
    est_fix = fix.window_median("tdm_est_s")
    alpha0 = adj.window_median("alpha0")

    dm_adj = ex.delay_margin("adjusted Gamma", ADJUSTED)
    dm_fix = ex.delay_margin("fixed Gamma = 1000", FIXED)
    td = dm_adj.tolerated_delay_s
    adj_td = ex.fly("adjusted Gamma at its tolerated delay", ADJUSTED, [delay_override(td)])
    fix_td = ex.fly("fixed Gamma = 1000 at that delay", FIXED, [delay_override(td)])
    fix_hi = None
    if dm_fix.bracket_s[1] is not None:
        fix_hi = ex.fly("fixed Gamma = 1000 at its first unstable delay", FIXED,
                        [delay_override(dm_fix.bracket_s[1])])
    # An estimate inside the final bracket: is the flight with exactly that delay stable?
    flown = {}
    for name, path, est, dm in (("adjusted", ADJUSTED, est_adj, dm_adj),
                                ("fixed", FIXED, est_fix, dm_fix)):
        if estimate_standing(est, dm.bracket_s) == "bracket":
            flown[name] = ex.probe_at(path, [], est)

    sc = ex.scenario(ADJUSTED)
    gains = margins.scenario_axis_gains(sc, "q")
    return PaperFigures(
        adj=adj, fix=fix, g50=g50, g700=g700, dm_adj=dm_adj, dm_fix=dm_fix, td=td,
        adj_td=adj_td, fix_td=fix_td, fix_hi=fix_hi, est_adj=est_adj, est_fix=est_fix,
        est_flight_stable=flown, pm_adj=adj.window_values("pm_est_deg"),
        pm_fix=fix.window_values("pm_est_deg"), alpha0=alpha0, gains=gains,
        limit=margins.reachable_limit(gains), target=margins.target_margins(gains),
        at_alpha0={gam: margins.margins_at(gains, gam * alpha0) for gam in FIG2_GAMMAS},
        window_s=sc.tuner.window_s, base=ex.options.base_overrides)


# ---------------------------------------------------------------------------------------------
# Figures


def _pairs(r: PaperFigures):
    from gtm_adaptive.plots import COLORS

    pair = [(r.adj.data, "adjusted Gamma", COLORS["adjusted"]),
            (r.fix.data, "fixed Gamma = 1000", COLORS["fixed"])]
    td_pair = [(r.adj_td.data, f"adjusted Gamma, delay {r.td:.3f} s ({r.adj_td.outcome})",
                COLORS["adjusted"]),
               (r.fix_td.data, f"fixed Gamma = 1000, delay {r.td:.3f} s ({r.fix_td.outcome})",
                COLORS["fixed"])]
    right = [td_pair[1]]
    if r.fix_hi is not None:
        d_hi = r.dm_fix.bracket_s[1]
        right.insert(0, (r.fix_hi.data, (f"fixed Gamma = 1000, delay {d_hi:.3f} s "
                                         f"({r.fix_hi.outcome})"), "C1"))
    return pair, td_pair, right


def draw(r: PaperFigures, out: Path) -> dict[str, str]:
    from gtm_adaptive.plots import COLORS, delays, flights
    from gtm_adaptive.plots.margins import paper_figures

    out = Path(out)
    files = paper_figures(out, r.gains, r.alpha0, r.limit, r.target)
    pair, td_pair, right = _pairs(r)
    files["Fig 3"] = flights.rates(
        out / "fig03.png",
        [(r.g50.data, "fixed Gamma = 50", COLORS["g50"]),
         (r.g700.data, "fixed Gamma = 700", COLORS["g700"])],
        "Fig 3: pitch-rate doublet tracking, fixed Gamma = 50 vs Gamma = 700, damaged aircraft")
    files["Fig 6"] = flights.alpha0_and_gamma(
        out / "fig06.png", r.adj.data, r.window_s, 1000.0,
        "Fig 6: alpha_0 (left) and the adjusted adaptive gain (right), damaged aircraft")
    files["Fig 7"] = flights.margin_estimates(
        out / "fig07.png", pair,
        [(PAPER["pm_adjusted_deg"], "target 45 deg (paper: 45 deg)", "k", "--", 1.0),
         (PAPER["pm_fixed_deg"], "paper, fixed Gamma = 1000: 21.5 deg", "0.4", ":", 1.2)],
        "Fig 7: pitch-axis phase margin estimate (eq 30) per window, adjusted vs fixed Gamma")
    files["Fig 8"] = flights.rates(
        out / "fig08.png", pair,
        "Fig 8: rate tracking of the pitch doublet, adjusted vs fixed Gamma = 1000")
    files["Fig 9"] = flights.signal(
        out / "fig09.png", pair, "uad", "u_ad, {name} (rad/s^2)",
        "Fig 9: adaptive control signal u_ad per axis, adjusted vs fixed Gamma = 1000")
    files["Fig 10"] = delays.tolerated_and_estimated(
        out / "fig10.png", ["adjusted Gamma", "fixed Gamma = 1000"],
        [COLORS["adjusted"], COLORS["fixed"]], [r.dm_adj.bracket_s, r.dm_fix.bracket_s],
        [r.est_adj, r.est_fix], [PAPER["tolerated_adjusted_s"], PAPER["tolerated_fixed_s"]],
        [PAPER["tdm_adjusted_s"], PAPER["tdm_fixed_s"]],
        "Fig 10: time-delay analysis, adjusted vs fixed Gamma")
    files["Fig 11"] = flights.rates(
        out / "fig11.png", td_pair,
        f"Fig 11: rate tracking with the adjusted case's tolerated added delay, {r.td:.3f} s",
        reference_from=r.adj_td.data)
    files["Fig 12"] = flights.columns(
        out / "fig12.png", td_pair[:1], right, "uad", "u_ad, {name} (rad/s^2)",
        f"Fig 12: adaptive control signal with added delay: adjusted Gamma at {r.td:.3f} s "
        "(left), fixed Gamma = 1000 (right)")
    files["Fig 13"] = flights.columns(
        out / "fig13.png", td_pair[:1], right, "err",
        "tracking error {axis}_m - {axis} (deg/s)",
        f"Fig 13: rate tracking error with added delay: adjusted Gamma at {r.td:.3f} s (left), "
        "fixed Gamma = 1000 (right)", scale=180.0 / math.pi)
    return files


# ---------------------------------------------------------------------------------------------
# The report's table and figures


def _values(r: PaperFigures) -> dict[str, tuple[str, str]]:
    """This project's value and the command that reproduces it, per figure of :data:`FIGURES`."""
    a0, base, adj, fix = r.alpha0, r.base, r.adj, r.fix
    r50, r700, r1000 = (r.at_alpha0[g] for g in FIG2_GAMMAS)
    lo_a, hi_a = r.dm_adj.bracket_s
    lo_f, hi_f = r.dm_fix.bracket_s
    rough = ", ".join(f"{AXIS_NAMES[a]} {uad_roughness(adj, a):.3g} vs "
                      f"{uad_roughness(fix, a):.3g}" for a in AXES)
    fix_hi_text = (f"; fixed Γ at {hi_f:.3f} s: {r.fix_hi.outcome}"
                   if r.fix_hi is not None else "")
    pm_a, pm_f = finite_range(r.pm_adj) or {}, finite_range(r.pm_fix) or {}
    at_td = [*base, delay_override(r.td)]

    def judged(run) -> list[str]:
        """``duration_s`` of the flight's verdict when the criterion flew it on (undecided at
        its own end): the length at which ``fly --json`` gives the same verdict."""
        v = run.verdict
        if v is None or v.judged_s <= run.status.get("t_end_s", 0.0) + 1e-6:
            return []
        return [f"duration_s={math.ceil(v.judged_s - 1e-6):g}"]

    ratio_2f = ratio_text(r.dm_adj.tolerated_delay_s, r.dm_fix.tolerated_delay_s, ".2f")
    return {
        "Fig 2": ((f"at the flight's α₀ = {a0:.3f}: Γ = 50 φm {r50.pm_deg:.1f}°, TDM "
                   f"{r50.tdm_s:.3f} s; Γ = 700 φm {r700.pm_deg:.1f}°, TDM {r700.tdm_s:.3f} s "
                   f"(×{r50.pm_deg / r700.pm_deg:.1f} and ×{r50.tdm_s / r700.tdm_s:.1f}); "
                   f"Γ = 1000 φm {r1000.pm_deg:.1f}°"),
                  f"gtm-adaptive margins {ADJUSTED} --alpha0 {a0:.3f} --plot fig02.png"),
        "Fig 3": ((f"pitch RMS error {r.g50.rms_dps('q'):.3f} deg/s (Γ = 50) vs "
                   f"{r.g700.rms_dps('q'):.3f} deg/s (Γ = 700); roll {r.g50.rms_dps('p'):.3f} "
                   f"vs {r.g700.rms_dps('p'):.3f}"),
                  command("fly", FIXED, [*base, G50], "--json")),
        "Fig 4": ((f"largest reachable φm {r.limit.pm_deg:.2f}° (Γα₀ → 0, ω_g = "
                   f"{r.limit.wg_rad_s:.3f} rad/s)"),
                  f"gtm-adaptive margins {ADJUSTED}"),
        "Fig 6": ((f"α₀ median {a0:.3f}; Γ from 1000 (first window) to "
                   f"{adj.window_median('gamma'):.1f} (median after it)"),
                  command("fly", ADJUSTED, base, "--json")),
        "Fig 7": ((f"{fmt(pm_a.get('median'), '.2f')}° adjusted (windows after the first: "
                   f"{fmt(pm_a.get('min'), '.2f')}–{fmt(pm_a.get('max'), '.2f')}°), "
                   f"{fmt(pm_f.get('median'), '.2f')}° fixed"),
                  command("fly", FIXED, base, "--json")),
        "Fig 8": ((f"RMS error (deg/s), adjusted vs fixed: pitch {adj.rms_dps('q'):.3f} vs "
                   f"{fix.rms_dps('q'):.3f}, roll {adj.rms_dps('p'):.3f} vs "
                   f"{fix.rms_dps('p'):.3f}, yaw {adj.rms_dps('r'):.3f} vs "
                   f"{fix.rms_dps('r'):.3f}"),
                  command("fly", ADJUSTED, base, "--json")),
        "Fig 9": (f"RMS of du_ad/dt after the damage (rad/s³), adjusted vs fixed: {rough}",
                  command("fly", FIXED, base, "--json")),
        "Fig 10 left": ((f"{fmt(lo_a)} s adjusted (first unstable {fmt(hi_a)} s), {fmt(lo_f)} s "
                         f"fixed (first unstable {fmt(hi_f)} s): ratio {ratio_2f}"),
                        command("delay-margin", ADJUSTED, base, "--json")),
        "Fig 10 right": (f"{r.est_adj:.4f} s adjusted, {r.est_fix:.4f} s fixed",
                         command("delay-margin", FIXED, base, "--json")),
        "Fig 11": ((f"adjusted Γ with {r.td:.3f} s: {r.adj_td.outcome}, tail RMS error "
                    f"{r.adj_td.tail_rms_dps:.3g} deg/s"),
                   command("fly", ADJUSTED, [*at_td, *judged(r.adj_td)], "--json")),
        "Fig 12": ("adjusted: max |u_ad| " + ", ".join(
                       f"{a} {r.adj_td.summary['max_uad'][a]:.3g}" for a in AXES) + " rad/s²",
                   command("fly", ADJUSTED, at_td, "--json")),
        "Fig 13": ((f"adjusted Γ at {r.td:.3f} s: {r.adj_td.outcome}; fixed Γ at {r.td:.3f} s: "
                    f"{r.fix_td.outcome}{fix_hi_text}"),
                   command("fly", FIXED, [*at_td, *judged(r.fix_td)], "--json")),
    }


def _captions(r: PaperFigures) -> dict[str, str]:
    td = r.td
    return {
        "Fig 2": "phase margin and time-delay margin of G* against Γ at the flight's α₀ "
                 f"({r.alpha0:.3f}; the paper's Γ = 1000 marked). Drawn by "
                 "`gtm-adaptive margins --plot`.",
        "Fig 3": "pitch-rate doublet tracking and the roll and yaw responses with fixed Γ = 50 "
                 "and Γ = 700 (damaged aircraft).",
        "Fig 4": "the limit on the target phase margin: the curves of eq 31 meet the unit-gain "
                 "curve of eq 32 only up to "
                 f"{r.limit.pm_deg:.2f}° (paper: {PAPER['pm_limit_deg']:g}°).",
        "Fig 6": f"α₀ of each {r.window_s:g} s window (left) and the adjusted Γ (right).",
        "Fig 7": "estimated pitch phase margin per window, adjusted Γ against fixed Γ = 1000.",
        "Fig 8": "p, q, r against the command and the reference model, adjusted vs fixed Γ.",
        "Fig 9": "u_ad per axis, adjusted vs fixed Γ.",
        "Fig 10": "tolerated added delay (bars; the black line is the first unstable probe) and "
                  "the BLSA estimate; open diamonds are the paper's values.",
        "Fig 11": f"rates with the adjusted case's tolerated delay {td:.3f} s, adjusted and "
                  "fixed Γ = 1000.",
        "Fig 12": f"u_ad with {td:.3f} s added: adjusted Γ (left); fixed Γ = 1000 at its own "
                  "first unstable delay and at that same delay (right, scaled to the first).",
        "Fig 13": f"tracking error with {td:.3f} s added, laid out as Fig 12.",
    }


def write(r: PaperFigures, figures: dict[str, str]) -> dict[str, list[str]]:
    values = _values(r)
    table = ["| paper figure | the paper's value | this project's value | command |",
             "|---|---|---|---|"]
    for fig, subject, paper in FIGURES:
        ours, cmd = values[fig]
        table.append(f"| {cell(f'{fig} ({subject})')} | {cell(paper)} | {cell(ours)} | "
                     f"`{cell(cmd)}` |")
    table.append("")
    shown = ["## Figures", ""]
    captions = _captions(r)
    for fig in sorted(captions, key=lambda f: int(f.split()[1])):
        name = figures.get(fig)
        if name:
            shown += [f"**{fig}**: {captions[fig]}", "", f"![{fig}]({name})", ""]
    return {"summary": table, "figures": shown}


STUDY = Study(key="paper", title="the paper's figures", run=run, draw=draw, write=write)
