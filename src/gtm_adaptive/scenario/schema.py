"""How the scenario schema is declared: keys, tables, and the table classes built from them.

A :class:`Key` says everything about one key: its name, kind, default, unit, range and meaning.
A :class:`Table` is a list of keys with the cross-key checks that belong to it. The frozen class
that holds a table's values (``scenario.trim``, ``scenario.adaptation``) is built from the table
by :func:`table_class`, so a key is declared once: its field, its radian twin, its check, its
default and its documentation all come from the one :class:`Key`.

Units are part of key names. A key whose name ends in ``_deg`` or ``_deg_s`` has a radian twin,
a read-only property ending in ``_rad`` or ``_rad_s``, converted by :func:`deg_to_rad` (the one
conversion of scenario values).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from gtm_adaptive.scenario.writer import number_text

_DEG = math.pi / 180.0


def deg_to_rad(value: float) -> float:
    """Degrees (or deg/s) to radians (or rad/s): the one conversion used by scenario values."""
    return float(value) * _DEG


def radian_name(name: str) -> str | None:
    """The radian twin of a key name (``max_bank_deg`` -> ``max_bank_rad``), or None."""
    if name.endswith("_deg_s"):
        return name[: -len("_deg_s")] + "_rad_s"
    if name.endswith("_deg"):
        return name[: -len("_deg")] + "_rad"
    return None


class _Marker:
    def __init__(self, text: str) -> None:
        self.text = text

    def __repr__(self) -> str:
        return self.text


#: Default of a key that must be given.
REQUIRED = _Marker("required")
#: Default of an optional key: absent means "not given" (None in the table object).
UNSET = _Marker("not set")
#: Default of the top-level ``name``: the scenario file's stem.
FILE_STEM = _Marker("the file's stem")


@dataclass(frozen=True)
class Derived:
    """A default computed from the table's other values once they are known.

    Attributes
    ----------
    text : str
        What the default is, for the documentation (``2 pi_zeta pi_omega_n_rad_s``).
    compute : callable
        ``compute(values) -> value`` with ``values`` the table's values so far (every key given
        or plainly defaulted, and the derived keys declared before this one).
    """

    text: str
    compute: Callable[[Mapping[str, Any]], Any]


@dataclass(frozen=True)
class Registry:
    """The allowed values and the default of a key, read from a registry when they are needed.

    Attributes
    ----------
    names : callable
        ``names() -> tuple of str``: the registered names.
    default : callable
        ``default() -> str``: the registered default.
    what : str
        What the names are, for messages (``damage cases of gtm_adaptive.plant.damage``).
    """

    names: Callable[[], tuple[str, ...]]
    default: Callable[[], str]
    what: str


#: The kinds of key and the Python type their values have in a table object.
KINDS: dict[str, str] = {
    "float": "float",
    "int": "int",
    "bool": "bool",
    "str": "str",
    "name": "str",  # a file name: no separators, "..", control characters; bounded length
    "path": "str",  # a folder: any text without NUL
    "choice": "str",  # one of ``choices``
    "floats": "tuple[float, ...]",  # a list of ``length`` numbers (any length if None)
    "choices": "tuple[str, ...]",  # distinct strings from ``choices``, at least ``min_items``
    "elements": "tuple",  # an array of tables of ``element`` (e.g. [[commands.q]])
}


@dataclass(frozen=True)
class Key:
    """One key of a table: its kind, default, range and meaning.

    Attributes
    ----------
    name : str
        The key; its unit is part of its name (``duration_s``, ``max_bank_deg``).
    kind : str
        One of :data:`KINDS`.
    default : object
        The value when the key is not given, or :data:`REQUIRED`, :data:`UNSET`,
        :data:`FILE_STEM`, a :class:`Derived`. A :class:`Registry` key's default comes from the
        registry.
    doc : str
        What it means (the documentation's text).
    unit : str
        Its unit ("" for none).
    lo, hi : float or None
        Range of the value, or of each item of a list (None: unbounded on that side).
    lo_open, hi_open : bool
        Strict bounds.
    choices : tuple of str or Registry
        The allowed strings of a ``choice`` or ``choices`` key.
    length : int or None
        Number of items of a ``floats`` key (None: any).
    min_items : int
        Fewest items of a ``choices`` key.
    element : Table or None
        The table of each element of an ``elements`` key.
    """

    name: str
    kind: str
    default: Any
    doc: str
    unit: str = ""
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    choices: tuple[str, ...] | Registry = ()
    length: int | None = None
    min_items: int = 0
    element: Table | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"key {self.name!r}: unknown kind {self.kind!r}")

    @property
    def allowed(self) -> tuple[str, ...]:
        """The allowed strings of a ``choice`` or ``choices`` key (read from its registry)."""
        if isinstance(self.choices, Registry):
            return tuple(self.choices.names())
        return self.choices

    @property
    def default_value(self) -> Any:
        """The default, with a registry key's default read from its registry."""
        if isinstance(self.choices, Registry) and self.kind == "choice":
            return self.choices.default()
        return self.default

    @property
    def is_number(self) -> bool:
        return self.kind in ("float", "int", "floats")

    def range_text(self) -> str:
        """What values are allowed (``0 < x <= 3600``, ``one of "off", "fixed"``)."""
        if self.kind in ("choice", "choices"):
            return "one of " + ", ".join(f'"{c}"' for c in self.allowed)
        if self.kind == "name":
            return (f"a file name of 1 to {NAME_MAX_BYTES} bytes (UTF-8) without \"/\", \"\\\", "
                    "\"..\" or control characters")
        if self.kind == "path":
            return "a folder name without NUL characters"
        lo, hi = self.lo, self.hi
        if lo is not None and hi is not None:
            return (f"{number_text(lo)} {'<' if self.lo_open else '<='} x "
                    f"{'<' if self.hi_open else '<='} {number_text(hi)}")
        if lo is not None:
            return f"x {'>' if self.lo_open else '>='} {number_text(lo)}"
        if hi is not None:
            return f"x {'<' if self.hi_open else '<='} {number_text(hi)}"
        return "any value"

    def type_text(self) -> str:
        """What type of value is wanted (``a number``, ``a list of 3 numbers [p, q, r]``)."""
        return {
            "float": "a number",
            "int": "an integer",
            "bool": "a boolean (true or false)",
            "str": "a string",
            "name": "a string",
            "path": "a string",
            "choice": "a string",
            "floats": (f"a list of {self.length} numbers [p, q, r]" if self.length == 3
                       else f"a list of {self.length} numbers" if self.length
                       else "a list of numbers"),
            "choices": "a list of strings",
            "elements": "an array of tables",
        }[self.kind]

    def in_range(self, v: float) -> bool:
        """Whether a number lies in the key's range."""
        if self.lo is not None and (v <= self.lo if self.lo_open else v < self.lo):
            return False
        return not (self.hi is not None and (v >= self.hi if self.hi_open else v > self.hi))


#: Longest ``name``: it becomes part of file names (``<name>-<date>-<time>.mcap``), and file
#: systems take 255 bytes for one.
NAME_MAX_BYTES = 200


#: A cross-key check: ``check(scenario, ctx)`` raises ``ctx.error(key, message)`` if the values
#: do not go together. ``ctx.given(key)`` says whether a key was given (file or override).
Check = Callable[[Any, Any], None]


@dataclass(frozen=True, eq=False)
class Table:
    """A table of keys: ``[trim]``, or the top level (name ``""``), or a command element.

    Attributes
    ----------
    name : str
        Its name in the file (``trim``, ``adaptation.mrac``); ``""`` for the top level.
    title : str
        One line: what the table is.
    keys : tuple of Key
        Its keys, in the order of the documentation and of :meth:`Scenario.resolved`.
    checks : tuple of callable
        Its cross-key checks (:data:`Check`), run in order once every table is built.
    nested : callable or None
        ``nested() -> tuple of Table``: sub-tables read from a registry when needed (the
        adaptive laws' ``[adaptation.<law>]``). Their values are held in the field
        ``nested_field`` as a mapping from the sub-table's last name to its :class:`Settings`.
    nested_field : str
        The field that holds the sub-tables' values.
    variants : mapping or None
        For an element table: the value of its first key (``kind``) -> the keys that variant
        uses.
    """

    name: str
    title: str
    keys: tuple[Key, ...]
    checks: tuple[Check, ...] = ()
    nested: Callable[[], tuple[Table, ...]] | None = None
    nested_field: str = ""
    variants: Mapping[str, tuple[str, ...]] | None = None

    @property
    def key_names(self) -> tuple[str, ...]:
        return tuple(k.name for k in self.keys)

    def key(self, name: str) -> Key:
        for k in self.keys:
            if k.name == name:
                return k
        raise KeyError(name)

    def nested_tables(self) -> tuple[Table, ...]:
        return self.nested() if self.nested is not None else ()


# ---------------------------------------------------------------------------------------------
# Table objects
# ---------------------------------------------------------------------------------------------


class Settings(Mapping[str, Any]):
    """The values of a sub-table read from a registry (``[adaptation.<law>]``), read-only.

    A mapping from key to value; the keys are also attributes, and a key ending in ``_deg`` or
    ``_deg_s`` has its radian twin as an attribute (``settings.omega_c_rad_s``).
    """

    __slots__ = ("_items",)

    def __init__(self, items: Mapping[str, Any] | None = None) -> None:
        object.__setattr__(self, "_items", dict(items or {}))

    def __getitem__(self, key: str) -> Any:
        return self._items[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __getattr__(self, name: str) -> Any:
        items = object.__getattribute__(self, "_items")
        if name in items:
            return items[name]
        for key, value in items.items():
            if radian_name(key) == name:
                return deg_to_rad(value)
        raise AttributeError(name)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("scenario settings are read-only")

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Settings):
            return self._items == other._items
        if isinstance(other, Mapping):
            return self._items == dict(other)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(tuple(sorted(self._items.items())))

    def __repr__(self) -> str:
        return f"Settings({self._items!r})"

    def __reduce__(self):
        return (Settings, (self._items,))


class TableObject:
    """What every table object has: its plain data (:meth:`to_dict`).

    The fields are the table's keys; subclasses are built by :func:`table_class`.
    """

    __table__: Table

    def to_dict(self) -> dict[str, Any]:
        """The table's values as plain data, in key order; unset optional keys left out."""
        out: dict[str, Any] = {}
        for key in self.__table__.keys:
            v = getattr(self, key.name)
            if v is None:
                continue
            if key.kind == "elements":
                out[key.name] = [e.to_dict() for e in v]
            elif isinstance(v, tuple):
                out[key.name] = list(v)
            else:
                out[key.name] = v
        field = self.__table__.nested_field
        if field:
            for name, settings in getattr(self, field).items():
                if settings:
                    out[name] = dict(settings)
        return out


def _twin(name: str) -> property:
    def get(self):
        value = getattr(self, name)
        if value is None:
            return None
        if isinstance(value, tuple):
            return tuple(deg_to_rad(v) for v in value)
        return deg_to_rad(value)

    get.__name__ = radian_name(name)
    get.__doc__ = f"``{name}`` in radians (:func:`deg_to_rad`)."
    return property(get)


def _annotation(key: Key) -> str:
    kind = KINDS[key.kind]
    if key.default is UNSET:
        return f"{kind} | None"
    return kind


def table_class(table: Table, name: str, base: type = object, *,
                module: str = __name__) -> type:
    """The frozen dataclass that holds one table's values, built from the table's keys.

    Parameters
    ----------
    table : Table
        The declaration: one field per key, in key order, plus ``table.nested_field`` (a
        mapping of :class:`Settings`) if the table has sub-tables.
    name : str
        The class name (``Trim``).
    base : type
        A class with the table's derived values (properties and methods; no fields).
    module : str
        The module the class is found in (for pickling and documentation).

    Returns
    -------
    type
        A frozen dataclass; each key ending in ``_deg`` or ``_deg_s`` also has its radian twin.
    """
    fields: list[Any] = [(k.name, _annotation(k)) for k in table.keys]
    # trailing optional keys (and arrays of elements) may be left out when building one by hand
    some_variants = {n for v in (table.variants or {}).values() for n in v}
    every_variant = (set.intersection(*(set(v) for v in table.variants.values()))
                     if table.variants else set())
    for i in range(len(table.keys) - 1, -1, -1):
        k = table.keys[i]
        if k.default is UNSET or (k.name in some_variants and k.name not in every_variant):
            kind = KINDS[k.kind]
            fields[i] = (k.name, f"{kind} | None", dataclasses.field(default=None))
        elif k.kind == "elements":
            fields[i] = (*fields[i], dataclasses.field(default=()))
        else:
            break
    if table.nested_field:
        fields.append((table.nested_field, "Mapping[str, Settings]",
                       dataclasses.field(default_factory=dict)))
    namespace: dict[str, Any] = {"__table__": table}
    for k in table.keys:
        twin = radian_name(k.name)
        if twin and k.is_number:
            namespace[twin] = _twin(k.name)
    bases = (base, TableObject) if base is not object else (TableObject,)
    cls = dataclasses.make_dataclass(name, fields, bases=bases, namespace=namespace, frozen=True)
    cls.__module__ = module
    cls.__doc__ = _class_doc(table, base)
    return cls


def _class_doc(table: Table, base: type) -> str:
    head = f"``[{table.name}]``: {table.title}" if table.name else table.title
    lines = [head, "", "Attributes", "----------"]
    for k in table.keys:
        kind = _annotation(k)
        unit = f" ({k.unit})" if k.unit else ""
        lines += [f"{k.name} : {kind}", f"    {k.doc}{unit}"]
        twin = radian_name(k.name)
        if twin and k.is_number:
            lines += [f"{twin} : {kind}", f"    ``{k.name}`` in radians."]
    if table.nested_field:
        lines += [f"{table.nested_field} : mapping of str to Settings",
                  "    The values of each sub-table, by name."]
    extra = (base.__doc__ or "").strip() if base is not object else ""
    if extra:
        lines = [head, "", extra, *lines[1:]]
    return "\n".join(lines)
