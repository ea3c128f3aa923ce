"""The documentation's generated parts: Markdown written at build time from the code and the data.

Each generator below returns MyST Markdown. A page asks for one with the directive

    ```{gtm-generated} NAME [ARGUMENT ...]
    :heading-level: 2
    ```

and the directive parses the Markdown in place (its highest heading made ``heading-level``). Nothing
here holds a number or a name of its own: the scenario keys come from the schema
(:mod:`gtm_adaptive.scenario.docs`), the log channels from :mod:`gtm_adaptive.flightdata` and
:mod:`gtm_adaptive.flightlog.format`, the exit codes from the command modules' docstrings, the
registries from the registries, and every result from the committed reproduction run
``docs/_data/reproduce-results.json`` (written by ``gtm-adaptive reproduce``, see
:mod:`gtm_adaptive.reproduce.results`).
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import ClassVar

DOCS = Path(__file__).resolve().parent.parent
ROOT = DOCS.parent
RESULTS = DOCS / "_data" / "reproduce-results.json"

#: name -> generator(*arguments) -> Markdown
GENERATORS: dict[str, Callable[..., str]] = {}


def generator(name: str):
    def register(fn):
        GENERATORS[name] = fn
        return fn
    return register


def _cell(text: object) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _table(columns, rows) -> str:
    lines = ["| " + " | ".join(_cell(c) for c in columns) + " |",
             "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(_cell(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


_FENCE = re.compile(r"\s*(`{3,}|~{3,})")
_HEADING = re.compile(r"(#{1,6}) ")


def _headings(markdown: str):
    """(line index, level) of every ATX heading outside code fences."""
    fence = None
    for i, line in enumerate(markdown.splitlines()):
        m = _FENCE.match(line)
        if m:
            mark = m.group(1)[0]
            fence = None if fence == mark else (fence or mark)
        elif fence is None:
            h = _HEADING.match(line)
            if h:
                yield i, len(h.group(1))


def set_heading_level(markdown: str, level: int) -> str:
    """``markdown`` with its headings shifted so that the highest becomes ``level``."""
    found = list(_headings(markdown))
    if not found:
        return markdown
    shift = level - min(lv for _, lv in found)
    lines = markdown.splitlines()
    for i, lv in found:
        lines[i] = "#" * max(1, min(6, lv + shift)) + lines[i][lv:]
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------
# The reproduction results


@cache
def results() -> dict:
    """The committed ``results.json`` of a ``gtm-adaptive reproduce`` run."""
    from gtm_adaptive.reproduce.results import load

    return load(RESULTS)


@generator("results-table")
def results_table(table_id: str) -> str:
    """One table of the report, by its id in the results file."""
    tables = results()["tables"]
    if table_id not in tables:
        raise KeyError(f"no table {table_id!r} in {RESULTS.name}; its tables: "
                       f"{', '.join(tables)}")
    t = tables[table_id]
    return _table(t["columns"], t["rows"])


@generator("results-section")
def results_section(study: str, part: str) -> str:
    """A study's whole section of the report (its prose, tables and lists; no images)."""
    sections = results()["sections"]
    if study not in sections or part not in sections[study]:
        raise KeyError(f"no section {study}/{part} in {RESULTS.name}; it has "
                       + ", ".join(f"{s}/{p}" for s in sections for p in sections[s]))
    return sections[study][part]


@generator("results-checks")
def results_checks() -> str:
    """The paper's claims as the report checks them, one row each."""
    rows = [(c["claim"], c["source"], c["paper"], c["measure"],
             ("**holds**" if c["ok"] else "**does not hold**") + f": {c['value']}"
             + (f" {c['note']}" if c["note"] else ""))
            for c in results()["checks"]]
    return _table(("the paper's claim", "where", "the paper", "measured as", "result"), rows)


@generator("results-run")
def results_run() -> str:
    """What run the results come from: full or quick, its wall time and versions."""
    doc = results()
    v = doc["versions"]
    kind = "the quick run (`--quick`)" if doc["quick"] else "a full run"
    return (f"The results on this page come from {kind} of `gtm-adaptive reproduce`, committed "
            f"as `docs/_data/reproduce-results.json`: {doc['elapsed_s']:.0f} s of wall time, "
            f"gtm-adaptive {v['gtm_adaptive']} at revision `{v['source_revision'][:12]}`, "
            f"JSBSim {v['jsbsim']}, Python {v['python']}, numpy {v['numpy']}.")


