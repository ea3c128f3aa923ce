"""The MCAP file of a flight: a chunked, zstd-compressed, fully indexed MCAP writer
(:class:`ChunkedWriter`) and the flight log built on it (:class:`LogWriter`).

:class:`LogWriter` writes one flight to a binary stream: the start of the file (header, schemas,
channels, metadata, the scenario attachment), the step rows a batch at a time (each batch ends
its chunk and is handed to the operating system), the tuner windows and events in time order
between the step messages, and the end (the ``flight`` status record, the summary, the footer).
The sink (:mod:`gtm_adaptive.flightlog.sink`) runs it in the flight's process, or the writer
process (:mod:`gtm_adaptive.flightlog.writer_process`) runs it on the rows of its ring: the
same code, so the same bytes.

Every step is written once: a batch that repeats rows already written (a flight that hands the
same rows again after an interruption) is cut to the rows not yet written.

The chunk of a batch is assembled in one pass (message records packed with ``struct``, the
message indexes packed per channel in one call) instead of one library call per message; the
file is the same standard MCAP that :class:`mcap.writer.Writer` writes (same records, indexes,
statistics and summary).
"""

from __future__ import annotations

import itertools
import struct
import zlib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Protocol

import numpy as np
import zstandard
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (
    Attachment,
    AttachmentIndex,
    Channel,
    Chunk,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)

from gtm_adaptive.flightdata import ATMOSPHERE, CHANNELS, STEP_CHANNELS, tuner_spec
from gtm_adaptive.flightlog.encoding import (
    EVENT_LEVELS,
    HEAD,
    HEAD_AFTER_LENGTH,
    LOST_PARTS,
    MESSAGE_OPCODE,
    StepRecords,
    event_message,
    event_text,
    log_message,
    pm_target_message,
    pm_target_of,
    scenario_message,
    scene_message,
    window_log,
    window_message,
)
from gtm_adaptive.flightlog.format import (
    AIR_TOPIC,
    CHANNELS_RECORD,
    EVENT_SCHEMA,
    EVENTS_TOPIC,
    FLIGHT_RECORD,
    FRAMES_RECORD,
    LIBRARY,
    LOG_TOPIC,
    MAGIC,
    PM_TARGET_SCHEMA,
    PM_TARGET_TOPIC,
    PROFILE,
    SCENARIO_MEDIA_TYPE,
    SCENARIO_RECORD,
    SCENARIO_SCHEMA,
    SCENARIO_TOPIC,
    SCENE_TOPIC,
    STEP_ENCODING,
    SURFACES_TOPIC,
    TF_TOPIC,
    TIME_RECORD,
    VERSIONS_RECORD,
    channels_metadata,
    check_axis,
    check_kind,
    frames_metadata,
    log_time_ns,
    plain,
    proto_schema,
    time_metadata,
    versions,
)
from gtm_adaptive.flightlog.foxglove_schemas import SCHEMAS as FOXGLOVE_SCHEMAS

MAX_CHUNK_S = 1.0
"""Longest stretch of flight held in one chunk, s (a larger batch is cut into several chunks)."""

COMPRESSION_LEVEL = -10
"""zstd level of the chunks: one of zstd's fast levels (``tools/loopcost.py`` counts the log's
instructions a step with it)."""

CHUNK_SIZE_CAP = 32 * 1024 * 1024
"""Writer chunk size, bytes: only a safety cap, chunks end at every flush."""

_MESSAGE_HEAD = struct.Struct("<BQHIQQ")  # a message record's head (encoding.HEAD)
_INDEX_HEAD = struct.Struct("<BQHI")  # opcode, record length, channel, entries length
_FOOTER_HEAD = struct.Struct("<BQQQ")


