"""The flight dynamics of the (damaged) aircraft: its modes, their names and handling qualities.

* :mod:`~gtm_adaptive.modes.eigen`: eigenvalues, participation factors and the classical names
  (short period, phugoid, Dutch roll, roll subsidence, spiral), or the dominant states where the
  damage couples the axes;
* :mod:`~gtm_adaptive.modes.handling`: the MIL-F-8785C levels of a Class III aircraft;
* :mod:`~gtm_adaptive.modes.analysis`: a case at a condition, sweeps, a scenario's own;
* :mod:`~gtm_adaptive.modes.doublet`: a doublet flown on the nonlinear aircraft beside its linear
  model, and the frequency and damping fitted to the nonlinear response.

The linear model itself is :mod:`gtm_adaptive.plant.linear_model` (``gtm-adaptive linearize
--full``); the command is ``gtm-adaptive modes``.
"""

from __future__ import annotations

from gtm_adaptive.modes.analysis import (
    UNDAMAGED,
    CaseModes,
    all_cases,
    analyse,
    analyse_model,
    of_scenario,
    sweep,
)
from gtm_adaptive.modes.eigen import NAMES, Mode, Named, identify, modes_of
from gtm_adaptive.modes.handling import FLIGHT_PHASES, Rating, rate

__all__ = ["FLIGHT_PHASES", "NAMES", "UNDAMAGED", "CaseModes", "Mode", "Named", "Rating",
           "all_cases", "analyse", "analyse_model", "identify", "modes_of", "of_scenario",
           "rate", "sweep"]
