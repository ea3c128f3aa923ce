"""The ``gtm-adaptive`` command line.

Each subcommand lives in its own module under :mod:`gtm_adaptive.commands` and provides
``add_parser(subparsers)`` (registering itself, with ``func`` set to its ``run(args) -> int``).
Only the module of the command that runs is imported: ``gtm-adaptive --help`` lists the
commands from :data:`COMMANDS` without importing any (a test keeps the two lines alike).

Exit codes: 0 success (a flight that completed, not judged unstable), 1 a flight that departed (a result, not a
crash), 2 bad input (a scenario, a flag, a file), 3 a flight that completed but the stability
criterion judges unstable (``fly``: a growing oscillation or a limit cycle within the limits),
130 interrupted by Ctrl-C or SIGTERM.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading

from gtm_adaptive._version import __version__
from gtm_adaptive.errors import UserError

#: The subcommands, in the order ``--help`` lists them, with the line it gives each (the same
#: line the command's module registers). ``delay-margin`` is the module ``delay_margin``.
COMMANDS = {
    "fly": "fly a scenario (default: the damaged metrics-driven case)",
    "trim": "trim the aircraft at a flight condition",
    "linearize": "linear model at a trim: the rate model of eq 19 (A1, A2, B), or --full the "
                 "rigid aircraft's",
    "modes": "the aircraft's modes and handling-quality levels, per damage case (and over a "
             "sweep of conditions)",
    "margins": "BLSA phase and time-delay margins against the adaptive gain (Figs 2 and 4)",
    "replay": "summarise, view or re-fly a recorded flight (.mcap)",
    "delay-margin": "largest added transport delay the nonlinear flight tolerates (Fig 10)",
    "reproduce": "run the paper's experiments and write DIR/report.md with every figure",
    "campaign": "sweeps and Monte Carlo over many flights, on a Dask cluster",
    "campaign-report": "rebuild a campaign's report.md from its table",
    "schema": "print the JSON Schema of scenario or campaign files (for editors)",
}


def command_of(argv: list[str] | None) -> str | None:
    """The subcommand ``argv`` names (its first word that is not an option), if any."""
    for word in argv or []:
        if not word.startswith("-"):
            return word if word in COMMANDS else None
    return None


def build_parser(command: str | None = None, *,
                 every: bool | None = None) -> argparse.ArgumentParser:
    """The parser: with ``every`` (the default when no ``command`` is named) every command's
    module adds its arguments; else only ``command``'s, the others listed by name and help line
    (what :func:`main` builds, so that ``--help`` imports no command)."""
    if every is None:
        every = command is None
    parser = argparse.ArgumentParser(
        prog="gtm-adaptive",
        description="Fly a damaged GTM-like twin-jet in JSBSim with a metrics-driven adaptive "
        "autopilot, and study the flights.",
    )
    parser.add_argument("--version", action="version", version=f"gtm-adaptive {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, help_line in COMMANDS.items():
        if every or name == command:
            module = importlib.import_module(f"gtm_adaptive.commands.{name.replace('-', '_')}")
            module.add_parser(sub)
        else:
            sub.add_parser(name, help=help_line, add_help=False)
    return parser


def _interrupt(signum, frame):
    if signum == getattr(signal, "SIGHUP", None):
        from gtm_adaptive.signals import detach_terminal

        detach_terminal()  # the terminal is gone: the rest of the output goes nowhere
    raise KeyboardInterrupt(f"signal {signum}")


def main(argv: list[str] | None = None) -> int:
    # SIGTERM and SIGHUP (a closed terminal) end any command as Ctrl-C does, from the first
    # moment (the commands that fly install the same handler around their flights).
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGTERM, getattr(signal, "SIGHUP", None)):
            if sig is not None:
                signal.signal(sig, _interrupt)
    try:
        return _main(argv)
    except KeyboardInterrupt:
        print("gtm-adaptive: interrupted", file=sys.stderr)
        return 130


def _main(argv: list[str] | None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    command = command_of(argv)
    parser = build_parser(command, every=False)
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        # No subcommand: the usage, not a flight (`gtm-adaptive fly` flies the default)
        parser.print_usage(sys.stderr)
        print("gtm-adaptive: error: a command is required, e.g. `gtm-adaptive fly`; "
              "`gtm-adaptive --help` lists them", file=sys.stderr)
        return 2
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print(f"gtm-adaptive {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into e.g. head
        sys.stderr.close()
        return 0
    except Exception as exc:
        code = exit_code(exc)
        if code is None:
            raise
        print(f"gtm-adaptive {args.command}: error: {exc}", file=sys.stderr)
        return code


#: The library's errors that are bad input, by the class' dotted name (its module is not
#: imported to look): the command line prints their one-line message and exits with code 2, as
#: for a :class:`~gtm_adaptive.errors.UserError` (whose ``exit_code`` says).
INPUT_ERRORS = ("gtm_adaptive.blsa.BLSAError", "gtm_adaptive.margins.MarginsError",
                "gtm_adaptive.mimo.MIMOError")


def exit_code(exc: BaseException) -> int | None:
    """The exit code of an error the command line reports in one line (None: a fault, whose
    traceback is shown)."""
    if isinstance(exc, UserError):
        return exc.exit_code
    names = {f"{c.__module__}.{c.__qualname__}" for c in type(exc).__mro__}
    return 2 if names.intersection(INPUT_ERRORS) else None


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
