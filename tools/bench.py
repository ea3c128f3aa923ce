"""Benchmark of the flight loop against bare JSBSim, in one run on one machine.

Measures, on the same aircraft, step and damaged scenario (``damaged_metrics_driven.toml``):

(a) bare JSBSim: ``fdm.run()`` plus reading every property the sensors read and writing the
    three commands the actuators write, through held property nodes (the commands written are
    the ones the closed loop sent, so the aircraft flies the same flight);
(b) the closed loop: sensors, flight-control computer with the metrics tuner, transport delay,
    actuators, no sinks;
(c) (b) with the MCAP flight log (to a temporary file), as ``fly`` writes a flight of 30 s or
    more: encoded, compressed and written by the log's writer process; (c0) the same log
    written in the flight's own process (``McapSink(path, background=False)``, as ``fly``
    writes a shorter flight's);
(d) (c) with a Rerun recording to a temporary ``.rrd`` file;
(e) one delay-margin search (:func:`gtm_adaptive.delay_margin.search`), wall time;
(f) campaign throughput: the same campaign (fly-only cases that differ by their noise seed) run
    on a local Dask cluster of 1 and of 2 worker processes, in cases per second from the first
    submit to the last result (the cluster's start is not timed; each worker has flown one case
    before); the scheduling cost: the time each worker waits between the end of one case and
    the start of the next (dispatch, results, the client's writing of the table), summed, over
    the time spent in cases; and the idle share, ``1 - sum of case times / (workers x
    elapsed)``, which adds the last tasks' imbalance. A case's CPU share (its worker process' CPU
    time over its wall time) tells a machine shared with other jobs: below 100 % the workers
    waited for a core. Then the same campaign on 2 workers without and with ``keep_logs`` (each
    case's MCAP log kept, written in the worker: :data:`gtm_adaptive.campaign.logs.BACKGROUND`),
    interleaved, and the ratio of their throughputs (target >= 0.9).

The flight's kernels are compiled (``GTM_ADAPTIVE_JIT=1`` unless set otherwise; the cache of
:mod:`gtm_adaptive.jit` is warmed by the first flight). Only the stepping is timed (loading and
trimming the aircraft, and the start of the log's writer process, reported on its own, are
not); a flight's time includes closing its sinks (for the
writer process: until it has finished the file and exited). Repetitions of (a)-(d) are interleaved, so that a slow spell of a shared
machine hits every measure alike, and the median of each is reported. The FCC's own cost is
timed by stepping a fresh :class:`~gtm_adaptive.fcc.computer.FlightControlComputer` over the
sensed signals of the closed-loop flight (the compiled FCC step alone).

Beside each wall time the CPU time per step: of the flight's process, and for (c) of the log's
writer process too (from the moment it was ready to its exit: the start of the file, the
chunks, the end, as ``/proc`` and the children's resource usage count them), with their ratios
to (a) and the 1-minute load average at the start and the end. On a machine that gives every
process a core the timed ratios are the ones that matter; on a busy one (a load average above
the cores) a flight gets a share of a core, and the CPU times compare the measures better.

``--delay-margins`` runs the shipped campaign of 1,008 delay-margin searches
(``scenarios/campaigns/delay_margins.toml``) on a local cluster of 2 workers and reports its
wall time, cases per second, the cases' CPU-seconds (their sum over 2 estimates the wall time
on an otherwise idle machine: on a shared one the wall time measures the other jobs too), the
workers' time outside cases and the load average over the run (``--out DIR`` keeps the campaign
folder). ``python tools/case_cost.py`` splits one of its cases per law into set-up, tuner,
flight and the rest. Figures measured: ``docs/changelog.md``.

Usage::

    python tools/bench.py            # 60 s flights, 5 repetitions
    python tools/bench.py --quick    # a short smoke run
    python tools/bench.py --json     # one JSON object
    python tools/bench.py --campaign # only (f), the campaign throughput
    python tools/bench.py --keep-logs        # only the campaign with and without its logs
    python tools/bench.py --delay-margins   # only the 1,008 delay-margin searches (minutes)
    python tools/bench.py --delay-margins --out /tmp/dm   # ... keeping the campaign folder
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Self

import numpy as np

os.environ.setdefault("GTM_ADAPTIVE_JIT", "1")

from gtm_adaptive import jit
from gtm_adaptive.fcc.computer import FlightControlComputer
from gtm_adaptive.flight import DELAYED, Flight
from gtm_adaptive.flightdata import AIRCRAFT, FCC
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.plant.actuators import COMMANDS
from gtm_adaptive.plant.sensors import PROPERTIES, SIGMA_INDEX
from gtm_adaptive.scenario import load_scenario

SCENARIO = "damaged_metrics_driven.toml"
MEASURES = ("bare", "closed_loop", "mcap", "mcap_sync", "rerun")


def machine() -> dict[str, object]:
    """CPU model, cores and the versions that set the speed."""
    import jsbsim

    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "jsbsim": getattr(jsbsim, "__version__", "unknown"),
            "platform": platform.platform()}


def _cpu_s(pid: int) -> float | None:
    """CPU time (s) a process has used so far, from ``/proc`` (None elsewhere, or once gone)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


