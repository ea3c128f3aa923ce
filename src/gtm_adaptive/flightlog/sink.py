"""The flight loop's logging sink: one MCAP file per flight.

The sink protocol (called by :class:`~gtm_adaptive.flight.Flight`): :meth:`McapSink.open` when
the flight is ready to start, :meth:`McapSink.flush` with each batch of finished rows,
:meth:`McapSink.window` and :meth:`McapSink.event` as they happen, :meth:`McapSink.close` with
the flight's status.

What a log promises
-------------------
- Nothing is opened, created or truncated before :meth:`McapSink.open`: creating the sink only
  checks the path (a path that cannot be written is refused there, before any flight starts).
- :meth:`McapSink.open` takes the file atomically (:func:`gtm_adaptive.paths.claim_file`): a new
  file is created exclusively and locked, so two flights never write one file. ``if_exists``
  says what happens to a file that exists: ``"replace"`` (a regular file, not held by another
  writer), ``"refuse"``, or ``"rename"`` (the next free name; :attr:`McapSink.path` is then the
  name taken).
- Every step handed to :meth:`McapSink.flush` is written exactly once, also when a flight hands
  the same rows again after an interruption; the hand-over of a batch is never cut in two by
  SIGINT or SIGTERM (they are held for that moment and delivered right after).
- Rows are handed over a second of flight at a time (:data:`HANDOVER_S`), each hand-over ends a
  chunk and hands it to the operating system (in background mode: as soon as the writer
  process has written it, normally well within the next second). The tuner's windows and the
  events go with the rows (in background mode: with the next hand-over). A hard kill of the
  flight's process loses the rows not yet handed over (at most about a second), and the
  windows and events of that time, and nothing the writer process was handed; a hard kill of
  both loses about the last second or two.

Where the work is done
----------------------
By default (``background=True``) the encoding, compression and writing run in a writer process
(:mod:`gtm_adaptive.flightlog.writer_process`), started when the sink is created so that its
start overlaps the trim; the flight only copies each batch into a ring in shared memory.
``background=False`` does everything in the calling process. Both run the same
:class:`~gtm_adaptive.flightlog.chunks.LogWriter`, so they write the same bytes.
"""

from __future__ import annotations

import os
import subprocess
import time
from collections.abc import Mapping, Sequence
from pathlib import Path

from gtm_adaptive import paths
from gtm_adaptive.flightdata import TUNER_FIELDS, FlightData
from gtm_adaptive.flightlog.chunks import LogWriter, pieces
from gtm_adaptive.flightlog.format import (
    FlightLogError,
    check_axis,
    check_kind,
    flight_metadata,
    plain,
    scenario_metadata,
)
from gtm_adaptive.flightlog.writer_process import WriterProcess, held_signals

WHAT = "the flight log"

HANDOVER_S = 0.9
"""Rows are handed to the log's writer once this much flight (s) has gathered, so a chunk holds
about a second of flight (two of the flight's half-second batches): the per-chunk work (the
hand-over, the framing, the compression call) is then spread over twice the steps
(``tools/loopcost.py``). Whatever is left is handed over at :meth:`McapSink.close`."""


BACKGROUND_FROM_S = 30.0
"""``fly`` writes the log of a flight this long (s of flight) or longer through the writer
process, a shorter one in its own process. The writer process costs some 0.25 s of CPU time to
start (a fresh interpreter importing numpy and the log's modules) and saves the flight about
4 us a step (``tools/bench.py``: (c) against (c0)); the start overlaps the flight's only while
the flight is still being set up, so a 3 s flight waited for it, while 30 s of flight (3,600
steps at 120 Hz) save about as much as the start costs. On a machine whose cores are all busy
the writer's work is not hidden at all, and a log written in the flight's process costs less
CPU time in all."""


def _reason(exc: BaseException) -> str:
    return exc.strerror if isinstance(exc, OSError) and exc.strerror else \
        f"{type(exc).__name__}: {exc}"


def scenario_view(resolved: Mapping[str, object]) -> dict[str, object]:
    """What the log's scene and log lines take from the scenario: the damage case flown and a
    tuning flight's gain bounds."""
    def table(name: str) -> Mapping:
        value = resolved.get(name)
        return value if isinstance(value, Mapping) else {}

    damage, adaptation, tuner = table("damage"), table("adaptation"), table("tuner")
    bounds = None
    if adaptation.get("mode") == "tuned":
        try:
            bounds = (float(tuner["gamma_min"]), float(tuner["gamma_max"]))
        except (KeyError, TypeError, ValueError):
            bounds = None
    case = damage.get("case") if damage.get("enabled") else None
    return {"damage_case": case if isinstance(case, str) else None, "tuner_bounds": bounds}


