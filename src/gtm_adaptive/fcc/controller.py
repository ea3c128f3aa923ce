"""The interface of a flight-control computer, and the layout of its per-step output.

The closed loop (:mod:`gtm_adaptive.flight`) steps any object with this interface: reference
model + PI + dynamic inversion + an MRAC-family law
(:class:`~gtm_adaptive.fcc.computer.FlightControlComputer`), or an FCC of another structure (an
L1 adaptive controller) in a module of its own.

Every step :meth:`Controller.compute` returns :data:`OUTPUT_SIZE` floats, named by the slices
below: the first 18 columns of the ``/fcc`` log row (command, reference, error, u_e, u_ad, the
surface command) and the ``/adaptive`` row (gains, weight norms, beta' beta). A controller that
has no such quantity (no reference model, no weights) reports what stands in its place and says
so in its docstring.

A controller's step is a kernel (:mod:`gtm_adaptive.jit`)::

    code = step(omega_c, omega, sigma, mem)

on its memory ``mem``, a :class:`~gtm_adaptive.jit.Layout` buffer whose first two fields are
``out`` (:data:`OUTPUT_SIZE`, written each step) and ``sat`` (3: 1.0 on a saturated axis). The
returned ``code`` has bit :data:`WINDOW_ENDED` when the step filled a tuner window, and the
saturated axes in bits 1-3. The loop compiles it into its own step;
:class:`CompiledController` is the Python side (``compute``, the tuners at a window's end).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from gtm_adaptive import jit
from gtm_adaptive.flightdata import ADAPTIVE, FCC

#: Columns of the ``/fcc`` row that the controller computes (the delayed command is the loop's).
FCC_COLUMNS = FCC.index("delta_r_cmd_rad") + 1
OUTPUT_SIZE = FCC_COLUMNS + len(ADAPTIVE.fields)

#: Named parts of :attr:`Controller.out`.
OUT_FCC = slice(0, FCC_COLUMNS)
OUT_ERROR = slice(FCC.index("err_p_rad_s"), FCC.index("err_r_rad_s") + 1)
OUT_UAD = slice(FCC.index("uad_p_rad_s2"), FCC.index("uad_r_rad_s2") + 1)
OUT_COMMAND = slice(FCC.index("delta_a_cmd_rad"), FCC_COLUMNS)
OUT_ADAPTIVE = slice(FCC_COLUMNS, OUTPUT_SIZE)
OUT_BETA_SQ = FCC_COLUMNS + ADAPTIVE.index("beta_sq")

#: First column of each quantity in the output, for the kernels (three columns each).
COL_CMD = FCC.index("cmd_p_rad_s")
COL_REF = FCC.index("ref_p_rad_s")
COL_ERR = FCC.index("err_p_rad_s")
COL_UE = FCC.index("ue_p_rad_s2")
COL_UAD = FCC.index("uad_p_rad_s2")
COL_COMMAND = FCC.index("delta_a_cmd_rad")
COL_GAIN = FCC_COLUMNS + ADAPTIVE.index("gamma_p")
COL_WNORM = FCC_COLUMNS + ADAPTIVE.index("wnorm_p")

#: Field indices every controller's memory starts with.
OUT_FIELD = 0
SAT_FIELD = 1

#: Bit of a step's code: a tuner window ended.
WINDOW_ENDED = 1


class Controller(Protocol):
    """What the closed loop needs of a flight-control computer.

    Attributes
    ----------
    out : tuple of float
        The last step's output, :data:`OUTPUT_SIZE` floats (see the slices above).
    sat : tuple of 3 bool
        The axes whose surface command is at its limit this step.
    windows : list of (axis, record)
        Tuner windows that ended during the last step (usually empty); a record is a
        NamedTuple or mapping of :data:`gtm_adaptive.flightdata.TUNER_FIELDS` and more.
    tuners : list
        The axes' tuners, ``(axis, index, tuner)``; empty when nothing is analysed.
    kernel : function
        The step kernel (module docstring), with ``mem`` its memory.
    """

    out: tuple[float, ...]
    sat: tuple[bool, bool, bool]
    windows: list
    tuners: list

    def reset(self) -> None:
        """Back to the state before the first step."""

    def compute(self, omega_c, omega, sigma) -> tuple[float, ...]:
        """This step's output from the rate command and the measurements; advances the state."""

    def close_windows(self) -> list:
        """After a step whose code had :data:`WINDOW_ENDED`: the tuners' analysis of the window
        and the gains of the next; returns :attr:`windows`."""


