"""A recorded flight as a plant: its aircraft rows, whatever the command.

Re-flying the FCC open loop on a recording (``gtm-adaptive replay --refly``) is the closed loop
of :class:`gtm_adaptive.flight.Flight` with this plant: each step gives the next recorded row
and ignores the command, so the FCC sees exactly the measurements the recorded FCC saw (the
scenario's noise, from its seed, is added again; or, when the log holds them, the recorded
measurements themselves, as the aircraft's instruments gave them) and its commands can be
compared with the recorded ones.
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.plant.base import Measured
from gtm_adaptive.plant.sensors import Measurement


class RecordedPlant:
    """The aircraft rows of a recording (:class:`gtm_adaptive.plant.base.Plant`).

    Parameters
    ----------
    rows : ndarray, shape (n, len(AIRCRAFT.fields))
        The recorded aircraft channel.
    delta_max : array_like, shape (3,)
        The recorded aircraft's command limits (rad).
    measurement : Measurement, optional
        The FCC's measurements (the recorded scenario's noise); default: exact.
    measured : ndarray, shape (n, len(MEASURED.fields)), optional
        The recorded measurements (channel ``/measured``): the FCC is given these, as recorded,
        instead of a measurement of the aircraft rows.

    Attributes
    ----------
    k : int
        The row the last measurement came from. After the last row the plant keeps giving it.
    """

    name = "recorded"
    trim = None

    def __init__(self, rows, delta_max, measurement: Measurement | None = None,
                 measured=None) -> None:
        self._rows = np.asarray(rows, dtype=float).tolist()
        if not self._rows:
            raise ValueError("a recorded plant needs at least one recorded row")
        self.delta_max = np.asarray(delta_max, dtype=float)
        self.measurement = measurement or Measurement()
        self._measured = None if measured is None else np.asarray(measured, float).tolist()
        if self._measured is not None and len(self._measured) != len(self._rows):
            raise ValueError("the recorded measurements and aircraft rows differ in length")
        self.measures_truth = self._measured is None and not self.measurement.noisy
        self.channels, self.rows = (), []
        self.k = 0

    @property
    def steps(self) -> int:
        """Number of recorded rows."""
        return len(self._rows)

    def reset(self) -> Measured:
        self.k = 0
        self._measure = self.measurement.measure if self._measured is None else self._recorded
        return self._measure(list(self._rows[0]))

    def step(self, delta) -> Measured:
        self.k = min(self.k + 1, len(self._rows) - 1)
        return self._measure(list(self._rows[self.k]))

    def _recorded(self, row: list[float]) -> Measured:
        p, q, r, a, b, ph, th = self._measured[self.k]
        return row, (p, q, r), (a, b, ph, th)
