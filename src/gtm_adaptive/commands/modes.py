"""``gtm-adaptive modes [SCENARIO]``: the modes of the aircraft and their handling-quality levels.

For a trim condition and each damage case (the undamaged aircraft included), the short period,
phugoid, Dutch roll, roll subsidence and spiral of the full linear model (``linearize --full``):
natural frequency and damping ratio, or time constant and time to half or double amplitude, and
the MIL-F-8785C level (1, 2, 3; worse than 3) of a Class III aircraft in the scenario's flight
phase (cruise: Category B, approach: C). Where the damage couples the axes so that a mode is no
longer purely one of these, the states that dominate it are printed instead of a name alone.

``--altitude-ft``, ``--mach`` and ``--kcas`` take comma-separated lists: every combination is
a condition (``--mach 0.4,0.5,0.6,0.7,0.8 --altitude-ft 5000,15000,25000,35000`` is the trim
envelope's grid). In a sweep a condition that does not trim is reported and skipped; a single
condition that does not trim is an error (exit 2), with the trim's own message.
"""

from __future__ import annotations

import argparse
import math

from gtm_adaptive.commands._common import (
    Progress,
    add_figure_arguments,
    figure_options,
    new_file,
    plain_text,
    print_json,
)
from gtm_adaptive.errors import UserError


def _floats(flag: str):
    def parse(text: str) -> list[float]:
        try:
            values = [float(v) for v in text.split(",") if v.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{text!r}: allowed: a number or comma-separated numbers") from None
        if not values:
            raise argparse.ArgumentTypeError("allowed: a number or comma-separated numbers")
        return values
    return parse


def add_parser(sub) -> None:
    from gtm_adaptive.modes.analysis import all_cases
    from gtm_adaptive.modes.handling import FLIGHT_PHASES

    p = sub.add_parser("modes", help="the aircraft's modes and handling-quality levels, per "
                       "damage case (and over a sweep of conditions)",
                       description=plain_text(__doc__.split("\n\n", 1)[1]),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="scenario TOML file whose [trim] table gives the condition and the "
                        "flight phase")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario value (with SCENARIO)")
    p.add_argument("--altitude-ft", type=_floats("--altitude-ft"), metavar="FT[,FT...]",
                   help="pressure altitude(s), ft (default 15000)")
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--mach", type=_floats("--mach"), metavar="M[,M...]",
                       help="Mach number(s) (default 0.6)")
    speed.add_argument("--kcas", type=_floats("--kcas"), metavar="KT[,KT...]",
                       help="calibrated airspeed(s), kt")
    p.add_argument("--case", dest="cases", metavar="CASE[,CASE...]",
                   help="the cases (default all): " + ", ".join(all_cases()))
    p.add_argument("--severity", type=float, default=None, metavar="S",
                   help="severity of every damage case, 0..1 (default 1, or the scenario's)")
    p.add_argument("--flight-phase", choices=tuple(FLIGHT_PHASES), default=None,
                   help="the flight phase of the levels (default: the scenario's "
                        "trim.flight_phase, or cruise)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="FILE",
                   help="draw each mode's frequency and damping against the swept variable, "
                        "a line per case, with the levels' limits (.png, .pdf or .svg)")
    add_figure_arguments(p, "--plot's file")
    p.add_argument("--force", action="store_true", help="replace an existing --plot file")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


def parse_cases(text: str | None, flag: str = "--case") -> list[str]:
    """The case names of a comma-separated ``--case`` list (all of them for None)."""
    from gtm_adaptive.modes.analysis import all_cases

    if text is None:
        return list(all_cases())
    names = [c.strip() for c in text.split(",") if c.strip()]
    for n in names:
        if n not in all_cases():
            raise UserError(f"{flag} {n!r}: unknown case; allowed: {', '.join(all_cases())}")
    if not names:
        raise UserError(f"{flag}: empty; allowed: {', '.join(all_cases())}")
    return list(dict.fromkeys(names))


