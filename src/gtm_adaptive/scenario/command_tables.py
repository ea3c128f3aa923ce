"""The scenario tables of the pilot's rate commands: ``[commands]`` and its elements (a doublet or
a step per ``[[commands.<axis>]]``)."""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.parameters import (
    REQUIRED,
    UNSET,
    TableObject,
    choice,
    elements,
    number,
    table,
)
from gtm_adaptive.scenario.constants import AXES, MAX_DURATION_S


@table("commands.<axis>", "one element of a rate command: a doublet or a step (amplitude in "
       "deg/s in the file).", variants={
           "doublet": ("kind", "start_s", "amplitude_deg_s", "half_period_s"),
           "step": ("kind", "start_s", "amplitude_deg_s", "duration_s"),
       })
class CommandElement(TableObject):
    """A doublet is +amplitude on [start_s, start_s + half_period_s) and -amplitude on
    [start_s + half_period_s, start_s + 2 half_period_s); a step is amplitude on
    [start_s, start_s + duration_s), or from start_s on when ``duration_s`` is None."""

    kind: str = choice(REQUIRED, ("doublet", "step"),
                       "doublet: +amplitude for half_period_s then -amplitude for "
                       "half_period_s; step: amplitude from start_s on (for duration_s if "
                       "given).")
    start_s: float = number(0.0, "Start time of the element.", "s", 0.0, MAX_DURATION_S)
    amplitude_deg_s: float = number(REQUIRED, "Rate command amplitude (sign gives the "
                                    "direction; for a doublet, the first half).", "deg/s",
                                    -30.0, 30.0)
    half_period_s: float | None = number(REQUIRED, "Doublet only: length of each half.", "s",
                                         0.0, 30.0, lo_open=True)
    duration_s: float | None = number(UNSET, "Step only: how long the step is held; absent: to "
                                      "the end.", "s", 0.0, MAX_DURATION_S, lo_open=True)

    @property
    def end_s(self) -> float:
        """Time after which the element is zero (inf for a step held to the end)."""
        if self.kind == "doublet":
            return self.start_s + 2.0 * float(self.half_period_s)
        return math.inf if self.duration_s is None else self.start_s + self.duration_s

    def value_rad_s(self, t: np.ndarray) -> np.ndarray:
        """The element's command at times ``t`` (s), in rad/s."""
        t = np.asarray(t, dtype=float)
        a = self.amplitude_rad_s
        on = (t >= self.start_s) & (t < self.end_s)
        if self.kind == "doublet":
            first = t < self.start_s + float(self.half_period_s)
            return np.where(on, np.where(first, a, -a), 0.0)
        return np.where(on, a, 0.0)


_DEFAULT_DOUBLET = ({"kind": "doublet", "start_s": 5.0, "amplitude_deg_s": 3.0,
                     "half_period_s": 2.5},)


@table("commands", "the pilot rate commands per axis, each the sum of its elements.")
class Commands(TableObject):
    p: tuple = elements(CommandElement, (), "Roll-rate command elements.")
    q: tuple = elements(CommandElement, _DEFAULT_DOUBLET, "Pitch-rate command elements.")
    r: tuple = elements(CommandElement, (), "Yaw-rate command elements.")

    def axis(self, name: str) -> tuple:
        """The elements of axis ``name`` (``"p"``, ``"q"`` or ``"r"``)."""
        if name not in AXES:
            raise KeyError(f"unknown axis {name!r}; axes: p, q, r")
        return getattr(self, name)

    def rate_command(self, t: float) -> tuple[float, float, float]:
        """The rate command ``(p, q, r)`` in rad/s at time ``t`` (s)."""
        out = []
        for elements_ in (self.p, self.q, self.r):
            total = 0.0
            for e in elements_:
                if e.start_s <= t < e.end_s:
                    if e.kind == "doublet" and t >= e.start_s + float(e.half_period_s):
                        total -= e.amplitude_rad_s
                    else:
                        total += e.amplitude_rad_s
            out.append(total)
        return (out[0], out[1], out[2])

    def rate_command_array(self, t: np.ndarray) -> np.ndarray:
        """The rate commands at times ``t`` (s, shape (N,)), in rad/s, shape (N, 3): [p, q, r]."""
        t = np.asarray(t, dtype=float).reshape(-1)
        out = np.zeros((t.size, 3))
        for j, elements_ in enumerate((self.p, self.q, self.r)):
            for e in elements_:
                out[:, j] += e.value_rad_s(t)
        return out


