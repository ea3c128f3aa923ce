"""The campaign file: base scenario, axes, how they combine, what is measured; and its cases.

A campaign file is TOML::

    name = "damage_severity"              # default: the file's stem
    description = "..."
    scenario = "../damaged_metrics_driven.toml"   # relative to this file, or absolute
    measure = ["fly", "delay_margin"]     # any of MEASURES; default ["fly"]
    set = ["duration_s=30"]               # overrides applied to every case (as --set)
    combine = "grid"                      # grid | random | latin_hypercube
    n = 64                                # cases drawn (random, latin_hypercube)
    seed = 0                              # seed of the draw (random, latin_hypercube)
    keep_logs = false                     # keep each case's MCAP log in DIR/logs/ (fly)

    [[axes]]                              # one table per swept key
    key = "damage.severity"               # any scenario key, as --set names it
    values = [0.0, 0.5, 1.0]              # a list, or "all" (every value a choice key allows)
    # or a range: start, stop and one of step / count (grid), or start and stop alone (drawn
    # uniformly; integers when both are integers); scale = "log" spaces or draws
    # logarithmically
    label = "severity"                    # name in the report (default: the key)

    [delay_margin]                        # options of the delay_margin measure
    resolution_s = 0.005
    max_delay_s = 0.5
    plant = "jsbsim"
    seeds = 20                            # in disturbed air: one search per seed 0 .. N-1

    [margins]
    axis = "q"                            # default: the scenario's first tuner axis

    [report]
    metrics = ["delay_margin.tolerated_delay_s"]   # columns drawn, by JSON path or by the
                                                   # table's name (default: by measure)

A **grid** is every combination of the axes' values, the first axis varying slowest. **random**
draws each axis independently, ``n`` times; **latin_hypercube** splits each axis into ``n``
equal strata and draws one value in each, in a random order per axis (a list or a stepped range
is split by its items). Both draw from ``numpy.random.default_rng(seed)``, axis after axis.

Each case is the base scenario with the campaign's ``set`` and the case's axis values applied as
``--set`` overrides; every case is validated (:func:`gtm_adaptive.scenario.parse_scenario`)
before anything runs. A case is identified by a digest of its resolved scenario and its measures
(with their options), so the same flight measured the same way is the same case, in any campaign.
``keep_logs`` is not part of it: keeping a case's log does not change what the case measures
(:mod:`gtm_adaptive.campaign.logs`).
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import tomllib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gtm_adaptive import paths
from gtm_adaptive.campaign import keys as K
from gtm_adaptive.campaign.keys import (  # noqa: F401  (the campaign's constants, re-exported)
    COMBINE,
    DEFAULT_MAX_DELAY_S,
    DEFAULT_RESOLUTION_S,
    MAX_CASES,
    MAX_DELAY_LIMIT_S,
    MAX_SEEDS,
    MEASURES,
)
from gtm_adaptive.errors import ScenarioError, UserError
from gtm_adaptive.parameters import FILE_STEM, REQUIRED, UNSET, Key
from gtm_adaptive.scenario import Scenario, nesting, parse_scenario, schema, to_toml
from gtm_adaptive.scenario.loading import read_scenario_file
from gtm_adaptive.scenario.overrides import path_parts
from gtm_adaptive.tomltext import display_text

#: The largest campaign file read (the shipped ones are about 1 kB).
MAX_FILE_BYTES = 1 << 20
#: How deep a campaign file's arrays and inline tables may nest (a list-valued axis written
#: inline, ``axes = [{key = "tuner.axes", values = [["p", "q"]]}]``, takes 3), and the most
#: parts of a dotted key or table header; deeper text is refused before it is parsed.
MAX_NESTING = 8
MAX_KEY_PARTS = 4

_AXIS_KEYS = ("key", "values", "start", "stop", "step", "count", "scale", "label")


def _option_keys(raw: dict, ck) -> dict[str, tuple[str, ...]]:
    """The option tables a campaign file may have: each measure's with options, and
    ``[report]``. A plugin's measure that cannot be loaded is refused when the file names it,
    and has no table otherwise."""
    named = raw.get("measure")
    used = set(raw) | {m for m in (named if isinstance(named, list) else [named])
                       if isinstance(m, str)}
    out = {}
    for name in MEASURES.names():
        try:
            keys = MEASURES.get(name).option_names()
        except Exception as exc:  # noqa: BLE001 - an installed plugin's fault, named
            if name in used:
                raise ck.error("measure", f"{json.dumps(name)} cannot be loaded: "
                               f"{type(exc).__name__}: {exc}") from None
            keys = ()
        if keys:
            out[name] = keys
    return {**out, "report": ("metrics",)}


def _top_keys(tables) -> tuple[str, ...]:
    return ("name", "description", "scenario", "measure", "set", "combine", "n", "seed",
            "keep_logs", "axes", *tables)

__all__ = ["COMBINE", "MEASURES", "Axis", "Campaign", "CampaignError", "Case", "load_campaign",
           "parse_campaign", "path_parts", "toml_value", "value_at"]


class CampaignError(UserError):
    """A campaign file that does not validate, or a case of it whose scenario does not (the
    message is one line, whatever the values it quotes)."""

    def __init__(self, message: str = "") -> None:
        super().__init__(str(message).replace("\r", "\\r").replace("\n", "\\n"))


# ---------------------------------------------------------------------------------------------
# values and paths


def toml_value(value: Any) -> str:
    """A value as the TOML text of an override (``0.5``, ``"fixed"``, ``[1.0, 2.0]``); a value
    that TOML writes only as a table (an object, a list of objects) as one line of JSON."""
    text = to_toml({"v": value}).strip()
    if text.startswith("v = ") and "\n" not in text:
        return text[len("v = "):]
    return json.dumps(value, default=str)


def _got(value: Any, limit: int = 80) -> str:
    """A value as a message shows it: :func:`toml_value`, cut to ``limit`` characters."""
    text = toml_value(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def value_at(data: Any, key: str) -> Any:
    """The value at a dotted key of plain data (None when absent)."""
    node = data
    for part in path_parts(key) or ():
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            return None
    return node


def flatten(data: Any, prefix: str = "") -> dict[str, Any]:
    """Plain data as ``{dotted.key[i]: leaf}``: tables by ``.``, list items by ``[i]``."""
    out: dict[str, Any] = {}
    if isinstance(data, dict):
        for k, v in data.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else str(k)))
    elif isinstance(data, (list, tuple)) and data:
        for i, v in enumerate(data):
            out.update(flatten(v, f"{prefix}[{i}]"))
    else:
        out[prefix] = list(data) if isinstance(data, tuple) else data
    return out


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _clean(v: float) -> float:
    """A computed grid value without its rounding noise (0.30000000000000004 -> 0.3)."""
    return float(f"{v:.12g}")


# ---------------------------------------------------------------------------------------------
# the campaign


@dataclass(frozen=True)
class Axis:
    """One swept key: a list of values, or a range (``start``, ``stop``) with a step or a count.

    ``values`` is None for a continuous range (drawn by ``random`` or ``latin_hypercube``).
    """

    key: str
    label: str
    values: tuple | None
    start: float | int | None = None
    stop: float | int | None = None
    scale: str = "linear"

    @property
    def integer(self) -> bool:
        return isinstance(self.start, int) and isinstance(self.stop, int)

    def draw(self, u: np.ndarray) -> list:
        """Values at the quantiles ``u`` in [0, 1): items of the list, or points of the range."""
        if self.values is not None:
            idx = np.minimum((u * len(self.values)).astype(int), len(self.values) - 1)
            return [self.values[i] for i in idx]
        lo, hi = self.start, self.stop
        if self.integer:
            return [int(lo + min(math.floor(x * (hi - lo + 1)), hi - lo)) for x in u]
        if self.scale == "log":
            return [float(math.exp(math.log(lo) + x * (math.log(hi) - math.log(lo)))) for x in u]
        return [float(lo + x * (hi - lo)) for x in u]


@dataclass(frozen=True)
class Case:
    """One flight of a campaign, validated.

    Attributes
    ----------
    index : int
        Its place in the campaign (0-based).
    id : str
        Digest of the resolved scenario and the measures with their options.
    values : dict
        The axis values, by key, as the campaign gives them.
    overrides : tuple of str
        The ``--set`` strings that make the case from the base scenario (the campaign's ``set``
        first): ``gtm-adaptive fly BASE --set ...`` flies it alone.
    scenario : Scenario
        The validated scenario.
    """

    index: int
    id: str
    values: dict
    overrides: tuple[str, ...]
    scenario: Scenario = field(repr=False, compare=False)

    @property
    def label(self) -> str:
        return ", ".join(f"{k}={toml_value(v)}" for k, v in self.values.items())


@dataclass
class Campaign:
    """A checked campaign file (see the module docstring); :meth:`cases` expands it."""

    name: str
    description: str
    source: str
    text: str
    scenario_path: Path
    scenario_text: str
    measures: tuple[str, ...]
    options: dict[str, dict]
    overrides: tuple[str, ...]
    axes: tuple[Axis, ...]
    combine: str
    n: int | None
    seed: int
    report: dict
    keep_logs: bool = False
    _cases: list[Case] | None = field(default=None, repr=False)

    # -- cases ---------------------------------------------------------------------------------
    def assignments(self) -> list[dict]:
        """Each case's axis values, in campaign order (before validation and de-duplication)."""
        return list(self.iter_assignments())

    def count(self) -> int:
        """How many assignments the campaign makes (cases before de-duplication)."""
        if not self.axes:
            return 1
        if self.combine == "grid":
            return math.prod(len(a.values) for a in self.axes)
        return int(self.n)

    def iter_assignments(self) -> Iterator[dict]:
        """:meth:`assignments` one at a time (a grid is never held whole)."""
        keys = [a.key for a in self.axes]
        if not self.axes:
            yield {}
            return
        if self.combine == "grid":
            for combo in itertools.product(*(a.values for a in self.axes)):
                yield dict(zip(keys, combo))
            return
        rng = np.random.default_rng(self.seed)
        columns = []
        for axis in self.axes:
            if self.combine == "random":
                u = rng.random(self.n)
            else:
                u = (rng.permutation(self.n) + rng.random(self.n)) / self.n
            columns.append(axis.draw(u))
        for row in zip(*columns):
            yield dict(zip(keys, row))

    def measure_spec(self) -> dict:
        """The measures with their options: part of every case's digest."""
        return {m: dict(self.options.get(m, {})) for m in self.measures}

    def base(self) -> Scenario:
        """The base scenario as its file gives it (without the campaign's ``set``)."""
        return parse_scenario(self.scenario_text, source=str(self.scenario_path))

    def cases(self, progress=None) -> list[Case]:
        """Every case, validated; cases with the same digest are one case (the first kept).

        Parameters
        ----------
        progress : callable, optional
            ``progress(done, total)`` as the assignments are validated.

        Raises
        ------
        CampaignError
            A case whose scenario or measure options do not validate; the message names the
            campaign, the case and the scenario key.
        """
        if self._cases is None:
            self._cases = list(self.iter_cases(progress))
        return self._cases

    def iter_cases(self, progress=None) -> Iterator[Case]:
        """:meth:`cases` one at a time, each validated as it comes and none kept (a dry run
        lists a large campaign at once, in little memory)."""
        if self._cases is not None:
            yield from self._cases
            return
        spec = self.measure_spec()
        seen: set[str] = set()
        total = self.count()
        index = 0
        for i, values in enumerate(self.iter_assignments()):
            overrides = (*self.overrides,
                         *(f"{k}={toml_value(v)}" for k, v in values.items()))
            where = (f"{paths.shown(self.source)}: case {i + 1} of {total}"
                     + (f" ({', '.join(f'{k}={toml_value(v)}' for k, v in values.items())})"
                        if values else ""))
            try:
                sc = parse_scenario(self.scenario_text, source=str(self.scenario_path),
                                    overrides=overrides)
            except ScenarioError as exc:
                raise CampaignError(f"{where}: {exc}") from None
            self._check_case_options(sc, where)
            if progress is not None:
                progress(i + 1, total)
            digest = case_digest(sc, spec)
            if digest in seen:
                continue
            seen.add(digest)
            yield Case(index, digest, values, overrides, sc)
            index += 1

    def _check_case_options(self, sc: Scenario, where: str) -> None:
        for name in self.measures:
            check = MEASURES.get(name).check_case
            problem = check(sc, self.options.get(name, {})) if check is not None else None
            if problem:
                raise CampaignError(f"{where}: {problem}")

    def scenario_columns(self, cases: list[Case] | None = None) -> list[str]:
        """Scenario keys the table holds: the axes, then every other resolved key (flattened)
        whose value differs from the base scenario's in some case."""
        cases = self.cases() if cases is None else cases
        base = flatten(self.base().resolved())
        covered = [a.key for a in self.axes]
        extra: dict[str, None] = {}
        for case in cases:
            for k, v in flatten(case.scenario.resolved()).items():
                if k in ("name",) or any(k == a or k.startswith((a + ".", a + "["))
                                         for a in covered):
                    continue
                if base.get(k, _MISSING) != v:
                    extra.setdefault(k, None)
        return [*covered, *extra]

    def to_dict(self) -> dict:
        """The campaign as plain data (``campaign.json`` in the output folder)."""
        return {
            "name": self.name, "description": self.description, "source": self.source,
            "scenario": str(self.scenario_path), "measures": list(self.measures),
            "options": self.measure_spec(), "set": list(self.overrides),
            "combine": self.combine, "n": self.n, "seed": self.seed,
            "keep_logs": self.keep_logs,
            "axes": [{"key": a.key, "label": a.label,
                      "values": list(a.values) if a.values is not None else None,
                      "start": a.start, "stop": a.stop, "scale": a.scale} for a in self.axes],
            "report": dict(self.report),
        }


