"""The metrics-driven gain tuner of one axis (paper §IV), and its fixed-gain counterpart.

Block
-----
Input, every FCC step
    ``beta_sq = beta' beta`` of that step (the basis of the adaptive law).
Output
    ``gamma``, the adaptive gain in effect, and at the end of each window a
    :class:`WindowRecord`.
State
    The sum and count of ``beta_sq`` in the current window, the gain in effect, the window
    index.
Parameters
    The axis' BLSA analysis (its adaptive law's linear equivalent on the axis' loop constants:
    :meth:`gtm_adaptive.fcc.laws.base.AdaptiveLaw.analysis`), the window length in steps, the
    target phase margin and the gain bounds.

Each window of ``n = window_steps`` steps gives ``alpha0 = (1/n) sum beta' beta`` (eq 26). At
its end the tuner

1. estimates the margins of the window that just ended from the gain that was in effect
   during it, with the law's linear equivalent in the ideal open loop (for MRAC ``Gamma alpha0``
   in ``G*`` of eq 30: an a-posteriori estimate, :func:`gtm_adaptive.blsa.ideal_margins`);
2. sets the gain of the next window to the one that gives the target margin, on the branch
   that keeps the delay margin, clamped to ``[gamma_min, gamma_max]`` and never above the
   stability limit of the law's stepped update
   (:meth:`~gtm_adaptive.fcc.laws.base.AxisAnalysis.gamma_limit`) (for MRAC ``Gamma = (Gamma alpha0)* / alpha0``, where
   ``(Gamma alpha0)*`` is solved once with :func:`gtm_adaptive.blsa.solve_gamma_alpha0`;
   for a law with a leakage the search of
   :meth:`gtm_adaptive.fcc.laws.base.AxisAnalysis.gamma_for_target`);
3. tells the analysis the window is over (``analysis.end_window()``, where a law that
   accumulates statistics of its own over the window, e-modification's mean ``|e' P b|``,
   starts the next window's).

A vanishing excitation, ``alpha0 < alpha0_floor``, would ask for an unbounded gain: the next
gain is then ``gamma_max`` (or the stepped limit, if lower). A non-finite ``alpha0`` (a diverged flight) sets ``gamma_min`` and
reports nan margins. The first window uses ``gamma_init``.

:class:`FixedGain` has the same interface and window bookkeeping but never changes ``gamma``:
fixed-gain flights report the same per-window margin estimates (the paper's Fig 7 compares
the two).

The per-step part, adding one float and counting, is the kernel :func:`window_add`, which the
FCC's compiled step runs (one window for all its tuners, which share ``beta_sq`` and the window
length); at a window's end the FCC calls each tuner's :meth:`~MetricsTuner.end_window` with the
window's ``alpha0``, and the analysis runs there, once per window (a few microseconds).
:meth:`~MetricsTuner.update` does both for one tuner.
"""

from __future__ import annotations

import math
import operator
from typing import NamedTuple

import numpy as np

from gtm_adaptive import blsa
from gtm_adaptive.errors import ScenarioError, UserError
from gtm_adaptive.jit import kernel

__all__ = ["FixedGain", "MetricsTuner", "WindowRecord", "make_tuners", "window_add",
           "window_steps_for"]

AXIS_INDEX = {"p": 0, "q": 1, "r": 2}


class WindowRecord(NamedTuple):
    """What one analysis window gave.

    Attributes
    ----------
    alpha0 : float
        Window mean of ``beta' beta`` (eq 26).
    gamma : float
        The adaptive gain in effect during the window.
    gamma_alpha0 : float
        ``gamma * alpha0``, the product the margins below belong to.
    pm_est_deg : float
        Estimated phase margin of ``G*`` (eq 30) during the window (deg).
    tdm_est_s : float
        Estimated time-delay margin ``phi_m / w_g`` (s).
    wg_rad_s : float
        Gain-crossover frequency of that estimate (rad/s).
    gamma_next : float
        The gain for the next window.
    index : int
        Window number, 0 for the first.
    """

    alpha0: float
    gamma: float
    gamma_alpha0: float
    pm_est_deg: float
    tdm_est_s: float
    wg_rad_s: float
    gamma_next: float
    index: int


