"""Fixtures shared by test modules."""

from __future__ import annotations

import os
from pathlib import Path

import pytest


@pytest.fixture(scope="module")
def client():
    """A local Dask cluster of two worker processes, shared by the tests of a module."""
    from gtm_adaptive.campaign import engine

    with engine.open_client(workers=2, dashboard_address="127.0.0.1:0") as c:
        yield c


def pytest_configure(config):
    """With ``GTM_ADAPTIVE_MODULE_COVER`` set to a file, record which modules of the package the
    run exercises (``tests/support/module_recorder.py``; ``tools/module_cover.py`` runs it)."""
    out = os.environ.get("GTM_ADAPTIVE_MODULE_COVER")
    if out:
        from module_recorder import ModuleCover

        config.pluginmanager.register(ModuleCover(Path(out)), "gtm-adaptive-module-cover")
