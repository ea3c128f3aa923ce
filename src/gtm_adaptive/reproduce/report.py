"""The report's markdown: the header, the studies' sections by part, the checks' verdicts.

Assembly only: every number comes from a study's section (:mod:`gtm_adaptive.reproduce.study`)
or a :class:`~gtm_adaptive.reproduce.paper.Verdict`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, Options
from gtm_adaptive.reproduce.paper import Verdict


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


def verdict_line(v: Verdict) -> str:
    """One check as a list item: the verdict, the claim, the paper's figures, the measurement."""
    line = (f"- **{'PASS' if v.ok else 'FAIL'}** {v.claim} ({v.source}; the paper: {v.paper}). "
            f"Measure: {v.measure}. This project: {v.value}.")
    return f"{line} {v.note}" if v.note else line


def markdown(report: Report, sections: Mapping[str, Sequence[str]], options: Options) -> str:
    """The whole report."""
    base = options.base_overrides
    mode = ("**Quick run** (CI smoke check: 30 s flights, bisection to 0.02 s, fewer study "
            "points). Its numbers are not the full results; run `gtm-adaptive reproduce --out "
            "DIR` for those." if report.quick else
            "Full run: the shipped 40 s scenarios, bisection to 0.005 s (whole 1/120 s steps).")
    L = ["# Reproducing the paper in the JSBSim simulation", "",
         (f"Written by `gtm-adaptive reproduce{' --quick' if report.quick else ''}`. {mode} "
          f"The whole run took **{report.elapsed_s:.0f} s** of wall time "
          f"({options.workers or 'all'} worker processes for the delay-margin probes)."), "",
         ("Adjusted Γ: `" + ADJUSTED + "` (pitch Γ re-computed every 0.65 s window for a 45° "
          "phase margin of the ideal open loop, eq 30). Fixed Γ: `" + FIXED + "` (Γ = 1000). "
          "Both: 25 % left wing-tip loss at 2 s, pitch-rate doublet ±3 deg/s from 5 s to "
          "10 s." + (f" Every command below also needs {' '.join('--set ' + b for b in base)}"
                     " to give the quick run's numbers." if base else "")), ""]
    L += sections.get("summary", [])
    if report.checks:
        L += ["## The paper's claims, checked", ""]
        L += [verdict_line(v) for v in report.checks]
        L.append("")
    L += sections.get("criterion", [])
    L += sections.get("discussion", [])
    L += sections.get("figures", [])
    if sections.get("beyond"):
        L += ["## Beyond the paper", ""]
        L += sections["beyond"]
    L += [f"_Run time: {report.elapsed_s:.0f} s._", ""]
    return "\n".join(L)
