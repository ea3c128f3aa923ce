"""Worker processes that end with the process that started them.

A pool of flights (the delay-margin search's probes) must not outlive the command: a worker
still flying after its parent was interrupted, hung up on or killed holds the command's pipes
open and its core busy. :func:`process_pool` gives a ``ProcessPoolExecutor`` whose workers

- leave Ctrl-C and SIGHUP to the parent (which stops the pool and reports once);
- are killed by the system when the parent ends, however it ends (Linux's
  ``PR_SET_PDEATHSIG``; a worker whose parent is already gone when it starts exits);
- are killed by the parent when the block ends with an exception (an interrupt), instead of
  finishing the flights they had begun.
"""

from __future__ import annotations

import contextlib
import os
import signal
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor

try:  # Linux
    import ctypes

    _prctl = ctypes.CDLL(None, use_errno=True).prctl
except (OSError, AttributeError):  # pragma: no cover - not Linux
    _prctl = None

PR_SET_PDEATHSIG = 1

__all__ = ["end_with_parent", "kill_pool", "process_pool", "start_pool"]


def end_with_parent(parent: int, sig: int = signal.SIGKILL) -> None:
    """In a child process: have the system send ``sig`` when the parent ends; exit now if the
    parent ``parent`` is already gone."""
    if _prctl is not None:
        _prctl(PR_SET_PDEATHSIG, int(sig))
    if os.getppid() != parent:
        os._exit(1)


def _start_worker(parent: int, initializer: Callable[[], None] | None) -> None:
    for sig in (signal.SIGINT, signal.SIGHUP):
        signal.signal(sig, signal.SIG_IGN)
    end_with_parent(parent)
    if initializer is not None:
        initializer()


def start_pool(workers: int, initializer: Callable[[], None] | None = None
               ) -> ProcessPoolExecutor:
    """A process pool of ``workers`` whose workers end with this process (see the module);
    end it with ``shutdown()``, or :func:`kill_pool` on an interrupt."""
    return ProcessPoolExecutor(max_workers=workers, initializer=_start_worker,
                               initargs=(os.getpid(), initializer))


@contextlib.contextmanager
def process_pool(workers: int, initializer: Callable[[], None] | None = None
                 ) -> Iterator[ProcessPoolExecutor]:
    """:func:`start_pool` for a block: on leaving it normally the pool is shut down, waiting
    for its work; on an exception (``KeyboardInterrupt``) its workers are killed at once and the
    exception goes on."""
    pool = start_pool(workers, initializer)
    try:
        yield pool
    except BaseException:
        kill_pool(pool)
        raise
    else:
        pool.shutdown()


def kill_pool(pool: ProcessPoolExecutor) -> None:
    """End a pool now: its queued work is cancelled and its workers killed (the flights they
    were flying are not finished)."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        with contextlib.suppress(Exception):
            p.kill()
    for p in processes:
        with contextlib.suppress(Exception):
            p.join(5)
