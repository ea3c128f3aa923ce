"""Scenario files: what a flight is (trim, damage, commands, controller, outputs), in TOML.

A scenario is a TOML file under ``scenarios/`` (the keys, units, defaults and ranges are listed in
``scenarios/README.md``). :func:`load_scenario` reads one, fills in every default, checks every
key, type and range (and the checks that involve several keys), and returns a frozen
:class:`Scenario`. Any problem raises :class:`~gtm_adaptive.errors.ScenarioError` whose message
names the file, the full key (``controller.reference_model_rad_s[1]``), what was given and what is
allowed.

Human-facing angles and rates in the file are in degrees and deg/s with the unit in the key name
(``amplitude_deg_s``); the table objects also expose them in radians (``amplitude_rad_s``),
converted by :func:`deg_to_rad` only. Per-axis lists are always ordered ``[p, q, r]`` (roll,
pitch, yaw).

Command-line overrides (``--set key.sub=value``) are strings ``dotted.key=value``; the value is read
as a TOML value (``0.1``, ``true``, ``"fixed"``, ``[1.0, 2.0]``) and text that is not TOML is taken
as a string (``adaptation.mode=fixed``). An element of a list is addressed by its index
(``adaptation.gamma[1]=500``, ``commands.q[0].amplitude_deg_s=5``). Overrides are applied to the
file's contents before validation, so they pass the same checks.

The package, one job a module:

========================  ==========================================================
``tables``                the schema: every table as a dataclass of keys
                          (:mod:`gtm_adaptive.parameters`), derived values, checks
``validate``              parsed data to a :class:`Scenario`, with one-line messages
``overrides``             ``--set`` strings
``loading``               files and text: size, nesting, TOML, then the two above
``nesting``               how deep a document may nest, checked without recursion
``docs``                  the key tables of ``scenarios/README.md``, from the schema
``seeds``                 every random draw of a scenario, seeded from one integer
========================  ==========================================================
"""

from __future__ import annotations

from gtm_adaptive.parameters import Key, Settings, Table, deg_to_rad
from gtm_adaptive.scenario.loading import (
    MAX_FILE_BYTES,
    default_scenario_path,
    load_scenario,
    parse_scenario,
    shipped_scenarios,
)
from gtm_adaptive.scenario.seeds import SEED_KEYS, is_disturbed, seed_overrides
from gtm_adaptive.scenario.tables import (
    AXES,
    DEFAULT_SCENARIO,
    Adaptation,
    Aircraft,
    Atmosphere,
    CommandElement,
    Commands,
    Controller,
    Damage,
    Limits,
    Outputs,
    Scenario,
    Sensors,
    Trim,
    Tuner,
    schema,
)
from gtm_adaptive.tomltext import to_toml

__all__: list[str] = [
    "AXES",
    "DEFAULT_SCENARIO",
    "MAX_FILE_BYTES",
    "SEED_KEYS",
    "Adaptation",
    "Aircraft",
    "Atmosphere",
    "CommandElement",
    "Commands",
    "Controller",
    "Damage",
    "Key",
    "Limits",
    "Outputs",
    "Scenario",
    "Sensors",
    "Settings",
    "Table",
    "Trim",
    "Tuner",
    "default_scenario_path",
    "deg_to_rad",
    "is_disturbed",
    "load_scenario",
    "parse_scenario",
    "schema",
    "seed_overrides",
    "shipped_scenarios",
    "to_toml",
]
