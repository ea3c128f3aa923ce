"""``gtm-adaptive linearize [SCENARIO]``: the linear model of the aircraft at a trim.

By default the angular-rate model of paper eq 19: omega_dot = A1 omega + A2 sigma + B delta,
omega = [p, q, r] rad/s, sigma = [alpha, beta, phi, throttle] (rad, norm), delta = [aileron,
elevator, rudder] rad of command. ``--full``: the full model of the rigid aircraft from JSBSim's
FGLinearization, ten states (speed, alpha, pitch, q, sideslip, bank, p, heading, r, altitude)
and four inputs (throttle, aileron, elevator, rudder), with its longitudinal and lateral blocks
and how much the damage couples them (``--npz F.npz`` writes it); ``--full --compare`` flies a
small doublet on each surface on the nonlinear aircraft and on that model, one figure per case
(``--fit``: with the frequency and damping fitted to the nonlinear responses). The condition
comes from the scenario's ``[trim]`` table, from the flags, or the design point 15,000 ft,
Mach 0.6.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from gtm_adaptive.commands._common import (
    add_figure_arguments,
    figure_options,
    new_file,
    output_folder,
    plain_text,
    print_json,
)
from gtm_adaptive.commands.trim import (
    add_condition_arguments,
    condition_from_args,
    damage_from_args,
    format_trim,
)
from gtm_adaptive.errors import UserError


def add_parser(sub) -> None:
    p = sub.add_parser("linearize", help="linear model at a trim: the rate model of eq 19 "
                       "(A1, A2, B), or --full the rigid aircraft's",
                       description=plain_text(__doc__.split("\n\n")[0] + "\n\n"
                                              + __doc__.split("\n\n")[1]),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    add_condition_arguments(p)
    p.add_argument("--full", action="store_true",
                   help="the full linear model of the rigid aircraft (10 states, 4 inputs)")
    p.add_argument("--npz", metavar="F.npz",
                   help="with --full: also write the model to F.npz (numpy arrays and names)")
    p.add_argument("--force", action="store_true", help="replace an existing --npz file")
    p.add_argument("--compare", action="store_true",
                   help="with --full: fly an elevator, aileron and rudder doublet on the "
                        "nonlinear aircraft and on its linear model, a figure per case (the "
                        "undamaged aircraft and every damage case, or --damage CASE)")
    p.add_argument("--case", dest="cases", metavar="CASE[,CASE...]",
                   help="with --compare: the cases to fly (default: the undamaged aircraft and "
                        "every damage case, or --damage CASE)")
    p.add_argument("--fit", action="store_true",
                   help="with --compare: fit the short period's, phugoid's and Dutch roll's "
                        "frequency and damping and the roll mode's time constant to the "
                        "nonlinear responses, beside the linear model's")
    p.add_argument("--rate-hz", type=float, default=120.0, metavar="HZ",
                   help="with --compare: JSBSim's rate for the nonlinear flights (default 120, "
                        "the flights'; 60 to 2400)")
    p.add_argument("--out", metavar="DIR", default="linearize-compare",
                   help="with --compare: the folder of the figures (default "
                        "linearize-compare/, created)")
    add_figure_arguments(p, "--compare's figures")
    p.set_defaults(func=run)


def _matrix(name: str, m: np.ndarray, rows: list[str], cols: list[str], width: int = 12) -> str:
    head = f"  {name:<12}" + "".join(f"{c:>{width}}" for c in cols)
    body = [f"  {r:<12}" + "".join(f"{v:{width}.5g}" for v in row) for r, row in zip(rows, m)]
    return "\n".join([head, *body])


def format_model(model) -> str:
    """The rate model as readable tables."""
    rows = ["p_dot", "q_dot", "r_dot"]
    return "\n".join([
        format_trim(model.trim),
        "",
        ("omega_dot = A1 omega + A2 sigma + B delta   (rad, rad/s, throttle norm; "
         "delta in rad of command)"),
        _matrix("A1", model.A1, rows, ["p", "q", "r"]),
        _matrix("A2", model.A2, rows, ["alpha", "beta", "phi", "throttle"]),
        _matrix("B", model.B, rows, ["aileron", "elevator", "rudder"]),
        "  trim sigma  " + "  ".join(f"{v:.5g}" for v in model.sigma_trim)
        + "   trim delta (rad)  " + "  ".join(f"{v:.5g}" for v in model.delta_trim_rad),
    ])


def coupling_text(model) -> str:
    """How much the model's axes couple, from its modes (:mod:`gtm_adaptive.modes`)."""
    from gtm_adaptive.modes.analysis import analyse_model
    from gtm_adaptive.modes.eigen import TITLES

    c = analyse_model(model).coupling
    share = c["cross_share"]
    shifts = {k: v for k, v in c["decoupled_shift"].items() if math.isfinite(v)}
    worst = max(shifts, key=shifts.get) if shifts else None
    text = (f"  the largest share of the other axis' states in a mode: "
            f"{100 * share['largest']:.1f} %"
            + (f" ({TITLES[share['mode']]})" if share["mode"] else ""))
    if worst is not None:
        text += (f"; the longitudinal and lateral subsystems alone move the modes by at most "
                 f"{100 * shifts[worst]:.1f} % ({TITLES[worst]})")
    return text


