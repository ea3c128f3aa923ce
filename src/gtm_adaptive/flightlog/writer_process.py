"""The flight log's writer process: MCAP encoding, compression and writing off the flight's process.

A :class:`~gtm_adaptive.flightlog.sink.McapSink` in background mode (the default) starts one
writer process when it is created. The writer process runs the same
:class:`~gtm_adaptive.flightlog.chunks.LogWriter` as the synchronous mode, so the file is byte
for byte the one the flight's own process would have written.

Parent and writer share
-----------------------
- A ring of :data:`RING_ROWS` rows of the step channels every flight logs in shared memory (an
  anonymous memory file mapped by both): ``t`` and the rows of the flight's step channels
  (:attr:`~gtm_adaptive.flightdata.FlightData.channels`), laid out when the log opens; a
  flight with more channels has as many fewer rows in the same memory. A flush copies its
  rows into the ring (a few kilobytes per batch) and sends their place; the writer encodes them
  from the ring and hands the place back. When the ring is full (a slow disk), the flush waits:
  the writer is never more than the ring behind, and memory does not grow.
- One ordered channel (a socket pair; small pickled messages) for ``open``, ``rows``, ``many``
  and ``close`` one way and ``ready``, ``free``, ``error`` and ``closed`` the other. The tuner's
  windows and the events are queued (:meth:`WriterProcess.queue`) and go with the next
  ``rows`` message (or before ``close``), in the order they came: the writer would hold them
  until the rows after them anyway, and each message sent wakes the writer, whose work then
  competes with the flight's for a core.
  The ``open`` message is followed by the log file's descriptor (``SCM_RIGHTS``): the flight
  takes the file (:func:`gtm_adaptive.paths.claim_file`) when it starts, and the writer only
  ever writes to the descriptor it is handed. It opens, truncates and deletes nothing.

The writer process
------------------
- Runs at a lower priority than the flight (:data:`WRITER_NICE`), in a session of its own:
  where the kernel groups processes by session for scheduling (Linux's autogroups, on by
  default), a writer in the flight's session would take its CPU time from the flight's
  share of a busy machine, whatever its nice value; in its own session, with the session's
  nice value raised as well, it takes it from the machine's idle time first and yields to
  the flight.
- Ignores SIGINT and SIGTERM (in its own session it does not get a terminal's Ctrl-C or
  hang-up at all, but a signal may still be sent to it): the flight handles them and closes
  its sinks, which ends the writer with the flight's status. Both signals are held blocked
  from the moment the writer is started until it ignores them.
- Ends on the ``close`` message, or when the flight's process is gone (end of file on the
  channel, or the writer's parent changed): then it writes everything it received and finishes
  the file without the ``flight`` status record (the reader reports status None). A writer
  that was never handed a file simply exits.
- Reports an error (disk full, ...) once; the flight raises it as a
  :class:`~gtm_adaptive.flightlog.format.FlightLogError` at its next flush or at close. After an
  error the writer writes nothing more and only hands the ring back.

It is started as a fresh interpreter that imports only the flight log modules (not the flight's
main script, which ``multiprocessing``'s spawn start method would run again), so it never runs
user code and starts in about a tenth of a second.
"""

from __future__ import annotations

import json
import mmap
import os
import select
import signal
import socket
import subprocess
import sys
import tempfile
import time
from multiprocessing.connection import Connection
from pathlib import Path
from typing import NamedTuple

import numpy as np

from gtm_adaptive.flightdata import CHANNELS, STEP_CHANNELS, FlightData
from gtm_adaptive.flightlog.chunks import LogWriter
from gtm_adaptive.flightlog.format import FlightLogError
from gtm_adaptive.signals import HELD_SIGNALS, held_signals

RING_ROWS = 2048
"""Rows the ring holds (17 s of flight at 120 Hz, 0.8 MB): how far the flight may run ahead of
the writer before a flush waits."""

STALL_TIMEOUT_S = 60.0
"""A flush waiting for ring space, or a close waiting for the writer, gives up after this long
without any progress of the writer."""

EXIT_TIMEOUT_S = 10.0
"""Time the writer has to exit after it reported the file closed."""

