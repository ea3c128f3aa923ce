"""Pieces shared by the subcommands: scenario arguments, progress, signal handling, JSON output."""

from __future__ import annotations

import contextlib
import json
import signal
import sys
import time


def add_scenario_arguments(p, *, required: bool = False) -> None:
    """``SCENARIO`` (default: the shipped metrics-driven case) and repeatable ``--set``."""
    p.add_argument("scenario", nargs=None if required else "?", metavar="SCENARIO",
                   help="scenario TOML file (default: the shipped damaged_metrics_driven.toml)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario value, e.g. --set duration_s=120 --set delay_s=0.1 "
                        "(repeatable; same checks as the file)")


def load_scenario_arg(args):
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    path = args.scenario or default_scenario_path()
    return load_scenario(path, overrides=args.overrides)


def output_folder(folder, flag: str):
    """Create an output folder now, so that a bad path fails before any flight is flown."""
    import os
    from pathlib import Path

    from gtm_adaptive.errors import UserError

    out = Path(folder)
    if out.exists() and not out.is_dir():
        raise UserError(f"{flag} {out}: exists and is not a folder; allowed: a folder (created "
                        "if missing)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{flag} {out}: cannot create the folder: {exc.strerror or exc}") \
            from None
    if not os.access(out, os.W_OK):
        raise UserError(f"{flag} {out}: the folder is not writable")
    return out


def print_json(obj) -> None:
    json.dump(obj, sys.stdout, indent=2, allow_nan=False, default=float)
    sys.stdout.write("\n")


class Progress:
    """Progress on stderr, shown only once a job has taken more than ``after_s`` of wall time."""

    def __init__(self, label: str, after_s: float = 2.0, enabled: bool = True) -> None:
        self.label = label
        self.after_s = after_s
        self.enabled = enabled
        self.t0 = time.monotonic()
        self.tty = sys.stderr.isatty()
        self.shown = False
        self._last_pct = -1

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or time.monotonic() - self.t0 < self.after_s or total <= 0:
            return
        pct = int(100 * done / total)
        if self.tty:
            sys.stderr.write(f"\r{self.label}: {pct:3d} % ({done}/{total})")
            sys.stderr.flush()
            self.shown = True
        elif pct // 25 != self._last_pct // 25:
            sys.stderr.write(f"{self.label}: {pct} % ({done}/{total})\n")
        self._last_pct = pct

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


@contextlib.contextmanager
def sigterm_as_interrupt():
    """SIGTERM ends a flight like Ctrl-C does: the flight finalises its log, then stops."""
    old = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)
