"""``gtm-adaptive delay-margin SCENARIO``: the largest added transport delay the flight tolerates.

Bisects the delay added between the FCC's surface commands and the aircraft (paper §V, Fig 10
left), each probe a whole flight of the scenario, probes in parallel over the machine's cores, down
to ``--resolution-s`` (or one step, if larger). The probes each round flies depend only on the
results so far, so the result does not depend on ``--workers``. The stability criterion of a probe is printed
with the result (see :mod:`gtm_adaptive.delay_margin`). The last stable and the first unstable
flights are kept as MCAP files (``--keep``). ``--json`` prints ``tolerated_delay_s``,
``bracket_s`` (stable, unstable), ``tdm_estimate_s`` (the BLSA estimate of the same flight without
delay), ``probes`` (each with its ``verdict`` and ``verdict_reason``), ``criterion``, ``plant``
and ``logs``.

``--plant linear-nominal`` flies the same FCC against the linear rate model with the undamaged
dynamics, which the dynamic inversion cancels exactly (the ideal plant of the BLSA open loop,
eq 30), and the damage only as its moment step (a matched constant uncertainty);
``--plant linear-damaged`` against the damaged linear model from the damage time (the paper's
own setting). Both hold alpha, beta, phi at trim and have no actuator rate limits.
``--plant linear-full`` flies the full linear model of the rigid aircraft (``linearize --full``:
speed, alpha, pitch, sideslip, bank, heading, rates, altitude), damaged from the damage time.

In disturbed air (``sensors.noise``) each probe is judged against the same seed's flight
without added delay, and ``--seeds N`` (seeds 0 to N-1) or ``--seed-list A,B,...`` searches once
per seed, every random draw of a seed's flights seeded from it (the flights of a seed differ only
in the added delay): it prints the tolerated delay per seed, the median and the 5-95 % range
(``--json``: ``median_s``, ``p05_s``, ``p95_s``, ``per_seed``, ``searches``). The numbers do
not depend on ``--workers``.

Exit code: 0 a delay was bracketed, 1 the flight is unstable already without added delay, 2 bad
input, 130 interrupted.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from gtm_adaptive.assembly import plant_title
from gtm_adaptive.commands._common import (
    Progress,
    add_scenario_arguments,
    load_scenario_arg,
    output_folder,
    plain_text,
    print_json,
    sigterm_as_interrupt,
)
from gtm_adaptive.delay_margin import OVERSUBSCRIBE, PARALLEL_PROBES, PLANTS, default_workers
from gtm_adaptive.errors import UserError
from gtm_adaptive.scenario import is_disturbed
from gtm_adaptive.scenario.seeds import MAX_SEED

DEFAULT_RESOLUTION_S = 0.005
DEFAULT_MAX_DELAY_S = 0.5
#: The largest delay a scenario accepts (``delay_s``).
MAX_DELAY_LIMIT_S = 1.0


def add_parser(sub) -> None:
    p = sub.add_parser(
        "delay-margin",
        help="largest added transport delay the nonlinear flight tolerates (Fig 10)",
        description=plain_text(__doc__.split("\n\n", 1)[1]) if __doc__ else None,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_scenario_arguments(p)
    p.add_argument("--resolution-s", type=float, default=DEFAULT_RESOLUTION_S, metavar="S",
                   help=f"width of the final bracket (default {DEFAULT_RESOLUTION_S:g} s; at "
                        "least one step)")
    p.add_argument("--max-delay-s", type=float, default=DEFAULT_MAX_DELAY_S, metavar="S",
                   help=f"largest delay tried (default {DEFAULT_MAX_DELAY_S:g} s, at most "
                        f"{MAX_DELAY_LIMIT_S:g} s)")
    p.add_argument("--plant", choices=PLANTS.names(), default="jsbsim",
                   help="what the probes fly: the JSBSim aircraft (default), the linear rate "
                        "model with the undamaged dynamics (exactly inverted; the damage as a "
                        "moment step) or the damaged ones, or the full linear model of the "
                        "rigid aircraft, or an installed plugin's plant")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help=f"flights in parallel (default and largest: the cores this process may "
                        f"use, {default_workers()}; a round flies at most {PARALLEL_PROBES}, so "
                        "no more run); the result does not depend on it")
    p.add_argument("--oversubscribe", action="store_true",
                   help=f"allow --workers above the number of cores (up to {OVERSUBSCRIBE} "
                        "times them)")
    keep = p.add_mutually_exclusive_group()
    keep.add_argument("--keep", metavar="DIR",
                      help="folder for the MCAP logs of the last stable and first unstable "
                           "flights (default: <outputs.directory>/delay-margin/)")
    keep.add_argument("--no-keep", action="store_true", help="do not keep any flight log")
    seeds = p.add_mutually_exclusive_group()
    seeds.add_argument("--seeds", type=int, metavar="N",
                       help="in disturbed air: one search per seed 0 .. N-1; prints each seed's "
                            "tolerated delay, the median and the 5-95 %% range")
    seeds.add_argument("--seed-list", metavar="A,B,...",
                       help="as --seeds, with these seeds")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


def check_arguments(resolution_s: float, max_delay_s: float, workers: int | None,
                    dt: float, oversubscribe: bool = False) -> None:
    """Refuse flag values the search cannot use; the message names the flag and what is allowed."""
    if not (math.isfinite(resolution_s) and resolution_s > 0.0):
        raise UserError(f"--resolution-s {resolution_s:g}: allowed: a positive number of seconds "
                        f"(one step is {dt:.6g} s)")
    if not (math.isfinite(max_delay_s) and dt <= max_delay_s + 1e-12
            and max_delay_s <= MAX_DELAY_LIMIT_S):
        raise UserError(f"--max-delay-s {max_delay_s:g}: allowed: {dt:.6g} s (one step) <= "
                        f"--max-delay-s <= {MAX_DELAY_LIMIT_S:g} s")
    if resolution_s > max_delay_s:
        raise UserError(f"--resolution-s {resolution_s:g} is above --max-delay-s "
                        f"{max_delay_s:g}; allowed: a resolution below the largest delay")
    check_workers(workers, oversubscribe)


#: Most seeds one command searches.
MAX_SEEDS = 1000


def seed_list(seeds: int | None, listed: str | None, scenario) -> list[int] | None:
    """The seeds of ``--seeds N`` / ``--seed-list``, or None for neither; refused for a scenario
    without random inputs (every seed would fly the same flights)."""
    if seeds is None and listed is None:
        return None
    flag = "--seeds" if seeds is not None else "--seed-list"
    if seeds is not None:
        if not 1 <= seeds <= MAX_SEEDS:
            raise UserError(f"--seeds {seeds}: allowed: an integer from 1 to {MAX_SEEDS}")
        out = list(range(seeds))
    else:
        try:
            out = [int(x) for x in listed.split(",") if x.strip()]
        except ValueError:
            raise UserError(f"--seed-list {listed!r}: allowed: seeds as whole numbers separated "
                            "by commas (3,5,7)") from None
        if not out or len(out) > MAX_SEEDS or len(set(out)) != len(out) or min(out) < 0 \
                or max(out) > MAX_SEED:
            raise UserError(f"--seed-list {listed!r}: allowed: 1 to {MAX_SEEDS} distinct seeds "
                            f"from 0 to {MAX_SEED}")
    if not is_disturbed(scenario):
        raise UserError(f"{flag}: the scenario has no random input (sensors.noise = false), so "
                        "every seed flies the same flights; allowed: a scenario with "
                        "sensors.noise = true")
    return out


def check_workers(workers: int | None, oversubscribe: bool = False) -> None:
    """``--workers``: at least 1, at most the cores, or :data:`OVERSUBSCRIBE` times them with
    ``--oversubscribe``."""
    if workers is None:
        return
    cores = default_workers()
    most = OVERSUBSCRIBE * cores
    if workers < 1:
        raise UserError(f"--workers {workers}: allowed: an integer from 1 to {cores}")
    if workers > cores and not oversubscribe:
        raise UserError(f"--workers {workers}: this machine lets the process use {cores} cores; "
                        f"allowed: 1 to {cores} (add --oversubscribe to run up to {most})")
    if workers > most:
        raise UserError(f"--workers {workers}: allowed: 1 to {cores}, or with --oversubscribe "
                        f"up to {most} ({OVERSUBSCRIBE} times the {cores} cores this process "
                        "may use)")


def keep_folder(args, scenario) -> Path | None:
    """Where the bracket's flights are written (created now, so a bad path fails before flying)."""
    if args.no_keep:
        return None
    folder = Path(args.keep) if args.keep else Path(scenario.outputs.directory) / "delay-margin"
    return output_folder(folder, "--keep")


