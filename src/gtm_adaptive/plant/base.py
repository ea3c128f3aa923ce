"""What the closed loop flies: the plant interface.

A plant takes the surface command ``delta = [delta_a, delta_e, delta_r]`` (rad, the FCC's
commands after the transport delay), holds it over one step and gives the next *measurement*::

    values, omega, sigma = plant.reset()          # trimmed, at t = 0
    values, omega, sigma = plant.step(delta)      # at t + dt

``values`` is the aircraft log row (the truth, the fields of
:data:`gtm_adaptive.flightdata.AIRCRAFT`); ``omega = (p, q, r)`` (rad/s) and
``sigma = (alpha, beta, phi, throttle)`` are what the FCC measures
(:class:`gtm_adaptive.plant.sensors.Measurement`, with the scenario's noise).

Implementations:

- :class:`gtm_adaptive.plant.aircraft.JSBSimAircraft`: the GTM-like twin-jet in JSBSim, with
  its sensors and actuators;
- :class:`gtm_adaptive.plant.linear.LinearRatePlant`: the linear angular-rate model (eq 18);
- :class:`gtm_adaptive.plant.recorded.RecordedPlant`: a recorded flight's aircraft rows, for
  re-flying the FCC open loop.
"""

from __future__ import annotations

from typing import Protocol

Measured = tuple[list[float], tuple[float, float, float], tuple[float, float, float, float]]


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
    """

    name: str

    def reset(self) -> Measured:
        """Put the plant at its trim; the measurement at t = 0."""

    def step(self, delta) -> Measured:
        """Hold ``delta`` (rad) over one step; the measurement at the end of the step."""
