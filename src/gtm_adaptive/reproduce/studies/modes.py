"""The flight dynamics of the damaged aircraft: the modes and handling-quality levels of every
case at the paper's condition, and what they explain about the flights of the report.

It analyses the full linear model (``gtm-adaptive linearize --full``) of the undamaged aircraft
and each damage case at the trim of the paper's scenarios (``gtm-adaptive modes``), reads the
changes against the undamaged aircraft from the data (the modes and stability derivatives that
moved, the levels that fell), and, when the damage-case study ran before it, sets them beside
how those flights ended. The full run also fits the undamaged aircraft's modes to its
nonlinear doublet responses (``gtm-adaptive linearize --full --compare --fit``) at the flights'
120 Hz and at 480 Hz, and draws the wing-tip case's doublets on the nonlinear aircraft beside
its linear model. The quick run analyses the quick damage-case plan's cases only, without fits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from gtm_adaptive.modes import handling
from gtm_adaptive.modes.analysis import UNDAMAGED, CaseModes, all_cases, analyse
from gtm_adaptive.modes.eigen import TITLES
from gtm_adaptive.plant.damage import DEFAULT_CASE
from gtm_adaptive.plant.model import FlightCondition
from gtm_adaptive.reproduce.experiments import ADJUSTED, Experiments
from gtm_adaptive.reproduce.study import Results, Study
from gtm_adaptive.reproduce.text import fmt

#: The cases of the quick run (those the quick damage-case study flies).
QUICK_CASES = (UNDAMAGED, DEFAULT_CASE, "vertical_tail")
#: A mode's figure that moved by more than this fraction from the undamaged aircraft's is
#: named in the text.
MOVED = 0.10
#: The JSBSim step of the fits besides the flights' own.
FINE_RATE_HZ = 480.0


@dataclass
class ModesStudy:
    """The study's result.

    Attributes
    ----------
    condition : FlightCondition
    flight_phase : str
    cases : list of CaseModes
    fits : dict
        Rate (Hz) -> the fit check's rows (:func:`gtm_adaptive.modes.doublet.fit_check`);
        empty in the quick run.
    departures : dict
        Case -> controller label -> (outcome, departure reason) of the pitch-doublet flights of
        the damage-case study (when it ran).
    compare_case : str or None
        The case whose doublets are drawn (full run).
    """

    condition: FlightCondition
    flight_phase: str
    cases: list
    fits: dict = field(default_factory=dict)
    departures: dict = field(default_factory=dict)
    compare_case: str | None = None
    compare: list = field(default_factory=list)

    def case(self, name: str) -> CaseModes | None:
        return next((c for c in self.cases if c.case == name), None)


def run(ex: Experiments, done: Results) -> ModesStudy:
    from gtm_adaptive.modes.analysis import damage_for
    from gtm_adaptive.modes.doublet import FITS, fit_check, respond

    sc = ex.scenario(ADJUSTED)
    tr = sc.trim
    condition = FlightCondition(altitude_ft=tr.altitude_ft, mach=tr.mach, kcas=tr.kcas)
    names = QUICK_CASES if ex.options.quick else all_cases()
    cases = []
    for name in names:
        try:
            cases.append(analyse(condition, name, flight_phase=tr.flight_phase))
        except Exception as exc:  # noqa: BLE001 - a case that does not trim is a row
            cases.append(CaseModes(case=name, severity=1.0, condition=condition,
                                   flight_phase=tr.flight_phase, error=str(exc)))
    result = ModesStudy(condition, tr.flight_phase, cases)
    dc = done.get("damage_cases")
    if dc is not None:
        from gtm_adaptive.reproduce.studies.damage_cases import CONTROLLERS

        labels = {c.key: c.label for c in CONTROLLERS}
        for c in dc.cases:
            result.departures[c.case] = {
                labels.get(k, k): (f.outcome, f.reason if f.status == "departed" else "")
                for k, f in c.doublet.items()}
    if not ex.options.quick:
        result.fits[120.0] = fit_check(condition, None, dt=1.0 / 120.0)
        result.fits[FINE_RATE_HZ] = fit_check(
            condition, None, dt=1.0 / FINE_RATE_HZ,
            plans=tuple(p for p in FITS if p.mode != "phugoid"))
        result.compare_case = DEFAULT_CASE
        result.compare = respond(condition, damage_for(DEFAULT_CASE))
    ex.log("modes of the aircraft: analysed "
           f"{sum(c.ok for c in cases)} cases" + (" and fitted the doublets" if result.fits
                                                   else ""))
    return result


def from_json(d: dict) -> ModesStudy:
    """The study's result from its form in ``results.json`` (``results["modes"]``): each case
    analysed again (:func:`gtm_adaptive.modes.analysis.analyse_model`) from its stored linear
    model, which gives the modes the run found (the model's numbers are stored exactly), so the
    same section is written from it as from the run that stored it."""
    import numpy as np

    from gtm_adaptive.modes.analysis import analyse_model
    from gtm_adaptive.plant.linear_model import FullModel

    condition = FlightCondition(**d["condition"])
    cases = []
    for c in d["cases"]:
        m = c.get("model")
        if c.get("error") or m is None:
            cases.append(CaseModes(case=c["case"], severity=float(c["severity"]),
                                   condition=condition, flight_phase=c["flight_phase"],
                                   error=c.get("error") or "no model"))
            continue
        model = FullModel(**{k: np.asarray(m[k], dtype=float) for k in ("A", "B", "C", "D",
                                                                         "x0", "u0")},
                          **{k: tuple(m[k]) for k in ("states", "inputs", "outputs",
                                                      "state_units", "input_units",
                                                      "output_units")})
        cases.append(analyse_model(model, case=c["case"], severity=float(c["severity"]),
                                   flight_phase=c["flight_phase"], condition=condition))
    return ModesStudy(condition, d["flight_phase"], cases,
                      {float(k): v for k, v in d.get("fits", {}).items()},
                      {k: {label: tuple(v) for label, v in by.items()}
                       for k, by in d.get("departures", {}).items()},
                      d.get("compare_case"), [])


def draw(r: ModesStudy, out: Path) -> dict[str, str]:
    from gtm_adaptive.plots.modes import doublet_comparison, pole_map

    figs = {"modes poles": pole_map(
        Path(out) / "modes_poles.png", r.cases,
        f"Beyond the paper: the modes of every case at {r.condition.describe()}")}
    if r.compare:
        figs["modes doublets"] = doublet_comparison(
            Path(out) / "modes_doublets.png", r.compare,
            f"{r.compare_case}: doublets on the nonlinear aircraft and on its linear model, "
            f"{r.condition.describe()}")
    return figs


# ---------------------------------------------------------------------------------------------
# Text


def _lvl(c: CaseModes, *keys) -> str:
    levels = [c.ratings[k].level for k in keys if c.ratings[k].level is not None]
    if not levels:
        return "–"
    return "worse than 3" if max(levels) == handling.BEYOND else str(max(levels))


def _osc(n) -> str:
    if n is None:
        return "–"
    if n.split:
        return ("two real roots, one divergent (T2 " + fmt(n.t_double_s, ".2f") + " s)"
                if not n.stable else f"two real roots ({fmt(n.zeta, '.2f')})")
    mark = "" if n.clear else " *"
    return f"{n.wn_rad_s:.3g} / {n.zeta:.3f}{mark}"


def _real(n, spiral: bool) -> str:
    if n is None:
        return "–"
    mark = "" if n.clear else " *"
    if spiral:
        return (f"T2 {n.t_double_s:.0f} s{mark}" if not n.stable
                else f"T½ {n.t_half_s:.0f} s{mark}")
    return f"{n.tau_s:.2f} s{mark}" if n.stable else f"T2 {n.t_double_s:.2f} s{mark}"


def table(cases) -> list[str]:
    """The markdown table of the modes and levels, as the report shows it."""
    L = [("| case | short period ωn (rad/s) / ζ | L | phugoid ωn / ζ | L | Dutch roll ωn / ζ "
          "| L | roll τR | L | spiral | L | N_β (1/s²) |"),
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        if not c.ok:
            L.append(f"| {c.case} | no trim: {c.error} |" + " |" * 11)
            continue
        n = c.named
        L.append(
            f"| {c.case} | {_osc(n.get('short_period'))} | {_lvl(c, 'short_period_damping')} | "
            f"{_osc(n.get('phugoid'))} | {_lvl(c, 'phugoid_damping')} | "
            f"{_osc(n.get('dutch_roll'))} | "
            f"{_lvl(c, 'dutch_roll_frequency', 'dutch_roll_damping')} | "
            f"{_real(n.get('roll'), False)} | {_lvl(c, 'roll_time_constant')} | "
            f"{_real(n.get('spiral'), True)} | {_lvl(c, 'spiral_time_to_double')} | "
            f"{c.derivatives['N_beta']:+.2f} |")
    return L


def _moved(c: CaseModes, ref: CaseModes) -> list[str]:
    """What moved by more than :data:`MOVED` from the undamaged aircraft, as phrases."""
    out = []
    for name, key, what in (("short_period", "wn_rad_s", "short-period frequency"),
                            ("short_period", "zeta", "short-period damping"),
                            ("phugoid", "zeta", "phugoid damping"),
                            ("dutch_roll", "wn_rad_s", "Dutch-roll frequency"),
                            ("dutch_roll", "zeta", "Dutch-roll damping"),
                            ("roll", "tau_s", "roll time constant")):
        a, b = c.named.get(name), ref.named.get(name)
        if a is None or b is None or a.split or b.split:
            continue
        va, vb = getattr(a, key), getattr(b, key)
        if math.isfinite(va) and math.isfinite(vb) and vb and abs(va / vb - 1) > MOVED:
            out.append(f"{what} {vb:.3g} → {va:.3g}")
    for key, label in (("M_alpha", "M_α"), ("M_q", "M_q"), ("N_beta", "N_β"), ("N_r", "N_r"),
                       ("L_p", "L_p")):
        va, vb = c.derivatives[key], ref.derivatives[key]
        if vb and abs(va / vb - 1) > 1.5 * MOVED:
            out.append(f"{label} {vb:+.2f} → {va:+.2f}")
    return out


def _explain(c: CaseModes, ref: CaseModes | None, departures: dict) -> str:
    parts = []
    dr = c.named.get("dutch_roll")
    if dr is not None and dr.split and not dr.stable:
        parts.append(
            f"its N_β is {c.derivatives['N_beta']:+.2f} 1/s²"
            + (f" (undamaged {ref.derivatives['N_beta']:+.2f})" if ref else "")
            + ": the aircraft turns away from a sideslip instead of into it, so the Dutch roll "
            "is no longer an oscillation but two real roots, one of them divergent with a time "
            f"to double of {dr.t_double_s:.2f} s (level {_lvl(c, 'dutch_roll_frequency')} "
            "against MIL-F-8785C Table VI). A sideslip left alone doubles every "
            f"{dr.t_double_s:.1f} s, and the surface that could hold it, the rudder, is gone "
            "with the fin")
        out = departures.get(c.case)
        if out:
            every = all(o.startswith("departed") for o, _ in out.values())
            parts.append("the report's flights of this case: " + "; ".join(
                f"{k} {o}" + (f" ({why})" if why else "") for k, (o, why) in out.items())
                + (": every controller departs, none with a surface that acts on yaw"
                   if every else ""))
    elif ref is not None and c.case != UNDAMAGED:
        moved = _moved(c, ref)
        if moved:
            parts.append("moved from the undamaged aircraft: " + ", ".join(moved))
    fell = [handling.CRITERIA[k][0] for k, r in c.ratings.items()
            if ref is not None and r.level is not None and ref.ratings[k].level is not None
            and r.level > ref.ratings[k].level]
    if fell:
        parts.append("level worse than the undamaged aircraft's for: " + ", ".join(fell))
    unclear = [f"{TITLES[n]} ({m.dominant_text()})" for n, m in c.named.items()
               if not m.clear and not m.split]
    if unclear:
        parts.append("coupled with the other axis, shown by its states: " + ", ".join(unclear))
    return "; ".join(parts)


def fit_text(r: ModesStudy, tolerance: float = 0.05) -> str:
    """What the fits show, read from them: the figures beyond ``tolerance`` at 120 Hz and at
    the finer step, and the Dutch roll's damping the rectangular Euler step predicts."""
    from gtm_adaptive.modes.doublet import euler_shift

    def beyond(rows):
        return [f"{TITLES[f['mode']]} {k} ({100 * f['error'][k]:+.1f} %)" for f in rows
                for k in f["error"] if not abs(f["error"][k]) <= tolerance]

    coarse, fine = beyond(r.fits[120.0]), beyond(r.fits.get(FINE_RATE_HZ, []))
    text = (f"Every fitted figure is within {100 * tolerance:.0f} % of the linear model's at "
            "120 Hz" if not coarse else
            f"Beyond {100 * tolerance:.0f} % at the flights' 120 Hz: " + ", ".join(coarse))
    text += (f"; at {FINE_RATE_HZ:g} Hz " + ("none is" if not fine else ", ".join(fine) + " are")
             + f" beyond {100 * tolerance:.0f} %.")
    dr = r.case(UNDAMAGED).named.get("dutch_roll") if r.case(UNDAMAGED) else None
    if dr is not None and not dr.split:
        lam = dr.modes[0].eigenvalue
        shift = euler_shift(lam, 1.0 / 120.0)
        zeta = -(lam.real + shift) / abs(lam)
        text += (" JSBSim integrates the body rates with a rectangular Euler step "
                 "(`simulation/integrator/rate/rotational` = 1), which moves an oscillation's "
                 f"real part by (ω² − σ²)·dt/2 toward instability: {shift:.4f} 1/s of the Dutch "
                 f"roll's {-lam.real:.4f} at 120 Hz, a damping ratio of {zeta:.4f} for the "
                 f"linear model's {dr.zeta:.4f}. The linear model is the continuous aircraft; "
                 "the flights, at 120 Hz, fly that much less Dutch-roll damping.")
    return text


def write(r: ModesStudy, figures) -> dict[str, list[str]]:
    ref = r.case(UNDAMAGED)
    cat = handling.category_of(r.flight_phase)
    L = ["### The flight dynamics of the damaged aircraft", "",
         (f"The modes of the full linear model of each case at the paper's condition, "
          f"{r.condition.describe()} (`gtm-adaptive linearize --full --damage CASE`, "
          f"`gtm-adaptive modes`), and their handling-quality levels against MIL-F-8785C for "
          f"a Class III aircraft, Category {cat} ({r.flight_phase}). They are the bare "
          "aircraft's: the FCC's rate loops fly a different closed loop, but what it has to "
          "hold is this. L is the worst level of the mode's criteria (short period: ζ, "
          "Table IV; phugoid: ζ, §3.2.1.2; Dutch roll: ωn and ζ, Table VI; roll: τR, Table "
          "IX; spiral: time to double, Table VIII); * marks a mode the damage couples with "
          "the other axis, listed below by its states."), ""]
    L += table(r.cases)
    L.append("")
    for c in r.cases:
        if c.ok:
            text = _explain(c, ref, r.departures)
            if text:
                L.append(f"- **{c.case}**: {text}.")
    L.append("")
    if r.fits:
        L += [("Cross-check: the frequency and damping (roll: time constant) fitted to the "
               "undamaged nonlinear aircraft's response to small doublets (±1°) against the "
               "linear model's (`gtm-adaptive linearize --full --compare --fit --case "
               "undamaged`, with `--rate-hz 480` for the finer step):"), "",
              ("| mode | linear model | fitted, 120 Hz (error) | fitted, "
               f"{FINE_RATE_HZ:g} Hz (error) |"), "|---|---|---|---|"]
        fine = {f["mode"]: f for f in r.fits.get(FINE_RATE_HZ, [])}
        for f in r.fits[120.0]:
            for k in f["fitted"]:
                g = fine.get(f["mode"])
                fine_cell = (f"{g['fitted'][k]:.4g} ({100 * g['error'][k]:+.1f} %)"
                             if g else "–")
                L.append(f"| {TITLES[f['mode']]} {k} | {f['linear'].get(k, math.nan):.4g} | "
                         f"{f['fitted'][k]:.4g} ({100 * f['error'][k]:+.1f} %) | {fine_cell} |")
        L += ["", fit_text(r), ""]
    L += [f"![modes]({figures['modes poles']})", ""]
    if "modes doublets" in figures:
        L += [f"![doublets]({figures['modes doublets']})", ""]
    return {"beyond": L}


STUDY = Study(key="modes", title="the modes of the damaged aircraft", run=run, draw=draw,
              write=write)
