"""The prose of the damage-case study (:mod:`gtm_adaptive.reproduce.studies.damage_cases`): why
each flight ended as it did, from its data, the section's tables and its findings, written from
the study's numbers."""

from __future__ import annotations

import math
from collections.abc import Sequence

from gtm_adaptive.flightdata import AXES
from gtm_adaptive.margins import AXIS_NAMES
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    estimate_standing,
)
from gtm_adaptive.reproduce.studies.damage_cases import (
    CONTROLLERS,
    NO_ADAPTATION,
    SURFACE_OF_AXIS,
    UNDAMAGED,
    YAW_DOUBLET,
    Authority,
    CaseResult,
    DamageCases,
    Flown,
    _pct,
    yaw_doublet_override,
)
from gtm_adaptive.reproduce.text import fmt, ratio_text

# ---------------------------------------------------------------------------------------------
# The explanation of a flight, from its data


def why(f: Flown, auth: Authority, ref: Flown | None = None) -> str:
    """Why a flight ended as it did, from its data: the limit it crossed and when, the surfaces
    whose command saturated (from when, for how long), and for each axis the case weakened
    (:data:`REDUCED`) or left without control (:data:`NO_AUTHORITY`) what the FCC asked of its
    surface, beside the same controller's undamaged flight ``ref``. An en dash when there is
    nothing to say."""
    parts = []
    if f.status == "departed":
        parts.append(f"{f.reason} at {f.t_end_s:.1f} s")
    for axis in AXES:
        s = f.saturations.get(axis)
        if s is not None:
            parts.append(f"{s.surface} command at its limit ({f.peak_cmd_deg[axis]:.0f}°) from "
                         f"{s.first_s:.1f} s, {s.total_s:.2f} s in all")
    lost = auth.without_control()
    for axis in auth.reduced():
        surface = SURFACE_OF_AXIS[axis]
        head = (f"no {AXIS_NAMES[axis]} control left ({surface} "
                f"{_pct(auth.effectiveness[axis])} % effective)" if axis in lost else
                f"{AXIS_NAMES[axis]} control {_pct(auth.effectiveness[axis])} %")
        parts.append(f"{head}: {surface} commanded up to {f.peak_cmd_deg[axis]:.1f}°"
                     + (f" (undamaged {ref.peak_cmd_deg[axis]:.1f}°)" if ref is not None else ""))
    return "; ".join(parts) if parts else "–"


def _num(v: float, spec: str) -> str:
    """``v`` with ``spec``, a value that rounds to zero without its sign."""
    text = f"{v:{spec}}"
    return f"{0.0:{spec}}" if float(text) == 0.0 else text


def _span(values: Sequence[float], spec: str = ".3f") -> str:
    """``lo–hi`` of ``values``, or the one value when they are all the same at ``spec``."""
    lo, hi = f"{min(values):{spec}}", f"{max(values):{spec}}"
    return lo if lo == hi else f"{lo}–{hi}"


def _limit(reason: str) -> str:
    """The kind of limit a departure reason names (its first word: ``sideslip``, ``bank`` …)."""
    return reason.split(" ")[0] if reason else "unknown"


def _delay_text(f: Flown) -> str:
    lo, hi = f.bracket
    if lo is None:
        return "0 (unstable without delay)"
    return f"{lo:.3f}" + (f" (first unstable {hi:.3f})" if hi is not None else " (or more)")


def _authority_text(a: Authority) -> str:
    if a.error:
        return f"no trim: {a.error}"
    return " / ".join(_pct(a.effectiveness[x]) for x in AXES)


def _cross_text(a: Authority) -> str:
    if a.cross is None:
        return "–"
    axis, surf_axis, d, n = a.cross
    return (f"{AXIS_NAMES[axis]} accel. per rad of {SURFACE_OF_AXIS[surf_axis]}: "
            f"{_num(d, '+.2f')} (undamaged {_num(n, '+.2f')})")


def _rms_text(f: Flown) -> str:
    return " / ".join(f"{f.rms_dps[a]:.3f}" for a in AXES)


