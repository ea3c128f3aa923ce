"""Rows of flight data to the MCAP message records of the log, a batch at a time.

The messages of a step (one per step channel and the ``world -> aircraft`` transform) are laid
out as one record of a numpy structured array: the MCAP message heads and the protobuf messages
(:mod:`gtm_adaptive.flightlog.wire`), with every constant byte written once per batch size. A
batch is then a few dozen column assignments and one ``tobytes``: no Python work per message.
:class:`StepRecords` does this; the rare messages (tuner windows, events, the scene, log lines)
are built one by one by the functions below.
"""

from __future__ import annotations

import itertools
import json
import math
import struct
from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np

from gtm_adaptive.flightdata import (
    AIRCRAFT,
    ATMOSPHERE,
    STEP_CHANNELS,
    TUNER_FIELDS,
    ChannelSpec,
)
from gtm_adaptive.flightlog.air import EVERY as AIR_EVERY
from gtm_adaptive.flightlog.air import AirArrows
from gtm_adaptive.flightlog.format import (
    AIRCRAFT_FRAME,
    WORLD_FRAME,
    json_bytes,
    message_fields,
)
from gtm_adaptive.flightlog.frames import FT_M, attitude_quaternion, local_level, world_position
from gtm_adaptive.flightlog.surfaces import EVERY as SURFACES_EVERY
from gtm_adaptive.flightlog.surfaces import MOVING_PARTS, SurfaceCubes
from gtm_adaptive.flightlog.wire import (
    FIXED64,
    LEN,
    TIMESTAMP_VARINT_WIDTH,
    VARINT,
    DoubleLayout,
    double,
    key,
    message,
    string,
    uint,
)

MESSAGE_OPCODE = 5
HEAD = np.dtype([("opcode", "u1"), ("length", "<u8"), ("channel", "<u2"), ("sequence", "<u4"),
                 ("log_time", "<u8"), ("publish_time", "<u8")])
"""The head of an MCAP message record; ``length`` counts the bytes after it, 22 + the data."""
HEAD_AFTER_LENGTH = HEAD.itemsize - 9  # channel, sequence and the two times

_KEYED = [("key", "u1"), ("v", "<f8")]
_TF_PREFIX = string(2, WORLD_FRAME) + string(3, AIRCRAFT_FRAME)
VARINT_WIDTH = TIMESTAMP_VARINT_WIDTH
_TRANSFORM = np.dtype([
    ("prefix", "u1", (len(_TF_PREFIX),)),  # parent and child frame ids (fields 2, 3)
    ("t_key", "u1"), ("t_len", "u1"), ("t", _KEYED, (3,)),  # translation (field 4)
    ("r_key", "u1"), ("r_len", "u1"), ("r", _KEYED, (4,)),  # rotation (field 5)
    ("s_key", "u1"), ("s_len", "u1"),  # timestamp (field 1): seconds, nanoseconds
    ("sec_key", "u1"), ("sec", "u1", (VARINT_WIDTH,)),
    ("nsec_key", "u1"), ("nsec", "u1", (VARINT_WIDTH,)),
])
"""A ``foxglove.FrameTransform`` (fields in any order are valid protobuf)."""
_SHIFTS = np.arange(0, 7 * VARINT_WIDTH, 7, dtype=np.int64)
_CONTINUE = np.array([0x80] * (VARINT_WIDTH - 1) + [0], dtype=np.int64)

_POSITION = [AIRCRAFT.index("longitude_rad"), AIRCRAFT.index("latitude_rad"),
             AIRCRAFT.index("altitude_ft")]
_EULER = [AIRCRAFT.index("phi_rad"), AIRCRAFT.index("theta_rad"), AIRCRAFT.index("psi_rad")]
_FT_M = np.array([1.0, 1.0, FT_M])


