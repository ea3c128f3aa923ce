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


def plain_text(doc: str) -> str:
    """A module text as ``--help`` shows it: reStructuredText's markup taken out
    (````fly````, ``:mod:`gtm_adaptive.x```, ``:data:`~a.B```, ``*x*``)."""
    import re

    doc = re.sub(r":[a-z]+:`~?([^`<]*?)(?:\s*<[^`>]*>)?`",
                 lambda m: m.group(1).rsplit(".", 1)[-1] if "~" in m.group(0) else m.group(1),
                 doc)
    doc = re.sub(r"``([^`]+)``", r"\1", doc)
    doc = re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"\1", doc)
    return doc.replace("::\n", ":\n")


def add_figure_arguments(p, what: str = "the figures") -> None:
    """``--format png|pdf|svg`` and ``--dpi N`` of a command that draws figures."""
    from gtm_adaptive.plots import DPI_RANGE, FORMATS

    p.add_argument("--format", choices=FORMATS, default=None, dest="figure_format",
                   help=f"file format of {what} (default png; pdf and svg are vector files "
                        "for a paper)")
    p.add_argument("--dpi", type=int, default=None, metavar="N",
                   help=f"resolution of a png (dots per inch, {DPI_RANGE[0]} to "
                        f"{DPI_RANGE[1]}; default each figure's own, about 100)")


def figure_options(args, path_flag: str | None = None, path: str | None = None
                   ) -> tuple[str, int | None]:
    """The checked ``(format, dpi)`` of :func:`add_figure_arguments`; with ``path`` (a figure
    file the user named under ``path_flag``), the format is its suffix's unless ``--format``
    says it, and the two must agree.

    Raises
    ------
    UserError
        A dpi out of range, or a file name whose suffix is another format than ``--format``.
    """
    from pathlib import Path

    from gtm_adaptive.errors import UserError
    from gtm_adaptive.plots import DPI_RANGE, FORMATS

    fmt, dpi = getattr(args, "figure_format", None), getattr(args, "dpi", None)
    lo, hi = DPI_RANGE
    if dpi is not None and not lo <= dpi <= hi:
        raise UserError(f"--dpi {dpi}: allowed: {lo} to {hi} dots per inch")
    if path is not None:
        suffix = Path(path).suffix.lower().lstrip(".")
        if suffix in FORMATS:
            if fmt is not None and fmt != suffix:
                raise UserError(f"{path_flag} {path}: a .{suffix} file but --format {fmt}; "
                                f"allowed: a .{fmt} name, or no --format")
            fmt = suffix
        elif fmt is None:
            raise UserError(f"{path_flag} {path}: allowed: a file name ending in "
                            + ", ".join(f".{f}" for f in FORMATS) + " (or give --format)")
    return fmt or "png", dpi


def load_scenario_arg(args):
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    path = args.scenario or default_scenario_path()
    return load_scenario(path, overrides=args.overrides)


