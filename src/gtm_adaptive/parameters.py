"""One way to declare and check a parameter: :class:`Key`, and tables of keys as dataclasses.

Every parameter a user gives the program — a scenario key, an adaptive law's setting, an input of
the margin analysis, a campaign file's key — is declared as a :class:`Key`: its name (with its unit
in it: ``duration_s``, ``max_bank_deg``), kind, default, unit, range and meaning. One validator,
:meth:`Key.check`, checks a value against it and words every refusal the same way: the full key,
what was given and what is allowed (``trim.mach: 1.5 is out of range; allowed: 0.2 <= x <= 0.9``).
Where the message goes (which file, which override, which exception) is the caller's ``fail``.

A table of keys is a frozen dataclass declared with :func:`table`, each field's default a key::

    @table("trim", "the flight condition the aircraft is trimmed at.")
    class Trim(TableObject):
        altitude_ft: float = number(15000.0, "Trim altitude.", "ft", 1000.0, 45000.0)

so that editors and type checkers see the fields, and the field's key (``Trim.__table__``) says how
it is checked, defaulted and documented. A field whose default is :func:`subtable` holds a nested
table (``[atmosphere.turbulence]``). A key whose name ends in ``_deg`` or ``_deg_s`` has a radian
twin, a read-only property ending in ``_rad`` or ``_rad_s`` (:func:`deg_to_rad`, the one conversion
of user values to radians).

This module is at the bottom of the package's layers: the FCC's laws, the analyses and the scenario
all declare with it.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import unicodedata
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from gtm_adaptive.tomltext import display_value, number_text, toml_string

_DEG = math.pi / 180.0

__all__ = [
    "FILE_STEM", "KINDS", "NAME_MAX_BYTES", "REQUIRED", "UNSET", "Derived", "Fail", "Key",
    "Registry", "Settings", "Table", "TableObject", "choice", "choices", "deg_to_rad", "elements",
    "flag", "integer", "name_problem", "number", "numbers", "radian_name", "show", "subtable",
    "table", "text",
]


def deg_to_rad(value: float) -> float:
    """Degrees (or deg/s) to radians (or rad/s): the one conversion of user values."""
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

    def __reduce__(self):
        return (_marker, (self.text,))


def _marker(text: str) -> _Marker:
    return {m.text: m for m in (REQUIRED, UNSET, FILE_STEM)}[text]


#: Default of a key that must be given.
REQUIRED = _Marker("required")
#: Default of an optional key: absent means "not given" (None in the table object).
UNSET = _Marker("not set")
#: Default of a scenario's top-level ``name``: the scenario file's stem.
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
        What the names are, for messages (``the damage cases of gtm_adaptive.plant.damage``).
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

#: Longest file-name value (a scenario's ``name`` becomes part of ``<name>-<date>.mcap``; file
#: systems take 255 bytes for one).
NAME_MAX_BYTES = 200

#: ``fail(path, message) -> Exception``: how a caller turns a refusal into its error.
Fail = Callable[[str, str], BaseException]


def show(text: str) -> str:
    """A string value for a message: quoted, one line, cut short."""
    return toml_string(text if len(text) <= 60 else text[:57] + "...")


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


def _join(prefix: str, index: int) -> str:
    return f"{prefix}[{index}]"


@dataclass(frozen=True)
class Key:
    """One parameter: its kind, default, range and meaning, and the check of a value.

    Attributes
    ----------
    name : str
        The key; its unit is part of its name (``duration_s``, ``max_bank_deg``). In a
        :func:`table` declaration the field's name.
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
    element : type or None
        The table class (:func:`table`) of each element of an ``elements`` key.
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
    element: Any = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"key {self.name!r}: unknown kind {self.kind!r}")

    # -- what is allowed -------------------------------------------------------------------------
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
        if self.kind == "bool":
            return "true or false"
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

    def _unit(self) -> str:
        return f" ({self.unit})" if self.unit else ""

    # -- the check -------------------------------------------------------------------------------
    def check(self, value: Any, path: str, fail: Fail, *,
              element: Callable[[Any, Mapping[str, Any], str], Any] | None = None) -> Any:
        """The checked (and converted) value: a float, int, bool, str or tuple.

        Parameters
        ----------
        value : object
            The value given (as a TOML reader, a command line or a script gives it).
        path : str
            The full key, for messages (``controller.reference_model_rad_s``).
        fail : callable
            ``fail(path, message)`` returns the exception to raise (:data:`Fail`).
        element : callable, optional
            ``element(table_class, item, path)`` builds one element of an ``elements`` key.

        Raises
        ------
        BaseException
            What ``fail`` returns, with a message naming what was given and what is allowed.
        """
        kind = self.kind
        if kind == "float":
            return self._number(value, path, fail, integer=False)
        if kind == "int":
            return self._number(value, path, fail, integer=True)
        if kind == "bool":
            if not isinstance(value, bool):
                raise fail(path, f"must be a boolean (true or false), got "
                                 f"{display_value(value)}")
            return value
        if kind in ("str", "name", "path", "choice"):
            return self._string(value, path, fail)
        if kind == "floats":
            if not isinstance(value, (list, tuple)) or (
                    self.length is not None and len(value) != self.length):
                raise fail(path, f"must be {self.type_text()}, got {display_value(value)}; "
                                 f"allowed for each: {self.range_text()}{self._unit()}")
            return tuple(self._number(v, _join(path, i), fail, integer=False)
                         for i, v in enumerate(value))
        if kind == "choices":
            return self._choices(value, path, fail)
        if kind == "elements":
            if element is None:  # pragma: no cover - a caller's fault
                raise TypeError(f"key {self.name}: checking an array of tables needs `element`")
            if not isinstance(value, (list, tuple)) or not all(isinstance(i, Mapping)
                                                               for i in value):
                raise fail(path, f"must be an array of tables ([[{path}]] entries, or [] for "
                                 f"none), got {display_value(value)}")
            return tuple(element(self.element, item, _join(path, i))
                         for i, item in enumerate(value))
        raise AssertionError(kind)  # pragma: no cover

    def _number(self, value: Any, path: str, fail: Fail, integer: bool) -> float | int:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or (
                integer and not isinstance(value, int)):
            wanted = "an integer" if integer else "a number"
            raise fail(path, f"must be {wanted}, got {display_value(value)}; allowed: "
                             f"{self.range_text()}{self._unit()}")
        if integer:
            v: float | int = value
        else:
            try:
                v = float(value)
            except OverflowError:  # an integer beyond the float range
                v = math.inf if value > 0 else -math.inf
        if isinstance(v, float) and math.isnan(v):
            raise fail(path, f"must be a number, got nan; allowed: {self.range_text()}"
                             f"{self._unit()}")
        finite_or_bound = not isinstance(v, float) or math.isfinite(v) or v in (self.lo, self.hi)
        if not (finite_or_bound and self.in_range(v)):
            unit = f" {self.unit}" if self.unit else ""
            shown = number_text(value if isinstance(value, int) else v)
            raise fail(path, f"{shown}{unit} is out of range; allowed: {self.range_text()}"
                             f"{self._unit()}")
        return v

    def _string(self, value: Any, path: str, fail: Fail) -> str:
        if not isinstance(value, str):
            allowed = f"; allowed: {self.range_text()}" if self.kind != "str" else ""
            raise fail(path, f"must be a string, got {display_value(value)}{allowed}")
        if any("\ud800" <= c <= "\udfff" for c in value):
            raise fail(path, "is not valid Unicode text (it holds a lone surrogate); allowed: "
                             "text that UTF-8 can encode")
        if self.kind == "choice":
            allowed_values = self.allowed
            if value not in allowed_values:
                raise fail(path, f"{show(value)} is not allowed; allowed: "
                                 f"{self.range_text()}{suggest(value, allowed_values)}")
        elif self.kind == "name":
            problem = name_problem(value)
            if problem:
                raise fail(path, f"{show(value)} {problem}; allowed: {self.range_text()} "
                                 "(the name is part of the log's file name)")
        elif self.kind == "path" and "\x00" in value:
            raise fail(path, f"{show(value)} holds a NUL character; allowed: "
                             f"{self.range_text()}")
        return value

    def _choices(self, value: Any, path: str, fail: Fail) -> tuple[str, ...]:
        if not isinstance(value, (list, tuple)):
            raise fail(path, f"must be {self.type_text()}, got {display_value(value)}; allowed "
                             f"items: {self.range_text()}")
        allowed = self.allowed
        seen: list[str] = []
        for i, v in enumerate(value):
            if not isinstance(v, str) or v not in allowed:
                raise fail(_join(path, i), f"{display_value(v)} is not allowed; allowed: "
                                           f"{self.range_text()}")
            if v in seen:
                raise fail(_join(path, i), f"{show(v)} is repeated; each at most once")
            seen.append(v)
        if len(seen) < self.min_items:
            raise fail(path, f"is empty; allowed: one or more of "
                             f"{', '.join(toml_string(c) for c in allowed)}")
        return tuple(seen)