def write(r: DamageCases, figures) -> dict[str, list[str]]:
    base = " ".join(f"--set {b}" for b in r.base)
    L = ["### The FCC against every damage case", "",
         ("The aircraft carries the six damage cases of NASA's GTM simulation; the paper flew "
          "one, the wing tip. The same FCC flies each, damage at 2 s and the pitch doublet, with "
          "no adaptation, the fixed Γ = 1000 and the metrics-driven Γ: `gtm-adaptive fly "
          "SCENARIO --set damage.case=CASE --json` and `gtm-adaptive delay-margin SCENARIO --set "
          "damage.case=CASE` with SCENARIO `" + NO_ADAPTATION + "`, `" + FIXED + "` or `"
          + ADJUSTED + "` (the undamaged row: `--set damage.enabled=false`"
          + (f"; every command also needs {base} for the quick run's numbers" if base else "")
          + "). The inversion keeps the undamaged model on every case."), "",
         ("What each case leaves of the aircraft, from its linear rate model (eq 19) at its "
          "own trim (`gtm-adaptive linearize --damage CASE`):"),
         "",
         ("| case | control effectiveness roll / pitch / yaw (% of undamaged) | trim command "
          "aileron / elevator / rudder (°) | M_α pitch stiffness (1/s²) | N_β directional "
          "stability (1/s²) | the cross term of B that changed most (1/s²) |"),
         "|---|---|---|---|---|---|"]
    for c in r.cases:
        a = c.authority
        if a.error:
            L.append(f"| {c.case}: {c.title} | no trim: {a.error} | – | – | – | – |")
            continue
        undamaged = c.case == UNDAMAGED
        trim = " / ".join(_num(v, ".1f") for v in a.trim_deg)
        m_a = fmt(a.m_alpha, "+.2f") + ("" if undamaged else
                                        f" (undamaged {fmt(a.m_alpha_nominal, '+.2f')})")
        n_b = fmt(a.n_beta, "+.2f") + ("" if undamaged else
                                       f" (undamaged {fmt(a.n_beta_nominal, '+.2f')})")
        L.append(f"| {c.case if undamaged else c.case + ': ' + c.title} | "
                 f"{_authority_text(a)} | {trim} | {m_a} | {n_b} | "
                 f"{'–' if undamaged else _cross_text(a)} |")
    L += ["", ("Each derivative is local, at the case's own trim: the roll spoilers deflect on "
               "the down-going wing only, so a case that trims with a roll command (the trim "
               "column) has its roll derivative taken where one spoiler is already out. "
               "N_β > 0 turns the nose into the sideslip (weathercock stability); with N_β < 0 "
               "a sideslip grows by itself. A yaw effectiveness of 0 % is an axis without "
               "control: the FCC's rudder command still moves the surface, which acts on "
               "nothing."), "",
          "The pitch doublet, each case and controller:", "",
          ("| case | controller | flight | RMS error roll / pitch / yaw (deg/s) | BLSA φm / TDM "
           "estimate | tolerated delay (s) | why, from the flight |"),
          "|---|---|---|---|---|---|---|"]
    ref = r.reference
    for c in r.cases:
        for ctl in CONTROLLERS:
            f = c.doublet[ctl.key]
            est = (f"{fmt(f.pm_est_deg, '.1f')}° / {fmt(f.tdm_est_s, '.3f')} s"
                   if math.isfinite(f.pm_est_deg) else "–")
            f0 = ref.doublet[ctl.key] if ref is not None and c is not ref else None
            L.append(f"| {c.case} | {ctl.label} | {f.outcome} | {_rms_text(f)} | {est} | "
                     f"{_delay_text(f)} | {why(f, c.authority, f0)} |")
    L += ["", *findings(r), ""]
    L += yaw_section(r)
    if "damage cases delay" in figures:
        L += [f"![damage cases delay]({figures['damage cases delay']})", ""]
    for c in r.cases:
        key = f"damage case {c.case}"
        if key in figures:
            L += [f"![{key}]({figures[key]})", ""]
    if "damage cases yaw" in figures:
        L += [f"![damage cases yaw]({figures['damage cases yaw']})", ""]
    return {"beyond": L}