def run(args) -> int:
    from gtm_adaptive.delay_margin import search_seeds

    scenario = load_scenario_arg(args)
    dt = scenario.dt_s
    check_arguments(args.resolution_s, args.max_delay_s, args.workers, dt, args.oversubscribe)
    seeds = seed_list(args.seeds, args.seed_list, scenario)
    folder = keep_folder(args, scenario)
    progress = Progress(f"delay margin of {scenario.name}", after_s=0.5, enabled=not args.quiet)
    with sigterm_as_interrupt():
        try:
            result = search_seeds(scenario, seeds if seeds is not None else [None],
                                  resolution_s=args.resolution_s, max_delay_s=args.max_delay_s,
                                  workers=args.workers, keep_dir=folder, progress=progress,
                                  plant=args.plant)
        finally:
            progress.close()
    if seeds is None:
        out = result.results[0].to_json()
        if args.json:
            print_json(out)
        else:
            print(format_result(out, scenario, dt))
        return 1 if out["unstable_without_delay"] else 0
    out = result.to_json()
    if args.json:
        print_json(out)
    else:
        print(format_seeds(out, scenario, dt))
    return 1 if all(r["unstable_without_delay"] for r in out["searches"]) else 0


def format_seeds(d: dict, scenario, dt: float) -> str:
    """Readable text of a search over seeds (the dict of :meth:`SeedsResult.to_json`)."""
    source = scenario.source_name
    lines = [f"delay margin of {scenario.name}" + (f" ({source})" if source != "<string>" else "")
             + f", {len(d['per_seed'])} seeds",
             f"  plant: {plant_title(d['searches'][0].get('plant', 'jsbsim'))}",
             f"  criterion: {d['criterion']}",
             (f"  tolerated added delay: median {d['median_s']:.4f} s, 5-95 % range "
              f"{d['p05_s']:.4f} - {d['p95_s']:.4f} s (min {d['min_s']:.4f}, max "
              f"{d['max_s']:.4f} s)"), "",
             f"  {'seed':>6} {'tolerated (s)':>14} {'first unstable (s)':>19}  verdict there"]
    for row, search in zip(d["per_seed"], d["searches"]):
        hi = row["bracket_s"][1]
        first = next((p for p in search["probes"] if hi is not None
                      and abs(p["delay_s"] - hi) < 1e-12), None)
        lines.append(f"  {row['seed']:>6} {row['tolerated_delay_s']:>14.4f} "
                     f"{'-' if hi is None else f'{hi:.4f}':>19}  "
                     f"{first['verdict_reason'] if first else ''}")
    for search in d["searches"]:
        for label, path in search["logs"].items():
            lines.append(f"  log (seed {search['seed']}, {label}): {path}")
    return "\n".join(lines)