def suggest(word: str, allowed: Sequence[str]) -> str:
    """``; did you mean "x"?`` for a close match of ``word`` among ``allowed`` ("" if none)."""
    import difflib

    if len(word) > 100:
        return ""
    close = difflib.get_close_matches(word, list(allowed), n=1, cutoff=0.6)
    return f"; did you mean {toml_string(close[0])}?" if close else ""


# ---------------------------------------------------------------------------------------------
# Declaring keys
# ---------------------------------------------------------------------------------------------
# Each helper returns a Key; in a `table` class body its name is the field's, elsewhere (a law's
# PARAMETERS) it is given with `name=`.


def number(default: Any, doc: str, unit: str = "", lo: float | None = None,
           hi: float | None = None, *, lo_open: bool = False, hi_open: bool = False,
           name: str = "") -> Any:
    """A real number in ``[lo, hi]`` (bounds strict with ``lo_open``/``hi_open``)."""
    return Key(name, "float", default, doc, unit, lo, hi, lo_open, hi_open)


def integer(default: Any, doc: str, unit: str = "", lo: int | None = None,
            hi: int | None = None, *, name: str = "") -> Any:
    """An integer in ``[lo, hi]``."""
    return Key(name, "int", default, doc, unit, lo, hi)


def numbers(default: Any, doc: str, unit: str = "", lo: float | None = None,
            hi: float | None = None, *, length: int | None = 3, lo_open: bool = False,
            hi_open: bool = False, name: str = "") -> Any:
    """A list of ``length`` numbers (per axis ``[p, q, r]`` by default), each in the range."""
    return Key(name, "floats", default, doc, unit, lo, hi, lo_open, hi_open, length=length)


