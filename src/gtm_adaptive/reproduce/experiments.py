"""Running the report's flights and delay-margin searches, each once, cached by their inputs.

Every experiment is a shipped scenario plus ``--set`` overrides, so that each number in the
report can be reproduced with ``gtm-adaptive fly`` or ``gtm-adaptive delay-margin``
(:func:`command`). The studies ask :class:`Experiments` for what they need; a flight or search
that two studies share is run once. The delay-margin searches run their probes in parallel
(:func:`gtm_adaptive.delay_margin.search`); plain flights run in this process.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gtm_adaptive.delay_margin import DelayMarginResult, fly_judged, probe, search
from gtm_adaptive.flightdata import FlightData
from gtm_adaptive.outcome import Verdict, judge
from gtm_adaptive.stats import finite_median

#: The paper's two cases: the adjusted (tuned) gain and the fixed Γ = 1000.
ADJUSTED = "scenarios/damaged_metrics_driven.toml"
FIXED = "scenarios/damaged_fixed_gain.toml"


@dataclass
class Options:
    """How much to run: ``quick`` for the CI smoke run.

    Attributes
    ----------
    quick : bool
        30 s flights, bisection to 0.02 s; the studies also take fewer points.
    workers : int or None
        Parallel flights of each delay-margin search (default: the machine's cores).
    resolution_s : float or None
        Final bracket of the searches (default 0.005 s, quick 0.02 s).
    """

    quick: bool = False
    workers: int | None = None
    resolution_s: float | None = None

    @property
    def base_overrides(self) -> list[str]:
        """Overrides of every experiment (the quick run's shorter flights)."""
        return ["duration_s=30"] if self.quick else []

    @property
    def resolution(self) -> float:
        if self.resolution_s is not None:
            return self.resolution_s
        return 0.02 if self.quick else 0.005


@dataclass
class FlightRun:
    """A flight flown for the report: what was flown, its data and how it ended."""

    label: str
    scenario_path: str
    overrides: tuple[str, ...]
    data: FlightData
    status: dict
    dt: float
    stable: bool
    tail_rms_dps: float
    summary: dict
    verdict: Verdict | None = None

    def series(self, spec, name: str) -> np.ndarray:
        return self.data.column(spec, name)

    @property
    def t(self) -> np.ndarray:
        return self.data.times()

    def windows(self, axis: str = "q") -> list[tuple[float, dict]]:
        return self.data.windows.get(axis, [])

    def window_values(self, key: str, axis: str = "q", skip_first: bool = True) -> np.ndarray:
        """One value of the tuner's windows, by default those after the first (which flies the
        initial gain)."""
        rows = self.windows(axis)[1 if skip_first else 0:]
        return np.array([r[key] for _, r in rows], dtype=float)

    def window_median(self, key: str, axis: str = "q") -> float:
        """Median of :meth:`window_values` (nan without windows)."""
        return finite_median(self.window_values(key, axis))

    def rms_dps(self, axis: str) -> float:
        """RMS rate tracking error of one axis over the flight (deg/s)."""
        return float(self.summary["rms_error_dps"][axis])

    @property
    def outcome(self) -> str:
        """``departed at T s``, ``stable``, ``unstable: growing``, ``unstable: limit cycle``
        or ``undecided at the cap`` (the criterion's verdict, :class:`Verdict`): no
        parentheses, so that a legend can put it in its own."""
        if self.status["status"] == "departed":
            return f"departed at {self.status['t_end_s']:.1f} s"
        if self.stable:
            return "stable"
        if self.verdict is None:
            return "unstable"
        kind = self.verdict.kind
        return "undecided at the cap" if kind == "undecided" else f"unstable: {kind}"


class Experiments:
    """Runs flights and searches for the report, each once (results are cached by their inputs).

    Parameters
    ----------
    root : Path
        Folder that holds ``scenarios/``.
    options : Options
    log : callable
        ``log(message)`` after each new flight or search.
    """

    def __init__(self, root: Path, options: Options, log: Callable[[str], None]) -> None:
        self.root = root
        self.options = options
        self.log = log
        self._flights: dict[tuple, FlightRun] = {}
        self._searches: dict[tuple, DelayMarginResult] = {}

    def scenario(self, path: str, overrides: Sequence[str] = ()):
        """The scenario ``path`` with the run's base overrides and ``overrides``."""
        from gtm_adaptive.scenario import load_scenario

        return load_scenario(self.root / path,
                             overrides=[*self.options.base_overrides, *overrides])

    def fly(self, label: str, path: str, overrides: Sequence[str] = ()) -> FlightRun:
        """Fly the scenario (once; ``label`` names it in the progress log)."""
        from gtm_adaptive.flight import Flight
        from gtm_adaptive.summary import summarize

        key = (path, tuple(overrides))
        if key not in self._flights:
            sc = self.scenario(path, overrides)
            flight = Flight(sc)
            st = flight.run()
            verdict = judge(flight.data, st.status, flight.dt, reason=st.reason)
            if not verdict.decided:  # the criterion flies it on, as the searches do
                verdict = fly_judged(sc.to_toml(), f"{path} (flown on)")[1]
            summary = summarize(flight.data, st.as_dict(), flight.delta_max,
                                flight.dt)
            self._flights[key] = FlightRun(label, path, tuple(overrides), flight.data,
                                           st.as_dict(), flight.dt, verdict.stable,
                                           verdict.tail_rms_dps, summary, verdict)
            self.log(f"flew {label}: {st.status}")
        return self._flights[key]

    def delay_margin(self, label: str, path: str, overrides: Sequence[str] = (),
                     plant: str = "jsbsim") -> DelayMarginResult:
        """The tolerated delay of the scenario flown against ``plant`` (searched once)."""
        key = (path, tuple(overrides), plant)
        if key not in self._searches:
            t0 = time.monotonic()
            sc = self.scenario(path, overrides)
            result = search(sc, resolution_s=self.options.resolution, max_delay_s=0.5,
                            workers=self.options.workers, plant=plant)
            self._searches[key] = result
            self.log(f"delay margin of {label}{'' if plant == 'jsbsim' else ', ' + plant}: "
                     f"{bracket_text(result.bracket_s)} ({time.monotonic() - t0:.1f} s)")
        return self._searches[key]

    def delay_margin_seeds(self, label: str, path: str, overrides: Sequence[str],
                           seeds: Sequence[int]):
        """The tolerated delay of the scenario over ``seeds``
        (:func:`gtm_adaptive.delay_margin.search_seeds`, searched once)."""
        from gtm_adaptive.delay_margin import search_seeds

        key = (path, tuple(overrides), "seeds", tuple(seeds))
        if key not in self._searches:
            t0 = time.monotonic()
            sc = self.scenario(path, overrides)
            result = search_seeds(sc, list(seeds), resolution_s=self.options.resolution,
                                  max_delay_s=0.5, workers=self.options.workers)
            self._searches[key] = result
            s = result.summary()
            self.log(f"delay margin of {label} over {len(seeds)} seeds: median "
                     f"{s['median_s']:.4f} s, 5-95 % {s['p05_s']:.4f}-{s['p95_s']:.4f} s "
                     f"({time.monotonic() - t0:.1f} s)")
        return self._searches[key]

    def probe_at(self, path: str, overrides: Sequence[str], delay_s: float) -> bool:
        """Is the flight stable with exactly ``delay_s`` (interpolated between steps)?"""
        sc = self.scenario(path, [*overrides, "delay_mode=interpolate"])
        return probe(sc.to_toml(), float(delay_s), f"{path} (interpolated delay)").stable


def tolerated(bracket) -> float:
    """Tolerated delay of a search's bracket (0 when the flight is unstable without delay)."""
    return bracket[0] if bracket[0] is not None else 0.0


def bracket_text(bracket) -> str:
    lo, hi = bracket
    if lo is None:
        return "unstable without delay"
    if hi is None:
        return f">= {lo:.4f} s"
    return f"{lo:.4f} s (first unstable {hi:.4f} s)"


def estimate_standing(estimate_s: float, bracket) -> str:
    """Where a BLSA delay-margin estimate stands against a search's final bracket.

    Returns
    -------
    str
        ``"below"``: at or below the tolerated delay (conservative); ``"bracket"``: above it but
        below the first unstable delay, so the searched steps cannot tell; ``"above"``: at or
        beyond the first unstable delay, or not finite.
    """
    lo, hi = tolerated(bracket), bracket[1]
    if not math.isfinite(estimate_s):
        return "above"
    if estimate_s <= lo:
        return "below"
    if hi is not None and estimate_s < hi:
        return "bracket"
    return "above"


def command(kind: str, path: str, overrides: Sequence[str] = (), extra: str = "") -> str:
    """The ``gtm-adaptive`` command line that reproduces an experiment."""
    sets = " ".join(f"--set '{o}'" if any(c in o for c in "[]\" ") else f"--set {o}"
                    for o in overrides)
    return " ".join(x for x in (f"gtm-adaptive {kind}", path, sets, extra) if x)


def delay_override(delay_s: float) -> str:
    """``delay_s=…`` with a value that is a whole number of steps to 1e-9."""
    return f"delay_s={delay_s:.10g}"
