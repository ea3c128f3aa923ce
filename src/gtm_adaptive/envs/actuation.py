"""What an agent's action does to the aircraft: a plant that adds it to the FCC's command.

:class:`ActuatedPlant` wraps the plant a :class:`~gtm_adaptive.flight.Flight` flies and stands in
its place (the Flight's ``plant`` argument takes any plant object). The Flight steps it with the
FCC's surface command after the transport delay; the wrapper changes that command before the
aircraft holds it, by the mode it is in:

``"fcc"``
    the FCC's command, untouched (the same object, so a flight is the FCC's bit for bit);
``"residual"``
    the FCC's command plus the agent's residual (rad), the residual delayed as the FCC's command
    is (the scenario's ``delay_s``; a delay is linear, so this is the delayed sum), the sum held
    within the plant's command limits; a residual of zeros leaves the command untouched;
``"surfaces"``
    the agent's surface command (rad) delayed as the FCC's would be, within the limits; the
    FCC's command is dropped (the FCC still runs and gives its reference model and error).

Everything else (``delta_max``, ``trim``, ``measures_truth``, ``channels``, ...) is the wrapped
plant's, so the Flight sees the plant it would have flown. The wrapper uses nothing of the
Flight but its plant interface (:mod:`gtm_adaptive.plant.base`).
"""

from __future__ import annotations

import numpy as np

from gtm_adaptive.delay import TransportDelay

MODES = ("fcc", "residual", "surfaces")
ZERO = (0.0, 0.0, 0.0)


class ActuatedPlant:
    """A plant whose surface command an agent adds to or replaces.

    Parameters
    ----------
    plant : Plant
        The plant that flies (:func:`gtm_adaptive.assembly.make_plant`).
    delay_steps : float
        The scenario's transport delay in steps (``Scenario.delay_steps``): the agent's command
        reaches the aircraft as late as the FCC's.
    delta_trim : array_like, shape (3,)
        The trim command (rad): what a delayed surface command is until the delay has passed.
    mode : str
        One of :data:`MODES`.

    Attributes
    ----------
    command : tuple of 3 float
        The agent's command of the coming step: a residual or surface command (rad).
    applied : tuple of 3 float
        The command the aircraft held over the last step (rad).
    """

    def __init__(self, plant, delay_steps: float, delta_trim, mode: str = "fcc") -> None:
        if mode not in MODES:
            raise ValueError(f"mode = {mode!r}; allowed: {', '.join(MODES)}")
        self._plant = plant
        self._delay_steps = delay_steps
        self._trim = tuple(float(x) for x in np.asarray(delta_trim, dtype=float))
        self.mode = mode
        self.command = ZERO if mode != "surfaces" else self._trim
        self.applied = self._trim
        self._delay = None
        self._limits = None

    def __getattr__(self, name):
        # only called for what the wrapper does not have itself: the plant's attributes
        if name.startswith("__") or name == "_plant":
            raise AttributeError(name)
        return getattr(self._plant, name)

    def reset(self):
        """The wrapped plant's reset; the agent's delay starts empty (zeros, or the trim)."""
        out = self._plant.reset()
        self._limits = tuple(float(x) for x in np.asarray(self._plant.delta_max, dtype=float))
        fill = self._trim if self.mode == "surfaces" else ZERO
        self._delay = TransportDelay(self._delay_steps, fill)
        self.command = fill
        self.applied = self._trim
        return out

    def step(self, delta):
        """Hold the FCC's delayed command ``delta``, changed by the agent's (see the module)."""
        mode = self.mode
        if mode == "residual":
            r = self._delay.push(self.command)
            if r[0] or r[1] or r[2]:
                delta = tuple(min(max(d + x, -m), m) for d, x, m in zip(delta, r, self._limits))
        elif mode == "surfaces":
            s = self._delay.push(self.command)
            delta = tuple(min(max(x, -m), m) for x, m in zip(s, self._limits))
        self.applied = delta
        return self._plant.step(delta)
