"""The aircraft's command inputs, written by the flight-control computer, in one place.

The FCC commands ``delta = [delta_a, delta_e, delta_r]`` in radians; the aircraft's inputs are
JSBSim's normalised ``fcs/*-cmd-norm`` properties, whose scale (the deflection that ``1`` means)
the aircraft publishes as ``fcs/*-cmd-max-rad``. The conversion happens here only.
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.jit import kernel

COMMANDS = ("fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm")
SCALES = ("fcs/aileron-cmd-max-rad", "fcs/elevator-cmd-max-rad", "fcs/rudder-cmd-max-rad")


def command_limits_rad(fdm) -> np.ndarray:
    """Deflection (rad) of a full command on each of the three axes, read from the aircraft."""
    return np.array([fdm.get_property_value(name) for name in SCALES])


@kernel
def normalised(delta, inv_scale, out):
    """The aircraft's normalised commands of ``delta`` (rad): ``delta * inv_scale`` clipped to
    ``[-1, 1]`` as Python's ``min(max(x, -1), 1)`` clips (a NaN stays NaN); ``out`` written."""
    for i in range(3):
        x = delta[i] * inv_scale[i]
        x = max(x, -1.0)
        x = min(x, 1.0)
        out[i] = x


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
        self.inv_scale = 1.0 / self.delta_max

    def write(self, delta) -> None:
        """Command ``delta`` (rad, a sequence of 3 floats), clipped to the normalised range."""
        out = np.empty(3)
        normalised(np.asarray(delta, dtype=float), self.inv_scale, out)
        self.write_normalised(out[0], out[1], out[2])

    def write_normalised(self, a: float, e: float, r: float) -> None:
        """Write the normalised commands (:func:`normalised` of the command in radians)."""
        set_a, set_e, set_r = self._setters
        set_a(a)
        set_e(e)
        set_r(r)