def plan(args) -> tuple[list, list[str], float, str]:
    """(conditions, cases, severity, flight phase) the arguments ask for."""
    from gtm_adaptive.plant import FlightCondition

    altitudes, machs, kcas = [15000.0], [0.6], None
    severity, phase = 1.0, "cruise"
    if args.overrides and not args.scenario:
        raise UserError("--set changes a scenario: give the SCENARIO file too, or set the "
                        "condition with --altitude-ft and --mach/--kcas")
    if args.scenario:
        from gtm_adaptive.scenario import load_scenario

        sc = load_scenario(args.scenario, overrides=args.overrides)
        tr = sc.trim
        altitudes = [tr.altitude_ft]
        machs, kcas = ([tr.mach], None) if tr.mach is not None else (None, [tr.kcas])
        severity, phase = sc.damage.severity, tr.flight_phase
    if args.altitude_ft is not None:
        altitudes = args.altitude_ft
    if args.mach is not None:
        machs, kcas = args.mach, None
    if args.kcas is not None:
        machs, kcas = None, args.kcas
    if args.severity is not None:
        severity = args.severity
    if not 0.0 <= severity <= 1.0:
        raise UserError(f"--severity {severity:g}: allowed: 0 <= severity <= 1")
    if args.flight_phase is not None:
        phase = args.flight_phase
    conditions = [FlightCondition(altitude_ft=a, mach=m, kcas=None) for a in altitudes
                  for m in machs] if machs is not None else [
        FlightCondition(altitude_ft=a, mach=None, kcas=k) for a in altitudes for k in kcas]
    return list(dict.fromkeys(conditions)), parse_cases(args.cases), severity, phase


def run(args: argparse.Namespace) -> int:
    from gtm_adaptive.modes import handling
    from gtm_adaptive.modes.analysis import sweep

    conditions, cases, severity, phase = plan(args)
    fmt, dpi = figure_options(args, "--plot", args.plot) if args.plot else ("png", None)
    if args.plot and args.figure_format and not args.plot.lower().endswith(f".{fmt}"):
        args.plot = f"{args.plot}.{fmt}"
    plot_path = new_file(args.plot, "--plot", f".{fmt}", args.force) if args.plot else None
    progress = Progress("modes", enabled=not args.quiet and len(conditions) * len(cases) > 1)
    try:
        results = sweep(conditions, cases, severity=severity, flight_phase=phase,
                        keep_going=len(conditions) > 1, progress=progress)
    finally:
        progress.close()
    if not any(r.ok for r in results):
        raise UserError("no condition of the sweep trims: " + results[0].error)
    if plot_path is not None:
        from gtm_adaptive.plots.modes import modes_sweep

        x_key, x_label, series = _axes_of(conditions)
        from gtm_adaptive.plots import output

        with output(fmt, dpi):
            modes_sweep(plot_path, results, x_key, x_label, series)
    if args.json:
        print_json({"flight_phase": phase, "category": handling.category_of(phase),
                    "aircraft_class": handling.AIRCRAFT_CLASS, "severity": severity,
                    "points": [r.as_dict() for r in results],
                    "plot": str(plot_path) if plot_path else None})
    else:
        print(format_results(results))
        if plot_path is not None:
            print(f"plot: {plot_path}")
    return 0


def _axes_of(conditions) -> tuple[str, str, str | None]:
    """(x key, x label, series key) of a sweep's conditions."""
    speed = "mach" if conditions[0].mach is not None else "kcas"
    n_speed = len({getattr(c, speed) for c in conditions})
    n_alt = len({c.altitude_ft for c in conditions})
    label = {"mach": "Mach", "kcas": "calibrated airspeed (kt)"}[speed]
    if n_speed == 1 and n_alt > 1:
        return "altitude_ft", "altitude (ft)", None
    return speed, label, ("altitude_ft" if n_alt > 1 else None)


# ---------------------------------------------------------------------------------------------
# Text


def _f(v: float, spec: str) -> str:
    return "–" if v is None or not math.isfinite(v) else format(v, spec)


