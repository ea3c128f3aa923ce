"""The summary of a flight, computed from its data (the same for a live flight and a replay)."""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive import outcome, stats
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC, MEASURED, FlightData

SURFACES = ("aileron_left_rad", "aileron_right_rad", "spoiler_left_rad", "spoiler_right_rad",
            "elevator_rad", "stabilizer_rad", "rudder_rad")


def flown(scenario) -> dict:
    """What was flown, for a summary: the scenario's name, adaptive law and damage."""
    d = scenario.damage
    return {"scenario": scenario.name, "law": scenario.adaptation.law,
            "adaptation": scenario.adaptation.mode,
            "damage": ({"case": d.case, "severity": d.severity, "time_s": d.time_s}
                       if d.enabled else None)}


def tuner_figures(data: FlightData) -> dict:
    """Per tuned axis, what the tuner measured and chose (paper Fig 6): ``windows``,
    ``alpha0_first`` and ``alpha0_median`` (the window mean of ``beta' beta``: the first window
    and the median of those after it), ``gamma_first`` (the gain the first window flew),
    ``gamma_next`` (the gain it set for the second) and ``gamma_median`` (the median gain
    of the windows after the first)."""
    out = {}
    for axis, rows in data.windows.items():
        if not rows:
            continue
        first = rows[0][1]
        later = [r for _, r in rows[1:]]
        out[axis] = {
            "windows": len(rows),
            "alpha0_first": float(first["alpha0"]),
            "alpha0_median": stats.finite_median([r["alpha0"] for r in later]) if later
            else math.nan,
            "gamma_first": float(first["gamma"]),
            # the gain the first window set; a log read back has it as the second's gain
            "gamma_next": float(first.get("gamma_next", rows[1][1]["gamma"] if len(rows) > 1
                                          else math.nan)),
            "gamma_median": stats.finite_median([r["gamma"] for r in later]) if later
            else math.nan,
        }
    return out


def duad_rms(data: FlightData, axis: str, dt: float, after_s: float) -> float:
    """RMS of d(u_ad)/dt (rad/s^3) after ``after_s``: how much the adaptive signal oscillates
    (paper Fig 9); nan when no step is after it."""
    t = data.times()
    u = data.column(FCC, f"uad_{axis}_rad_s2")
    keep = t[1:] > after_s
    return stats.rms((np.diff(u) / dt)[keep]) if keep.any() and dt > 0 else math.nan


#: Seconds after the damage from which the RMS of du_ad/dt is taken (the damage's own step
#: left out), or from the start without damage.
DUAD_AFTER_DAMAGE_S = 0.5


def verdict_of(data: FlightData, status: dict, dt: float, disturbed: bool) -> dict:
    """The stability criterion's verdict on this flight at its end (:func:`outcome.judge`),
    as ``kind``, ``stable`` and ``reason``; in disturbed air the criterion needs the same
    seed's flight without added delay, which one flight does not have: not judged."""
    if disturbed:
        return {"kind": "not judged", "stable": None,
                "reason": "disturbed air: the criterion compares with the same seed's flight "
                          "without added delay; `gtm-adaptive delay-margin` flies and judges "
                          "both"}
    kind = status.get("status", "")
    if kind != "departed" and (dt <= 0 or data.n < max(1, round(outcome.WINDOW_S / dt))):
        length = max(data.n - 1, 0) * max(dt, 0.0)
        return {"kind": "undecided", "stable": False,
                "reason": f"a flight of {length:.1f} s is too short to judge (at least "
                          f"{2 * outcome.MIN_TAIL_S:g} s)", "growth_per_s": math.nan,
                "judged_s": length}
    v = outcome.judge(data, kind, dt, reason=status.get("reason", ""))
    reason = v.reason
    if v.kind == "undecided":
        reason += (f" (delay-margin flies an undecided flight on, up to {outcome.CAP_S:g} s; "
                   "a longer duration_s decides it here)")
    return {"kind": v.kind, "stable": v.stable, "reason": reason,
            "growth_per_s": v.growth_per_s, "judged_s": v.judged_s}


