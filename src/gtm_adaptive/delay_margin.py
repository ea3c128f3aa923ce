"""The largest added transport delay a nonlinear flight tolerates (paper §V, Fig 10 left).

Each probe is a whole flight of the scenario with ``delay_s`` set, judged by the stability
criterion of :mod:`gtm_adaptive.outcome` (:data:`~gtm_adaptive.outcome.CRITERION`, stated in
every output). The delay is searched over whole steps (the delay block is exact for multiples of
the step) down to ``resolution_s`` or one step, whichever is larger.

The search is a fixed-arity bisection: each round probes the :data:`CUTS` delays that split the
bracket into equal parts and keeps the part between the last stable and the first unstable of
them. The probes a round asks for depend only on the results so far, never on how many run at
once, so the tolerated delay is one number for a scenario and a resolution, whatever the number
of worker processes (which only sets how many of a round's probes fly at the same time).

Probes fly the JSBSim aircraft or the linear rate model (``plant``: a name of
:data:`gtm_adaptive.assembly.PLANTS`), with the same FCC, delay and criterion.

A probe is flown on past the scenario's ``duration_s`` while its verdict is undecided, every
:data:`~gtm_adaptive.outcome.EXTEND_S` up to :data:`~gtm_adaptive.outcome.CAP_S`
(:func:`fly_judged`). In disturbed air (:func:`gtm_adaptive.scenario.is_disturbed`) every probe is
judged against the reference: the flight without added delay, flown to the cap once. With seeds
(:func:`search_seeds`) each seed is one search, every random draw of its flights seeded from it
(:func:`gtm_adaptive.scenario.seed_overrides`), and the result is the tolerated delay per seed,
its median and its 5-95 % range.
"""

from __future__ import annotations

import datetime
import functools
import math
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from gtm_adaptive import jit, paths
from gtm_adaptive.assembly import PLANTS
from gtm_adaptive.flightdata import FCC
from gtm_adaptive.flightlog import FlightLogError
from gtm_adaptive.flightlog.format import plain
from gtm_adaptive.outcome import (
    CAP_S,
    CRITERION,
    ERRORS,
    EXTEND_S,
    envelope,
    judge,
    median_tdm_estimate,
)
from gtm_adaptive.processes import kill_pool, start_pool
from gtm_adaptive.registry import registered, restore

#: Interior probes per bisection round (the bracket is split into ``CUTS + 1`` parts).
CUTS = 2
#: The most probes a round of one search flies at once (the first round flies no delay and the
#: largest): more worker processes than that, per seed searched, would only wait.
PARALLEL_PROBES = max(2, CUTS)
#: ``--oversubscribe`` allows at most this many worker processes per core.
OVERSUBSCRIBE = 4

__all__ = ["CUTS", "OVERSUBSCRIBE", "PARALLEL_PROBES", "PLANTS", "DelayMarginResult", "Probe",
           "SeedsResult", "default_workers", "fly_judged", "log_path", "probe", "search",
           "search_seeds"]


@dataclass(frozen=True)
class Probe:
    """One flight of the search and its verdict (:class:`gtm_adaptive.outcome.Verdict`)."""

    delay_s: float
    stable: bool
    status: str
    reason: str
    tail_rms_dps: float
    growth_per_s: float
    tdm_estimate_s: float | None
    verdict: str = ""
    verdict_reason: str = ""
    growth_ci_per_s: float = math.nan
    amplitude_dps: float = math.nan
    judged_s: float = 0.0
    activity: dict | None = None
    """The flight without added delay: :func:`gtm_adaptive.activity.activity` from the damage
    (or the start) to the scenario's end; None for the other probes."""


@dataclass
class DelayMarginResult:
    """Outcome of :func:`search`."""

    scenario: str
    criterion: str
    tolerated_delay_s: float
    bracket_s: tuple[float | None, float | None]
    tdm_estimate_s: float | None
    resolution_s: float
    probes: list[Probe] = field(default_factory=list)
    logs: dict[str, str] = field(default_factory=dict)
    plant: str = "jsbsim"
    seed: int | None = None

    def as_dict(self) -> dict:
        d = asdict(self)
        d["bracket_s"] = list(self.bracket_s)
        d["probes"] = sorted(d["probes"], key=lambda p: p["delay_s"])
        return d

    def to_json(self) -> dict:
        """The result's one JSON form (``delay-margin --json``, the campaign's ``delay_margin``
        measure): :meth:`as_dict` with non-finite numbers as ``null`` (strict JSON) and
        ``unstable_without_delay`` (no delay tried was stable)."""
        d = plain(self.as_dict())
        d["unstable_without_delay"] = d["bracket_s"][0] is None
        return d