@generator("first-flight-output")
def first_flight_output() -> str:
    """What ``gtm-adaptive fly`` prints for the default scenario: the summary of the default
    scenario's flight in the results file, formatted as ``fly`` formats it."""
    from gtm_adaptive.scenario import default_scenario_path, load_scenario
    from gtm_adaptive.summary import flown, format_summary

    run = results()["results"]["paper"]["adj"]
    if run["overrides"]:
        raise ValueError(f"the results' adjusted flight has overrides {run['overrides']}: it "
                         "is not the default scenario")
    sc = load_scenario(default_scenario_path())
    summary = dict(run["summary"], flown=flown(sc))
    text = format_summary(summary, sc.name)
    return f"```text\n$ gtm-adaptive fly\n{text}\nlog: flights/{sc.name}-<date>-<time>.mcap\n```"


# ------------------------------------------------------------------------------------------
# The reference


_ROLE = re.compile(r":(?:py:)?(?:mod|func|class|meth|data|attr|exc|obj):`~?([^`]+)`")


def rst_to_markdown(text: str) -> str:
    """The reStructuredText of a command's help as Markdown: roles and ````literals```` as code,
    the rest as plain text."""
    text = _ROLE.sub(lambda m: f"``{m.group(1)}``", text)
    parts = re.split(r"``([^`]+)``", text)
    return "".join(f"`{p}`" if i % 2 else plain_markdown(p) for i, p in enumerate(parts))


def plain_markdown(text: str) -> str:
    """Plain text (a flag's help) as Markdown that reads the same: ``<name>`` is not a tag."""
    return re.sub(r"([\\<>*\[\]])", r"\\\1", text)


def _subparsers(parser):
    import argparse

    return next((a for a in parser._actions if isinstance(a, argparse._SubParsersAction)), None)


def _flag_rows(parser) -> list[tuple[str, str]]:
    import argparse

    rows = []
    for a in parser._actions:
        if isinstance(a, (argparse._HelpAction, argparse._SubParsersAction)) or \
                a.help == argparse.SUPPRESS:
            continue
        if a.option_strings:
            takes = a.nargs != 0
            meta = a.metavar or (a.dest.upper() if takes else "")
            if a.nargs == "?":
                meta = f"[{meta}]"
            name = ", ".join(f"`{o}{' ' + meta if takes else ''}`" for o in a.option_strings)
        else:
            name = f"`{a.metavar or a.dest}`" + (" (optional)" if a.nargs in ("?", "*") else "")
        help_text = parser._get_formatter()._expand_help(a) if a.help else ""
        help_text = plain_markdown(" ".join(help_text.split()))
        if a.choices and str(next(iter(a.choices))) not in help_text:
            help_text += " One of " + ", ".join(f"`{c}`" for c in a.choices) + "."
        rows.append((name, help_text))
    return rows


@generator("cli")
def cli_reference() -> str:
    """Every subcommand of ``gtm-adaptive`` with its usage, description and every flag."""
    from gtm_adaptive.cli import build_parser

    parser = build_parser(every=True)
    sub = _subparsers(parser)
    out = ["```text", parser.format_usage().strip(), "```", "",
           plain_markdown(parser.description or ""), "",
           _table(("flag", "meaning"), _flag_rows(parser)), ""]
    helps = {c.dest: c.help for c in sub._choices_actions}
    for name, p in sub.choices.items():
        out += [f"## `gtm-adaptive {name}`", "", plain_markdown(helps.get(name) or ""), "",
                "```text", p.format_usage().strip().removeprefix("usage: "), "```", ""]
        if p.description:
            out += [rst_to_markdown(p.description), ""]
        out += [_table(("argument", "meaning"), _flag_rows(p)), ""]
    return "\n".join(out)


@generator("scenario-keys")
def scenario_keys() -> str:
    """``scenarios/README.md`` with its key tables written from the schema now."""
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario.docs import render

    return render((scenarios_dir() / "README.md").read_text(encoding="utf-8"))