def flag(default: Any, doc: str, *, name: str = "") -> Any:
    """A boolean."""
    return Key(name, "bool", default, doc)


def text(default: Any, doc: str, *, kind: str = "str", name: str = "") -> Any:
    """A string: free text (``kind="str"``), a file name (``"name"``) or a folder (``"path"``)."""
    if kind not in ("str", "name", "path"):
        raise ValueError(f"text kind {kind!r}; allowed: str, name, path")
    return Key(name, kind, default, doc)


def choice(default: Any, allowed: tuple[str, ...] | Registry, doc: str, *,
           name: str = "") -> Any:
    """One string of ``allowed`` (a tuple, or a :class:`Registry` read when needed)."""
    return Key(name, "choice", default, doc, choices=allowed)


def choices(default: Any, allowed: tuple[str, ...] | Registry, doc: str, *, min_items: int = 0,
            name: str = "") -> Any:
    """Distinct strings of ``allowed``, at least ``min_items`` of them."""
    return Key(name, "choices", default, doc, choices=allowed, min_items=min_items)


def elements(element: type, default: Any, doc: str, *, name: str = "") -> Any:
    """An array of tables, each of the table class ``element`` (``[[commands.q]]``)."""
    return Key(name, "elements", default, doc, element=element)


@dataclass(frozen=True)
class _SubTable:
    cls: type


def subtable(cls: type) -> Any:
    """A field holding the nested table ``cls`` (a :func:`table` class), ``[outer.<field>]``."""
    return _SubTable(cls)


# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------

#: A cross-key check: ``check(root, ctx)`` raises ``ctx.error(key, message)`` if the values do
#: not go together (``root`` is the whole validated object, a scenario). ``ctx.given(key)`` says
#: whether a key was given (file or override).
Check = Callable[[Any, Any], None]