class McapSink:
    """Sink writing a flight to an MCAP file.

    Parameters
    ----------
    path : str or Path
        File to write. Checked here, before any flight starts: a path that cannot be written
        raises :class:`~gtm_adaptive.flightlog.format.FlightLogError`; missing folders are
        created. The file itself is taken only by :meth:`open`.
    background : bool, optional
        Encode, compress and write in a writer process started here (default), so that logging
        costs the flight only a copy of each batch. False: everything in the calling process.
        Both write the same bytes. When the writer process cannot be started the sink writes in
        the calling process (:attr:`background` then reads False).
    if_exists : {"replace", "refuse", "rename"}, optional
        What :meth:`open` does when the file exists (see :data:`gtm_adaptive.paths.IF_EXISTS`);
        ``"refuse"`` is also checked here. Default ``"replace"``.
    hint : str, optional
        Added to the message that refuses an existing file (e.g. the flag that replaces it).

    Notes
    -----
    State: the claimed file, the log writer (here or in the writer process), the index of the
    first step not yet handed over. ``close`` is idempotent and safe after an exception. A
    failure to write (disk full, ...) is raised as :class:`FlightLogError` by the next
    :meth:`flush` or by :meth:`close`, once; the sink then ignores further rows.
    """

    def __init__(self, path: str | os.PathLike[str], *,
                 background: bool = True, if_exists: str = "replace", hint: str = "") -> None:
        if if_exists not in paths.IF_EXISTS:
            raise ValueError(f"if_exists={if_exists!r}; allowed: {', '.join(paths.IF_EXISTS)}")
        self.path = Path(path)
        self.if_exists = if_exists
        self._hint = hint
        paths.check_writable(self.path, WHAT, FlightLogError,
                             exists_ok=if_exists != "refuse", hint=hint)
        self._log: LogWriter | None = None  # in-process mode, once open
        self._stream = None
        self._error: str | None = None  # in-process mode: the first failure
        self._reported = False
        self._closed = False
        self._opened = False
        self._tuned: tuple[str, ...] = ()
        self._next = 0  # the first step not yet handed over
        self._data: FlightData | None = None  # the flight's rows, from the first flush
        self._given = 0  # the end of the rows flush was given
        self._gathering: int | None = None  # the first row gathering for the next hand-over
        self.steps_written = 0
        self.encode_s = 0.0  # time spent in flush(), s (for cost reports)
        self._proc: WriterProcess | None = None
        if background and os.name == "posix":
            try:
                self._proc = WriterProcess()
            except (OSError, ValueError, subprocess.SubprocessError):
                self._proc = None  # no writer process: write here

    @property
    def opened(self) -> bool:
        """Whether :meth:`open` took the file (:attr:`path` then names it)."""
        return self._opened

    @property
    def background(self) -> bool:
        """Whether a writer process does the writing."""
        return self._proc is not None

    @property
    def writer_pid(self) -> int | None:
        """The process id of the writer process (None in the synchronous mode)."""
        return None if self._proc is None else self._proc.pid

    def wait_until_ready(self) -> float:
        """Wait until the writer process has started; returns its start-up time, s (0 in the
        synchronous mode)."""
        return 0.0 if self._proc is None else self._proc.wait_ready()

    # -- sink protocol -------------------------------------------------------------------------

    def open(self, data: FlightData, *, scenario_resolved: Mapping[str, object],
             scenario_name: str, scenario_text: str, scenario_filename: str,
             tuned_axes: Sequence[str], target_pm_deg: float | None) -> None:
        """Take the file and start it: header, schemas, channels, metadata and the scenario
        attachment.

        Raises
        ------
        FlightLogError
            The file cannot be taken (it exists and ``if_exists`` refuses it, another flight
            holds it, it became unwritable) or its start cannot be written.
        """
        if self._closed:
            raise RuntimeError("the flight log is closed")
        if self._opened:
            raise RuntimeError("the flight log is already open")
        args = {"scenario": scenario_metadata(
                    scenario_resolved=scenario_resolved, scenario_name=scenario_name,
                    scenario_filename=scenario_filename, tuned_axes=tuned_axes,
                    target_pm_deg=target_pm_deg),
                "tuned_axes": tuple(tuned_axes), "scenario_text": str(scenario_text),
                "scenario_filename": str(scenario_filename), "create_time_ns": time.time_ns(),
                "topics": tuple(spec.topic for spec in data.channels),
                **scenario_view(scenario_resolved)}
        with held_signals():
            claim = paths.claim_file(self.path, WHAT, FlightLogError, if_exists=self.if_exists,
                                     hint=self._hint)
            self.path = claim.path
            self._tuned = tuple(tuned_axes)
            self._opened = True
            proc = self._proc
            if proc is not None:
                handed = proc.open(claim.fd, claim.path, args)
                if handed:
                    claim.close()  # the writer holds the file (and its lock) now
                    return
                proc.close(None)  # the writer is gone before it got the file: write here
                self._proc = None
            try:
                self._stream = os.fdopen(claim.fd, "wb")
                self._log = LogWriter(self._stream)
                self._log.start(**args)
            except OSError as exc:
                claim.remove()  # a start that could not be written: no husk left behind
                if self._stream is not None:
                    try:
                        self._stream.close()
                    except OSError:
                        pass
                else:
                    claim.close()
                self._log = None
                self._closed = True
                raise FlightLogError(f"cannot write {WHAT} {paths.shown(self.path)}: "
                                     f"{_reason(exc)}") from None

    def flush(self, data: FlightData, start: int, stop: int) -> None:
        """Take rows ``[start, stop)`` of every step channel: they are written, a chunk per
        :data:`HANDOVER_S` of flight, once that much has gathered (the rest at :meth:`close`).
        Rows already handed over are left out.

        Raises
        ------
        FlightLogError
            The file cannot be written (reported once).
        """
        if not self._opened or self._closed:
            return
        self._data = data
        start = max(start, self._next)
        if stop <= start:
            return
        self._given = max(self._given, stop)
        if self._gathering is None:
            self._gathering = start
        start = self._gathering
        if data.t[stop - 1] - data.t[start] < HANDOVER_S - 1e-9:
            return  # not a chunk's worth yet (nor NaN times: those wait for close)
        self._hand_over(data, start, stop)

    def _hand_over(self, data: FlightData, start: int, stop: int) -> None:
        """Write rows ``[start, stop)`` (not yet handed over) and end the chunk."""
        self._gathering = None
        t0 = time.perf_counter()
        proc = self._proc
        if proc is None:
            if self._log is None or self._error is not None:
                return
            with held_signals():
                try:
                    for a, b in pieces(data.t, start, stop):
                        self._log.rows(data, a, b)
                except OSError as exc:
                    self._error = _reason(exc)
                self._next = self._log.next_step
            self.steps_written = self._next
            self.encode_s += time.perf_counter() - t0
            self._check()
            return
        if proc.reported:
            return
        proc.check()
        for a, b in pieces(data.t, start, stop):
            for a2 in range(a, b, proc.max_rows):  # never cut at rates up to 1 kHz
                b2 = min(b, a2 + proc.max_rows)
                if proc.reserve(b2 - a2) is None:
                    proc.check()
                    return
                with held_signals():
                    proc.rows(data, a2, b2)
                    self._next = b2
        proc.check()
        self.steps_written = max(self.steps_written, self._next)
        self.encode_s += time.perf_counter() - t0

    def window(self, axis: str, t_s: float, record: Mapping[str, float]) -> None:
        """Queue one tuner window of ``axis`` (fields :data:`TUNER_FIELDS`)."""
        if not self._opened or self._closed:
            return
        check_axis(axis, self._tuned)
        if self._proc is not None:
            self._proc.queue(("window", axis, float(t_s),
                              {f: float(record[f]) for f in TUNER_FIELDS}))
        elif self._log is not None:
            self._log.window(axis, t_s, record)

    def event(self, t_s: float, kind: str, detail: Mapping[str, object]) -> None:
        """Queue one flight event."""
        if not self._opened or self._closed:
            return
        check_kind(kind)
        if self._proc is not None:
            self._proc.queue(("event", float(t_s), kind, plain(dict(detail))))
        elif self._log is not None:
            self._log.event(t_s, kind, detail)

    def close(self, status: Mapping[str, object] | None = None) -> None:
        """Write what is queued and the ``flight`` record, finalise and close the file. A sink
        never opened leaves nothing behind.

        In background mode, waits until the writer process has finished the file and exited.

        Raises
        ------
        FlightLogError
            The file could not be written, and this was not raised before.
        """
        if self._closed:
            return
        data = self._data
        failed = None
        start = self._gathering
        if self._opened and data is not None and start is not None and self._given > start:
            try:
                self._hand_over(data, start, self._given)  # the rows still gathering
            except FlightLogError as exc:  # raised once the file is finished
                failed = exc
        self._closed = True
        flight = None if status is None else flight_metadata(status)
        try:
            self._finish(flight)
        finally:
            if failed is not None:
                raise failed

    def _finish(self, flight: dict[str, str] | None) -> None:
        if self._proc is not None:
            self._proc.close(flight if self._opened else None)
            self._proc.check()
            return
        if self._log is None:
            return
        with held_signals():
            try:
                if self._error is None:
                    self._log.finish(flight)
            except OSError as exc:
                self._error = _reason(exc)
            finally:
                try:
                    self._stream.close()
                except OSError as exc:
                    if self._error is None:
                        self._error = _reason(exc)
        self._check()

    def _check(self) -> None:
        if self._error is not None and not self._reported:
            self._reported = True
            raise FlightLogError(f"cannot write {WHAT} {paths.shown(self.path)}: {self._error}")

    def __enter__(self) -> McapSink:  # noqa: PYI034
        return self

    def __exit__(self, *exc: object) -> None:
        self.close({"status": "interrupted", "reason": "the flight stopped with an error"}
                   if exc[0] is not None else None)
