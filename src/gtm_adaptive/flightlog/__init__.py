"""Flight logs: one chunked, zstd-compressed MCAP file per flight, and the reader that loads it.

The writer (:class:`McapSink`) is one of the flight's sinks: it receives finished rows of
:class:`~gtm_adaptive.flightdata.FlightData` in batches, the tuner's windows and the events, and
writes JSON messages (``jsonschema`` schemas, ``json`` encoding) whose log time is the simulation
time. :func:`read_flight` rebuilds the same :class:`~gtm_adaptive.flightdata.FlightData` from a
file, including a file cut short by a hard kill.
"""

from __future__ import annotations

from gtm_adaptive.flightlog.reader import FlightLogError, Recording, read_flight
from gtm_adaptive.flightlog.writer import PROFILE, McapSink

__all__ = ["PROFILE", "FlightLogError", "McapSink", "Recording", "read_flight"]
