"""Where the CPU time of one campaign case goes, per adaptive law (delay-margin searches).

Runs one case of the shipped delay-margin campaign (``scenarios/campaigns/delay_margins.toml``)
per law, in this process, after a warm-up case of the same law (imports, compiled kernels,
stored models), and splits its CPU time (``time.process_time``, exclusive of nested parts) into

- ``setup``: parsing the probes' scenarios, building the flight (plant, FCC), loading and
  trimming the aircraft (``Flight.__init__``, ``Flight.reset``, ``parse_scenario``);
- ``tuner``: the metrics tuner's work at the windows' ends (margins of the window, the gain of
  the next: ``_WindowedGain.end_window``);
- ``flight``: the stepping (``Flight.run`` less the tuner inside it);
- ``other``: the rest (judging the flights, their activity, the search's bookkeeping).

Usage::

    python tools/case_cost.py                       # every law, severity 1.0, seed 0
    python tools/case_cost.py --laws sigma emod --severity 0.5 --seed 3 --json
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import sys
import time

os.environ.setdefault("GTM_ADAPTIVE_JIT", "1")

from gtm_adaptive.campaign import engine
from gtm_adaptive.campaign.measures import run_case
from gtm_adaptive.campaign.spec import load_campaign
from gtm_adaptive.paths import scenarios_dir

CAMPAIGN = "campaigns/delay_margins.toml"
PARTS = ("setup", "tuner", "flight", "other")

_acc: dict[str, float] = dict.fromkeys(PARTS, 0.0)
_stack: list[list] = []


def _timed(part: str, func):
    """``func`` with its CPU time, less that of timed calls inside it, added to ``part``."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        t0 = time.process_time()
        _stack.append([part, 0.0])
        try:
            return func(*args, **kwargs)
        finally:
            _, inner = _stack.pop()
            spent = time.process_time() - t0
            _acc[part] += spent - inner
            if _stack:
                _stack[-1][1] += spent

    return wrapper


def instrument() -> None:
    from gtm_adaptive import flight, scenario
    from gtm_adaptive.delay_margin import __dict__ as dm  # noqa: F401 - module loaded
    from gtm_adaptive.fcc import tuner
    from gtm_adaptive.scenario import loading

    flight.Flight.__init__ = _timed("setup", flight.Flight.__init__)
    flight.Flight.reset = _timed("setup", flight.Flight.reset)
    flight.Flight.run = _timed("flight", flight.Flight.run)
    tuner._WindowedGain.end_window = _timed("tuner", tuner._WindowedGain.end_window)
    parse = _timed("setup", loading.parse_scenario)
    loading.parse_scenario = parse
    scenario.parse_scenario = parse


def _override(case, key: str) -> str:
    for o in case.overrides:
        k, _, v = o.partition("=")
        if k == key:
            return v.strip('"')
    return ""


def measure(law: str, severity: float, seed: int) -> dict:
    campaign = load_campaign(scenarios_dir() / CAMPAIGN)
    cases = [c for c in campaign.cases() if _override(c, "adaptation.law") == law
             and float(_override(c, "damage.severity")) == severity]
    if not cases:
        raise SystemExit(f"--laws: no case of law {law!r} at severity {severity:g}")
    case = next((c for c in cases if _override(c, "sensors.seed") == str(seed)), None)
    if case is None:
        raise SystemExit(f"--seed: no case with sensors.seed = {seed}")
    warm = next(c for c in cases if c is not case)
    run_case(engine.payload(warm, campaign))
    for k in PARTS:
        _acc[k] = 0.0
    c0, t0 = time.process_time(), time.perf_counter()
    row = run_case(engine.payload(case, campaign))
    cpu, wall = time.process_time() - c0, time.perf_counter() - t0
    parts = dict(_acc)
    parts["other"] = cpu - sum(parts[k] for k in PARTS if k != "other")
    return {"law": law, "severity": severity, "seed": seed, "status": row["case.status"],
            "tolerated_delay_s": row.get("delay_margin.tolerated_delay_s"),
            "n_probes": row.get("delay_margin.n_probes"), "cpu_s": cpu, "wall_s": wall,
            **{f"{k}_s": v for k, v in parts.items()}}


def main(argv: list[str] | None = None) -> int:
    from gtm_adaptive.fcc.laws import law_names

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--laws", nargs="*", default=None, help="laws (default: every registered)")
    p.add_argument("--severity", type=float, default=1.0, help="damage.severity (default 1.0)")
    p.add_argument("--seed", type=int, default=0, help="sensors.seed (default 0)")
    p.add_argument("--json", action="store_true", help="one JSON object a line")
    a = p.parse_args(argv)
    instrument()
    laws = a.laws or list(law_names())
    total = dict.fromkeys(("cpu_s", *(f"{k}_s" for k in PARTS)), 0.0)
    for law in laws:
        r = measure(law, a.severity, a.seed)
        for k in total:
            total[k] += r[k]
        if a.json:
            print(json.dumps(r))
        else:
            print(f"{law:>10}: {r['cpu_s']:.2f} CPU-s ({r['wall_s']:.2f} s wall), "
                  + ", ".join(f"{k} {r[f'{k}_s']:.2f}" for k in PARTS)
                  + f"; {r['n_probes']} probes, tolerated {r['tolerated_delay_s']:.4f} s",
                  flush=True)
    if not a.json:
        n = len(laws)
        print(f"{'mean':>10}: {total['cpu_s'] / n:.2f} CPU-s, "
              + ", ".join(f"{k} {total[f'{k}_s'] / n:.2f}" for k in PARTS)
              + f"; 1-minute load average {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