class CompiledController:
    """The Python side of a controller whose step is a kernel on its memory.

    A subclass sets :attr:`kernel` (its step), :attr:`mem` and :attr:`v` (the memory and its
    fields as views; ``v.window`` the tuners' window ``[sum, count]``), :attr:`tuners`,
    :attr:`followers`, and defines :meth:`set_gain`.
    """

    kernel = None
    tuners: list
    followers: list

    def __init__(self) -> None:
        self.windows: list[tuple[str, object]] = []
        self._step = None

    @property
    def out(self) -> tuple[float, ...]:
        return tuple(self.v.out.tolist())

    @property
    def sat(self) -> tuple[bool, bool, bool]:
        s = self.v.sat
        return (bool(s[0]), bool(s[1]), bool(s[2]))

    @property
    def delta_cmd(self) -> np.ndarray:
        return self.v.out[OUT_COMMAND].copy()

    @property
    def saturated(self) -> np.ndarray:
        return self.v.sat != 0.0

    @property
    def omega_e(self) -> np.ndarray:
        return self.v.out[OUT_ERROR].copy()

    @property
    def beta_sq(self) -> float:
        return float(self.v.out[OUT_BETA_SQ])

    def compute(self, omega_c, omega, sigma) -> tuple[float, ...]:
        """Compute this step's surface command and advance the FCC's states over the step.

        Parameters
        ----------
        omega_c : sequence of 3 float
            Rate command (rad/s).
        omega : sequence of 3 float
            Sensed body rates p, q, r (rad/s).
        sigma : sequence of 4 float
            Sensed alpha, beta, phi (rad) and throttle (norm).

        Returns
        -------
        tuple of float
            :attr:`out`; the surface command is ``out[OUT_COMMAND]``. The gains in it are the
            ones in effect during the step; :attr:`sat` holds the saturation flags, and
            :attr:`windows` the tuner windows the step ended.
        """
        inputs = (np.asarray(omega_c, dtype=float), np.asarray(omega, dtype=float),
                  np.asarray(sigma, dtype=float))
        if self._step is None and jit.plan(1):
            self._step = jit.compiled(self.kernel)
        if self._step is not None:
            code = self._step(*inputs, self.mem)
        else:
            code = jit.interpreted(self.kernel)(*inputs, *jit.views(self.mem))
        if code & WINDOW_ENDED:
            self.close_windows()
        elif self.windows:
            self.windows.clear()
        return self.out

    def step(self, omega_c, omega, sigma, fcc_row: np.ndarray,
             adaptive_row: np.ndarray) -> np.ndarray:
        """:meth:`compute`, with the step's signals written into log rows.

        The signals go into ``fcc_row`` and ``adaptive_row`` (layouts of ``flightdata.FCC`` and
        ``flightdata.ADAPTIVE``; the delayed command, columns 18:21 of the FCC row, is the
        caller's). Returns the surface command (rad) as an array.
        """
        self.compute(omega_c, omega, sigma)
        out = self.v.out
        fcc_row[OUT_FCC] = out[OUT_FCC]
        adaptive_row[:] = out[OUT_ADAPTIVE]
        return out[OUT_COMMAND].copy()

    def close_windows(self) -> list:
        """The tuners' end of a window: each analyses the window that ended (its ``alpha0``, the
        mean of ``beta' beta``) and sets the gain of its axis for the next; the axes that follow
        them take the smallest. Returns :attr:`windows`, ``(axis, record)`` of each."""
        window = self.v.window
        alpha0 = float(window[0] / window[1])
        window[:] = 0.0
        self.windows.clear()
        for axis, j, tuner in self.tuners:
            tuner.end_window(alpha0)
            self.set_gain(j, tuner.gamma)
            self.windows.append((axis, tuner.last))
        if self.followers:
            g = min(tuner.gamma for _, _, tuner in self.tuners)
            for j in self.followers:
                self.set_gain(j, g)
        return self.windows

    def set_gain(self, axis: int, gain: float) -> None:  # pragma: no cover - abstract
        """Set the adaptive gain of ``axis`` for the steps to come."""
        raise NotImplementedError


def share(block, **views) -> None:
    """Make ``block``'s arrays (its attributes named by ``views``) the given views of a
    controller's memory: their values are copied in, and the block then reads and writes the
    memory itself."""
    for name, view in views.items():
        view[...] = getattr(block, name)
        setattr(block, name, view)
