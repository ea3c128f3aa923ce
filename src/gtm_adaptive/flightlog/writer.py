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
  that length; a hard kill therefore loses only the rows not yet flushed (the last batch, about
  a second of flight) and the reader still reads every whole chunk.

Encoding speed
--------------
Messages are built per batch: the rows of a batch are turned to JSON numbers in one call
(``orjson`` when it is installed, else a precomputed ``%``-format template with ``repr``), then
slotted into a per-channel template. Windows and events are held until the next flush and
written in time order with the step messages.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import platform
import subprocess
import time
from collections.abc import Mapping, Sequence
from importlib import metadata as importlib_metadata
from pathlib import Path

import numpy as np
from mcap.writer import CompressionType, Writer

from gtm_adaptive import __version__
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
        self._template_r = self._template_s.replace("%s", "%r")

    def encode(self, block: np.ndarray) -> list[bytes]:
        """JSON messages of the rows of ``block`` (shape ``(n, width)``, float64)."""
        if block.shape[0] == 0:
            return []
        if self.use_orjson:
            raw = orjson.dumps(np.ascontiguousarray(block, dtype=np.float64),
                               option=orjson.OPT_SERIALIZE_NUMPY)
            template = self._template_b
            return [template % tuple(row.split(b",")) for row in raw[2:-2].split(b"],[")]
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
    """Refuse a log path that cannot be written (raises :class:`FlightLogError`).

    Missing parent folders are created.
    """
    if path.is_dir():
        raise FlightLogError(f"cannot write the flight log {path}: it is a directory")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise FlightLogError(f"cannot write the flight log {path}: cannot create its folder "
                             f"{path.parent} ({exc.strerror or exc})") from None
    if not os.access(path.parent, os.W_OK | os.X_OK):
        raise FlightLogError(f"cannot write the flight log {path}: permission denied on "
                             f"{path.parent}")
    if path.exists() and not os.access(path, os.W_OK):
        raise FlightLogError(f"cannot write the flight log {path}: permission denied")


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

    Notes
    -----
    State: the open file, the MCAP writer, the channel ids, and the windows and events waiting
    for the next flush. ``close`` is idempotent and safe after an exception.
    """

    def __init__(self, path: str | os.PathLike[str], *, use_orjson: bool | None = None) -> None:
        self.path = Path(path)
        check_writable(self.path)
        try:
            self._fh = open(self.path, "wb")  # noqa: SIM115 - held for the whole flight
        except OSError as exc:
            raise FlightLogError(f"cannot write the flight log {self.path}: "
                                 f"{exc.strerror or exc}") from None
        self._use_orjson = use_orjson
        self._writer: Writer | None = None
        self._closed = False
        self._step_ids: list[tuple[int, RowEncoder, str]] = []
        self._tuner_ids: dict[str, tuple[int, RowEncoder]] = {}
        self._event_id = 0
        self._pending: list[tuple[int, int, bytes]] = []  # (log_time_ns, channel_id, data)
        self.steps_written = 0
        self.encode_s = 0.0  # time spent in flush(), s (for cost reports)

    # -- sink protocol -------------------------------------------------------------------------

    def open(self, data: FlightData, *, scenario_resolved: Mapping[str, object],
             scenario_name: str, scenario_text: str, scenario_filename: str,
             tuned_axes: Sequence[str], target_pm_deg: float | None) -> None:
        """Start the file: header, schemas, channels, metadata and the scenario attachment."""
        if self._closed:
            raise RuntimeError("the flight log is closed")
        w = Writer(self._fh, chunk_size=CHUNK_SIZE_CAP, compression=CompressionType.ZSTD)
        w.start(profile=PROFILE, library=f"gtm-adaptive {__version__}")
        self._writer = w
        for spec in STEP_CHANNELS:
            sid = w.register_schema(spec.topic, "jsonschema", json_schema(spec))
            cid = w.register_channel(spec.topic, "json", sid)
            self._step_ids.append((cid, RowEncoder(spec.fields, use_orjson=self._use_orjson),
                                   spec.topic))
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
        now = time.time_ns()
        w.add_attachment(create_time=now, log_time=0,
                         name=Path(scenario_filename).name or "scenario.toml",
                         media_type="application/toml", data=scenario_text.encode())
        self._fh.flush()

    def flush(self, data: FlightData, start: int, stop: int) -> None:
        """Write rows ``[start, stop)`` of every step channel and end the chunk."""
        if self._writer is None or stop <= start:
            return
        t0 = time.perf_counter()
        t = data.t
        for a, b in self._pieces(t, start, stop):
            self._write_rows(data, a, b)
            self._writer.flush()
        self.encode_s += time.perf_counter() - t0

    def window(self, axis: str, t_s: float, record: Mapping[str, float]) -> None:
        """Queue one tuner window of ``axis`` (fields :data:`TUNER_FIELDS`)."""
        if self._writer is None:
            return
        if axis not in self._tuner_ids:
            raise ValueError(f"axis {axis!r} is not a tuned axis of this log "
                             f"(tuned: {', '.join(self._tuner_ids) or 'none'})")
        cid, enc = self._tuner_ids[axis]
        row = np.array([[t_s, *(float(record[f]) for f in TUNER_FIELDS)]], dtype=np.float64)
        self._pending.append((_ns(t_s), cid, enc.encode(row)[0]))

    def event(self, t_s: float, kind: str, detail: Mapping[str, object]) -> None:
        """Queue one flight event."""
        if self._writer is None:
            return
        if kind not in EVENT_KINDS:
            raise ValueError(f"unknown event kind {kind!r}; allowed: {', '.join(EVENT_KINDS)}")
        msg = json_bytes({"t_s": float(t_s), "kind": kind, "detail": dict(detail)})
        self._pending.append((_ns(t_s), self._event_id, msg))

    def close(self, status: Mapping[str, object] | None = None) -> None:
        """Write what is queued and the ``flight`` record, finalise and close the file."""
        if self._closed:
            return
        self._closed = True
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

    def _write_rows(self, data: FlightData, start: int, stop: int) -> None:
        w = self._writer
        add = w.add_message
        tcol = data.t[start:stop, None]
        per_channel = []
        for cid, enc, topic in self._step_ids:
            block = np.concatenate((tcol, data.arrays[topic][start:stop]), axis=1)
            per_channel.append((cid, enc.encode(block)))
        ns = np.rint(data.t[start:stop] * 1e9).astype(np.int64).tolist()
        t_last = ns[-1]
        # windows and events up to the last row go in time order between the step messages
        due = [p for p in self._pending if p[0] <= t_last]
        if due:
            self._pending = [p for p in self._pending if p[0] > t_last]
            due.sort(key=lambda p: p[0])
        j = 0
        for k, n in enumerate(ns):
            while j < len(due) and due[j][0] < n:
                pn, pc, pd = due[j]
                add(pc, pn, pd, pn)
                j += 1
            seq = start + k
            for cid, msgs in per_channel:
                add(cid, n, msgs[k], n, seq)
        for pn, pc, pd in due[j:]:
            add(pc, pn, pd, pn)
        self.steps_written = max(self.steps_written, stop)

    def _write_pending(self) -> None:
        if not self._pending:
            return
        for pn, pc, pd in sorted(self._pending, key=lambda p: p[0]):
            self._writer.add_message(pc, pn, pd, pn)
        self._pending = []


def _ns(t_s: float) -> int:
    """Simulation time in nanoseconds (MCAP log time; negative or NaN times become 0)."""
    t = float(t_s)
    return round(t * 1e9) if math.isfinite(t) and t > 0 else 0