CPU: dict[str, list[float]] = {}
"""CPU time per step (s) of each measure, filled by :func:`fly` and :func:`bare` under the name
they are given: the flight's process, and for a log's writer process ``<name>_writer``, its
CPU time from the moment it was ready to its exit (its start-up is not counted, as it is not
timed)."""


def fly(scenario, sinks=(), name: str | None = None) -> tuple[float, Flight]:
    """Wall time (s) of stepping one flight to its end (sinks closed), and the flight; with
    ``name``, its CPU time per step goes to :data:`CPU`."""
    import resource

    flight = Flight(scenario, sinks=list(sinks))
    flight.reset()
    for sink in sinks:  # a writer process started with its sink: up before the clock starts
        getattr(sink, "wait_until_ready", float)()
    writers = [pid for pid in (getattr(s, "writer_pid", None) for s in sinks) if pid]
    started = [_cpu_s(pid) for pid in writers]
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    step = flight.step
    c0 = time.process_time()
    t0 = time.perf_counter()
    while step().status == "running":
        pass
    wall = time.perf_counter() - t0
    if name is not None:
        n = flight.data.n
        CPU.setdefault(name, []).append((time.process_time() - c0) / n)
        if writers and None not in started:
            after = resource.getrusage(resource.RUSAGE_CHILDREN)  # the writers have exited
            used = (after.ru_utime + after.ru_stime - children.ru_utime - children.ru_stime
                    - sum(started))
            CPU.setdefault(f"{name}_writer", []).append(used / n)
    return wall, flight


def bare(scenario, commands_norm: list[tuple[float, float, float]]) -> float:
    """Wall time (s) of the same flight in JSBSim alone: run, read the sensed properties, write
    the recorded commands."""
    flight = Flight(scenario)
    flight.reset()  # the same aircraft, damage and trim
    fdm = flight.plant.fdm
    pm = fdm.get_property_manager()
    getters = [pm.get_node(p, False).get_double_value for p in PROPERTIES.values()]
    setters = [pm.get_node(c, False).set_double_value for c in COMMANDS]
    row = [0.0] * len(getters)
    run = fdm.run
    sa, se, sr = setters
    c0 = time.process_time()
    t0 = time.perf_counter()
    for ca, ce, cr in commands_norm:
        for i, get in enumerate(getters):
            row[i] = get()
        sa(ca)
        se(ce)
        sr(cr)
        run()
    wall = time.perf_counter() - t0
    CPU.setdefault("bare", []).append((time.process_time() - c0) / len(commands_norm))
    return wall