def window_steps_for(window_s: float, dt_s: float) -> int:
    """Number of FCC steps in an analysis window of ``window_s`` seconds.

    Parameters
    ----------
    window_s : float
        Window length ``T`` (s), the scenario's ``tuner.window_s``.
    dt_s : float
        FCC step (s), > 0.

    Returns
    -------
    int
        ``round(window_s / dt_s)``, at least 2.

    Raises
    ------
    ScenarioError
        If the window is shorter than two steps.
    """
    try:
        w = float(window_s)
    except (TypeError, ValueError):
        raise ScenarioError(f"tuner.window_s must be a number of seconds, got {window_s!r}") \
            from None
    dt = float(dt_s)
    if not (math.isfinite(dt) and dt > 0.0):
        raise ScenarioError(f"the FCC step must be positive, got {dt_s!r} s")
    if not math.isfinite(w):
        raise ScenarioError(f"tuner.window_s must be finite, got {window_s!r}")
    n = round(w / dt)
    if n < 2:
        raise ScenarioError(
            f"tuner.window_s = {w:g} s is {n} step(s) of {dt:g} s; the analysis window needs at "
            f"least 2 steps (tuner.window_s >= {2.0 * dt:g} s)")
    return n


@kernel
def window_add(window, value, steps):
    """Add one step's ``value`` to the window ``[sum, count]``; True when it holds ``steps``
    values (the window is then full; the caller takes its mean and empties it)."""
    window[0] += value
    window[1] += 1.0
    return window[1] >= steps


def _check_window(window_steps: int) -> int:
    try:
        n = operator.index(window_steps)
    except TypeError:
        raise ScenarioError(
            f"tuner.window_s gives a window of {window_steps!r} steps; it must be a whole "
            "number of FCC steps, at least 2") from None
    if n < 2:
        raise ScenarioError(
            f"tuner.window_s gives a window of {n} step(s); the analysis window needs at least "
            "2 FCC steps")
    return n


def _check_positive(field: str, value: float) -> float:
    return blsa._positive(field, value, ScenarioError)


class _WindowedGain:
    """Window bookkeeping and the per-window margin estimate shared by both gain laws."""

    def __init__(self, *, analysis, window_steps: int, gamma_init: float) -> None:
        self.analysis = analysis
        self.window_steps = _check_window(window_steps)
        self.gamma_init = _check_positive("the initial adaptive gain (gamma)", gamma_init)
        self.gamma = self.gamma_init
        self.last: WindowRecord | None = None
        self._margins = analysis.margins
        self._end_window = getattr(analysis, "end_window", None)
        self._window = np.zeros(2)
        self._index = 0

    def reset(self) -> None:
        """Back to the state before the first step (``gamma = gamma_init``, no record)."""
        self.gamma = self.gamma_init
        self.last = None
        self._window[:] = 0.0
        self._index = 0

    def _next_gamma(self, alpha0: float) -> float:  # pragma: no cover - overridden
        raise NotImplementedError

    def update(self, beta_sq: float) -> bool:
        """Account one step's ``beta' beta``.

        Parameters
        ----------
        beta_sq : float
            ``beta' beta`` of this step.

        Returns
        -------
        bool
            True when this step ended a window: ``last`` then holds its record and ``gamma``
            is the gain for the next window.
        """
        if not window_add(self._window, beta_sq, self.window_steps):
            return False
        alpha0 = float(self._window[0] / self._window[1])
        self._window[:] = 0.0
        self.end_window(alpha0)
        return True

    def end_window(self, alpha0: float) -> WindowRecord:
        """End a window whose mean of ``beta' beta`` was ``alpha0``: its margins (from the gain
        that was in effect), the gain of the next window, the window's record (also
        :attr:`last`)."""
        gamma = self.gamma
        g = gamma * alpha0
        if math.isfinite(g) and g >= 0.0:
            m = self._margins(gamma, alpha0)
            pm, tdm, wg = m.pm_deg, m.tdm_s, m.wg_rad_s
        else:
            pm = tdm = wg = math.nan
        gamma_next = self._next_gamma(alpha0)
        if self._end_window is not None:
            self._end_window()
        self.last = WindowRecord(alpha0, gamma, g, pm, tdm, wg, gamma_next, self._index)
        self._index += 1
        self.gamma = gamma_next
        return self.last