def _cell(named, kind: str) -> str:
    """A mode's figures, as the table prints them (:data:`CELL` characters)."""
    if named is None:
        text = "not found"
    elif kind == "osc" and named.split and not named.stable:
        text = f"real, T2 {_f(named.t_double_s, '.2f')} s"
    elif kind == "osc":
        text = f"{_f(named.wn_rad_s, '.3g'):<7}{_f(named.zeta, '.3f')}"
    elif kind == "roll":
        text = (f"{_f(named.tau_s, '.2f')} s" if named.stable
                else f"T2 {_f(named.t_double_s, '.2f')} s")
    else:
        text = (f"T2 {named.t_double_s:.0f} s" if not named.stable
                else f"T½ {named.t_half_s:.0f} s")
    if named is not None and not named.clear:
        text += " *"
    return f"{text:<{CELL - 1}} "


#: Width of a mode's cell in the table.
CELL = 15


def _lvl(ratings, *keys) -> str:
    from gtm_adaptive.modes.handling import BEYOND

    levels = [ratings[k].level for k in keys if ratings[k].level is not None]
    if not levels:
        return "–"
    worst = max(levels)
    return ">3" if worst == BEYOND else str(worst)


def format_results(results) -> str:
    """The modes of every point as tables, one per condition."""
    from gtm_adaptive.modes.eigen import TITLES

    lines: list[str] = []
    by_condition: dict = {}
    for r in results:
        by_condition.setdefault(r.condition, []).append(r)
    for cond, rows in by_condition.items():
        r0 = rows[0]
        lines.append(f"Modes at {cond.describe()}, {r0.flight_phase} (MIL-F-8785C Class III, "
                     f"Category {r0.category}): ωn rad/s, τR s, T½ / T2 the time to half / "
                     "double amplitude; L the level, >3 worse than Level 3; * coupled or mixed, its "
                     "states below")
        head = (f"  {'case':<20}" + "".join(f"{t:<{CELL + 3}}" for t in (
            "short period", "phugoid", "Dutch roll", "roll", "spiral")))
        sub = (f"  {'':<20}" + f"{'ωn     ζ':<{CELL}}L  " * 3 + f"{'τR':<{CELL}}L  "
               + f"{'T½ / T2':<{CELL}}L")
        lines += [head.rstrip(), sub.rstrip()]
        notes = []
        for r in rows:
            if not r.ok:
                lines.append(f"  {r.case:<19}no trim: {r.error}")
                continue
            n, rt = r.named, r.ratings
            lines.append(
                f"  {r.case:<20}"
                f"{_cell(n.get('short_period'), 'osc')}{_lvl(rt, 'short_period_damping'):<3}"
                f"{_cell(n.get('phugoid'), 'osc')}{_lvl(rt, 'phugoid_damping'):<3}"
                f"{_cell(n.get('dutch_roll'), 'osc')}"
                f"{_lvl(rt, 'dutch_roll_frequency', 'dutch_roll_damping'):<3}"
                f"{_cell(n.get('roll'), 'roll')}{_lvl(rt, 'roll_time_constant'):<3}"
                f"{_cell(n.get('spiral'), 'spiral')}{_lvl(rt, 'spiral_time_to_double')}"
                .rstrip())
            for name, m in n.items():
                what = [w for w, on in (("coupled with the other axis", m.coupled),
                                        ("mixed with its axis' other modes", m.mixed),
                                        ("split into two real roots", m.split)) if on]
                if what:
                    notes.append(f"  {r.case}: {TITLES[name]} {', '.join(what)}: "
                                 f"{m.dominant_text()}")
            for m in r.others:
                lam = m.eigenvalue
                eig = (f"{lam.real:+.4f} ± {lam.imag:.4f}j" if m.oscillatory
                       else f"{lam.real:+.4g}")
                notes.append(f"  {r.case}: unnamed mode λ = {eig} 1/s: {m.dominant_text()}")
            c = r.coupling
            shifts = {k: v for k, v in c["decoupled_shift"].items() if math.isfinite(v)}
            if shifts and max(shifts.values()) > 0.01:
                worst = max(shifts, key=shifts.get)
                notes.append(f"  {r.case}: axes coupled: up to {100 * c['cross_share']['largest']:.0f} % "
                             f"of a mode in the other axis; the decoupled subsystems move the "
                             f"{TITLES[worst]} by {100 * shifts[worst]:.0f} %")
        if notes:
            lines.append("")
            lines.append("  what the eigenvectors are made of (participation of each state):")
            lines += notes
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"

