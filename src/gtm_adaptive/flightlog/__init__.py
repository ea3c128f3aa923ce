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
"""

from __future__ import annotations

from gtm_adaptive.flightlog.format import PROFILE, FlightLogError
from gtm_adaptive.flightlog.reader import Recording, read_flight
from gtm_adaptive.flightlog.sink import McapSink

__all__ = ["PROFILE", "FlightLogError", "McapSink", "Recording", "read_flight"]