def format_result(d: dict, scenario, dt: float) -> str:
    """Readable text of a search result (the dict of :meth:`DelayMarginResult.to_json`)."""
    lo, hi = d["bracket_s"]
    source = scenario.source_name
    lines = [f"delay margin of {scenario.name}" + (f" ({source})" if source != "<string>" else ""),
             f"  plant: {plant_title(d.get('plant', 'jsbsim'))}",
             f"  criterion: {d['criterion']}"]
    if lo is None:
        first = next((p for p in d["probes"] if p["delay_s"] == 0.0), None)
        why = first["verdict_reason"] if first else ""
        lines.append(f"  UNSTABLE ALREADY WITHOUT ADDED DELAY ({why}); no delay is tolerated")
    elif hi is None:
        lines.append(f"  stable at the largest delay tried, {lo:.4f} s ({round(lo / dt)} steps): "
                     "the tolerated delay is at least that (raise --max-delay-s)")
    else:
        lines.append(f"  tolerated added delay: {lo:.4f} s ({round(lo / dt)} steps of "
                     f"{dt * 1000:.3f} ms); first unstable: {hi:.4f} s ({round(hi / dt)} steps)")
    est = d["tdm_estimate_s"]
    if est is not None:
        line = f"  BLSA time-delay margin estimate (same flight, no delay): {est:.4f} s"
        if lo is not None and hi is not None:
            if est <= lo:
                line += " -- conservative (below the tolerated delay)"
            elif est < hi:
                line += " -- inside the final bracket (equal within the resolution)"
            else:
                line += " -- NOT conservative (at or above the first unstable delay)"
        lines.append(line)
    else:
        lines.append("  BLSA estimate: none (no tuned or analysed axis reported a window)")
    lines.append("")
    lines.append(f"  {'delay (s)':>10} {'steps':>6}  {'result':<9} {'tail RMS':>10} "
                 f"{'flown':>6}  verdict")
    lines.append(f"  {'':>10} {'':>6}  {'':<9} {'(deg/s)':>10} {'(s)':>6}")
    for p in d["probes"]:
        rms = "-" if p["tail_rms_dps"] is None else f"{p['tail_rms_dps']:.4g}"
        lines.append(f"  {p['delay_s']:10.4f} {round(p['delay_s'] / dt):6d}  "
                     f"{'stable' if p['stable'] else 'unstable':<9} {rms:>10} "
                     f"{p['judged_s']:6.1f}  {p['verdict_reason']}")
    for label, path in d["logs"].items():
        lines.append(f"  log ({label}): {path}")
    return "\n".join(lines)
