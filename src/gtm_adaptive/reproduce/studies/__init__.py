"""The report's studies, one module each, in the order they run.

A new study is one module here that defines ``STUDY``
(:class:`~gtm_adaptive.reproduce.study.Study`) and one entry in :data:`STUDIES`. A study that
reads another's result lists it in ``needs`` and comes after it; within a report part, sections
appear in this order.
"""

from __future__ import annotations

from gtm_adaptive.reproduce.studies import (
    actuators,
    criterion,
    damage_cases,
    differences,
    disturbed_laws,
    laws,
    margin_origin,
    modes,
    paper_figures,
    tuned_axes,
    window,
)

STUDIES = (
    paper_figures.STUDY,
    criterion.STUDY,
    window.STUDY,
    tuned_axes.STUDY,
    actuators.STUDY,
    margin_origin.STUDY,
    laws.STUDY,
    disturbed_laws.STUDY,
    differences.STUDY,
    damage_cases.STUDY,
    modes.STUDY,
)