class MetricsTuner(_WindowedGain):
    """Re-computes the adaptive gain of one axis every window to hold a target phase margin.

    Parameters
    ----------
    analysis : AxisAnalysis
        The axis' BLSA analysis (:meth:`gtm_adaptive.fcc.laws.base.AdaptiveLaw.analysis`).
    target_pm_deg : float
        Target phase margin (deg), ``0 < target <=`` the largest margin the law reaches on the
        axis (65.53 deg for MRAC with the paper's pitch gains).
    window_steps : int
        Steps per analysis window, >= 2 (see :func:`window_steps_for`).
    gamma_init : float
        Gain of the first window, > 0 (it need not lie within the bounds; the bounds apply from
        the second window on).
    gamma_min, gamma_max : float
        Bounds of the computed gain, ``0 < gamma_min <= gamma_max``.
    alpha0_floor : float
        Below this window mean of ``beta' beta`` the excitation counts as vanished and the next
        gain is ``gamma_max`` (default 1e-6, >= 0).

    Attributes
    ----------
    gamma : float
        Output: the gain in effect now.
    last : WindowRecord or None
        Output: the record of the last window that ended.

    Raises
    ------
    ScenarioError
        For a window shorter than 2 steps or bad gain bounds (naming ``tuner.window_s``,
        ``tuner.gamma_min``, ``tuner.gamma_max``).
    gtm_adaptive.blsa.UnreachableMarginError
        For a target above the reachable limit or not positive (naming
        ``tuner.target_pm_deg``).
    """

    def __init__(self, *, analysis, target_pm_deg: float, window_steps: int,
                 gamma_init: float, gamma_min: float, gamma_max: float,
                 alpha0_floor: float = 1e-6) -> None:
        super().__init__(analysis=analysis, window_steps=window_steps, gamma_init=gamma_init)
        self.gamma_min = _check_positive("tuner.gamma_min", gamma_min)
        self.gamma_max = _check_positive("tuner.gamma_max", gamma_max)
        if self.gamma_min > self.gamma_max:
            raise ScenarioError(
                f"tuner.gamma_min = {self.gamma_min:g} is above tuner.gamma_max = "
                f"{self.gamma_max:g}; the bounds must satisfy 0 < gamma_min <= gamma_max")
        floor = float(alpha0_floor)
        if not (math.isfinite(floor) and floor >= 0.0):
            raise ScenarioError(f"tuner.alpha0_floor must be >= 0, got {alpha0_floor!r}")
        self.alpha0_floor = floor
        try:
            analysis.check_target(target_pm_deg)
        except blsa.UnreachableMarginError as exc:
            raise blsa.UnreachableMarginError(f"tuner.target_pm_deg: {exc}") from None
        except (UserError, blsa.BLSAError) as exc:  # pragma: no cover - loop validated
            raise ScenarioError(f"tuner.target_pm_deg: {exc}") from None
        self.target_pm_deg = float(target_pm_deg)
        self._for_target = analysis.gamma_for_target
        self._limit = getattr(analysis, "gamma_limit", lambda alpha0: math.inf)

    def _next_gamma(self, alpha0: float) -> float:
        if not math.isfinite(alpha0):
            return self.gamma_min
        if alpha0 < self.alpha0_floor or alpha0 <= 0.0:
            return min(self.gamma_max, self._limit(max(alpha0, 0.0)))
        return self._for_target(self.target_pm_deg, alpha0, self.gamma_min, self.gamma_max)


class FixedGain(_WindowedGain):
    """A fixed adaptive gain with the tuner's interface: it only reports per-window margins.

    Parameters
    ----------
    analysis : AxisAnalysis
        The axis' BLSA analysis, for the per-window margins.
    window_steps : int
        Steps per analysis window, >= 2.
    gamma_init : float
        The fixed gain, > 0.

    Attributes
    ----------
    gamma : float
        The fixed gain (never changes).
    last : WindowRecord or None
        The record of the last window that ended (``gamma_next == gamma``).
    """

    def _next_gamma(self, alpha0: float) -> float:
        return self.gamma


def make_tuners(params, analysis, gamma_init) -> tuple[list[tuple[str, int, object]], list[int]]:
    """The tuners of an FCC's analysed axes, and the axes that follow them.

    Parameters
    ----------
    params : FCCParameters
        ``adaptation``, ``tuned_axes``, ``gamma_apply_to`` and the tuner settings.
    analysis : callable
        ``analysis(j)``: the BLSA analysis of axis ``j`` (the law's).
    gamma_init : callable
        ``gamma_init(j)``: the gain of axis ``j`` in the first window.

    Returns
    -------
    tuners : list of (axis, index, tuner)
        A :class:`MetricsTuner` per analysed axis with ``adaptation = "tuned"``, a
        :class:`FixedGain` with ``"fixed"``; none with ``"off"``.
    followers : list of int
        With one scalar gain (``tuned`` and ``gamma_apply_to = "all"``), the axes not analysed,
        which take the smallest tuned gain.
    """
    tuners: list[tuple[str, int, object]] = []
    if params.adaptation != "off":
        for axis in params.tuned_axes:
            j = AXIS_INDEX[axis]
            common = {"analysis": analysis(j), "window_steps": params.window_steps,
                      "gamma_init": float(gamma_init(j))}
            if params.adaptation == "tuned":
                tuner = MetricsTuner(target_pm_deg=params.target_pm_deg,
                                     gamma_min=params.gamma_min, gamma_max=params.gamma_max,
                                     **common)
            else:
                tuner = FixedGain(**common)
            tuners.append((axis, j, tuner))
    tuned = {j for _, j, _ in tuners}
    followers = ([j for j in range(3) if j not in tuned]
                 if params.adaptation == "tuned" and params.gamma_apply_to == "all" else [])
    return tuners, followers
