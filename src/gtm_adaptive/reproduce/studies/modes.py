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
# The section's numbers: templates/modes.md words them


def _level(c: CaseModes, *keys) -> int | None:
    """The worst level of the criteria ``keys`` (None when none is rated)."""
    levels = [c.ratings[k].level for k in keys if c.ratings[k].level is not None]
    return max(levels) if levels else None


def _mode(n) -> dict | None:
    """A named mode's figures (None when the case has no such mode)."""
    if n is None:
        return None
    return {"split": n.split, "stable": n.stable, "uncoupled": n.clear, "wn_rad_s": n.wn_rad_s,
            "zeta": n.zeta, "tau_s": n.tau_s, "t_double_s": n.t_double_s,
            "t_half_s": n.t_half_s}


#: The modes' figures and the stability derivatives whose change from the undamaged
#: aircraft's the text names: (mode, figure) and derivative keys.
MOVED_FIGURES = (("short_period", "wn_rad_s"), ("short_period", "zeta"), ("phugoid", "zeta"),
                 ("dutch_roll", "wn_rad_s"), ("dutch_roll", "zeta"), ("roll", "tau_s"))
MOVED_DERIVATIVES = ("M_alpha", "M_q", "N_beta", "N_r", "L_p")


def _moved(c: CaseModes, ref: CaseModes) -> list[dict]:
    """What moved by more than :data:`MOVED` from the undamaged aircraft (a derivative: by more
    than 1.5 times that): ``{"what", "before", "after"}``, ``what`` a mode's
    ``"mode.figure"`` or a derivative's key."""
    out = []
    for name, key in MOVED_FIGURES:
        a, b = c.named.get(name), ref.named.get(name)
        if a is None or b is None or a.split or b.split:
            continue
        va, vb = getattr(a, key), getattr(b, key)
        if math.isfinite(va) and math.isfinite(vb) and vb and abs(va / vb - 1) > MOVED:
            out.append({"what": f"{name}.{key}", "before": vb, "after": va})
    for key in MOVED_DERIVATIVES:
        va, vb = c.derivatives[key], ref.derivatives[key]
        if vb and abs(va / vb - 1) > 1.5 * MOVED:
            out.append({"what": key, "before": vb, "after": va})
    return out


def _case(c: CaseModes, ref: CaseModes | None, departures: dict) -> dict:
    """One case's row of the table and what its line of the text rests on."""
    if not c.ok:
        return {"case": c.case, "ok": False, "error": c.error}
    n = c.named
    dr = n.get("dutch_roll")
    out = {
        "case": c.case, "ok": True, "modes": {k: _mode(n.get(k)) for k in (
            "short_period", "phugoid", "dutch_roll", "roll", "spiral")},
        "levels": {"short_period": _level(c, "short_period_damping"),
                   "phugoid": _level(c, "phugoid_damping"),
                   "dutch_roll": _level(c, "dutch_roll_frequency", "dutch_roll_damping"),
                   "dutch_roll_frequency": _level(c, "dutch_roll_frequency"),
                   "roll": _level(c, "roll_time_constant"),
                   "spiral": _level(c, "spiral_time_to_double")},
        "n_beta": c.derivatives["N_beta"],
        "undamaged_n_beta": None if ref is None else ref.derivatives["N_beta"],
        "diverges": bool(dr is not None and dr.split and not dr.stable),
        "flights": [{"controller": k, "outcome": o, "why": why}
                    for k, (o, why) in (departures.get(c.case) or {}).items()],
        "moved": (_moved(c, ref) if ref is not None and c.case != UNDAMAGED else []),
        "fell": [handling.CRITERIA[k][0] for k, r in c.ratings.items()
                 if ref is not None and r.level is not None
                 and ref.ratings[k].level is not None and r.level > ref.ratings[k].level],
        "coupled": [{"title": TITLES[name], "states": m.dominant_text()}
                    for name, m in n.items() if not m.clear and not m.split]}
    out["every_departs"] = bool(out["flights"]) and all(
        f["outcome"].startswith("departed") for f in out["flights"])
    return out


def _fits(r: ModesStudy, tolerance: float = 0.05) -> dict | None:
    """The fits' rows, those beyond ``tolerance`` at each rate, and the Dutch roll's damping
    that the rectangular Euler step predicts at the flights' 120 Hz."""
    from gtm_adaptive.modes.doublet import euler_shift

    if not r.fits:
        return None
    fine = {f["mode"]: f for f in r.fits.get(FINE_RATE_HZ, [])}
    rows = [{"title": TITLES[f["mode"]], "figure": k, "linear": f["linear"].get(k, math.nan),
             "fitted": f["fitted"][k], "error": f["error"][k],
             "fine": (None if f["mode"] not in fine else
                      {"fitted": fine[f["mode"]]["fitted"][k],
                       "error": fine[f["mode"]]["error"][k]})}
            for f in r.fits[120.0] for k in f["fitted"]]

    def beyond(fits):
        return [{"title": TITLES[f["mode"]], "figure": k, "error": f["error"][k]}
                for f in fits for k in f["error"] if not abs(f["error"][k]) <= tolerance]

    out = {"rows": rows, "tolerance": tolerance, "fine_rate_hz": FINE_RATE_HZ,
           "beyond": beyond(r.fits[120.0]), "beyond_fine": beyond(r.fits.get(FINE_RATE_HZ, [])),
           "euler": None}
    dr = r.case(UNDAMAGED).named.get("dutch_roll") if r.case(UNDAMAGED) else None
    if dr is not None and not dr.split:
        lam = dr.modes[0].eigenvalue
        shift = euler_shift(lam, 1.0 / 120.0)
        out["euler"] = {"shift": shift, "sigma": -lam.real,
                        "zeta": -(lam.real + shift) / abs(lam), "zeta_linear": dr.zeta}
    return out


def numbers(r: ModesStudy) -> dict:
    """Everything the section says, as plain numbers, names, lists and dicts."""
    ref = r.case(UNDAMAGED)
    return {"condition": r.condition.describe(), "flight_phase": r.flight_phase,
            "category": handling.category_of(r.flight_phase), "beyond_level": handling.BEYOND,
            "cases": [_case(c, ref, r.departures) for c in r.cases], "fits": _fits(r)}


def write(r: ModesStudy, figures) -> dict[str, list[str]]:
    """The section *The flight dynamics of the damaged aircraft*: ``templates/modes.md``
    filled with :func:`numbers`."""
    from gtm_adaptive.reproduce.prose import render

    return {"beyond": render("modes.md", **numbers(r), figures=figures)}

STUDY = Study(key="modes", title="the modes of the damaged aircraft", run=run, draw=draw,
              write=write)
