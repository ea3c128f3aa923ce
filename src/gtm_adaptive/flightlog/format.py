"""The flight log's format: profile, topics, schemas, metadata records and the JSON number rules.

Everything the writer and the reader must agree on lives here, and nothing else: this module
imports no other module of the package's flight log.

File layout
-----------
- Header profile :data:`PROFILE` (the reader refuses files without it).
- One channel per per-step channel of :mod:`gtm_adaptive.flightdata` (``/aircraft``, ``/fcc``,
  ``/adaptive``, ...) and one ``/tuner/<axis>`` per tuned axis, in protobuf (schema encoding
  ``protobuf``, a ``FileDescriptorSet`` of one proto3 message ``gtm_adaptive.<Name>`` of
  doubles): field 1 is ``t_s`` (simulation time, s), fields 2, 3, ... the channel's fields in
  their order, each always written, so that every message of a channel has the same bytes
  (:mod:`gtm_adaptive.flightlog.wire`). A field is only ever added at the end.
- Foxglove's well-known messages, in protobuf: :data:`TF_TOPIC` (``foxglove.FrameTransform``,
  ``world`` -> ``aircraft`` each step, :mod:`gtm_adaptive.flightlog.frames`),
  :data:`SCENE_TOPIC` (``foxglove.SceneUpdate``: the aircraft's shape at the start, again when
  it is damaged), :data:`SURFACES_TOPIC` (``foxglove.SceneUpdate`` at up to 2 Hz, when the
  drawing changed: the ailerons, elevator halves and rudder deflected by their logged positions,
  :mod:`gtm_adaptive.flightlog.surfaces`), :data:`LOG_TOPIC` (``foxglove.Log``: one line per event and per tuner
  window whose gain sits at a bound) and, for a flight not in still air, :data:`AIR_TOPIC`
  (``foxglove.SceneUpdate`` each step: the wind, gust and turbulence as arrows,
  :mod:`gtm_adaptive.flightlog.air`).
- :data:`EVENTS_TOPIC`: the events as JSON (``jsonschema`` schema, ``json`` encoding), each
  with its ``detail``.
- :data:`SCENARIO_TOPIC`: the scenario as one JSON message at simulation time 0 (its name, file,
  tuned axes, phase-margin target, the resolved scenario and the file's text): the
  ``scenario`` record and the attachment as a message, for panels that show messages only
  (Foxglove's Raw Messages). :data:`PM_TARGET_TOPIC`: a tuning flight's phase-margin target
  (JSON ``t_s``, ``target_pm_deg``) at the start and at each tuner window, a line to plot
  beside the windows' estimates.
- Log and publish times are :data:`TIME_RECORD`'s ``base_ns`` (the wall-clock time the flight
  started, ns since the Unix epoch) plus the simulation time; every message carries its
  simulation time itself (``t_s``, or the ``timestamp`` of a Foxglove message, which is its log
  time). Step messages carry the step index as their sequence number.
- Metadata records ``scenario`` (the resolved scenario, its name, file name, the tuned axes and
  the phase-margin target), ``versions`` (package, JSBSim, Python, numpy, mcap, source revision,
  layout version), ``channels`` (fields, units and description of each channel),
  :data:`TIME_RECORD`, :data:`FRAMES_RECORD` (the world frame's origin, with the first rows)
  and, when the flight ends, ``flight`` (its status). The scenario file is attached
  (``application/toml``).

Files of layout version 1 held every channel as JSON, with the simulation time as log time;
the reader reads both.

The JSON number rules
---------------------
- A message value is written with the shortest decimal text that reads back to the same double,
  so a value read back equals the computed one bit for bit.
- JSON has no NaN or infinity. In messages a non-finite value is written as ``null`` and read
  back as NaN.
- In a metadata value holding JSON (key ``K``, e.g. ``resolved_json``), a non-finite number is
  written as ``null`` too, and the key ``K + NONFINITE_SUFFIX`` lists where each one is and what
  it was (``[[path, "inf"], ...]``, a path being the list of keys and indexes). The key is
  written only when there is such a value, so a file of finite values does not have it. Read
  back, every listed ``null`` is the number it was; a ``null`` of a scenario written before this
  rule existed (which wrote every non-finite number as a bare ``null``) is read as ``inf``, the
  only non-finite value its scenario keys took, with a warning.
"""