def summarize(data: FlightData, status: dict, delta_max_rad=None, dt: float | None = None,
              scenario=None, disturbed: bool | None = None) -> dict:
    """Flight summary as one JSON-able dict.

    Parameters
    ----------
    data : FlightData
        The flight's rows (only the complete rows count).
    status : dict
        ``{"status", "t_end_s", "reason", "steps"}``.
    delta_max_rad : array_like, shape (3,), optional
        Command limits; with it, the time each axis' command spent at its limit is reported.
    dt : float, optional
        Step, for the saturated time (default: from the time column).
    scenario : Scenario, optional
        The scenario flown; with it the summary names it, its law and its damage (``flown``),
        and has ``tuner`` (:func:`tuner_figures`) and ``rms_duad_dt`` (per axis, rad/s^3, from
        :data:`DUAD_AFTER_DAMAGE_S` after the damage: :func:`duad_rms`).
    disturbed : bool, optional
        Whether the flight flew in disturbed air (:func:`gtm_adaptive.scenario.is_disturbed`);
        given, the summary has ``verdict`` (:func:`verdict_of`).

    Returns
    -------
    dict
        ``status``, ``reason``, ``duration_s`` (simulated time flown), ``rms_error_dps`` and
        ``max_error_dps`` (per axis p, q, r), ``max_uad`` (rad/s², per axis), ``max_surface_deg``,
        ``saturated_s`` (per axis), ``gamma_final`` (per axis), and for tuned axes
        ``pm_estimate_deg`` / ``tdm_estimate_s`` (min, median, max over the windows after the
        first); with ``scenario``, ``flown`` (:func:`flown`). A flight whose FCC read something
        else than the truth (its instruments, added noise: the ``/measured`` channel) also has
        ``rms_true_error_dps``, the RMS of the reference less the true rate (the tracking error
        of ``rms_error_dps`` is the FCC's own, against what it measured).
    """
    n = data.n
    t = data.times()
    if dt is None:
        dt = float(t[1] - t[0]) if n > 1 else 0.0
    deg = math.degrees
    out: dict = {
        "status": status.get("status", "unknown"),
        "reason": status.get("reason", ""),
        "duration_s": float(t[-1]) if n else 0.0,
        "steps": n,
    }
    rms, mx, uad, gam = {}, {}, {}, {}
    for j, a in enumerate(AXES):
        e = data.column(FCC, f"err_{a}_rad_s")
        rms[a] = deg(stats.rms(e)) if n else 0.0
        mx[a] = deg(float(np.max(np.abs(e)))) if n else 0.0
        uad[a] = float(np.max(np.abs(data.column(FCC, f"uad_{a}_rad_s2")))) if n else 0.0
        g = data.column(ADAPTIVE, f"gamma_{a}")
        gam[a] = float(g[-1]) if n else 0.0
    out.update(rms_error_dps=rms, max_error_dps=mx, max_uad=uad, gamma_final=gam)
    if data.has(MEASURED):
        out["rms_true_error_dps"] = {
            a: deg(stats.rms(data.column(FCC, f"ref_{a}_rad_s")
                             - data.column(AIRCRAFT, f"{a}_rad_s"))) if n else 0.0
            for a in AXES}
    out["max_surface_deg"] = {
        s.removesuffix("_rad"): deg(float(np.max(np.abs(data.column(AIRCRAFT, s))))) if n else 0.0
        for s in SURFACES
    }
    if delta_max_rad is not None and n:
        lim = np.asarray(delta_max_rad, dtype=float)
        cmd = data.arrays[FCC.topic][:n, FCC.index("delta_a_cmd_rad"):FCC.index("delta_r_cmd_rad") + 1]
        at_limit = np.abs(cmd) >= lim * (1 - 1e-9)
        out["saturated_s"] = {a: float(at_limit[:, j].sum() * dt) for j, a in enumerate(AXES)}
    pm, tdm = {}, {}
    for axis, rows in data.windows.items():
        later = rows[1:]
        pm[axis] = stats.finite_range([r["pm_est_deg"] for _, r in later])
        tdm[axis] = stats.finite_range([r["tdm_est_s"] for _, r in later])
    if pm:
        out["pm_estimate_deg"] = pm
        out["tdm_estimate_s"] = tdm
    if scenario is not None:
        out["flown"] = flown(scenario)
        if data.windows:
            out["tuner"] = tuner_figures(data)
        d = scenario.damage
        after = d.time_s + DUAD_AFTER_DAMAGE_S if d.enabled else 0.0
        out["rms_duad_dt"] = {a: duad_rms(data, a, dt, after) for a in AXES}
    if disturbed is not None:
        out["verdict"] = verdict_of(data, status, dt, disturbed)
    return out