class Records(NamedTuple):
    """Packed message records: record ``j`` is ``channels[j]``'s, at ``log_times[j]``, from
    byte ``offsets[j]`` of ``data``."""

    data: bytes
    channels: np.ndarray
    log_times: np.ndarray
    offsets: np.ndarray

    def messages(self):
        """``(channel, log_time, data)`` of each message (for senders that take them one by
        one)."""
        data = self.data
        for c, t, o in zip(self.channels.tolist(), self.log_times.tolist(),
                           self.offsets.tolist()):
            length = int.from_bytes(data[o + 1:o + 9], "little")
            yield c, t, data[o + 9 + HEAD_AFTER_LENGTH:o + 9 + length]


NO_RECORDS = Records(b"", np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int64))


class StepBatch(NamedTuple):
    """The packed message records of the steps of a batch.

    ``data`` holds ``m`` rows of ``per_row`` records each, ``width`` bytes a row; record ``j``
    is ``channels[j]``'s, at ``log_times[j]``, from byte ``offsets[j]`` of ``data``. ``tail``
    holds the messages of the batch not written every step (the air's arrows), to go in the
    same chunk after the rows.
    """

    data: bytes
    width: int
    channels: np.ndarray
    log_times: np.ndarray
    offsets: np.ndarray
    per_row: int
    tail: Records = NO_RECORDS

    def messages(self):
        """``(channel, log_time, data)`` of each message, the tail's last (for senders that
        take them one by one)."""
        yield from Records(self.data, self.channels, self.log_times, self.offsets).messages()
        yield from self.tail.messages()


_STAMPS = np.dtype([("sequence", "<u4"), ("log_time", "<u8"), ("publish_time", "<u8")])
"""The bytes of a message head after its channel: contiguous in :data:`HEAD`."""


class _Buffer(NamedTuple):
    """A batch size's records (constant bytes written), each record's channel and offset,
    and views of the bytes each batch writes."""

    rec: np.ndarray
    channels: np.ndarray
    offsets: np.ndarray
    heads: list
    values: list
    stamps: np.ndarray
    stamp_bytes: np.ndarray
    translation: np.ndarray
    rotation: np.ndarray
    sec: np.ndarray
    nsec: np.ndarray