@dataclass(frozen=True, eq=False)
class Table:
    """What a :func:`table` class declares: its keys, sub-tables and cross-key checks.

    Attributes
    ----------
    name : str
        Its full name in the file (``trim``, ``atmosphere.turbulence``, ``adaptation.mrac``);
        ``""`` for the top level.
    title : str
        One line: what the table is.
    keys : tuple of Key
        Its keys, in the order of the documentation and of the resolved data.
    checks : tuple of callable
        Its cross-key checks (:data:`Check`), run in order once the whole object is built.
    subtables : tuple of (str, type)
        Its nested tables: the field's name and the table class it holds.
    nested : callable or None
        ``nested() -> tuple of Table``: sub-tables read from a registry when needed (the adaptive
        laws' ``[adaptation.<law>]``), held in the field ``nested_field`` as a mapping from the
        sub-table's last name to its :class:`Settings`.
    nested_field : str
        The field that holds the registry sub-tables' values.
    variants : mapping or None
        For an element table: the value of its first key (``kind``) -> the keys that variant
        uses.
    cls : type or None
        The table class (None for a table declared without one, a law's settings).
    """

    name: str
    title: str
    keys: tuple[Key, ...]
    checks: tuple[Check, ...] = ()
    subtables: tuple[tuple[str, type], ...] = ()
    nested: Callable[[], tuple[Table, ...]] | None = None
    nested_field: str = ""
    variants: Mapping[str, tuple[str, ...]] | None = None
    cls: type | None = None

    @property
    def key_names(self) -> tuple[str, ...]:
        return tuple(k.name for k in self.keys)

    @property
    def table_names(self) -> tuple[str, ...]:
        """The names of its nested tables, declared and from registries, as they appear under
        it in a file."""
        return (tuple(n for n, _ in self.subtables)
                + tuple(t.name.rsplit(".", 1)[-1] for t in self.nested_tables()))

    def key(self, name: str) -> Key:
        for k in self.keys:
            if k.name == name:
                return k
        raise KeyError(name)

    def nested_tables(self) -> tuple[Table, ...]:
        return self.nested() if self.nested is not None else ()

    def subtable(self, name: str) -> Table:
        """The declared nested table ``name``."""
        for n, cls in self.subtables:
            if n == name:
                return cls.__table__
        raise KeyError(name)

    def walk(self, registries: bool = True) -> Iterator[Table]:
        """This table, then each nested table (declared, then, with ``registries``, those read
        from registries), depth first."""
        yield self
        for _, cls in self.subtables:
            yield from cls.__table__.walk(registries)
        if registries:
            yield from self.nested_tables()


