"""The aircraft's command inputs, written by the flight-control computer, in one place.

The FCC commands ``delta = [delta_a, delta_e, delta_r]`` in radians; the aircraft's inputs are
JSBSim's normalised ``fcs/*-cmd-norm`` properties, whose scale (the deflection that ``1`` means)
the aircraft publishes as ``fcs/*-cmd-max-rad``. The conversion happens here only.
"""

from __future__ import annotations

import numpy as np

COMMANDS = ("fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm")
SCALES = ("fcs/aileron-cmd-max-rad", "fcs/elevator-cmd-max-rad", "fcs/rudder-cmd-max-rad")


def command_limits_rad(fdm) -> np.ndarray:
    """Deflection (rad) of a full command on each of the three axes, read from the aircraft."""
    return np.array([fdm.get_property_value(name) for name in SCALES])


class Actuators:
    """Writes the (delayed) surface command to the aircraft.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The running model.
    """

    def __init__(self, fdm) -> None:
        manager = fdm.get_property_manager()
        self.delta_max = command_limits_rad(fdm)
        self._setters = [manager.get_node(name, False).set_double_value for name in COMMANDS]
        self._inv = (1.0 / self.delta_max).tolist()

    def write(self, delta: np.ndarray) -> None:
        """Command ``delta`` (rad), clipped to the normalised range."""
        for set_value, d, inv in zip(self._setters, delta.tolist(), self._inv):
            x = d * inv
            set_value(1.0 if x > 1.0 else -1.0 if x < -1.0 else x)