@dataclass
class SeedsResult:
    """Outcome of :func:`search_seeds`: one search a seed, and the distribution."""

    scenario: str
    criterion: str
    seeds: list[int]
    results: list[DelayMarginResult]

    @property
    def tolerated_s(self) -> list[float]:
        return [r.tolerated_delay_s for r in self.results]

    def summary(self) -> dict:
        """The tolerated delay's ``median_s``, ``p05_s`` and ``p95_s`` over the seeds (numpy's
        linear percentiles) and ``per_seed`` (seed, tolerated, bracket)."""
        t = np.array(self.tolerated_s, dtype=float)
        p05, med, p95 = (float(x) for x in np.percentile(t, [5.0, 50.0, 95.0]))
        return {"median_s": med, "p05_s": p05, "p95_s": p95,
                "min_s": float(t.min()), "max_s": float(t.max()),
                "activity": self.activity(),
                "per_seed": [{"seed": s, "tolerated_delay_s": r.tolerated_delay_s,
                              "bracket_s": list(r.bracket_s)}
                             for s, r in zip(self.seeds, self.results)]}

    def activity(self) -> dict:
        """Each figure of the flights without added delay
        (:func:`gtm_adaptive.activity.activity`) over the seeds: ``{figure: {key: {"median",
        "p05", "p95"}}}``, the percentiles over the seeds whose flight has the figure."""
        flights = [next((p.activity for p in r.probes if p.activity is not None), None)
                   for r in self.results]
        flights = [f for f in flights if f is not None]
        out: dict = {}
        for figure in ("rms_surface_rate_deg_s", "uad_hf_rms", "rms_error_dps", "wnorm_growth"):
            keys = flights[0][figure] if flights else {}
            out[figure] = {}
            for key in keys:
                x = np.array([f[figure][key] for f in flights], dtype=float)
                x = x[np.isfinite(x)]
                out[figure][key] = ({"median": float(np.median(x)),
                                     "p05": float(np.percentile(x, 5.0)),
                                     "p95": float(np.percentile(x, 95.0))} if x.size else
                                    {"median": math.nan, "p05": math.nan, "p95": math.nan})
        return out

    def as_dict(self) -> dict:
        return {"scenario": self.scenario, "criterion": self.criterion, **self.summary(),
                "searches": [r.as_dict() for r in self.results]}

    def to_json(self) -> dict:
        """The one JSON form (``delay-margin --seeds --json``, the campaign measure with
        ``seeds``): :meth:`as_dict` with each search as :meth:`DelayMarginResult.to_json`."""
        d = plain(self.as_dict())
        d["searches"] = [r.to_json() for r in self.results]
        return d


