"""``gtm-adaptive fly SCENARIO``: fly a scenario and print its summary.

The summary (``--json``: one object) gives the tracking errors, the adaptive signal, the
surfaces, the tuner's alpha0 and Gamma, the RMS of du_ad/dt and the stability criterion's
verdict on the flight, with its reason (``verdict``). With ``--rerun-serve`` the viewer's server
keeps serving after the flight, until Ctrl-C (``--serve-for S``: S seconds more; 0: it ends with
the flight).

Exit code: 0 the flight completed and the stability criterion does not judge it unstable
(its verdict is settled, or undecided for a flight too short to judge, or not judged in
disturbed air), 1 it departed (the summary says when and why), 2 bad input, 3 the flight completed but the
stability criterion judges it unstable (a ``growing`` oscillation or a ``limit cycle`` within the
limits; the verdict's reason says which and by how much), 130 interrupted (Ctrl-C or SIGTERM, at
any moment; a log already started is finalised with every step flown, and a log not yet started
is never created). The log and the summary are complete whatever the code.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import math
import os
import sys
import time
from pathlib import Path

from gtm_adaptive.commands._common import (
    Progress,
    add_scenario_arguments,
    load_scenario_arg,
    os_errors_as_user_errors,
    plain_text,
    print_json,
    sigterm_as_interrupt,
)
from gtm_adaptive.errors import UserError

EXIT = {"completed": 0, "departed": 1, "interrupted": 130}
#: The exit code of a flight that completed but that the stability criterion judges unstable.
UNSTABLE = 3
#: The verdicts (``summary["verdict"]["kind"]``, :data:`gtm_adaptive.outcome.KINDS`) of a
#: completed flight that exit with :data:`UNSTABLE`.
UNSTABLE_KINDS = ("growing", "limit cycle")

REALTIME_RANGE = (0.01, 10_000.0)
"""The pacing factors ``--realtime`` takes (x real time); beyond them pacing means nothing."""

FORCE_HINT = "pass --force to replace it, or choose another name"


def add_parser(sub) -> None:
    p = sub.add_parser("fly", help="fly a scenario (default: the damaged metrics-driven case)",
                       description=plain_text(__doc__.split("\n\n", 1)[1]),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    add_scenario_arguments(p)
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    log = p.add_mutually_exclusive_group()
    log.add_argument("--mcap", metavar="PATH", help="where to write the flight log "
                     "(default: <outputs.directory>/<scenario name>-<time>.mcap, never an "
                     "existing file); an existing PATH is refused unless --force")
    log.add_argument("--no-log", action="store_true", help="do not write an MCAP log")
    p.add_argument("--force", action="store_true",
                   help="replace an existing --mcap or --rerun-save file (a regular file only)")
    view = p.add_mutually_exclusive_group()
    view.add_argument("--rerun", action="store_true", help="stream the flight to a Rerun viewer")
    view.add_argument("--rerun-serve", action="store_true",
                      help="serve the flight to a browser (prints the URL to open)")
    view.add_argument("--rerun-save", metavar="FILE.rrd", help="record the Rerun stream to a file")
    p.add_argument("--serve-for", type=float, default=None, metavar="S",
                   help="with --rerun-serve: serve S seconds after the flight, then exit "
                        "(default: until Ctrl-C; 0: end with the flight)")
    p.add_argument("--rerun-address", metavar="IP", default=None,
                   help="address the viewer's servers listen on (--rerun, --rerun-serve; "
                        "default 127.0.0.1, this machine only; 0.0.0.0 for every interface)")
    p.add_argument("--foxglove", action="store_true",
                   help="serve the flight live to the Foxglove app over its WebSocket protocol "
                        "(ws://127.0.0.1:PORT; paced at real time unless --realtime says "
                        "otherwise; needs pip install 'gtm-adaptive[foxglove]')")
    p.add_argument("--foxglove-port", type=int, default=None, metavar="PORT",
                   help="port of --foxglove (default 8765)")
    p.add_argument("--realtime", nargs="?", type=float, const=1.0, default=None,
                   metavar="FACTOR", help="pace the flight at FACTOR x real time (default 1, "
                   f"from {REALTIME_RANGE[0]:g} to {REALTIME_RANGE[1]:g}) instead of as fast as "
                   "possible, to watch it live")
    p.add_argument("--plant", choices=_plants(), default="jsbsim",
                   help="what flies: the JSBSim aircraft (default), the linear rate model with "
                        "the undamaged or the damaged dynamics, or the full linear model of the "
                        "rigid aircraft (linear-full), or an installed plugin's plant")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=run)


def _plants() -> tuple[str, ...]:
    from gtm_adaptive.assembly import PLANTS

    return PLANTS.names()


def default_log_path(scenario, now: _dt.datetime | None = None) -> Path:
    """``<outputs.directory>/<name>-<YYYYmmdd-HHMMSS>.mcap``, the name made safe for a file name.

    The log is taken with ``if_exists="rename"``: a flight that finds the name taken (another
    flight started in the same second) writes ``<name>-<time>-2.mcap``, and so on.
    """
    from gtm_adaptive.paths import safe_file_stem

    stamp = (now or _dt.datetime.now()).strftime("%Y%m%d-%H%M%S")
    return Path(scenario.outputs.directory) / f"{safe_file_stem(scenario.name)}-{stamp}.mcap"


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return os.path.abspath(a) == os.path.abspath(b)


def _check_not_an_input(path: Path, flag: str, inputs: dict[str, Path]) -> None:
    for what, other in inputs.items():
        if other is not None and _same_file(path, other):
            raise UserError(f"{flag} {path}: that is {what}; allowed: a file that is not an "
                            "input of the flight")


def make_sinks(args, scenario) -> list:
    """Sinks chosen by the flags and the scenario's ``[outputs]``; output paths are checked
    now, and taken only when the flight starts."""
    sinks = []
    inputs = {"the scenario file": Path(scenario.source)
              if scenario.source != "<string>" else None}
    replace = "replace" if getattr(args, "force", False) else "refuse"
    address = getattr(args, "rerun_address", None)
    try:
        mode = ("spawn" if args.rerun else "serve" if args.rerun_serve
                else "save" if args.rerun_save else scenario.outputs.rerun)
        if mode == "save" and args.rerun_save is None:
            raise UserError("outputs.rerun = \"save\" needs --rerun-save FILE.rrd")
        if not args.no_log and (args.mcap or scenario.outputs.mcap):
            from gtm_adaptive.flightlog import McapSink
            from gtm_adaptive.flightlog.sink import BACKGROUND_FROM_S

            background = scenario.duration_s >= BACKGROUND_FROM_S  # a short flight: here
            if args.mcap:
                path = Path(args.mcap)
                _check_not_an_input(path, "--mcap", inputs)
                if args.rerun_save and _same_file(path, Path(args.rerun_save)):
                    raise UserError(f"--mcap {path}: the same file as --rerun-save")
                sinks.append(McapSink(path, if_exists=replace, hint=FORCE_HINT,
                                      background=background))
            else:
                sinks.append(McapSink(default_log_path(scenario), if_exists="rename",
                                      background=background))
        if mode != "off":
            from gtm_adaptive.viewer import DEFAULT_ADDRESS, RerunSink

            if args.rerun_save:
                _check_not_an_input(Path(args.rerun_save), "--rerun-save", inputs)
            sink = RerunSink(mode, path=args.rerun_save, address=address or DEFAULT_ADDRESS,
                             if_exists=replace, hint=FORCE_HINT)
            sinks.append(sink)
            if mode == "serve":
                print("Rerun viewer: open this address in a browser:", file=sys.stderr)
                print(sink.url, file=sys.stderr, flush=True)
        elif address is not None:
            raise UserError("--rerun-address: only with --rerun or --rerun-serve")
        port = getattr(args, "foxglove_port", None)
        if getattr(args, "foxglove", False):
            from gtm_adaptive.flightlog.foxglove_server import DEFAULT_PORT, FoxgloveServer
            from gtm_adaptive.viewer.foxglove_layout import LAYOUT_PATH

            port = DEFAULT_PORT if port is None else port
            if not 0 <= port <= 65535:
                raise UserError(f"--foxglove-port {port}: allowed: 0 to 65535")
            server = FoxgloveServer(port=port)
            sinks.append(server)
            print(f"Foxglove: open connection {server.url} (Foxglove WebSocket); layout: "
                  f"{LAYOUT_PATH}", file=sys.stderr, flush=True)
        elif port is not None:
            raise UserError("--foxglove-port: only with --foxglove")
    except BaseException:
        close_sinks(sinks, None)
        raise
    return sinks


def close_sinks(sinks, status: dict | None) -> None:
    """Close every sink (each close is idempotent); the first error is raised after all."""
    error = None
    for sink in sinks:
        try:
            sink.close(status)
        except Exception as exc:  # noqa: BLE001 - every sink gets closed first
            error = error or exc
    if error is not None:
        raise error


def stop_servers(sinks) -> None:
    for sink in sinks:
        stop = getattr(sink, "stop", None)
        if stop is not None:
            stop()


def check_realtime(factor: float | None) -> None:
    lo, hi = REALTIME_RANGE
    if factor is not None and not lo <= factor <= hi:
        raise UserError(f"--realtime {factor:g}: allowed: a factor from {lo:g} to {hi:g} "
                        "(times real time)")


def run(args) -> int:
    # SIGTERM ends the command like Ctrl-C from the very start: scenario, trim, the writer
    # process starting, the flight, the summary
    with sigterm_as_interrupt(), os_errors_as_user_errors():
        return _run(args)


def _run(args) -> int:
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import is_disturbed
    from gtm_adaptive.summary import format_summary, summarize

    if getattr(args, "foxglove", False) and args.realtime is None:
        args.realtime = 1.0  # a live view: the server keeps no history for a late client
    check_realtime(args.realtime)
    serve_for = getattr(args, "serve_for", None)
    if serve_for is not None and not (math.isfinite(serve_for) and serve_for >= 0):
        raise UserError(f"--serve-for {serve_for:g}: allowed: 0 or more seconds")
    scenario = load_scenario_arg(args)
    sinks = make_sinks(args, scenario)
    if serve_for is not None and not any(getattr(s, "mode", None) == "serve" for s in sinks):
        close_sinks(sinks, None)
        raise UserError("--serve-for: only with --rerun-serve")
    flight = None
    interrupted = False
    try:
        try:
            flight = Flight(scenario, sinks=sinks, plant=getattr(args, "plant", "jsbsim"))
            progress = Progress(f"flying {scenario.name}", enabled=not args.quiet)
            if args.realtime is not None:
                progress = Pacer(progress, flight.n_steps, scenario.duration_s, args.realtime)
            try:
                flight.run(progress=progress)
            finally:
                progress.close()
        except KeyboardInterrupt:
            interrupted = True
        except BaseException:
            close_sinks(sinks, _final_status(flight, "the flight stopped with an error"))
            raise
        finally:
            close_sinks(sinks, _final_status(flight, "interrupted by the user"))
        data = getattr(flight, "data", None)
        if data is None or (interrupted and data.n == 0):
            print("gtm-adaptive fly: interrupted before the flight started; no log was "
                  "written" if interrupted else "gtm-adaptive fly: the flight did not start",
                  file=sys.stderr)
            return 130 if interrupted else 1
        status = flight.status
        summary = summarize(data, status.as_dict(), getattr(flight, "delta_max", None),
                            flight.dt, scenario, disturbed=is_disturbed(scenario))
        written = [s for s in sinks if getattr(s, "path", None) and getattr(s, "opened", True)]
        logs = [str(s.path) for s in written]
        summary["logs"] = logs
        if args.json:
            print_json(summary)
        else:
            print(format_summary(summary, scenario.name))
            for s in written:  # the MCAP log, and a Rerun recording (not a log)
                kind = "rerun recording" if getattr(s, "mode", None) == "save" else "log"
                print(f"{kind}: {s.path}")
        if interrupted:
            print("gtm-adaptive fly: interrupted; the log holds every step flown",
                  file=sys.stderr)
            return 130
        if any(getattr(s, "mode", None) == "serve" for s in sinks):
            serve_until_interrupted(getattr(args, "serve_for", None))
        return exit_code(status.status, summary.get("verdict"))
    finally:
        stop_servers(sinks)


def exit_code(status: str, verdict: dict | None) -> int:
    """The exit code of a flight that ended with ``status`` and the criterion's ``verdict``
    (the summary's; see the module)."""
    code = EXIT.get(status, 1)
    if code == 0 and verdict and verdict.get("kind") in UNSTABLE_KINDS:
        return UNSTABLE
    return code


def _final_status(flight, reason: str) -> dict:
    """The status the sinks are closed with: the flight's, or ``interrupted`` with ``reason``
    when the flight did not get to end (stopped before or while starting)."""
    status = getattr(flight, "status", None)
    if status is not None and status.status != "running":
        return status.as_dict()
    data = getattr(flight, "data", None)
    n = data.n if data is not None else 0
    t = float(data.t[n - 1]) if n else 0.0
    return {"status": "interrupted", "t_end_s": t if math.isfinite(t) else 0.0,
            "reason": reason + (" before the flight started" if n == 0 else ""), "steps": n}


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
            time.sleep(min(ahead, 60.0))

    def close(self) -> None:
        self.progress.close()


def serve_until_interrupted(seconds: float | None = None) -> None:
    """Keep the gRPC server up after the flight so the browser keeps its data: until Ctrl-C,
    or ``seconds`` more (0: not at all)."""
    if seconds is not None and seconds <= 0:
        return
    print("flight served; the viewer keeps it while this runs: Ctrl-C to stop"
          + (f" (ends by itself in {seconds:g} s)" if seconds is not None else ""),
          file=sys.stderr, flush=True)
    end = None if seconds is None else time.monotonic() + seconds
    with sigterm_as_interrupt():
        try:
            while end is None or time.monotonic() < end:
                time.sleep(3600 if end is None else min(1.0, max(0.0, end - time.monotonic())))
        except KeyboardInterrupt:
            pass
