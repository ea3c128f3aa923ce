"""Validation: parsed TOML data to a :class:`~gtm_adaptive.scenario.tables.Scenario`.

:func:`build` checks every key against its declaration (type, range, allowed strings), fills in
the defaults (derived ones last), builds the table objects, then runs each table's cross-key
checks. Every problem raises :class:`~gtm_adaptive.errors.ScenarioError` with a one-line message
that names the file (and the override, if one set the value), the full key
(``controller.reference_model_rad_s[1]``), what was given and what is allowed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.parameters import (
    FILE_STEM,
    REQUIRED,
    Derived,
    Key,
    Settings,
    Table,
    default_value,
    name_problem,
    show,
    suggest,
)
from gtm_adaptive.scenario import nesting
from gtm_adaptive.scenario.tables import TOP, Scenario, max_nesting
from gtm_adaptive.tomltext import display_key, display_text, display_value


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

    show = staticmethod(show)


def join(prefix: str, key: str | int) -> str:
    """The full key of ``key`` inside ``prefix`` (``controller.kp``, ``tuner.axes[1]``)."""
    if isinstance(key, int):
        return f"{prefix}[{key}]"
    k = display_key(key)
    return f"{prefix}.{k}" if prefix else k


def check_keys(table: Mapping[str, Any], allowed: Sequence[str], prefix: str, ctx: Context,
               what: str, problem: str = "unknown key", tables: Sequence[str] = ()) -> None:
    """Refuse a key of ``table`` that is neither in ``allowed`` nor one of the sub-``tables``,
    listing the allowed ones."""
    for k in table:
        if k not in allowed and k not in tables:
            listing = ", ".join(allowed) if allowed else "(none)"
            extra = f"; and the tables of {', '.join(tables)}" if tables else ""
            raise ctx.error(join(prefix, k), f"{problem}; allowed keys in {what}: {listing}"
                            f"{extra}{suggest(k, [*allowed, *tables])}")


# ---------------------------------------------------------------------------------------------
# One value
# ---------------------------------------------------------------------------------------------


def check_value(key: Key, value: Any, path: str, ctx: Context) -> Any:
    """The checked (and converted) value of one key (:meth:`Key.check` with the scenario's
    messages); an array of tables is built element by element."""
    return key.check(value, path, ctx.error,
                     element=lambda cls, item, p: element(cls.__table__, item, p, ctx))


def element(table: Table, item: Mapping[str, Any], path: str, ctx: Context) -> Any:
    """One element of an array of tables (a command element, a gust), built as its table's class.

    In a table with variants (a command element) the first key (``kind``) picks the variant,
    which says which keys it uses; a table without variants takes all its keys.
    """
    if not table.variants:
        check_keys(item, table.key_names, path, ctx, f"an element of [[{table.name}]]")
        return table.cls(**section(table, item, path, ctx))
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
    return table.cls(**values)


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

    Its declared nested tables (``[atmosphere.turbulence]``) are built as their classes; the
    sub-tables read from a registry (``[adaptation.<law>]``) are checked too, and their values
    returned under ``table.nested_field`` as a :class:`Settings` of :class:`Settings`.
    """
    subs = table.nested_tables()
    sub_names = [s.name.rsplit(".", 1)[-1] for s in subs]
    declared = [n for n, _ in table.subtables]
    what = f"[{prefix}]" if prefix else "the top level"
    if prefix:
        check_keys(raw, table.key_names, prefix, ctx, what, tables=[*declared, *sub_names])
    else:  # the top level lists its tables among its keys
        check_keys(raw, [*table.key_names, *declared], prefix, ctx, what, tables=sub_names)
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
    for name, cls in table.subtables:
        values[name] = cls(**section(cls.__table__, table_of(raw, name, ctx, prefix),
                                     join(prefix, name), ctx))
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
    scenario = Scenario(**section(TOP, raw, "", ctx), source=ctx.source, source_text=text,
                        overrides=overrides)
    for table in TOP.walk():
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