def output_folder(folder, flag: str):
    """Create an output folder now, so that a bad path fails before any flight is flown."""
    import os
    from pathlib import Path

    from gtm_adaptive.errors import UserError
    from gtm_adaptive.paths import shown

    out = Path(folder)
    where = shown(out)
    try:
        if out.exists() and not out.is_dir():
            raise UserError(f"{flag} {where}: exists and is not a folder; allowed: a folder "
                            "(created if missing)")
        out.mkdir(parents=True, exist_ok=True)
    except UserError:
        raise
    except (OSError, ValueError) as exc:
        reason = ("the path contains a NUL character" if isinstance(exc, ValueError)
                  else exc.strerror or str(exc))
        raise UserError(f"{flag} {where}: cannot create the folder: {reason}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise UserError(f"{flag} {where}: the folder is not writable")
    return out


def new_file(text: str, flag: str, suffix: str, force: bool = False):
    """The path of an output file the user named: ``suffix`` (``".png"``), refused when it
    exists (unless ``force``, for a regular file) or its folder does not."""
    from pathlib import Path

    from gtm_adaptive.errors import UserError

    path = Path(text)
    if path.suffix.lower() != suffix:
        raise UserError(f"{flag} {text}: allowed: a {suffix} file name")
    if path.exists() and not (force and path.is_file()):
        raise UserError(f"{flag} {text}: already exists; pass --force to replace it, or "
                        "choose another name")
    if not path.parent.exists():
        raise UserError(f"{flag} {text}: the folder {path.parent} does not exist")
    return path


NON_FINITE_KEY = "non_finite"
"""Key of :func:`print_json`'s object that lists the values JSON cannot hold."""


def json_safe(obj):
    """``obj`` as standard JSON data, and where it held non-finite numbers.

    JSON has no NaN or infinity: such a value becomes ``null``, and its place (a dotted key,
    ``rms_error_dps.p``) is listed with what it was (``"nan"``, ``"inf"``, ``"-inf"``).
    numpy scalars and arrays become numbers and lists; other objects their text.

    Returns
    -------
    tuple
        ``(data, {place: "nan" | "inf" | "-inf"})``.
    """
    import math

    found: dict[str, str] = {}

    def walk(value, where: str):
        if isinstance(value, dict):
            return {str(k): walk(v, f"{where}.{k}" if where else str(k))
                    for k, v in value.items()}
        if isinstance(value, (list, tuple)) or _is_array(value):
            return [walk(v, f"{where}[{i}]") for i, v in enumerate(list(value))]
        if hasattr(value, "item") and not isinstance(value, (str, bytes)):
            try:
                value = value.item()
            except (TypeError, ValueError):
                return str(value)
        if isinstance(value, bool) or value is None or isinstance(value, (int, str)):
            return value
        if isinstance(value, float):
            if math.isfinite(value):
                return value
            found[where or "value"] = ("nan" if math.isnan(value)
                                       else "inf" if value > 0 else "-inf")
            return None
        try:
            f = float(value)
        except (TypeError, ValueError, OverflowError):
            return str(value)
        return walk(f, where)

    return walk(obj, ""), found


def _is_array(value) -> bool:
    return type(value).__module__ == "numpy" and hasattr(value, "ndim") and value.ndim > 0


def print_json(obj) -> None:
    """Print ``obj`` as one standard JSON document (no NaN or Infinity literals).

    Non-finite numbers are printed as ``null``; a dict then also gets the key
    :data:`NON_FINITE_KEY`, which lists each such place and what it was.
    """
    data, found = json_safe(obj)
    if found and isinstance(data, dict):
        data[NON_FINITE_KEY] = found
    sys.stdout.write(json.dumps(data, indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


@contextlib.contextmanager
def os_errors_as_user_errors(flag: str = ""):
    """An operating-system error in the block (a full disk, a folder that became unwritable, a
    name too long) ends the command as a :class:`~gtm_adaptive.errors.UserError` naming the
    path, instead of a traceback."""
    from gtm_adaptive.errors import UserError
    from gtm_adaptive.paths import shown

    try:
        yield
    except OSError as exc:
        if isinstance(exc, BrokenPipeError):
            raise
        where = f" {shown(exc.filename)}" if exc.filename is not None else ""
        prefix = f"{flag}: " if flag else ""
        raise UserError(f"{prefix}cannot write{where}: {exc.strerror or exc}") from None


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
    if signum == getattr(signal, "SIGHUP", None):
        from gtm_adaptive.signals import detach_terminal

        detach_terminal()  # the terminal is gone: what is still written goes nowhere
    raise KeyboardInterrupt(f"signal {signum}")


#: The signals that end a command as Ctrl-C does: SIGTERM, and SIGHUP (the terminal closed).
INTERRUPT_SIGNALS = tuple(s for s in (signal.SIGTERM, getattr(signal, "SIGHUP", None))
                          if s is not None)


@contextlib.contextmanager
def sigterm_as_interrupt():
    """SIGTERM and SIGHUP end a flight like Ctrl-C does: the flight finalises its log, then
    stops."""
    old = {s: signal.signal(s, _raise_interrupt) for s in INTERRUPT_SIGNALS}
    try:
        yield
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)