from __future__ import annotations

import json
import math
import platform
import subprocess
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from gtm_adaptive._version import __version__
from gtm_adaptive.errors import UserError
from gtm_adaptive.flightdata import ATMOSPHERE, STEP_CHANNELS, ChannelSpec, tuner_spec
from gtm_adaptive.flightlog.wire import file_descriptor_set

PROFILE = "gtm-adaptive"
"""Header profile of the files this package writes."""

LIBRARY = f"gtm-adaptive {__version__}"
"""Header library string."""

FORMAT_VERSION = "2"
"""Layout version of the files, in the ``versions`` metadata."""

MAGIC = b"\x89MCAP0\r\n"
"""The MCAP magic bytes a file starts and ends with."""

EVENTS_TOPIC = "/events"
EVENT_KINDS = (
    "damage", "saturation_start", "saturation_end", "departure", "end_of_flight", "interrupted",
)
TUNER_PREFIX = "/tuner/"
TF_TOPIC = "/tf"
SCENE_TOPIC = "/scene"
LOG_TOPIC = "/log"
AIR_TOPIC = "/air"
SURFACES_TOPIC = "/surfaces"
SCENARIO_TOPIC = "/scenario"
PM_TARGET_TOPIC = "/pm_target"
WORLD_FRAME = "world"
AIRCRAFT_FRAME = "aircraft"

STEP_ENCODING = "protobuf"
"""Message (and schema) encoding of the step and tuner channels."""
PROTO_PACKAGE = "gtm_adaptive"

NONFINITE_SUFFIX = "_nonfinite"
"""Suffix of the metadata key listing the non-finite numbers of a JSON metadata value."""

SCENARIO_RECORD = "scenario"
VERSIONS_RECORD = "versions"
CHANNELS_RECORD = "channels"
FLIGHT_RECORD = "flight"
TIME_RECORD = "time"
FRAMES_RECORD = "frames"
SCENARIO_MEDIA_TYPE = "application/toml"

_UNIT_SUFFIXES = (
    ("_rad_s2", "rad/s^2"), ("_rad_s", "rad/s"), ("_rad", "rad"), ("_deg", "deg"),
    ("_norm", "1 (normalised)"), ("_fps", "ft/s"), ("_ft", "ft"), ("_s", "s"),
)


class FlightLogError(UserError):
    """A flight log that cannot be written or read; the message names the file and the reason."""


# -- schemas -------------------------------------------------------------------------------------

def unit_of(field: str) -> str:
    """Unit of a field, from its name's suffix (``"1"`` for dimensionless fields)."""
    for suffix, unit in _UNIT_SUFFIXES:
        if field.endswith(suffix):
            return unit
    return "1"


def message_name(topic: str) -> str:
    """The protobuf message of a step or tuner channel: ``Aircraft`` for ``/aircraft``,
    ``TunerWindow`` for every ``/tuner/<axis>``."""
    if topic.startswith(TUNER_PREFIX):
        return "TunerWindow"
    return "".join(part[:1].upper() + part[1:] for part in topic.strip("/").split("/"))


def message_fields(spec: ChannelSpec) -> tuple[str, ...]:
    """The fields of a channel's protobuf message, numbered from 1: ``t_s``, then the
    channel's."""
    return ("t_s", *spec.fields)


def proto_schema(spec: ChannelSpec) -> tuple[str, bytes]:
    """Name and ``FileDescriptorSet`` of a step or tuner channel's protobuf schema."""
    name = message_name(spec.topic)
    return (f"{PROTO_PACKAGE}.{name}",
            file_descriptor_set(PROTO_PACKAGE, name, message_fields(spec)))


