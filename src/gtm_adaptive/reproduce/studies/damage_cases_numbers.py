"""What the damage-case section says (:mod:`gtm_adaptive.reproduce.studies.damage_cases`), as
numbers and names: each case's linear model and flights, and which cases and flights fall on
which side of each comparison. The template ``reproduce/templates/damage_cases.md`` words them
(:mod:`gtm_adaptive.reproduce.prose`): why each flight ended as it did, the tables, the
findings."""

from __future__ import annotations

import math

from gtm_adaptive.flightdata import AXES
from gtm_adaptive.margins import AXIS_NAMES
from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, estimate_standing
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
    yaw_doublet_override,
)


def flown(f: Flown) -> dict:
    """One flight's numbers (without its data), its search's bracket and where the BLSA
    estimate stands against it."""
    return {"outcome": f.outcome, "status": f.status, "reason": f.reason,
            "departed": f.status == "departed", "t_end_s": f.t_end_s, "rms": dict(f.rms_dps),
            "pm_est_deg": f.pm_est_deg, "tdm_est_s": f.tdm_est_s,
            "has_estimate": math.isfinite(f.pm_est_deg), "peak_cmd_deg": dict(f.peak_cmd_deg),
            "saturations": {a: {"surface": s.surface, "first_s": s.first_s,
                                "total_s": s.total_s} for a, s in f.saturations.items()},
            "wnorm_end": dict(f.wnorm_end), "peak_beta_deg": f.peak_beta_deg,
            "bracket": None if f.bracket is None else [f.bracket[0], f.bracket[1]],
            "tolerated_s": f.tolerated_s,
            "standing": None if f.bracket is None else estimate_standing(f.tdm_est_s, f.bracket)}


def authority(a: Authority) -> dict:
    """A case's linear model against the undamaged one, and the axes it weakened or left
    without control."""
    return {"error": a.error, "effectiveness": dict(a.effectiveness), "m_alpha": a.m_alpha,
            "n_beta": a.n_beta, "m_alpha_nominal": a.m_alpha_nominal,
            "n_beta_nominal": a.n_beta_nominal,
            "cross": None if a.cross is None else dict(zip(
                ("axis", "surface_axis", "damaged", "undamaged"), a.cross)),
            "aileron_per_yaw": a.aileron_per_yaw, "trim_deg": list(a.trim_deg),
            "without_control": a.without_control(), "reduced": a.reduced()}


def _limit(reason: str) -> str:
    """The kind of limit a departure reason names (its first word: ``sideslip``, ``bank`` …)."""
    return reason.split(" ")[0] if reason else "unknown"


def _departure(c: CaseResult) -> dict:
    """A case that departs: under which controllers and when, the limits, and the facts the
    bullet on it rests on."""
    gone = [(ctl, c.doublet[ctl.key]) for ctl in CONTROLLERS
            if c.doublet[ctl.key].status == "departed"]
    base = c.doublet["none"]
    adaptive = [f for ctl, f in gone if ctl.key != "none"]
    sat = [f.saturations["r"].first_s for _, f in gone if "r" in f.saturations]
    sooner = bool(base.status == "departed" and adaptive
                  and all(f.t_end_s < base.t_end_s for f in adaptive))
    return {"case": c.case, "every": len(gone) == len(CONTROLLERS),
            "gone": [{"label": ctl.label, "t_end_s": f.t_end_s} for ctl, f in gone],
            "limits": sorted({_limit(f.reason) for _, f in gone}),
            "authority": authority(c.authority),
            "rudder_limit_s": [min(sat), max(sat)] if sat else None,
            "sooner": sooner,
            "larger_roll": sooner and all(f.rms_dps["p"] > base.rms_dps["p"] for f in adaptive),
            "adaptive_roll": [f.rms_dps["p"] for f in adaptive], "base_roll": base.rms_dps["p"]}


