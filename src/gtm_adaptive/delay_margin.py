"""The largest added transport delay a nonlinear flight tolerates (paper §V, Fig 10 left).

Each probe is a whole flight of the scenario with ``delay_s`` set; the delay is searched by
bisection over whole steps (the delay block is exact for multiples of the step) down to
``resolution_s`` or one step, whichever is larger. A probe is judged by the stability criterion
of :mod:`gtm_adaptive.outcome` (:data:`~gtm_adaptive.outcome.CRITERION`, stated in every output).

Probes fly the JSBSim aircraft, or (``plant="linear-nominal"`` / ``"linear-damaged"``) the linear
rate model of :mod:`gtm_adaptive.linear_flight` with the same FCC, delay and criterion.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

from gtm_adaptive.outcome import CRITERION, judge, median_tdm_estimate

#: What a probe flies: the JSBSim aircraft or the linear rate model (nominal or damaged).
PLANTS = ("jsbsim", "linear-nominal", "linear-damaged")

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


def probe(scenario_toml: str, delay_s: float, source: str, log_path: str | None = None,
          plant: str = "jsbsim") -> Probe:
    """Fly the scenario with ``delay_s`` (runs in a worker process)."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import parse_scenario

    sc = parse_scenario(scenario_toml, source=source, overrides=[f"delay_s={delay_s!r}"])
    if plant != "jsbsim":
        from gtm_adaptive.linear_flight import fly_linear

        r = fly_linear(sc, plant=plant.removeprefix("linear-"))
        return Probe(delay_s, r.stable, r.status, r.reason, r.tail_rms_dps, r.growth,
                     r.tdm_estimate_s)
    sinks = []
    if log_path:
        from gtm_adaptive.flightlog import McapSink

        sinks.append(McapSink(log_path))
    flight = Flight(sc, sinks=sinks)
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
        Parallel flights (default: the machine's cores). With ``w`` workers each round probes
        ``w`` delays splitting the bracket into ``w + 1`` parts.
    keep_dir : path, optional
        Folder for the MCAP logs of the last stable and first unstable flights.
    progress : callable, optional
        ``progress(done, total)`` after each round (total is an estimate).
    plant : {"jsbsim", "linear-nominal", "linear-damaged"}
        What the probes fly (:data:`PLANTS`). The linear plants write no flight logs, so
        ``keep_dir`` applies to ``"jsbsim"`` only.
    """
    if plant not in PLANTS:
        raise ValueError(f"plant = {plant!r}; allowed: {', '.join(PLANTS)}")
    dt = scenario.dt_s
    text = scenario.to_toml()
    source = f"{scenario.source_name or scenario.name} (delay-margin probe)"
    step_res = max(1, math.ceil(resolution_s / dt - 1e-9))
    hi_steps = math.floor(max_delay_s / dt + 1e-9)
    workers = max(1, workers or os.cpu_count() or 1)
    probes: dict[int, Probe] = {}

    def run(steps_list: list[int], pool) -> None:
        todo = [k for k in steps_list if k not in probes]
        for k, p in zip(todo, pool.map(probe, [text] * len(todo), [k * dt for k in todo],
                                       [source] * len(todo), [None] * len(todo),
                                       [plant] * len(todo))):
            probes[k] = p

    rounds = 2 + max(1, math.ceil(math.log(max(hi_steps, 2) / step_res, workers + 1)))
    done = 0
    with ProcessPoolExecutor(max_workers=workers) as pool:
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
            cuts = sorted({lo + round((hi - lo) * (i + 1) / (workers + 1))
                           for i in range(workers)} - {lo, hi})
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
    result = DelayMarginResult(
        scenario=scenario.name, criterion=CRITERION,
        tolerated_delay_s=(lo * dt) if lo is not None else 0.0,
        bracket_s=(lo * dt if lo is not None else None, hi * dt if hi is not None else None),
        tdm_estimate_s=probes[0].tdm_estimate_s, resolution_s=step_res * dt,
        probes=list(probes.values()), plant=plant)
    if keep_dir is not None and plant == "jsbsim":
        keep = Path(keep_dir)
        keep.mkdir(parents=True, exist_ok=True)
        for label, k in (("stable", lo), ("unstable", hi)):
            if k is not None:
                path = keep / f"{scenario.name}-delay-{label}-{k * dt:.4f}s.mcap"
                probe(text, k * dt, source, str(path))
                result.logs[label] = str(path)
    if progress:
        progress(rounds, rounds)
    return result