def yaw_section(r: DamageCases) -> list[str]:
    """The table of the yaw-doublet flights and what they show."""
    d = YAW_DOUBLET
    L = [(f"The pitch doublet asks little of the rudder. The same flights with a yaw-rate doublet "
          f"added (±{d['amplitude_deg_s']:g} deg/s from {d['start_s']:g} s, "
          f"{d['half_period_s']:g} s each way: `--set '{yaw_doublet_override()}'`):"), "",
         ("| case | controller | flight | RMS error yaw (deg/s), × undamaged | RMS error roll "
          "(deg/s) | peak rudder command (°) | rudder at its limit (s) | "
          "‖W‖ yaw at the end |"),
         "|---|---|---|---|---|---|---|---|"]
    ref = r.reference
    for c in r.cases:
        for ctl in CONTROLLERS:
            f = c.yaw[ctl.key]
            times = ("" if ref is None or c.case == UNDAMAGED else
                     f", ×{ratio_text(f.rms_dps['r'], ref.yaw[ctl.key].rms_dps['r'], '.0f')}")
            sat = f.saturations.get("r")
            w = f.wnorm_end["r"]
            L.append(f"| {c.case} | {ctl.label} | {f.outcome} | {f.rms_dps['r']:.3f}{times} | "
                     f"{f.rms_dps['p']:.3f} | {f.peak_cmd_deg['r']:.1f} | "
                     f"{sat.total_s if sat else 0.0:.2f} | "
                     f"{fmt(w, '.3g') if ctl.key != 'none' else '–'} |")
    L += ["", *yaw_findings(r), ""]
    return L


# ---------------------------------------------------------------------------------------------
# Findings: sentences built from the numbers


def _list(items: Sequence[str]) -> str:
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def _departures(c: CaseResult) -> str:
    """One bullet on a case that departs: under which controllers and when, the limit, and what
    its linear model and its flights say of why."""
    a = c.authority
    gone = [(ctl, c.doublet[ctl.key]) for ctl in CONTROLLERS
            if c.doublet[ctl.key].status == "departed"]
    whom = "every controller" if len(gone) == len(CONTROLLERS) else _list(
        ctl.label for ctl, _ in gone)
    s = (f"- **{c.case}** departs under {whom} ("
         + _list(f"{ctl.label} at {f.t_end_s:.1f} s" for ctl, f in gone) + ", on the "
         + _list(sorted({_limit(f.reason) for _, f in gone})) + " limit).")
    if a.error:
        return s
    lost = a.without_control()
    s += f" Its N_β is {a.n_beta:+.2f} 1/s² (undamaged {a.n_beta_nominal:+.2f})"
    if lost:
        s += (" and it has no " + _list(AXIS_NAMES[x] for x in lost) + " control ("
              + _list(f"{SURFACE_OF_AXIS[x]} {_pct(a.effectiveness[x])} % effective"
                      for x in lost) + ")")
    s += "."
    if a.n_beta < 0 and "r" in lost:
        s += " The sideslip grows by itself and no surface is left to stop it"
        sat = [f.saturations["r"] for _, f in gone if "r" in f.saturations]
        if sat:
            s += (": the FCC's rudder command reaches its limit at "
                  f"{min(x.first_s for x in sat):.1f}–{max(x.first_s for x in sat):.1f} s, "
                  "on a rudder that acts on nothing")
        s += ". Adaptation acts through the same surfaces and cannot hold it"
        base = c.doublet["none"]
        adaptive = [f for ctl, f in gone if ctl.key != "none"]
        if base.status == "departed" and adaptive and all(
                f.t_end_s < base.t_end_s for f in adaptive):
            s += "; with it the aircraft departs sooner"
            if all(f.rms_dps["p"] > base.rms_dps["p"] for f in adaptive):
                s += (", with a larger roll error (RMS "
                      + _list(f"{f.rms_dps['p']:.2f}" for f in adaptive)
                      + f" deg/s against {base.rms_dps['p']:.2f})")
            s += (f". The undamaged inversion sends part of every yaw demand to the aileron "
                  f"({a.aileron_per_yaw:+.3f} rad per rad/s², there to cancel the roll of the "
                  "rudder it no longer has), and the adaptive yaw signal grows with the yaw "
                  "error")
        s += "."
    return s