def fcc_alone(flight: Flight, reps: int = 3) -> float:
    """Median wall time (s) per step of the FCC alone (its compiled step, the kernel the flight
    calls, on the FCC's memory) over the sensed signals of ``flight``."""
    data = flight.data
    n = data.n
    ac = data.arrays[AIRCRAFT.topic][:n]
    omegas = list(np.ascontiguousarray(ac[:, 0:3]))
    sigmas = list(np.ascontiguousarray(ac[:, list(SIGMA_INDEX)]))
    commands = list(np.ascontiguousarray(flight.commands[:n]))
    times = []
    for _ in range(reps):
        fcc = FlightControlComputer(flight.params, flight.model, flight.delta_max)
        step, mem = jit.compiled(fcc.kernel), fcc.mem
        step(commands[0], omegas[0], sigmas[0], mem)
        fcc.reset()
        t0 = time.perf_counter()
        for c, o, s in zip(commands, omegas, sigmas):
            step(c, o, s, mem)
        times.append((time.perf_counter() - t0) / n)
    return statistics.median(times)


def delay_margin_wall(scenario) -> tuple[float, float]:
    """Wall time (s) of one delay-margin search and the tolerated delay (s) it found."""
    from gtm_adaptive.delay_margin import search

    t0 = time.perf_counter()
    result = search(scenario, resolution_s=0.005)
    return time.perf_counter() - t0, result.tolerated_delay_s


def campaign_run(workers: int, n_cases: int, duration_s: float,
                 keep_logs: bool = False) -> dict[str, float]:
    """One timed campaign of ``n_cases`` fly-only cases on a local cluster of ``workers`` (with
    ``keep_logs``, each case's MCAP log kept in the campaign folder)."""
    from gtm_adaptive.campaign import engine
    from gtm_adaptive.campaign.measures import run_case
    from gtm_adaptive.campaign.spec import parse_campaign

    path = scenarios_dir() / SCENARIO
    campaign = parse_campaign(
        f'scenario = "{path}"\nset = ["duration_s={duration_s!r}", "sensors.noise=true"]\n'
        + ("keep_logs = true\n" if keep_logs else "") +
        f'[[axes]]\nkey = "sensors.seed"\nstart = 0\nstop = {n_cases - 1}\nstep = 1\n',
        source="bench-campaign.toml")
    with tempfile.TemporaryDirectory(prefix="gtm-bench-campaign-") as tmp, \
            engine.open_client(workers=workers, dashboard_address=None) as client:
        warm = engine.payload(campaign.cases()[0], campaign,
                              log_folder=Path(tmp).resolve() / "warm" if keep_logs else None)
        client.run(run_case, warm)  # every worker has flown once: imports and model cache
        (Path(tmp) / "campaign").mkdir()
        r = engine.run(campaign, Path(tmp) / "campaign", client)
    if r.ok != n_cases:
        raise SystemExit(f"the benchmark campaign did not measure every case: {r.as_dict()}")
    return {"cases_per_s": r.submitted / r.elapsed_s, "overhead": r.scheduling_cost,
            "idle": r.idle, "tasks": r.tasks, "elapsed_s": r.elapsed_s, "case_s": r.case_s,
            "cpu_share": r.cpu_s / r.case_s, "cpu_s": r.cpu_s, "load": os.getloadavg()[0]}


