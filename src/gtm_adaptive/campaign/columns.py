"""The campaign table's columns: names a query takes unquoted, types, units and descriptions.

A row is measured as plain data keyed by JSON path (``fly.rms_error_dps.q``, ``case.started``,
``damage.severity``: :mod:`gtm_adaptive.campaign.measures`). The table names each column by its
path with every ``.``, ``[`` and ``]`` made ``_`` (:func:`column_name`: ``fly_rms_error_dps_q``,
``case_started``, ``damage_severity``), so DuckDB, polars' SQL and ``DataFrame.query`` take the
names as they are::

    SELECT damage_severity, delay_margin_tolerated_delay_s FROM 'results.parquet'
    WHERE case_status = 'ok'

Each field carries, in its Arrow metadata: ``path`` (the JSON path it came from, which the
campaign file's ``[report] metrics`` and the report name), ``unit`` where it has one (read from
the name's suffix: ``_s`` seconds, ``_deg`` degrees, ``_dps`` deg/s, ``_rad_s`` rad/s, ...) and
``description``. Columns of a known shape have a declared type: ``case_started`` is a UTC
timestamp, ``delay_margin_probes`` a list of structs (one a probe flight), ``delay_margin_per_seed``
a list of structs (one a seed), ``delay_margin_bracket_s`` a list of two numbers (null: no bound);
``case_error`` is text even when no case failed. A column with no value in any row of a part is
left out of that part (no column of Arrow's ``null`` type), and comes back as nulls when parts
are gathered with one that has values.
"""

from __future__ import annotations

import datetime as _dt
import functools
import json
import re
from dataclasses import fields

import pyarrow as pa

__all__ = ["column_name", "describe", "field_for", "path_of", "plain_rows", "unit_of"]

_BAD = re.compile(r"[^0-9A-Za-z_]+")


def column_name(path: str) -> str:
    """The table's name of a JSON path: ``.``, ``[`` and ``]`` (and anything else that is not a
    letter, digit or ``_``) as one ``_`` (``delay_margin.bracket_s[1]`` ->
    ``delay_margin_bracket_s_1``); idempotent on a name."""
    return _BAD.sub("_", path).strip("_") or "_"


#: Unit of a path component's suffix, longest first.
SUFFIX_UNITS = (("_rad_s2", "rad/s^2"), ("_rad_s", "rad/s"), ("_per_s", "1/s"),
                ("_dps", "deg/s"), ("_deg", "deg"), ("_rad", "rad"), ("_ft", "ft"),
                ("_mps", "m/s"), ("_fps", "ft/s"), ("_kts", "kt"), ("_hz", "Hz"), ("_s", "s"))
#: Units of paths whose names do not say them.
PATH_UNITS = {"fly.max_uad": "rad/s^2", "case.started": "UTC"}


def unit_of(path: str) -> str | None:
    """The unit of a column: the one its measure declares
    (:attr:`gtm_adaptive.campaign.measure.Measure.columns`), else read from its path (None: a
    count, a ratio, text)."""
    declared = _measure_units(path.partition(".")[0]).get(path)
    if declared is not None:
        return declared or None
    for prefix, unit in PATH_UNITS.items():
        if path == prefix or path.startswith(prefix + "."):
            return unit
    for part in reversed(re.split(r"[.\[\]]+", path)):
        for suffix, unit in SUFFIX_UNITS:
            if part.endswith(suffix) and len(part) > len(suffix):
                return unit
    return None


@functools.lru_cache(maxsize=64)
def _measure_units(name: str) -> dict:
    from gtm_adaptive.campaign.measure import MEASURES

    try:
        return dict(MEASURES.get(name).columns) if name in MEASURES else {}
    except Exception:  # noqa: BLE001 - a plugin that does not load: the path's suffix says it
        return {}


