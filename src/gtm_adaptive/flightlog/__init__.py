"""Flight logs: one chunked, zstd-compressed MCAP file per flight, and the reader that loads it.

The sink (:class:`McapSink`) is one of the flight's sinks: it receives finished rows of
:class:`~gtm_adaptive.flightdata.FlightData` in batches, the tuner's windows and the events, and
writes JSON messages (``jsonschema`` schemas, ``json`` encoding) whose log time is the simulation
time. :func:`read_flight` rebuilds the same :class:`~gtm_adaptive.flightdata.FlightData` from a
file, including a file cut short by a hard kill.

Modules, each importing only those before it:

- :mod:`~gtm_adaptive.flightlog.format`: profile, topics, schemas, metadata records, the JSON
  number rules;
- :mod:`~gtm_adaptive.flightlog.encoding`: rows to message bytes;
- :mod:`~gtm_adaptive.flightlog.chunks`: the MCAP chunk writer and the log file of a flight;
- :mod:`~gtm_adaptive.flightlog.writer_process`: the writer process and its ring;
- :mod:`~gtm_adaptive.flightlog.sink`: the flight's sink;
- :mod:`~gtm_adaptive.flightlog.reader` (on the format alone): the reader.

The names below are imported when first used, so that the log's writer process, which imports
only the modules that write, starts without the reader and the sink.
"""

from __future__ import annotations

import importlib

_API = {
    "PROFILE": "gtm_adaptive.flightlog.format",
    "FlightLogError": "gtm_adaptive.flightlog.format",
    "McapSink": "gtm_adaptive.flightlog.sink",
    "Recording": "gtm_adaptive.flightlog.reader",
    "read_flight": "gtm_adaptive.flightlog.reader",
}

__all__ = ["PROFILE", "FlightLogError", "McapSink", "Recording", "read_flight"]


def __getattr__(name: str):
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