SCENARIO_SCHEMA = json.dumps({
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": SCENARIO_TOPIC,
    "description": "The scenario flown: name, file, tuned axes, phase-margin target, the "
                   "resolved scenario and the scenario file's text",
    "type": "object",
    "properties": {
        "name": {"type": "string"}, "filename": {"type": "string"},
        "tuned_axes": {"type": "array", "items": {"type": "string"}},
        "target_pm_deg": {"type": ["number", "null"], "description": "deg"},
        "resolved": {"type": "object"}, "text": {"type": "string"},
    },
    "required": ["name", "filename", "tuned_axes", "target_pm_deg", "resolved", "text"],
}).encode()

PM_TARGET_SCHEMA = json.dumps({
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": PM_TARGET_TOPIC,
    "description": "The tuner's phase-margin target, at the start and at each tuner window",
    "type": "object",
    "properties": {
        "t_s": {"type": "number", "description": "simulation time, s"},
        "target_pm_deg": {"type": "number", "description": "deg"},
    },
    "required": ["t_s", "target_pm_deg"],
}).encode()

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


def check_axis(axis: str, tuned: Sequence[str] | Mapping[str, object]) -> None:
    """Refuse a tuner window of an axis the log has no channel for (``ValueError``)."""
    if axis not in tuned:
        raise ValueError(f"axis {axis!r} is not a tuned axis of this log "
                         f"(tuned: {', '.join(tuned) or 'none'})")


def check_kind(kind: str) -> None:
    """Refuse an event kind the schema does not list (``ValueError``)."""
    if kind not in EVENT_KINDS:
        raise ValueError(f"unknown event kind {kind!r}; allowed: {', '.join(EVENT_KINDS)}")


def log_time_ns(t_s: float, base_ns: int = 0) -> int:
    """MCAP log time of simulation time ``t_s``: ``base_ns`` plus the simulation time in
    nanoseconds (negative or NaN times count as 0)."""
    t = float(t_s)
    return base_ns + (round(t * 1e9) if math.isfinite(t) and t > 0 else 0)


def time_metadata(base_ns: int) -> dict[str, str]:
    """The :data:`TIME_RECORD` record: the log time of simulation time 0."""
    import datetime as _dt

    utc = _dt.datetime.fromtimestamp(base_ns / 1e9, tz=_dt.UTC)
    return {"base_ns": str(base_ns), "base_utc": utc.isoformat(timespec="milliseconds"),
            "log_time": "base_ns + simulation time (ns); each message holds its simulation time"}


# -- the JSON number rules -------------------------------------------------------------------

def plain(value: object) -> object:
    """A JSON-safe copy: numpy scalars to Python, non-finite floats to None, others to text."""
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    return str(value)


def json_bytes(obj: object) -> bytes:
    """Standard JSON (no NaN literal) of a small object, compact (event messages)."""
    return json.dumps(plain(obj), allow_nan=False, separators=(",", ":")).encode()


def _nonfinite_text(v: float) -> str:
    return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")


def _find_nonfinite(value: object, path: list, out: list) -> None:
    if isinstance(value, Mapping):
        for k, v in value.items():
            _find_nonfinite(v, [*path, str(k)], out)
    elif isinstance(value, (list, tuple, np.ndarray)):
        for i, v in enumerate(value):
            _find_nonfinite(v, [*path, i], out)
    else:
        if isinstance(value, np.generic):
            value = value.item()
        if isinstance(value, float) and not math.isfinite(value):
            out.append([path, _nonfinite_text(value)])


def put_json(record: dict[str, str], key: str, obj: object) -> None:
    """Store ``obj`` as JSON under ``key`` of a metadata record, by the JSON number rules."""
    record[key] = json.dumps(plain(obj), allow_nan=False)
    found: list = []
    _find_nonfinite(obj, [], found)
    if found:
        record[key + NONFINITE_SUFFIX] = json.dumps(found)


