"""Digests of the shipped scenarios' flights: the values of the log and the summary of each.

The regression test (``tests/project/test_regression.py``) flies every shipped scenario and compares
these digests with ``tests/data/regression_digests.json``. A change that is meant to change
flights (a new aerodynamic model, a fixed bug) regenerates them on purpose::

    python tools/regression_digests.py --write

and says so in its commit message. Without ``--write`` the tool prints the digests and whether
they match the stored ones.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
STORED = HERE.parent / "tests" / "data" / "regression_digests.json"


def values_digest(log_path: str | Path) -> str:
    """SHA-256 over every value a log reads back (:func:`gtm_adaptive.flightlog.read_flight`):
    the step channels' times and rows (every channel the flight logged: those of every flight,
    and ``/measured`` and ``/atmosphere`` when it has them), bit for bit, the tuner windows and
    the events. Equal for two logs of the same flight, whatever their encoding, time base,
    metadata and attachments, so a change of the log's format leaves it alone and a change of
    the flight does not."""
    import numpy as np

    from gtm_adaptive.flightdata import TUNER_FIELDS
    from gtm_adaptive.flightlog import read_flight

    rec = read_flight(log_path)
    data = rec.data
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(data.times(), dtype="<f8").tobytes())
    for spec in data.channels:
        h.update(json.dumps([spec.topic, *spec.fields]).encode())
        h.update(np.ascontiguousarray(data.arrays[spec.topic][: data.n], dtype="<f8").tobytes())
    for axis in sorted(rec.windows):
        for row in rec.windows[axis]:
            h.update(axis.encode())
            h.update(np.array([row["t_s"], *(row[f] for f in TUNER_FIELDS)], "<f8").tobytes())
    for t, kind, detail in rec.events:
        h.update(np.array([t], "<f8").tobytes())
        h.update(json.dumps([kind, detail], sort_keys=True, allow_nan=True).encode())
    return h.hexdigest()


def flight_digests(scenario_path: Path) -> dict[str, str]:
    """Fly one scenario with an in-process MCAP log; digest its messages and its summary.

    Returns
    -------
    dict
        ``log_values``: :func:`values_digest` of the log; ``summary``: SHA-256 of the summary
        as canonical JSON; ``steps`` and ``status`` as text, so that a mismatch is readable.
    """
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.flightlog import McapSink
    from gtm_adaptive.scenario import load_scenario
    from gtm_adaptive.summary import summarize

    sc = load_scenario(scenario_path)
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "flight.mcap"
        flight = Flight(sc, sinks=[McapSink(log, background=False)])
        status = flight.run()
        values = values_digest(log)
    summary = summarize(flight.data, status.as_dict(), flight.delta_max, flight.dt)
    text = json.dumps(summary, sort_keys=True, allow_nan=True)
    return {"status": status.status, "steps": str(status.steps),
            "log_values": values, "summary": hashlib.sha256(text.encode()).hexdigest()}


def all_digests() -> dict[str, dict[str, str]]:
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import shipped_scenarios

    return {name: flight_digests(scenarios_dir() / name) for name in shipped_scenarios()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--write", action="store_true",
                    help=f"store the digests in {STORED.relative_to(HERE.parent)}")
    args = ap.parse_args(argv)
    digests = all_digests()
    print(json.dumps(digests, indent=2))
    if args.write:
        STORED.write_text(json.dumps(digests, indent=2, sort_keys=True) + "\n")
        print(f"written to {STORED}", file=sys.stderr)
        return 0
    stored = json.loads(STORED.read_text()) if STORED.exists() else {}
    same = stored == digests
    print("matches the stored digests" if same else "DIFFERS from the stored digests",
          file=sys.stderr)
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
