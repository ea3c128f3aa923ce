"""Draw a recorded flight against time: the picture of a flight in the documentation.

    python tools/flight_plot.py FLIGHT.mcap --out flight.png [--signal rates|uad|err]

Reads a log written by ``gtm-adaptive fly`` (:func:`gtm_adaptive.read_flight`) and draws it with
the report's own plotting functions (:mod:`gtm_adaptive.plots.flights`): ``rates`` (default) the
body rates p, q, r against the command and the reference model, ``uad`` the adaptive signal,
``err`` the tracking error ω_m − ω in deg/s. The documentation's ``docs/_static/first-flight.png``
is this tool's picture of the default flight::

    gtm-adaptive fly --mcap first-flight.mcap
    python tools/flight_plot.py first-flight.mcap --out docs/_static/first-flight.png

Exit code: 0 the picture was written, 2 bad input (a log that cannot be read, an output that
cannot be written).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path


def draw(log: str | Path, out: str | Path, signal: str = "rates") -> Path:
    """Draw the flight of ``log`` into the PNG ``out`` and return its path."""
    from gtm_adaptive import read_flight
    from gtm_adaptive.plots import COLORS, flights

    rec = read_flight(log)
    name = rec.scenario_name or Path(log).stem
    status = (rec.status or {}).get("status", "unknown")
    runs = [(rec.data, f"{name} ({status})", COLORS["adjusted"])]
    out = Path(out)
    if signal == "rates":
        flights.rates(out, runs, f"{name}: body rates against the command and the reference "
                                 "model")
    elif signal == "uad":
        flights.signal(out, runs, "uad", "u_ad, {name} (rad/s^2)",
                       f"{name}: adaptive control signal u_ad per axis")
    elif signal == "err":
        flights.signal(out, runs, "err", "tracking error {axis}_m - {axis} (deg/s)",
                       f"{name}: rate tracking error per axis", scale=180.0 / math.pi)
    else:
        raise ValueError(f"unknown signal {signal!r}; allowed: rates, uad, err")
    return out


def main(argv: list[str] | None = None) -> int:
    from gtm_adaptive.errors import UserError

    ap = argparse.ArgumentParser(prog="python tools/flight_plot.py",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("log", metavar="FLIGHT.mcap", help="a log written by gtm-adaptive fly")
    ap.add_argument("--out", required=True, metavar="FILE.png", help="the picture to write")
    ap.add_argument("--signal", choices=("rates", "uad", "err"), default="rates",
                    help="what to draw (default: rates)")
    args = ap.parse_args(argv)
    try:
        path = draw(args.log, args.out, args.signal)
    except (UserError, OSError) as exc:
        print(f"flight_plot: error: {exc}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
