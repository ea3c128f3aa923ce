"""Linear models kept on disk between processes, so that a command does not linearize again.

Trimming and linearizing the aircraft (:func:`gtm_adaptive.plant.linearize.linearize`) costs
about a second, most of a short flight's start; its result depends only on the aircraft's files,
the code that computes it, JSBSim and the flight condition and damage. :func:`stored` keeps it
in the cache folder of the compiled kernels (:func:`gtm_adaptive.jit.cache_root`), under
``models/``, named by a hash of all of these, so an edited aircraft file, a new JSBSim or a
change of that code computes it afresh. The folder can be deleted at any time; a cache that
cannot be read or written is no obstacle (the model is computed, as without it), and
``GTM_ADAPTIVE_MODEL_CACHE=0`` turns it off.
"""

from __future__ import annotations

import hashlib
import os
import pickle
import sys
import tempfile
from pathlib import Path

import jsbsim
import numpy as np

from gtm_adaptive import jit
from gtm_adaptive.paths import aircraft_dir

__all__ = ["stored"]

#: The modules whose code computes a stored model (their source is part of its key).
SOURCES = ("gtm_adaptive.plant.linearize", "gtm_adaptive.plant.trim", "gtm_adaptive.plant.model",
           "gtm_adaptive.plant.damage", "gtm_adaptive.plant.stored")

_INPUTS: dict = {}


def _inputs_digest() -> str:
    """A hash of the aircraft's files, the computing modules' source and the versions."""
    if "digest" not in _INPUTS:
        h = hashlib.sha256()
        h.update(f"{jsbsim.__version__} {np.__version__} {sys.version}".encode())
        root = aircraft_dir()
        for path in sorted(p for p in root.rglob("*") if p.is_file()):
            h.update(str(path.relative_to(root)).encode())
            h.update(path.read_bytes())
        for name in SOURCES:
            h.update(Path(sys.modules[name].__file__).read_bytes())
        _INPUTS["digest"] = h.hexdigest()
    return _INPUTS["digest"]


def stored(kind: str, compute, *key):
    """``compute()``, or the value it gave for the same ``kind`` and ``key`` (reprs of frozen
    dataclasses: a flight condition, a damage) in an earlier process."""
    import importlib

    for name in SOURCES:
        importlib.import_module(name)
    if os.environ.get("GTM_ADAPTIVE_MODEL_CACHE", "1").strip() == "0":
        return compute()
    digest = hashlib.sha256(f"{kind} {key!r} {_inputs_digest()}".encode()).hexdigest()[:24]
    path = jit.cache_root() / "models" / f"{kind}-{digest}.pickle"
    value = _load(path)
    if value is not _MISSING:
        return value
    value = compute()
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
        with os.fdopen(fd, "wb") as f:
            pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except OSError:  # not stored: the next process computes it again
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
    return value


_MISSING = object()


def _load(path: Path):
    """The value stored at ``path``, or :data:`_MISSING` when there is none that can be read."""
    try:
        with open(path, "rb") as f:
            return pickle.load(f)
    except Exception:  # noqa: BLE001 - none stored, or a store that cannot be read
        return _MISSING