def run_campaign(reps: int, n_cases: int = 48, duration_s: float = 40.0) -> dict[str, object]:
    """(f): 1 and 2 workers on the same cases, interleaved, median of ``reps``."""
    runs: dict[int, list[dict]] = {1: [], 2: []}
    for rep in range(reps):
        for w in (1, 2):
            runs[w].append(campaign_run(w, n_cases, duration_s))
            print(f"  campaign repetition {rep + 1}/{reps}, {w} worker(s): "
                  f"{runs[w][-1]['cases_per_s']:.2f} cases/s, scheduling cost "
                  f"{100 * runs[w][-1]['overhead']:.1f} %", file=sys.stderr)
    out: dict[str, object] = {"campaign_cases": n_cases, "campaign_duration_s": duration_s,
                              "campaign_repetitions": reps}
    for w in (1, 2):
        out[f"campaign_cases_per_s_{w}w"] = statistics.median(r["cases_per_s"] for r in runs[w])
        out[f"campaign_scheduling_cost_{w}w"] = statistics.median(r["overhead"] for r in runs[w])
        out[f"campaign_idle_{w}w"] = statistics.median(r["idle"] for r in runs[w])
        out[f"campaign_tasks_{w}w"] = runs[w][0]["tasks"]
        out[f"campaign_case_s_{w}w"] = statistics.median(r["case_s"] / n_cases for r in runs[w])
        out[f"campaign_cpu_share_{w}w"] = statistics.median(r["cpu_share"] for r in runs[w])
    out["campaign_load_average"] = statistics.median(r["load"] for w in (1, 2) for r in runs[w])
    out["campaign_speedup_2w"] = out["campaign_cases_per_s_2w"] / out["campaign_cases_per_s_1w"]
    out.update(run_keep_logs(reps, n_cases, duration_s))
    out["campaign_targets"] = {
        "campaign_keep_logs_ratio >= 0.9": out["campaign_keep_logs_ratio"] >= 0.9,
        "campaign_speedup_2w >= 1.8": out["campaign_speedup_2w"] >= 1.8,
        "campaign_scheduling_cost < 0.05": max(out["campaign_scheduling_cost_1w"],
                                               out["campaign_scheduling_cost_2w"]) < 0.05,
    }
    return out


def run_keep_logs(reps: int, n_cases: int, duration_s: float,
                  workers: int = 2) -> dict[str, object]:
    """The same campaign on ``workers`` without and with ``keep_logs``, interleaved; the ratio
    of the median throughputs (with / without)."""
    runs: dict[bool, list[dict]] = {False: [], True: []}
    for rep in range(reps):
        for keep in (False, True):
            runs[keep].append(campaign_run(workers, n_cases, duration_s, keep_logs=keep))
            print(f"  keep-logs repetition {rep + 1}/{reps}, {'with' if keep else 'without'} "
                  f"logs: {runs[keep][-1]['cases_per_s']:.2f} cases/s, a case "
                  f"{runs[keep][-1]['case_s'] / n_cases:.3f} s", file=sys.stderr)
    rate = {k: statistics.median(r["cases_per_s"] for r in v) for k, v in runs.items()}
    case = {k: statistics.median(r["case_s"] / n_cases for r in v) for k, v in runs.items()}
    cpu = {k: statistics.median(r["cpu_s"] / n_cases for r in v) for k, v in runs.items()}
    return {"campaign_case_cpu_s_no_logs": cpu[False], "campaign_case_cpu_s_logs": cpu[True],
            "campaign_keep_logs_cpu_ratio": cpu[False] / cpu[True],
            "campaign_keep_logs_load": statistics.median(r["load"] for v in runs.values()
                                                         for r in v),"campaign_keep_logs_workers": workers,
            "campaign_cases_per_s_no_logs": rate[False], "campaign_cases_per_s_logs": rate[True],
            "campaign_case_s_no_logs": case[False], "campaign_case_s_logs": case[True],
            "campaign_keep_logs_ratio": rate[True] / rate[False]}


DELAY_MARGINS = "campaigns/delay_margins.toml"


class LoadSampler:
    """The 1-minute load average every ``every_s`` seconds while in a ``with`` block."""

    def __init__(self, every_s: float = 15.0) -> None:
        import threading

        self.every_s, self.samples = every_s, [os.getloadavg()[0]]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.wait(self.every_s):
            self.samples.append(os.getloadavg()[0])

    def __enter__(self) -> Self:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()
        self.samples.append(os.getloadavg()[0])

    @property
    def mean(self) -> float:
        return statistics.fmean(self.samples)