_NONFINITE = {"inf": math.inf, "-inf": -math.inf, "nan": math.nan}


def get_json(record: Mapping[str, str], key: str, default: str) -> object:
    """The value stored by :func:`put_json` (``default`` is the JSON text when the key is absent).

    Raises
    ------
    ValueError
        The text is not JSON, or the list of non-finite values does not fit it.
    """
    try:
        obj = json.loads(record.get(key, default))
    except (json.JSONDecodeError, RecursionError) as exc:
        raise ValueError(f"{key} is not valid JSON ({exc})") from None
    listed = record.get(key + NONFINITE_SUFFIX)
    if listed is None:
        return obj
    try:
        items = json.loads(listed)
    except (json.JSONDecodeError, RecursionError) as exc:
        raise ValueError(f"{key}{NONFINITE_SUFFIX} is not valid JSON ({exc})") from None
    if not isinstance(items, list):
        raise ValueError(f"{key}{NONFINITE_SUFFIX} is not a list")  # noqa: TRY004 - bad content
    for item in items:
        if (not isinstance(item, list) or len(item) != 2 or not isinstance(item[0], list)
                or item[1] not in _NONFINITE or not item[0]):
            raise ValueError(f"{key}{NONFINITE_SUFFIX}: {str(item)[:60]} is not "
                             "[path, \"inf\" | \"-inf\" | \"nan\"]")
        path, text = item
        node = obj
        try:
            for part in path[:-1]:
                node = node[part]
            if node[path[-1]] is not None:
                raise ValueError
            node[path[-1]] = _NONFINITE[text]
        except (KeyError, IndexError, TypeError, ValueError):
            raise ValueError(f"{key}{NONFINITE_SUFFIX}: {str(path)[:60]} is not a null of "
                             f"{key}") from None
    return obj


def null_paths(value: object, path: tuple = ()) -> list[tuple]:
    """Where ``value`` (plain JSON data) holds ``null``."""
    if value is None:
        return [path]
    out: list[tuple] = []
    if isinstance(value, dict):
        for k, v in value.items():
            out.extend(null_paths(v, (*path, k)))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out.extend(null_paths(v, (*path, i)))
    return out