CASE = {
    "case.index": "the case's position in the campaign (0 first)",
    "case.id": "the case's id: a digest of what it flies",
    "case.status": "ok (measured; a departure is a result) or failed (see case_error)",
    "case.error": "why the case failed (null when it did not)",
    "case.attempts": "how many times the case was run",
    "case.wall_s": "wall time the case took on its worker",
    "case.cpu_s": "CPU time of the worker process during the case (below the wall time on a "
                  "shared machine)",
    "case.started": "when the case started (UTC)",
    "case.worker": "host:pid of the worker process that ran it",
    "case.overrides": "the --set overrides that fly the case alone from the base scenario",
}
MEASURES = {
    "fly": "of `gtm-adaptive fly --json`",
    "delay_margin": "of `gtm-adaptive delay-margin --json`",
    "margins": "of `gtm-adaptive margins --gamma-alpha0 --gammas G --off-nominal --mimo --json`",
    "modes": "of `gtm-adaptive modes --json`",
}
KNOWN = {
    "delay_margin.tolerated_delay_s": "largest added delay the flight tolerated (the "
                                      "bracket's stable end; with seeds, the median)",
    "delay_margin.bracket_s": "[last stable, first unstable] delay of the search (null: none)",
    "delay_margin.resolution_s": "the search's resolution: the campaign's resolution_s rounded "
                                 "up to whole simulation steps (the delay is exact in steps)",
    "delay_margin.probes": "each flight of the search: its delay and the criterion's verdict",
    "delay_margin.per_seed": "each seed's search: seed, tolerated delay, bracket",
    "fly.rms_error_dps": "RMS rate tracking error over the flight",
    "fly.status": "completed or departed",
}


def describe(path: str) -> str:
    """A column's description, from its path."""
    if path in CASE:
        return CASE[path]
    if path.startswith("version."):
        return f"{path.split('.', 1)[1]} of the worker that ran the case"
    head, _, rest = path.partition(".")
    for known, text in KNOWN.items():
        if path == known or path.startswith(known + "."):
            return (text + (f" ({path[len(known) + 1:]})" if path != known else "")
                    + (f", {MEASURES[head]}" if head in MEASURES else ""))
    if head in MEASURES and rest:
        return f"{rest} {MEASURES[head]}"
    return f"scenario key {path} as the case flew it"


def _probe_fields() -> dict[str, pa.DataType]:
    """The probe's fields of a plain type (from the Probe dataclass' annotations, which are text
    under postponed evaluation: "float", "float | None", ...)."""
    from gtm_adaptive.delay_margin import Probe

    kinds = {"float": pa.float64(), "float | None": pa.float64(), "bool": pa.bool_(),
             "str": pa.string(), "int": pa.int64()}
    return {f.name: kinds[str(f.type)] for f in fields(Probe) if str(f.type) in kinds}


def _probe_type() -> pa.DataType:
    return pa.list_(pa.struct(list(_probe_fields().items())))


def _probes(values: list) -> pa.Array:
    """The probes as a list of structs: the type inferred from every probe (so that a field of
    a nested shape, the activity of the flight without delay, is kept), each plain field that
    no probe has a value of typed from the Probe dataclass rather than as null."""
    arr = pa.array(values)
    if not (pa.types.is_list(arr.type) and pa.types.is_struct(arr.type.value_type)):
        return arr
    known = _probe_fields()
    struct = arr.type.value_type
    filled = [struct.field(i) for i in range(struct.num_fields)]
    filled = [f.with_type(known[f.name]) if pa.types.is_null(f.type) and f.name in known else f
              for f in filled]
    return pa.array(values, type=pa.list_(pa.struct(filled)))


_BRACKET = pa.list_(pa.float64())
#: Declared types of the columns of a known shape (by path; probes' from the Probe dataclass).
TYPES = {
    "case.index": pa.int64(), "case.id": pa.string(), "case.status": pa.string(),
    "case.error": pa.string(), "case.attempts": pa.int64(), "case.wall_s": pa.float64(),
    "case.cpu_s": pa.float64(), "case.started": pa.timestamp("us", tz="UTC"),
    "case.worker": pa.string(), "case.overrides": pa.list_(pa.string()),
    "delay_margin.bracket_s": _BRACKET,
    "delay_margin.per_seed": pa.list_(pa.struct([("seed", pa.int64()),
                                                 ("tolerated_delay_s", pa.float64()),
                                                 ("bracket_s", _BRACKET)])),
}
#: Columns kept even when every row of a part is null (they are the table's own).
ALWAYS = tuple(k for k in TYPES if k.startswith("case."))


def declared_type(path: str) -> pa.DataType | None:
    if path == "delay_margin.probes":
        return _probe_type()
    return TYPES.get(path)


def metadata(path: str) -> dict[bytes, bytes]:
    meta = {b"path": path.encode(), b"description": describe(path).encode()}
    unit = unit_of(path)
    if unit:
        meta[b"unit"] = unit.encode()
    return meta


