"""What the section *The adaptive laws compared* says (:mod:`gtm_adaptive.reproduce.studies.laws`),
as numbers and names: which laws, flights and claims fall on which side of each comparison. The
template ``reproduce/templates/laws.md`` words them (:mod:`gtm_adaptive.reproduce.prose`)."""

from __future__ import annotations

import math

from gtm_adaptive.fcc.laws import DEFAULT_LAW
from gtm_adaptive.flightdata import AXES
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    command,
    estimate_standing,
    tolerated,
)
from gtm_adaptive.reproduce.studies.laws import (
    BASELINE,
    BIAS_ONLY,
    SETUPS,
    STANDINGS,
    STRONGER,
    SURFACES,
    TUNINGS,
    LawStudy,
    Row,
    Setup,
    is_filtered,
)


def _bracket(bracket) -> list:
    return [bracket[0], bracket[1]]


def rate_limits(setup: Setup) -> dict[str, float]:
    """The setup's rate limit of each surface of :data:`SURFACES` (deg/s), from its overrides."""
    out = {}
    for o in setup.overrides:
        key, _, value = o.partition("=")
        name = key.removeprefix("aircraft.").removesuffix("_rate_limit_deg_s")
        if name in SURFACES and key.endswith("_rate_limit_deg_s"):
            out[name] = float(value)
    return out


def row(r: Row, limits: dict[str, float] | None = None) -> dict:
    """One flight and its search: its numbers, and which surfaces reached their rate limit."""
    limits = limits or {}
    return {"label": r.label, "setup": r.setup, "law": r.law, "tuning": r.tuning,
            "stronger": r.keys, "filtered": is_filtered(r.law), "gain": r.gain,
            "bracket": _bracket(r.bracket), "tolerated_s": r.tolerated_s, "est": r.est,
            "est_lagged": r.est_lagged, "standing": r.standing, "rms": dict(r.rms),
            "roughness": dict(r.roughness), "rates": {k: r.rates[k] for k in SURFACES},
            "saturated": {k: k in limits and r.rates[k] >= 0.99 * limits[k] for k in SURFACES},
            "outcome": r.outcome}


def _example(s: LawStudy) -> str | None:
    example = next((r for r in s.rows if r.law != DEFAULT_LAW and r.tuning == "fixed"
                    and r.setup == "paper" and not r.keys), None)
    return None if example is None else command("delay-margin", example.path, example.overrides)


def _conditions(s: LawStudy, law: str) -> list[dict]:
    """Each condition of the high-gain claim that was flown: where (``at`` "paper",
    "transport" or "high", Γ = 10⁴; L1's ``omega_c``; the ``stronger`` key, or ""), the law's bracket
    and MRAC's."""
    out = []
    strong = STRONGER.get(law, "").split(".", 2)[-1]
    mrac = {k: s.row(k, DEFAULT_LAW, "fixed") for k in ("paper", "transport")}

    def cond(at, omega_c, keys, bracket, against):
        return {"at": at, "omega_c": omega_c, "stronger": keys, "bracket": _bracket(bracket),
                "tolerated_s": tolerated(bracket), "mrac": _bracket(against),
                "mrac_s": tolerated(against)}

    for setup in ("paper", "transport"):
        base = s.row(setup, law, "fixed")
        if base is None or mrac[setup] is None:
            continue
        omega_c = base.gain if is_filtered(law) else None
        out.append(cond(setup, omega_c, "", base.bracket, mrac[setup].bracket))
        st = s.row(setup, law, "fixed", strong) if strong else None
        if st is not None:
            out.append(cond(setup, omega_c, strong, st.bracket, mrac[setup].bracket))
    high = s.high.get((DEFAULT_LAW, ""))
    if high is not None:
        if is_filtered(law):
            base = s.row("paper", law, "fixed")
            if base is not None:
                out.append(cond("high", base.gain, "", base.bracket, high))
        else:
            for keys in ("", strong):
                if (law, keys) in s.high:
                    out.append(cond("high", None, keys, s.high[(law, keys)], high))
    return out


def _claims(s: LawStudy) -> dict:
    laws = [{"law": law, "filtered": is_filtered(law), "conditions": conds}
            for law in s.laws if law != DEFAULT_LAW and (conds := _conditions(s, law))]
    est = [r for r in s.rows if not r.keys and math.isfinite(r.est)]
    by = {k: [r for r in est if r.standing == k] for k in STANDINGS}
    off = by["above"] + by["bracket"]
    lagged = {k: [r for r in off if estimate_standing(r.est_lagged, r.bracket) == k]
              for k in STANDINGS}
    rest = lagged["above"]

    def who(rows):
        return [{"law": r.law, "tuning": r.tuning, "setup": r.setup} for r in rows]

    lost = [r for r in rest if r.setup == "paper" and r.tuning == "fixed"
            and not is_filtered(r.law)]
    limited = [r for r in rest if r.setup == "transport"]
    lost_names = {(r.law, r.tuning) for r in lost}
    limited_names = {(r.law, r.tuning) for r in limited}
    other = [r for r in rest
             if (r.law, r.tuning) not in (lost_names if r.setup == "paper" else limited_names)]
    return {"laws": laws, "estimates": len(est),
            "standing": {k: len(v) for k, v in by.items()}, "above": who(by["above"]),
            "off": len(off), "lagged": {k: len(v) for k, v in lagged.items()},
            "lost": who(lost), "limited": who(limited), "other": who(other)}


