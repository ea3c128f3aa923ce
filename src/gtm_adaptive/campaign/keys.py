"""The keys of a campaign file, declared as every parameter is (:class:`~gtm_adaptive.parameters.Key`).

:mod:`gtm_adaptive.campaign.spec` checks a file's values with these declarations (one validator
and one message format for scenarios, laws and campaigns), and :func:`json_schema` writes the
file's JSON Schema from them (``gtm-adaptive schema campaign``), which the shipped campaign files
point to (``#:schema ./campaign.schema.json``).
"""

from __future__ import annotations

from typing import Any

from gtm_adaptive.campaign.measure import MEASURES
from gtm_adaptive.parameters import (
    FILE_STEM,
    REQUIRED,
    UNSET,
    Key,
    Registered,
    choice,
    choices,
    flag,
    integer,
    key_schema,
    number,
    strings,
    text,
)

#: What a case can measure (:mod:`gtm_adaptive.campaign.measure`): the flight's summary (as
#: ``fly --json``), the tolerated delay (the ``delay-margin`` search), the BLSA margins at the
#: case's adaptive gain (as ``margins --gamma-alpha0 --off-nominal --mimo``), the aircraft's modes
#: and their levels (as ``modes --json``), and the measures of plugins and scripts.
MEASURE_NAMES = Registered(MEASURES.names, lambda: MEASURES.default,
                           "the campaign measures of gtm_adaptive.campaign.measure")
COMBINE = ("grid", "random", "latin_hypercube")
#: The delay-margin search's defaults, those of ``gtm-adaptive delay-margin``.
DEFAULT_RESOLUTION_S = 0.005
DEFAULT_MAX_DELAY_S = 0.5
MAX_DELAY_LIMIT_S = 1.0
#: The most cases a campaign may have: a guard against a grid that multiplies out by mistake, and
#: what a run can hold: each case is validated (about 10 to 30 ms on one core here) and kept as its
#: scenario (about 18 KiB) before the first flight. ``--dry-run`` lists the cases as they are
#: validated, so a large campaign prints at once and holds none of them.
MAX_CASES = 100_000
#: Most seeds of a case's delay_margin measure.
MAX_SEEDS = 1000


def _plants() -> tuple[str, ...]:
    from gtm_adaptive.assembly import PLANTS

    return tuple(PLANTS)


TOP: tuple[Key, ...] = (
    text(FILE_STEM, "Name in the progress line and the report; printable text.", name="name"),
    text("", "Free text.", name="description"),
    text(REQUIRED, "The base scenario, relative to the campaign file or absolute.",
         name="scenario"),
    choices(("fly",), MEASURE_NAMES, "What each case measures: fly (the summary of fly --json), "
            "delay_margin (the search of delay-margin --json), margins (margins --json at the "
            "case's own gain), modes (modes --json of the case's aircraft), or a plugin's "
            "measure.", min_items=1, name="measure"),
    strings((), "Overrides applied to every case, as --set key=value.", name="set"),
    choice("grid", COMBINE, "grid (every combination, the first axis slowest), random (each "
           "axis drawn independently), latin_hypercube (each axis split into n strata).",
           name="combine"),
    integer(UNSET, "Cases drawn (random, latin_hypercube; at most 100,000).", "", 1, None,
            name="n"),
    integer(0, "Seed of numpy.random.default_rng, drawn axis after axis.", "", 0, None,
            name="seed"),
    flag(False, "Keep each case's MCAP log of its fly measure in DIR/logs/.", name="keep_logs"),
)

DELAY_MARGIN: tuple[Key, ...] = (
    number(DEFAULT_RESOLUTION_S, "Final bracket of the search, as delay-margin "
           "--resolution-s.", "s", 0.0, None, lo_open=True, name="resolution_s"),
    number(DEFAULT_MAX_DELAY_S, "Largest delay tried, as delay-margin --max-delay-s.", "s",
           0.0, MAX_DELAY_LIMIT_S, lo_open=True, name="max_delay_s"),
    choice("jsbsim", ("jsbsim",), "What the probes fly, as delay-margin --plant.",
           name="plant"),
    integer(UNSET, "Seeds searched per case in disturbed air (as delay-margin --seeds): the "
            "median and 5-95 % range; one search in still air.", "", 1, MAX_SEEDS,
            name="seeds"),
)