def default_workers() -> int:
    """Worker processes by default: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not on Linux
        return max(1, os.cpu_count() or 1)


def log_path(folder: str | Path, scenario_name: str, label: str, delay_s: float,
             now: datetime.datetime | None = None) -> Path:
    """Where a bracket flight's log goes: ``<name>-delay-<label>-<delay>s-<YYYYmmdd-HHMMSS>.mcap``
    in ``folder`` (its own name each run: a log is never overwritten; two searches in one
    second take ``-2``, ``-3``, ... as the file is created)."""
    stamp = (now or datetime.datetime.now()).strftime("%Y%m%d-%H%M%S")
    stem = paths.safe_file_stem(f"{scenario_name}-delay-{label}-{delay_s:.4f}s-{stamp}")
    return Path(folder) / f"{stem}.mcap"


def checkpoints(duration_s: float, cap_s: float) -> list[float]:
    """Flight lengths at which a flight is judged: its own, then every
    :data:`~gtm_adaptive.outcome.EXTEND_S` up to ``cap_s`` (only its own when it is longer)."""
    times = [float(duration_s)]
    while times[-1] + EXTEND_S < cap_s - 1e-9:
        times.append(times[-1] + EXTEND_S)
    if cap_s > times[-1] + 1e-9:
        times.append(float(cap_s))
    return times


def fly_judged(scenario_toml: str, source: str, overrides=(), *, plant="jsbsim", sinks=(),
               reference=None, cap_s: float = CAP_S, duration_s: float | None = None):
    """Fly a scenario and judge it, flying on while the verdict is undecided.

    The flight is judged at its ``duration_s``, then every
    :data:`~gtm_adaptive.outcome.EXTEND_S` up to ``cap_s``, and ends at the first decided
    verdict (undecided at the cap is the answer there).

    Parameters
    ----------
    scenario_toml, source : str
        The scenario's text and the name its messages give.
    overrides : sequence of str
        ``--set`` overrides on it (the added delay, the seed).
    plant : str
        What flies (a name of :data:`PLANTS`).
    sinks : sequence
        Flight-data sinks (an MCAP log).
    reference : Envelope, ``"self"`` or None
        The reference flight's envelope (:func:`gtm_adaptive.outcome.envelope`) in disturbed air;
        ``"self"``: this flight is the reference, flown to the cap and judged against itself.
    duration_s : float, optional
        The ``duration_s`` of the scenario with ``overrides``, when the caller knows it (the
        probes of a search, which differ only by their delay): the scenario is then parsed once,
        with the flight's length, instead of twice.

    Returns
    -------
    flight : Flight
    verdict : Verdict
    envelope : Envelope
        This flight's envelope (the reference's, for ``reference="self"``).
    """
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import parse_scenario

    sc = None
    if duration_s is None:
        sc = parse_scenario(scenario_toml, source=source, overrides=list(overrides))
        duration_s = sc.duration_s
    times = checkpoints(duration_s, max(duration_s, cap_s))
    if times[-1] > duration_s:
        sc = parse_scenario(scenario_toml, source=source,
                            overrides=[*overrides, f"duration_s={times[-1]!r}"])
    elif sc is None:
        sc = parse_scenario(scenario_toml, source=source, overrides=list(overrides))
    flight = Flight(sc, sinks=list(sinks), plant=plant)
    dt = flight.dt
    own = isinstance(reference, str)

    def decided(f) -> bool:
        return judge(f.data, "running", dt, reference).decided

    steps = [round(t / dt) + 1 for t in times[:-1]]
    status = flight.run(check=None if own else decided, check_steps=steps)
    err = np.degrees(flight.data.arrays[FCC.topic][:flight.data.n, ERRORS])
    env = envelope(err, dt)
    verdict = judge(flight.data, status.status, dt, env if own else reference, status.reason)
    if flight.data.n >= round(times[-1] / dt) + 1:
        verdict = verdict.at_cap()
    return flight, verdict, env


def probe(scenario_toml: str, delay_s: float, source: str, log_path: str | None = None,
          plant: str = "jsbsim", reference=None, overrides=(), cap_s: float = CAP_S) -> Probe:
    """Fly the scenario with ``delay_s`` and judge it (runs in a worker process).

    ``reference``: as :func:`fly_judged`; ``overrides`` are applied before the delay (the seed).
    """
    return _probe(scenario_toml, delay_s, source, log_path, plant, reference, overrides,
                  cap_s)[0]


def _probe(scenario_toml, delay_s, source, log_path=None, plant="jsbsim", reference=None,
           overrides=(), cap_s=CAP_S):
    """:func:`probe` and the flight's envelope."""
    sinks = []
    if log_path:
        from gtm_adaptive.flightlog import McapSink

        sinks.append(McapSink(log_path))
    flight, v, env = fly_judged(scenario_toml, source, [*overrides, f"delay_s={delay_s!r}"],
                                plant=plant, sinks=sinks, reference=reference, cap_s=cap_s,
                                duration_s=_duration_s(scenario_toml, source, tuple(overrides)))
    st = flight.status
    tdm = median_tdm_estimate({axis: [r["tdm_est_s"] for _, r in rows]
                               for axis, rows in flight.data.windows.items()})
    busy = _activity(flight, scenario_toml, source, overrides) if delay_s == 0.0 else None
    return (Probe(delay_s, v.stable, st.status, st.reason, v.tail_rms_dps, v.growth_per_s, tdm,
                  v.kind, v.reason, v.growth_ci_per_s, v.amplitude_dps, v.judged_s, busy), env)


@functools.lru_cache(maxsize=8)
def _duration_s(scenario_toml: str, source: str, overrides: tuple) -> float:
    """The ``duration_s`` of the scenario with ``overrides``, which a probe's added delay does
    not change: parsed once for the probes of a search."""
    from gtm_adaptive.scenario import parse_scenario

    return parse_scenario(scenario_toml, source=source, overrides=list(overrides)).duration_s


