"""What a campaign can measure: one :class:`Measure` object each, in an open registry.

A measure is everything the campaign needs to know about it in one place: what it computes
(``compute``), its options (the campaign file's ``[<name>]`` table, declared as
:class:`gtm_adaptive.parameters.Key` and checked by the one validator), its main columns with
their units, its rough run time (to size the Dask tasks), its report figure (the columns drawn by
default and their axis labels) and what in a row makes a case ``departed``.

The package's own measures are in :mod:`gtm_adaptive.campaign.measures` (``fly``,
``delay_margin``, ``margins``, ``modes``). Another package declares one in its entry-point group
``gtm_adaptive.measures``::

    [project.entry-points."gtm_adaptive.measures"]
    peak_rate = "my_package.measures:PEAK_RATE"

(the entry point's name is the measure's, the value a :class:`Measure` as ``module:attribute``),
and a script registers one with :func:`register_measure`. A measure's columns in the table are its
result's JSON paths prefixed with its name (``peak_rate.q_dps``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from gtm_adaptive.registry import Registry

__all__ = ["MEASURES", "RESERVED", "Measure", "measure", "register_measure"]

#: The campaign file's own top-level keys: no measure may be named as one (its options table
#: would be one of them).
RESERVED = ("name", "description", "scenario", "measure", "set", "combine", "n", "seed",
            "keep_logs", "axes", "report", "case", "version")


@dataclass(frozen=True)
class Measure:
    """One thing a campaign case can measure.

    Attributes
    ----------
    name : str
        Its name (the campaign file's ``measure`` value, its table's name and its columns'
        prefix).
    title : str
        What it computes, one line.
    compute : callable
        ``compute(scenario, **options) -> dict``: the result for one validated scenario, plain
        JSON data (nested objects become dotted columns). A measure that keeps a flight log
        (``keeps_log``) is also given ``log=`` (:func:`gtm_adaptive.campaign.measures.measure_fly`).
    columns : mapping of str to str
        Its main columns (prefixed: ``fly.rms_error_dps.q``) and their units (``""``: none), for
        the documentation and the report's default labels.
    options : tuple of Key
        The keys of its ``[<name>]`` table in a campaign file; the values given, checked, with
        the defaults of the others, are ``compute``'s keyword arguments and part of each case's
        digest.
    estimate : callable or float
        A rough run time of a case (s), ``estimate(scenario, options)`` or a constant: used only
        to size batches.
    figure : tuple of str
        The columns the report draws by default.
    labels : mapping of str to str
        Axis labels of columns in the report (default: the column and its unit).
    figure_order : int
        Where its panels come in the default figure (lower first).
    departed : callable, optional
        ``departed(row) -> bool``: whether a row's case departed (the report marks it).
    check_case : callable, optional
        ``check_case(scenario, options) -> str or None``: a message refusing a case this measure
        cannot measure with these options (checked before anything runs).
    parse_options : callable, optional
        ``parse_options(checker, table) -> dict``: the options from the campaign file's table,
        for a measure whose checks go beyond its keys' (``delay_margin``); ``checker.value(table,
        key, prefix)`` checks one key, ``checker.error(key, message)`` makes the campaign's
        error. Default: the keys checked one by one.
    keeps_log : bool
        ``compute`` takes ``log=`` (the campaign's ``keep_logs``).
    """

    name: str
    title: str
    compute: Callable[..., dict]
    columns: Mapping[str, str] = field(default_factory=dict)
    options: tuple = ()
    estimate: Callable[[Any, dict], float] | float = 0.5
    figure: tuple[str, ...] = ()
    labels: Mapping[str, str] = field(default_factory=dict)
    figure_order: int = 100
    departed: Callable[[dict], bool] | None = None
    check_case: Callable[[Any, dict], str | None] | None = None
    parse_options: Callable[[Any, dict], dict] | None = None
    keeps_log: bool = False

    def option_names(self) -> tuple[str, ...]:
        """The keys of its ``[<name>]`` table."""
        return tuple(k.name for k in self.options)

    def read_options(self, checker, table: dict) -> dict:
        """Its options from the campaign file's table: each key checked as every parameter is
        (``checker.value(table, key, prefix)``), the defaults of the others; keys without a
        value or default are left out."""
        if self.parse_options is not None:
            return self.parse_options(checker, table)
        values = {k.name: checker.value(table, k, f"{self.name}.") for k in self.options}
        return {k: v for k, v in values.items() if v is not None}

    def estimate_s(self, scenario, options: dict) -> float:
        """:attr:`estimate` for a case."""
        e = self.estimate
        return float(e(scenario, options) if callable(e) else e)

    def label(self, column: str) -> str:
        """The report's axis label of ``column``."""
        if column in self.labels:
            return self.labels[column]
        unit = self.columns.get(column, "")
        return f"{column} ({unit})" if unit else column


def _check_measure(name: str, entry) -> None:
    where = f"measure {name!r}"
    if not isinstance(entry, Measure):
        raise TypeError(f"{where}: an entry of gtm_adaptive.campaign.measure.MEASURES is a "
                        f"gtm_adaptive.campaign.measure.Measure, got {type(entry).__name__}")
    if entry.name != name:
        raise TypeError(f"{where}: its name is {entry.name!r}; it must be the name it is "
                        f"registered by, {name!r}")
    if name in RESERVED or not name.isidentifier():
        raise TypeError(f"{where}: allowed: a Python identifier other than the campaign file's "
                        f"own keys ({', '.join(RESERVED)})")


#: The campaign measures: the package's own (in the order campaign files list them), those of
#: installed plugins (entry-point group ``gtm_adaptive.measures``) and those a script registers
#: with :func:`register_measure`.
MEASURES = Registry("gtm_adaptive.measures", {
    "fly": "gtm_adaptive.campaign.measures:FLY",
    "delay_margin": "gtm_adaptive.campaign.measures:DELAY_MARGIN",
    "margins": "gtm_adaptive.campaign.measures:MARGINS",
    "modes": "gtm_adaptive.campaign.measures:MODES",
}, "measure", _check_measure)


def measure(name: str) -> Measure:
    """The measure ``name``.

    Raises
    ------
    KeyError
        For a name that is not registered (the message lists the registered ones).
    """
    return MEASURES.get(name)


def register_measure(entry: str | Measure) -> str:
    """Register a measure for this process and the worker processes it starts (the delay-margin
    pool, a local cluster's Dask workers); returns its name.

    Parameters
    ----------
    entry : str or Measure
        The dotted path ``module:attribute`` of a :class:`Measure`, or the measure itself when
        its module holds it as a module-level attribute (a worker imports it by path).

    Raises
    ------
    TypeError
        For something that is not a :class:`Measure`, or one not found in its module.
    ValueError
        For a name another measure already has.
    """
    from gtm_adaptive.registry import load, path_of

    path = entry if isinstance(entry, str) else path_of(entry, entry.compute)
    name = load(path).name if isinstance(load(path), Measure) else None
    if name is None:
        raise TypeError(f"{path}: allowed: a gtm_adaptive.campaign.measure.Measure")
    MEASURES.register(name, path)
    return name