@generator("log-channels")
def log_channels() -> str:
    """The channels of a flight log: topic, description, fields and units."""
    from gtm_adaptive.flightdata import CHANNELS, OPTIONAL_CHANNELS, tuner_spec
    from gtm_adaptive.flightlog import format as fmt

    out = []
    for spec in (*CHANNELS, tuner_spec("<axis>")):
        rate = "one message per tuner window" if spec.topic.startswith(fmt.TUNER_PREFIX) \
            else "one message per step"
        if spec in OPTIONAL_CHANNELS:
            rate += ", in the flights that have it"
        out += [f"## `{spec.topic}`", "", f"{spec.description}; {rate} (protobuf "
                f"`{fmt.proto_schema(spec)[0]}`, doubles).", "",
                _table(("field", "unit"), [("`t_s`", "s (simulation time)")]
                       + [(f"`{f}`", fmt.unit_of(f)) for f in spec.fields]), ""]
    out += [f"## `{fmt.EVENTS_TOPIC}`", "",
            "One JSON message per event: `t_s`, `kind` and `detail` (an object). The kinds:", "",
            ", ".join(f"`{k}`" for k in fmt.EVENT_KINDS) + ".", "",
            "## Foxglove's messages", "",
            _table(("topic", "what"), [
                (f"`{fmt.TF_TOPIC}`", f"`foxglove.FrameTransform` `{fmt.WORLD_FRAME}` -> "
                                      f"`{fmt.AIRCRAFT_FRAME}` each step: `{fmt.WORLD_FRAME}` "
                                      "east, north, up (m) from the first step; "
                                      f"`{fmt.AIRCRAFT_FRAME}` forward, left, up"),
                (f"`{fmt.SCENE_TOPIC}`", "`foxglove.SceneUpdate`: the aircraft's shape, at the "
                                         "start and without the lost parts at the damage"),
                (f"`{fmt.LOG_TOPIC}`", "`foxglove.Log`: the events, and each tuner window "
                                       "whose gain sits at a bound"),
                (f"`{fmt.SURFACES_TOPIC}`", "`foxglove.SceneUpdate` at up to 2 Hz, when "
                                            "the drawing changed: the ailerons, elevator "
                                            "halves and rudder of the shape, each turned about "
                                            "its hinge by its position in `/aircraft` (to "
                                            "0.1 deg); a lost one transparent after the "
                                            "damage"),
                (f"`{fmt.AIR_TOPIC}`", "`foxglove.SceneUpdate` every fourth step, when the air "
                                       "is not still: wind, gust and turbulence as arrows "
                                       "above the aircraft (1 m per ft/s)"),
                (f"`{fmt.SCENARIO_TOPIC}`", "JSON, one message at the start: the scenario's "
                                            "name, file, tuned axes, phase-margin target, the "
                                            "resolved scenario and the file's text (the "
                                            "`scenario` record and the attachment, for panels "
                                            "that show messages)"),
                (f"`{fmt.PM_TARGET_TOPIC}`", "JSON `t_s`, `target_pm_deg`: a tuning flight's "
                                             "phase-margin target at the start and at each "
                                             "tuner window, the line beside the estimate")]),
            "",
            "## Metadata records and attachment", "",
            _table(("record", "what"), [
                (f"`{fmt.SCENARIO_RECORD}`", ("the resolved scenario (every default filled in), "
                                              "its name, file name, the tuned axes and the "
                                              "phase-margin target")),
                (f"`{fmt.VERSIONS_RECORD}`", ("versions of the package, JSBSim, Python, numpy, "
                                              "mcap, the source revision and the layout "
                                              "version")),
                (f"`{fmt.CHANNELS_RECORD}`", "fields, units and description of each channel"),
                (f"`{fmt.TIME_RECORD}`", "the wall-clock start, the log time of simulation "
                                         "time 0"),
                (f"`{fmt.FRAMES_RECORD}`", f"the origin of `{fmt.WORLD_FRAME}` (latitude, "
                                           "longitude, altitude of the first step)"),
                (f"`{fmt.FLIGHT_RECORD}`", "the flight's status, written when it ends"),
                (f"attachment `{fmt.SCENARIO_MEDIA_TYPE}`", "the scenario file flown")]), ""]
    return "\n".join(out)


def _exit_paragraph(doc: str) -> str:
    m = re.search(r"Exit codes?:\s*(.*?)(?:\n\s*\n|$)", doc or "", re.DOTALL)
    return " ".join(m.group(1).split()) if m else ""


