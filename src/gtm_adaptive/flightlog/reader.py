"""Reader of the MCAP flight logs written by :class:`~gtm_adaptive.flightlog.sink.McapSink`.

The file is read front to back (MCAP's stream reading), so a file cut short by a hard kill still
gives every whole chunk; a damaged chunk is skipped and the reading goes on after it. The step
channels are then cut to the steps they all have from the first step on.

What the reader promises:

- It says when it read fewer steps than the log claims: the flight's status record, and the
  message counts of the file's statistics (read from the summary at the end of the file even
  when the data before it is damaged). :attr:`Recording.truncated` is then True and
  :attr:`Recording.warnings` says what was lost.
- A file that is not a flight log of this package, or whose content does not follow its
  format (metadata that is not JSON, messages that are not objects of numbers, events
  without a kind, ...), is refused with :class:`~gtm_adaptive.flightlog.format.FlightLogError`
  naming the file and what is wrong. It never fails with another exception, it never reads
  more than the file holds, and all its chunks together decompress to at most
  :data:`MAX_EXPANSION` times the file's size (a chunk beyond that is skipped, as a damaged
  one is).
- Steps written twice (by the writer of earlier versions, when a SIGTERM came at the wrong
  moment) are kept once.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import zstandard
from mcap.records import (
    Attachment,
    Channel,
    Chunk,
    DataEnd,
    Footer,
    Header,
    Message,
    Metadata,
    MetadataIndex,
    Statistics,
)
from mcap.stream_reader import StreamReader, breakup_chunk

from gtm_adaptive import paths
from gtm_adaptive.flightdata import AXES, CHANNELS, STEP_CHANNELS, TUNER_FIELDS, FlightData
from gtm_adaptive.flightlog.format import (
    EVENTS_TOPIC,
    FLIGHT_RECORD,
    MAGIC,
    NONFINITE_SUFFIX,
    PROFILE,
    SCENARIO_MEDIA_TYPE,
    SCENARIO_RECORD,
    STEP_ENCODING,
    TUNER_PREFIX,
    FlightLogError,
    get_json,
    null_paths,
    path_text,
)
from gtm_adaptive.flightlog.wire import DoubleLayout

try:
    import orjson

    _loads = orjson.loads
    _JSONError: tuple[type[Exception], ...] = (orjson.JSONDecodeError, ValueError, TypeError)
except ImportError:  # pragma: no cover - depends on the environment
    _loads = json.loads
    _JSONError = (ValueError, TypeError, RecursionError)

MAX_CHUNK_BYTES = 512 * 1024 * 1024
"""Largest uncompressed chunk the reader accepts (the writer's chunks are far smaller)."""
MAX_EXPANSION = 32
"""The chunks of a file may decompress to at most this many times the file's size in all (the
writer's zstd chunks expand about 4 to 5 times), or :data:`MIN_DECOMPRESSED_BYTES`, whichever
is larger: a small crafted file cannot make the reader hold gigabytes."""
MIN_DECOMPRESSED_BYTES = 32 * 1024 * 1024

_FOOTER_SIZE = 1 + 8 + 8 + 8 + 4
_STEP_TOPICS = tuple(spec.topic for spec in CHANNELS)
_NUMBER_TYPES = {float, int, type(None)}

__all__ = ["FlightLogError", "Recording", "read_flight"]


@dataclass
class Recording:
    """A flight read back from its log.

    Attributes
    ----------
    path : Path
        The file.
    data : FlightData
        The per-step channels, ``data.n`` complete rows (also ``data.windows``, ``data.events``).
    windows : dict
        Per tuned axis, the tuner windows as dicts (``t_s`` and :data:`TUNER_FIELDS`).
    events : list
        ``(t_s, kind, detail)`` in time order.
    metadata : dict
        Every metadata record, name -> {key: value} (strings).
    scenario_resolved : dict
        The scenario as the flight resolved it.
    scenario_name, scenario_text, scenario_filename : str
        Its name, the attached scenario file's text and name.
    tuned_axes : list of str
    target_pm_deg : float or None
    status : dict or None
        How the flight ended; None when the file was not finalised.
    steps_expected : int or None
        How many steps the log itself says it holds (the flight's status, else the file's
        statistics); None when it says nothing.
    truncated : bool
        Only part of the flight could be read: the file ends early (no footer), a record is
        damaged, or fewer steps were read than the log claims.
    warnings : list of str
    """

    path: Path
    data: FlightData
    windows: dict[str, list[dict[str, float]]] = field(default_factory=dict)
    events: list[tuple[float, str, dict]] = field(default_factory=list)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    scenario_resolved: dict = field(default_factory=dict)
    scenario_name: str = ""
    scenario_text: str = ""
    scenario_filename: str = ""
    tuned_axes: list[str] = field(default_factory=list)
    target_pm_deg: float | None = None
    status: dict | None = None
    steps_expected: int | None = None
    truncated: bool = False
    warnings: list[str] = field(default_factory=list)

    @property
    def versions(self) -> dict[str, str]:
        return self.metadata.get("versions", {})

    def to_arrow(self, topic: str):
        """One channel of the flight as a ``pyarrow.Table``
        (:func:`gtm_adaptive.flightdata.to_arrow`)."""
        return self.data.to_arrow(topic)

    def to_pandas(self, topic: str):
        """One channel as a ``pandas.DataFrame`` indexed by simulation time ``t_s``:
        ``read_flight(path).to_pandas("/aircraft")``."""
        return self.data.to_pandas(topic)

    def to_polars(self, topic: str):
        """One channel as a ``polars.DataFrame``."""
        return self.data.to_polars(topic)


# -- reading the records ---------------------------------------------------------------------

class _Bounded:
    """A read-only view of ``size`` bytes of a file from its current position: a read never
    asks for more than is left (a damaged length cannot make the reader allocate more)."""

    def __init__(self, fh, size: int) -> None:
        self._fh = fh
        self._left = max(0, size)

    def read(self, n: int = -1) -> bytes:
        if n is None or n < 0 or n > self._left:
            n = self._left
        data = self._fh.read(n)
        self._left -= len(data)
        return data


@dataclass
class _Scan:
    """What a pass over the records found."""

    budget: int = 0  # bytes the chunks may still decompress to
    over_budget: list[int] = field(default_factory=list)  # sizes of the chunks skipped for it

    header: Header | None = None
    channels: dict[int, Channel] = field(default_factory=dict)
    messages: dict[int, list[tuple[int, int, bytes]]] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    attachments: list[Attachment] = field(default_factory=list)
    statistics: Statistics | None = None
    footer: bool = False
    ended: bool = False  # the file ends before its footer
    damage: list[str] = field(default_factory=list)
    conflicts: set[int] = field(default_factory=set)


def _chunk_records(chunk: Chunk) -> list:
    """The records of a chunk, after checks that keep a damaged one from costing memory."""
    if chunk.compression not in ("zstd", "lz4", ""):
        raise ValueError(f"unknown chunk compression {chunk.compression[:20]!r}")
    if chunk.uncompressed_size > MAX_CHUNK_BYTES:
        raise ValueError(f"a chunk claims {chunk.uncompressed_size} bytes uncompressed")
    if chunk.compression == "zstd":
        try:
            declared = zstandard.frame_content_size(chunk.data)
        except zstandard.ZstdError as exc:
            raise ValueError(f"the chunk's zstd frame is damaged ({exc})") from None
        if declared > MAX_CHUNK_BYTES or (declared >= 0 and declared != chunk.uncompressed_size):
            raise ValueError("the chunk's zstd frame does not match its size")
    return breakup_chunk(chunk, validate_crc=True)


def _take(scan: _Scan, rec: object) -> None:
    if isinstance(rec, Message):
        scan.messages.setdefault(rec.channel_id, []).append(
            (rec.sequence, rec.log_time, rec.data))
    elif isinstance(rec, Channel):
        old = scan.channels.get(rec.id)
        if old is None:
            scan.channels[rec.id] = rec
        elif old.topic != rec.topic:
            scan.conflicts.add(rec.id)
    elif isinstance(rec, Metadata):
        scan.metadata.setdefault(rec.name, dict(rec.metadata))
    elif isinstance(rec, Attachment):
        scan.attachments.append(rec)
    elif isinstance(rec, Statistics) and scan.statistics is None:
        scan.statistics = rec


def _scan(fh, size: int, path: Path) -> _Scan:
    scan = _Scan(budget=max(MIN_DECOMPRESSED_BYTES, MAX_EXPANSION * size))
    reader = StreamReader(_Bounded(fh, size), validate_crcs=True, emit_chunks=True,
                          record_size_limit=size)
    records = reader.records
    try:
        for rec in records:
            if scan.header is None:
                if not isinstance(rec, Header):
                    raise FlightLogError(f"{path} is not a valid MCAP file (it does not start "
                                         "with a header record)")
                scan.header = rec
                if rec.profile != PROFILE:
                    raise FlightLogError(
                        f"{path} was not written by gtm-adaptive (MCAP profile "
                        f"{rec.profile[:40]!r}, library {rec.library[:40]!r}; expected profile "
                        f"{PROFILE!r})")
                continue
            if isinstance(rec, Chunk):
                if rec.uncompressed_size > scan.budget:
                    scan.over_budget.append(rec.uncompressed_size)
                    continue
                scan.budget -= rec.uncompressed_size
                try:
                    chunk = _chunk_records(rec)
                except Exception as exc:  # noqa: BLE001 - a damaged chunk is skipped
                    scan.damage.append(f"a damaged chunk was skipped ({_what(exc)})")
                    continue
                for r in chunk:
                    _take(scan, r)
            elif isinstance(rec, Footer):
                scan.footer = True
            elif not isinstance(rec, (DataEnd, Header)):
                _take(scan, rec)
    except FlightLogError:
        raise
    except Exception as exc:  # noqa: BLE001 - any damaged record ends the readable part
        if scan.header is None:
            raise FlightLogError(f"{path} is not a readable MCAP file ({_what(exc)})") from None
        if scan.footer:
            pass  # past the footer: every record was read
        elif type(exc).__name__ == "EndOfFile":
            scan.ended = True
        else:
            scan.damage.append(f"the file is damaged from some point on ({_what(exc)}); read "
                               "up to there")
    if scan.header is None:
        raise FlightLogError(f"{path} is not a readable MCAP file (no header)")
    if scan.over_budget:
        n = len(scan.over_budget)
        scan.damage.append(f"{n} chunk{'s' if n > 1 else ''} ({sum(scan.over_budget)} bytes "
                           f"uncompressed) {'were' if n > 1 else 'was'} skipped: the file's "
                           f"chunks would decompress to more than {MAX_EXPANSION} times its size "
                           f"({size} bytes)")
    if not scan.footer:
        scan.ended = True
    return scan


def _what(exc: BaseException) -> str:
    text = str(exc)
    return type(exc).__name__ + (f": {text[:200]}" if text else "")


def _summary(fh, size: int) -> _Scan | None:
    """The summary section, found from the footer at the end of the file: statistics, channels
    and the metadata records it indexes (None when it cannot be read)."""
    try:
        if size < len(MAGIC) * 2 + _FOOTER_SIZE:
            return None
        fh.seek(size - len(MAGIC) - _FOOTER_SIZE)
        tail = fh.read(_FOOTER_SIZE + len(MAGIC))
        if tail[-len(MAGIC):] != MAGIC or tail[0] != 0x02:
            return None
        footer_at = size - len(MAGIC) - _FOOTER_SIZE
        start = int.from_bytes(tail[9:17], "little")
        if not 0 < start < footer_at:
            return None
        fh.seek(start)
        scan = _Scan()
        indexes: list[MetadataIndex] = []
        reader = StreamReader(_Bounded(fh, footer_at - start), skip_magic=True,
                              emit_chunks=True, record_size_limit=footer_at - start)
        for rec in reader.records:
            if isinstance(rec, MetadataIndex):
                indexes.append(rec)
            elif isinstance(rec, (Statistics, Channel)):
                _take(scan, rec)
        for index in indexes:
            if index.name != FLIGHT_RECORD or not 0 < index.offset < size:
                continue
            fh.seek(index.offset)
            one = StreamReader(_Bounded(fh, min(index.length, size - index.offset)),
                               skip_magic=True, emit_chunks=True, record_size_limit=size)
            rec = next(iter(one.records), None)
            if isinstance(rec, Metadata) and rec.name == FLIGHT_RECORD:
                _take(scan, rec)
        return scan
    except Exception:  # noqa: BLE001 - a summary that cannot be read tells nothing
        return None


# -- checking the content --------------------------------------------------------------------

def _open_log(path: Path) -> tuple[object, int]:
    """The open file and its size; refuses what is not a readable regular file, as every input
    file is refused (:func:`gtm_adaptive.paths.open_regular`), and what is not MCAP."""
    fd, size = paths.open_regular(path, "flight log", FlightLogError,
                                  allowed="a regular file, an MCAP flight log",
                                  shown_as=paths.shown(path))
    fh = os.fdopen(fd, "rb")
    try:
        head = fh.read(len(MAGIC))
    except OSError as exc:
        fh.close()
        raise FlightLogError(f"cannot read flight log {path}: {exc.strerror or exc}") from None
    if head != MAGIC:
        fh.close()
        raise FlightLogError(f"{path} is not an MCAP file (it does not start with the MCAP "
                             "magic bytes)")
    fh.seek(0)
    return fh, size


def _bad(path: Path, what: str) -> FlightLogError:
    return FlightLogError(f"{path} is not a valid flight log: {what}")


def _json_object(path: Path, raw: bytes, where: str) -> dict:
    try:
        d = _loads(raw)
    except _JSONError as exc:
        raise _bad(path, f"{where} is not JSON ({str(exc)[:80]})") from None
    if not isinstance(d, dict):
        raise _bad(path, f"{where} is not a JSON object")
    return d


def _number(path: Path, value: object, where: str, *, null: bool = True) -> float:
    if value is None and null:
        return math.nan
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _bad(path, f"{where} is {str(value)[:40]!r}, not a number")
    try:
        return float(value)
    except OverflowError:
        raise _bad(path, f"{where} is a number beyond the range of a double") from None


def _protobuf_rows(path: Path, fields: tuple[str, ...], raws: list[bytes], where) -> np.ndarray:
    """The rows ``(t_s, *fields)`` of protobuf messages in the layout of
    :mod:`gtm_adaptive.flightlog.wire`; ``where(i)`` names message ``i``."""
    try:
        return DoubleLayout(("t_s", *fields)).decode(raws)
    except ValueError as exc:
        i = int(str(exc).split()[1])
        raise _bad(path, f"{where(i)} is not a message of this channel's layout "
                         f"({str(exc).split(' ', 2)[2]})") from None


def _step_rows(path: Path, topic: str, fields: tuple[str, ...],
               msgs: list[tuple[int, int, bytes]], warnings: list[str],
               encoding: str = "json") -> tuple[np.ndarray, np.ndarray, int]:
    """Sequence numbers and values ``(t_s, *fields)`` of a step channel's messages in step
    order, each step once (JSON null -> NaN); also the number of repeated messages left
    out."""
    msgs = sorted(msgs, key=lambda m: m[0])
    kept: list[tuple[int, int, bytes]] = []
    repeated = 0
    for m in msgs:
        if kept and kept[-1][0] == m[0]:
            if kept[-1][2] != m[2]:
                raise _bad(path, f"step {m[0]} of {topic} is written twice with different "
                                 "values")
            repeated += 1
            continue
        kept.append(m)
    seqs = np.array([m[0] for m in kept], dtype=np.int64)
    if encoding == STEP_ENCODING:
        vals = _protobuf_rows(path, fields, [m[2] for m in kept],
                              lambda i: f"the message of step {kept[i][0]} on {topic}")
        return seqs, vals, repeated
    keys = ("t_s", *fields)
    rows = []
    for seq, _, raw in kept:
        d = _json_object(path, raw, f"the message of step {seq} on {topic}")
        try:
            rows.append([d[k] for k in keys])
        except KeyError as exc:
            raise _bad(path, f"the message of step {seq} on {topic} has no {exc.args[0]!r}") \
                from None
    types = set(map(type, itertools.chain.from_iterable(rows)))
    if not types <= _NUMBER_TYPES or any(r[0] is None for r in rows):
        for (seq, _, _), row in zip(kept, rows):
            for k, v in zip(keys, row):
                _number(path, v, f"{k} of step {seq} on {topic}", null=k != "t_s")
    try:
        vals = np.array(rows, dtype=np.float64).reshape(len(rows), len(keys))
    except OverflowError:
        raise _bad(path, f"a value on {topic} is beyond the range of a double") from None
    return seqs, vals, repeated


def _status(path: Path, record: Mapping[str, str]) -> dict:
    """The flight's status from its record (the ``status_json`` key, else the text fields)."""
    if "status_json" in record:
        try:
            st = get_json(record, "status_json", "{}")
        except ValueError as exc:
            raise _bad(path, f"the flight status record: {exc}") from None
        if not isinstance(st, dict):
            raise _bad(path, "the flight status record is not a JSON object")
    else:
        st = dict(record)
    out = dict(st)
    if not isinstance(out.get("status", ""), str) or not isinstance(out.get("reason", ""), str):
        raise _bad(path, "the flight status record has a status or reason that is not text")
    if "t_end_s" in out and out["t_end_s"] is not None:
        try:
            out["t_end_s"] = float(out["t_end_s"])
        except (TypeError, ValueError, OverflowError):
            raise _bad(path, "the flight status record's t_end_s is not a number") from None
    if "steps" in out:
        steps = out["steps"]
        try:
            ok = not isinstance(steps, bool) and int(steps) == float(steps) and int(steps) >= 0
        except (TypeError, ValueError, OverflowError):
            ok = False
        if not ok:
            raise _bad(path, "the flight status record's steps is not a whole number >= 0")
        out["steps"] = int(steps)
    return out


def _scenario(path: Path, sc: Mapping[str, str], warnings: list[str]
              ) -> tuple[dict, list[str], float | None]:
    try:
        resolved = get_json(sc, "resolved_json", "{}")
        tuned = json.loads(sc.get("tuned_axes", "[]"))
        target = get_json(sc, "target_pm_deg", "null")
    except (ValueError, RecursionError) as exc:
        raise _bad(path, f"the scenario metadata: {str(exc)[:120]}") from None
    if not isinstance(resolved, dict):
        raise _bad(path, "the recorded scenario (resolved_json) is not a JSON object")
    if (not isinstance(tuned, list) or not all(isinstance(a, str) and a in AXES for a in tuned)
            or len(set(tuned)) != len(tuned)):
        raise _bad(path, f"the tuned axes {str(tuned)[:40]} are not a list of distinct axes "
                         f"among {', '.join(AXES)}")
    if target is not None:
        target = _number(path, target, "the phase-margin target", null=False)
    if "resolved_json" + NONFINITE_SUFFIX not in sc:
        nulls = null_paths(resolved)
        if nulls:
            # written before the number rules kept non-finite values: every null was one
            for p in nulls:
                node = resolved
                for part in p[:-1]:
                    node = node[part]
                node[p[-1]] = math.inf
            warnings.append(f"{path}: the recorded scenario holds null at "
                            f"{', '.join(path_text(p) for p in nulls[:5])}: a non-finite value "
                            "as logs of earlier versions wrote it; read as inf")
    return resolved, tuned, target


def read_flight(path: str | Path) -> Recording:
    """Read a flight log.

    Raises
    ------
    FlightLogError
        The file is missing, is not MCAP, was not written by gtm-adaptive, or does not follow
        the flight log's format.
    """
    path = Path(path)
    fh, size = _open_log(path)
    warnings: list[str] = []
    try:
        with fh:
            scan = _scan(fh, size, path)
            summary = _summary(fh, size) if (scan.damage or not scan.footer) else None
    except OSError as exc:
        raise FlightLogError(f"cannot read flight log {path}: {exc.strerror or exc}") from None
    if summary is not None:
        for cid, ch in summary.channels.items():
            scan.channels.setdefault(cid, ch)
        if scan.statistics is None:
            scan.statistics = summary.statistics
        for name, rec in summary.metadata.items():
            scan.metadata.setdefault(name, rec)
    for w in scan.damage:
        warnings.append(f"{path}: {w}")
    if scan.ended:
        warnings.append(f"{path}: the file was not finalised (it ends without its footer: the "
                        "flight was killed or is still running); read up to its last whole "
                        "chunk")
    if scan.conflicts:
        warnings.append(f"{path}: channel ids {sorted(scan.conflicts)[:5]} are defined twice "
                        "with different topics; kept their first definition")
    meta = scan.metadata
    if SCENARIO_RECORD not in meta:
        raise FlightLogError(f"{path} has the gtm-adaptive profile but no scenario metadata; "
                             "it is not a flight log of this package")
    resolved, tuned, target = _scenario(path, meta[SCENARIO_RECORD], warnings)

    # channels by topic
    by_topic: dict[str, int] = {}
    for cid, ch in sorted(scan.channels.items()):
        if ch.topic in by_topic and (ch.topic in _STEP_TOPICS or ch.topic == EVENTS_TOPIC
                                     or ch.topic.startswith(TUNER_PREFIX)):
            raise _bad(path, f"two channels ({by_topic[ch.topic]} and {cid}) carry {ch.topic}")
        by_topic.setdefault(ch.topic, cid)
    unknown = sorted(set(scan.messages) - set(scan.channels))
    if unknown:
        n_lost = sum(len(scan.messages[c]) for c in unknown)
        warnings.append(f"{path}: {n_lost} messages on channels that are not defined "
                        f"({unknown[:5]}) were left out")

    # step channels (every flight's, and the optional ones the log has): rows by sequence, cut
    # to the steps every channel has from step 0 on
    present = tuple(spec for spec in CHANNELS
                    if spec in STEP_CHANNELS or spec.topic in by_topic)
    seqs_vals = {}
    read_counts = {}
    repeated = 0
    for spec in present:
        cid = by_topic.get(spec.topic)
        msgs = scan.messages.get(cid, []) if cid is not None else []
        read_counts[spec.topic] = len(msgs)
        encoding = scan.channels[cid].message_encoding if cid is not None else "json"
        seqs, vals, rep = _step_rows(path, spec.topic, spec.fields, msgs, warnings, encoding)
        seqs_vals[spec.topic] = (seqs, vals)
        repeated = max(repeated, rep)
    counts = {topic: len(s) for topic, (s, _) in seqs_vals.items()}
    n = min(counts.values()) if counts else 0
    for seqs, _ in seqs_vals.values():
        bad = np.flatnonzero(seqs[:n] != np.arange(n))
        if bad.size:
            n = int(bad[0])
    if repeated:
        warnings.append(f"{path}: {repeated} steps were written twice (by an earlier version's "
                        "writer); each is kept once")
    if any(c > n for c in counts.values()):
        gaps = []
        for topic, (seqs, _) in seqs_vals.items():
            if len(seqs) > n:
                gaps.append(f"{topic} {len(seqs)} steps" + (
                    f", first missing step {n}" if len(seqs) and (n >= len(seqs)
                                                                  or seqs[n] != n) else ""))
        warnings.append(f"{path}: the step channels do not all hold the same steps from step 0 "
                        f"on ({'; '.join(gaps)}); kept the {n} steps common to all")
    data = FlightData(capacity=n, channels=present)
    data.n = n
    first = True
    for spec in present:
        _, vals = seqs_vals[spec.topic]
        if first:
            data.t[:] = vals[:n, 0]
            first = False
        elif n and not np.array_equal(vals[:n, 0], data.t[:n]):
            warnings.append(f"{path}: channel {spec.topic} has times that differ from "
                            f"{STEP_CHANNELS[0].topic}")
        data.arrays[spec.topic][:] = vals[:n, 1:]

    # tuner windows and events
    windows: dict[str, list[dict[str, float]]] = {}
    events: list[tuple[float, str, dict]] = []
    for topic, cid in by_topic.items():
        msgs = scan.messages.get(cid, [])
        if topic.startswith(TUNER_PREFIX):
            axis = topic[len(TUNER_PREFIX):]
            if axis not in AXES:
                raise _bad(path, f"the tuner channel {topic[:40]!r} is not of an axis among "
                                 f"{', '.join(AXES)}")
            ordered = sorted(msgs, key=lambda m: m[1])
            if scan.channels[cid].message_encoding == STEP_ENCODING:
                vals = _protobuf_rows(path, TUNER_FIELDS, [m[2] for m in ordered],
                                      lambda i, topic=topic: f"tuner window {i} on {topic}")
                rows = [dict(zip(("t_s", *TUNER_FIELDS), map(float, row))) for row in vals]
            else:
                rows = []
                for i, (_, _, raw) in enumerate(ordered):
                    d = _json_object(path, raw, f"tuner window {i} on {topic}")
                    rows.append({k: _number(path, d.get(k),
                                            f"{k} of tuner window {i} on {topic}",
                                            null=k != "t_s") for k in ("t_s", *TUNER_FIELDS)})
            windows[axis] = rows
        elif topic == EVENTS_TOPIC:
            for i, (_, _, raw) in enumerate(msgs):
                d = _json_object(path, raw, f"event {i}")
                t = _number(path, d.get("t_s"), f"the time of event {i}", null=False)
                kind = d.get("kind")
                if not isinstance(kind, str) or not kind:
                    raise _bad(path, f"event {i} (t = {t:g} s) has no kind")
                detail = d.get("detail")
                if detail is None:
                    detail = {}
                if not isinstance(detail, dict):
                    raise _bad(path, f"the detail of event {i} ({kind[:40]}) is not an object")
                if not math.isfinite(t):
                    raise _bad(path, f"event {i} ({kind[:40]}) has no finite time")
                events.append((t, kind, detail))
    events.sort(key=lambda e: e[0])
    for axis in tuned:
        windows.setdefault(axis, [])
    data.windows = {a: [(r["t_s"], {k: r[k] for k in TUNER_FIELDS}) for r in rows]
                    for a, rows in windows.items()}
    data.events = list(events)

    att = next((a for a in scan.attachments if a.media_type == SCENARIO_MEDIA_TYPE), None)
    status = None
    if FLIGHT_RECORD in meta:
        status = _status(path, meta[FLIGHT_RECORD])
    elif scan.footer and not scan.damage:
        warnings.append(f"{path}: no flight status record (the flight did not end normally)")

    # what the log claims against what was read
    truncated = bool(scan.ended or scan.damage)
    expected = status.get("steps") if status is not None else None
    stats = scan.statistics
    if stats is not None:
        for topic in (spec.topic for spec in present):
            cid = by_topic.get(topic)
            claimed = stats.channel_message_counts.get(cid, 0) if cid is not None else 0
            if claimed > read_counts[topic]:
                warnings.append(f"{path}: the file's statistics count {claimed} messages on "
                                f"{topic}; {read_counts[topic]} could be read")
                truncated = True
        if expected is None:
            claimed = [stats.channel_message_counts.get(by_topic.get(spec.topic), 0) - repeated
                       for spec in present]
            expected = max(claimed) if claimed else None
    if expected is not None and n < expected:
        warnings.append(f"{path}: read {n} steps of the {expected} the log says it holds; "
                        f"{expected - n} steps are lost")
        truncated = True
    sc = meta[SCENARIO_RECORD]
    return Recording(
        path=path, data=data, windows=windows, events=events, metadata=meta,
        scenario_resolved=resolved, scenario_name=sc.get("name", ""),
        scenario_text=att.data.decode(errors="replace") if att is not None else "",
        scenario_filename=sc.get("filename", att.name if att is not None else ""),
        tuned_axes=list(tuned), target_pm_deg=target, status=status,
        steps_expected=expected, truncated=truncated, warnings=warnings,
    )
