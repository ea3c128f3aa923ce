"""Reader of the MCAP flight logs written by :class:`~gtm_adaptive.flightlog.sink.McapSink`.

The file is read front to back without its summary (MCAP's stream reading), so a file cut short
by a hard kill still gives every whole chunk; the step channels are then cut to the steps they
all have.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from mcap.exceptions import EndOfFile
from mcap.records import Attachment, Channel, Footer, Header, Message, Metadata
from mcap.stream_reader import StreamReader

from gtm_adaptive.flightdata import STEP_CHANNELS, TUNER_FIELDS, FlightData
from gtm_adaptive.flightlog.format import EVENTS_TOPIC, PROFILE, FlightLogError

try:
    import orjson

    _loads = orjson.loads
except ImportError:  # pragma: no cover - depends on the environment
    _loads = json.loads

MCAP_MAGIC = b"\x89MCAP0\r\n"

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
    truncated : bool
        The file ends early (no footer, or a damaged record): only whole chunks were read.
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
    truncated: bool = False
    warnings: list[str] = field(default_factory=list)

    @property
    def versions(self) -> dict[str, str]:
        return self.metadata.get("versions", {})


def _check_file(path: Path) -> None:
    if not path.exists():
        raise FlightLogError(f"flight log {path} does not exist")
    if path.is_dir():
        raise FlightLogError(f"flight log {path} is a directory, not an MCAP file")
    try:
        with open(path, "rb") as fh:
            head = fh.read(len(MCAP_MAGIC))
    except OSError as exc:
        raise FlightLogError(f"cannot read flight log {path}: {exc.strerror or exc}") from None
    if head != MCAP_MAGIC:
        raise FlightLogError(f"{path} is not an MCAP file (it does not start with the MCAP "
                             "magic bytes)")


def _rows(msgs: list[tuple[int, bytes]], names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Sequence numbers and values ``(t_s, *names)`` of a channel's messages (null -> NaN)."""
    msgs.sort(key=lambda m: m[0])
    keys = ("t_s", *names)
    rows = []
    for _, raw in msgs:
        d = _loads(raw)
        rows.append([d.get(k) for k in keys])
    vals = np.array(rows, dtype=np.float64).reshape(len(rows), len(keys))
    seqs = np.array([m[0] for m in msgs], dtype=np.int64)
    return seqs, vals


