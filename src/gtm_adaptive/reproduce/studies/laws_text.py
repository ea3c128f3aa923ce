"""The prose of the study of the adaptive laws (:mod:`gtm_adaptive.reproduce.studies.laws`): the
section *The adaptive laws compared*, its tables, findings and claims, written from the study's
numbers."""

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
    _STANDING,
    BASELINE,
    BIAS_ONLY,
    SETUPS,
    STRONGER,
    SURFACES,
    TUNINGS,
    LawStudy,
    Row,
    Setup,
    is_filtered,
)
from gtm_adaptive.reproduce.text import fmt


def _gain_text(r: Row) -> str:
    if is_filtered(r.law):
        return f"ω_c {fmt(r.gain, '.3g')} rad/s"
    return f"Γ {fmt(r.gain, '.4g')}"


def _bracket_text(bracket) -> str:
    lo, hi = bracket
    if lo is None:
        return "0 (unstable without delay)"
    return f"{lo:.3f} ({fmt(hi)})"


def _tol(bracket) -> str:
    """A tolerated delay in text, with its unit."""
    return "unstable without delay" if bracket[0] is None else f"{bracket[0]:.3f} s"


def _verb(items, singular: str, plural: str) -> str:
    return singular if len(list(items)) == 1 else plural


def _names(items) -> str:
    items = list(items)
    if len(items) <= 2:
        return " and ".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def _rate_limits(setup: Setup) -> dict[str, float]:
    """The setup's rate limit of each surface of :data:`SURFACES` (deg/s), from its overrides."""
    out = {}
    for o in setup.overrides:
        key, _, value = o.partition("=")
        name = key.removeprefix("aircraft.").removesuffix("_rate_limit_deg_s")
        if name in SURFACES and key.endswith("_rate_limit_deg_s"):
            out[name] = float(value)
    return out


