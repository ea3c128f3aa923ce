"""What the closed loop flies: the plant interface.

A plant takes the surface command ``delta = [delta_a, delta_e, delta_r]`` (rad, the FCC's
commands after the transport delay), holds it over one step and gives its next *row*::

    row = plant.reset()          # trimmed, at t = 0
    row = plant.step(delta)      # at t + dt (the same array, filled in place)

``row`` (a float64 array) starts with the aircraft log row (the truth, the fields of
:data:`gtm_adaptive.flightdata.AIRCRAFT`); a plant with sensors of its own may follow it with a
measurement block. What the FCC measures, ``omega = (p, q, r)`` (rad/s) and
``sigma = (alpha, beta, phi, throttle)``, is ``plant.measurement``
(:class:`gtm_adaptive.plant.sensors.Measurement`: the row's columns it reads, and the
scenario's noise), which the closed loop applies to the row each step.

Implementations:

- :class:`gtm_adaptive.plant.aircraft.JSBSimAircraft`: the GTM-like twin-jet in JSBSim, with
  its sensors and actuators;
- :class:`gtm_adaptive.plant.linear.LinearRatePlant`: the linear angular-rate model (eq 18);
- :class:`gtm_adaptive.plant.recorded.RecordedPlant`: a recorded flight's aircraft rows, for
  re-flying the FCC open loop.
"""

from __future__ import annotations

from typing import Protocol


class Plant(Protocol):
    """The interface of every plant.

    Attributes
    ----------
    name : str
        What it is (``"jsbsim"``, ``"linear-nominal"``, ...).
    delta_max : numpy.ndarray, shape (3,)
        Command limits (rad), set by :meth:`reset`.
    trim : TrimResult or None
        The trim the plant starts from, set by :meth:`reset`.
    row : numpy.ndarray
        The row of the current step, set by :meth:`reset` and refilled by :meth:`step`.
    measurement : Measurement
        What the FCC measures of the row.
    """

    name: str

    def reset(self):
        """Put the plant at its trim; the row at t = 0."""

    def step(self, delta):
        """Hold ``delta`` (rad) over one step; the row at the end of the step."""
