"""The paper's experiments (§III-VII) and figures, run in this simulation and written as a report.

:func:`reproduce` runs the studies, draws one PNG per paper figure and writes ``report.md``: a
table of paper figure, the paper's value, this project's value and the command that reproduces
it; the paper's claims, each checked; the figures; and the studies beyond the paper. The parts:

* :mod:`~gtm_adaptive.reproduce.experiments`: flights and delay-margin searches, each run once
  and cached by its inputs;
* :mod:`~gtm_adaptive.reproduce.study`: the shape of a study (what it runs, the numbers it
  returns, its figures, its report sections);
* :mod:`~gtm_adaptive.reproduce.studies`: one module per study and the list of them;
* :mod:`~gtm_adaptive.reproduce.paper`: the paper's values and claims, and the checks of them;
* :mod:`~gtm_adaptive.reproduce.report`: the markdown assembly.

Every experiment is a shipped scenario plus ``--set`` overrides, so each number in the report can
be reproduced with ``gtm-adaptive fly`` or ``gtm-adaptive delay-margin``. ``quick`` runs a
reduced version for CI: 30 s flights, a coarse bisection and fewer study points.
"""

from __future__ import annotations

from gtm_adaptive.reproduce.report import Report
from gtm_adaptive.reproduce.runner import reproduce

__all__ = ["Report", "reproduce"]
