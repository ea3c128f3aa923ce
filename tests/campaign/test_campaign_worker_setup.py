"""The local cluster's worker preload (gtm_adaptive.campaign.worker_setup): a worker ignores
Ctrl-C, so that the campaign alone handles it."""

from __future__ import annotations

import signal

from gtm_adaptive.campaign import worker_setup


def test_a_worker_ignores_sigint_once_set_up():
    saved = signal.getsignal(signal.SIGINT)
    try:
        signal.signal(signal.SIGINT, signal.default_int_handler)
        worker_setup.dask_setup(None)
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, saved)

