"""The TOML writer: plain data (as from :meth:`Scenario.resolved`) as TOML text.

Plain data is ``str``, ``bool``, ``int``, ``float`` (``inf`` and ``nan`` included), lists of
those, tables (``dict``) and arrays of tables (lists of ``dict``). Scalars and lists come first in
a table, then its sub-tables as ``[a.b]`` headers and its arrays of tables as ``[[a.b]]``, so
``tomllib`` reads the text back to the same data.

The same functions render values for messages (:func:`display_value`): one line, cut short, and
safe for any value a TOML reader can produce.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Any

_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")
_SHORT_ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f",
                  "\r": "\\r"}
_NEEDS_ESCAPE = re.compile(r'["\\\x00-\x1f\x7f\ud800-\udfff]')
_CONTROL = re.compile(r"[\x00-\x1f\x7f\ud800-\udfff]")
_DISPLAY_INT_BITS = 128  # longer integers are shown by their size, not their digits


def toml_string(text: str) -> str:
    """``text`` as a TOML basic string: quotes, backslashes and control characters escaped."""
    def escape(m: re.Match[str]) -> str:
        ch = m.group(0)
        return _SHORT_ESCAPES.get(ch) or f"\\u{ord(ch):04x}"

    return '"' + _NEEDS_ESCAPE.sub(escape, text) + '"'


def toml_key(key: str) -> str:
    """A key, bare when it can be (``start_s``), else quoted (``"a b"``)."""
    return key if _BARE_KEY.fullmatch(key) else toml_string(key)


def toml_value(value: Any) -> str:
    """One value as inline TOML (lists as arrays, tables as inline tables).

    Raises
    ------
    TypeError
        For a value that is not plain data.
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return toml_string(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{toml_key(k)} = {toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {type(value).__name__} as TOML")


def _is_table_array(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, Mapping) for v in value)


def to_toml(data: Mapping[str, Any]) -> str:
    """Plain data as TOML text that ``tomllib`` reads back to the same data.

    Parameters
    ----------
    data : mapping
        Plain data, e.g. :meth:`Scenario.resolved`.

    Returns
    -------
    str
        The TOML text, ending in a newline.
    """
    lines: list[str] = []
    _write_table(data, [], lines)
    return "\n".join(lines).lstrip("\n") + "\n"


def _write_table(data: Mapping[str, Any], prefix: list[str], lines: list[str]) -> None:
    nested: list[tuple[str, Any]] = []
    for k, v in data.items():
        if isinstance(v, Mapping) or _is_table_array(v):
            nested.append((k, v))
        else:
            lines.append(f"{toml_key(k)} = {toml_value(v)}")
    for k, v in nested:
        name = ".".join(toml_key(p) for p in [*prefix, k])
        if isinstance(v, Mapping):
            lines.extend(["", f"[{name}]"])
            _write_table(v, [*prefix, k], lines)
        else:
            for element in v:
                lines.extend(["", f"[[{name}]]"])
                _write_table(element, [*prefix, k], lines)


# --- values in messages ---------------------------------------------------------------------


def type_name(value: Any) -> str:
    """The TOML type of a value read by ``tomllib`` (``float``, ``array``, ``table``, ...)."""
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, int):
        return "integer"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "string"
    if isinstance(value, list):
        return "array"
    if isinstance(value, dict):
        return "table"
    return "date/time"


def number_text(x: float) -> str:
    """A number for messages and documentation: ``3600``, ``0.1``, ``1e+100``, ``inf``."""
    if isinstance(x, bool):
        return str(x).lower()
    if isinstance(x, int):
        if x.bit_length() > _DISPLAY_INT_BITS:
            return f"an integer of {x.bit_length()} bits"
        return str(x)
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    return repr(x)


def display_value(value: Any, limit: int = 60) -> str:
    """``value`` for a message: its TOML type and text, on one line, cut to ``limit`` chars."""
    text = _display(value, limit + 1)
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return f"{type_name(value)} {text}"


def _display(value: Any, budget: int) -> str:
    """Inline TOML of ``value``, built only as far as ``budget`` characters (for huge values)."""
    if isinstance(value, int) and not isinstance(value, bool):
        return number_text(value)
    if isinstance(value, list):
        out, size = [], 1
        for v in value:
            part = _display(v, budget - size)
            out.append(part)
            size += len(part) + 2
            if size > budget:
                break
        return "[" + ", ".join(out) + ("]" if size <= budget else "")
    if isinstance(value, dict):
        out, size = [], 1
        for k, v in value.items():
            part = f"{display_key(k)} = {_display(v, budget - size)}"
            out.append(part)
            size += len(part) + 2
            if size > budget:
                break
        return "{" + ", ".join(out) + ("}" if size <= budget else "")
    if isinstance(value, str):
        return toml_string(value[:budget])
    if isinstance(value, (bool, float)):
        return toml_value(value)
    return str(value)


def display_key(key: str, limit: int = 60) -> str:
    """A key for a message: bare or quoted as in TOML, on one line, cut to ``limit`` chars."""
    text = toml_key(key if len(key) <= limit else key[:limit])
    if len(key) > limit:
        text = text.rstrip('"') + '..."' if text.startswith('"') else text + "..."
    return text


def display_text(text: str, limit: int = 100) -> str:
    """Free text (a file name, an override) for a one-line message; quoted if it needs escapes."""
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return toml_string(text) if _CONTROL.search(text) else text