def _activity(flight, scenario_toml: str, source: str, overrides) -> dict:
    """The activity of a flight from the damage (or its start) to its scenario's own end (the
    flight may have been flown on beyond it)."""
    from gtm_adaptive.activity import activity
    from gtm_adaptive.scenario import parse_scenario

    sc = parse_scenario(scenario_toml, source=source, overrides=list(overrides))
    t0 = sc.damage.time_s if sc.damage.enabled else 0.0
    return activity(flight.data, flight.dt, t0, sc.duration_s)


def _pool(workers: int):
    """The probes' worker processes, with what this process' scripts registered (laws, plants:
    :func:`gtm_adaptive.registry.restore`), or None for one worker (this process)."""
    if workers <= 1:
        return None
    state = registered()
    return start_pool(workers, functools.partial(restore, state)) if state else start_pool(workers)


def _map(pool, fn, *args):
    return list(pool.map(fn, *args) if pool is not None else map(fn, *args))


class _Bisection:
    """The search of one scenario (and seed) in rounds: :meth:`plan` yields the probes of each
    round, :meth:`take` records them (module text)."""

    def __init__(self, scenario, resolution_s, max_delay_s, plant, seed, cap_s) -> None:
        from gtm_adaptive.scenario import is_disturbed, seed_overrides

        self.scenario = scenario
        self.dt = dt = scenario.dt_s
        self.text = scenario.to_toml()
        self.source = f"{scenario.source_name or scenario.name} (delay-margin probe)"
        self.step_res = max(1, math.ceil(resolution_s / dt - 1e-9))
        self.hi_steps = math.floor(max_delay_s / dt + 1e-9)
        self.plant = plant
        self.seed = seed
        self.cap_s = cap_s
        self.overrides = tuple(seed_overrides(seed)) if seed is not None else ()
        self.disturbed = is_disturbed(scenario)
        self.reference = None
        self.probes: dict[int, Probe] = {}
        self.lo: int | None = 0
        self.hi: int | None = self.hi_steps
        self.rounds = 2 + max(1, math.ceil(math.log(max(self.hi_steps, 2) / self.step_res,
                                                    CUTS + 1)))

    def args(self, k: int) -> tuple:
        """The arguments of :func:`_probe` for the probe at ``k`` steps."""
        ref = "self" if (self.disturbed and k == 0) else self.reference
        return (self.text, k * self.dt, self.source, None, self.plant, ref, self.overrides,
                self.cap_s)

    def take(self, ks: list[int], results) -> None:
        for k, (p, env) in zip(ks, results):
            self.probes[k] = p
            if k == 0 and self.disturbed:
                self.reference = env

    def plan(self):
        """The rounds: yields the delays (in steps) to fly next, reads their probes after.

        First the flight without delay (in disturbed air alone: it is the reference of the
        others) and the largest delay; then the bisection of the bracket.
        """
        probes, hi_steps = self.probes, self.hi_steps
        if self.disturbed:
            yield [0]
            if probes[0].stable:
                yield [hi_steps]
        else:
            yield [0, hi_steps]
        lo, hi = 0, hi_steps
        if not probes[0].stable:
            lo, hi = None, 0
        elif probes[hi_steps].stable:
            lo, hi = hi_steps, None
        while lo is not None and hi is not None and hi - lo > self.step_res:
            cuts = sorted({lo + round((hi - lo) * (i + 1) / (CUTS + 1))
                           for i in range(CUTS)} - {lo, hi})
            yield cuts
            for k in cuts:
                if probes[k].stable:
                    lo = k
                else:
                    hi = k
                    break
        self.lo, self.hi = lo, hi

    def result(self) -> DelayMarginResult:
        dt, lo, hi = self.dt, self.lo, self.hi
        return DelayMarginResult(
            scenario=self.scenario.name, criterion=CRITERION,
            tolerated_delay_s=(lo * dt) if lo is not None else 0.0,
            bracket_s=(lo * dt if lo is not None else None, hi * dt if hi is not None else None),
            tdm_estimate_s=self.probes[0].tdm_estimate_s, resolution_s=self.step_res * dt,
            probes=list(self.probes.values()), plant=self.plant, seed=self.seed)

    def keep(self, keep_dir, result: DelayMarginResult) -> None:
        keep = Path(keep_dir)
        keep.mkdir(parents=True, exist_ok=True)
        tag = f"-seed{self.seed}" if self.seed is not None else ""
        now = datetime.datetime.now()
        for label, k in (("stable", self.lo), ("unstable", self.hi)):
            if k is not None:
                # the name is taken now, exclusively (the next free one if it exists): the
                # flight then writes over this empty file of its own, never over another log
                claim = paths.claim_file(
                    log_path(keep, f"{self.scenario.name}{tag}", label, k * self.dt, now),
                    f"the {label} flight's log", FlightLogError, if_exists="rename")
                claim.close()
                args = list(self.args(k))
                args[3] = str(claim.path)
                try:
                    _probe(*args)
                except BaseException:
                    claim.remove()
                    raise
                result.logs[label] = str(claim.path)


