"""MCAP writer of a flight: the flight loop's logging sink.

File layout
-----------
- Header profile ``gtm-adaptive`` (the reader refuses files without it).
- One channel per per-step channel of :mod:`gtm_adaptive.flightdata` (``/aircraft``, ``/fcc``,
  ``/adaptive``), one ``/tuner/<axis>`` per tuned axis and ``/events``. Schemas are JSON Schema
  (``jsonschema``), messages JSON (``json``); every message carries ``t_s`` (simulation time, s)
  and its log and publish times are the simulation time in nanoseconds. Step messages carry the
  step index as their sequence number.
- Values are written with the shortest decimal text that reads back to the same double, so a
  value read back equals the computed one bit for bit. JSON has no NaN or infinity: non-finite
  values are written as ``null`` and read back as NaN.
- Metadata records ``scenario`` (the resolved scenario as JSON, its name, the tuned axes and the
  phase-margin target), ``versions`` (package, JSBSim, Python, numpy, mcap, source revision),
  ``channels`` (fields, units and description of each channel) and, when the flight ends,
  ``flight`` (its status). The scenario file is attached (``application/toml``).
- Every :meth:`McapSink.flush` ends the chunk in progress and hands the bytes to the operating
  system, and a batch longer than :data:`MAX_CHUNK_S` of flight is cut into chunks of at most
  that length; the reader reads every whole chunk of a file cut short.

Where the work is done
----------------------
By default (``background=True``) the encoding, compression and writing run in a writer process
(:mod:`gtm_adaptive.flightlog.background`) that runs this same encoder, so the bytes are those of
the in-process mode (``background=False``); the flight only copies each batch into a ring in
shared memory. A chunk reaches the operating system when the writer process has written it,
normally well within the next batch. When the flight's process is killed the writer still
writes every batch it was handed and finishes the file without the ``flight`` status record; a
hard kill of both (or of the in-process writer) loses only the rows not yet written, about the
last batch (half a second of flight).

Encoding speed
--------------
Messages are built per batch: the rows of a batch are turned to JSON numbers in one call
(``orjson`` when it is installed, else a precomputed ``%``-format template with ``repr``), then
slotted into a per-channel template. Windows and events are held until the next flush and
written in time order with the step messages. The chunk of a batch is assembled in one pass
(:class:`ChunkedWriter`: message records packed with ``struct``, the message indexes packed per
channel in one call) instead of one library call per message; the file is the same standard
MCAP that :class:`mcap.writer.Writer` writes (same records, indexes, statistics and summary).
"""

from __future__ import annotations

import itertools
import json
import math
import os
import platform
import struct
import subprocess
import time
import zlib
from collections.abc import Mapping, Sequence
from importlib import metadata as importlib_metadata
from pathlib import Path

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

from gtm_adaptive import __version__, paths
from gtm_adaptive.errors import UserError
from gtm_adaptive.flightdata import STEP_CHANNELS, TUNER_FIELDS, ChannelSpec, FlightData, tuner_spec

try:  # optional accelerator: formats a whole batch of doubles in C
    import orjson
except ImportError:  # pragma: no cover - exercised by forcing the fallback in the tests
    orjson = None

PROFILE = "gtm-adaptive"
"""Header profile of the files this package writes."""

FORMAT_VERSION = "1"
"""Layout version of the files, in the ``versions`` metadata."""

EVENTS_TOPIC = "/events"
EVENT_KINDS = (
    "damage", "saturation_start", "saturation_end", "departure", "end_of_flight", "interrupted",
)

MAX_CHUNK_S = 1.0
"""Longest stretch of flight held in one chunk, s (a larger batch is cut into several chunks)."""

CHUNK_SIZE_CAP = 32 * 1024 * 1024
"""Writer chunk size, bytes: only a safety cap, chunks end at every flush."""

_UNIT_SUFFIXES = (
    ("_rad_s2", "rad/s^2"), ("_rad_s", "rad/s"), ("_rad", "rad"), ("_deg", "deg"),
    ("_norm", "1 (normalised)"), ("_fps", "ft/s"), ("_ft", "ft"), ("_s", "s"),
)