class ChunkedWriter:
    """A chunked, zstd-compressed, fully indexed MCAP writer that takes messages in bulk.

    It writes the layout of :class:`mcap.writer.Writer` with its defaults (chunk, message,
    attachment and metadata indexes, statistics, repeated schemas and channels, summary
    offsets, CRCs of the chunks and of the summary), built from :mod:`mcap.records`; only the
    messages and their indexes are packed here, a chunk at a time. By default a chunk's data
    is checked by its zstd frame's checksum (XXH64) instead of the chunk record's CRC-32, which
    is then 0 ("not computed", as MCAP allows): every zstd decoder checks it, at a tenth of the
    cost.

    Parameters
    ----------
    stream : binary file
        Where the file goes (left open by :meth:`finish`).
    chunk_size : int
        A chunk also ends when it grows beyond this many bytes.
    compression_level : int
        zstd level of the chunks.
    frame_checksum : bool
        Check each chunk by its zstd frame's checksum (default), or by the chunk's CRC-32 (as
        the library writer does).

    Notes
    -----
    Schemas and channels go into the first chunk (as the library writer does); metadata and
    attachments go straight to the file. :meth:`flush` ends the chunk in progress.
    """

    def __init__(self, stream, *, chunk_size: int = CHUNK_SIZE_CAP,
                 compression_level: int = COMPRESSION_LEVEL,
                 frame_checksum: bool = True) -> None:
        self._stream = stream
        self._rb = RecordBuilder()
        self._chunk_size = chunk_size
        self._zstd = zstandard.ZstdCompressor(level=compression_level or 0,
                                              write_checksum=frame_checksum)
        self._frame_checksum = frame_checksum
        self._compression = "zstd" if compression_level is not None else ""
        self._schemas: dict[int, Schema] = {}
        self._channels: dict[int, Channel] = {}
        self._chunk_indexes: list[ChunkIndex] = []
        self._attachment_indexes: list[AttachmentIndex] = []
        self._metadata_indexes: list[MetadataIndex] = []
        self._counts: dict[int, int] = {}
        self._message_count = 0
        self._start_time = 0
        self._end_time = 0
        self._attachment_count = 0
        self._metadata_count = 0
        self._new_chunk()

    # -- chunk in progress -------------------------------------------------------------------
    def _new_chunk(self) -> None:
        self._parts: list[bytes] = []
        self._size = 0
        self._batches: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # channel, time, offset
        self._chunk_messages = 0
        self._chunk_start = 0
        self._chunk_end = 0

    def _record(self, record) -> bytes:
        record.write(self._rb)
        return self._rb.end()

    def _write_direct(self, record) -> int:
        """Write one record to the file; returns its offset."""
        offset = self._stream.tell()
        self._stream.write(self._record(record))
        return offset

    # -- library-writer interface --------------------------------------------------------------
    def start(self, profile: str = "", library: str = "") -> None:
        self._stream.write(MAGIC)
        self._stream.write(self._record(Header(profile, library)))

    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        sid = len(self._schemas) + 1
        schema = Schema(id=sid, data=data, encoding=encoding, name=name)
        self._schemas[sid] = schema
        self._append(self._record(schema))
        return sid

    def register_channel(self, topic: str, message_encoding: str, schema_id: int,
                         metadata: Mapping[str, str] | None = None) -> int:
        cid = len(self._channels) + 1
        channel = Channel(id=cid, topic=topic, message_encoding=message_encoding,
                          schema_id=schema_id, metadata=dict(metadata or {}))
        self._channels[cid] = channel
        self._append(self._record(channel))
        return cid

    def add_metadata(self, name: str, data: Mapping[str, str]) -> None:
        self._metadata_count += 1
        rec = self._record(Metadata(name=name, metadata=dict(data)))
        offset = self._stream.tell()
        self._stream.write(rec)
        self._metadata_indexes.append(MetadataIndex(offset=offset, length=len(rec), name=name))

    def add_attachment(self, create_time: int, log_time: int, name: str, media_type: str,
                       data: bytes) -> None:
        self._attachment_count += 1
        rec = self._record(Attachment(create_time=create_time, log_time=log_time, name=name,
                                      media_type=media_type, data=data))
        offset = self._stream.tell()
        self._stream.write(rec)
        self._attachment_indexes.append(AttachmentIndex(
            offset=offset, length=len(rec), create_time=create_time, log_time=log_time,
            data_size=len(data), name=name, media_type=media_type))

    def add_message(self, channel_id: int, log_time: int, data: bytes, publish_time: int,
                    sequence: int = 0) -> None:
        """One message (the bulk paths are :meth:`add_messages` and :meth:`add_records`)."""
        self.add_messages([channel_id], [log_time], [data], [publish_time], [sequence])

    def add_messages(self, channel_ids: Sequence[int], log_times: Sequence[int],
                     datas: Sequence[bytes], publish_times: Sequence[int],
                     sequences: Sequence[int]) -> None:
        """Append messages, given as columns (one entry per message, in file order), to the
        chunk in progress."""
        m = len(datas)
        if m == 0:
            return
        heads = [_MESSAGE_HEAD.pack(MESSAGE_OPCODE, HEAD_AFTER_LENGTH + len(d), c, q, t, p)
                 for c, t, d, p, q in zip(channel_ids, log_times, datas, publish_times,
                                          sequences)]
        sizes = np.fromiter(map(len, datas), dtype=np.int64, count=m) + HEAD.itemsize
        offsets = np.zeros(m, dtype=np.int64)
        np.cumsum(sizes[:-1], out=offsets[1:])
        self.add_records(b"".join(itertools.chain.from_iterable(zip(heads, datas))),
                         np.asarray(channel_ids, dtype=np.int64),
                         np.asarray(log_times, dtype=np.int64), offsets)

    def add_records(self, data: bytes | list, channels: np.ndarray, log_times: np.ndarray,
                    offsets: np.ndarray) -> None:
        """Append packed message records (``data``, or the list of its parts, bytes-like;
        record ``j`` of channel ``channels[j]`` at ``log_times[j]`` starts at byte
        ``offsets[j]``) to the chunk in progress."""
        m = len(offsets)
        if m == 0:
            return
        if isinstance(data, list):
            self._parts += data
            size = sum(map(len, data))
        else:
            self._parts.append(data)
            size = len(data)
        self._batches.append((channels, log_times, offsets + self._size))
        self._size += size
        lo, hi = int(log_times.min()), int(log_times.max())
        if self._chunk_messages == 0 or lo < self._chunk_start:
            self._chunk_start = lo
        self._chunk_end = max(self._chunk_end, hi)
        if self._message_count == 0 or lo < self._start_time:
            self._start_time = lo
        self._end_time = max(self._end_time, hi)
        self._chunk_messages += m
        self._message_count += m
        if self._size > self._chunk_size:
            self._end_chunk()

    def _append(self, record: bytes) -> None:
        self._parts.append(record)
        self._size += len(record)

    def _end_chunk(self) -> None:
        if self._chunk_messages == 0:
            return
        raw = b"".join(self._parts)
        compression = self._compression
        data = self._zstd.compress(raw) if compression else raw
        # the MCAP CRC of the chunk, or 0 (none) when the zstd frame carries its own checksum
        crc = 0 if self._frame_checksum and compression else zlib.crc32(raw)
        chunk = Chunk(compression=compression, data=data, message_start_time=self._chunk_start,
                      message_end_time=self._chunk_end, uncompressed_crc=crc,
                      uncompressed_size=len(raw))
        stream = self._stream
        start = stream.tell()
        rec = self._record(chunk)
        stream.write(rec)
        index_start = start + len(rec)
        batches = self._batches
        if len(batches) == 1:
            cids, times, offs = batches[0]
        else:
            cids = np.concatenate([b[0] for b in batches])
            times = np.concatenate([b[1] for b in batches])
            offs = np.concatenate([b[2] for b in batches])
        # the message indexes: entries by channel, each channel's in file order, the channels
        # in the order of their first message in the chunk
        order = np.argsort(cids, kind="stable")
        entries = np.empty((len(order), 2), dtype="<u8")
        entries[:, 0] = times[order]
        entries[:, 1] = offs[order]
        grouped = cids[order]
        edges = [0, *(np.flatnonzero(grouped[1:] != grouped[:-1]) + 1).tolist(), len(order)]
        firsts = order[edges[:-1]].tolist()  # stable: the first of a group is its earliest
        groups = sorted(zip(firsts, edges[:-1], edges[1:]))
        grouped = grouped.tolist()
        offsets = {}
        pieces = []
        pos = index_start
        counts = self._counts
        for _, a, b in groups:
            cid = grouped[a]
            counts[cid] = counts.get(cid, 0) + (b - a)
            offsets[cid] = pos
            n = 16 * (b - a)
            pieces.append(_INDEX_HEAD.pack(Opcode.MESSAGE_INDEX, 6 + n, cid, n))
            pieces.append(entries[a:b].tobytes())
            pos += _INDEX_HEAD.size + n
        stream.write(b"".join(pieces))
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=self._chunk_start, message_end_time=self._chunk_end,
            chunk_start_offset=start, chunk_length=len(rec), message_index_offsets=offsets,
            message_index_length=pos - index_start, compression=compression,
            compressed_size=len(data), uncompressed_size=len(raw)))
        self._new_chunk()

    def flush(self) -> None:
        """End the chunk in progress and hand everything written to the operating system."""
        self._end_chunk()
        self._stream.flush()

    def finish(self) -> None:
        """End the last chunk and write the data end, the summary and the footer."""
        self._end_chunk()
        stream = self._stream
        stream.write(self._record(DataEnd(0)))
        summary_start = stream.tell()
        groups: list[tuple[int, list]] = [
            (Opcode.SCHEMA, list(self._schemas.values())),
            (Opcode.CHANNEL, list(self._channels.values())),
            (Opcode.STATISTICS, [Statistics(
                attachment_count=self._attachment_count, channel_count=len(self._channels),
                channel_message_counts=dict(self._counts), chunk_count=len(self._chunk_indexes),
                message_count=self._message_count, metadata_count=self._metadata_count,
                message_start_time=self._start_time if self._message_count else 0,
                message_end_time=self._end_time, schema_count=len(self._schemas))]),
            (Opcode.CHUNK_INDEX, self._chunk_indexes),
            (Opcode.ATTACHMENT_INDEX, self._attachment_indexes),
            (Opcode.METADATA_INDEX, self._metadata_indexes),
        ]
        summary = bytearray()
        offsets = []
        for opcode, records in groups:
            start = len(summary)
            for r in records:
                summary += self._record(r)
            offsets.append(SummaryOffset(group_opcode=opcode, group_start=summary_start + start,
                                         group_length=len(summary) - start))
        offset_start = summary_start + len(summary)
        for o in offsets:
            summary += self._record(o)
        crc = zlib.crc32(summary)
        crc = zlib.crc32(_FOOTER_HEAD.pack(Opcode.FOOTER, 20, summary_start, offset_start), crc)
        stream.write(bytes(summary))
        stream.write(self._record(Footer(summary_start=summary_start,
                                         summary_offset_start=offset_start, summary_crc=crc)))
        stream.write(MAGIC)




