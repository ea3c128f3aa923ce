"""Fixtures shared by test modules."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def client():
    """A local Dask cluster of two worker processes, shared by the tests of a module."""
    from gtm_adaptive.campaign import engine

    with engine.open_client(workers=2, dashboard_address="127.0.0.1:0") as c:
        yield c
