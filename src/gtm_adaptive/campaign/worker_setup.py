"""Preload of the local cluster's worker processes: Ctrl-C is the campaign's to handle.

A Ctrl-C in a terminal reaches every process of its group, the local cluster's workers too. They
ignore it, so that the campaign (the client) alone stops: it keeps every finished case, cancels
the rest and closes the cluster, with one message and no worker's traceback.
"""

from __future__ import annotations

import signal


def dask_setup(worker) -> None:
    """Called by Dask in each worker process as it starts."""
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # pragma: no cover - not the main thread: leave it as it is
        pass
