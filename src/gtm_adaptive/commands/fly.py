"""``gtm-adaptive fly SCENARIO``: fly a scenario and print its summary.

Exit code: 0 the flight completed, 1 it departed (the summary says when and why), 2 bad input,
130 interrupted (Ctrl-C or SIGTERM; the log is finalised with every step flown).
"""

from __future__ import annotations

import datetime as _dt
import sys
import time
from pathlib import Path

from gtm_adaptive.commands._common import (
    Progress,
    add_scenario_arguments,
    load_scenario_arg,
    print_json,
    sigterm_as_interrupt,
)
from gtm_adaptive.errors import UserError

EXIT = {"completed": 0, "departed": 1, "interrupted": 130}


def add_parser(sub) -> None:
    p = sub.add_parser("fly", help="fly a scenario (default: the damaged metrics-driven case)",
                       description=__doc__.split("\n\n")[0])
    add_scenario_arguments(p)
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    log = p.add_mutually_exclusive_group()
    log.add_argument("--mcap", metavar="PATH", help="where to write the flight log "
                     "(default: <outputs.directory>/<scenario name>-<time>.mcap)")
    log.add_argument("--no-log", action="store_true", help="do not write an MCAP log")
    view = p.add_mutually_exclusive_group()
    view.add_argument("--rerun", action="store_true", help="stream the flight to a Rerun viewer")
    view.add_argument("--rerun-serve", action="store_true",
                      help="serve the flight to a browser (prints the URL to open)")
    view.add_argument("--rerun-save", metavar="FILE.rrd", help="record the Rerun stream to a file")
    p.add_argument("--realtime", nargs="?", type=float, const=1.0, default=None,
                   metavar="FACTOR", help="pace the flight at FACTOR x real time (default 1) "
                   "instead of as fast as possible, to watch it live")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


def default_log_path(scenario) -> Path:
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path(scenario.outputs.directory) / f"{scenario.name}-{stamp}.mcap"


def make_sinks(args, scenario) -> list:
    """Sinks chosen by the flags and the scenario's ``[outputs]``; log paths are checked now."""
    sinks = []
    if not args.no_log and (args.mcap or scenario.outputs.mcap):
        from gtm_adaptive.flightlog import McapSink

        path = Path(args.mcap) if args.mcap else default_log_path(scenario)
        sinks.append(McapSink(path))
    mode = ("spawn" if args.rerun else "serve" if args.rerun_serve
            else "save" if args.rerun_save else scenario.outputs.rerun)
    if mode != "off":
        from gtm_adaptive.viewer import RerunSink

        sink = RerunSink(mode, path=args.rerun_save)
        if mode == "serve":
            print("Rerun viewer: open this address in a browser:", file=sys.stderr)
            print(sink.url, file=sys.stderr, flush=True)
        sinks.append(sink)
    return sinks


def run(args) -> int:
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.summary import format_summary, summarize

    scenario = load_scenario_arg(args)
    sinks = make_sinks(args, scenario)
    flight = Flight(scenario, sinks=sinks)
    progress = Progress(f"flying {scenario.name}", enabled=not args.quiet)
    if args.realtime is not None:
        if not args.realtime > 0:
            raise UserError(f"--realtime {args.realtime}: the factor must be positive")
        progress = Pacer(progress, flight.n_steps, scenario.duration_s, args.realtime)
    interrupted = False
    with sigterm_as_interrupt():
        try:
            status = flight.run(progress=progress)
        except KeyboardInterrupt:
            interrupted = True
            status = flight.status
        finally:
            progress.close()
    summary = summarize(flight.data, status.as_dict(), flight.delta_max, flight.dt)
    logs = [str(s.path) for s in sinks if getattr(s, "path", None)]
    summary["logs"] = logs
    if args.json:
        print_json(summary)
    else:
        print(format_summary(summary, scenario.name))
        for path in logs:
            print(f"log: {path}")
    if interrupted:
        print("gtm-adaptive fly: interrupted; the log holds every step flown", file=sys.stderr)
    elif any(getattr(s, "mode", None) == "serve" for s in sinks):
        serve_until_interrupted()
    return EXIT.get(status.status, 1)


class Pacer:
    """Progress callback that also holds the flight back to ``factor`` x real time."""

    def __init__(self, progress, n_steps: int, duration_s: float, factor: float) -> None:
        self.progress = progress
        self.step_s = duration_s / max(n_steps, 1)
        self.factor = factor
        self.t0 = time.monotonic()

    def __call__(self, done: int, total: int) -> None:
        self.progress(done, total)
        ahead = done * self.step_s / self.factor - (time.monotonic() - self.t0)
        if ahead > 0:
            time.sleep(ahead)

    def close(self) -> None:
        self.progress.close()


def serve_until_interrupted() -> None:
    """Keep the gRPC server up after the flight so the browser keeps its data."""
    print("flight served; the viewer keeps it while this runs: Ctrl-C to stop",
          file=sys.stderr, flush=True)
    with sigterm_as_interrupt():
        try:
            while True:
                time.sleep(3600)
        except KeyboardInterrupt:
            pass
