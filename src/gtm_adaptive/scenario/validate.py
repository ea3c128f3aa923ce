"""Validation: parsed TOML data to a :class:`~gtm_adaptive.scenario.tables.Scenario`.

:func:`build` checks every key against its declaration (type, range, allowed strings), fills in
the defaults (derived ones last), builds the table objects, then runs each table's cross-key
checks. Every problem raises :class:`~gtm_adaptive.errors.ScenarioError` with a one-line message
that names the file (and the override, if one set the value), the full key
(``controller.reference_model_rad_s[1]``), what was given and what is allowed.
"""

from __future__ import annotations

import difflib
import math
import unicodedata
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.scenario import nesting
from gtm_adaptive.scenario.schema import (
    FILE_STEM,
    NAME_MAX_BYTES,
    REQUIRED,
    Derived,
    Key,
    Settings,
    Table,
)
from gtm_adaptive.scenario.tables import (
    TABLE_CLASSES,
    TABLES,
    TOP,
    Scenario,
    default_value,
    max_nesting,
)
from gtm_adaptive.scenario.writer import (
    display_key,
    display_text,
    display_value,
    number_text,
    toml_string,
)


class Context:
    """Where values came from, to name the file and the override in messages.

    Parameters
    ----------
    source : str
        The file, or ``"<string>"``.

    Attributes
    ----------
    origin : dict
        Key path -> the ``--set`` text that set it.
    raw : dict
        The parsed data being validated (for :meth:`given`).
    """

    def __init__(self, source: str) -> None:
        self.source = source
        self.origin: dict[str, str] = {}
        self.raw: Mapping[str, Any] = {}

    @property
    def default_name(self) -> str:
        return Path(self.source).stem if self.source != "<string>" else "scenario"

    def where(self, path: str = "") -> str:
        """The file, and the override that set ``path`` or a key inside it, for a message."""
        source = display_text(self.source)
        for key, text in reversed(self.origin.items()):
            if (path == key or path.startswith((key + ".", key + "["))
                    or key.startswith((path + ".", path + "["))):
                return f"{source} (override --set {display_text(text)})"
        return source

    def error(self, path: str, message: str) -> ScenarioError:
        """The error for key ``path`` (a full key, ``tuner.window_s``)."""
        return ScenarioError(f"{self.where(path)}: {path}: {message}")

    def given(self, path: str) -> bool:
        """Whether the dotted key ``path`` (``trim.mach``) is in the file or an override."""
        node: Any = self.raw
        for part in path.split("."):
            if not isinstance(node, Mapping) or part not in node:
                return False
            node = node[part]
        return True

    @staticmethod
    def show(text: str) -> str:
        """A string value for a message: quoted, one line, cut short."""
        return toml_string(text if len(text) <= 60 else text[:57] + "...")


def join(prefix: str, key: str | int) -> str:
    """The full key of ``key`` inside ``prefix`` (``controller.kp``, ``tuner.axes[1]``)."""
    if isinstance(key, int):
        return f"{prefix}[{key}]"
    k = display_key(key)
    return f"{prefix}.{k}" if prefix else k


def _unit(key: Key) -> str:
    return f" ({key.unit})" if key.unit else ""


def _suggest(word: str, allowed: Sequence[str]) -> str:
    if len(word) > 100:
        return ""
    close = difflib.get_close_matches(word, list(allowed), n=1, cutoff=0.6)
    return f"; did you mean {toml_string(close[0])}?" if close else ""


def check_keys(table: Mapping[str, Any], allowed: Sequence[str], prefix: str, ctx: Context,
               what: str, problem: str = "unknown key", tables: Sequence[str] = ()) -> None:
    """Refuse a key of ``table`` that is neither in ``allowed`` nor one of the sub-``tables``,
    listing the allowed ones."""
    for k in table:
        if k not in allowed and k not in tables:
            listing = ", ".join(allowed) if allowed else "(none)"
            extra = f"; and the tables of {', '.join(tables)}" if tables else ""
            raise ctx.error(join(prefix, k), f"{problem}; allowed keys in {what}: {listing}"
                            f"{extra}{_suggest(k, [*allowed, *tables])}")


# ---------------------------------------------------------------------------------------------
# One value
# ---------------------------------------------------------------------------------------------


def _number(key: Key, value: Any, path: str, ctx: Context, integer: bool) -> float | int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (
        integer and not isinstance(value, int)
    ):
        wanted = "an integer" if integer else "a number"
        raise ctx.error(path, f"must be {wanted}, got {display_value(value)}; allowed: "
                        f"{key.range_text()}{_unit(key)}")
    if integer:
        v: float | int = value
    else:
        try:
            v = float(value)
        except OverflowError:  # an integer beyond the float range
            v = math.inf if value > 0 else -math.inf
    if isinstance(v, float) and math.isnan(v):
        raise ctx.error(path, f"must be a number, got nan; allowed: {key.range_text()}"
                        f"{_unit(key)}")
    finite_or_bound = not isinstance(v, float) or math.isfinite(v) or v in (key.lo, key.hi)
    if not (finite_or_bound and key.in_range(v)):
        unit = f" {key.unit}" if key.unit else ""
        shown = number_text(value if isinstance(value, int) else v)
        raise ctx.error(path, f"{shown}{unit} is out of range; allowed: {key.range_text()}"
                        f"{_unit(key)}")
    return v