_MISSING = object()


def case_digest(scenario: Scenario, measure_spec: dict) -> str:
    """The key of a case: a digest of its resolved scenario and its measures with options."""
    blob = json.dumps({"scenario": scenario.to_toml(), "measures": measure_spec},
                      sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


# ---------------------------------------------------------------------------------------------
# loading and checks


def load_campaign(path: str | Path) -> Campaign:
    """Read and check a campaign file (its cases are checked by :meth:`Campaign.cases`).

    The file, like its base scenario, is read as every input file is
    (:func:`gtm_adaptive.paths.read_text`): a regular file of at most :data:`MAX_FILE_BYTES`.

    Raises
    ------
    CampaignError
        The file is missing or unreadable, is not a regular file, is not TOML, or a key or
        value is not allowed; the message names the file and the key.
    """
    p = Path(path)
    text = paths.read_text(p, "campaign file", CampaignError, max_bytes=MAX_FILE_BYTES,
                           shown_as=repr(str(p)))
    return parse_campaign(text, source=str(p), base_dir=p.resolve().parent)


def _suggest(word: str, allowed) -> str:
    close = difflib.get_close_matches(word, list(allowed), n=1, cutoff=0.6)
    return f"; did you mean {json.dumps(close[0])}?" if close else ""


class _Checker:
    """Reads a campaign file's values, each checked by its declaration
    (:mod:`gtm_adaptive.campaign.keys`) as a scenario's are, naming the file and the key."""

    def __init__(self, source: str) -> None:
        self.source = source

    def error(self, key: str, message: str) -> CampaignError:
        return CampaignError(f"{self.source}: {key}: {message}")

    def keys(self, table: dict, allowed, prefix: str, what: str) -> None:
        for k in table:
            if k not in allowed:
                raise self.error(f"{prefix}{k}", f"unknown key; allowed keys in {what}: "
                                 f"{', '.join(allowed)}{_suggest(k, allowed)}")

    def value(self, table: dict, key: Key, prefix: str = ""):
        """The checked value of ``key`` in ``table``, or its default (None when it has none).
        An integer given for a number stays an integer (a range of integers is drawn as
        integers)."""
        if key.name not in table:
            d = key.default_value
            return None if d in (REQUIRED, UNSET, FILE_STEM) else d
        v = table[key.name]
        checked = key.check(v, prefix + key.name, self.error)
        return v if key.kind == "float" and type(v) is int else checked


def _schema_key(key: str):
    """The scenario schema entry of a dotted key (None for list items and unknown keys)."""
    parts = path_parts(key)
    if not parts or not all(isinstance(p, str) for p in parts):
        return None
    table, name = (".".join(parts[:-1]), parts[-1])
    for k in schema().get(table, ()):
        if k.name == name:
            return k
    return None


def _axis(ck: _Checker, raw: Any, i: int, combine: str) -> Axis:
    prefix = f"axes[{i}]."
    if not isinstance(raw, dict):
        raise ck.error(f"axes[{i}]", "must be a table ([[axes]] with key and values, or key, "
                       f"start, stop and step or count), got {_got(raw)}")
    ck.keys(raw, _AXIS_KEYS, prefix, "an axis")
    key = ck.value(raw, K.key(K.AXIS, "key"), prefix)
    if not key:
        raise ck.error(prefix + "key", "is required: the scenario key to sweep, as --set names "
                       "it (e.g. damage.severity, trim.mach, commands.q[0].amplitude_deg_s)")
    if path_parts(key) is None:
        raise ck.error(prefix + "key", f"{json.dumps(key)} is not a key; use dotted names with "
                       "optional [index], as --set does")
    label = ck.value(raw, K.key(K.AXIS, "label"), prefix) or key
    scale = ck.value(raw, K.key(K.AXIS, "scale"), prefix)
    has_range = any(k in raw for k in ("start", "stop", "step", "count"))
    if "values" in raw:
        if has_range:
            raise ck.error(prefix + "values", "is given with a range (start, stop, step, "
                           "count); allowed: values, or a range, not both")
        values = raw["values"]
        if values == "all":
            entry = _schema_key(key)
            if entry is None or entry.kind != "choice":
                raise ck.error(prefix + "values", f"\"all\" needs a key with a fixed set of "
                               f"allowed values (a choice such as adaptation.law or "
                               f"damage.case); {key} is not one")
            values = list(entry.allowed)  # the registry's names, read now
        if not isinstance(values, list) or not values:
            raise ck.error(prefix + "values", f"must be a non-empty list (or \"all\"), got "
                           f"{_got(values)}")
        for j, v in enumerate(values):
            if isinstance(v, dict) or (isinstance(v, list) and any(isinstance(x, (dict, list))
                                                                   for x in v)):
                raise ck.error(f"{prefix}values[{j}]", "must be a number, string, boolean or "
                               "a list of those")
        return Axis(key, label, tuple(values), scale=scale)
    if not has_range:
        raise ck.error(prefix + "values", "is required: a list of values, \"all\", or a range "
                       "(start, stop, and step or count)")
    for k in ("start", "stop"):
        if k not in raw:
            raise ck.error(prefix + k, "is required for a range (start, stop, and step or "
                           "count; or start and stop alone for random sampling)")
    start = ck.value(raw, K.key(K.AXIS, "start"), prefix)
    stop = ck.value(raw, K.key(K.AXIS, "stop"), prefix)
    if not stop > start:
        raise ck.error(prefix + "stop", f"{stop!r} is not above start = {start!r}; allowed: "
                       "start < stop")
    if scale == "log" and not start > 0:
        raise ck.error(prefix + "start", f"{start!r}: a log scale needs start > 0")
    if "step" in raw and "count" in raw:
        raise ck.error(prefix + "count", "is given with step; allowed: one of step and count")
    if "step" in raw:
        if scale == "log":
            raise ck.error(prefix + "step", "a log scale takes count, not step")
        step = ck.value(raw, K.key(K.AXIS, "step"), prefix)
        span = (float(stop) - float(start)) / float(step)  # inf for a range beyond a double
        if not span + 1 <= MAX_CASES:
            many = f"{span + 1:.3g}" if math.isfinite(span) else "more"
            raise ck.error(prefix + "step", f"gives {many} values from {start!r} to {stop!r} "
                           f"by {step!r}; allowed: at most {MAX_CASES}")
        m = math.floor((stop - start) / step + 1e-9) + 1
        integer = all(isinstance(x, int) for x in (start, step))
        values = tuple(start + j * step if integer else _clean(start + j * step)
                       for j in range(m))
        return Axis(key, label, values, start, stop, scale)
    if "count" in raw:
        count = ck.value(raw, K.key(K.AXIS, "count"), prefix)
        if count > MAX_CASES:
            raise ck.error(prefix + "count", f"{count}; allowed: at most {MAX_CASES}")
        if scale == "log":
            grid = np.geomspace(start, stop, count) if count > 1 else np.array([start])
        else:
            grid = np.linspace(start, stop, count) if count > 1 else np.array([start])
        return Axis(key, label, tuple(_clean(float(x)) for x in grid), start, stop, scale)
    if combine == "grid":
        raise ck.error(prefix + "step", "a grid needs the range's step or count (start and "
                       "stop alone are for combine = \"random\" or \"latin_hypercube\")")
    return Axis(key, label, None, start, stop, scale)


def parse_campaign(text: str, *, source: str = "<string>",
                   base_dir: str | Path | None = None) -> Campaign:
    """Check a campaign given as TOML text; ``scenario`` is resolved against ``base_dir``.

    Raises
    ------
    CampaignError
        Not TOML, an unknown key, a wrong type or value, a missing or unreadable base scenario.
    """
    shown = paths.shown(source)  # a file name with control characters is quoted
    ck = _Checker(shown)
    if len(text) > MAX_FILE_BYTES:
        raise CampaignError(f"{shown}: the text is {len(text)} characters; allowed: at most "
                            f"{MAX_FILE_BYTES}")
    deep = nesting.overflow(text, MAX_NESTING, MAX_KEY_PARTS)
    if deep is not None:
        line, what = deep
        raise CampaignError(
            f"{shown}: line {line}: " + (
                f"arrays and inline tables nest deeper than {MAX_NESTING}; allowed: at most "
                f"{MAX_NESTING}" if what == "brackets" else
                f"a dotted key or table header has more than {MAX_KEY_PARTS} parts; allowed: at "
                f"most {MAX_KEY_PARTS} (a campaign nests at most as [[axes]] or "
                "[delay_margin])"))
    try:
        raw = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, ValueError, RecursionError) as exc:
        raise CampaignError(f"{shown}: not valid TOML: {display_text(str(exc))}") from None
    tables = _option_keys(raw, ck)
    ck.keys(raw, _top_keys(tables), "", "a campaign")
    for table, allowed in tables.items():
        if table in raw:
            if not isinstance(raw[table], dict):
                raise ck.error(table, f"must be a table ([{table}]), got {_got(raw[table])}")
            ck.keys(raw[table], allowed, f"{table}.", f"[{table}]")
    name = ck.value(raw, K.key(K.TOP, "name"))
    stem = Path(source).stem if source != "<string>" else "campaign"
    bad = next((c for c in (stem if name is None else name) if not c.isprintable()), None)
    if bad is not None:  # as a scenario's name: it reaches the terminal and the report
        what = f"{display_text(name)}" if name is not None else \
            f"the default name, the file's stem {display_text(stem)},"
        raise ck.error("name", f"{what} holds the control character U+{ord(bad):04X}; allowed: "
                       "printable text" + ("" if name is not None else "; give a name"))
    name = name or stem
    description = ck.value(raw, K.key(K.TOP, "description")) or ""
    scen = ck.value(raw, K.key(K.TOP, "scenario"))
    if not scen:
        raise ck.error("scenario", "is required: the base scenario file, relative to the "
                       "campaign file or absolute")
    scenario_path = Path(scen)
    if not scenario_path.is_absolute():
        scenario_path = Path(base_dir or ".") / scenario_path
    try:
        scenario_text = read_scenario_file(scenario_path)  # as fly reads it
    except ScenarioError as exc:
        raise ck.error("scenario", str(exc)) from None
    try:
        scenario_path = scenario_path.resolve()
    except (OSError, RuntimeError) as exc:  # a loop of links
        raise ck.error("scenario", f"{display_text(scen)} cannot be resolved: {exc}") from None

    if isinstance(raw.get("measure"), str):  # one measure may be given as a string
        raw = {**raw, "measure": [raw["measure"]]}
    measures = ck.value(raw, K.key(K.TOP, "measure"))
    overrides = ck.value(raw, K.key(K.TOP, "set"))
    known = MEASURES.names()
    for i, item in enumerate(overrides):
        if "=" not in item:
            raise ck.error(f"set[{i}]", f"{json.dumps(item)} is not key=value (e.g. "
                           "\"duration_s=30\")")
    combine = ck.value(raw, K.key(K.TOP, "combine"))
    n = ck.value(raw, K.key(K.TOP, "n"))
    seed = ck.value(raw, K.key(K.TOP, "seed"))
    keep_logs = ck.value(raw, K.key(K.TOP, "keep_logs"))
    if keep_logs and "fly" not in measures:
        raise ck.error("keep_logs", f"keeps the MCAP logs of the \"fly\" measure, which this "
                       f"campaign does not take (measure = {toml_value(list(measures))}); add "
                       "\"fly\" to measure")
    if combine != "grid" and n is None:
        raise ck.error("n", f"is required with combine = {json.dumps(combine)}: the number of "
                       "cases to draw")
    if combine == "grid" and "n" in raw:
        raise ck.error("n", "is for combine = \"random\" or \"latin_hypercube\"; a grid has "
                       "every combination of the axes' values")
    axes_raw = raw.get("axes", [])
    if not isinstance(axes_raw, list):
        raise ck.error("axes", "must be an array of tables ([[axes]] entries)")
    axes = tuple(_axis(ck, a, i, combine) for i, a in enumerate(axes_raw))
    keys = [a.key for a in axes]
    for i, k in enumerate(keys):
        if k in keys[:i]:
            raise ck.error(f"axes[{i}].key", f"{json.dumps(k)} is swept twice; each key at "
                           "most once")
    total = math.prod(len(a.values) for a in axes) if combine == "grid" else n
    if total > MAX_CASES:
        raise ck.error("axes" if combine == "grid" else "n",
                       f"the {'grid' if combine == 'grid' else 'draw'} has {total} cases; "
                       f"allowed: at most {MAX_CASES}")

    options: dict[str, dict] = {}
    for measure in known:
        given = raw.get(measure, {}) if measure in tables else {}
        if measure in measures:
            m = MEASURES.get(measure)
            if m.options or m.parse_options is not None:
                options[measure] = m.read_options(ck, given)
        elif given:
            raise ck.error(measure, f"options given but \"{measure}\" is not measured (add it "
                           "to measure)")
    report = dict(raw.get("report", {}))
    if "metrics" in report:
        report["metrics"] = list(ck.value(report, K.key(K.REPORT, "metrics"), "report."))
    return Campaign(name=name, description=description, source=source, text=text,
                    scenario_path=scenario_path, scenario_text=scenario_text,
                    measures=measures, options=options, overrides=overrides, axes=axes,
                    combine=combine, n=n, seed=seed, report=report, keep_logs=keep_logs)