def read_flight(path: str | Path) -> Recording:
    """Read a flight log.

    Raises
    ------
    FlightLogError
        The file is missing, is not MCAP, or was not written by gtm-adaptive.
    """
    path = Path(path)
    _check_file(path)
    warnings: list[str] = []
    truncated = False
    header: Header | None = None
    footer_seen = False
    channels: dict[int, Channel] = {}
    per_channel: dict[int, list[tuple[int, bytes]]] = {}
    other: dict[int, list[tuple[int, bytes]]] = {}
    meta: dict[str, dict[str, str]] = {}
    attachments: list[Attachment] = []
    with open(path, "rb") as fh:
        reader = StreamReader(fh, validate_crcs=True)
        try:
            for rec in reader.records:
                if header is None:
                    if not isinstance(rec, Header):
                        raise FlightLogError(f"{path} is not a valid MCAP file (no header)")
                    header = rec
                    if header.profile != PROFILE:
                        raise FlightLogError(
                            f"{path} was not written by gtm-adaptive (MCAP profile "
                            f"{header.profile!r}, library {header.library!r}; expected profile "
                            f"{PROFILE!r})")
                    continue
                if isinstance(rec, Message):
                    if rec.channel_id in per_channel:
                        per_channel[rec.channel_id].append((rec.sequence, rec.data))
                    else:
                        other.setdefault(rec.channel_id, []).append((rec.log_time, rec.data))
                elif isinstance(rec, Channel):
                    channels[rec.id] = rec
                    if rec.topic in {s.topic for s in STEP_CHANNELS}:
                        per_channel.setdefault(rec.id, [])
                elif isinstance(rec, Metadata):
                    meta[rec.name] = dict(rec.metadata)
                elif isinstance(rec, Attachment):
                    attachments.append(rec)
                elif isinstance(rec, Footer):
                    footer_seen = True
        except FlightLogError:
            raise
        except EndOfFile:
            truncated = True
            if header is None:
                raise FlightLogError(f"{path} is not a readable MCAP file (it ends after the "
                                     "magic bytes)") from None
            warnings.append(f"{path}: the file was not finalised (it ends without its footer: "
                            "the flight was killed or is still running); read up to its last "
                            "whole chunk")
        except Exception as exc:  # noqa: BLE001 - any damaged record ends the readable part
            truncated = True
            if header is None:
                raise FlightLogError(f"{path} is not a readable MCAP file ({exc})") from None
            warnings.append(f"{path}: the file is damaged or cut short ({type(exc).__name__}: "
                            f"{exc}); read up to its last whole chunk")
    if header is None:
        raise FlightLogError(f"{path} is not a readable MCAP file (no header)")
    if not footer_seen and not truncated:
        truncated = True
        warnings.append(f"{path}: the file was not finalised (no footer); read up to its last "
                        "whole chunk")
    if "scenario" not in meta:
        raise FlightLogError(f"{path} has the gtm-adaptive profile but no scenario metadata; "
                             "it is not a flight log of this package")

    # step channels: rows by sequence, cut to the steps every channel has
    by_topic = {ch.topic: cid for cid, ch in channels.items()}
    seqs_vals = {}
    for spec in STEP_CHANNELS:
        cid = by_topic.get(spec.topic)
        msgs = per_channel.get(cid, []) if cid is not None else []
        seqs_vals[spec.topic] = _rows(msgs, spec.fields)
    counts = {topic: len(s) for topic, (s, _) in seqs_vals.items()}
    n = min(counts.values()) if counts else 0
    for seqs, _ in seqs_vals.values():
        bad = np.flatnonzero(seqs[:n] != np.arange(n))
        if bad.size:
            n = int(bad[0])
    if len(set(counts.values())) > 1 or any(c > n for c in counts.values()):
        warnings.append(f"{path}: the channels hold different numbers of steps "
                        f"({', '.join(f'{t} {c}' for t, c in counts.items())}); kept the "
                        f"{n} steps common to all")
    data = FlightData(capacity=n)
    data.n = n
    first = True
    for spec in STEP_CHANNELS:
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
    for cid, msgs in other.items():
        ch = channels.get(cid)
        if ch is None:
            continue
        if ch.topic.startswith("/tuner/"):
            axis = ch.topic.split("/", 2)[2]
            rows = []
            for _, raw in sorted(msgs, key=lambda m: m[0]):
                d = _loads(raw)
                rows.append({k: (math.nan if d.get(k) is None else float(d[k]))
                             for k in ("t_s", *TUNER_FIELDS)})
            windows[axis] = rows
        elif ch.topic == EVENTS_TOPIC:
            for _, raw in msgs:
                d = _loads(raw)
                events.append((float(d["t_s"]), str(d["kind"]), dict(d.get("detail") or {})))
    events.sort(key=lambda e: e[0])
    data.windows = {a: [(r["t_s"], {k: r[k] for k in TUNER_FIELDS}) for r in rows]
                    for a, rows in windows.items()}
    data.events = list(events)

    sc = meta.get("scenario", {})
    try:
        resolved = json.loads(sc.get("resolved_json", "{}"))
        tuned = json.loads(sc.get("tuned_axes", "[]"))
        target = json.loads(sc.get("target_pm_deg", "null"))
    except json.JSONDecodeError as exc:
        raise FlightLogError(f"{path}: the scenario metadata is not valid JSON ({exc})") from None
    for axis in tuned:
        windows.setdefault(axis, [])
    att = next((a for a in attachments if a.media_type == "application/toml"), None)
    status = None
    if "flight" in meta:
        fl = meta["flight"]
        try:
            status = json.loads(fl["status_json"]) if "status_json" in fl else dict(fl)
        except json.JSONDecodeError:
            status = dict(fl)
    elif not truncated:
        warnings.append(f"{path}: no flight status record (the flight did not end normally)")
    return Recording(
        path=path, data=data, windows=windows, events=events, metadata=meta,
        scenario_resolved=resolved, scenario_name=sc.get("name", ""),
        scenario_text=att.data.decode(errors="replace") if att is not None else "",
        scenario_filename=sc.get("filename", att.name if att is not None else ""),
        tuned_axes=list(tuned), target_pm_deg=None if target is None else float(target),
        status=status, truncated=truncated, warnings=warnings,
    )
