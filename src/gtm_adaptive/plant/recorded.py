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

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.plant.sensors import MEASURED, Measurement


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
        instead of a measurement of the aircraft rows (they follow the aircraft row in
        :attr:`row`, and the measurement's ``source`` is set to them).

    Attributes
    ----------
    k : int
        The row the last measurement came from. After the last row the plant keeps giving it.
    row : ndarray
        The current row: the aircraft row, then the recorded measurement if there is one.
    """

    name = "recorded"
    trim = None

    def __init__(self, rows, delta_max, measurement: Measurement | None = None,
                 measured=None) -> None:
        rows = np.array(rows, dtype=float)
        if not len(rows):
            raise ValueError("a recorded plant needs at least one recorded row")
        self.delta_max = np.asarray(delta_max, dtype=float)
        self.measurement = measurement or Measurement()
        self.measures_truth = measured is None and not self.measurement.noisy
        if measured is not None:
            measured = np.asarray(measured, dtype=float)
            if len(measured) != len(rows):
                raise ValueError("the recorded measurements and aircraft rows differ in length")
            width = len(AIRCRAFT.fields)
            rows = np.hstack((rows[:, :width], measured))
            self.measurement.source = np.arange(width, width + len(MEASURED), dtype=float)
        self._rows = rows
        self.channels, self.channel_terms = (), ()
        self.k = 0

    @property
    def steps(self) -> int:
        """Number of recorded rows."""
        return len(self._rows)

    def reset(self) -> np.ndarray:
        self.k = 0
        self.row = self._rows[0].copy()
        return self.row

    def step(self, delta) -> np.ndarray:
        self.k = min(self.k + 1, len(self._rows) - 1)
        self.row[:] = self._rows[self.k]
        return self.row