def _table(rows: list[Row], setup: Setup) -> list[str]:
    limits = _rate_limits(setup)
    L = [("| law | gain | tolerated delay (first unstable), s | BLSA estimate (s) | estimate "
          "conservative? | estimate less the lags (s) | RMS error p / q / r (deg/s) | RMS "
          "du_ad/dt p / q / r (rad/s³) | peak surface rate aileron / elevator / rudder (deg/s) |"
          " flight without added delay |"),
         "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        tuning = TUNINGS[r.tuning][1]
        rms = " / ".join(f"{r.rms[a]:.3f}" for a in AXES)
        rough = " / ".join(fmt(r.roughness[a], ".3g") for a in AXES)
        rates = " / ".join(f"{r.rates[k]:.0f}" + ("*" if k in limits
                                                   and r.rates[k] >= 0.99 * limits[k] else "")
                           for k in SURFACES)
        L.append(f"| {r.label} | {tuning}, {_gain_text(r)} | {_bracket_text(r.bracket)} | "
                 f"{fmt(r.est, '.4f')} | {_STANDING[r.standing]} | {fmt(r.est_lagged, '.4f')} | "
                 f"{rms} | {rough} | {rates} | {r.outcome} |")
    L.append("")
    if limits:
        L.append("\\* at the surface's rate limit (" + ", ".join(
            f"{k} {v:g}" for k, v in limits.items()) + " °/s): rate-saturated.")
        L.append("")
    return L


def _commands(s: LawStudy) -> list[str]:
    example = next((r for r in s.rows if r.law != DEFAULT_LAW and r.tuning == "fixed"
                    and r.setup == "paper" and not r.keys), None)
    if example is None:
        return []
    return [(f"Each row is a `gtm-adaptive delay-margin` search, e.g. "
            f"`{command('delay-margin', example.path, example.overrides)}`, and a "
            "`gtm-adaptive fly … --json` flight without added delay: the fixed gains from "
            f"`{FIXED}`, the metrics-driven ones from `{ADJUSTED}`, with `--set "
            "adaptation.law=LAW`, the stronger key (`--set adaptation.sigma.sigma=0.01`, …) "
            "and, for the transport actuators, the overrides of the actuator study. The BLSA "
            "margins of each law against its gain: `gtm-adaptive margins --law LAW`."), ""]


#: Where each law's robustness claim is made.
SOURCES = {
    "sigma": "Ioannou and Kokotovic (1984); Ioannou and Sun, *Robust Adaptive Control* (1996)",
    "emod": "Narendra and Annaswamy, IEEE TAC 32(2) (1987)",
    "projection": "Pomet and Praly (1992); Lavretsky and Wise (2013), §11.4",
    "ocm": "Nguyen, Krishnakumar and Boskovic (2008); Nguyen, *Syst. Control Lett.* 61(4) "
           "(2012)",
    "l1": "Cao and Hovakimyan, IEEE TAC 53(2) (2008) and 55(2) (2010)",
}


def _conditions(s: LawStudy, law: str) -> list[tuple[str, tuple, tuple]]:
    """``(condition, the law's bracket, MRAC's bracket)`` for each condition of the high-gain
    claim that was flown."""
    out = []
    strong = STRONGER.get(law, "").split(".", 2)[-1]
    mrac = {k: s.row(k, DEFAULT_LAW, "fixed") for k in ("paper", "transport")}
    for setup, where in (("paper", "Γ = 1000"), ("transport", "transport actuators, Γ = 1000")):
        base = s.row(setup, law, "fixed")
        if base is None or mrac[setup] is None:
            continue
        if is_filtered(law):
            where = where.replace("Γ = 1000", f"ω_c = {base.gain:g} rad/s against Γ = 1000")
        out.append((where, base.bracket, mrac[setup].bracket))
        st = s.row(setup, law, "fixed", strong) if strong else None
        if st is not None:
            out.append((f"{where}, {strong}", st.bracket, mrac[setup].bracket))
    high = s.high.get((DEFAULT_LAW, ""))
    if high is not None:
        if is_filtered(law):
            base = s.row("paper", law, "fixed")
            if base is not None:
                out.append((f"ω_c = {base.gain:g} rad/s against Γ = 10⁴", base.bracket, high))
        else:
            for keys in ("", strong):
                if (law, keys) in s.high:
                    out.append((f"Γ = 10⁴{', ' + keys if keys else ''}", s.high[(law, keys)],
                                high))
    return out


def _claims(s: LawStudy) -> list[str]:
    """The literature's claims as found: one row each, with its verdict."""
    rows = []
    for law in s.laws:
        if law == DEFAULT_LAW:
            continue
        conds = _conditions(s, law)
        if not conds:
            continue
        found = "; ".join(f"{c}: {_tol(b)} (MRAC: {_tol(m)})" for c, b, m in conds)
        beats = [c for c, b, m in conds if tolerated(b) > tolerated(m)]
        if len(beats) == len(conds):
            verdict = "**holds**"
        elif beats:
            verdict = f"**holds in part**: at {'; '.join(beats)}"
        else:
            verdict = "**does not hold**"
        claim = ("keeps a tolerated delay at high gain that plain MRAC loses" if not
                 is_filtered(law) else "adapts as fast as it samples and keeps a tolerated "
                 "delay, set by its filter, that MRAC's high gain loses")
        rows.append(f"| {law}: {claim} | {SOURCES.get(law, '')} | {found} | {verdict} |")
    est = [r for r in s.rows if not r.keys and math.isfinite(r.est)]
    by = {k: [r for r in est if r.standing == k] for k in _STANDING}
    off = by["above"] + by["bracket"]
    lagged = {k: [r for r in off if estimate_standing(r.est_lagged, r.bracket) == k]
              for k in _STANDING}
    if est:
        above = ", ".join(f"{r.law} {r.tuning} ({r.setup})" for r in by["above"])
        rows.append(
            "| the BLSA estimate of each law is conservative: estimate ≤ tolerated delay | the "
            "seed paper (Fig 10); for L1 the L0 bound of Cao and Hovakimyan (2010) | "
            f"{len(by['below'])} of {len(est)} flights at their default keys below their "
            f"tolerated delay, {len(by['bracket'])} inside the final bracket, "
            f"{len(by['above'])} above" + (f" ({above})" if above else "") + "; less the "
            f"actuator's and the hold's lags, of the {len(off)} not below "
            f"{len(lagged['below'])} fall below and {len(lagged['bracket'])} inside the bracket"
            " | " + ("**holds**" if not by["above"] else "**does not hold**") + " |")
    if not rows:
        return []
    L = [("The literature's claims, as the flights find them. A law keeps more delay than "
         "MRAC when it tolerates more than MRAC under the same condition (one step at least):"),
         "", "| claim | source | found | verdict |", "|---|---|---|---|", *rows, ""]
    rest = lagged["above"]
    if off:
        text = ("Where an estimate is not conservative, it is first because it leaves out the "
                "actuator and the sample-and-hold, as G* does: less those lags, "
                f"{len(lagged['below']) + len(lagged['bracket'])} of the {len(off)} are at or "
                "below the tolerated delay, or inside the final bracket.")
        lost = [f"{r.law} {r.tuning}" for r in rest if r.setup == "paper" and r.tuning == "fixed"
                and not is_filtered(r.law)]
        limited = [f"{r.law} {r.tuning}" for r in rest if r.setup == "transport"]
        other = [f"{r.law} {r.tuning} ({r.setup})" for r in rest
                 if f"{r.law} {r.tuning}" not in (lost if r.setup == "paper" else limited)]
        if lost:
            text += (f" On the paper actuators the rest ({_names(lost)}) "
                     f"{_verb(lost, 'is a fixed gain that loses', 'are fixed gains that lose')}"
                     " the margin that the state neurons give MRAC (below).")
        if limited:
            text += (f" On the transport actuators the rest ({_names(limited)}) also "
                     f"{_verb(limited, 'runs', 'run')} the surfaces into their rate limits, "
                     "which no linear estimate sees.")
        if other:
            text += f" Still above: {_names(other)}."
        L += [text, ""]
    return L


def _why(s: LawStudy) -> list[str]:
    """Why the fixed-gain modifications tolerate less than MRAC, from the flights."""
    mrac = s.row("paper", DEFAULT_LAW, "fixed")
    family = [x for x in s.laws if not is_filtered(x) and x in s.bias_only
              and s.row("paper", x, "fixed") is not None]
    mods = [x for x in family if x != DEFAULT_LAW]
    if mrac is None or DEFAULT_LAW not in family or not mods:
        return []
    t0 = {x: tolerated(s.bias_only[x]) for x in family}
    t1 = {x: s.row("paper", x, "fixed").tolerated_s for x in family}
    below = [x for x in mods if t1[x] < t1[DEFAULT_LAW]]
    L = [(f"#### Why fixed-gain {_names(below) if below else 'modifications'} "
         f"{_verb(below, 'tolerates', 'tolerate')} less delay than MRAC"), "",
         ("The fixed-Γ = 1000 flights again with the bias neuron alone (`--set "
          f"{BIAS_ONLY}`, k = 0, where each law is its linear equivalent, eq 27 with its "
          "leakage, exactly) beside the default basis (k = 1); and each law flown at fixed "
          f"MRAC's tolerated delay ({mrac.tolerated_s:.3f} s, k = 1), with the largest norm of "
          "its weights on each axis (`/adaptive` `wnorm_*`) there and without added delay:"),
         "",
         ("| law | tolerated delay, k = 0 (s) | tolerated delay, k = 1 (s) | largest ‖W‖ p / q / r,"
         " no added delay | at MRAC's tolerated delay | that flight |"),
         "|---|---|---|---|---|---|"]
    for law in family:
        r = s.row("paper", law, "fixed")
        p = s.probes.get(law)
        w0 = " / ".join(f"{r.wnorm_max[a]:.2f}" for a in AXES)
        w1 = " / ".join(f"{p.wnorm_max[a]:.2f}" for a in AXES) if p else "–"
        L.append(f"| {law} | {_bracket_text(s.bias_only[law])} | {_bracket_text(r.bracket)} | "
                 f"{w0} | {w1} | {p.outcome if p else '–'} |")
    L.append("")
    ge = [x for x in mods if t0[x] >= t0[DEFAULT_LAW]]
    lt = [x for x in mods if t0[x] < t0[DEFAULT_LAW]]
    text = (f"- **With the bias neuron alone** fixed-gain MRAC tolerates {t0[DEFAULT_LAW]:.3f} s"
            f" and {', '.join(f'{x} {t0[x]:.3f} s' for x in mods)}: ")
    if not lt:
        text += ("every modification at least as much as MRAC. Where eq 27 is exact the "
                 "leakages do not cost delay margin, as their linear equivalents say.")
    else:
        text += f"{_names(lt)} less than MRAC" + (f", {_names(ge)} at least as much." if ge
                                                   else ".")
    L.append(text)
    added = (t1[DEFAULT_LAW] - t0[DEFAULT_LAW]) * 1000
    L.append(f"- **The state neurons** (k = 0 → 1) add {added:+.0f} ms to MRAC's tolerated delay, "
             + ", ".join(f"{(t1[x] - t0[x]) * 1000:+.0f} ms to {x}'s" for x in mods)
             + ". Their weights form an adapted state feedback outside eq 27, the source of "
             "fixed-gain MRAC's margin beyond its estimate (the basis study above).")
    if DEFAULT_LAW in s.probes:
        pm = s.probes[DEFAULT_LAW]
        probed = [x for x in family if x in s.probes]
        settled = [x for x in probed if s.probes[x].stable]
        small = [x for x in mods if x in s.probes and not s.probes[x].stable
                 and s.probes[x].wnorm_max["q"] < 0.5 * pm.wnorm_max["q"]]
        grown = ", ".join(f"{x} {s.probes[x].wnorm_max['q']:.2f} / "
                          f"{s.probes[x].wnorm_max['r']:.2f}" for x in probed)
        base = max(s.row("paper", x, "fixed").wnorm_max["q"] for x in family)
        text = (f"- **At MRAC's tolerated delay** the pitch and yaw weights grow from at most "
                f"{base:.2f} without added delay to {grown} (largest ‖W‖, "
                f"pitch / yaw). The flights that settle ({_names(settled) or 'none'}) are "
                "those whose weights grow as MRAC's do.")
        mech = {"sigma": "σ-modification's leakage σΓ W pulls every weight towards zero at a "
                         "fixed rate",
                "emod": "e-modification's μΓ|e'Pb| W does so the harder the larger the "
                        "oscillation, and holds each weight column within |β|/μ",
                "projection": "projection stops the weights at its bound W_max"}
        named = [mech[x] for x in small if x in mech]
        if named:
            text += (" Of the others, " + "; ".join(named) + f". So {_names(small)} "
                     f"{_verb(small, 'takes', 'take')} away the state feedback that the "
                     "oscillation would have the state neurons learn, and with it MRAC's extra "
                     "margin.")
        if "ocm" in settled:
            text += (" The optimal control modification's term, ν u_ad β, acts only along β, "
                     "which the bias neuron dominates: it leaves the state weights to grow, and "
                     "keeps MRAC's margin.")
        L.append(text)
    if s.bounds:
        L.append("- **Projection's bound**: W_max = "
                 + ", ".join(f"{b:g} tolerates {_tol(br)}" for b, br in sorted(s.bounds.items()))
                 + f", MRAC (no bound) {t1[DEFAULT_LAW]:.3f} s: the looser the bound, the nearer "
                 "MRAC.")
    both = [x for x in below if t0[x] >= t0[DEFAULT_LAW]]
    if both:
        L.append(f"- So {_names(both)} {_verb(both, 'tolerates', 'tolerate')} less than MRAC "
                 "at fixed Γ = 1000 not because the modification costs margin where eq 27 holds "
                 "(with the bias neuron alone it does not) but because it removes the adapted "
                 "state feedback on which MRAC's extra margin rests.")
    L.append("")
    return L


def _findings(s: LawStudy) -> list[str]:
    L = []
    spans = []
    for setup in SETUPS:
        tuned = [r for r in s.table(setup.key) if r.tuning == "tuned"]
        if len(tuned) > 1:
            lo = min(tuned, key=lambda r: r.tolerated_s)
            hi = max(tuned, key=lambda r: r.tolerated_s)
            spans.append(f"{lo.tolerated_s:.3f}–{hi.tolerated_s:.3f} s on the {setup.key} "
                         f"actuators ({lo.law} least, {hi.law} most)")
    if spans:
        L.append(f"- **Metrics-driven**, every law tolerates {' and '.join(spans)}. The tuner "
                 "holds each law's own estimate at the 45° target (L1: its L0 delay margin at "
                 "G*'s), so the laws differ little once tuned.")
    tr_fixed = [r for r in s.table("transport") if r.tuning == "fixed" and not r.keys]
    if tr_fixed:
        dead = [r.law for r in tr_fixed if r.bracket[0] is None]
        alive = [f"{r.law} {r.tolerated_s:.3f} s" for r in tr_fixed if r.bracket[0] is not None]
        text = "- **Fixed gains, transport actuators**: "
        text += (f"{_names(dead)} {_verb(dead, 'is', 'are')} unstable without added delay, "
                 "their surfaces at their rate limits" if dead else
                 "every law tolerates some delay")
        L.append(text + (f"; {_names(alive)}." if alive else "."))
    strong = [r for r in s.rows if r.keys and r.setup == "paper"]
    tuned = s.row("paper", DEFAULT_LAW, "tuned")
    if strong:
        parts = []
        for r in strong:
            base = s.row("paper", r.law, "fixed")
            parts.append(f"{r.label} {r.tolerated_s:.3f} s (default key {base.tolerated_s:.3f} s),"
                         f" roll RMS error {r.rms['p']:.3f} deg/s ({base.rms['p']:.3f})")
        text = "- **Stronger keys**, fixed Γ = 1000: " + "; ".join(parts) + "."
        if tuned is not None:
            text += (f" Metrics-driven MRAC: {tuned.tolerated_s:.3f} s, roll "
                     f"{tuned.rms['p']:.3f} deg/s.")
        if s.baseline:
            b = s.baseline
            text += (f" The baseline controller without adaptation (`{BASELINE}`): "
                     f"{_tol(b['bracket'])}, roll {b['rms']['p']:.3f} deg/s.")
        gained = [r for r in strong if r.tolerated_s > s.row("paper", r.law, "fixed").tolerated_s]
        if gained and tuned is not None:
            text += (f" What {_names(r.label for r in gained)} gain in delay margin "
                     f"{_verb(gained, 'it pays', 'they pay')} for in tracking: the leakage "
                     "holds the weights back, the more so the stronger it is, and the adaptive "
                     "signal cancels less of the damage.")
        L.append(text)
    l1 = [r for r in s.rows if r.law == "l1" and not r.keys]
    if l1:
        parts = [f"{TUNINGS[r.tuning][1]}, {r.setup} actuators: estimate {r.est:.3f} s, less "
                 f"the lags {fmt(r.est_lagged)} s, tolerated {_tol(r.bracket)}" for r in l1]
        L.append("- **L1's L0 bound** leaves out the actuators and the sample-and-hold, as G* "
                 "does: " + "; ".join(parts) + ".")
    elevator = {round(r.rates["elevator"]) for r in s.table("paper")}
    if len(elevator) == 1:
        L.append(f"- **Peak surface rates**: with the paper actuators the elevator's peak, "
                 f"{elevator.pop()} °/s in every flight, comes at the doublet's steps; the "
                 "aileron's and rudder's follow the adaptive signal.")
    L.append("")
    return L


def write(s: LawStudy, figures) -> dict[str, list[str]]:
    stronger = [STRONGER[x] for x in s.laws if x in STRONGER and any(
        r.law == x and r.keys for r in s.rows)]
    L = ["### The adaptive laws compared", "",
         (f"The adaptive laws ({', '.join(s.laws)}) on the wing-tip case, each with a fixed "
          "gain (Γ = 1000; L1 its fixed filter bandwidth ω_c) and metrics-driven at 45°, at "
          "their default keys"
          + (f"; the fixed gains also with each modification's key stronger "
             f"({', '.join(f'`{x}`' for x in stronger)})" if stronger else "")
          + ". Per flight: the tolerated delay as everywhere in this report (whole flights, "
          "the stability criterion); the BLSA estimate (median over the windows after the "
          "first: the law's linear equivalent, L1's loop L0); that estimate less the lags it "
          "leaves out (the actuator's phase at the crossover and half a step of hold, "
          "`gtm_adaptive.margins.lagged_tdm`); and, without added delay, the RMS tracking error "
          "and the RMS of du_ad/dt after the damage per axis and the peak surface rates."), ""]
    L += _commands(s)
    for setup in SETUPS:
        rows = s.table(setup.key)
        if rows:
            L += [f"With {setup.label}:", ""] + _table(rows, setup)
    if "laws" in figures:
        L += [f"![The adaptive laws]({figures['laws']})", "",
              ("Tolerated delay against the RMS tracking error of each flight (filled: "
               "metrics-driven; open squares: fixed gain; triangles: a stronger key), each "
               "joined to its BLSA estimate (cross)."), ""]
    L += _findings(s)
    L += _claims(s)
    L += _why(s)
    return {"beyond": L}
