"""Transport delay between the flight-control computer and the aircraft (paper §V).

The command computed at step ``k`` reaches the actuators at step ``k + n`` for a delay of
``n`` steps. A delay that is not a whole number of steps is either refused (scenario
``delay_mode = "exact"``, the default) or realised by linear interpolation between the two
neighbouring delayed samples (``"interpolate"``), i.e. ``(1 - f) u[k - n] + f u[k - n - 1]`` for a
delay of ``n + f`` steps. Until the buffer has history the output is the initial command (the
trim): the aircraft sees nothing of the FCC before the delay has passed.
"""

from __future__ import annotations

import math

import numpy as np

MAX_DELAY_S = 1.0


def delay_steps(delay_s: float, dt: float, *, exact: bool) -> float:
    """Delay in steps; raises ``ValueError`` for a negative, absurd or (exact) fractional delay."""
    if not math.isfinite(delay_s) or delay_s < 0 or delay_s > MAX_DELAY_S:
        raise ValueError(f"delay_s = {delay_s!r}: allowed 0 to {MAX_DELAY_S} s")
    steps = delay_s / dt
    if exact:
        n = round(steps)
        if abs(steps - n) > 1e-9 * max(1.0, steps):
            raise ValueError(
                f"delay_s = {delay_s:.6g} s is {steps:.6g} steps at rate_hz = {1 / dt:.6g}, not a "
                f"whole number; with delay_mode = 'exact' allowed: multiples of {dt:.6g} s, the "
                f"nearest being {math.floor(steps) * dt:.6g} s and {math.ceil(steps) * dt:.6g} s "
                f"(or set delay_mode = 'interpolate')"
            )
        return float(n)
    return steps


class TransportDelay:
    """Ring buffer delaying a command vector by a (possibly fractional) number of steps.

    Parameters
    ----------
    steps : float
        Delay in steps (from :func:`delay_steps`).
    initial : array_like
        Output until the delay has passed, and the buffer's fill.

    Attributes
    ----------
    value : tuple of float
        Output: the delayed command of the current step (``out`` is it as an array).
    """

    def __init__(self, steps: float, initial) -> None:
        initial = tuple(np.asarray(initial, dtype=float).tolist())
        self.n = math.floor(steps)
        self.frac = float(steps - self.n)
        self._keep = 1.0 - self.frac
        size = self.n + 2
        self._buf = [initial] * size
        self._size = size
        self._k = 0
        self.value = initial

    @property
    def out(self) -> np.ndarray:
        return np.array(self.value)

    def push(self, u) -> tuple[float, ...]:
        """Push this step's command (a sequence of floats); returns the command that reaches
        the aircraft now."""
        size = self._size
        k = self._k
        buf = self._buf
        buf[k % size] = u
        older = buf[(k - self.n) % size]
        if self.frac:
            oldest = buf[(k - self.n - 1) % size]
            keep, f = self._keep, self.frac
            self.value = tuple(a * keep + f * b for a, b in zip(older, oldest))
        else:
            self.value = tuple(older)
        self._k = k + 1
        return self.value

    def step(self, u) -> np.ndarray:
        """:meth:`push`, the delayed command returned as an array."""
        return np.array(self.push(tuple(np.asarray(u, dtype=float).tolist())))
