"""One way to declare and check a parameter: :class:`Key`, and tables of keys as dataclasses.

========================  ==========================================================
``keys``                  :class:`Key`, its check and message, the helpers that declare one
``tables``                :func:`table`: tables of keys as frozen dataclasses, nested tables
``jsonschema``            the JSON Schema of a table (for editors)
========================  ==========================================================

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

It sits below everything but the bottom layer: the FCC's laws, the analyses and the scenario
all declare with it.
"""

from gtm_adaptive.parameters.jsonschema import json_schema, key_schema, table_schema
from gtm_adaptive.parameters.keys import (
    FILE_STEM,
    KINDS,
    NAME_MAX_BYTES,
    REQUIRED,
    UNSET,
    Derived,
    Fail,
    Key,
    Registered,
    choice,
    choices,
    default_value,
    deg_to_rad,
    elements,
    flag,
    integer,
    level,
    name_problem,
    number,
    numbers,
    radian_name,
    resolve,
    show,
    strings,
    suggest,
    text,
)
from gtm_adaptive.parameters.tables import Settings, Table, TableObject, subtable, table

__all__ = [
    "FILE_STEM", "KINDS", "NAME_MAX_BYTES", "REQUIRED", "UNSET", "Derived", "Fail", "Key",
    "Registered", "Settings", "Table", "TableObject", "choice", "choices", "default_value",
    "deg_to_rad", "elements", "flag", "integer", "json_schema", "key_schema", "level",
    "name_problem", "number", "numbers", "radian_name", "resolve", "show", "strings", "subtable", "suggest",
    "table", "table_schema", "text",
]

