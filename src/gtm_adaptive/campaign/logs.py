"""The MCAP logs a campaign keeps (``keep_logs``): one per case, of its ``fly`` measure.

Layout::

    DIR/logs/case-<index>-<short id>.mcap   the log of the case's flight (index zero-padded to
                                            six digits, so that the names sort; the first eight
                                            characters of the case's id)

and the table's column ``fly.log`` holds that path relative to ``DIR``. The delay-margin
search's probe flights keep no log.

How a case's log is written, by the worker that flies it, on the worker's own file system:

- The flight logs to a hidden name of its own in the same folder,
  ``.case-<index>-<short id>.mcap.<pid>-<random>.partial``, taken exclusively as every log is
  (:class:`~gtm_adaptive.flightlog.McapSink`). When the flight has ended and its log is
  finalised, the file is renamed onto the case's name. A log under a case's name is therefore
  always whole, and a case that did not finish (its worker or the campaign killed) leaves at
  most a partial, which cannot block the case's re-run (every run takes a name of its own) and
  which the next run into the folder removes (:func:`remove_partials`).
- A case that runs may replace a log under its own name: such a log is of a run of this case
  that did not finish (killed between the rename and the writing of its row, or failed in a
  later measure); the flight is deterministic, so the log it leaves is the same flight. A log
  that an ``ok`` row names is never given to a case to run (:func:`log_name` takes the case's
  whole id instead).
- A log that cannot be written (a folder that cannot be made or written, a full disk) raises
  :class:`~gtm_adaptive.flightlog.FlightLogError` naming the file and the reason: the case is a
  failed row, its partial removed, and the campaign goes on.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Collection
from pathlib import Path

from gtm_adaptive import paths
from gtm_adaptive.campaign import folder as campaign_folder
from gtm_adaptive.campaign import table
from gtm_adaptive.flightlog import FlightLogError, McapSink

#: The logs' folder in the campaign folder.
LOGS = "logs"
#: Digits of the case index in a log's name (a campaign has at most a million cases).
INDEX_DIGITS = 6
#: Characters of the case id in a log's name.
SHORT_ID = 8
PARTIAL = ".partial"
WHAT = "the case's flight log"

#: Whether a case's log is written by the log's writer process (``McapSink(background=True)``,
#: as ``fly`` does) or in the worker's own process (False, the choice). The writer process takes
#: the encoding off the flight's process, but a campaign already keeps every core busy with its
#: workers, so it only moves that work onto a core another worker needs, and each case pays for
#: starting one more Python process (a 40 s flight takes a fraction of a second here). Measured
#: in one run on this 2-core machine (16 fly cases of 40 s flights differing by their noise
#: seed, a local cluster of 2 workers, the three variants interleaved, median of 3, load average
#: below 1.5): without logs 10.8 cases/s; logs written in the worker 6.6 cases/s (0.61x); logs
#: through a writer process 4.3 cases/s (0.40x). With 1 worker (12 cases) the writer process
#: does not win either: 0.57x in the worker, 0.55x through it. Both write the same bytes.
BACKGROUND = False

__all__ = ["BACKGROUND", "LOGS", "CaseLog", "done_logs", "log_name", "remove_partials"]


def log_name(index: int, case_id: str, taken: Collection[str] = ()) -> str:
    """The name of a case's log, ``case-000003-0123abcd.mcap``; with the case's whole id when
    the short name is ``taken`` (a log that a finished case's row names, as ``logs/NAME``)."""
    name = f"case-{index:0{INDEX_DIGITS}d}-{case_id[:SHORT_ID]}.mcap"
    if f"{LOGS}/{name}" in taken:
        name = f"case-{index:0{INDEX_DIGITS}d}-{case_id}.mcap"
    return name


def done_logs(out_dir) -> dict[str, str]:
    """``case.id -> fly.log`` of the ``ok`` rows of a campaign folder that name a log."""
    parts = table.read_parts(out_dir)
    if parts is None or "fly_log" not in parts.column_names:
        return {}
    rows = zip(parts.column("case_id").to_pylist(), parts.column("case_status").to_pylist(),
               parts.column("fly_log").to_pylist())
    return {cid: log for cid, status, log in rows
            if status == "ok" and isinstance(log, str) and log}


def remove_partials(out_dir) -> int:
    """Remove the partial logs of cases that did not finish from ``DIR/logs`` (on this file
    system, never through a link); never a case's log. Returns how many were removed."""
    out = campaign_folder.as_folder(out_dir)
    removed = 0
    try:
        names = out.list_names(LOGS)
    except (OSError, campaign_folder.CampaignError):
        return 0
    for name in names:
        if name.startswith(".case-") and ".mcap." in name and name.endswith(PARTIAL):
            removed += out.unlink(name, LOGS)
    return removed


class CaseLog:
    """The log of one case's flight: its sink, then kept under the case's name or discarded.

    Parameters
    ----------
    folder : str or Path
        The campaign's logs folder (created if missing).
    name : str
        The case's log name (:func:`log_name`).
    background : bool
        Write through the log's writer process (see :data:`BACKGROUND`).

    Raises
    ------
    FlightLogError
        The log cannot be written there (the message names the case's log and the reason).
    """

    WHAT = WHAT

    def __init__(self, folder: str | Path, name: str, background: bool = BACKGROUND) -> None:
        self.path = Path(folder) / name
        try:
            linked = os.path.islink(folder)
        except (OSError, ValueError):  # pragma: no cover - check_writable says why
            linked = False
        if linked:  # the campaign folder holds no links: nothing is written outside it
            raise FlightLogError(f"cannot write {WHAT} {paths.shown(self.path)}: its folder "
                                 f"{paths.shown(folder)} is a symbolic link; a campaign folder "
                                 "holds no links")
        paths.check_writable(self.path, WHAT, FlightLogError)
        self.partial = self.path.with_name(
            f".{name}.{os.getpid()}-{uuid.uuid4().hex[:8]}{PARTIAL}")
        self.sink = McapSink(self.partial, background=background, if_exists="refuse")

    def keep(self) -> Path:
        """Rename the finished log onto the case's name (replacing a log of an earlier run of
        the case that did not finish).

        Raises
        ------
        FlightLogError
            The rename failed (the partial is then removed).
        """
        try:
            os.replace(self.partial, self.path)
        except OSError as exc:
            self.discard()
            raise FlightLogError(f"cannot write {WHAT} {paths.shown(self.path)}: "
                                 f"{exc.strerror or exc}") from None
        return self.path

    def discard(self) -> None:
        """Close the sink if it is still open and remove the partial log (a name this log
        alone ever takes)."""
        try:
            self.sink.close({"status": "interrupted", "reason": "the case stopped with an error"})
        except FlightLogError:
            pass
        try:
            os.unlink(self.partial)
        except OSError:
            pass
