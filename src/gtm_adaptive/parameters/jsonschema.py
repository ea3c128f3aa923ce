"""The JSON Schema of a table of keys (what TOML language servers check while a file is edited)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from gtm_adaptive.parameters.keys import (
    FILE_STEM,
    NAME_MAX_BYTES,
    REQUIRED,
    UNSET,
    Derived,
    Key,
)
from gtm_adaptive.parameters.tables import Table

#: What a file name value may not hold (the checks of :func:`name_problem` that a pattern can say).
_NAME_PATTERN = r"^(?!\.$)(?!.*\.\.)[^/\\\u0000-\u001f\u007f]+$"


def _json_default(key: Key) -> dict[str, Any]:
    d = key.default_value
    if d in (REQUIRED, UNSET, FILE_STEM) or isinstance(d, Derived) or d is None:
        return {}
    if key.kind == "elements":
        return {"default": [dict(e) for e in d]}
    if isinstance(d, tuple):
        d = list(d)
    if isinstance(d, float) and not math.isfinite(d):
        return {}
    return {"default": d}


def _json_number(key: Key, kind: str) -> dict[str, Any]:
    out: dict[str, Any] = {"type": kind}
    if key.lo is not None and math.isfinite(key.lo):
        out["exclusiveMinimum" if key.lo_open else "minimum"] = key.lo
    if key.hi is not None and math.isfinite(key.hi):
        out["exclusiveMaximum" if key.hi_open else "maximum"] = key.hi
    return out


def _json_description(key: Key) -> str:
    unit = f" ({key.unit})" if key.unit else ""
    d = key.default
    extra = f" Default: {d.text}." if isinstance(d, Derived) else ""
    return f"{key.doc}{unit}{extra}"


def key_schema(key: Key) -> dict[str, Any]:
    """The JSON Schema of one key's value (what a TOML language server checks while editing)."""
    kind = key.kind
    if kind == "float":
        out = _json_number(key, "number")
    elif kind == "int":
        out = _json_number(key, "integer")
    elif kind == "bool":
        out = {"type": "boolean"}
    elif kind == "str":
        out = {"type": "string"}
    elif kind == "name":
        out = {"type": "string", "minLength": 1, "maxLength": NAME_MAX_BYTES,
               "pattern": _NAME_PATTERN}
    elif kind == "path":
        out = {"type": "string", "pattern": "^[^\\u0000]*$"}
    elif kind == "choice":
        out = {"type": "string", "enum": list(key.allowed)}
    elif kind == "level":
        out = {"oneOf": [{"type": "string", "enum": list(key.allowed)},
                         _json_number(key, "integer")]}
    elif kind == "floats":
        out = {"type": "array", "items": _json_number(key, "number")}
        if key.length is not None:
            out.update(minItems=key.length, maxItems=key.length)
    elif kind == "choices":
        out = {"type": "array", "items": {"type": "string", "enum": list(key.allowed)},
               "uniqueItems": True}
        if key.min_items:
            out["minItems"] = key.min_items
    elif kind == "strings":
        out = {"type": "array", "items": {"type": "string"}}
    elif kind == "elements":
        out = {"type": "array", "items": element_schema(key.element.__table__)}
    else:  # pragma: no cover
        raise AssertionError(kind)
    return {"description": _json_description(key), **out, **_json_default(key)}


def _object(table: Table, keys: Sequence[Key]) -> dict[str, Any]:
    props: dict[str, Any] = {k.name: key_schema(k) for k in keys}
    required = [k.name for k in keys if k.default is REQUIRED]
    for name, cls in table.subtables:
        props[name] = table_schema(cls.__table__)
    for sub in table.nested_tables():
        props[sub.name.rsplit(".", 1)[-1]] = table_schema(sub)
    out: dict[str, Any] = {"type": "object", "description": table.title, "properties": props,
                           "additionalProperties": False}
    if required:
        out["required"] = required
    return out


def element_schema(table: Table) -> dict[str, Any]:
    """The JSON Schema of one element of an array of tables (one object per variant)."""
    if not table.variants:
        return _object(table, table.keys)
    first = table.keys[0]
    variants = []
    for value, used in table.variants.items():
        keys = [k for k in table.keys if k.name in used]
        obj = _object(table, keys)
        obj["properties"][first.name] = {**obj["properties"][first.name], "const": value}
        obj["required"] = sorted({first.name, *obj.get("required", ())},
                                 key=[k.name for k in keys].index)
        variants.append(obj)
    return {"oneOf": variants}


def table_schema(table: Table) -> dict[str, Any]:
    """The JSON Schema of a table: an object with exactly its keys and nested tables."""
    return _object(table, table.keys)


def json_schema(table: Table, title: str, schema_id: str = "") -> dict[str, Any]:
    """A whole document's JSON Schema (draft 2020-12): ``table`` as the document's top level.

    The ranges, allowed strings, required keys and nesting of every key are in it, registries
    (laws, damage cases) read now; checks that tie several keys together are the program's own
    (``gtm-adaptive fly`` refuses what the schema cannot say).
    """
    out: dict[str, Any] = {"$schema": "https://json-schema.org/draft/2020-12/schema"}
    if schema_id:
        out["$id"] = schema_id
    out["title"] = title
    out.update(table_schema(table))
    return out