def run_delay_margins(workers: int = 2, out: str | None = None) -> dict[str, object]:
    """The shipped campaign of delay-margin searches on a local cluster: wall time from the
    command's start to its last result (the cluster's start included), and cases per second;
    the campaign folder is kept in ``out`` when given."""
    import contextlib

    from gtm_adaptive.campaign import engine
    from gtm_adaptive.campaign.spec import load_campaign

    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    campaign = load_campaign(scenarios_dir() / DELAY_MARGINS)
    folder = (contextlib.nullcontext(out) if out
              else tempfile.TemporaryDirectory(prefix="gtm-bench-dm-"))
    with folder as tmp, LoadSampler() as load, \
            engine.open_client(workers=workers, dashboard_address=None) as client:
        Path(tmp).mkdir(parents=True, exist_ok=True)
        r = engine.run(campaign, tmp, client)
    wall = time.perf_counter() - t0
    return {"delay_margins_campaign": DELAY_MARGINS, "delay_margins_cases": r.submitted,
            "delay_margins_ok": r.ok, "delay_margins_failed": r.failed,
            "delay_margins_workers": workers, "delay_margins_wall_s": wall,
            "delay_margins_elapsed_s": r.elapsed_s,
            "delay_margins_cases_per_s": r.submitted / wall,
            "delay_margins_cpu_share": r.cpu_s / r.case_s if r.case_s else None,
            "delay_margins_cpu_s": r.cpu_s,
            "delay_margins_idle_machine_s": r.cpu_s / workers,
            "delay_margins_idle": r.idle,
            "delay_margins_load_start": load0, "delay_margins_load_mean": load.mean,
            "delay_margins_load": os.getloadavg()[0],
            "delay_margins_targets": {"1,000 searches in under 600 s": r.submitted >= 1000
                                      and wall < 600.0}}


def delay_margins_table(r: dict[str, object]) -> str:
    share = r["delay_margins_cpu_share"]
    return (f"delay-margin campaign {r['delay_margins_campaign']}: {r['delay_margins_cases']} "
            f"searches ({r['delay_margins_ok']} measured, {r['delay_margins_failed']} failed) on "
            f"{r['delay_margins_workers']} workers in {r['delay_margins_wall_s']:.0f} s wall "
            f"({r['delay_margins_elapsed_s']:.0f} s from the first submit): "
            f"{r['delay_margins_cases_per_s']:.2f} cases/s; a case's CPU share "
            f"{100 * share:.0f} %; {r['delay_margins_cpu_s']:.0f} CPU-s in the cases (on an "
            f"otherwise idle machine about {r['delay_margins_idle_machine_s']:.0f} s, CPU-s / "
            f"{r['delay_margins_workers']}); worker time outside cases "
            f"{100 * r['delay_margins_idle']:.1f} %; 1-minute load average at the start "
            f"{r['delay_margins_load_start']:.1f}, mean {r['delay_margins_load_mean']:.1f}, at "
            "the end "
            f"{r['delay_margins_load']:.1f}; target (1,000 in under 600 s): "
            + ("yes" if r["delay_margins_targets"]["1,000 searches in under 600 s"] else "NO"))


def keep_logs_table(r: dict[str, object]) -> str:
    return (f"keep_logs on {r['campaign_keep_logs_workers']} workers, interleaved: "
            f"{r['campaign_cases_per_s_logs']:.2f} cases/s with logs, "
            f"{r['campaign_cases_per_s_no_logs']:.2f} without "
            f"({r['campaign_keep_logs_ratio']:.2f}x, target >= 0.9; a case "
            f"{r['campaign_case_s_logs']:.3f} s with, {r['campaign_case_s_no_logs']:.3f} s "
            f"without); in CPU time a case {r['campaign_case_cpu_s_logs']:.3f} s with, "
            f"{r['campaign_case_cpu_s_no_logs']:.3f} s without "
            f"({r['campaign_keep_logs_cpu_ratio']:.2f}x, what an idle machine would give); "
            f"1-minute load average {r['campaign_keep_logs_load']:.1f}")