class StepRecords:
    """The MCAP message records of every step message of a batch, built at once.

    Parameters
    ----------
    channel_ids : sequence of int
        The channel of each of ``channels``.
    transform_id : int
        The channel of the ``world -> aircraft`` ``foxglove.FrameTransform``.
    base_ns : int
        Log time of simulation time 0.
    channels : sequence of ChannelSpec, optional
        The flight's step channels, in message order (default
        :data:`~gtm_adaptive.flightdata.STEP_CHANNELS`; :attr:`FlightData.channels
        <gtm_adaptive.flightdata.FlightData.channels>` for a flight with more). The first must
        be :data:`~gtm_adaptive.flightdata.AIRCRAFT`'s (the transform is made of its rows).
    air_id : int, optional
        The channel of the air's arrows (:mod:`gtm_adaptive.flightlog.air`), a
        ``foxglove.SceneUpdate`` every :data:`~gtm_adaptive.flightlog.air.EVERY` steps (the
        steps whose index it divides); only for ``channels`` with
        :data:`~gtm_adaptive.flightdata.ATMOSPHERE`.
    surfaces_id : int, optional
        The channel of the deflected control surfaces (:mod:`gtm_adaptive.flightlog.surfaces`),
        a ``foxglove.SceneUpdate`` every :data:`~gtm_adaptive.flightlog.surfaces.EVERY` steps.
    lost : sequence of str
        The parts of the shape the damage case takes away (:data:`LOST_PARTS`): its moving
        surfaces turn transparent once the damage shows.
    surfaces_changes_only : bool
        Write a surfaces message only when a surface's drawing changed (the log's writer);
        False: every one (the live server).

    Notes
    -----
    State: the world frame's origin (:attr:`origin`: latitude, longitude in radians and
    altitude in metres of the first row encoded) and the record buffers, one per batch size.
    """

    def __init__(self, channel_ids: Sequence[int], transform_id: int, base_ns: int, *,
                 channels: Sequence[ChannelSpec] = STEP_CHANNELS,
                 air_id: int | None = None, surfaces_id: int | None = None,
                 lost: Sequence[str] = (), surfaces_changes_only: bool = False) -> None:
        if len(channel_ids) != len(channels):
            raise ValueError(f"{len(channel_ids)} channel ids for {len(channels)} step channels")
        if air_id is not None and ATMOSPHERE not in channels:
            raise ValueError(f"the air's arrows need the {ATMOSPHERE.topic} channel")
        self.topics = [spec.topic for spec in channels]
        self.layouts = [DoubleLayout(message_fields(spec)) for spec in channels]
        self.air = AirArrows() if air_id is not None else None
        self.air_id = None if air_id is None else int(air_id)
        self.ids = np.array([*map(int, channel_ids), int(transform_id)], dtype=np.int64)
        self.base_ns = int(base_ns)
        self.origin: tuple[float, float, float] | None = None
        self._level: tuple[np.ndarray, np.ndarray] | None = None
        parts = []
        for i, layout in enumerate(self.layouts):
            parts += [(f"h{i}", HEAD), (f"p{i}", layout.dtype)]
        parts += [("ht", HEAD), ("pt", _TRANSFORM)]
        self.dtype = np.dtype(parts)
        self.width = self.dtype.itemsize
        heads = [f"h{i}" for i in range(len(self.layouts))] + ["ht"]
        self.starts = np.array([self.dtype.fields[h][1] for h in heads], dtype=np.int64)
        if self.air is not None:
            self.air_dtype = np.dtype([("h", HEAD), ("p", self.air.dtype)])
            self._air_buffers: dict[int, np.ndarray] = {}
        self._buffers: dict[int, _Buffer] = {}
        self.surfaces = (None if surfaces_id is None
                         else SurfaceCubes(PARTS, lost, changes_only=surfaces_changes_only))
        if self.surfaces is not None:
            self.surfaces_id = int(surfaces_id)
            self.surfaces_width = HEAD.itemsize + self.surfaces.size
            self._surface_arrays: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def _buffer(self, m: int) -> _Buffer:
        """Records for ``m`` rows with their constant bytes written, the channel and the
        offset of each record, and views of the bytes that change."""
        got = self._buffers.get(m)
        if got is not None:
            return got
        rec = np.zeros(m, dtype=self.dtype)
        for i, layout in enumerate(self.layouts):
            h = rec[f"h{i}"]
            h["opcode"] = MESSAGE_OPCODE
            h["length"] = HEAD_AFTER_LENGTH + layout.size
            h["channel"] = self.ids[i]
            p = rec[f"p{i}"]
            p["a"]["key"] = layout.keys_a
            if layout.nb:
                p["b"]["key"] = layout.keys_b
        h = rec["ht"]
        h["opcode"] = MESSAGE_OPCODE
        h["length"] = HEAD_AFTER_LENGTH + _TRANSFORM.itemsize
        h["channel"] = self.ids[-1]
        p = rec["pt"]
        p["prefix"] = np.frombuffer(_TF_PREFIX, np.uint8)
        p["t_key"], p["t_len"] = key(4, LEN)[0], 27
        p["t"]["key"] = [key(k, FIXED64)[0] for k in (1, 2, 3)]
        p["r_key"], p["r_len"] = key(5, LEN)[0], 36
        p["r"]["key"] = [key(k, FIXED64)[0] for k in (1, 2, 3, 4)]
        p["s_key"], p["s_len"] = key(1, LEN)[0], 2 + 2 * VARINT_WIDTH
        p["sec_key"] = key(1, VARINT)[0]
        p["nsec_key"] = key(2, VARINT)[0]
        offsets = (np.arange(0, m * self.width, self.width)[:, None] + self.starts).ravel()
        # the bytes that change, as plain views made once: every head's sequence and times
        # (the bytes of one stamp), every message's t_s and other values, the transform's
        raw = rec.view(np.uint8).reshape(m, self.width)
        at = HEAD.fields["sequence"][1]
        heads = [raw[:, int(o) + at:int(o) + at + _STAMPS.itemsize] for o in self.starts]
        values = []
        for i, layout in enumerate(self.layouts):
            p = rec[f"p{i}"]
            va = p["a"]["v"]
            values.append((va[:, 0], va[:, 1:], p["b"]["v"] if layout.nb else None,
                           layout.na - 1))
        pt = rec["pt"]
        stamps = np.zeros(m, _STAMPS)
        got = self._buffers[m] = _Buffer(
            rec, np.tile(self.ids, m), offsets, heads, values, stamps,
            stamps.view(np.uint8).reshape(m, _STAMPS.itemsize), pt["t"]["v"], pt["r"]["v"],
            pt["sec"], pt["nsec"])
        return got

    def encode(self, t: np.ndarray, arrays: Mapping[str, np.ndarray], start: int, stop: int,
               step0: int) -> StepBatch:
        """The records of rows ``[start, stop)`` of ``t`` and ``arrays`` (per topic), whose
        first is step ``step0``."""
        m = stop - start
        buf = self._buffer(m)
        tt = t[start:stop]
        ns = np.rint(tt * 1e9).astype(np.int64)
        ns += self.base_ns
        seq = np.arange(step0, step0 + m)
        stamps = buf.stamps
        stamps["sequence"] = seq
        stamps["log_time"] = ns
        stamps["publish_time"] = ns
        for head in buf.heads:
            head[...] = buf.stamp_bytes
        for (v0, va, vb, na), topic in zip(buf.values, self.topics):
            rows = arrays[topic][start:stop]
            v0[...] = tt
            if vb is None:
                va[...] = rows
            else:
                va[...] = rows[:, :na]
                vb[...] = rows[:, na:]
        # the transform of each row
        ac = arrays[AIRCRAFT.topic][start:stop]
        where = ac[:, _POSITION] * _FT_M  # longitude, latitude (rad), altitude (m)
        if self._level is None:
            lon, lat, h_m = map(float, where[0])
            self.origin = (lat, lon, h_m)
            self._level = local_level(lat, lon, h_m)
        enu = world_position(where, *self._level)
        quat = attitude_quaternion(ac[:, _EULER])
        if not np.isfinite(enu.sum() + quat.sum()):  # no NaN for a viewer: origin, identity
            enu[~np.isfinite(enu)] = 0.0
            quat[~np.isfinite(quat).all(axis=1)] = (0.0, 0.0, 0.0, 1.0)
        buf.translation[...] = enu
        buf.rotation[...] = quat
        parts = np.empty((m, 2, 1), dtype=np.int64)
        np.divmod(ns, 1_000_000_000, out=(parts[:, 0, 0], parts[:, 1, 0]))
        varints = parts >> _SHIFTS
        varints &= 0x7F
        varints |= _CONTINUE
        buf.sec[...] = varints[:, 0]
        buf.nsec[...] = varints[:, 1]
        k = len(self.ids)
        tail = NO_RECORDS
        if self.air is not None:
            rows = np.flatnonzero(seq % AIR_EVERY == 0)
            if rows.size:
                tail = self._air(rows, seq, ns, varints, enu,
                                 arrays[ATMOSPHERE.topic][start:stop])
        if self.surfaces is not None:
            first = -step0 % SURFACES_EVERY  # the batch's first step whose index it divides
            if first < m:
                cubes = self._surfaces(slice(first, m, SURFACES_EVERY), seq, ns, varints, ac)
                tail = cubes if tail is NO_RECORDS else _joined(tail, cubes)
        return StepBatch(data=buf.rec.tobytes(), width=self.width, channels=buf.channels,
                         log_times=np.repeat(ns, k), offsets=buf.offsets, per_row=k, tail=tail)

    def _air(self, rows: np.ndarray, seq: np.ndarray, ns: np.ndarray, varints: np.ndarray,
             enu: np.ndarray, air: np.ndarray) -> Records:
        """The records of the air's arrows at rows ``rows`` of a batch."""
        n = len(rows)
        rec = self._air_buffers.get(n)
        if rec is None:
            rec = self._air_buffers[n] = np.zeros(n, dtype=self.air_dtype)
            h = rec["h"]
            h["opcode"] = MESSAGE_OPCODE
            h["length"] = HEAD_AFTER_LENGTH + self.air.size
            h["channel"] = self.air_id
            at = self.air_dtype.fields["p"][1]
            rec.view(np.uint8).reshape(n, self.air_dtype.itemsize)[:, at:] = \
                np.frombuffer(self.air.template, np.uint8)
        h = rec["h"]
        h["sequence"] = seq[rows]
        t = ns[rows]
        h["log_time"] = t
        h["publish_time"] = t
        self.air.fill(rec["p"], varints[rows, 0], varints[rows, 1], enu[rows], air[rows])
        return Records(rec.tobytes(), np.full(n, self.air_id, dtype=np.int64), t,
                       np.arange(0, n * self.air_dtype.itemsize, self.air_dtype.itemsize))


    def _surfaces(self, rows: slice, seq: np.ndarray, ns: np.ndarray, varints: np.ndarray,
                  aircraft: np.ndarray) -> Records:
        """The records of the deflected surfaces at rows ``rows`` (a slice) of a batch."""
        t = ns[rows]
        n = len(t)
        got = self._surface_arrays.get(n)
        if got is None:
            got = self._surface_arrays[n] = (
                np.full(n, self.surfaces_id, dtype=np.int64),
                np.arange(0, n * self.surfaces_width, self.surfaces_width))
        raw = varints[rows].astype(np.uint8).tobytes()
        stamps = [raw[i:i + 10] for i in range(0, 10 * n, 10)]
        times = t.tolist()
        data, written = self.surfaces.records(self.surfaces_id, seq[rows].tolist(), times,
                                              stamps, aircraft[rows].tolist())
        k = len(written)
        if k == n:
            return Records(data, got[0], t, got[1])
        if k == 0:  # nothing moved since the last message
            return NO_RECORDS
        return Records(data, got[0][:k], np.array([times[i] for i in written], np.int64),
                       got[1][:k])


