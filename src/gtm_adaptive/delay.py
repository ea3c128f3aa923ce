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

from gtm_adaptive.jit import kernel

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


@kernel
def delay_push(u, buffer, state, out):
    """Push this step's command ``u`` into the ring ``buffer`` (rows: steps); ``out`` written
    with the command that reaches the aircraft now.

    ``state = [k, n, frac, 1 - frac]``: the steps pushed so far and the delay of ``n + frac``
    steps; ``k`` advances by one.
    """
    size = buffer.shape[0]
    k = int(state[0])
    n = int(state[1])
    frac = state[2]
    for i in range(u.shape[0]):
        buffer[k % size, i] = u[i]
    older = (k - n) % size
    if frac != 0.0:
        keep = state[3]
        oldest = (k - n - 1) % size
        for i in range(u.shape[0]):
            out[i] = buffer[older, i] * keep + frac * buffer[oldest, i]
    else:
        for i in range(u.shape[0]):
            out[i] = buffer[older, i]
    state[0] = k + 1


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
    buffer : ndarray, shape (n + 2, len(initial))
        State: the last commands, a ring.
    state : ndarray, shape (4,)
        State and parameters of :func:`delay_push`.
    out : ndarray
        Output: the delayed command of the current step; ``value`` is it as a tuple.
    """

    def __init__(self, steps: float, initial) -> None:
        initial = np.array(initial, dtype=float)
        self.n = math.floor(steps)
        self.frac = float(steps - self.n)
        self.initial = initial
        self.buffer = np.empty((self.n + 2, initial.size))
        self.state = np.array([0.0, self.n, self.frac, 1.0 - self.frac])
        self.out = initial.copy()
        self.reset()

    def reset(self) -> None:
        """Empty: the initial command everywhere."""
        self.buffer[:] = self.initial
        self.state[0] = 0.0
        self.out[:] = self.initial

    @property
    def value(self) -> tuple[float, ...]:
        return tuple(self.out.tolist())

    def push(self, u) -> tuple[float, ...]:
        """Push this step's command (a sequence of floats); returns the command that reaches
        the aircraft now."""
        delay_push(np.asarray(u, dtype=float), self.buffer, self.state, self.out)
        return self.value

    def step(self, u) -> np.ndarray:
        """:meth:`push`, the delayed command returned as an array."""
        self.push(u)
        return self.out.copy()
