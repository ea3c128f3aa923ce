"""Tables of keys as frozen dataclasses (:func:`table`), nested tables, and their plain data."""

from __future__ import annotations

import dataclasses
import inspect
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from gtm_adaptive.parameters.keys import (
    FILE_STEM,
    REQUIRED,
    UNSET,
    Derived,
    Key,
    Registered,
    deg_to_rad,
    radian_name,
)

# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _SubTable:
    cls: type


def subtable(cls: type) -> Any:
    """A field holding the nested table ``cls`` (a :func:`table` class), ``[outer.<field>]``."""
    return _SubTable(cls)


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
                                                                               Registered):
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