def _joined(a: Records, b: Records) -> Records:
    """Two batches of records as one (``b``'s after ``a``'s)."""
    return Records(a.data + b.data, np.concatenate((a.channels, b.channels)),
                   np.concatenate((a.log_times, b.log_times)),
                   np.concatenate((a.offsets, b.offsets + len(a.data))))


# -- the rare messages -------------------------------------------------------------------------

WINDOW_LAYOUT = DoubleLayout(("t_s", *TUNER_FIELDS))


_WINDOW = struct.Struct("<" + "Bd" * len(WINDOW_LAYOUT.names))
_WINDOW_KEYS = WINDOW_LAYOUT.keys_a.tolist()
if WINDOW_LAYOUT.nb:  # pragma: no cover - the tuner's fields are fewer than 15
    raise ImportError("a tuner window of more than 15 fields needs two-byte keys")


def window_message(t_s: float, record: Mapping[str, float]) -> bytes:
    """The message of one tuner window (fields :data:`~gtm_adaptive.flightdata.TUNER_FIELDS`):
    the bytes of :data:`WINDOW_LAYOUT`'s ``encode``, packed with ``struct`` (one message)."""
    values = (float(t_s), *(float(record[f]) for f in TUNER_FIELDS))
    return _WINDOW.pack(*itertools.chain.from_iterable(zip(_WINDOW_KEYS, values)))