def _string(key: Key, value: Any, path: str, ctx: Context) -> str:
    if not isinstance(value, str):
        allowed = f"; allowed: {key.range_text()}" if key.kind != "str" else ""
        raise ctx.error(path, f"must be a string, got {display_value(value)}{allowed}")
    if any("\ud800" <= c <= "\udfff" for c in value):
        raise ctx.error(path, "is not valid Unicode text (it holds a lone surrogate); allowed: "
                        "text that UTF-8 can encode")
    if key.kind == "choice":
        allowed_values = key.allowed
        if value not in allowed_values:
            raise ctx.error(path, f"{ctx.show(value)} is not allowed; allowed: "
                            f"{key.range_text()}{_suggest(value, allowed_values)}")
    elif key.kind == "name":
        problem = name_problem(value)
        if problem:
            raise ctx.error(path, f"{ctx.show(value)} {problem}; allowed: {key.range_text()} "
                            "(the name is part of the log's file name)")
    elif key.kind == "path" and "\x00" in value:
        raise ctx.error(path, f"{ctx.show(value)} holds a NUL character; allowed: "
                        f"{key.range_text()}")
    return value


def name_problem(name: str) -> str:
    """What makes ``name`` unfit to be a file name ("" if nothing)."""
    if not name:
        return "is empty"
    if "/" in name or "\\" in name:
        return "holds a path separator"
    if ".." in name:
        return 'holds ".."'
    if name == ".":
        return 'is "."'
    bad = next((c for c in name if unicodedata.category(c) in ("Cc", "Cs")), None)
    if bad is not None:
        return f"holds the control character U+{ord(bad):04X}"
    size = len(name.encode("utf-8"))
    if size > NAME_MAX_BYTES:
        return f"is {size} bytes long in UTF-8"
    return ""


def check_value(key: Key, value: Any, path: str, ctx: Context) -> Any:
    """The checked (and converted) value of one key; raises ScenarioError."""
    kind = key.kind
    if kind == "float":
        return _number(key, value, path, ctx, integer=False)
    if kind == "int":
        return _number(key, value, path, ctx, integer=True)
    if kind == "bool":
        if not isinstance(value, bool):
            raise ctx.error(path, f"must be a boolean (true or false), got "
                            f"{display_value(value)}")
        return value
    if kind in ("str", "name", "path", "choice"):
        return _string(key, value, path, ctx)
    if kind == "floats":
        if not isinstance(value, list) or (key.length is not None and len(value) != key.length):
            raise ctx.error(path, f"must be {key.type_text()}, got {display_value(value)}; "
                            f"allowed for each: {key.range_text()}{_unit(key)}")
        return tuple(_number(key, v, join(path, i), ctx, integer=False)
                     for i, v in enumerate(value))
    if kind == "choices":
        return _choices(key, value, path, ctx)
    if kind == "elements":
        return _elements(key, value, path, ctx)
    raise AssertionError(kind)  # pragma: no cover


def _choices(key: Key, value: Any, path: str, ctx: Context) -> tuple[str, ...]:
    if not isinstance(value, list):
        raise ctx.error(path, f"must be {key.type_text()}, got {display_value(value)}; allowed "
                        f"items: {key.range_text()}")
    allowed = key.allowed
    seen: list[str] = []
    for i, v in enumerate(value):
        if not isinstance(v, str) or v not in allowed:
            raise ctx.error(join(path, i), f"{display_value(v)} is not allowed; allowed: "
                            f"{key.range_text()}")
        if v in seen:
            raise ctx.error(join(path, i), f"{ctx.show(v)} is repeated; each at most once")
        seen.append(v)
    if len(seen) < key.min_items:
        raise ctx.error(path, f"is empty; allowed: one or more of "
                        f"{', '.join(toml_string(c) for c in allowed)}")
    return tuple(seen)


def _elements(key: Key, value: Any, path: str, ctx: Context) -> tuple:
    if not isinstance(value, (list, tuple)) or not all(isinstance(i, Mapping) for i in value):
        raise ctx.error(path, f"must be an array of tables ([[{path}]] entries, or [] for "
                        f"none), got {display_value(value)}")
    return tuple(element(key.element, item, join(path, i), ctx) for i, item in enumerate(value))


