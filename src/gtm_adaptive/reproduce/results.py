"""The report's results as data: ``results.json`` beside ``report.md``.

``gtm-adaptive reproduce`` writes both from the same run. The file holds

- ``checks``: the verdicts on the paper's claims (:class:`~gtm_adaptive.reproduce.paper.Verdict`
  as an object);
- ``tables``: every table of the report, by id, as ``{"study", "part", "heading", "columns",
  "rows"}`` with the cells as the report shows them (a cell's ``\\|`` read back as ``|``). A
  table's id is its study's key and the slug of the heading above it in the study's lines of
  that part (``laws/the-adaptive-laws-compared``), or the study's key and the part when there is
  none (``paper/summary``); a second table under the same heading takes ``-2``, and so on;
- ``sections``: each study's markdown, by study key and report part, without its images (the
  figures stay in the run's folder);
- ``results``: each study's result with its numbers (flights as their summaries, without the
  per-step data; searches as ``delay-margin --json`` gives them, without the scenario text);
- ``quick``, ``elapsed_s`` and ``versions`` (as in a flight log's metadata).

Non-finite numbers are ``null``. The documentation's result tables are written from the
committed file ``docs/_data/reproduce-results.json`` at build time.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

#: ``format`` of the file; ``format_version`` changes when its layout does.
FORMAT = "gtm-adaptive reproduce results"
FORMAT_VERSION = 1

_CELL_SPLIT = re.compile(r"(?<!\\)\|")


def slug(text: str) -> str:
    """A heading as an id: lower case, words joined by ``-`` (markdown marks dropped)."""
    words = re.findall(r"[^\W_]+", text.lower().replace("'", ""))
    return "-".join(words) or "table"


def cells(line: str) -> list[str]:
    """The cells of one markdown table row, ``\\|`` read as ``|``."""
    inner = line.strip()
    inner = inner.removeprefix("|")
    inner = inner[:-1] if inner.endswith("|") and not inner.endswith("\\|") else inner
    return [c.strip().replace("\\|", "|") for c in _CELL_SPLIT.split(inner)]


def tables_of(study: str, part: str, lines: Sequence[str],
              taken: dict[str, int]) -> dict[str, dict]:
    """The tables in one study's lines of one part, by id.

    ``taken`` counts the ids already given (shared by a whole report, so ids are unique).
    """
    out: dict[str, dict] = {}
    heading = ""
    rows: list[list[str]] = []

    def close() -> None:
        if len(rows) < 2:
            rows.clear()
            return
        base = f"{study}/{slug(heading) if heading else part}"
        taken[base] = taken.get(base, 0) + 1
        key = base if taken[base] == 1 else f"{base}-{taken[base]}"
        out[key] = {"study": study, "part": part, "heading": heading, "columns": rows[0],
                    "rows": [r for r in rows[1:] if not all(set(c) <= set("-: ") for c in r)]}
        rows.clear()

    for line in lines:
        if line.lstrip().startswith("|"):
            rows.append(cells(line))
            continue
        close()
        m = re.match(r"#+\s+(.*)", line)
        if m:
            heading = m.group(1).strip()
    close()
    return out


def plain(value: Any) -> Any:
    """``value`` as JSON data: dataclasses as objects, arrays as lists, non-finite as None.

    A report flight (``FlightRun``) is its label, scenario, overrides, status, stability and
    summary, without its per-step data; a delay-margin search is its ``as_dict()`` without the
    scenario text. Anything else that is not a number, string, bool, mapping or sequence is
    written as its text.
    """
    from gtm_adaptive.delay_margin import DelayMarginResult
    from gtm_adaptive.flightdata import FlightData
    from gtm_adaptive.reproduce.experiments import FlightRun

    if isinstance(value, FlightRun):
        return plain({"label": value.label, "scenario": value.scenario_path,
                      "overrides": list(value.overrides), "status": value.status,
                      "stable": value.stable, "tail_rms_dps": value.tail_rms_dps,
                      "summary": value.summary})
    if isinstance(value, DelayMarginResult):
        d = value.as_dict()
        d.pop("scenario", None)
        return plain(d)
    if isinstance(value, FlightData):
        return None
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset, np.ndarray)):
        return [plain(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    return str(value)


def _without_images(lines: Sequence[str]) -> str:
    return "\n".join(line for line in lines if not line.lstrip().startswith("!["))


def document(report, study_sections: Mapping[str, Mapping[str, Sequence[str]]]) -> dict:
    """The content of ``results.json``.

    Parameters
    ----------
    report : Report
        The run (its checks, results, run time).
    study_sections : mapping
        Study key -> report part -> that study's markdown lines, in report order.
    """
    from gtm_adaptive.flightlog.format import versions

    taken: dict[str, int] = {}
    tables: dict[str, dict] = {}
    for study, parts in study_sections.items():
        for part, lines in parts.items():
            tables.update(tables_of(study, part, lines, taken))
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "quick": report.quick,
        "elapsed_s": round(report.elapsed_s, 1),
        "versions": versions(),
        "checks": [plain(v) for v in report.checks],
        "tables": tables,
        "sections": {study: {part: _without_images(lines) for part, lines in parts.items()}
                     for study, parts in study_sections.items()},
        "results": {key: plain(value) for key, value in report.results.items()},
    }


def write(path: str | Path, doc: Mapping) -> Path:
    """Write ``doc`` as indented JSON (standard JSON: no NaN literal)."""
    path = Path(path)
    path.write_text(json.dumps(doc, indent=1, ensure_ascii=False, allow_nan=False) + "\n",
                    encoding="utf-8")
    return path


def load(path: str | Path) -> dict:
    """Read a ``results.json``; ``ValueError`` if it is not one of this format."""
    doc = json.loads(Path(path).read_text(encoding="utf-8"))
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ValueError(f"{path}: not a {FORMAT} file")
    if doc.get("format_version") != FORMAT_VERSION:
        raise ValueError(f"{path}: format version {doc.get('format_version')!r}, this package "
                         f"reads {FORMAT_VERSION}")
    return doc
