"""A parameter's declaration and its check: :class:`Key`, with the helpers that declare one."""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from gtm_adaptive.tomltext import display_value, number_text, toml_string

_DEG = math.pi / 180.0

__all__ = [
    "FILE_STEM", "KINDS", "NAME_MAX_BYTES", "REQUIRED", "UNSET", "Derived", "Fail", "Key",
    "Registered", "choice", "choices", "default_value", "deg_to_rad", "elements", "flag",
    "integer", "level", "name_problem", "number", "numbers", "radian_name", "resolve", "show",
    "strings", "suggest", "text",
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
class Registered:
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
    "level": "str | int",  # one of ``choices``, or an integer in [lo, hi] (a level or its index)
    "floats": "tuple[float, ...]",  # a list of ``length`` numbers (any length if None)
    "choices": "tuple[str, ...]",  # distinct strings from ``choices``, at least ``min_items``
    "strings": "tuple[str, ...]",  # a list of any strings (``--set`` overrides, column names)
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
        :data:`FILE_STEM`, a :class:`Derived`. A :class:`Registered` key's default comes from the
        registry.
    doc : str
        What it means (the documentation's text).
    unit : str
        Its unit ("" for none).
    lo, hi : float or None
        Range of the value, or of each item of a list (None: unbounded on that side).
    lo_open, hi_open : bool
        Strict bounds.
    choices : tuple of str or Registered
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
    choices: tuple[str, ...] | Registered = ()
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
        if isinstance(self.choices, Registered):
            return tuple(self.choices.names())
        return self.choices

    @property
    def default_value(self) -> Any:
        """The default, with a registry key's default read from its registry."""
        if isinstance(self.choices, Registered) and self.kind == "choice":
            return self.choices.default()
        return self.default

    @property
    def is_number(self) -> bool:
        return self.kind in ("float", "int", "floats")

    def range_text(self) -> str:
        """What values are allowed (``0 < x <= 3600``, ``one of "off", "fixed"``)."""
        if self.kind in ("choice", "choices"):
            return "one of " + ", ".join(f'"{c}"' for c in self.allowed)
        if self.kind == "level":
            return ("one of " + ", ".join(f'"{c}"' for c in self.allowed)
                    + f", or an integer {number_text(self.lo)} <= x <= {number_text(self.hi)}")
        if self.kind == "name":
            return (f"a file name of 1 to {NAME_MAX_BYTES} bytes (UTF-8) without \"/\", \"\\\", "
                    "\"..\" or control characters")
        if self.kind == "path":
            return "a folder name without NUL characters"
        if self.kind == "bool":
            return "true or false"
        if self.kind == "strings":
            return "a list of strings"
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
            "level": "a string or an integer",
            "floats": (f"a list of {self.length} numbers [p, q, r]" if self.length == 3
                       else f"a list of {self.length} numbers" if self.length
                       else "a list of numbers"),
            "choices": "a list of strings",
            "strings": "a list of strings",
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
        if kind == "level":
            if isinstance(value, int) and not isinstance(value, bool):
                if not self.in_range(value):
                    raise fail(path, f"{value} is out of range; allowed: {self.range_text()}")
                return value
            if not isinstance(value, str) or value not in self.allowed:
                raise fail(path, f"{display_value(value)} is not allowed; allowed: "
                                 f"{self.range_text()}"
                                 + (suggest(value, self.allowed) if isinstance(value, str)
                                    else ""))
            return value
        if kind == "floats":
            if not isinstance(value, (list, tuple)) or (
                    self.length is not None and len(value) != self.length):
                raise fail(path, f"must be {self.type_text()}, got {display_value(value)}; "
                                 f"allowed for each: {self.range_text()}{self._unit()}")
            return tuple(self._number(v, _join(path, i), fail, integer=False)
                         for i, v in enumerate(value))
        if kind == "choices":
            return self._choices(value, path, fail)
        if kind == "strings":
            if not isinstance(value, (list, tuple)) or not all(isinstance(v, str)
                                                               for v in value):
                raise fail(path, f"must be a list of strings, got {display_value(value)}")
            return tuple(self._string(v, _join(path, i), fail) for i, v in enumerate(value))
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


def choice(default: Any, allowed: tuple[str, ...] | Registered, doc: str, *,
           name: str = "") -> Any:
    """One string of ``allowed`` (a tuple, or a :class:`Registered` read when needed)."""
    return Key(name, "choice", default, doc, choices=allowed)


def level(default: Any, allowed: tuple[str, ...], lo: int, hi: int, doc: str, *,
          name: str = "") -> Any:
    """A named level of ``allowed`` or an integer index in ``[lo, hi]`` (a turbulence severity
    by name or by its row of a table)."""
    return Key(name, "level", default, doc, lo=lo, hi=hi, choices=allowed)


def choices(default: Any, allowed: tuple[str, ...] | Registered, doc: str, *, min_items: int = 0,
            name: str = "") -> Any:
    """Distinct strings of ``allowed``, at least ``min_items`` of them."""
    return Key(name, "choices", default, doc, choices=allowed, min_items=min_items)


def strings(default: Any, doc: str, *, name: str = "") -> Any:
    """A list of any strings."""
    return Key(name, "strings", default, doc)


def elements(element: type, default: Any, doc: str, *, name: str = "") -> Any:
    """An array of tables, each of the table class ``element`` (``[[commands.q]]``)."""
    return Key(name, "elements", default, doc, element=element)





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