WRITER_NICE = 5
"""The writer runs at a lower priority than the flight: when the flight, the viewer and the
writer want more cores than there are, the flight goes first and the writer catches up from
the ring. Set as the process's nice value and as its session's (``/proc/self/autogroup``,
where there is one)."""

_AUTOGROUP = "/proc/self/autogroup"

PARENT_CHECK_S = 1.0
"""How often an idle writer checks that the flight's process is still there, s."""

_THREAD_POOLS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
_BOOT = ("import json, sys; sys.path[:] = json.loads(sys.argv[1]); "
         "from gtm_adaptive.flightlog.writer_process import main; main()")
_ROW_BYTES = 8 * (1 + sum(len(spec.fields) for spec in STEP_CHANNELS))  # of the memory's size
_FD_TAG = b"F"


class RingRows(NamedTuple):
    """The ring seen as flight data: ``t`` and ``arrays`` indexed by ring slot."""

    t: np.ndarray
    arrays: dict[str, np.ndarray]


class Ring:
    """Rows of the step channels in memory shared with the writer process.

    Parameters
    ----------
    fd : int
        A file of at least ``rows * row bytes`` bytes (the anonymous memory file).
    rows : int
        Number of rows of the step channels every flight logs the memory holds.

    Attributes
    ----------
    rows : int
        Rows of the current layout (:meth:`layout`; first that of every flight's channels).
    """

    def __init__(self, fd: int, rows: int) -> None:
        self._size = rows * _ROW_BYTES
        self._map = mmap.mmap(fd, self._size)
        self.layout([spec.topic for spec in STEP_CHANNELS])

    def layout(self, topics) -> None:
        """Lay the memory out for the step channels ``topics`` (the rows shrink as they
        widen); both sides lay it out alike before any row is handed over."""
        wanted = set(topics)
        specs = [spec for spec in CHANNELS if spec.topic in wanted]
        width = 1 + sum(len(spec.fields) for spec in specs)
        rows = self._size // (8 * width)
        self.rows = rows
        arrays = {}
        offset = 8 * rows
        for spec in specs:
            arrays[spec.topic] = np.ndarray((rows, len(spec.fields)), dtype=np.float64,
                                            buffer=self._map, offset=offset)
            offset += 8 * rows * len(spec.fields)
        self.view = RingRows(np.ndarray((rows,), dtype=np.float64, buffer=self._map), arrays)

    @staticmethod
    def create_file(rows: int) -> int:
        """A new anonymous memory file for a ring of ``rows`` rows; returns its descriptor."""
        size = rows * _ROW_BYTES
        if hasattr(os, "memfd_create"):
            fd = os.memfd_create("gtm-adaptive-flight-log")
        else:  # pragma: no cover - systems without memfd: an unlinked temporary file
            fd, name = tempfile.mkstemp(prefix="gtm-adaptive-ring-")
            os.unlink(name)
        os.ftruncate(fd, size)
        return fd

    def put(self, slot: int, data: FlightData, start: int, stop: int) -> None:
        """Copy rows ``[start, stop)`` of ``data`` (its channels) to slots
        ``[slot, slot + stop - start)``."""
        end = slot + stop - start
        self.view.t[slot:end] = data.t[start:stop]
        rings = self.view.arrays
        for topic, rows in data.arrays.items():
            rings[topic][slot:end] = rows[start:stop]

    def close(self) -> None:
        self.view = None
        self._map.close()


