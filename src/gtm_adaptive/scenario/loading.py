"""Loading: a scenario file (or TOML text) and its overrides to a validated scenario.

:func:`load_scenario` reads only a regular file of at most :data:`MAX_FILE_BYTES`;
:func:`parse_scenario` refuses text that nests deeper than any scenario key before ``tomllib``
parses it (see :mod:`gtm_adaptive.scenario.nesting`), applies the overrides
(:mod:`gtm_adaptive.scenario.overrides`) and validates (:mod:`gtm_adaptive.scenario.validate`).
"""

from __future__ import annotations

import tomllib
from collections.abc import Sequence
from pathlib import Path

from gtm_adaptive import paths
from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import nesting
from gtm_adaptive.scenario.overrides import apply_override
from gtm_adaptive.scenario.tables import DEFAULT_SCENARIO, Scenario, max_nesting
from gtm_adaptive.scenario.validate import Context, build, refuse_deep
from gtm_adaptive.tomltext import display_text

#: Largest scenario file read (the shipped ones are about 2 kB).
MAX_FILE_BYTES = 1 << 20


def default_scenario_path() -> Path:
    """The default scenario: ``scenarios/damaged_metrics_driven.toml``."""
    return scenarios_dir() / DEFAULT_SCENARIO


def shipped_scenarios() -> list[str]:
    """File names of the scenarios shipped in ``scenarios/``."""
    try:
        return sorted(f.name for f in scenarios_dir().glob("*.toml"))
    except FileNotFoundError:
        return []


def read_scenario_file(path: str | Path) -> str:
    """The text of a scenario file: a regular file of at most :data:`MAX_FILE_BYTES`, UTF-8
    (read by :func:`gtm_adaptive.paths.read_text`, as every input file is).

    Raises
    ------
    ScenarioError
        The file is missing, not a regular file (a device, a pipe, a directory), too large,
        unreadable or not UTF-8 text; the message names it and what is allowed.
    """
    return paths.read_text(
        path, "scenario file", ScenarioError, max_bytes=MAX_FILE_BYTES,
        shown_as=display_text(repr(str(path))),
        missing=f"; shipped scenarios are in {scenarios_dir()}: "
                f"{', '.join(shipped_scenarios())}")


def load_scenario(path: str | Path, overrides: Sequence[str] = ()) -> Scenario:
    """Read, check and complete a scenario file.

    Parameters
    ----------
    path : str or Path
        The TOML file: a regular file of at most 1 MiB.
    overrides : sequence of str
        ``dotted.key=value`` strings (``--set``), applied in order before validation.

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioError
        The file is missing, unreadable, not a regular file or too large, is not valid TOML, or
        a key, type, range or combination of values is not allowed.
    """
    text = read_scenario_file(path)
    return parse_scenario(text, source=str(path), overrides=overrides)


def parse_scenario(
    text: str, *, source: str = "<string>", overrides: Sequence[str] = ()
) -> Scenario:
    """Check and complete a scenario given as TOML text.

    Parameters
    ----------
    text : str
        The TOML text.
    source : str
        Where the text came from (for messages); its stem is the default ``name``.
    overrides : sequence of str
        ``dotted.key=value`` strings, applied in order before validation.

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioError
        For text that is too long, nests too deep, is not TOML, or does not validate.
    """
    shown = display_text(source)
    if len(text) > MAX_FILE_BYTES:
        raise ScenarioError(f"{shown}: the text is {len(text)} characters; allowed: at most "
                            f"{MAX_FILE_BYTES}")
    limit = max_nesting()
    where = nesting.overflow(text, limit - 1, limit)
    if where is not None:
        line, what = where
        if what == "brackets":
            raise ScenarioError(f"{shown}: line {line}: arrays and inline tables nest deeper "
                                f"than {limit - 1}; allowed: at most {limit - 1}, as in "
                                "commands = {q = [{kind = \"step\", ...}]}")
        raise ScenarioError(f"{shown}: line {line}: a dotted key or table header has more than "
                            f"{limit} parts; allowed: at most {limit} (a scenario nests at most "
                            f"{limit} levels, as commands.<axis>[i].<key>)")
    try:
        raw = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, ValueError) as exc:
        raise ScenarioError(f"{shown}: not valid TOML: {display_text(str(exc))}") from None
    except RecursionError:  # not expected after the scan above; refused all the same
        raise ScenarioError(f"{shown}: not valid TOML: nested too deep") from None
    ctx = Context(source)
    refuse_deep(raw, ctx)
    for item in overrides:
        apply_override(raw, item, ctx)
    return build(raw, ctx, text, tuple(overrides))