def exit_code_rows(text: str) -> list[tuple[str, str]]:
    """``0 success (…), 1 …`` as (code, meaning) pairs."""
    parts = re.split(r",\s+(?=\d+\s)", text.rstrip("."))
    rows = []
    for p in parts:
        m = re.match(r"(\d+)\s+(.*)", p.strip())
        if m:
            rows.append((m.group(1), m.group(2)))
    return rows


@generator("exit-codes")
def exit_codes() -> str:
    """The exit codes of the command line, from its docstring and each command module's."""
    from gtm_adaptive import cli

    general = exit_code_rows(_exit_paragraph(cli.__doc__))
    out = [_table(("code", "meaning"), general), "",
           "Each command says in its own help what its codes mean for it:", ""]
    rows = []
    for name in cli.COMMANDS:
        try:
            module = importlib.import_module(f"gtm_adaptive.commands.{name.replace('-', '_')}")
        except ModuleNotFoundError:
            continue
        text = _exit_paragraph(module.__doc__)
        codes = exit_code_rows(text)
        command = f"`gtm-adaptive {name.replace('_', '-')}`"
        rows.append((command, "; ".join(f"**{c}** {m}" for c, m in codes) if codes
                     else "the codes above"))
    out.append(_table(("command", "exit codes"), rows))
    return "\n".join(out)


@generator("laws")
def laws_table() -> str:
    """The registered adaptive laws, their titles and scenario keys."""
    from gtm_adaptive.fcc import laws

    rows = []
    for name in laws.law_names():
        m = laws.law_module(name)
        keys = ", ".join(f"`{k.name}` = {k.default:g}" if isinstance(k.default, float)
                         else f"`{k.name}`" for k in getattr(m, "PARAMETERS", ())) or "none"
        rows.append((f"`{name}`" + (" (default)" if name == laws.DEFAULT_LAW else ""),
                     m.TITLE, keys))
    return _table(("`adaptation.law`", "law", "its keys `[adaptation.<law>]`, default"), rows)


@generator("damage-cases")
def damage_cases() -> str:
    """The registered damage cases."""
    from gtm_adaptive.plant import damage

    rows = [(f"`{c.name}`" + (" (default)" if c.name == damage.DEFAULT_CASE else ""),
             c.number, c.title, f"`{c.state_property}`") for c in damage.CASES.values()]
    return _table(("`damage.case`", "`damage/case-cmd`", "what", "state property"), rows)


@generator("eq30-margins")
def eq30_margins() -> str:
    """The ideal loop's figures of eq 30 with the default pitch gains, computed now."""
    from gtm_adaptive import margins
    from gtm_adaptive.blsa import solve_gamma_alpha0
    from gtm_adaptive.reproduce.paper import PAPER
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    g = margins.scenario_axis_gains(load_scenario(default_scenario_path()), "q")
    limit = margins.reachable_limit(g)
    rows = [("largest reachable phase margin (Γα₀ → 0)", f"{limit.pm_deg:.2f}°",
             f"“no solution above {PAPER['pm_limit_deg']:g}°”")]
    for target, paper in ((PAPER["pm_adjusted_deg"], PAPER["tdm_adjusted_s"]),
                          (PAPER["pm_fixed_deg"], PAPER["tdm_fixed_s"])):
        m = solve_gamma_alpha0(target, *g.gains)
        rows.append((f"at φ_m = {target:g}°", f"Γα₀ = {m.gamma_alpha0:.3g}, TDM {m.tdm_s:.3f} s",
                     f"TDM {paper:g} s"))
    return _table(("figure", "eq 30, this project", "the paper"), rows)


@generator("criterion")
def criterion() -> str:
    """The stability criterion of the delay-margin search as :mod:`gtm_adaptive.outcome` states
    it, and the constants it is made of, with their values now."""
    import math

    from gtm_adaptive import outcome

    o = outcome
    rows = [
        ("`WINDOW_S`", f"{o.WINDOW_S:g} s",
         "window of one sample of the error's envelope (its RMS)"),
        ("`FLOOR_DPS`", f"{o.FLOOR_DPS:g} deg/s",
         "an envelope below this counts as this: integration dust"),
        ("`FLAT_PER_S`", f"ln 2 / {math.log(2) / o.FLAT_PER_S:g} s = {o.FLAT_PER_S:.4f} 1/s",
         "a growth rate within this of zero is flat: doubling or halving slower than that"),
        ("`Z`", f"{o.Z:g}", "standard errors of the growth rate's interval (about 95 %)"),
        ("`AMPLITUDE_S`", f"{o.AMPLITUDE_S:g} s",
         "the tail over which the oscillation's excess RMS is taken"),
        ("`SETTLED_DPS`", f"{o.SETTLED_DPS:g} deg/s",
         "excess RMS below which a flight that does not grow has settled (in disturbed air: or "
         "the reference flight's own RMS, if larger)"),
        ("`MIN_TAIL_S`", f"{o.MIN_TAIL_S:g} s",
         "shortest tail the fit takes; a shorter flight is undecided"),
        ("`EXTEND_S`", f"{o.EXTEND_S:g} s", "an undecided flight is flown on this much at a time"),
        ("`CAP_S`", f"{o.CAP_S:g} s", "... up to this length; undecided at the cap is not stable"),
    ]
    return "\n".join([f"> {outcome.CRITERION}", "",
                      _table(("constant", "value", "meaning"), rows)])