def format_full(model) -> str:
    """The full model as readable tables, with its axes' coupling."""
    rows = [f"d{s}" for s in model.states]
    worst = {k: float(np.max(np.abs(v))) for k, v in model.cross_coupling().items()}
    lines = [
        format_trim(model.trim), "",
        "x_dot = A (x - x0) + B (u - u0)   (states and inputs named with their units; y = x)",
        "  x0  " + "  ".join(f"{s}={v:.6g}" for s, v in zip(model.states, model.x0)),
        "  u0  " + "  ".join(f"{s}={v:.6g}" for s, v in zip(model.inputs, model.u0)),
        _matrix("A", model.A, rows, list(model.states), 13),
        _matrix("B", model.B, rows, list(model.inputs), 14),
        "",
        "Axes: longitudinal " + ", ".join(model.subsystem("longitudinal").states)
        + " (throttle, elevator); lateral " + ", ".join(model.subsystem("lateral").states)
        + " (aileron, rudder)",
        "  largest entry of the blocks between them: "
        + ", ".join(f"{k} {v:.3g}" for k, v in worst.items()),
        coupling_text(model),
    ]
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    if not args.full:
        for flag, on in (("--npz", args.npz), ("--compare", args.compare), ("--fit", args.fit),
                         ("--case", args.cases)):
            if on:
                raise UserError(f"{flag}: only with --full (the full linear model)")
        from gtm_adaptive.plant import linearize

        model = linearize(condition_from_args(args), damage=damage_from_args(args))
        if args.json:
            print_json(model.as_dict())
        else:
            print(format_model(model))
        return 0
    for flag, on in (("--fit", args.fit), ("--case", args.cases)):
        if on and not args.compare:
            raise UserError(f"{flag}: only with --compare")
    if not 60.0 <= args.rate_hz <= 2400.0:
        raise UserError(f"--rate-hz {args.rate_hz:g}: allowed: 60 to 2400 Hz")
    condition = condition_from_args(args)
    if args.compare:
        from gtm_adaptive.plots import output

        with output(*figure_options(args)):
            return _compare(args, condition)
    from gtm_adaptive.plant.linear_model import linearize_full

    npz = new_file(args.npz, "--npz", ".npz", args.force) if args.npz else None
    model = linearize_full(condition, damage=damage_from_args(args))
    if npz is not None:
        model.save_npz(npz)
    if args.json:
        out = model.as_dict()
        out["cross_coupling"] = {k: v.tolist() for k, v in model.cross_coupling().items()}
        print_json(out)
    else:
        print(format_full(model))
        if npz is not None:
            print(f"npz: {npz}")
    return 0


#: The states ``--compare`` reports for each doublet.
REPORTED = {"elevator": ("alpha_rad", "q_rad_s", "theta_rad", "vt_fps"),
            "aileron": ("p_rad_s", "phi_rad", "beta_rad", "r_rad_s"),
            "rudder": ("beta_rad", "r_rad_s", "p_rad_s", "phi_rad")}


def _compare(args, condition) -> int:
    from gtm_adaptive.modes.analysis import all_cases, damage_for
    from gtm_adaptive.modes.doublet import fit_check, respond
    from gtm_adaptive.plots.modes import doublet_comparison

    damage = damage_from_args(args)
    if args.cases is not None and damage is not None:
        raise UserError("--case and --damage: give one of them")
    if args.cases is not None:
        from gtm_adaptive.commands.modes import parse_cases

        cases = parse_cases(args.cases)
    else:
        cases = [damage.case.name] if damage is not None else list(all_cases())
    out = output_folder(args.out, "--out")
    dt = 1.0 / args.rate_hz
    severity = damage.severity if damage is not None else 1.0
    results = []
    for case in cases:
        dmg = damage_for(case, severity)
        responses = respond(condition, dmg, dt=dt)
        fig = doublet_comparison(
            out / f"compare-{case}.png", responses,
            f"{case}: doublets on the nonlinear aircraft (JSBSim, {args.rate_hz:g} Hz) and on "
            f"its linear model, {condition.describe()}")
        entry = {"case": case, "figure": str(out / fig), "doublets": []}
        for r in responses:
            entry["doublets"].append({
                "surface": r.doublet.surface, "amplitude_deg": r.doublet.amplitude_deg,
                "peak": {s: r.peak(s) for s in REPORTED[r.doublet.surface]},
                "rms_difference": {s: r.rms_difference(s) for s in REPORTED[r.doublet.surface]}})
        if args.fit:
            entry["fit"] = fit_check(condition, dmg, dt=dt)
        results.append(entry)
    if args.json:
        print_json({"condition": condition.describe(), "rate_hz": args.rate_hz,
                    "cases": results})
        return 0
    print(f"Doublets on the nonlinear aircraft ({args.rate_hz:g} Hz) and on its linear model, "
          f"{condition.describe()}: the largest deviation of each state from the trim and the "
          "RMS difference of the linear model's (deg, deg/s, ft/s)")
    for e in results:
        print(f"  {e['case']}  (figure {e['figure']})")
        for d in e["doublets"]:
            cells = []
            for s in REPORTED[d["surface"]]:
                k = 1.0 if s == "vt_fps" else math.degrees(1.0)
                cells.append(f"{s} {d['peak'][s] * k:.3g} / {d['rms_difference'][s] * k:.2g}")
            print(f"    {d['surface']:<8} ±{d['amplitude_deg']:g}°: " + ", ".join(cells))
        for f in e.get("fit", []):
            cells = [f"{k} {f['fitted'][k]:.4g} (linear {f['linear'].get(k, math.nan):.4g}, "
                     f"{100 * f['error'][k]:+.1f} %)" for k in f["fitted"]]
            print(f"    fitted {f['mode']:<13} " + ", ".join(cells))
    return 0
