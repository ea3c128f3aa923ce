"""Linear models stored on disk between processes (gtm_adaptive.plant.stored): the stored value
comes back for the same key, another key or changed inputs compute afresh, and a cache folder
that cannot be written is no obstacle."""

from __future__ import annotations

import numpy as np
import pytest

from gtm_adaptive.plant import FlightCondition, stored
from gtm_adaptive.plant.damage import Damage


@pytest.fixture()
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GTM_ADAPTIVE_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("GTM_ADAPTIVE_MODEL_CACHE", raising=False)
    return tmp_path / "cache"


def _counting(value):
    calls = []

    def compute():
        calls.append(1)
        return value

    return compute, calls


def test_the_same_key_gives_the_stored_value_without_computing(cache):
    condition = FlightCondition(15000.0, 0.6)
    compute, calls = _counting({"A1": np.arange(9.0).reshape(3, 3)})
    first = stored.stored("test-model", compute, condition, None)
    again = stored.stored("test-model", compute, condition, None)
    assert len(calls) == 1 and np.array_equal(first["A1"], again["A1"])
    assert len(list((cache / "models").iterdir())) == 1
    stored.stored("test-model", compute, condition, Damage.named("left_wingtip", 0.5))
    stored.stored("test-model", compute, FlightCondition(15000.0, 0.7), None)
    assert len(calls) == 3                                        # other keys compute


def test_changed_inputs_compute_afresh(cache, monkeypatch):
    compute, calls = _counting(1.0)
    stored.stored("test-model", compute, "k")
    monkeypatch.setitem(stored._INPUTS, "digest", "an edited aircraft file")
    stored.stored("test-model", compute, "k")
    assert len(calls) == 2


def test_a_cache_that_cannot_be_written_or_is_off_computes(tmp_path, monkeypatch):
    blocked = tmp_path / "a-file"
    blocked.write_text("not a folder")
    monkeypatch.setenv("GTM_ADAPTIVE_CACHE_DIR", str(blocked / "cache"))
    compute, calls = _counting(2.0)
    assert stored.stored("test-model", compute, "k") == 2.0
    assert stored.stored("test-model", compute, "k") == 2.0 and len(calls) == 2
    monkeypatch.setenv("GTM_ADAPTIVE_CACHE_DIR", str(tmp_path / "ok"))
    monkeypatch.setenv("GTM_ADAPTIVE_MODEL_CACHE", "0")
    stored.stored("test-model", compute, "k")
    assert len(calls) == 3 and not (tmp_path / "ok").exists()


def test_a_damaged_store_is_computed_again(cache):
    compute, calls = _counting([1, 2])
    stored.stored("test-model", compute, "k")
    (path,) = (cache / "models").iterdir()
    path.write_bytes(b"not a pickle")
    assert stored.stored("test-model", compute, "k") == [1, 2] and len(calls) == 2