@generator("bibtex-software")
def bibtex_software() -> str:
    """The BibTeX entry of the software, at the installed package's version."""
    from gtm_adaptive import __version__

    return "\n".join([
        "```bibtex",
        "@software{gtm_adaptive,",
        "  author  = {{The gtm-adaptive authors}},",
        "  title   = {gtm-adaptive: a {JSBSim} simulation of a damaged {GTM}-like twin-jet with",
        "             metrics-driven adaptive control},",
        f"  version = {{{__version__}}},",
        "  license = {MIT},",
        "  note    = {Python package \\texttt{gtm-adaptive}},",
        "}",
        "```"])


@generator("layers")
def layers() -> str:
    """The package's layers, top to bottom, as the import-linter contract in ``pyproject.toml``
    states them, each module with the first line of its docstring."""
    import tomllib

    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    contract = next(c for c in config["tool"]["importlinter"]["contracts"]
                    if c["type"] == "layers")
    rows = []
    for i, layer in enumerate(contract["layers"], 1):
        for name in (m.strip() for m in layer.split("|")):
            doc = (importlib.import_module(name).__doc__ or "").strip().split("\n\n")[0]
            rows.append((str(i), f"{{mod}}`{name}`", rst_to_markdown(" ".join(doc.split()))))
    return _table(("layer", "module", "what"), rows)


# ------------------------------------------------------------------------------------------
# The API reference


def modules_of(name: str) -> list[str]:
    """``name`` and, for a package, every module under it (``__main__`` left out)."""
    import pkgutil

    module = importlib.import_module(name)
    out = [name]
    if hasattr(module, "__path__"):
        out += [m.name for m in pkgutil.walk_packages(module.__path__, name + ".")
                if not m.name.endswith("__main__")]
    return out


@generator("api")
def api(*names: str) -> str:
    """The docstrings of the modules ``names`` (packages with every module under them)."""
    out = []
    for name in names:
        for module in modules_of(name):
            # autodoc writes reStructuredText: it is parsed as such inside eval-rst. Each module
            # documents what it defines; a package's re-exports are documented where they live.
            out += [f"## `{module}`", "", "```{eval-rst}", f".. automodule:: {module}",
                    "   :ignore-module-all:", "```", ""]
    return "\n".join(out)


# ------------------------------------------------------------------------------------------
# The directive


def setup(app):
    from docutils.parsers.rst import directives
    from sphinx.util.docutils import SphinxDirective

    class Generated(SphinxDirective):
        """``{gtm-generated} NAME [ARGUMENT ...]``: the Markdown of a generator, parsed here."""

        required_arguments = 1
        optional_arguments = 30
        option_spec: ClassVar[dict] = {"heading-level": directives.positive_int}

        def run(self):
            name, *args = self.arguments
            if name not in GENERATORS:
                raise self.error(f"unknown generator {name!r}; known: {', '.join(GENERATORS)}")
            try:
                text = GENERATORS[name](*args)
            except (KeyError, ValueError) as exc:
                raise self.error(f"{name} {' '.join(args)}: {exc}") from None
            if name.startswith("results"):
                self.env.note_dependency(str(RESULTS))
            if "heading-level" in self.options:
                text = set_heading_level(text, self.options["heading-level"])
            renderer = getattr(self.state, "_renderer", None)
            if renderer is None:
                raise self.error("gtm-generated works in MyST Markdown pages only")
            renderer.nested_render_text(text, self.lineno)
            return []

    app.add_directive("gtm-generated", Generated)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
