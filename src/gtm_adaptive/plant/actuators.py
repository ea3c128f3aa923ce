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

    def write(self, delta) -> None:
        """Command ``delta`` (rad, a sequence of 3 floats), clipped to the normalised range."""
        da, de, dr = delta
        ia, ie, ir = self._inv
        set_a, set_e, set_r = self._setters
        x = float(da) * ia
        set_a(min(max(x, -1.0), 1.0))
        x = float(de) * ie
        set_e(min(max(x, -1.0), 1.0))
        x = float(dr) * ir
        set_r(min(max(x, -1.0), 1.0))