def scenario_message(scenario: Mapping[str, str], text: str) -> bytes:
    """The JSON message of :data:`~gtm_adaptive.flightlog.format.SCENARIO_TOPIC`, from the
    ``scenario`` metadata record (:func:`~gtm_adaptive.flightlog.format.scenario_metadata`)
    and the scenario file's text."""
    return json_bytes({"name": scenario.get("name", ""),
                       "filename": scenario.get("filename", ""),
                       "tuned_axes": json.loads(scenario.get("tuned_axes", "[]")),
                       "target_pm_deg": pm_target_of(scenario),
                       "resolved": json.loads(scenario.get("resolved_json", "{}")),
                       "text": str(text)})


def pm_target_of(scenario: Mapping[str, str]) -> float | None:
    """The phase-margin target of a ``scenario`` metadata record (None: not a tuning flight,
    or not finite)."""
    target = json.loads(scenario.get("target_pm_deg", "null"))
    return float(target) if isinstance(target, (int, float)) and math.isfinite(target) else None


def pm_target_message(t_s: float, target_pm_deg: float) -> bytes:
    """The JSON message of :data:`~gtm_adaptive.flightlog.format.PM_TARGET_TOPIC`."""
    return json_bytes({"t_s": float(t_s), "target_pm_deg": float(target_pm_deg)})


