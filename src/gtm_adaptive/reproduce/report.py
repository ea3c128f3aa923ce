"""The report's markdown: the header, the studies' sections by part, the checks' verdicts.

Assembly only: every number comes from a study's section (:mod:`gtm_adaptive.reproduce.study`)
or a :class:`~gtm_adaptive.reproduce.paper.Verdict`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, Options
from gtm_adaptive.reproduce.paper import Verdict
from gtm_adaptive.reproduce.study import PARTS


@dataclass
class Report:
    """What :func:`gtm_adaptive.reproduce.reproduce` found.

    Attributes
    ----------
    out_dir : Path
        The folder of ``report.md`` and the figures.
    quick : bool
    elapsed_s : float
        Wall time of the whole run.
    checks : list of Verdict
        The paper's claims, checked.
    figures : dict
        Figure label -> PNG file name in ``out_dir``.
    results : dict
        Study key -> the study's result.
    """

    out_dir: Path
    quick: bool
    elapsed_s: float = 0.0
    checks: list[Verdict] = field(default_factory=list)
    figures: dict[str, str] = field(default_factory=dict)
    results: dict[str, Any] = field(default_factory=dict)

    @property
    def path(self) -> Path:
        return self.out_dir / "report.md"

    @property
    def results_path(self) -> Path:
        """The run's results as data (:mod:`gtm_adaptive.reproduce.results`)."""
        return self.out_dir / "results.json"


def markdown(report: Report, sections: Mapping[str, Sequence[str]], options: Options) -> str:
    """The whole report: ``templates/report.md`` (the header, the checks of the paper's
    claims, the headings) with the studies' sections set in by part."""
    from gtm_adaptive.reproduce.prose import render

    return "\n".join(render(
        "report.md", slots={part: list(sections.get(part, [])) for part in PARTS},
        quick=report.quick, elapsed_s=report.elapsed_s, workers=options.workers,
        adjusted=ADJUSTED, fixed=FIXED, base=list(options.base_overrides),
        checks=[dataclasses.asdict(v) for v in report.checks],
        beyond=bool(sections.get("beyond"))))