class FlightLogError(UserError):
    """A flight log that cannot be written or read; the message names the file and the reason."""


def unit_of(field: str) -> str:
    """Unit of a field, from its name's suffix (``"1"`` for dimensionless fields)."""
    for suffix, unit in _UNIT_SUFFIXES:
        if field.endswith(suffix):
            return unit
    return "1"


def json_schema(spec: ChannelSpec) -> bytes:
    """JSON Schema of a channel's messages: ``t_s`` and every field, numbers (or null)."""
    props: dict[str, object] = {"t_s": {"type": "number", "description": "simulation time, s"}}
    for name in spec.fields:
        props[name] = {"type": ["number", "null"], "description": f"unit: {unit_of(name)}"}
    schema = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": spec.topic,
        "description": spec.description,
        "type": "object",
        "properties": props,
        "required": ["t_s", *spec.fields],
    }
    return json.dumps(schema).encode()


EVENT_SCHEMA = json.dumps({
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": EVENTS_TOPIC,
    "description": "Flight events: damage, saturation start and end, departure, end of flight",
    "type": "object",
    "properties": {
        "t_s": {"type": "number", "description": "simulation time, s"},
        "kind": {"type": "string", "enum": list(EVENT_KINDS)},
        "detail": {"type": "object"},
    },
    "required": ["t_s", "kind", "detail"],
}).encode()


