"""Holding Ctrl-C, SIGTERM and SIGHUP over a block that must not be cut in two.

A flight, a log and a campaign are interrupted by SIGINT (Ctrl-C), SIGTERM and SIGHUP (the
terminal closed), which the command line turns into ``KeyboardInterrupt`` wherever the main
thread happens to be. A few blocks must
finish whole once begun: handing a batch of rows to the log's writer, taking or closing a file,
recording a finished campaign case and its row. :func:`held_signals` holds the two signals over
such a block; one that arrives meanwhile takes effect as the block ends.
"""

from __future__ import annotations

import contextlib
import errno
import os
import signal
import threading

try:  # the signal module's own functions, without its enum wrappers (about 3 us a call each)
    import _signal as _sig
except ImportError:  # pragma: no cover - not CPython
    _sig = signal

__all__ = ["HELD_SIGNALS", "detach_terminal", "held_signals"]

HELD_SIGNALS = tuple(int(s) for s in (signal.SIGINT, signal.SIGTERM,
                                      getattr(signal, "SIGHUP", None)) if s is not None)
"""The signals that interrupt a flight or a campaign (Ctrl-C, SIGTERM, SIGHUP); the log's
writer process ignores them, and finishes the log on the flight's word."""


@contextlib.contextmanager
def held_signals():
    """Hold SIGINT, SIGTERM and SIGHUP for the block: a signal that arrives meanwhile takes
    effect (its handler runs, e.g. raising ``KeyboardInterrupt``) when the block ends.

    Used where a step must not be cut in two: starting the writer (which inherits the blocked
    mask, so it cannot be stopped by them before it ignores them), handing over a batch or a
    message, taking the file, closing. Blocking the signals in this thread is not enough for
    Python's handlers, which run in the main thread whichever thread the signal reaches: in the
    main thread the handlers are also swapped for ones that only note the signal. Blocks nest:
    a block inside another holds nothing more (the outer block already holds them, and takes
    effect when it ends), so it costs no system call.
    """
    if not hasattr(_sig, "pthread_sigmask"):  # pragma: no cover - not POSIX
        yield
        return
    if getattr(_held, "depth", 0):
        _held.depth += 1
        try:
            yield
        finally:
            _held.depth -= 1
        return
    _held.depth = 1
    try:
        yield from _hold()
    finally:
        _held.depth = 0


_held = threading.local()  # how deep in held_signals blocks this thread is


def _hold():
    noted: list[tuple[int, object]] = []
    old_handlers = {}
    if threading.current_thread() is threading.main_thread():
        def note(signum, frame):
            noted.append((signum, frame))
        for sig in HELD_SIGNALS:
            old_handlers[sig] = _sig.signal(sig, note)
    old_mask = _sig.pthread_sigmask(_sig.SIG_BLOCK, HELD_SIGNALS)
    try:
        yield
    finally:
        _sig.pthread_sigmask(_sig.SIG_SETMASK, old_mask)
        for sig, handler in old_handlers.items():
            _sig.signal(sig, handler)
        for signum, frame in noted:
            handler = old_handlers[signum]
            if callable(handler):
                handler(signum, frame)
            elif handler == signal.SIG_DFL:
                signal.raise_signal(signum)


def detach_terminal() -> None:
    """After a SIGHUP (the terminal closed): point the standard streams that are a terminal at
    ``/dev/null``, so that what the command still writes as it ends (its summary, the word
    "interrupted") fails nowhere and the exit code stays the command's. Called from a signal
    handler: it only duplicates descriptors."""
    try:
        null = os.open(os.devnull, os.O_RDWR)
    except OSError:  # pragma: no cover - no /dev/null
        return
    try:
        for fd in (0, 1, 2):
            if _terminal(fd):
                try:
                    os.dup2(null, fd)
                except OSError:
                    pass
    finally:
        os.close(null)


def _terminal(fd: int) -> bool:
    """Whether ``fd`` is a terminal, or one that hung up (every write to it fails with EIO,
    and it no longer says it is a terminal)."""
    try:
        if os.isatty(fd):
            return True
        os.write(fd, b"")
    except OSError as exc:
        return exc.errno == errno.EIO
    return False