def campaign_table(r: dict[str, object]) -> str:
    lines = [(f"(f) campaign: {r['campaign_cases']} fly-only cases of {r['campaign_duration_s']:g} "
             f"s flights, local cluster, median of {r['campaign_repetitions']}")]
    for w in (1, 2):
        lines.append(f"  {w} worker{'s' if w > 1 else ' '}: {r[f'campaign_cases_per_s_{w}w']:.2f} "
                     f"cases/s in {r[f'campaign_tasks_{w}w']} tasks "
                     f"({r[f'campaign_case_s_{w}w']:.3f} s a case, of which "
                     f"{100 * r[f'campaign_cpu_share_{w}w']:.0f} % on a CPU), scheduling cost "
                     f"{100 * r[f'campaign_scheduling_cost_{w}w']:.1f} % of case time; "
                     f"worker time outside cases {100 * r[f'campaign_idle_{w}w']:.1f} %")
    lines.append(f"  2 workers / 1 worker: {r['campaign_speedup_2w']:.2f}x (1-minute load average "
                 f"at the end of the runs: {r['campaign_load_average']:.1f} on "
                 f"{os.cpu_count()} cores)")
    lines.append("  " + keep_logs_table(r))
    lines.append("  targets: " + ", ".join(f"{k}: {'yes' if v else 'NO'}"
                                           for k, v in r["campaign_targets"].items()))
    return "\n".join(lines)


def run(duration_s: float, reps: int, with_delay_margin: bool) -> dict[str, object]:
    path = scenarios_dir() / SCENARIO
    scenario = load_scenario(path, overrides=(f"duration_s={duration_s!r}",))
    rate = scenario.rate_hz
    # the closed loop once, for warm-up and for the commands the bare run replays
    _, ref = fly(scenario)
    steps = ref.data.n
    if ref.status.status != "completed":
        raise SystemExit(f"the benchmark flight did not complete: {ref.status.as_dict()}")
    inv = 1.0 / ref.delta_max
    commands_norm = [tuple(float(x) for x in np.clip(d * inv, -1.0, 1.0))
                     for d in ref.data.arrays[FCC.topic][: steps - 1, DELAYED]]
    bare_steps = len(commands_norm)
    from gtm_adaptive.flightlog import McapSink
    from gtm_adaptive.viewer import RerunSink

    times: dict[str, list[float]] = {m: [] for m in MEASURES}
    startup: list[float] = []
    CPU.clear()
    load_start = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="gtm-bench-") as tmp:
        for rep in range(reps):
            times["bare"].append(bare(scenario, commands_norm) / bare_steps)
            times["closed_loop"].append(fly(scenario, name="closed_loop")[0] / steps)
            mcap = McapSink(Path(tmp) / f"bench-{rep}.mcap")
            startup.append(mcap.wait_until_ready())
            times["mcap"].append(fly(scenario, [mcap], name="mcap")[0] / steps)
            if not mcap.background:
                raise SystemExit("the MCAP writer process could not be started")
            mcap = McapSink(Path(tmp) / f"bench-{rep}-sync.mcap", background=False)
            times["mcap_sync"].append(fly(scenario, [mcap], name="mcap_sync")[0] / steps)
            mcap = McapSink(Path(tmp) / f"bench-{rep}-rr.mcap")
            rrd = RerunSink("save", Path(tmp) / f"bench-{rep}.rrd")
            times["rerun"].append(fly(scenario, [mcap, rrd], name="rerun")[0] / steps)
            print(f"  repetition {rep + 1}/{reps}: "
                + ", ".join(f"{m} {1e6 * times[m][-1]:.1f} us" for m in MEASURES),
                file=sys.stderr)
    per_step = {m: statistics.median(v) for m, v in times.items()}
    fcc_s = fcc_alone(ref)
    out: dict[str, object] = {
        "scenario": SCENARIO, "duration_s": duration_s, "rate_hz": rate, "steps": steps,
        "repetitions": reps,
    }
    for m in MEASURES:
        out[f"{m}_steps_per_s"] = 1.0 / per_step[m]
        out[f"{m}_us_per_step"] = 1e6 * per_step[m]
        out[f"{m}_x_real_time"] = 1.0 / (per_step[m] * rate)
    out["closed_loop_over_bare"] = per_step["bare"] / per_step["closed_loop"]
    out["mcap_over_bare"] = per_step["bare"] / per_step["mcap"]
    out["mcap_sync_over_bare"] = per_step["bare"] / per_step["mcap_sync"]
    out["rerun_over_bare"] = per_step["bare"] / per_step["rerun"]
    out["rerun_over_mcap"] = per_step["mcap"] / per_step["rerun"]
    out["fcc_us_per_step"] = 1e6 * fcc_s
    out["loop_minus_bare_us_per_step"] = 1e6 * (per_step["closed_loop"] - per_step["bare"])
    out["mcap_cost_us_per_step"] = 1e6 * (per_step["mcap"] - per_step["closed_loop"])
    out["mcap_sync_cost_us_per_step"] = 1e6 * (per_step["mcap_sync"] - per_step["closed_loop"])
    out["log_writer_startup_s"] = statistics.median(startup)
    # CPU time: what the load of a shared machine does not change (much)
    cpu = {k: statistics.median(v) for k, v in CPU.items()}
    for m in (*MEASURES, "mcap_writer", "rerun_writer"):
        out[f"{m}_cpu_us_per_step"] = 1e6 * cpu[m] if m in cpu else None
    if "mcap_writer" in cpu:
        out["cpu_closed_loop_over_bare"] = cpu["bare"] / cpu["closed_loop"]
        out["cpu_mcap_over_bare"] = cpu["bare"] / cpu["mcap"]
        out["cpu_mcap_with_writer_over_bare"] = cpu["bare"] / (cpu["mcap"] + cpu["mcap_writer"])
        out["cpu_mcap_sync_over_bare"] = cpu["bare"] / cpu["mcap_sync"]
    out["load_average"] = [load_start, os.getloadavg()[0]]
    out["rerun_cost_us_per_step"] = 1e6 * (per_step["rerun"] - per_step["mcap"])
    out["delay_margin_wall_s"] = None
    out["delay_margin_tolerated_s"] = None
    if with_delay_margin:
        dm_scenario = load_scenario(path)  # the scenario's own flight length
        out["delay_margin_duration_s"] = dm_scenario.duration_s
        wall, tolerated = delay_margin_wall(dm_scenario)
        out["delay_margin_wall_s"] = wall
        out["delay_margin_tolerated_s"] = tolerated
    out["targets"] = {
        "mcap_over_bare >= 0.33": out["mcap_over_bare"] >= 0.33,
        "mcap_x_real_time >= 250": out["mcap_x_real_time"] >= 250.0,
        "rerun_over_mcap >= 0.80": out["rerun_over_mcap"] >= 0.80,
    }
    out["machine"] = machine()
    return out