class RowSource(Protocol):
    """Rows of the step channels: ``t`` and one 2-D array per topic, indexed alike (a
    :class:`~gtm_adaptive.flightdata.FlightData`, or the writer process's ring)."""

    t: np.ndarray
    arrays: Mapping[str, np.ndarray]


def pieces(t: np.ndarray, start: int, stop: int) -> list[tuple[int, int]]:
    """Split rows ``[start, stop)`` into stretches of at most :data:`MAX_CHUNK_S` of flight."""
    span = t[stop - 1] - t[start]
    if not span > MAX_CHUNK_S:  # also when NaN
        return [(start, stop)]
    edges = start + np.searchsorted(
        t[start:stop], t[start] + MAX_CHUNK_S * np.arange(1, int(span // MAX_CHUNK_S) + 1),
        side="right")
    bounds = [start, *sorted({int(e) for e in edges if start < e < stop}), stop]
    return list(itertools.pairwise(bounds))


def _interleave(batch, ns: np.ndarray, due: Sequence[tuple[int, int, bytes]]):
    """The records of ``batch`` with the messages ``due`` (``(log_time_ns, channel, data)``
    in time order) each put before the first step later than it (``ns``: the steps' log
    times): the arguments of :meth:`ChunkedWriter.add_records`, the data as a list of parts
    (the batch's bytes are not copied)."""
    k, width = batch.per_row, batch.width
    times = [p[0] for p in due]
    cuts = np.searchsorted(ns, times, side="right").tolist()
    view = memoryview(batch.data)
    parts: list = []
    sizes = []
    a = 0
    for cut, (pn, pc, pd) in zip(cuts, due):
        if cut > a:
            parts.append(view[a * width:cut * width])
            a = cut
        record = _MESSAGE_HEAD.pack(MESSAGE_OPCODE, HEAD_AFTER_LENGTH + len(pd), pc, 0, pn, pn)
        parts += (record, pd)
        sizes.append(len(record) + len(pd))
    if a * width < len(batch.data):
        parts.append(view[a * width:])
    n, d = len(batch.offsets), len(due)
    at = np.multiply(cuts, k)  # the record each message goes before
    before = np.zeros(d + 1, dtype=np.int64)  # bytes of the messages before each
    np.cumsum(sizes, out=before[1:])
    mine = at + np.arange(d)  # the messages' places among all records
    steps = np.ones(n + d, dtype=bool)
    steps[mine] = False
    channels = np.empty(n + d, dtype=np.int64)
    log_times = np.empty(n + d, dtype=np.int64)
    offsets = np.empty(n + d, dtype=np.int64)
    channels[steps] = batch.channels
    channels[mine] = [p[1] for p in due]
    log_times[steps] = batch.log_times
    log_times[mine] = times
    # a step record moves by the bytes of the messages before it
    offsets[steps] = batch.offsets + before[np.searchsorted(at, np.arange(n), side="right")]
    offsets[mine] = np.multiply(cuts, width) + before[:-1]
    return parts, channels, log_times, offsets


class LogWriter:
    """One flight's MCAP log, written to a binary stream.

    Parameters
    ----------
    stream : binary file
        Where the file goes, at its start (left open: the caller closes it).

    Notes
    -----
    State: the MCAP writer, the channel ids, the step records' encoder (with the world frame's
    origin), the windows, events and scene updates waiting for the rows they come after, and
    :attr:`next_step`, the index of the first step not yet written.
    """

    def __init__(self, stream) -> None:
        self._stream = stream
        self._writer: ChunkedWriter | None = None
        self._steps: StepRecords | None = None
        self._tuner_ids: dict[str, int] = {}
        self._ids: dict[str, int] = {}
        self._base_ns = 0
        self._bounds: tuple[float, float] | None = None
        self._lost: tuple[str, ...] = ()
        self._target: float | None = None  # the phase-margin target of a tuning flight
        self._frames_written = False
        self._pending: list[tuple[int, int, bytes]] = []  # (log_time_ns, channel_id, data)
        self.next_step = 0

    @property
    def started(self) -> bool:
        """Whether :meth:`start` has written the start of the file."""
        return self._writer is not None

    def start(self, *, scenario: Mapping[str, str], tuned_axes: Sequence[str],
              scenario_text: str, scenario_filename: str, create_time_ns: int,
              topics: Sequence[str] | None = None, damage_case: str | None = None,
              tuner_bounds: tuple[float, float] | None = None) -> None:
        """Write the start of the file: header, schemas, channels, metadata, the scenario
        attachment, and queue the aircraft's shape.

        Parameters
        ----------
        scenario : mapping
            The ``scenario`` metadata record (see
            :func:`~gtm_adaptive.flightlog.format.scenario_metadata`).
        tuned_axes : sequence of str
            One ``/tuner/<axis>`` channel each.
        scenario_text, scenario_filename : str
            The attachment.
        create_time_ns : int
            The wall-clock start of the flight (ns since the epoch): the attachment's creation
            time and the log time of simulation time 0.
        topics : sequence of str, optional
            The flight's step channels (:attr:`~gtm_adaptive.flightdata.FlightData.channels`,
            by topic); default :data:`~gtm_adaptive.flightdata.STEP_CHANNELS`.
        damage_case : str, optional
            The damage case flown (its parts leave the shape at the damage event).
        tuner_bounds : (float, float), optional
            ``gamma_min, gamma_max`` of a tuning flight: a window whose gain sits at one gets a
            log line.
        """
        wanted = set(topics) if topics is not None else {c.topic for c in STEP_CHANNELS}
        channels = [spec for spec in CHANNELS if spec.topic in wanted]
        w = ChunkedWriter(self._stream, chunk_size=CHUNK_SIZE_CAP)
        w.start(profile=PROFILE, library=LIBRARY)
        self._writer = w
        self._base_ns = base = int(create_time_ns)
        self._bounds = None if tuner_bounds is None else tuple(map(float, tuner_bounds))
        self._lost = LOST_PARTS.get(damage_case, ()) if damage_case else ()
        step_ids = []
        for spec in channels:
            name, data = proto_schema(spec)
            sid = w.register_schema(name, STEP_ENCODING, data)
            step_ids.append(w.register_channel(spec.topic, STEP_ENCODING, sid))
        schema_ids = {}
        for topic, name in ((TF_TOPIC, "foxglove.FrameTransform"),
                            (SCENE_TOPIC, "foxglove.SceneUpdate"), (LOG_TOPIC, "foxglove.Log")):
            sid = schema_ids[name] = w.register_schema(name, "protobuf", FOXGLOVE_SCHEMAS[name])
            self._ids[topic] = w.register_channel(topic, "protobuf", sid)
        air_id = None
        if ATMOSPHERE in channels:  # the air's arrows, on a channel of their own
            air_id = w.register_channel(AIR_TOPIC, "protobuf", schema_ids["foxglove.SceneUpdate"])
        surfaces_id = w.register_channel(SURFACES_TOPIC, "protobuf",
                                         schema_ids["foxglove.SceneUpdate"])
        self._steps = StepRecords(step_ids, self._ids[TF_TOPIC], base, channels=channels,
                                  air_id=air_id, surfaces_id=surfaces_id, lost=self._lost,
                                  surfaces_changes_only=True)
        for axis in tuned_axes:
            name, data = proto_schema(tuner_spec(axis))
            sid = w.register_schema(name, STEP_ENCODING, data)
            self._tuner_ids[axis] = w.register_channel(tuner_spec(axis).topic, STEP_ENCODING,
                                                       sid)
        sid = w.register_schema(EVENTS_TOPIC, "jsonschema", EVENT_SCHEMA)
        self._ids[EVENTS_TOPIC] = w.register_channel(EVENTS_TOPIC, "json", sid)
        sid = w.register_schema(SCENARIO_TOPIC, "jsonschema", SCENARIO_SCHEMA)
        self._ids[SCENARIO_TOPIC] = w.register_channel(SCENARIO_TOPIC, "json", sid)
        self._target = pm_target_of(scenario) if tuned_axes else None
        if self._target is not None:
            sid = w.register_schema(PM_TARGET_TOPIC, "jsonschema", PM_TARGET_SCHEMA)
            self._ids[PM_TARGET_TOPIC] = w.register_channel(PM_TARGET_TOPIC, "json", sid)
        w.add_metadata(SCENARIO_RECORD, dict(scenario))
        w.add_metadata(VERSIONS_RECORD, versions())
        w.add_metadata(CHANNELS_RECORD, channels_metadata(tuned_axes, channels,
                                                          self._target is not None))
        w.add_metadata(TIME_RECORD, time_metadata(base))
        w.add_attachment(create_time=base, log_time=base,
                         name=Path(scenario_filename).name or "scenario.toml",
                         media_type=SCENARIO_MEDIA_TYPE, data=scenario_text.encode())
        self._pending.append((base, self._ids[SCENE_TOPIC], scene_message(base)))
        self._pending.append((base, self._ids[SCENARIO_TOPIC],
                              scenario_message(scenario, scenario_text)))
        if self._target is not None:
            self._pending.append((base, self._ids[PM_TARGET_TOPIC],
                                  pm_target_message(0.0, self._target)))
        self._stream.flush()

    def rows(self, data: RowSource, start: int, stop: int, first: int | None = None) -> int:
        """Write rows ``[start, stop)`` of ``data``, the steps from ``first`` (default
        ``start``), with the windows and events due, as one chunk handed to the operating
        system. Steps before :attr:`next_step` are already in the file and are left out.

        Returns
        -------
        int
            The number of steps written.
        """
        step0 = start if first is None else first
        skip = self.next_step - step0
        if skip > 0:
            start += skip
            step0 += skip
        m = stop - start
        if m <= 0 or self._writer is None:
            return 0
        batch = self._steps.encode(data.t, data.arrays, start, stop, step0)
        if not self._frames_written:
            self._frames_written = True
            lat, lon, h = self._steps.origin
            self._writer.add_metadata(FRAMES_RECORD, frames_metadata(lat, lon, h))
        k = batch.per_row
        ns = batch.log_times[::k]
        t_last = int(ns[-1])
        # windows and events up to the last row go in time order between the step messages:
        # each before the first step later than it
        due = [p for p in self._pending if p[0] <= t_last]
        w = self._writer
        if not due:
            w.add_records(batch.data, batch.channels, batch.log_times, batch.offsets)
        else:
            self._pending = [p for p in self._pending if p[0] > t_last]
            due.sort(key=lambda p: p[0])
            w.add_records(*_interleave(batch, ns, due))
        tail = batch.tail
        if len(tail.channels):  # the messages not written every step, in the same chunk
            w.add_records(tail.data, tail.channels, tail.log_times, tail.offsets)
        self.next_step = step0 + m
        w.flush()
        return m

    def window(self, axis: str, t_s: float, record: Mapping[str, float]) -> None:
        """Queue one tuner window of ``axis`` (fields
        :data:`~gtm_adaptive.flightdata.TUNER_FIELDS`)."""
        if self._writer is None:
            return
        check_axis(axis, self._tuner_ids)
        ns = log_time_ns(t_s, self._base_ns)
        self._pending.append((ns, self._tuner_ids[axis], window_message(t_s, record)))
        if self._target is not None and axis == next(iter(self._tuner_ids)):
            self._pending.append((ns, self._ids[PM_TARGET_TOPIC],
                                  pm_target_message(t_s, self._target)))
        line = window_log(axis, t_s, record, self._bounds)
        if line is not None:
            self._pending.append((ns, self._ids[LOG_TOPIC],
                                  log_message(ns, line[0], line[1], f"tuner/{axis}")))

    def event(self, t_s: float, kind: str, detail: Mapping[str, object]) -> None:
        """Queue one flight event (and its log line; the damage also changes the shape)."""
        if self._writer is None:
            return
        check_kind(kind)
        detail = plain(dict(detail))  # as the writer process receives it: the same bytes
        ns = log_time_ns(t_s, self._base_ns)
        self._pending.append((ns, self._ids[EVENTS_TOPIC], event_message(t_s, kind, detail)))
        self._pending.append((ns, self._ids[LOG_TOPIC],
                              log_message(ns, EVENT_LEVELS.get(kind, "info"),
                                          event_text(kind, detail), "flight")))
        if kind == "damage" and self._lost:
            self._pending.append((ns, self._ids[SCENE_TOPIC], scene_message(ns, self._lost)))

    def finish(self, flight: Mapping[str, str] | None) -> None:
        """Write what is queued, the ``flight`` metadata record (when given: see
        :func:`~gtm_adaptive.flightlog.format.flight_metadata`), the summary and the footer."""
        if self._writer is None:
            return
        if self._pending:
            rows = sorted(self._pending, key=lambda p: p[0])
            self._writer.add_messages([p[1] for p in rows], [p[0] for p in rows],
                                      [p[2] for p in rows], [p[0] for p in rows],
                                      [0] * len(rows))
            self._pending = []
        if flight is not None:
            self._writer.add_metadata(FLIGHT_RECORD, dict(flight))
        self._writer.finish()
        self._stream.flush()
