"""``gtm-adaptive replay FLIGHT.mcap``: study a recorded flight.

Prints the recorded flight's summary (the same as ``fly``); ``--rerun``, ``--rerun-serve`` and
``--rerun-save FILE.rrd`` show it in Rerun with the live layout, as ``fly``'s flags of the same
names do (a served recording is kept until Ctrl-C, or ``--serve-for S`` seconds); ``--refly`` runs the recorded scenario's FCC again on
the recorded sensor data and compares its commands with the recorded ones (exit 0 when they are
identical, 1 otherwise); ``--export parquet|csv`` writes every channel as a table (one file a
channel, the simulation time first, units in the Parquet field metadata) for pandas, polars,
DuckDB or a spreadsheet.

A log that is cut short or damaged is read as far as it can be, with a warning that says what was
lost (``truncated`` is then true); a file that is not a flight log, or does not follow its format,
is refused (exit 2).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from gtm_adaptive.commands._common import (
    os_errors_as_user_errors,
    plain_text,
    print_json,
    sigterm_as_interrupt,
)


def add_parser(sub) -> None:
    p = sub.add_parser("replay", help="summarise, view or re-fly a recorded flight (.mcap)",
                       description=plain_text(__doc__.split("\n\n", 1)[1]),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("log", metavar="FLIGHT.mcap", help="a flight log written by gtm-adaptive fly")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    view = p.add_mutually_exclusive_group()
    view.add_argument("--rerun", action="store_true", help="stream the recording to a Rerun viewer")
    view.add_argument("--rerun-serve", action="store_true",
                      help="serve the recording to a browser (prints the URL to open)")
    view.add_argument("--rerun-save", "--save", dest="save", metavar="FILE.rrd",
                      help="write the Rerun stream to a file (an existing file is refused "
                           "unless --force)")
    p.add_argument("--force", action="store_true", help="replace an existing --rerun-save file")
    p.add_argument("--serve-for", type=float, default=None, metavar="S",
                   help="with --rerun-serve: serve S seconds, then exit (default: until Ctrl-C)")
    p.add_argument("--rerun-address", metavar="IP", default=None,
                   help="address the viewer's servers listen on (--rerun, --rerun-serve; "
                        "default 127.0.0.1)")
    p.add_argument("--refly", action="store_true",
                   help="re-run the FCC on the recorded sensors and compare its commands")
    p.add_argument("--export", metavar="FORMAT", choices=EXPORT_FORMATS,
                   help="write every channel as a table into DIR (--export-dir): parquet or csv, "
                        "one file per channel (aircraft, fcc, adaptive, tuner_<axis>, events), "
                        "simulation time t_s first")
    p.add_argument("--export-dir", metavar="DIR", default=None,
                   help="folder of --export (default: the log's name without .mcap); created, and "
                        "a file already there is refused unless --force")
    p.set_defaults(func=run)


#: What ``--export`` writes.
EXPORT_FORMATS = ("parquet", "csv")


def export_tables(recording, folder: Path, fmt: str, *, force: bool = False) -> list[Path]:
    """Write each channel of ``recording`` as a table file into ``folder``; returns the files.

    Raises
    ------
    UserError
        For a file that exists (unless ``force``) or a folder that cannot be made.
    """
    import pyarrow.csv
    import pyarrow.parquet

    from gtm_adaptive.errors import UserError
    from gtm_adaptive.flightdata import channel_topics

    if folder.exists() and not folder.is_dir():
        raise UserError(f"--export-dir {folder}: exists and is not a folder")
    folder.mkdir(parents=True, exist_ok=True)
    todo = [(topic, folder / f"{topic.strip('/').replace('/', '_')}.{fmt}")
            for topic in channel_topics(recording.data)]
    taken = [str(path) for _, path in todo if path.exists()]
    if taken and not force:
        raise UserError(f"--export: {', '.join(taken)} exist(s); pass --force to replace, or "
                        "choose another --export-dir")
    for topic, path in todo:
        table = recording.to_arrow(topic)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        try:
            if fmt == "parquet":
                pyarrow.parquet.write_table(table, tmp)
            else:
                pyarrow.csv.write_csv(table, tmp)
            os.replace(tmp, path)
        finally:
            tmp.unlink(missing_ok=True)
    return [path for _, path in todo]


def recorded_scenario(recording):
    """The scenario of a recording, as the flight resolved it (overrides included)."""
    from gtm_adaptive.flightlog import FlightLogError
    from gtm_adaptive.scenario import parse_scenario, to_toml

    source = f"{recording.path} (recorded scenario)"
    try:
        text = to_toml(recording.scenario_resolved)
    except (TypeError, ValueError, RecursionError) as exc:
        raise FlightLogError(f"{source}: cannot be rebuilt from the log ({exc})") from None
    try:
        return parse_scenario(text, source=source)
    except (TypeError, ValueError, KeyError, AttributeError, IndexError, RecursionError,
            OverflowError) as exc:
        # a scenario schema checks what a scenario file can hold; a log can hold anything
        raise FlightLogError(f"{source}: does not validate ({type(exc).__name__}: "
                             f"{str(exc)[:120]})") from None


def run(args) -> int:
    with sigterm_as_interrupt(), os_errors_as_user_errors():
        return _run(args)


def _run(args) -> int:
    from gtm_adaptive.flightlog import read_flight
    from gtm_adaptive.plant import load_fdm
    from gtm_adaptive.plant.actuators import command_limits_rad
    from gtm_adaptive.scenario import is_disturbed
    from gtm_adaptive.summary import format_summary, summarize

    rec = read_flight(args.log)
    for w in rec.warnings:
        print(f"gtm-adaptive replay: warning: {w}", file=sys.stderr)
    scenario = recorded_scenario(rec)
    status = rec.status or {"status": "unfinished", "reason": "the log was not finalised",
                            "t_end_s": float(rec.data.t[rec.data.n - 1]) if rec.data.n else 0.0,
                            "steps": rec.data.n}
    summary = summarize(rec.data, status, command_limits_rad(load_fdm(scenario.dt_s)),
                        scenario.dt_s, scenario, disturbed=is_disturbed(scenario))
    summary["log"] = str(rec.path)
    summary["truncated"] = rec.truncated
    summary["steps_expected"] = rec.steps_expected
    code = 0
    if args.refly:
        from gtm_adaptive.refly import refly

        result = refly(scenario, rec.data)
        summary["refly"] = result.as_dict()
        code = 0 if result.max_abs_diff_rad == 0.0 else 1
    serve = getattr(args, "rerun_serve", False)
    served = None
    if args.serve_for is not None and not serve:
        from gtm_adaptive.errors import UserError

        raise UserError("--serve-for: only with --rerun-serve")
    if args.rerun or args.save or serve:
        from gtm_adaptive.errors import UserError
        from gtm_adaptive.viewer import DEFAULT_ADDRESS, RerunSink, log_recording

        if args.save and _same_file(Path(args.save), rec.path):
            raise UserError(f"--rerun-save {args.save}: that is the log being replayed")
        if args.serve_for is not None and not args.serve_for >= 0:
            raise UserError(f"--serve-for {args.serve_for:g}: allowed: 0 or more seconds")
        mode = "spawn" if args.rerun else "serve" if serve else "save"
        sink = RerunSink(mode, path=args.save, address=args.rerun_address or DEFAULT_ADDRESS,
                         if_exists="replace" if args.force else "refuse",
                         hint="pass --force to replace it, or choose another name")
        if mode == "serve":
            print("Rerun viewer: open this address in a browser:", file=sys.stderr)
            print(sink.url, file=sys.stderr, flush=True)
        try:
            log_recording(rec, sink)
        finally:
            sink.close(None)
        served = sink if mode == "serve" else None
    if args.export:
        folder = Path(args.export_dir) if args.export_dir else rec.path.with_suffix("")
        summary["export"] = [str(p) for p in export_tables(rec, folder, args.export,
                                                           force=args.force)]
    if args.json:
        print_json(summary)
    else:
        print(format_summary(summary, rec.scenario_name))
        if args.refly:
            r = summary["refly"]
            if r["first_diff_step"] is None:
                print(f"refly: {r['steps']} steps, largest command difference 0 (identical)")
            else:
                print(f"refly: {r['steps']} steps, largest command difference "
                      f"{r['max_abs_diff_rad']:.3e} rad; first difference at step "
                      f"{r['first_diff_step']} (t = {r['first_diff_t_s']:.4f} s)")
        if args.save:
            print(f"rerun recording: {args.save}")
        if args.export:
            print(f"exported {len(summary['export'])} tables ({args.export}) to "
                  f"{Path(summary['export'][0]).parent}")
    if served is not None:
        from gtm_adaptive.commands.fly import serve_until_interrupted

        try:
            serve_until_interrupted(args.serve_for)
        finally:
            served.stop()
    return code


def _same_file(a: Path, b: Path) -> bool:
    import os

    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return False