MARGINS: tuple[Key, ...] = (
    choice(UNSET, ("p", "q", "r"), "The axis (default: the scenario's first tuner.axes).",
           name="axis"),
)

REPORT: tuple[Key, ...] = (
    strings((), "The table's columns drawn in report.md, by JSON path (fly.rms_error_dps.q) "
            "or by the table's name (fly_rms_error_dps_q).", name="metrics"),
)

AXIS: tuple[Key, ...] = (
    text(REQUIRED, "Any scenario key, as --set names it (damage.severity, trim.mach, "
         "commands.q[0].amplitude_deg_s).", name="key"),
    text(UNSET, "The axis' name in the report (default: its key).", name="label"),
    number(UNSET, "First value of a range.", "", name="start"),
    number(UNSET, "Last value of a range (inclusive).", "", name="stop"),
    number(UNSET, "Step of a range.", "", 0.0, None, lo_open=True, name="step"),
    integer(UNSET, "Values of a range, evenly spaced.", "", 1, MAX_CASES, name="count"),
    choice("linear", ("linear", "log"), "Spacing of a range of count values, or of the "
           "draws.", name="scale"),
)

def options() -> dict[str, tuple[Key, ...]]:
    """The option tables: each measure's with options (its :attr:`Measure.options
    <gtm_adaptive.campaign.measure.Measure.options>`, the plugins' too), then ``report``."""
    out = {}
    for name in MEASURES.names():
        try:
            keys = MEASURES.get(name).options
        except (ImportError, AttributeError, TypeError):  # a broken plugin: no table of its own
            keys = ()
        if keys:
            out[name] = tuple(keys)
    return {**out, "report": REPORT}


def key(keys: tuple[Key, ...], name: str) -> Key:
    """The key ``name`` of a declaration."""
    return next(k for k in keys if k.name == name)


def plant_key() -> Key:
    """``delay_margin.plant`` with the plants known now."""
    base = key(DELAY_MARGIN, "plant")
    return Key(base.name, base.kind, base.default, base.doc, choices=_plants())


def _object(keys, description: str, extra: dict | None = None,
            required: tuple[str, ...] = ()) -> dict[str, Any]:
    props = {k.name: key_schema(plant_key() if k.name == "plant" else k) for k in keys}
    props.update(extra or {})
    out: dict[str, Any] = {"type": "object", "description": description, "properties": props,
                           "additionalProperties": False}
    req = [k.name for k in keys if k.default is REQUIRED] + list(required)
    if req:
        out["required"] = req
    return out


def json_schema() -> dict[str, Any]:
    """The JSON Schema of a campaign file (draft 2020-12)."""
    value = {"type": ["number", "string", "boolean", "array"],
             "items": {"type": ["number", "string", "boolean"]}}
    values = {"description": "A list of values (numbers, strings, booleans, or lists of those), "
                             "or \"all\": every value a choice key allows.",
              "oneOf": [{"type": "array", "minItems": 1, "items": value},
                        {"const": "all"}]}
    axis = _object(AXIS, "One swept key: values, or a range (start, stop, and step or count).",
                   {"values": values})
    top = _object(TOP, "A gtm-adaptive campaign: many flights of one base scenario.", {
        "axes": {"type": "array", "description": "The swept keys.", "items": axis},
        **{name: _object(keys, f"Options of the {name} measure" if name != "report"
                         else "What report.md draws.")
           for name, keys in options().items()},
    })
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "$id": "gtm-adaptive/campaign.schema.json", "title": "gtm-adaptive campaign", **top}