def _plain(value: object) -> object:
    """A JSON-safe copy of an event detail: numpy scalars to Python, non-finite floats to None."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    return str(value)


def json_bytes(obj: object) -> bytes:
    """Standard JSON (no NaN literal) of a small object."""
    return json.dumps(_plain(obj), allow_nan=False, separators=(",", ":")).encode()


class RowEncoder:
    """Turns rows ``(t_s, *fields)`` of one channel into JSON messages, a batch at a time.

    Parameters
    ----------
    fields : sequence of str
        Field names after ``t_s``.
    use_orjson : bool, optional
        Format the numbers with ``orjson`` (default: when it is installed).
    """

    def __init__(self, fields: Sequence[str], *, use_orjson: bool | None = None) -> None:
        names = ("t_s", *fields)
        self.width = len(names)
        self.use_orjson = (orjson is not None) if use_orjson is None else use_orjson
        if self.use_orjson and orjson is None:
            raise RuntimeError("orjson is not installed")
        body = ",".join(f'"{name}":%s' for name in names)
        self._template_s = "{" + body + "}"
        self._template_b = self._template_s.encode()
        self.template = self._template_b  # one message, a ``%s`` per number
        self._template_r = self._template_s.replace("%s", "%r")
        self._batch_templates: dict[int, bytes] = {}

    def encode(self, block: np.ndarray) -> list[bytes]:
        """JSON messages of the rows of ``block`` (shape ``(n, width)``, float64)."""
        if block.shape[0] == 0:
            return []
        if self.use_orjson:
            raw = orjson.dumps(np.ascontiguousarray(block, dtype=np.float64),
                               option=orjson.OPT_SERIALIZE_NUMPY)
            # every number of the batch into one template of n messages, split at the newlines
            # (JSON numbers and the field names hold none)
            n = block.shape[0]
            template = self._batch_templates.get(n)
            if template is None:
                template = self._batch_templates[n] = b"\n".join([self._template_b] * n)
            return (template % tuple(raw[2:-2].replace(b"],[", b",").split(b","))).split(b"\n")
        finite = np.isfinite(block).all(axis=1).tolist()
        out = []
        tr, ts = self._template_r, self._template_s
        for ok, row in zip(finite, block.tolist()):
            if ok:
                out.append((tr % tuple(row)).encode())
            else:
                out.append((ts % tuple(repr(v) if math.isfinite(v) else "null"
                                       for v in row)).encode())
        return out


def _package_version(name: str) -> str:
    try:
        return importlib_metadata.version(name)
    except importlib_metadata.PackageNotFoundError:
        return "unknown"


def source_revision() -> tuple[str, str]:
    """Git revision of the package's source tree and whether it has uncommitted changes.

    Returns ``("unknown", "unknown")`` when the source is not a git checkout or git is missing.
    """
    src = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "-C", str(src), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=5, check=False)
        if rev.returncode != 0:
            return "unknown", "unknown"
        status = subprocess.run(
            ["git", "-C", str(src), "status", "--porcelain", "--untracked-files=no", "--", "."],
            capture_output=True, text=True, timeout=5, check=False)
        dirty = "unknown" if status.returncode != 0 else str(bool(status.stdout.strip())).lower()
        return rev.stdout.strip(), dirty
    except (OSError, subprocess.SubprocessError):
        return "unknown", "unknown"


def versions() -> dict[str, str]:
    """The ``versions`` metadata record."""
    rev, dirty = source_revision()
    return {
        "gtm_adaptive": __version__,
        "jsbsim": _package_version("jsbsim"),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "mcap": _package_version("mcap"),
        "source_revision": rev,
        "source_modified": dirty,
        "format": FORMAT_VERSION,
    }


def channels_metadata(tuned_axes: Sequence[str]) -> dict[str, str]:
    """The ``channels`` metadata record: per topic, its fields, units and description (JSON)."""
    specs = [*STEP_CHANNELS, *(tuner_spec(a) for a in tuned_axes)]
    out = {
        s.topic: json.dumps({"description": s.description, "fields": list(s.fields),
                             "units": {f: unit_of(f) for f in s.fields}})
        for s in specs
    }
    out[EVENTS_TOPIC] = json.dumps({"description": "Flight events", "kinds": list(EVENT_KINDS)})
    return out


def check_writable(path: Path) -> None:
    """Refuse a log path that cannot be written (raises :class:`FlightLogError`)."""
    paths.check_writable(path, "the flight log", FlightLogError)


MAGIC = b"\x89MCAP0\r\n"
_MESSAGE_HEAD_DTYPE = np.dtype([("opcode", "u1"), ("length", "<u8"), ("channel", "<u2"),
                                ("sequence", "<u4"), ("log_time", "<u8"),
                                ("publish_time", "<u8")])  # a message record's head, packed
_MESSAGE_HEAD_SIZE = _MESSAGE_HEAD_DTYPE.itemsize
_INDEX_HEAD = struct.Struct("<BQHI")  # opcode, record length, channel, entries length
_FOOTER_HEAD = struct.Struct("<BQQQ")


class ChunkedWriter:
    """A chunked, zstd-compressed, fully indexed MCAP writer that takes messages in bulk.

    It writes the layout of :class:`mcap.writer.Writer` with its defaults (chunk, message,
    attachment and metadata indexes, statistics, repeated schemas and channels, summary
    offsets, CRCs of the chunks and of the summary), built from :mod:`mcap.records`; only the
    messages and their indexes are packed here, a chunk at a time.

    Parameters
    ----------
    stream : binary file
        Where the file goes (left open by :meth:`finish`).
    chunk_size : int
        A chunk also ends when it grows beyond this many bytes.
    compression_level : int
        zstd level of the chunks.

    Notes
    -----
    Schemas and channels go into the first chunk (as the library writer does); metadata and
    attachments go straight to the file. :meth:`flush` ends the chunk in progress.
    """

    def __init__(self, stream, *, chunk_size: int = CHUNK_SIZE_CAP,
                 compression_level: int = 1) -> None:
        self._stream = stream
        self._rb = RecordBuilder()
        self._chunk_size = chunk_size
        self._zstd = zstandard.ZstdCompressor(level=compression_level)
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
        """One message (the bulk path is :meth:`add_messages`)."""
        self.add_messages([channel_id], [log_time], [data], [publish_time], [sequence])

    def add_messages(self, channel_ids: Sequence[int], log_times: Sequence[int],
                     datas: Sequence[bytes], publish_times: Sequence[int],
                     sequences: Sequence[int]) -> None:
        """Append messages, given as columns (one entry per message, in file order), to the
        chunk in progress."""
        m = len(datas)
        if m == 0:
            return
        heads = np.empty(m, dtype=_MESSAGE_HEAD_DTYPE)
        sizes = np.fromiter(map(len, datas), dtype=np.int64, count=m)
        heads["opcode"] = 5
        heads["length"] = sizes + 22
        heads["channel"] = channel_ids
        heads["sequence"] = sequences
        heads["log_time"] = log_times
        heads["publish_time"] = publish_times
        hb = heads.tobytes()
        h = _MESSAGE_HEAD_SIZE
        self._parts.extend(itertools.chain.from_iterable(
            zip([hb[i:i + h] for i in range(0, m * h, h)], datas)))
        # offsets of the messages in the chunk, for the message indexes
        offsets = np.empty(m, dtype=np.int64)
        offsets[0] = self._size
        np.cumsum(sizes[:-1] + h, out=offsets[1:])
        offsets[1:] += self._size
        self._size = int(offsets[-1] + h + sizes[-1])
        self._batches.append((heads["channel"], heads["log_time"], offsets))
        t = heads["log_time"]
        lo, hi = int(t.min()), int(t.max())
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
        data = self._zstd.compress(raw)
        chunk = Chunk(compression="zstd", data=data, message_start_time=self._chunk_start,
                      message_end_time=self._chunk_end, uncompressed_crc=zlib.crc32(raw),
                      uncompressed_size=len(raw))
        stream = self._stream
        start = stream.tell()
        rec = self._record(chunk)
        stream.write(rec)
        index_start = start + len(rec)
        cids = np.concatenate([b[0] for b in self._batches])
        times = np.concatenate([b[1] for b in self._batches])
        offs = np.concatenate([b[2] for b in self._batches])
        offsets = {}
        pieces = []
        pos = index_start
        # channels in the order of their first message in the chunk, entries in file order
        _, first = np.unique(cids, return_index=True)
        for cid in cids[np.sort(first)].tolist():
            sel = cids == cid
            entries = np.empty((int(sel.sum()), 2), dtype="<u8")
            entries[:, 0] = times[sel]
            entries[:, 1] = offs[sel]
            counts = self._counts
            counts[cid] = counts.get(cid, 0) + len(entries)
            offsets[cid] = pos
            n = 16 * len(entries)
            pieces.append(_INDEX_HEAD.pack(Opcode.MESSAGE_INDEX, 6 + n, cid, n))
            pieces.append(entries.tobytes())
            pos += _INDEX_HEAD.size + n
        stream.write(b"".join(pieces))
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=self._chunk_start, message_end_time=self._chunk_end,
            chunk_start_offset=start, chunk_length=len(rec), message_index_offsets=offsets,
            message_index_length=pos - index_start, compression="zstd",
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


class McapSink:
    """Sink writing a flight to an MCAP file.

    Parameters
    ----------
    path : str or Path
        File to write (replaced if it exists). Checked here, before any flight starts: a path
        that cannot be written raises :class:`FlightLogError`; missing folders are created.
    use_orjson : bool, optional
        Force (True) or avoid (False) the ``orjson`` number formatter; default: use it when
        installed. Both give the same values back.
    background : bool, optional
        Encode, compress and write in a writer process started here (default; see
        :mod:`gtm_adaptive.flightlog.background`), so that logging costs the flight only a copy
        of each batch. False: everything in the calling process. Both write the same bytes.
        When the writer process cannot be started the sink writes in the calling process
        (:attr:`background` then reads False).

    Notes
    -----
    State: the open file, the MCAP writer, the channel ids, and the windows and events waiting
    for the next flush (in the writer process in background mode). ``close`` is idempotent and
    safe after an exception. In background mode a failure of the writer (disk full, ...) is
    raised as :class:`FlightLogError` by the next :meth:`flush` or by :meth:`close`, once; the
    sink then ignores further rows.
    """

    def __init__(self, path: str | os.PathLike[str], *, use_orjson: bool | None = None,
                 background: bool = True) -> None:
        self.path = Path(path)
        check_writable(self.path)
        try:
            self._fh = open(self.path, "wb")  # noqa: SIM115 - held for the whole flight
        except OSError as exc:
            raise FlightLogError(f"cannot write the flight log {self.path}: "
                                 f"{exc.strerror or exc}") from None
        self._use_orjson = use_orjson
        self._writer: ChunkedWriter | None = None
        self._closed = False
        self._opened = False
        self._step_ids: list[tuple[int, RowEncoder, str]] = []
        self._tuner_ids: dict[str, tuple[int, RowEncoder]] = {}
        self._tuned: tuple[str, ...] = ()
        self._event_id = 0
        self._step_template: bytes | None = None  # the messages of one row, with orjson
        self._batch_templates: dict[int, bytes] = {}
        self._pending: list[tuple[int, int, bytes]] = []  # (log_time_ns, channel_id, data)
        self.steps_written = 0
        self.encode_s = 0.0  # time spent in flush(), s (for cost reports)
        self._proc = None
        if background and os.name == "posix":
            from gtm_adaptive.flightlog.background import WriterProcess

            try:
                self._proc = WriterProcess(self.path, use_orjson)
            except (OSError, ValueError, subprocess.SubprocessError):
                self._proc = None  # no writer process: write here
            else:
                self._fh.close()  # the writer process opens the file again

    @property
    def background(self) -> bool:
        """Whether a writer process does the writing."""
        return self._proc is not None

    def wait_until_ready(self) -> float:
        """Wait until the writer process has started; returns its start-up time, s (0 in the
        synchronous mode)."""
        return 0.0 if self._proc is None else self._proc.wait_ready()

    # -- sink protocol -------------------------------------------------------------------------

    def open(self, data: FlightData, *, scenario_resolved: Mapping[str, object],
             scenario_name: str, scenario_text: str, scenario_filename: str,
             tuned_axes: Sequence[str], target_pm_deg: float | None) -> None:
        """Start the file: header, schemas, channels, metadata and the scenario attachment."""
        if self._closed:
            raise RuntimeError("the flight log is closed")
        args = {"scenario_resolved": _plain(scenario_resolved), "scenario_name": scenario_name,
                "scenario_text": scenario_text, "scenario_filename": scenario_filename,
                "tuned_axes": tuple(tuned_axes), "target_pm_deg": _plain(target_pm_deg),
                "create_time_ns": time.time_ns()}
        self._tuned = tuple(tuned_axes)
        self._opened = True
        if self._proc is None:
            self._start(**args)
        else:
            self._proc.post(("open", args))

    def _start(self, *, scenario_resolved: Mapping[str, object], scenario_name: str,
               scenario_text: str, scenario_filename: str, tuned_axes: Sequence[str],
               target_pm_deg: float | None, create_time_ns: int) -> None:
        """Write the start of the file (the encoder's part of :meth:`open`)."""
        w = ChunkedWriter(self._fh, chunk_size=CHUNK_SIZE_CAP)
        w.start(profile=PROFILE, library=f"gtm-adaptive {__version__}")
        self._writer = w
        for spec in STEP_CHANNELS:
            sid = w.register_schema(spec.topic, "jsonschema", json_schema(spec))
            cid = w.register_channel(spec.topic, "json", sid)
            self._step_ids.append((cid, RowEncoder(spec.fields, use_orjson=self._use_orjson),
                                   spec.topic))
        encoders = [enc for _, enc, _ in self._step_ids]
        if all(enc.use_orjson for enc in encoders):
            self._step_template = b"\n".join(enc.template for enc in encoders)
        for axis in tuned_axes:
            spec = tuner_spec(axis)
            sid = w.register_schema(spec.topic, "jsonschema", json_schema(spec))
            cid = w.register_channel(spec.topic, "json", sid)
            self._tuner_ids[axis] = (cid, RowEncoder(spec.fields, use_orjson=self._use_orjson))
        sid = w.register_schema(EVENTS_TOPIC, "jsonschema", EVENT_SCHEMA)
        self._event_id = w.register_channel(EVENTS_TOPIC, "json", sid)
        w.add_metadata("scenario", {
            "name": str(scenario_name),
            "resolved_json": json.dumps(_plain(scenario_resolved), allow_nan=False),
            "filename": str(scenario_filename),
            "tuned_axes": json.dumps(list(tuned_axes)),
            "target_pm_deg": json.dumps(_plain(target_pm_deg)),
        })
        w.add_metadata("versions", versions())
        w.add_metadata("channels", channels_metadata(tuned_axes))
        w.add_attachment(create_time=create_time_ns, log_time=0,
                         name=Path(scenario_filename).name or "scenario.toml",
                         media_type="application/toml", data=scenario_text.encode())
        self._fh.flush()

    def flush(self, data: FlightData, start: int, stop: int) -> None:
        """Write rows ``[start, stop)`` of every step channel and end the chunk.

        Raises
        ------
        FlightLogError
            In background mode: the writer process failed (reported once).
        """
        proc = self._proc
        if proc is None:
            if self._writer is None or stop <= start:
                return
            t0 = time.perf_counter()
            for a, b in self._pieces(data.t, start, stop):
                self._write_rows(data, a, b)
                self._writer.flush()
            self.encode_s += time.perf_counter() - t0
            return
        if not self._opened or self._closed or proc.reported or stop <= start:
            return
        t0 = time.perf_counter()
        proc.check()
        for a, b in self._pieces(data.t, start, stop):
            for a2 in range(a, b, proc.max_rows):  # never cut at rates up to 1 kHz
                proc.rows(data, a2, min(b, a2 + proc.max_rows))
        proc.check()
        self.steps_written = max(self.steps_written, stop)
        self.encode_s += time.perf_counter() - t0

    def window(self, axis: str, t_s: float, record: Mapping[str, float]) -> None:
        """Queue one tuner window of ``axis`` (fields :data:`TUNER_FIELDS`)."""
        if self._proc is not None:
            if self._opened and not self._closed:
                _check_axis(axis, self._tuned)
                self._proc.post(("window", axis, float(t_s),
                                 {f: float(record[f]) for f in TUNER_FIELDS}))
            return
        if self._writer is None:
            return
        _check_axis(axis, self._tuner_ids)
        cid, enc = self._tuner_ids[axis]
        row = np.array([[t_s, *(float(record[f]) for f in TUNER_FIELDS)]], dtype=np.float64)
        self._pending.append((_ns(t_s), cid, enc.encode(row)[0]))

    def event(self, t_s: float, kind: str, detail: Mapping[str, object]) -> None:
        """Queue one flight event."""
        if self._proc is not None:
            if self._opened and not self._closed:
                _check_kind(kind)
                self._proc.post(("event", float(t_s), kind, _plain(dict(detail))))
            return
        if self._writer is None:
            return
        _check_kind(kind)
        msg = json_bytes({"t_s": float(t_s), "kind": kind, "detail": dict(detail)})
        self._pending.append((_ns(t_s), self._event_id, msg))

    def close(self, status: Mapping[str, object] | None = None) -> None:
        """Write what is queued and the ``flight`` record, finalise and close the file.

        In background mode, waits until the writer process has finished the file and exited.

        Raises
        ------
        FlightLogError
            In background mode: the writer process failed and this was not raised before.
        """
        if self._closed:
            return
        self._closed = True
        if self._proc is not None:
            self._proc.close(None if status is None else _plain(dict(status)))
            self._proc.check()
            return
        try:
            if self._writer is not None:
                self._write_pending()
                if status is not None:
                    st = _plain(dict(status))
                    rec = {str(k): ("" if v is None else str(v)) for k, v in st.items()}
                    rec["status_json"] = json.dumps(st, allow_nan=False)
                    self._writer.add_metadata("flight", rec)
                self._writer.finish()
        finally:
            self._fh.close()
            if self._writer is None:  # never opened: leave no empty file behind
                try:
                    self.path.unlink()
                except OSError:
                    pass

    def __enter__(self) -> McapSink:  # noqa: PYI034
        return self

    def __exit__(self, *exc: object) -> None:
        self.close({"status": "interrupted", "reason": "the flight stopped with an error"}
                   if exc[0] is not None else None)

    # -- internals ----------------------------------------------------------------------------

    @staticmethod
    def _pieces(t: np.ndarray, start: int, stop: int) -> list[tuple[int, int]]:
        """Split ``[start, stop)`` into stretches of at most :data:`MAX_CHUNK_S` of flight."""
        span = t[stop - 1] - t[start]
        if not span > MAX_CHUNK_S:  # also when NaN
            return [(start, stop)]
        edges = start + np.searchsorted(
            t[start:stop], t[start] + MAX_CHUNK_S * np.arange(1, int(span // MAX_CHUNK_S) + 1),
            side="right")
        bounds = [start, *sorted({int(e) for e in edges if start < e < stop}), stop]
        return list(itertools.pairwise(bounds))

    def _encode_steps(self, data: FlightData, start: int, stop: int) -> list[bytes]:
        """The step messages of rows ``[start, stop)``, row after row, in channel order."""
        tcol = data.t[start:stop, None]
        if self._step_template is not None:
            # every number of the batch in one orjson call, into one template of the batch
            block = np.concatenate([x for _, _, topic in self._step_ids
                                    for x in (tcol, data.arrays[topic][start:stop])], axis=1)
            raw = orjson.dumps(block.ravel(), option=orjson.OPT_SERIALIZE_NUMPY)
            m = stop - start
            template = self._batch_templates.get(m)
            if template is None:
                template = self._batch_templates[m] = b"\n".join([self._step_template] * m)
            return (template % tuple(raw[1:-1].split(b","))).split(b"\n")
        per_channel = [enc.encode(np.concatenate((tcol, data.arrays[topic][start:stop]), axis=1))
                       for _, enc, topic in self._step_ids]
        return list(itertools.chain.from_iterable(zip(*per_channel)))

    def _write_rows(self, data: FlightData, start: int, stop: int,
                    first: int | None = None) -> None:
        """Write rows ``[start, stop)`` of ``data`` (the steps from ``first``, default
        ``start``) with the windows and events due."""
        msgs = self._encode_steps(data, start, stop)
        step0 = start if first is None else first
        ns_array = np.rint(data.t[start:stop] * 1e9).astype(np.int64)
        ns = ns_array.tolist()
        t_last = ns[-1]
        # windows and events up to the last row go in time order between the step messages
        due = [p for p in self._pending if p[0] <= t_last]
        if due:
            self._pending = [p for p in self._pending if p[0] > t_last]
            due.sort(key=lambda p: p[0])
        ids = [cid for cid, _, _ in self._step_ids]
        k = len(ids)
        m = stop - start
        if not due:  # every step's messages, channel after channel
            times = np.repeat(ns_array, k)
            self._writer.add_messages(ids * m, times, msgs, times,
                                      np.repeat(np.arange(step0, step0 + m), k))
        else:
            rows = []
            add = rows.append
            j = 0
            for i, n in enumerate(ns):
                while j < len(due) and due[j][0] < n:
                    pn, pc, pd = due[j]
                    add((pc, pn, pd, pn, 0))
                    j += 1
                for c, cid in enumerate(ids):
                    add((cid, n, msgs[i * k + c], n, step0 + i))
            for pn, pc, pd in due[j:]:
                add((pc, pn, pd, pn, 0))
            self._writer.add_messages(*map(list, zip(*rows)))
        self.steps_written = max(self.steps_written, step0 + m)

    def _write_pending(self) -> None:
        if not self._pending:
            return
        rows = sorted(self._pending, key=lambda p: p[0])
        self._writer.add_messages([p[1] for p in rows], [p[0] for p in rows],
                                  [p[2] for p in rows], [p[0] for p in rows], [0] * len(rows))
        self._pending = []


def _check_axis(axis: str, tuned: Sequence[str] | Mapping[str, object]) -> None:
    if axis not in tuned:
        raise ValueError(f"axis {axis!r} is not a tuned axis of this log "
                         f"(tuned: {', '.join(tuned) or 'none'})")


def _check_kind(kind: str) -> None:
    if kind not in EVENT_KINDS:
        raise ValueError(f"unknown event kind {kind!r}; allowed: {', '.join(EVENT_KINDS)}")


def _ns(t_s: float) -> int:
    """Simulation time in nanoseconds (MCAP log time; negative or NaN times become 0)."""
    t = float(t_s)
    return round(t * 1e9) if math.isfinite(t) and t > 0 else 0