def _why(s: LawStudy) -> dict | None:
    mrac = s.row("paper", DEFAULT_LAW, "fixed")
    family = [x for x in s.laws if not is_filtered(x) and x in s.bias_only
              and s.row("paper", x, "fixed") is not None]
    mods = [x for x in family if x != DEFAULT_LAW]
    if mrac is None or DEFAULT_LAW not in family or not mods:
        return None
    t0 = {x: tolerated(s.bias_only[x]) for x in family}
    t1 = {x: s.row("paper", x, "fixed").tolerated_s for x in family}
    below = [x for x in mods if t1[x] < t1[DEFAULT_LAW]]
    rows = []
    for law in family:
        p = s.probes.get(law)
        rows.append({"law": law, "bias_only": _bracket(s.bias_only[law]),
                     "bracket": _bracket(s.row("paper", law, "fixed").bracket),
                     "wnorm_max": dict(s.row("paper", law, "fixed").wnorm_max),
                     "probe": None if p is None else {"wnorm_max": dict(p.wnorm_max),
                                                      "outcome": p.outcome,
                                                      "stable": p.stable}})
    out = {"mrac_s": mrac.tolerated_s, "family": family, "mods": mods, "below": below,
           "rows": rows, "t0": t0, "t1": t1,
           "at_least": [x for x in mods if t0[x] >= t0[DEFAULT_LAW]],
           "less": [x for x in mods if t0[x] < t0[DEFAULT_LAW]],
           "both": [x for x in below if t0[x] >= t0[DEFAULT_LAW]],
           "probes": None, "bounds": [[b, _bracket(br)] for b, br in sorted(s.bounds.items())]}
    if DEFAULT_LAW in s.probes:
        pm = s.probes[DEFAULT_LAW]
        probed = [x for x in family if x in s.probes]
        out["probes"] = {
            "probed": probed, "weights": {x: dict(s.probes[x].wnorm_max) for x in probed},
            "settled": [x for x in probed if s.probes[x].stable],
            "small": [x for x in mods if x in s.probes and not s.probes[x].stable
                      and s.probes[x].wnorm_max["q"] < 0.5 * pm.wnorm_max["q"]],
            "base": max(s.row("paper", x, "fixed").wnorm_max["q"] for x in family)}
    return out


def _findings(s: LawStudy) -> dict:
    spans = []
    for setup in SETUPS:
        tuned = [r for r in s.table(setup.key) if r.tuning == "tuned"]
        if len(tuned) > 1:
            spans.append({"setup": setup.key,
                          "least": row(min(tuned, key=lambda r: r.tolerated_s)),
                          "most": row(max(tuned, key=lambda r: r.tolerated_s))})
    tr_fixed = [r for r in s.table("transport") if r.tuning == "fixed" and not r.keys]
    strong = [r for r in s.rows if r.keys and r.setup == "paper"]
    tuned = s.row("paper", DEFAULT_LAW, "tuned")
    elevator = {round(r.rates["elevator"]) for r in s.table("paper")}
    return {
        "spans": spans,
        "transport_fixed": [row(r) for r in tr_fixed],
        "strong": [{**row(r), "base": row(s.row("paper", r.law, "fixed"))} for r in strong],
        "tuned_mrac": None if tuned is None else row(tuned),
        "baseline": ({"path": BASELINE, "bracket": _bracket(s.baseline["bracket"]),
                      "rms": dict(s.baseline["rms"])} if s.baseline else None),
        "gained": [r.label for r in strong
                   if r.tolerated_s > s.row("paper", r.law, "fixed").tolerated_s],
        "l1": [row(r) for r in s.rows if r.law == "l1" and not r.keys],
        "elevator_peak": next(iter(elevator)) if len(elevator) == 1 else None}


def numbers(s: LawStudy) -> dict:
    """Everything the section says, as plain numbers, names, lists and dicts."""
    setups = []
    for setup in SETUPS:
        rows = s.table(setup.key)
        if rows:
            limits = rate_limits(setup)
            setups.append({"key": setup.key, "label": setup.label, "limits": limits,
                           "rows": [row(r, limits) for r in rows]})
    return {
        "laws": list(s.laws), "default_law": DEFAULT_LAW, "axes": list(AXES),
        "surfaces": list(SURFACES), "fixed_path": FIXED, "tuned_path": ADJUSTED,
        "bias_only": BIAS_ONLY, "tuning_labels": {k: v[1] for k, v in TUNINGS.items()},
        "stronger": [STRONGER[x] for x in s.laws if x in STRONGER
                     and any(r.law == x and r.keys for r in s.rows)],
        "example": _example(s), "setups": setups, "findings": _findings(s),
        "claims": _claims(s), "why": _why(s)}
