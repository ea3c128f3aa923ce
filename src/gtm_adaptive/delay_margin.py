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
"""

from __future__ import annotations

import datetime
import math
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

from gtm_adaptive import paths
from gtm_adaptive.assembly import PLANTS
from gtm_adaptive.flightlog import FlightLogError
from gtm_adaptive.outcome import CRITERION, judge, median_tdm_estimate
from gtm_adaptive.processes import kill_pool, start_pool

#: Interior probes per bisection round (the bracket is split into ``CUTS + 1`` parts).
CUTS = 2
#: The most probes a round flies at once (the first round flies no delay and the largest):
#: more worker processes than that would only wait.
PARALLEL_PROBES = max(2, CUTS)
#: ``--oversubscribe`` allows at most this many worker processes per core.
OVERSUBSCRIBE = 4

__all__ = ["CUTS", "OVERSUBSCRIBE", "PARALLEL_PROBES", "PLANTS", "DelayMarginResult", "Probe",
           "default_workers", "log_path", "probe", "search"]


@dataclass(frozen=True)
class Probe:
    """One flight of the search."""

    delay_s: float
    stable: bool
    status: str
    reason: str
    tail_rms_dps: float
    growth: float
    tdm_estimate_s: float | None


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

    def as_dict(self) -> dict:
        d = asdict(self)
        d["bracket_s"] = list(self.bracket_s)
        d["probes"] = sorted(d["probes"], key=lambda p: p["delay_s"])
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


def probe(scenario_toml: str, delay_s: float, source: str, log_path: str | None = None,
          plant: str = "jsbsim") -> Probe:
    """Fly the scenario with ``delay_s`` (runs in a worker process)."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import parse_scenario

    sc = parse_scenario(scenario_toml, source=source, overrides=[f"delay_s={delay_s!r}"])
    sinks = []
    if log_path:
        from gtm_adaptive.flightlog import McapSink

        sinks.append(McapSink(log_path))
    flight = Flight(sc, sinks=sinks, plant=plant)
    st = flight.run()
    stable, tail, growth = judge(flight.data, st.status, flight.dt)
    tdm = median_tdm_estimate({axis: [r["tdm_est_s"] for _, r in rows]
                               for axis, rows in flight.data.windows.items()})
    return Probe(delay_s, stable, st.status, st.reason, tail, growth, tdm)


def search(scenario, *, resolution_s: float = 0.005, max_delay_s: float = 0.5,
           workers: int | None = None, keep_dir: str | Path | None = None,
           progress=None, plant: str = "jsbsim") -> DelayMarginResult:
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
    """
    if plant not in PLANTS:
        raise ValueError(f"plant = {plant!r}; allowed: {', '.join(PLANTS)}")
    dt = scenario.dt_s
    text = scenario.to_toml()
    source = f"{scenario.source_name or scenario.name} (delay-margin probe)"
    step_res = max(1, math.ceil(resolution_s / dt - 1e-9))
    hi_steps = math.floor(max_delay_s / dt + 1e-9)
    workers = min(max(1, workers or default_workers()), PARALLEL_PROBES)
    probes: dict[int, Probe] = {}

    def run(steps_list: list[int], pool) -> None:
        todo = [k for k in steps_list if k not in probes]
        args = ([text] * len(todo), [k * dt for k in todo], [source] * len(todo),
                [None] * len(todo), [plant] * len(todo))
        results = pool.map(probe, *args) if pool is not None else map(probe, *args)
        for k, p in zip(todo, results):
            probes[k] = p

    rounds = 2 + max(1, math.ceil(math.log(max(hi_steps, 2) / step_res, CUTS + 1)))
    done = 0
    pool = start_pool(workers) if workers > 1 else None
    try:
        run([0, hi_steps], pool)
        done += 1
        if progress:
            progress(done, rounds)
        lo, hi = 0, hi_steps
        if not probes[0].stable:
            lo, hi = None, 0
        elif probes[hi_steps].stable:
            lo, hi = hi_steps, None
        while lo is not None and hi is not None and hi - lo > step_res:
            cuts = sorted({lo + round((hi - lo) * (i + 1) / (CUTS + 1))
                           for i in range(CUTS)} - {lo, hi})
            run(cuts, pool)
            for k in cuts:
                if probes[k].stable:
                    lo = k
                else:
                    hi = k
                    break
            done += 1
            if progress:
                progress(min(done, rounds - 1), rounds)
    except BaseException:
        if pool is not None:
            kill_pool(pool)  # its flights end now, not when they would have finished
        raise
    else:
        if pool is not None:
            pool.shutdown()
    result = DelayMarginResult(
        scenario=scenario.name, criterion=CRITERION,
        tolerated_delay_s=(lo * dt) if lo is not None else 0.0,
        bracket_s=(lo * dt if lo is not None else None, hi * dt if hi is not None else None),
        tdm_estimate_s=probes[0].tdm_estimate_s, resolution_s=step_res * dt,
        probes=list(probes.values()), plant=plant)
    if keep_dir is not None:
        keep = Path(keep_dir)
        keep.mkdir(parents=True, exist_ok=True)
        now = datetime.datetime.now()
        for label, k in (("stable", lo), ("unstable", hi)):
            if k is not None:
                # the name is taken now, exclusively (the next free one if it exists): the
                # flight then writes over this empty file of its own, never over another log
                claim = paths.claim_file(log_path(keep, scenario.name, label, k * dt, now),
                                         f"the {label} flight's log", FlightLogError,
                                         if_exists="rename")
                claim.close()
                try:
                    probe(text, k * dt, source, str(claim.path), plant)
                except BaseException:
                    claim.remove()
                    raise
                result.logs[label] = str(claim.path)
    if progress:
        progress(rounds, rounds)
    return result