class Settings(Mapping[str, Any]):
    """The values of a table read from a registry (``[adaptation.<law>]``), read-only.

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
        raise AttributeError("settings are read-only")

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
    """What every table object has: its plain data (:meth:`to_dict`). Base of :func:`table`
    classes."""

    __table__: Table

    def to_dict(self) -> dict[str, Any]:
        """The table's values as plain data, in key order (nested tables after the keys); unset
        optional keys left out."""
        table = self.__table__
        out: dict[str, Any] = {}
        for key in table.keys:
            v = getattr(self, key.name)
            if v is None:
                continue
            if key.kind == "elements":
                out[key.name] = [e.to_dict() for e in v]
            elif isinstance(v, tuple):
                out[key.name] = list(v)
            else:
                out[key.name] = v
        for name, _ in table.subtables:
            out[name] = getattr(self, name).to_dict()
        if table.nested_field:
            for name, settings in getattr(self, table.nested_field).items():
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


def _field_default(key: Key) -> Any:
    """The dataclass default of a key's field: its plain value, None for an optional key; a key
    whose default is required, derived or read from elsewhere must be passed."""
    d = key.default
    if d is UNSET:
        return None
    if key.kind == "elements":
        return ()
    if d is REQUIRED or d is FILE_STEM or isinstance(d, Derived) or isinstance(key.choices,
                                                                               Registry):
        return dataclasses.MISSING
    return d


def table(name: str, title: str, *, checks: Sequence[Check] = (),
          nested: Callable[[], tuple[Table, ...]] | None = None, nested_field: str = "",
          variants: Mapping[str, tuple[str, ...]] | None = None) -> Callable[[type], type]:
    """Declare a table: the decorated class becomes a frozen, keyword-only dataclass.

    Each annotated attribute whose value is a :class:`Key` (from :func:`number`, :func:`choice`,
    ...) is a key of the table named after the attribute; one whose value is :func:`subtable` a
    nested table ``[name.<attribute>]``; other annotated attributes are plain dataclass fields
    (kept out of the table). The class gets ``__table__`` (its :class:`Table`) and the radian
    twin of each ``_deg``/``_deg_s`` number.

    Parameters
    ----------
    name : str
        The table's full name (``""`` for the top level).
    title : str
        One line: what it is.
    checks : sequence of callable
        Cross-key checks (:data:`Check`).
    nested, nested_field :
        Registry sub-tables and the field that holds their values (see :class:`Table`).
    variants : mapping, optional
        For an element table, the keys each value of its first key uses.
    """
    def wrap(cls: type) -> type:
        keys: list[Key] = []
        subs: list[tuple[str, type]] = []
        for field_name in inspect.get_annotations(cls):
            value = cls.__dict__.get(field_name, dataclasses.MISSING)
            if isinstance(value, Key):
                if value.name and value.name != field_name:
                    raise ValueError(f"{cls.__name__}.{field_name}: its key is named "
                                     f"{value.name!r}")
                key = dataclasses.replace(value, name=field_name)
                keys.append(key)
                setattr(cls, field_name, dataclasses.field(default=_field_default(key),
                                                           metadata={"key": key}))
            elif isinstance(value, _SubTable):
                full = f"{name}.{field_name}" if name else field_name
                if value.cls.__table__.name != full:
                    raise ValueError(f"{cls.__name__}.{field_name}: the nested table is declared "
                                     f"as {value.cls.__table__.name!r}, not {full!r}")
                subs.append((field_name, value.cls))
                setattr(cls, field_name, dataclasses.field(metadata={"table": value.cls}))
        for key in keys:
            twin = radian_name(key.name)
            if twin and key.is_number:
                setattr(cls, twin, _twin(key.name))
        out = dataclasses.dataclass(frozen=True, kw_only=True)(cls)
        out.__table__ = Table(name, title, tuple(keys), tuple(checks), tuple(subs), nested,
                              nested_field, variants, out)
        return out

    return wrap


def default_value(key: Key, values: Mapping[str, Any]) -> Any:
    """The default of ``key`` given the table's values so far (None for an unset optional key).

    Raises
    ------
    LookupError
        For a required key.
    """
    d = key.default_value
    if d is REQUIRED:
        raise LookupError(key.name)
    if d is UNSET:
        return None
    if isinstance(d, Derived):
        return d.compute(values)
    return d


def resolve(keys: Sequence[Key], given: Mapping[str, Any] | None, prefix: str, fail: Fail,
            what: str) -> dict[str, Any]:
    """A flat table's values with every key filled in: the given ones checked, the defaults of the
    others (for a law's settings, the margin analysis' inputs).

    Parameters
    ----------
    keys : sequence of Key
        The declaration (no ``elements``, ``FILE_STEM`` or derived defaults).
    given : mapping or None
        The values given, by key name.
    prefix : str
        The table's full name, for messages (``adaptation.sigma``).
    fail : callable
        :data:`Fail`.
    what : str
        What takes these keys, for the message about an unknown one (``the sigma law``).
    """
    given = dict(given or {})
    names = [k.name for k in keys]
    unknown = sorted(set(given) - set(names))
    if unknown:
        raise fail(prefix, f"unknown key(s) {', '.join(unknown)}; {what} takes "
                           + (", ".join(names) if names else "no keys"))
    out = {}
    for k in keys:
        path = f"{prefix}.{k.name}" if prefix else k.name
        out[k.name] = (k.check(given[k.name], path, fail) if k.name in given
                       else default_value(k, out))
    return out


# ---------------------------------------------------------------------------------------------
# JSON Schema
# ---------------------------------------------------------------------------------------------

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
    elif kind == "floats":
        out = {"type": "array", "items": _json_number(key, "number")}
        if key.length is not None:
            out.update(minItems=key.length, maxItems=key.length)
    elif kind == "choices":
        out = {"type": "array", "items": {"type": "string", "enum": list(key.allowed)},
               "uniqueItems": True}
        if key.min_items:
            out["minItems"] = key.min_items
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
