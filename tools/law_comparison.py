"""The adaptive laws side by side on the default damaged scenario: tolerated delay, BLSA estimate
and tracking, for a fixed gain and metrics-driven.

For each registered law this flies ``scenarios/damaged_metrics_driven.toml`` with
``adaptation.law`` set, once with ``adaptation.mode = "fixed"`` (Gamma = 1000; L1 its default
filter bandwidth ``omega_c_rad_s``) and once metrics-driven at the scenario's 45 deg target,
and prints a Markdown table of:

- the tolerated added delay (:func:`gtm_adaptive.delay_margin.search`, whole flights, the
  stability criterion of :mod:`gtm_adaptive.outcome`);
- the BLSA time-delay-margin estimate (median over the windows after the first, from the
  flight without added delay; L1: of its loop ``L0``);
- the RMS rate-tracking error per axis of the flight without added delay (deg/s).

A study of some tens of seconds on 2 cores (``--workers`` probes at once)::

    python tools/law_comparison.py [--laws mrac,sigma] [--set KEY=VALUE ...] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCENARIO = HERE.parent / "scenarios" / "damaged_metrics_driven.toml"


def compare(law: str, mode: str, extra: list[str], workers: int) -> dict:
    """One row: fly the law in ``mode`` without added delay, then search its tolerated delay."""
    from gtm_adaptive.delay_margin import search
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.outcome import median_tdm_estimate
    from gtm_adaptive.scenario import load_scenario
    from gtm_adaptive.summary import summarize

    sc = load_scenario(str(SCENARIO), [f"adaptation.law={law}", f"adaptation.mode={mode}",
                                        *extra])
    flight = Flight(sc)
    status = flight.run()
    summary = summarize(flight.data, status.as_dict())
    windows = flight.data.windows.get("q", [])
    tdm = median_tdm_estimate({a: [r["tdm_est_s"] for _, r in rows]
                               for a, rows in flight.data.windows.items()})
    gains = [r["gamma"] for _, r in windows[1:]]
    result = search(sc, workers=workers)
    return {
        "law": law, "mode": mode, "status": status.status,
        "gain_median": sorted(gains)[len(gains) // 2] if gains else None,
        "pm_est_deg": [min(r["pm_est_deg"] for _, r in windows[1:]),
                       max(r["pm_est_deg"] for _, r in windows[1:])] if gains else None,
        "tdm_estimate_s": tdm, "tolerated_delay_s": result.tolerated_delay_s,
        "bracket_s": list(result.bracket_s), "rms_error_dps": summary["rms_error_dps"],
    }


def main(argv=None) -> int:
    from gtm_adaptive.fcc.laws import law_names

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--laws", default=",".join(law_names()))
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    laws = [x for x in args.laws.split(",") if x]
    unknown = [x for x in laws if x not in law_names()]
    if unknown:
        print(f"--laws: unknown {', '.join(unknown)}; known: {', '.join(law_names())}",
              file=sys.stderr)
        return 2
    rows = [compare(law, mode, args.set, args.workers)
            for law in laws for mode in ("fixed", "tuned")]
    if args.json:
        print(json.dumps(rows, indent=1))
        return 0
    print("| law | gain | gain (median) | tolerated delay (s) | BLSA TDM estimate (s) | "
          "phase margin est. (deg) | RMS error p / q / r (deg/s) |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        gain = "fixed" if r["mode"] == "fixed" else "metrics-driven 45 deg"
        rms = " / ".join(f"{r['rms_error_dps'][a]:.3f}" for a in "pqr")
        hi = r["bracket_s"][1]
        pm = "" if r["pm_est_deg"] is None else f"{r['pm_est_deg'][0]:.2f}-{r['pm_est_deg'][1]:.2f}"
        print(f"| {r['law']} | {gain} | {r['gain_median']:.4g} | {r['tolerated_delay_s']:.3f} "
              f"(first unstable {hi if hi is None else f'{hi:.3f}'}) | "
              f"{r['tdm_estimate_s']:.4f} | {pm} | {rms} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