def _flying(r: DamageCases, flying: list[CaseResult]) -> dict | None:
    """The cases that fly under every controller: the axis each disturbs most, the tolerated
    delays and the metrics-driven estimate against them."""
    if not flying:
        return None
    ref = r.reference
    worst = []
    for c in flying:
        none = c.doublet["none"]
        axis = max(AXES, key=lambda x: none.rms_dps[x])
        worst.append({"case": c.case, "axis": axis,
                      **{k: c.doublet[k].rms_dps[axis] for k in ("none", "fixed", "adjusted")}})
    adj = [c.doublet["adjusted"] for c in flying]
    fix = [c.doublet["fixed"] for c in flying]
    return {
        "count": len(flying), "worst": worst,
        "tolerated": [{"label": ctl.label,
                       "delays": [c.doublet[ctl.key].tolerated_s for c in flying],
                       "undamaged": None if ref is None else ref.doublet[ctl.key].tolerated_s}
                      for ctl in CONTROLLERS],
        "more": sum(a.tolerated_s > f.tolerated_s for a, f in zip(adj, fix)),
        "ratios": [a.tolerated_s / f.tolerated_s for a, f in zip(adj, fix) if f.tolerated_s > 0],
        "estimates": [a.tdm_est_s for a in adj], "tolerated_adjusted": [a.tolerated_s for a in adj],
        "above": [c.case for c, a in zip(flying, adj)
                  if estimate_standing(a.tdm_est_s, a.bracket) == "above"]}


def _yaw_findings(r: DamageCases) -> list[dict]:
    """The cases without yaw control under the yaw doublet, beside the undamaged aircraft."""
    ref = r.reference
    if ref is None:
        return []
    out = []
    for c in r.cases:
        if c.case == UNDAMAGED or "r" not in c.authority.without_control():
            continue
        adaptive = []
        for ctl in CONTROLLERS[1:]:
            f, f0 = c.yaw[ctl.key], ref.yaw[ctl.key]
            sat = f.saturations.get("r")
            adaptive.append({"label": ctl.label, "peak_r": f.peak_cmd_deg["r"],
                             "limit_s": None if sat is None else sat.total_s,
                             "wnorm_r": f.wnorm_end["r"], "undamaged_wnorm_r": f0.wnorm_end["r"]})
        out.append({
            "case": c.case, "effectiveness_r": c.authority.effectiveness["r"],
            "rms_r": c.yaw["none"].rms_dps["r"], "undamaged_rms_r": ref.yaw["none"].rms_dps["r"],
            "flies": all(f.status != "departed" for f in c.yaw.values()),
            "n_beta": c.authority.n_beta,
            "peak_beta_deg": max(f.peak_beta_deg for f in c.yaw.values()),
            "undamaged_peak_beta_deg": max(f.peak_beta_deg for f in ref.yaw.values()),
            "peak_r": c.yaw["none"].peak_cmd_deg["r"],
            "undamaged_peak_r": ref.yaw["none"].peak_cmd_deg["r"], "adaptive": adaptive,
            "grown": all(a["wnorm_r"] > 10 * a["undamaged_wnorm_r"] for a in adaptive)})
    return out


def numbers(r: DamageCases) -> dict:
    """Everything the section says, as plain numbers, names, lists and dicts."""
    damaged = [c for c in r.cases if c.case != UNDAMAGED]
    flying = [c for c in damaged if all(f.status != "departed" for f in c.doublet.values())]
    cases = [{"case": c.case, "title": c.title, "undamaged": c.case == UNDAMAGED,
              "authority": authority(c.authority),
              "doublet": {k: flown(f) for k, f in c.doublet.items()},
              "yaw": {k: flown(f) for k, f in c.yaw.items()}} for c in r.cases]
    return {
        "base": list(r.base), "paths": {"none": NO_ADAPTATION, "fixed": FIXED,
                                        "adjusted": ADJUSTED},
        "axes": list(AXES), "axis_names": dict(AXIS_NAMES), "surfaces": dict(SURFACE_OF_AXIS),
        "controllers": [{"key": c.key, "label": c.label} for c in CONTROLLERS],
        "cases": cases, "reference": next((c for c in cases if c["undamaged"]), None),
        "departures": [_departure(c) for c in damaged
                       if any(f.status == "departed" for f in c.doublet.values())],
        "flying": _flying(r, flying),
        "yaw_doublet": dict(YAW_DOUBLET), "yaw_override": yaw_doublet_override(),
        "yaw_findings": _yaw_findings(r)}