def path_text(path: Sequence) -> str:
    """A data path as a dotted key (``commands.q[0].start_s``)."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


# -- metadata records --------------------------------------------------------------------------

def _package_version(name: str) -> str:
    from importlib import metadata  # only when a log starts (tens of ms to import)

    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "unknown"


def source_revision() -> tuple[str, str]:
    """Git revision of the package's source tree and whether it has uncommitted changes.

    Returns ``("unknown", "unknown")`` when the source is not a git checkout or git is missing.
    """
    src = Path(__file__).resolve().parent.parent
    try:  # one git process: the commit from the status's header, a change from any other line
        status = subprocess.run(
            ["git", "-C", str(src), "status", "--porcelain=v2", "--branch",
             "--untracked-files=no", "--", "."],
            capture_output=True, text=True, timeout=5, check=False)
    except (OSError, subprocess.SubprocessError):
        return "unknown", "unknown"
    if status.returncode != 0:
        return "unknown", "unknown"
    lines = status.stdout.splitlines()
    rev = next((line.split()[2] for line in lines
                if line.startswith("# branch.oid ") and len(line.split()) == 3), "")
    if not rev or rev == "(initial)":  # no commit yet
        return "unknown", "unknown"
    return rev, str(any(not line.startswith("#") for line in lines)).lower()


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


def channels_metadata(tuned_axes: Sequence[str],
                      channels: Sequence[ChannelSpec] = STEP_CHANNELS,
                      pm_target: bool = False) -> dict[str, str]:
    """The ``channels`` metadata record: per topic, its fields, units and description (JSON);
    ``channels`` are the flight's step channels; ``pm_target``: the log has
    :data:`PM_TARGET_TOPIC`."""
    specs = [*channels, *(tuner_spec(a) for a in tuned_axes)]
    out = {
        s.topic: json.dumps({"description": s.description, "fields": list(s.fields),
                             "units": {f: unit_of(f) for f in s.fields}})
        for s in specs
    }
    out[EVENTS_TOPIC] = json.dumps({"description": "Flight events", "kinds": list(EVENT_KINDS)})
    out[TF_TOPIC] = json.dumps({"description": f"foxglove.FrameTransform {WORLD_FRAME} -> "
                                f"{AIRCRAFT_FRAME} each step: {WORLD_FRAME} east, north, up (m) "
                                "from the first step, aircraft forward, left, up"})
    out[SCENE_TOPIC] = json.dumps({"description": "foxglove.SceneUpdate: the aircraft's shape "
                                   f"in {AIRCRAFT_FRAME}, at the start and when damaged"})
    out[SURFACES_TOPIC] = json.dumps({"description": "foxglove.SceneUpdate at up to 2 Hz, "
                                      "when the drawing changed: the ailerons, elevator "
                                      "halves and rudder of the aircraft's shape in "
                                      f"{AIRCRAFT_FRAME}, deflected by their positions in "
                                      "/aircraft"})
    out[SCENARIO_TOPIC] = json.dumps({"description": "the scenario flown, one JSON message at "
                                      "the start"})
    if pm_target:
        out[PM_TARGET_TOPIC] = json.dumps({"description": "the tuner's phase-margin target "
                                           "(deg) at the start and at each tuner window",
                                           "fields": ["t_s", "target_pm_deg"],
                                           "units": {"t_s": "s", "target_pm_deg": "deg"}})
    out[LOG_TOPIC] = json.dumps({"description": "foxglove.Log: the events, and the tuner "
                                 "windows whose gain sits at a bound"})
    if ATMOSPHERE in channels:
        out[AIR_TOPIC] = json.dumps({"description": "foxglove.SceneUpdate each step: the wind, "
                                     "gust and turbulence velocities as arrows above the "
                                     f"aircraft in {WORLD_FRAME}, as long as they are fast"})
    return out


def scenario_metadata(*, scenario_resolved: Mapping[str, object], scenario_name: str,
                      scenario_filename: str, tuned_axes: Sequence[str],
                      target_pm_deg: float | None) -> dict[str, str]:
    """The ``scenario`` metadata record."""
    rec = {"name": str(scenario_name)}
    put_json(rec, "resolved_json", scenario_resolved)
    rec["filename"] = str(scenario_filename)
    rec["tuned_axes"] = json.dumps(list(tuned_axes))
    put_json(rec, "target_pm_deg", target_pm_deg)
    return _ordered(rec, ("name", "resolved_json", "resolved_json" + NONFINITE_SUFFIX,
                          "filename", "tuned_axes", "target_pm_deg",
                          "target_pm_deg" + NONFINITE_SUFFIX))


def frames_metadata(lat_rad: float, lon_rad: float, altitude_m: float) -> dict[str, str]:
    """The :data:`FRAMES_RECORD` record: the origin of the world frame (the first step)."""
    return {"world": "east, north, up (m), tangent to WGS-84 at the origin",
            "aircraft": "forward, left, up (m), at the centre of gravity",
            "origin_latitude_rad": repr(float(lat_rad)),
            "origin_longitude_rad": repr(float(lon_rad)),
            "origin_altitude_m": repr(float(altitude_m))}


def flight_metadata(status: Mapping[str, object]) -> dict[str, str]:
    """The ``flight`` metadata record: every status field as text, and the status as JSON."""
    st = plain(dict(status))
    rec = {str(k): ("" if v is None else str(v)) for k, v in st.items()}
    put_json(rec, "status_json", dict(status))
    return rec


def _ordered(rec: dict[str, str], order: Sequence[str]) -> dict[str, str]:
    return {k: rec[k] for k in order if k in rec}