def table(r: dict[str, object]) -> str:
    labels = {"bare": "(a) bare JSBSim", "closed_loop": "(b) closed loop (FCC + tuner)",
              "mcap": "(c) (b) + MCAP log", "mcap_sync": "(c0) (c), log in-process",
              "rerun": "(d) (c) + Rerun .rrd"}
    lines = [(f"{r['scenario']}, {r['duration_s']:g} s at {r['rate_hz']:g} Hz "
              f"({r['steps']} steps), median of {r['repetitions']}"),
             f"{'measure':32s} {'steps/s':>9s} {'us/step':>8s} {'x real time':>12s} {'vs (a)':>7s}"]
    for m in MEASURES:
        ratio = r["bare_steps_per_s"] and r[f"{m}_steps_per_s"] / r["bare_steps_per_s"]
        lines.append(f"{labels[m]:32s} {r[f'{m}_steps_per_s']:9.0f} {r[f'{m}_us_per_step']:8.1f} "
                     f"{r[f'{m}_x_real_time']:12.0f} {ratio:7.2f}")
    lines.append(f"FCC alone: {r['fcc_us_per_step']:.1f} us/step; closed loop minus bare: "
                 f"{r['loop_minus_bare_us_per_step']:.1f} us/step; MCAP: "
                 f"{r['mcap_cost_us_per_step']:.1f} us/step (in-process "
                 f"{r['mcap_sync_cost_us_per_step']:.1f}); Rerun: "
                 f"{r['rerun_cost_us_per_step']:.1f} us/step; (d)/(c) = "
                 f"{r['rerun_over_mcap']:.2f}")
    lines.append(f"log writer process start-up: {1e3 * r['log_writer_startup_s']:.0f} ms "
                 "(once per flight, from the sink's creation; overlaps loading and trimming)")
    if r.get("cpu_mcap_over_bare") is not None:
        lines.append(
            f"CPU time, us/step: (a) {r['bare_cpu_us_per_step']:.1f}, (b) "
            f"{r['closed_loop_cpu_us_per_step']:.1f}, (c) {r['mcap_cpu_us_per_step']:.1f} + "
            f"writer {r['mcap_writer_cpu_us_per_step']:.1f}, (c0) "
            f"{r['mcap_sync_cpu_us_per_step']:.1f}; vs (a): (b) "
            f"{r['cpu_closed_loop_over_bare']:.2f}, (c) {r['cpu_mcap_over_bare']:.2f} (with the "
            f"writer's {r['cpu_mcap_with_writer_over_bare']:.2f}), (c0) "
            f"{r['cpu_mcap_sync_over_bare']:.2f}")
    lo, hi = r["load_average"]
    lines.append(f"1-minute load average {lo:.1f} at the start, {hi:.1f} at the end, on "
                 f"{os.cpu_count()} cores (timed ratios compare measures only on a machine "
                 "that gives each a core)")
    if r["delay_margin_wall_s"] is not None:
        lines.append(f"(e) delay-margin search ({r['delay_margin_duration_s']:g} s flights, "
                     f"resolution 0.005 s): {r['delay_margin_wall_s']:.1f} s wall, tolerated "
                     f"{r['delay_margin_tolerated_s']:.4f} s")
    lines.append("targets: " + ", ".join(f"{k}: {'yes' if v else 'NO'}"
                                         for k, v in r["targets"].items()))
    m = r["machine"]
    lines.append(f"machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}, numpy "
                 f"{m['numpy']}, JSBSim {m['jsbsim']}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true",
                   help="smoke run: 10 s flights, 2 repetitions")
    p.add_argument("--duration", type=float, default=None, help="flight length, s (default 60)")
    p.add_argument("--reps", type=int, default=None, help="repetitions (default 5)")
    p.add_argument("--no-delay-margin", action="store_true", help="skip (e)")
    p.add_argument("--no-campaign", action="store_true", help="skip (f)")
    p.add_argument("--campaign", action="store_true", help="run only (f), the campaign "
                   "throughput with 1 and 2 workers")
    p.add_argument("--keep-logs", action="store_true", help="run only the keep_logs part of "
                   "(f): the campaign on 2 workers without and with its logs, interleaved")
    p.add_argument("--delay-margins", action="store_true",
                   help=f"run only the shipped campaign of delay-margin searches ({DELAY_MARGINS})"
                        " on 2 workers")
    p.add_argument("--out", default=None, help="with --delay-margins: keep the campaign "
                   "folder there (a new folder)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    args = p.parse_args(argv)
    duration = args.duration or (10.0 if args.quick else 60.0)
    reps = args.reps or (2 if args.quick else 5)
    campaign_reps = args.reps or (1 if args.quick else 3)
    campaign_cases = 16 if args.quick else 48
    if args.delay_margins:
        r = {**run_delay_margins(out=args.out), "machine": machine()}
        text = delay_margins_table(r)
    elif args.keep_logs:
        r = {**run_keep_logs(campaign_reps, campaign_cases, 40.0), "machine": machine()}
        text = keep_logs_table(r)
    elif args.campaign:
        r = {**run_campaign(campaign_reps, campaign_cases), "machine": machine()}
        text = campaign_table(r)
    else:
        r = run(duration, reps, not args.no_delay_margin)
        text = table(r)
        if not args.no_campaign:
            r.update(run_campaign(campaign_reps, campaign_cases))
            text += "\n" + campaign_table(r)
    if args.json:
        json.dump(r, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