def format_summary(s: dict, name: str = "") -> str:
    """Readable table of :func:`summarize`'s result."""
    lines = []
    head = f"flight {name}: " if name else "flight: "
    status = s["status"] + (f" ({s['reason']})" if s.get("reason") else "")
    lines.append(f"{head}{status} after {s['duration_s']:.2f} s simulated")
    if "flown" in s:
        f = s["flown"]
        dmg = f["damage"]
        damage = (f"damage {dmg['case']} at {dmg['time_s']:g} s, severity {dmg['severity']:g}"
                  if dmg else "no damage")
        law = ("no adaptation (baseline controller alone)" if f["adaptation"] == "off"
               else f"law {f['law']} ({f['adaptation']})")
        lines.append(f"{law}, {damage}")
    lines.append(f"{'axis':<6}{'rms err':>10}{'max err':>10}{'max|u_ad|':>11}{'Gamma end':>11}"
                 + (f"{'saturated':>11}" if "saturated_s" in s else ""))
    lines.append(f"{'':<6}{'deg/s':>10}{'deg/s':>10}{'rad/s2':>11}{'':>11}"
                 + (f"{'s':>11}" if "saturated_s" in s else ""))
    for a in AXES:
        row = (f"{a:<6}{s['rms_error_dps'][a]:>10.3f}{s['max_error_dps'][a]:>10.3f}"
               f"{s['max_uad'][a]:>11.4f}{s['gamma_final'][a]:>11.1f}")
        if "saturated_s" in s:
            row += f"{s['saturated_s'][a]:>11.2f}"
        lines.append(row)
    surf = ", ".join(f"{k} {v:.1f}" for k, v in s["max_surface_deg"].items())
    lines.append(f"peak surface deflections (deg): {surf}")
    for axis, st in s.get("pm_estimate_deg", {}).items():
        td = s["tdm_estimate_s"][axis]
        if st:
            lines.append(
                f"BLSA estimate, {axis} axis (windows after the first): phase margin "
                f"{st['min']:.1f} / {st['median']:.1f} / {st['max']:.1f} deg (min/median/max), "
                f"time-delay margin {td['min']:.3f} / {td['median']:.3f} / {td['max']:.3f} s")
    for axis, t in s.get("tuner", {}).items():
        lines.append(f"tuner, {axis} axis: alpha0 {t['alpha0_first']:.3f} (first window), "
                     f"{t['alpha0_median']:.3f} (median after); Gamma {t['gamma_first']:.1f} "
                     f"(first window) -> {t['gamma_next']:.1f} (next), {t['gamma_median']:.1f} "
                     f"(median after), {t['windows']} windows")
    if "rms_duad_dt" in s:
        when = "after the damage" if (s.get("flown") or {}).get("damage") else "over the flight"
        lines.append(f"RMS du_ad/dt {when} (rad/s3): " + ", ".join(
            f"{a} {v:.3g}" for a, v in s["rms_duad_dt"].items()))
    if "verdict" in s:
        v = s["verdict"]
        said = v["reason"] if v["reason"].startswith(v["kind"]) else f"{v['kind']}: {v['reason']}"
        lines.append(f"stability criterion: {said}")
    return "\n".join(lines)
