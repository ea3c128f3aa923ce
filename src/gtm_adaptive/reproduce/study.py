"""The shape of a study: what it runs, the numbers it returns, its figures and its sections.

A study is one module under :mod:`gtm_adaptive.reproduce.studies` that defines ``STUDY``, a
:class:`Study`, and is listed once in :data:`gtm_adaptive.reproduce.studies.STUDIES`. The runner
(:func:`gtm_adaptive.reproduce.reproduce`) takes the studies in that order and, for each,

1. ``run(ex, done)``: flies and searches through the shared :class:`Experiments` (each flight
   or search once) and returns the study's result, a plain object of numbers; ``done`` holds
   the results of the studies before it, by key (a study lists those it reads in ``needs``);
2. ``draw(result, out)``: writes its PNG figures into ``out`` and returns figure label -> file
   name (no figures: :func:`no_figures`);
3. ``write(result, figures)``: returns its markdown, as lines per report part (:data:`PARTS`).

The report writer (:mod:`gtm_adaptive.reproduce.report`) only lays the parts out. The checks
of the paper's claims (:mod:`gtm_adaptive.reproduce.paper`) read the results by key.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gtm_adaptive.reproduce.experiments import Experiments

#: The report's parts, in the order they appear. ``summary``: after the header, the table of
#: paper figures; then the checks of the paper's claims; ``criterion``: the stability criterion
#: of the delay-margin searches; ``discussion``: where this aircraft differs from the paper;
#: ``figures``: the paper's figures; ``beyond``: the studies beyond the paper.
PARTS = ("summary", "criterion", "discussion", "figures", "beyond")

#: Results of the studies run so far, by study key.
Results = Mapping[str, Any]


def no_figures(result: Any, out: Path) -> dict[str, str]:
    """The ``draw`` of a study without figures."""
    return {}


@dataclass(frozen=True)
class Study:
    """One study of the report.

    Attributes
    ----------
    key : str
        Its result's name in :data:`Results` (and in :attr:`Report.results`).
    title : str
        What it is, for the progress log.
    run : callable
        ``run(ex: Experiments, done: Results) -> result``.
    write : callable
        ``write(result, figures: dict[str, str]) -> dict[str, list[str]]``: markdown lines per
        part of :data:`PARTS`.
    draw : callable
        ``draw(result, out: Path) -> dict[str, str]``: figure label -> PNG file name in ``out``.
    needs : tuple of str
        Keys of the studies whose results ``run`` reads from ``done``; they must come earlier
        in the list.
    """

    key: str
    title: str
    run: Callable[[Experiments, Results], Any]
    write: Callable[[Any, Mapping[str, str]], dict[str, list[str]]]
    draw: Callable[[Any, Path], dict[str, str]] = no_figures
    needs: tuple[str, ...] = ()