def findings(r: DamageCases) -> list[str]:
    """What the pitch-doublet table shows, one bullet per observation, every number from it."""
    damaged = [c for c in r.cases if c.case != UNDAMAGED]
    L = [_departures(c) for c in damaged
         if any(f.status == "departed" for f in c.doublet.values())]
    flying = [c for c in damaged if all(f.status != "departed" for f in c.doublet.values())]
    if not flying:
        return L
    parts = []
    for c in flying:
        none = c.doublet["none"]
        worst = max(AXES, key=lambda x: none.rms_dps[x])
        parts.append(f"{c.case} {AXIS_NAMES[worst]} {none.rms_dps[worst]:.3f} → "
                     f"{c.doublet['fixed'].rms_dps[worst]:.3f} / "
                     f"{c.doublet['adjusted'].rms_dps[worst]:.3f}")
    L.append("- The cases that fly: the RMS error of the axis each case disturbs most, no "
             "adaptation → fixed Γ / metrics-driven Γ (deg/s): " + "; ".join(parts) + ".")
    ref = r.reference
    tol_text = []
    for ctl in CONTROLLERS:
        t = _span([c.doublet[ctl.key].tolerated_s for c in flying])
        tol_text.append(f"{ctl.label} {t} s" + (
            f" (undamaged {ref.doublet[ctl.key].tolerated_s:.3f} s)" if ref is not None else ""))
    L.append("- Tolerated delay on the cases that fly: " + "; ".join(tol_text) + ".")
    adj = [c.doublet["adjusted"] for c in flying]
    fix = [c.doublet["fixed"] for c in flying]
    more = sum(a.tolerated_s > f.tolerated_s for a, f in zip(adj, fix))
    ratios = [a.tolerated_s / f.tolerated_s for a, f in zip(adj, fix) if f.tolerated_s > 0]
    est = [a.tdm_est_s for a in adj]
    tol = [a.tolerated_s for a in adj]
    s = (f"- The metrics-driven Γ tolerates more delay than the fixed Γ on {more} of these "
         f"{len(flying)} cases")
    if ratios:
        s += f" (ratio {_span(ratios, '.1f')})"
    s += (f". Its BLSA estimate is {_span(est)} s on every one of them and the tolerated delay "
          f"{_span(tol)} s: the estimate analyses the ideal loop G*, which does not know the "
          "case.")
    above = [c.case for c, a in zip(flying, adj)
             if estimate_standing(a.tdm_est_s, a.bracket) == "above"]
    if above:
        s += " It is at or above the first unstable delay (not conservative) on " \
            + _list(above) + "."
    L.append(s)
    return L


def yaw_findings(r: DamageCases) -> list[str]:
    """What the yaw-doublet table shows for the cases without yaw control."""
    ref = r.reference
    if ref is None:
        return []
    L = []
    for c in r.cases:
        if c.case == UNDAMAGED or "r" not in c.authority.without_control():
            continue
        none = c.yaw["none"]
        s = (f"- **{c.case}** (yaw control {_pct(c.authority.effectiveness['r'])} %): the "
             f"yaw error is {ratio_text(none.rms_dps['r'], ref.yaw['none'].rms_dps['r'], '.0f')}"
             "× the undamaged aircraft's without adaptation")
        if all(f.status != "departed" for f in c.yaw.values()):
            beta = max(f.peak_beta_deg for f in c.yaw.values())
            beta0 = max(f.peak_beta_deg for f in ref.yaw.values())
            s += (f", and the aircraft still flies: with N_β = {c.authority.n_beta:+.2f} 1/s² "
                  f"its sideslip stays within {beta:.2g}° (undamaged, which yaws: {beta0:.2g}°) "
                  "while the yaw rate does not follow")
        s += (f". The FCC asks for up to {none.peak_cmd_deg['r']:.1f}° of rudder without "
              f"adaptation (undamaged {ref.yaw['none'].peak_cmd_deg['r']:.1f}°)")
        grown = True
        for ctl in CONTROLLERS[1:]:
            f, f0 = c.yaw[ctl.key], ref.yaw[ctl.key]
            sat = f.saturations.get("r")
            s += (f"; {ctl.label}: {f.peak_cmd_deg['r']:.1f}°"
                  + (f", at the limit for {sat.total_s:.1f} s" if sat else "")
                  + f", yaw ‖W‖ {f.wnorm_end['r']:.3g} at the end (undamaged "
                  f"{f0.wnorm_end['r']:.3g})")
            grown = grown and f.wnorm_end["r"] > 10 * f0.wnorm_end["r"]
        s += "."
        if grown:
            s += (" The adaptive law integrates a yaw error that no surface can reduce: its yaw "
                  "weights grow and the rudder command winds up toward its limit.")
        L.append(s)
    return L
