"""The turbulence of a long flight against MIL-F-8785C: sigma_u, sigma_v, sigma_w of the logged
turbulence velocities beside what the specification gives for the altitude and severity.

Flies a scenario (default ``scenarios/nominal.toml``, the undamaged aircraft on ideal sensors,
which the FCC holds for 10 minutes) in JSBSim's turbulence (default: Dryden, moderate, seed 1)
for a long record (default 600 s, the 10 minutes the statistics are judged on) and reads the
disturbance channel
(``/atmosphere``: JSBSim's turbulence velocities in the mean wind's north-east-down axes). The
reference is :func:`gtm_adaptive.plant.atmosphere.mil_turbulence` at the flight's mean altitude;
the uncertainty a record of that length allows is
:func:`gtm_adaptive.plant.atmosphere.sigma_record_uncertainty` (scale lengths over the mean
airspeed). A component agrees when it lies within 3 of those standard deviations::

    python tools/turbulence_statistics.py                       # 10 minutes, moderate, seed 1
    python tools/turbulence_statistics.py --severity severe --model tustin --seed 7
    python tools/turbulence_statistics.py --duration-s 1200 --json

Exit code 0 when every component agrees, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "scenarios" / "nominal.toml"
AGREE_SIGMAS = 3.0


def statistics(data, scenario) -> dict:
    """The measured and specified intensities of a flight's turbulence (``data`` a
    :class:`~gtm_adaptive.flightdata.FlightData` with the disturbance channel)."""
    from gtm_adaptive.flightdata import AIRCRAFT, ATMOSPHERE
    from gtm_adaptive.plant.atmosphere import mil_turbulence, sigma_record_uncertainty

    t = scenario.atmosphere.turbulence
    record_s = float(data.t[data.n - 1] - data.t[0])
    altitude = float(np.mean(data.column(AIRCRAFT, "altitude_ft")))
    airspeed = float(np.mean(data.column(AIRCRAFT, "vt_fps")))
    mil = mil_turbulence(altitude, t.index, t.w20_kt)
    rows = {}
    for c, axis in (("u", "north"), ("v", "east"), ("w", "down")):
        x = data.column(ATMOSPHERE, f"turb_{axis}_fps")
        sigma = float(np.std(x))
        want = mil[f"sigma_{c}"]
        rel = sigma_record_uncertainty(t.model, c, mil["L_w" if c == "w" else "L_u"], airspeed,
                                       record_s)
        dev = (sigma / want - 1.0) / rel if want > 0 else float("nan")
        rows[c] = {"sigma_fps": sigma, "mil_sigma_fps": want, "ratio": sigma / want,
                   "record_rel_std": rel, "deviation_in_std": dev,
                   "agrees": bool(abs(dev) <= AGREE_SIGMAS)}
    return {"model": t.model, "severity": t.severity, "index": t.index, "seed": t.seed,
            "record_s": record_s, "mean_altitude_ft": altitude, "mean_airspeed_fps": airspeed,
            "L_u_ft": mil["L_u"], "L_w_ft": mil["L_w"], "components": rows}


def main(argv: list[str] | None = None) -> int:
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import load_scenario

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", nargs="?", default=str(DEFAULT))
    ap.add_argument("--duration-s", type=float, default=600.0, help="record length (s)")
    ap.add_argument("--model", default="dryden", help="atmosphere.turbulence.model")
    ap.add_argument("--severity", default="moderate",
                    help="atmosphere.turbulence.severity (a level or its row 1..7)")
    ap.add_argument("--seed", type=int, default=1, help="atmosphere.turbulence.seed")
    ap.add_argument("--set", dest="overrides", action="append", default=[],
                    metavar="KEY=VALUE", help="override a scenario value")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    args = ap.parse_args(argv)
    severity = args.severity if not args.severity.isdigit() else int(args.severity)
    sc = load_scenario(args.scenario, [
        f"duration_s={args.duration_s}", f"atmosphere.turbulence.model={args.model}",
        f"atmosphere.turbulence.severity={json.dumps(severity)}",
        f"atmosphere.turbulence.seed={args.seed}", *args.overrides])
    if sc.atmosphere.turbulence.model == "none":
        print("no turbulence to measure (atmosphere.turbulence.model = \"none\")",
              file=sys.stderr)
        return 2
    flight = Flight(sc)
    status = flight.run()
    out = {"status": status.status, **statistics(flight.data, sc)}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{out['model']} turbulence, severity {out['severity']} (row {out['index']}), "
              f"seed {out['seed']}: {out['record_s']:.0f} s at {out['mean_altitude_ft']:,.0f} ft "
              f"mean, {out['mean_airspeed_fps']:.0f} ft/s; L_u = {out['L_u_ft']:.0f} ft, "
              f"L_w = {out['L_w_ft']:.0f} ft; flight {status.status}")
        print(f"{'':4}{'sigma':>10}{'MIL':>10}{'ratio':>8}{'1 std':>8}{'dev':>8}")
        for c, r in out["components"].items():
            print(f"{c:4}{r['sigma_fps']:10.3f}{r['mil_sigma_fps']:10.3f}{r['ratio']:8.3f}"
                  f"{r['record_rel_std']:8.3f}{r['deviation_in_std']:8.2f}"
                  f"  {'agrees' if r['agrees'] else 'DIFFERS'}")
        print(f"(sigma in ft/s; '1 std' the relative standard deviation a record this long "
              f"allows; agreement within {AGREE_SIGMAS:g} of them)")
    return 0 if all(r["agrees"] for r in out["components"].values()) else 1


if __name__ == "__main__":
    sys.exit(main())