def event_message(t_s: float, kind: str, detail: Mapping[str, object]) -> bytes:
    """The JSON message of one flight event."""
    return json_bytes({"t_s": float(t_s), "kind": kind, "detail": dict(detail)})


def timestamp(ns: int) -> bytes:
    """A ``google.protobuf.Timestamp`` of ``ns`` nanoseconds since the epoch."""
    sec, nsec = divmod(int(ns), 1_000_000_000)
    return uint(1, sec) + uint(2, nsec)


LOG_LEVELS = {"debug": 1, "info": 2, "warning": 3, "error": 4, "fatal": 5}
EVENT_LEVELS = {"damage": "warning", "departure": "error", "interrupted": "warning",
                "saturation_start": "info", "saturation_end": "info", "end_of_flight": "info"}


def log_message(stamp_ns: int, level: str, text: str, name: str) -> bytes:
    """A ``foxglove.Log`` line."""
    return (message(1, timestamp(stamp_ns)) + uint(2, LOG_LEVELS[level])
            + string(3, text) + string(4, name))


def event_text(kind: str, detail: Mapping[str, object]) -> str:
    """One line of an event for the log panel: its kind and detail."""
    items = [f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}" for k, v in detail.items()
             if v not in ("", None)]
    return kind.replace("_", " ") + (": " + ", ".join(items) if items else "")


def window_log(axis: str, t_s: float, record: Mapping[str, float],
               bounds: tuple[float, float] | None) -> tuple[str, str] | None:
    """``(level, text)`` of a tuner window worth a log line: its gain at a bound of the tuner
    (the target margin was not reached with a gain inside them) or no margin estimate; None
    otherwise."""
    gamma, pm = float(record["gamma"]), float(record["pm_est_deg"])
    if not math.isfinite(pm):
        return "warning", f"tuner {axis}: no margin estimate for the window ending at {t_s:g} s"
    if bounds is not None and gamma in bounds:
        which = "gamma_min" if gamma == bounds[0] else "gamma_max"
        return "warning", (f"tuner {axis}: the gain is held at its bound {which} = {gamma:g} "
                           f"(phase margin {pm:.1f} deg in the window ending at {t_s:g} s)")
    return None


# -- the aircraft's shape ------------------------------------------------------------------------