def _run(searches: list[_Bisection], workers: int, progress) -> None:
    """Fly the searches' rounds together: each round's probes of every search in one map."""
    # many flights: their kernels are compiled from the first (gtm_adaptive.jit, "auto"), in
    # this process and in the workers forked from it
    jit.plan(sum(CUTS * b.rounds * (b.scenario.n_steps + 1) for b in searches))
    pool = _pool(workers)
    total = max(b.rounds for b in searches)
    plans = [(b, b.plan()) for b in searches]
    pending = [(b, plan, next(plan)) for b, plan in plans]
    done = 0
    try:
        while pending:
            pairs = [(b, k) for b, _, ks in pending for k in ks if k not in b.probes]
            results = _map(pool, _probe, *zip(*(b.args(k) for b, k in pairs))) if pairs else []
            for b, _, _ in pending:
                b.take([k for bb, k in pairs if bb is b],
                       [r for (bb, _), r in zip(pairs, results) if bb is b])
            still = []
            for b, plan, _ in pending:
                ks = next(plan, None)
                if ks is not None:
                    still.append((b, plan, ks))
            pending = still
            done += 1
            if progress:
                progress(min(done, total - 1), total)
    except BaseException:
        if pool is not None:
            kill_pool(pool)  # its flights end now, not when they would have finished
        raise
    else:
        if pool is not None:
            pool.shutdown()


def search(scenario, *, resolution_s: float = 0.005, max_delay_s: float = 0.5,
           workers: int | None = None, keep_dir: str | Path | None = None,
           progress=None, plant: str = "jsbsim", seed: int | None = None,
           cap_s: float = CAP_S) -> DelayMarginResult:
    """Bisect the tolerated delay of ``scenario``.

    Parameters
    ----------
    scenario : Scenario
        The flight to probe (its own ``delay_s`` is ignored).
    resolution_s : float
        Width of the final bracket (at least one step).
    max_delay_s : float
        Largest delay tried; a flight stable there reports it as a lower bound.
    workers : int, optional
        Probes flown at the same time (default: :func:`default_workers`; at most
        :data:`PARALLEL_PROBES`, what a round flies); the result does not depend on it.
        ``workers=1`` flies every probe in this process.
    keep_dir : path, optional
        Folder for the MCAP logs of the last stable and first unstable flights.
    progress : callable, optional
        ``progress(done, total)`` after each round (total is an estimate).
    plant : str
        What the probes fly (a name of :data:`PLANTS`).
    seed : int, optional
        Seed every random draw of the flights from this integer
        (:func:`gtm_adaptive.scenario.seed_overrides`); the probes are then judged against the
        seed's flight without added delay. None: the scenario's own seeds.
    cap_s : float
        Longest a probe is flown on while undecided (s).
    """
    return search_seeds(scenario, [seed], resolution_s=resolution_s, max_delay_s=max_delay_s,
                        workers=workers, keep_dir=keep_dir, progress=progress, plant=plant,
                        cap_s=cap_s).results[0]


def search_seeds(scenario, seeds, *, resolution_s: float = 0.005, max_delay_s: float = 0.5,
                 workers: int | None = None, keep_dir: str | Path | None = None,
                 progress=None, plant: str = "jsbsim", cap_s: float = CAP_S) -> SeedsResult:
    """One :func:`search` per seed (``None``: the scenario's own seeds), their rounds flown
    together so that the workers stay busy; each seed's result does not depend on the others
    nor on ``workers``."""
    if plant not in PLANTS:
        raise ValueError(f"plant = {plant!r}; allowed: {', '.join(PLANTS)}")
    seeds = list(seeds)
    workers = min(max(1, workers or default_workers()), PARALLEL_PROBES * max(1, len(seeds)))
    searches = [_Bisection(scenario, resolution_s, max_delay_s, plant, s, cap_s) for s in seeds]
    _run(searches, workers, progress)
    results = [b.result() for b in searches]
    if keep_dir is not None:
        for b, r in zip(searches, results):
            b.keep(keep_dir, r)
    if progress:
        progress(1, 1)
    return SeedsResult(scenario.name, CRITERION, seeds, results)
