"""``gtm-adaptive linearize [SCENARIO]``: the angular-rate model at a trim (paper eq 19).

omega_dot = A1 omega + A2 sigma + B delta, omega = [p, q, r] rad/s, sigma = [alpha, beta, phi,
throttle] (rad, norm), delta = [aileron, elevator, rudder] rad of command. The condition comes
from the scenario's ``[trim]`` table, from the flags, or the design point 15,000 ft, Mach 0.6.
"""

from __future__ import annotations

import argparse

import numpy as np

from gtm_adaptive.commands._common import print_json
from gtm_adaptive.commands.trim import (
    add_condition_arguments,
    condition_from_args,
    damage_from_args,
    format_trim,
)


def add_parser(sub) -> None:
    p = sub.add_parser("linearize", help="linear angular-rate model (A1, A2, B) at a trim",
                       description=__doc__.split("\n\n")[0])
    add_condition_arguments(p)
    p.set_defaults(func=run)


def _matrix(name: str, m: np.ndarray, rows: list[str], cols: list[str]) -> str:
    head = f"  {name:<8}" + "".join(f"{c:>12}" for c in cols)
    body = [f"  {r:<8}" + "".join(f"{v:12.5g}" for v in row) for r, row in zip(rows, m)]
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


def run(args: argparse.Namespace) -> int:
    from gtm_adaptive.plant import linearize

    model = linearize(condition_from_args(args), damage=damage_from_args(args))
    if args.json:
        print_json(model.as_dict())
    else:
        print(format_model(model))
    return 0