def element(table: Table, item: Mapping[str, Any], path: str, ctx: Context) -> Any:
    """One element of an array of tables (a command element), built as its table's class.

    The table's first key (``kind``) picks the variant, which says which keys it uses.
    """
    check_keys(item, table.key_names, path, ctx, "a command element")
    kind_key = table.keys[0]
    if kind_key.name not in item:
        raise ctx.error(join(path, kind_key.name), f"is required; allowed: "
                        f"{kind_key.range_text()}")
    variant = check_value(kind_key, item[kind_key.name], join(path, kind_key.name), ctx)
    used = table.variants[variant] if table.variants else table.key_names
    check_keys(item, used, path, ctx, f"a {variant} element", problem=f"not used by a {variant}")
    values = section(Table(table.name, table.title, tuple(k for k in table.keys
                                                          if k.name in used)), item, path, ctx)
    values.update({k.name: None for k in table.keys if k.name not in used})
    return TABLE_CLASSES[table.name](**values)


# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------


def table_of(raw: Mapping[str, Any], name: str, ctx: Context, prefix: str = "") -> Mapping:
    """The table ``name`` of ``raw`` ({} if absent); refuses a value that is not a table."""
    value = raw.get(name, {})
    if not isinstance(value, Mapping):
        full = join(prefix, name)
        raise ctx.error(full, f"must be a table ([{full}]), got {display_value(value)}")
    return value


def section(table: Table, raw: Mapping[str, Any], prefix: str, ctx: Context) -> dict[str, Any]:
    """Check the keys of one table and fill in its defaults (None for unset optional keys).

    Sub-tables read from a registry (``[adaptation.<law>]``) are checked too; their values are
    returned under ``table.nested_field`` as a :class:`Settings` of :class:`Settings`.
    """
    subs = table.nested_tables()
    sub_names = [s.name.rsplit(".", 1)[-1] for s in subs]
    what = f"[{prefix}]" if prefix else "the top level"
    check_keys(raw, table.key_names, prefix, ctx, what, tables=sub_names)
    values: dict[str, Any] = {}
    derived: list[Key] = []
    for key in table.keys:
        path = join(prefix, key.name)
        if key.name in raw:
            values[key.name] = check_value(key, raw[key.name], path, ctx)
        elif key.default is REQUIRED:
            raise ctx.error(path, f"is required: {key.type_text()}, {key.range_text()}")
        elif key.default is FILE_STEM:
            values[key.name] = _default_name(key, path, ctx)
        elif isinstance(key.default, Derived):
            derived.append(key)
        elif key.kind == "elements":
            values[key.name] = check_value(key, list(key.default), path, ctx)
        else:
            values[key.name] = default_value(key, values)
    for key in derived:
        values[key.name] = default_value(key, values)
    if table.nested_field:
        settings = {}
        for sub, name in zip(subs, sub_names):
            sub_raw = table_of(raw, name, ctx, prefix)
            settings[name] = Settings(section(sub, sub_raw, join(prefix, name), ctx))
        values[table.nested_field] = Settings(settings)
    return values


def _default_name(key: Key, path: str, ctx: Context) -> str:
    name = ctx.default_name
    problem = name_problem(name)
    if problem:
        raise ctx.error(path, f"the default name, the file's stem {ctx.show(name)}, {problem}; "
                        f"give a name: {key.range_text()}")
    return name


def build(raw: Mapping[str, Any], ctx: Context, text: str = "",
          overrides: tuple[str, ...] = ()) -> Scenario:
    """The scenario of parsed TOML data (overrides already applied).

    Raises
    ------
    ScenarioError
        For anything that is not allowed, named as described in the module.
    """
    refuse_deep(raw, ctx)
    ctx.raw = raw
    top_names = TOP.key_names
    check_keys(raw, [*top_names, *(t.name for t in TABLES)], "", ctx, "the top level")
    values = section(TOP, {k: v for k, v in raw.items() if k in top_names}, "", ctx)
    for table in TABLES:
        cls = TABLE_CLASSES[table.name]
        values[table.name] = cls(**section(table, table_of(raw, table.name, ctx), table.name,
                                           ctx))
    scenario = Scenario(**values, source=ctx.source, source_text=text, overrides=overrides)
    for table in (TOP, *TABLES):
        for check in table.checks:
            check(scenario, ctx)
    return scenario


def refuse_deep(raw: Any, ctx: Context, start: Sequence[str | int] = ()) -> None:
    """Refuse data that nests deeper than any scenario key (see :mod:`.nesting`)."""
    limit = max_nesting()
    path = nesting.too_deep(raw, limit, start)
    if path is not None:
        shown = ""
        for part in path[: limit + 1]:
            shown = join(shown, part)
        raise ctx.error(shown + "...", f"nests deeper than {limit} levels; allowed: at most "
                        f"{limit}, as the deepest key, commands.<axis>[i].<key>")