def _to_arrow(path: str, values: list) -> pa.Array | None:
    kind = declared_type(path)
    if path == "case.started":
        values = [None if v is None else
                  _dt.datetime.fromtimestamp(float(v), _dt.UTC)
                  if isinstance(v, (int, float)) else v for v in values]
    if path == "delay_margin.probes":
        try:
            return _probes(values)
        except (pa.ArrowInvalid, pa.ArrowTypeError, TypeError, ValueError):
            kind = None  # a value of another shape (a crafted row): inferred below
    if kind is not None:
        try:
            return pa.array(values, type=kind)
        except (pa.ArrowInvalid, pa.ArrowTypeError, TypeError, ValueError):
            pass  # a value of another shape (a crafted row): inferred below
    if all(v is None for v in values) and path not in ALWAYS:
        return None
    try:
        arr = pa.array(values)
    except (pa.ArrowInvalid, pa.ArrowTypeError):  # mixed types: kept readable as JSON text
        arr = pa.array([None if v is None else json.dumps(v, default=str) for v in values],
                       type=pa.string())
    if pa.types.is_null(arr.type):
        return None
    return arr


def field_for(path: str, arrow_type: pa.DataType) -> pa.Field:
    """The table's field of ``path``: its name, type and metadata."""
    return pa.field(column_name(path), arrow_type, metadata=metadata(path))


def build(rows: list[dict], first=()) -> pa.Table:
    """Rows keyed by path as a table of the module's names, types and metadata, ``first``
    leading; a path whose name is taken (two paths of one name) keeps its path's name with a
    number after it."""
    paths: dict[str, None] = {k: None for k in first}
    for r in rows:
        for k in r:
            paths.setdefault(k, None)
    arrays, flds, names = [], [], set()
    for path in paths:
        arr = _to_arrow(path, [r.get(path) for r in rows])
        if arr is None:
            continue
        f = field_for(path, arr.type)
        name, i = f.name, 2
        while name in names:
            name, i = f"{f.name}_{i}", i + 1
        names.add(name)
        flds.append(f.with_name(name))
        arrays.append(arr)
    return pa.Table.from_arrays(arrays, schema=pa.schema(flds))


def path_of(f: pa.Field) -> str:
    """The JSON path of a table's field (its metadata's, else its name)."""
    meta = f.metadata or {}
    return meta.get(b"path", f.name.encode()).decode()


def annotate(table: pa.Table) -> pa.Table:
    """The table with every field's metadata set from its path (gathered tables keep it)."""
    return table.cast(pa.schema([f.with_metadata(metadata(path_of(f))) for f in table.schema]))


def normalize(table: pa.Table) -> pa.Table:
    """A part or table as this module writes it: a part of an older layout (dotted names,
    ``case.started`` in Unix seconds, the probes as JSON text) renamed and converted; a column
    of another type is left as it is (the gathering skips a part whose key columns are not
    text)."""
    arrays, flds = [], []
    for f, col in zip(table.schema, table.columns):
        path = path_of(f)
        kind = declared_type(path)
        if kind is not None and col.type != kind:
            try:
                if path == "case.started" and (pa.types.is_floating(col.type)
                                              or pa.types.is_integer(col.type)):
                    col = _to_arrow(path, col.to_pylist())
                elif ((pa.types.is_string(col.type) or pa.types.is_large_string(col.type))
                      and pa.types.is_list(kind)):
                    col = pa.array([None if v is None else json.loads(v)
                                    for v in col.to_pylist()], type=kind)
            except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError,
                    TypeError, ValueError):
                pass  # left as it is: the gathering says whether it fits the others
        if col is None:
            continue
        arrays.append(col)
        flds.append(pa.field(column_name(f.name), col.type,
                             metadata={**(f.metadata or {}), **metadata(path)}))
    return pa.Table.from_arrays(arrays, schema=pa.schema(flds))


def _plain(v):
    if isinstance(v, _dt.datetime):
        return v.timestamp()
    return v


def plain_rows(table: pa.Table) -> list[dict]:
    """The table's rows keyed by JSON path (as measured), ``case.started`` in Unix seconds."""
    paths = [path_of(f) for f in table.schema]
    return [{p: _plain(v) for p, v in zip(paths, r.values())} for r in table.to_pylist()]
