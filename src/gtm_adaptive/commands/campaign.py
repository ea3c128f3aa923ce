"""``gtm-adaptive campaign CAMPAIGN.toml --out DIR``: many flights of one scenario, on Dask.

The campaign file names a base scenario, the keys to sweep (``[[axes]]``), how to combine them
(a grid, random or Latin-hypercube samples) and what to measure per case (``fly``,
``delay_margin``, ``margins``); see ``scenarios/campaigns/`` and ``docs/tutorials/campaign.md``. Every case's
scenario is validated before anything runs.

The cases run as Dask futures: on a new local cluster of ``--workers`` processes (one thread
each), or on an existing cluster with ``--scheduler tcp://HOST:8786`` (or the
``DASK_SCHEDULER_ADDRESS`` environment variable), whose workers have gtm-adaptive installed.
Short cases are batched. With ``--keep-logs`` (or ``keep_logs = true``) each case's flight
writes its MCAP log to ``DIR/logs/`` (on an existing cluster, on the workers' own file system:
DIR must be shared, at the same path, for the logs to land in it). Each finished task's rows
are written at once to ``DIR/parts/``, so
Ctrl-C, a crash or a lost scheduler loses no finished case; ``--resume`` skips the cases already
done. At the end ``DIR/results.parquet`` holds every case once and ``DIR/report.md`` the figures
(``gtm-adaptive campaign-report DIR`` rebuilds it).

Exit code: 0 every case was measured (a departure is a result), 1 some cases failed or the
cluster was lost (their rows say why; ``--resume`` runs them again), 2 bad input, 130
interrupted (every finished case is kept).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import time

from gtm_adaptive.commands._common import (
    Progress,
    add_figure_arguments,
    figure_options,
    output_folder,
    plain_text,
    print_json,
    sigterm_as_interrupt,
)
from gtm_adaptive.commands.delay_margin import check_workers
from gtm_adaptive.delay_margin import OVERSUBSCRIBE, default_workers
from gtm_adaptive.errors import UserError

#: As ``gtm_adaptive.campaign.engine.DASHBOARD_ADDRESS`` (not imported here: the parser is built
#: without importing Dask).
DASHBOARD_ADDRESS = "127.0.0.1:8787"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "campaign", help="sweeps and Monte Carlo over many flights, on a Dask cluster",
        description=plain_text(__doc__.split("\n\n", 1)[1]) if __doc__ else None,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("campaign", metavar="CAMPAIGN.toml", help="the campaign file")
    p.add_argument("--out", metavar="DIR",
                   help="folder for the table, its parts and the report (created if missing; "
                        "required unless --dry-run)")
    p.add_argument("--resume", action="store_true",
                   help="continue the campaign in DIR: skip the cases already done")
    p.add_argument("--keep-logs", action="store_true",
                   help="keep each case's MCAP log (of its fly measure) in DIR/logs/, named in "
                        "the table's fly.log (as the campaign file's keep_logs = true)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="worker processes of the local cluster (default: the cores this "
                            "process may use)")
    where.add_argument("--scheduler", metavar="ADDRESS", default=None,
                       help="run on an existing Dask cluster, e.g. tcp://HOST:8786 (default: "
                            "$DASK_SCHEDULER_ADDRESS if set, else a local cluster)")
    p.add_argument("--oversubscribe", action="store_true",
                   help=f"allow --workers above the number of cores (up to {OVERSUBSCRIBE} times "
                        "them)")
    p.add_argument("--batch-size", type=int, default=None, metavar="N",
                   help="cases per task (default: sized so a task takes about five seconds)")
    p.add_argument("--dashboard-address", default=DASHBOARD_ADDRESS, metavar="[HOST]:PORT",
                   help=f"where the local cluster serves the Dask dashboard (default "
                        f"{DASHBOARD_ADDRESS}, this machine only; 127.0.0.1:0 for any free port, "
                        ":8787 for every interface)")
    p.add_argument("--dry-run", action="store_true",
                   help="validate the campaign and list its cases; run nothing")
    p.add_argument("--no-report", action="store_true", help="do not write DIR/report.md")
    add_figure_arguments(p, "the report's figure (DIR/figure.png, .pdf or .svg)")
    p.add_argument("--json", action="store_true", help="print the run's result as one JSON "
                   "object")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


class CaseProgress:
    """A progress line on stderr: cases done of the total, failed, and the time left."""

    def __init__(self, label: str, enabled: bool = True) -> None:
        self.label = label
        self.enabled = enabled
        self.tty = sys.stderr.isatty()
        self.t0 = time.monotonic()
        self.start_done: int | None = None
        self.shown = False
        self._last_step = -1

    def __call__(self, done: int, failed: int, total: int) -> None:
        if not self.enabled or total <= 0:
            return
        if self.start_done is None:
            self.start_done = done
            self.t0 = time.monotonic()
        ran = done - self.start_done
        elapsed = time.monotonic() - self.t0
        left = "?"
        if ran > 0 and done < total:
            left = _duration(elapsed / ran * (total - done))
        elif done >= total:
            left = "0 s"
        pct = int(100 * done / total)
        text = (f"{self.label}: {done}/{total} cases ({pct} %), {failed} failed, "
                f"{_duration(elapsed)} elapsed, {left} left")
        if self.tty:
            width = 20
            bar = "#" * (width * done // total) + "-" * (width - width * done // total)
            sys.stderr.write(f"\r[{bar}] {text}\033[K")
            sys.stderr.flush()
            self.shown = True
        elif pct // 10 != self._last_step or done >= total:
            if pct // 10 != self._last_step:
                sys.stderr.write(text + "\n")
                sys.stderr.flush()
            self._last_step = pct // 10

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self.shown = False


def _duration(s: float) -> str:
    if s < 10:
        return f"{s:.1f} s"
    if s < 60:
        return f"{s:.0f} s"
    if s < 3600:
        return f"{int(s // 60)} min {int(s % 60):02d} s"
    return f"{int(s // 3600)} h {int(s % 3600 // 60):02d} min"


def _note(message: str) -> None:
    print(f"gtm-adaptive campaign: {message}", file=sys.stderr, flush=True)


def run(args) -> int:
    from gtm_adaptive.campaign import engine, table
    from gtm_adaptive.campaign.folder import Folder
    from gtm_adaptive.campaign.spec import load_campaign

    figure = figure_options(args)
    campaign = load_campaign(args.campaign)
    if args.keep_logs:
        if "fly" not in campaign.measures:
            raise UserError(f"--keep-logs keeps the MCAP logs of the \"fly\" measure, which "
                            f"{args.campaign} does not take (measure = "
                            f"{', '.join(campaign.measures)}); add \"fly\" to its measure")
        campaign.keep_logs = True
    if args.batch_size is not None and args.batch_size < 1:
        raise UserError(f"--batch-size {args.batch_size}: allowed: an integer >= 1")
    scheduler = args.scheduler if args.scheduler is not None else (
        os.environ.get("DASK_SCHEDULER_ADDRESS") or None if args.workers is None else None)
    if scheduler is not None:
        flag = "--scheduler" if args.scheduler is not None else "DASK_SCHEDULER_ADDRESS"
        scheduler = engine.scheduler_address(scheduler, flag)[0]  # refused before anything
    if args.oversubscribe and scheduler:
        raise UserError("--oversubscribe is for the local cluster's --workers; an existing "
                        "cluster has the workers it has")
    check_workers(args.workers, args.oversubscribe)
    if args.dry_run:
        return _dry_run(campaign, args)
    if not args.out:
        raise UserError("--out DIR is required: the folder for the campaign's table and report")
    progress = Progress("validating the cases", enabled=not args.quiet)
    try:
        cases = campaign.cases(progress)
    finally:
        progress.close()
    out = Folder(output_folder(args.out, "--out"), note=_note)
    with table.hold_folder(out), sigterm_as_interrupt(), contextlib.ExitStack() as stack:
        dashboard = args.dashboard_address or None
        client = None
        if scheduler:  # reached before the folder is written: one that is not leaves nothing
            client = stack.enter_context(engine.open_client(scheduler, None, dashboard))
        _, done = engine.prepare(campaign, out, args.resume)  # refuses a folder not its own
        todo = sum(c.id not in done for c in cases)
        if client is None:  # no more worker processes than there are cases to run
            workers = max(1, min(args.workers or default_workers(), todo))
            client = stack.enter_context(engine.open_client(None, workers, dashboard))
        progress = CaseProgress(f"campaign {campaign.name}", enabled=not args.quiet)
        link = engine.dashboard_link(client)
        if not args.quiet:
            where = f"scheduler {scheduler}" if scheduler else "a local cluster"
            print(f"campaign {campaign.name}: {len(cases)} cases on {where} "
                  f"({engine.parallelism(client)} workers)", file=sys.stderr)
            if link:
                print(f"Dask dashboard: {link}", file=sys.stderr, flush=True)
        try:
            result = engine.run(campaign, out, client, resume=args.resume,
                                batch_size=args.batch_size, progress=progress)
        finally:
            progress.close()
        stack.close()  # the cluster ends before the report is drawn
        report = None
        if not args.no_report and result.results and not result.error:
            from gtm_adaptive.campaign.report import write_report

            report = str(write_report(out, *figure))
    d = {**result.as_dict(), "report": report, "out": str(out)}
    if args.json:
        print_json(d)
    else:
        print(_summary_text(campaign.name, d))
    if result.error:
        print(f"gtm-adaptive campaign: error: {result.error}", file=sys.stderr)
        return 2
    if result.interrupted:
        print(f"gtm-adaptive campaign: interrupted; the finished cases are kept in {out} "
              "(--resume continues)", file=sys.stderr)
        return 130
    if result.lost:
        print(f"gtm-adaptive campaign: the cluster was lost ({result.lost}); the finished "
              f"cases are kept in {out} (--resume continues)", file=sys.stderr)
        return 1
    if result.failed:
        print(f"gtm-adaptive campaign: {result.failed} of {result.submitted} cases failed: a "
              "result, not a crash (exit 1); their rows' case_error says why, and the report "
              "lists them", file=sys.stderr)
        return 1
    return 0


def _summary_text(name: str, d: dict) -> str:
    lines = [(f"campaign {name}: {d['total']} cases: {d['ok'] + d['skipped']} done "
             f"({d['skipped']} from before), {d['failed']} failed, {d['departed']} departed; "
             f"{d['total'] - d['ok'] - d['skipped'] - d['failed']} not run")]
    ran = d["ok"] + d["failed"]
    if d["submitted"]:
        cost, idle = d["scheduling_cost"], d["idle"]
        lines.append(f"  ran {ran} of {d['submitted']} cases to run, in {d['tasks']} tasks on "
                     f"{d['workers']} workers: {d['elapsed_s']:.1f} s"
                     + (f" ({ran / d['elapsed_s']:.2f} cases/s)" if d["elapsed_s"] > 0 else ""))
        if cost is not None and idle is not None:
            lines.append(f"  scheduling cost {100 * cost:.1f} % of case time; worker time "
                         f"outside cases {100 * idle:.1f} % (with the last tasks' imbalance)")
    if d["retried"]:
        lines.append(f"  {d['retried']} cases were run again after their worker died")
    if d.get("workers_left") or d.get("workers_joined"):
        lines.append(f"  workers during the run: {len(d.get('workers_left', []))} left, "
                     f"{len(d.get('workers_joined', []))} joined (a worker that died and was "
                     "restarted counts in both)")
    if d["results"]:
        lines.append(f"  table: {d['results']}")
    if d["report"]:
        lines.append(f"  report: {d['report']}")
    return "\n".join(lines)


def _dry_run(campaign, args) -> int:
    """List the cases as they are validated: a large campaign prints at once, and no case is
    kept. The total says how many flights and simulated seconds the cases fly at most
    (:func:`gtm_adaptive.campaign.measures.flight_budget`), not a wall time: that depends on the
    machine, and the run reports the rate it ran at."""
    import json

    from gtm_adaptive.campaign.measures import flight_budget
    from gtm_adaptive.commands._common import json_safe

    spec = campaign.measure_spec()
    budget = [0, 0, 0.0]
    n = 0

    def add(c) -> None:
        for i, v in enumerate(flight_budget(c.scenario, spec)):
            budget[i] += v

    if args.json:
        head = json.dumps({"name": campaign.name, "measures": list(campaign.measures)})
        sys.stdout.write(head[:-1] + ', "cases": [')
        for c in campaign.iter_cases():
            item = json_safe({"index": c.index, "id": c.id, "values": c.values,
                              "overrides": list(c.overrides)})[0]
            sys.stdout.write(("," if n else "") + "\n  " + json.dumps(item, allow_nan=False))
            add(c)
            n += 1
        sys.stdout.write(f"\n], \"flights\": [{budget[0]}, {budget[1]}], "
                         f"\"simulated_s_at_most\": {json.dumps(budget[2])}}}\n")
        sys.stdout.flush()
        return 0
    print(f"campaign {campaign.name}: cases of {campaign.scenario_path.name}, measuring "
          f"{', '.join(campaign.measures)}, validated as they are listed:", flush=True)
    for c in campaign.iter_cases():
        print(f"  {c.index:5d}  {c.id}  {c.label or '(the base scenario)'}")
        add(c)
        n += 1
    flights = (f"{budget[0]} to {budget[1]} flights" if budget[0] != budget[1]
               else f"{budget[1]} flights")
    print(f"campaign {campaign.name}: {n} valid cases; {flights}, at most "
          f"{_duration(budget[2])} of simulated flight (a delay-margin probe is flown on while "
          "its verdict is undecided, up to the cap); the wall time depends on the machine: "
          "the run reports its rate")
    return 0