#: The parts of the aircraft's shape: centre and size in the aircraft frame (forward, left, up;
#: m, from the centre of gravity) and colour. A full-scale transport of 38 m span.
PARTS = {
    "fuselage": ((1.0, 0.0, 0.0), (40.0, 3.8, 3.8), (0.80, 0.80, 0.84)),
    "wing_left": ((0.0, 8.1, -0.6), (5.5, 12.3, 0.5), (0.35, 0.55, 0.86)),
    "wing_left_tip": ((-1.0, 16.6, -0.4), (3.5, 4.8, 0.4), (0.35, 0.55, 0.86)),
    "wing_right": ((0.0, -8.1, -0.6), (5.5, 12.3, 0.5), (0.35, 0.55, 0.86)),
    "wing_right_tip": ((-1.0, -16.6, -0.4), (3.5, 4.8, 0.4), (0.35, 0.55, 0.86)),
    "flap_left": ((-3.4, 6.5, -0.6), (1.3, 6.0, 0.25), (0.55, 0.70, 0.95)),
    "flap_right": ((-3.4, -6.5, -0.6), (1.3, 6.0, 0.25), (0.55, 0.70, 0.95)),
    "aileron_left": ((-3.3, 12.5, -0.5), (1.1, 3.5, 0.2), (0.95, 0.60, 0.20)),
    "aileron_right": ((-3.3, -12.5, -0.5), (1.1, 3.5, 0.2), (0.95, 0.60, 0.20)),
    "engine_left": ((3.0, 6.0, -2.0), (4.0, 2.0, 2.0), (0.5, 0.5, 0.55)),
    "engine_right": ((3.0, -6.0, -2.0), (4.0, 2.0, 2.0), (0.5, 0.5, 0.55)),
    "stabilizer_left": ((-17.0, 3.8, 0.8), (3.5, 6.2, 0.3), (0.35, 0.55, 0.86)),
    "stabilizer_right": ((-17.0, -3.8, 0.8), (3.5, 6.2, 0.3), (0.35, 0.55, 0.86)),
    "elevator_left": ((-19.3, 3.8, 0.8), (1.1, 6.2, 0.2), (0.95, 0.60, 0.20)),
    "elevator_right": ((-19.3, -3.8, 0.8), (1.1, 6.2, 0.2), (0.95, 0.60, 0.20)),
    "fin": ((-16.5, 0.0, 5.2), (4.5, 0.4, 7.0), (0.35, 0.55, 0.86)),
    "rudder": ((-19.3, 0.0, 5.2), (1.1, 0.3, 6.6), (0.95, 0.60, 0.20)),
}
#: The parts each damage case takes away (cases of :mod:`gtm_adaptive.plant.damage`).
LOST_PARTS = {
    "left_wingtip": ("wing_left_tip",),
    "vertical_tail": ("fin", "rudder"),
    "rudder": ("rudder",),
    "left_outboard_flap": ("flap_left",),
    "left_elevator": ("elevator_left",),
    "left_stabilizer": ("stabilizer_left", "elevator_left"),
}


def _vector3(number: int, xyz: Sequence[float]) -> bytes:
    return message(number, b"".join(double(i, v) for i, v in enumerate(xyz, 1)))


def scene_message(stamp_ns: int, lost: Sequence[str] = ()) -> bytes:
    """A ``foxglove.SceneUpdate`` with the aircraft's shape (entity ``aircraft``, locked to
    the aircraft frame) without the parts ``lost``, nor the moving surfaces (drawn deflected
    by :mod:`gtm_adaptive.flightlog.surfaces`)."""
    identity = message(2, double(4, 1.0))  # orientation: w = 1
    cubes = []
    for name, (centre, size, rgb) in PARTS.items():
        if name in lost or name in MOVING_PARTS:
            continue
        pose = _vector3(1, centre) + identity
        colour = b"".join(double(i, v) for i, v in enumerate((*rgb, 1.0), 1))
        cubes.append(message(8, message(1, pose) + _vector3(2, size)
                                  + message(3, colour)))
    entity = (message(1, timestamp(stamp_ns)) + string(2, AIRCRAFT_FRAME)
              + string(3, "aircraft") + uint(5, 1) + b"".join(cubes)
              + message(6, string(1, "lost") + string(2, ",".join(lost))))
    return message(2, entity)


