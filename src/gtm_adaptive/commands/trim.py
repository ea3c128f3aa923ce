"""``gtm-adaptive trim [SCENARIO]``: trim the aircraft at a flight condition and print the trim.

The condition comes from the scenario's ``[trim]`` table, from the flags, or (neither given)
the design point 15,000 ft, Mach 0.6; flags override the scenario.
"""

from __future__ import annotations

import argparse

from gtm_adaptive.commands._common import plain_text, print_json
from gtm_adaptive.errors import UserError
from gtm_adaptive.plant.damage import DEFAULT_CASE, case_names


def add_condition_arguments(p: argparse.ArgumentParser) -> None:
    """Flight-condition arguments shared by ``trim`` and ``linearize``."""
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="scenario TOML file whose [trim] table gives the condition")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario value (with SCENARIO), e.g. --set trim.mach=0.5")
    p.add_argument("--altitude-ft", type=float, metavar="FT",
                   help="pressure altitude, ft (default 15000)")
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--mach", type=float, help="Mach number (default 0.6)")
    speed.add_argument("--kcas", type=float, metavar="KT", help="calibrated airspeed, kt")
    p.add_argument("--bank-deg", type=float, metavar="DEG",
                   help="bank of a steady coordinated turn, deg (> 0 right; default 0)")
    p.add_argument("--gamma-deg", type=float, metavar="DEG",
                   help="flight-path angle, deg (> 0 climbing; default 0)")
    damage = p.add_mutually_exclusive_group()
    damage.add_argument("--damage", metavar="CASE", choices=case_names(),
                        help="trim the aircraft with this damage case: "
                             + ", ".join(case_names()))
    damage.add_argument("--damaged", action="store_true",
                        help=f"the same as --damage {DEFAULT_CASE} (the 25 %% left wing-tip loss)")
    p.add_argument("--severity", type=float, metavar="S", default=None,
                   help="severity of the damage, 0..1 (default 1, or the scenario's "
                        "damage.severity)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def condition_from_args(args: argparse.Namespace):
    """The :class:`~gtm_adaptive.plant.FlightCondition` the arguments ask for."""
    from gtm_adaptive.plant import FlightCondition

    altitude, mach, kcas, bank, gamma = 15000.0, 0.6, None, 0.0, 0.0
    if args.overrides and not args.scenario:
        raise UserError("--set changes a scenario: give the SCENARIO file too, or set the "
                        "condition with --altitude-ft and --mach/--kcas")
    if args.scenario:
        from gtm_adaptive.scenario import load_scenario

        tr = load_scenario(args.scenario, overrides=args.overrides).trim
        altitude, mach, kcas = tr.altitude_ft, tr.mach, tr.kcas
        bank, gamma = tr.bank_deg, tr.gamma_deg
    if args.altitude_ft is not None:
        altitude = args.altitude_ft
    if args.mach is not None:
        mach, kcas = args.mach, None
    if args.kcas is not None:
        mach, kcas = None, args.kcas
    if args.bank_deg is not None:
        bank = args.bank_deg
    if args.gamma_deg is not None:
        gamma = args.gamma_deg
    return FlightCondition(altitude_ft=altitude, mach=mach, kcas=kcas, bank_deg=bank,
                           gamma_deg=gamma)


def damage_from_args(args: argparse.Namespace):
    """The :class:`~gtm_adaptive.plant.damage.Damage` the arguments ask for, or None."""
    from gtm_adaptive.plant.damage import Damage

    name = args.damage or (DEFAULT_CASE if args.damaged else None)
    if name is None:
        if args.severity is not None:
            raise UserError("--severity needs --damage CASE (or --damaged)")
        return None
    severity = args.severity
    if severity is None:
        severity = 1.0
        if args.scenario:
            from gtm_adaptive.scenario import load_scenario

            severity = load_scenario(args.scenario, overrides=args.overrides).damage.severity
    if not (0.0 <= severity <= 1.0):
        raise UserError(f"--severity {severity:g}: allowed: 0 <= severity <= 1")
    return Damage.named(name, severity)


def add_parser(sub) -> None:
    p = sub.add_parser("trim", help="trim the aircraft at a flight condition",
                       description=plain_text(__doc__.split("\n\n")[0]))
    add_condition_arguments(p)
    p.set_defaults(func=run)


ROWS = (
    ("altitude_ft", "altitude", "ft", "{:,.0f}"),
    ("mach", "Mach", "", "{:.3f}"),
    ("vc_kts", "calibrated airspeed", "kt", "{:.1f}"),
    ("vt_fps", "true airspeed", "ft/s", "{:.1f}"),
    ("qbar_psf", "dynamic pressure", "psf", "{:.1f}"),
    ("weight_lbs", "weight", "lb", "{:,.0f}"),
    ("alpha_deg", "angle of attack", "deg", "{:.3f}"),
    ("beta_deg", "sideslip", "deg", "{:.3f}"),
    ("theta_deg", "pitch attitude", "deg", "{:.3f}"),
    ("phi_deg", "bank", "deg", "{:.3f}"),
    ("gamma_deg", "flight-path angle", "deg", "{:.3f}"),
    ("p_deg_s", "roll rate", "deg/s", "{:.4f}"),
    ("q_deg_s", "pitch rate", "deg/s", "{:.4f}"),
    ("r_deg_s", "yaw rate", "deg/s", "{:.4f}"),
    ("CL", "lift coefficient", "", "{:.4f}"),
    ("throttle", "throttle", "norm", "{:.4f}"),
    ("stabilizer_deg", "stabilizer (TE down +)", "deg", "{:.3f}"),
    ("elevator_deg", "elevator (TE down +)", "deg", "{:.3f}"),
    ("aileron_deg", "aileron (roll right +)", "deg", "{:.3f}"),
    ("rudder_deg", "rudder", "deg", "{:.3f}"),
)


def format_trim(result) -> str:
    """The trim as a readable table."""
    d = result.as_dict()
    state = (f"damaged: {result.damage_case} at severity {result.damage_severity:g}"
             if result.damaged else "undamaged")
    lines = [f"Trim, {state}"]
    for key, label, unit, fmt in ROWS:
        lines.append(f"  {label:<26} {fmt.format(d[key]):>12} {unit}")
    lines.append("  residual accelerations    "
                 f"udot {d['udot']:.1e}  vdot {d['vdot']:.1e}  wdot {d['wdot']:.1e} ft/s^2,  "
                 f"pdot {d['pdot']:.1e}  qdot {d['qdot']:.1e}  rdot {d['rdot']:.1e} rad/s^2")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from gtm_adaptive.plant import load_fdm, trim

    condition = condition_from_args(args)
    result = trim(load_fdm(), condition, damage=damage_from_args(args))
    if args.json:
        print_json(result.as_dict())
    else:
        print(format_trim(result))
    return 0