def _describe(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror
    return f"{type(exc).__name__}: {exc}"


class WriterProcess:
    """The flight's side of the writer process.

    Parameters
    ----------
    rows : int, optional
        Ring size, rows.

    Raises
    ------
    OSError
        The process could not be started (the sink then writes in its own process).

    Notes
    -----
    The log file is handed over by :meth:`open`. Errors of the writer are kept in
    :attr:`error` and raised by the sink; the methods here never raise for them, except
    :meth:`check`.
    """

    def __init__(self, *, rows: int = RING_ROWS) -> None:
        self.path: Path | None = None
        self.error: str | None = None
        self.reported = False
        self.ready_s: float | None = None
        self._pos = 0  # ring rows handed out, skipped tails included (grows without bound)
        self._reserved = 0
        self._freed = 0  # ring rows handed back by the writer
        self._closed_reply = False
        self._broken = False
        self._queued: list[tuple] = []  # windows and events for the next message
        self.proc = None
        fd = Ring.create_file(rows)
        try:
            self.ring = Ring(fd, rows)
            ours, theirs = socket.socketpair()
        except BaseException:
            if hasattr(self, "ring"):
                self.ring.close()
            os.close(fd)
            raise
        try:
            # the writer imports the package from where this process does (as multiprocessing's
            # spawn does: the same sys.path), and nothing of the flight's main script
            cmd = [sys.executable, "-c", _BOOT, json.dumps(sys.path), str(theirs.fileno()),
                   str(fd), str(rows), str(os.getpid())]
            # the writer does no linear algebra: no thread pools (faster start and exit)
            env = {**os.environ, **dict.fromkeys(_THREAD_POOLS, "1")}
            self._t0 = time.perf_counter()
            with held_signals():
                self.proc = subprocess.Popen(cmd, pass_fds=(theirs.fileno(), fd), env=env,
                                             stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                             start_new_session=True)
                self._sock = ours
                self.conn = Connection(os.dup(ours.fileno()))
        except BaseException:
            if self.proc is not None:  # interrupted right after the start: stop it again
                self.proc.kill()
                self.proc.wait()
            ours.close()
            self.ring.close()
            raise
        finally:
            theirs.close()
            os.close(fd)
        self._poll = select.poll()  # one poll object: far cheaper than Connection.poll per call
        self._poll.register(self.conn.fileno(), select.POLLIN)

    @property
    def max_rows(self) -> int:
        """Most rows of one message: half the ring."""
        return self.ring.rows // 2

    @property
    def pid(self) -> int:
        return self.proc.pid

    @property
    def alive(self) -> bool:
        """Whether the channel to the writer still works (as far as this side knows)."""
        return not self._broken and self.error is None

    # -- channel -----------------------------------------------------------------------------
    def _fail(self, message: str) -> None:
        if self.error is None:
            self.error = message

    def _gone(self) -> None:
        """The channel failed: the writer process has ended (or is ending)."""
        self._broken = True
        try:
            code = self.proc.wait(timeout=1.0)
        except subprocess.TimeoutExpired:
            code = None
        self._fail("the log writer process ended unexpectedly"
                   + (f" (exit code {code})" if code is not None else ""))

    def post(self, msg: tuple) -> bool:
        """Send one message (in order); a writer that is gone is recorded as an error.
        Returns whether it was sent."""
        if self._broken:
            return False
        try:
            with held_signals():  # a message cut in two would break the channel
                self.conn.send(msg)
        except (OSError, ValueError):
            self._gone()
            return False
        return True

    def queue(self, msg: tuple) -> None:
        """Queue a ``window`` or ``event`` message: it goes with the next rows, or before the
        close."""
        self._queued.append(msg)

    def _take_queued(self) -> tuple:
        queued, self._queued = tuple(self._queued), []
        return queued

    def open(self, fd: int, path: Path, args: dict) -> bool:
        """Hand the writer its file (``fd``, which stays the caller's to close) and the start of
        the log. Returns False when the writer is gone (the file was not handed over)."""
        self.path = path
        self.drain()
        self.ring.layout(args.get("topics", [spec.topic for spec in STEP_CHANNELS]))
        if self._broken or not self.post(("open", args)):
            return False
        try:
            socket.send_fds(self._sock, [_FD_TAG], [fd])
        except OSError:
            self._gone()
            return False
        return True

    def drain(self, timeout: float = 0.0) -> bool:
        """Handle the writer's messages; waits up to ``timeout`` s for the first. Returns
        whether any arrived."""
        if self._broken:
            return False
        got = False
        try:
            while self._poll.poll(1000.0 * timeout):
                msg = self.conn.recv()
                got = True
                timeout = 0.0
                op = msg[0]
                if op == "free":
                    self._freed = msg[1]
                elif op == "ready":
                    self.ready_s = time.perf_counter() - self._t0
                elif op == "error":
                    self._fail(msg[1])
                elif op == "closed":
                    self._closed_reply = True
                    if msg[1]:
                        self._fail(msg[1])
                    break
        except (EOFError, OSError):
            if not self._closed_reply:
                self._gone()
            return True
        return got

    def check(self) -> None:
        """Raise a writer error not raised before."""
        self.drain()
        if self.error is not None and not self.reported:
            self.reported = True
            raise FlightLogError(f"cannot write the flight log {self.path}: {self.error}")

    def _wait(self, done, what: str) -> bool:
        """Handle messages until ``done()``; gives up when the writer is gone or after
        :data:`STALL_TIMEOUT_S` without any message. Returns ``done()``."""
        last = time.monotonic()
        while not done() and not self._broken:
            if self.drain(timeout=0.2):
                last = time.monotonic()
            elif self.proc.poll() is not None:
                if not self.drain() and not done():
                    self._gone()
            elif time.monotonic() - last > STALL_TIMEOUT_S:
                self._fail(f"the log writer made no progress for {STALL_TIMEOUT_S:g} s "
                           f"({what})")
                break
        return done()

    def wait_ready(self) -> float:
        """Wait until the writer has started; returns its start-up time, s (NaN if it failed)."""
        self._wait(lambda: self.ready_s is not None, "starting")
        return self.ready_s if self.ready_s is not None else float("nan")

    # -- rows --------------------------------------------------------------------------------
    def reserve(self, m: int) -> int | None:
        """Wait until the ring has room for ``m`` contiguous rows (at most :attr:`max_rows`);
        returns their first slot, or None when the writer failed meanwhile. Nothing is handed
        over yet: the wait may be interrupted."""
        rows = self.ring.rows
        pos = self._pos
        if pos % rows + m > rows:  # the rows of a message are contiguous: skip the ring's tail
            pos += rows - pos % rows
        end = pos + m
        if end - self._freed > rows and not self._wait(
                lambda: end - self._freed <= rows or self.error is not None, "the ring is full"):
            return None
        if self.error is not None:
            return None
        self._reserved = pos
        return pos % rows

    def rows(self, data: FlightData, start: int, stop: int) -> None:
        """Hand over rows ``[start, stop)`` as one chunk, in the room :meth:`reserve` just
        found for them."""
        pos = self._reserved
        end = pos + stop - start
        self._pos = end
        self.ring.put(pos % self.ring.rows, data, start, stop)
        self.post(("rows", pos % self.ring.rows, start, stop - start, end, self._take_queued()))

    def _wait_exit(self, timeout: float) -> None:
        """Wait for the writer to exit (raises :class:`subprocess.TimeoutExpired`). A process
        descriptor, where there is one, wakes us the moment it exits, where ``Popen.wait``
        polls with sleeps of milliseconds."""
        if self.proc.returncode is None and hasattr(os, "pidfd_open"):
            try:
                fd = os.pidfd_open(self.proc.pid)
            except OSError:
                pass
            else:
                try:
                    select.select([fd], [], [], timeout)
                finally:
                    os.close(fd)
        self.proc.wait(timeout=timeout)

    def close(self, flight: dict[str, str] | None) -> None:
        """Send the close message (with the ``flight`` record, or None), wait for the file to be
        finished and the writer to exit (a writer that makes no progress is killed).

        The message goes out whole even if a signal comes; the wait after it may be
        interrupted, and the writer still finishes the file on its own.
        """
        try:
            with held_signals():
                self.drain()
                if self._queued:
                    self.post(("many", self._take_queued()))
                self.post(("close", flight))
            self._wait(lambda: self._closed_reply, "finishing the file")
            if not self._closed_reply and self.proc.poll() is None:
                self.proc.kill()
            try:
                self._wait_exit(EXIT_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=EXIT_TIMEOUT_S)
                self._fail(f"the log writer did not exit within {EXIT_TIMEOUT_S:g} s")
        finally:
            self.conn.close()
            self._sock.close()
            self.ring.close()


# -- the writer process ----------------------------------------------------------------------

class _Writer:
    """The writer process's state: the log, the ring, the first error."""

    def __init__(self, conn: Connection, ring: Ring, parent: int) -> None:
        self.conn = conn
        self.ring = ring
        self.parent = parent
        self.error: str | None = None
        self.stream = None
        self.log: LogWriter | None = None
        self.send(("ready",))

    def send(self, msg: tuple) -> None:
        try:
            self.conn.send(msg)
        except OSError:  # the flight is gone; what it sent is still written
            pass

    def fail(self, exc: BaseException) -> None:
        if self.error is None:
            self.error = _describe(exc)
            self.send(("error", self.error))

    def _receive_file(self) -> None:
        with socket.socket(fileno=os.dup(self.conn.fileno())) as sock:
            tag, fds, _, _ = socket.recv_fds(sock, len(_FD_TAG), 1)
        if tag != _FD_TAG or len(fds) != 1:
            for fd in fds:
                os.close(fd)
            raise OSError("the log file was not handed over")
        self.stream = os.fdopen(fds[0], "wb")

    def handle(self, msg: tuple) -> None:
        op = msg[0]
        if op == "open":
            try:
                self._receive_file()
            except Exception as exc:  # noqa: BLE001 - reported to the flight
                self.fail(exc)
                return
        if op in ("rows", "many"):
            for queued in msg[-1]:  # the windows and events that came before the rows
                self.handle(queued)
        if self.error is None:
            try:
                if op == "rows":
                    _, slot, start, m, _, _ = msg
                    self.log.rows(self.ring.view, slot, slot + m, start)
                elif op == "open":
                    self.ring.layout(msg[1].get("topics", [s.topic for s in STEP_CHANNELS]))
                    self.log = LogWriter(self.stream)
                    self.log.start(**msg[1])
                elif op == "window":
                    self.log.window(*msg[1:])
                elif op == "event":
                    self.log.event(*msg[1:])
            except Exception as exc:  # noqa: BLE001 - reported to the flight
                self.fail(exc)
        if op == "rows":
            self.send(("free", msg[4]))

    def run(self) -> None:
        """Serve messages until ``close`` or until the flight's process is gone."""
        conn = self.conn
        flight = None
        while True:
            try:
                if not conn.poll(PARENT_CHECK_S):
                    if os.getppid() != self.parent:
                        break
                    continue
                msg = conn.recv()
            except (EOFError, OSError):
                break  # the flight is gone: finish the file without its status
            if msg[0] == "close":
                flight = msg[1]
                break
            self.handle(msg)
        if self.stream is not None:
            try:
                if self.error is None and self.log is not None:
                    self.log.finish(flight)
            except Exception as exc:  # noqa: BLE001 - reported to the flight
                self.fail(exc)
            try:
                self.stream.close()
            except Exception as exc:  # noqa: BLE001 - reported to the flight
                self.fail(exc)
        self.send(("closed", self.error))


def main() -> None:
    """Entry of the writer process: ``sys.path channel ring rows parent`` on the command
    line."""
    for sig in HELD_SIGNALS:
        signal.signal(sig, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, HELD_SIGNALS)
    try:
        os.nice(WRITER_NICE)
    except OSError:  # pragma: no cover - not allowed here: same priority as the flight
        pass
    if os.getsid(0) == os.getpid():  # never the flight's session: only a session of its own
        try:  # the session's share too (Linux's autogroups), where the kernel has them
            with open(_AUTOGROUP, "w") as f:
                f.write(f"{WRITER_NICE}\n")
        except OSError:  # pragma: no cover - no autogroups, or not allowed
            pass
    conn_fd, ring_fd, rows, parent = sys.argv[2:6]
    conn = Connection(int(conn_fd))
    ring = Ring(int(ring_fd), int(rows))
    os.close(int(ring_fd))
    writer = _Writer(conn, ring, int(parent))
    try:
        writer.run()
    finally:
        conn.close()
        ring.close()
    # the file is closed and the flight told: skip the interpreter's teardown (tens of ms)
    os._exit(0)
