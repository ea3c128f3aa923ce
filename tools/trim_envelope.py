"""Trim of the aircraft over the envelope a transport flies, nominal and every damage case.

Altitude 5,000-35,000 ft and Mach 0.4-0.8 (the scenarios' ``trim`` table allows more); each point
is trimmed with JSBSim's own trim (:func:`gtm_adaptive.plant.trim`). Prints one markdown table:
a row per flight condition, a column per configuration, each cell ``alpha / throttle /
stabilizer`` or why the trim fails, with the lift coefficient the condition asks for
(``CL_req = W / (qbar S)``, undamaged weight), which explains most failures: the table's lift
peaks near CL 0.99.

Usage::

    python tools/trim_envelope.py            # the table of aircraft/gtm/README.md
    python tools/trim_envelope.py --json     # every trim as JSON
"""

from __future__ import annotations

import argparse
import json
import sys

from gtm_adaptive.errors import TrimError
from gtm_adaptive.plant import FlightCondition, load_fdm, set_condition, trim
from gtm_adaptive.plant.damage import Damage, case_names

ALTITUDES_FT = (5000.0, 15000.0, 25000.0, 35000.0)
MACHS = (0.4, 0.5, 0.6, 0.7, 0.8)


def required_cl(condition: FlightCondition) -> float:
    """The lift coefficient level flight at ``condition`` asks of the undamaged aircraft."""
    fdm = load_fdm()
    set_condition(fdm, condition)
    return fdm["inertia/weight-lbs"] / (fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"])


def reason(exc: TrimError) -> str:
    text = str(exc)
    if "lift cannot balance weight" in text:
        return "no trim: lift (beyond CL max)"
    if "thrust cannot balance drag" in text or "throttle is at its limit" in text:
        return "no trim: thrust"
    if "stabilizer" in text:
        return "no trim: stabilizer"
    return "no trim"


def envelope(altitudes=ALTITUDES_FT, machs=MACHS) -> list[dict]:
    """Every condition x configuration: the trim or why it fails."""
    configs = [None, *case_names()]
    rows = []
    for alt in altitudes:
        for mach in machs:
            cond = FlightCondition(alt, mach)
            row = {"altitude_ft": alt, "mach": mach, "cl_required": required_cl(cond),
                   "trims": {}}
            for case in configs:
                damage = Damage.named(case) if case else None
                try:
                    r = trim(load_fdm(), cond, damage=damage)
                    row["trims"][case or "nominal"] = {
                        "alpha_deg": r.alpha_deg, "throttle": r.throttle,
                        "stabilizer_deg": r.stabilizer_deg, "ok": True}
                except TrimError as exc:
                    row["trims"][case or "nominal"] = {"ok": False, "reason": reason(exc),
                                                       "message": str(exc)}
            rows.append(row)
    return rows


def markdown(rows: list[dict]) -> str:
    configs = list(rows[0]["trims"])
    lines = ["| altitude, Mach | CL req | " + " | ".join(configs) + " |",
             "|---|---|" + "---|" * len(configs)]
    for row in rows:
        cells = []
        for c in configs:
            t = row["trims"][c]
            cells.append(f"{t['alpha_deg']:.1f}° / {t['throttle']:.2f} / "
                         f"{t['stabilizer_deg']:+.1f}°" if t["ok"] else t["reason"])
        lines.append(f"| {row['altitude_ft']:,.0f} ft, {row['mach']:.1f} | "
                     f"{row['cl_required']:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", action="store_true", help="print every trim as JSON")
    args = ap.parse_args(argv)
    rows = envelope()
    if args.json:
        json.dump(rows, sys.stdout, indent=2)
        print()
    else:
        print(markdown(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
