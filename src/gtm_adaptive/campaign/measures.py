"""What a worker does with a case: fly it, search its tolerated delay, analyse its margins.

A task receives plain data (the case's resolved scenario as TOML text, its measures and their
options) and builds everything from it in the worker's process: a JSBSim FDM cannot be pickled,
and one worker thread per process keeps one FDM per process. Each measure gives the same numbers
as the command that measures one scenario:

- ``fly``: the summary of ``gtm-adaptive fly --json`` (without its ``logs``); with the
  campaign's ``keep_logs``, the flight writes its MCAP log (:mod:`gtm_adaptive.campaign.logs`)
  and ``log`` is its path relative to the campaign folder;
- ``delay_margin``: the result of ``gtm-adaptive delay-margin --json`` (without ``logs``,
  ``scenario`` and ``criterion``; the probes a list of structs), the search run with
  ``workers=1`` inside the task (its result does not depend on the worker count); with the
  option ``seeds = N`` (disturbed air), that of ``delay-margin --seeds N``: ``median_s``,
  ``p05_s``, ``p95_s``, ``min_s``, ``max_s``, ``per_seed`` (a list of structs: seed, tolerated
  delay, bracket), ``n_seeds``, ``n_probes``, and ``tolerated_delay_s`` the median;
- ``margins``: the row of ``gtm-adaptive margins SCENARIO --gamma-alpha0 --gammas G
  --off-nominal --mimo --json`` for the analysed axis (``[margins] axis``, default the
  scenario's first tuner axis) at the case's own ``G = Gamma alpha0``: the law's tuned gain for
  its target, or the fixed ``gamma``, times ``alpha0 = basis_scale**2`` (the bias neuron's share,
  as the three-axis analysis takes it), 0 without adaptation. Laws of another structure (L1)
  have no ``Gamma alpha0``: their cases measure ``fly`` and ``delay_margin``.

- ``modes``: the modes and handling-quality levels of the case's aircraft at its trim (its
  damage case when ``damage.enabled``, in its ``trim.flight_phase``), the point of
  ``gtm-adaptive modes SCENARIO --case CASE --json`` as
  :meth:`gtm_adaptive.modes.CaseModes.measure` condenses it (``modes.dutch_roll.zeta``,
  ``modes.levels.spiral_time_to_double``, ``modes.derivatives.N_beta``).

Each is a :class:`~gtm_adaptive.campaign.measure.Measure` (:data:`FLY`, :data:`DELAY_MARGIN`,
:data:`MARGINS`, :data:`MODES`) in :data:`gtm_adaptive.campaign.measure.MEASURES`, beside those of
plugins. A row is keyed by the measures' JSON paths, prefixed with the measure (``fly.status``,
``fly.rms_error_dps.q``, ``delay_margin.bracket_s`` a list, ``margins.mimo_damaged.tdm_s``),
and the case's own (the table names them ``fly_status``, ``case_started``, ...:
:mod:`gtm_adaptive.campaign.columns`): ``case.id``, ``case.index``, ``case.status`` (``ok`` or
``failed``; a departure is a result and is ``ok``), ``case.error``, ``case.attempts``,
``case.wall_s``, ``case.cpu_s`` (the worker process' CPU time: below the wall time when the
machine is shared), ``case.started`` (Unix time; a UTC timestamp in the table), ``case.worker``,
and
``version.*`` (package, JSBSim, Python, numpy, source revision) of the worker that ran it.
"""

from __future__ import annotations

import functools
import math
import os
import socket
import time
import traceback

from gtm_adaptive.campaign import keys as K
from gtm_adaptive.campaign.measure import MEASURES, Measure

__all__ = ["DELAY_MARGIN", "FLY", "MARGINS", "MODES", "estimate_s", "flight_budget",
           "measure_delay_margin", "measure_fly", "measure_margins", "measure_modes",
           "run_batch", "run_case"]


def flatten_measure(data, prefix: str) -> dict:
    """A measure's result as ``{dotted.path: value}``: tables by ``.``; a list is one value (a
    list column: ``bracket_s``, the probes as a list of structs)."""
    if isinstance(data, dict):
        out: dict = {}
        for k, v in data.items():
            out.update(flatten_measure(v, f"{prefix}.{k}"))
        return out
    if isinstance(data, tuple):
        data = list(data)
    if isinstance(data, float) and not math.isfinite(data):
        data = None
    return {prefix: data}


def measure_fly(scenario, log: dict | None = None) -> dict:
    """The flight's summary, as ``fly --json`` prints it (without ``logs``).

    With ``log`` (the payload's: ``folder``, ``name``, ``relative``, ``background``) the flight
    writes its MCAP log as ``fly`` does (:class:`gtm_adaptive.campaign.logs.CaseLog`), and the
    summary has ``log``, the log's path relative to the campaign folder.

    Raises
    ------
    FlightLogError
        The log cannot be written (the case is then a failed row).
    """
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.flightlog import FlightLogError
    from gtm_adaptive.scenario import is_disturbed
    from gtm_adaptive.summary import summarize

    kept = None
    if log is not None:
        from gtm_adaptive.campaign.logs import CaseLog

        kept = CaseLog(log["folder"], log["name"], background=log["background"])
    try:
        flight = Flight(scenario, sinks=[kept.sink] if kept else [])
        status = flight.run()
    except FlightLogError as exc:  # a full disk: the message names the case's log
        if kept is None:
            raise
        kept.discard()
        raise FlightLogError(f"{kept.WHAT} {kept.path}: {exc}") from None
    except BaseException:
        if kept is not None:
            kept.discard()
        raise
    out = summarize(flight.data, status.as_dict(), flight.delta_max, flight.dt, flight.scenario,
                    disturbed=is_disturbed(flight.scenario))
    if kept is not None:
        kept.keep()
        out["log"] = log["relative"]
    return out


def measure_delay_margin(scenario, resolution_s: float, max_delay_s: float,
                         plant: str = "jsbsim", seeds: int | None = None) -> dict:
    """The tolerated delay, as ``delay-margin --json`` prints it (the probes as a list); with
    ``seeds``, its distribution over seeds 0 .. seeds-1 as ``delay-margin --seeds`` gives it,
    with the activity of each seed's flight without added delay (``activity.<figure>.<key>.
    median``, ``p05``, ``p95``: :meth:`gtm_adaptive.delay_margin.SeedsResult.activity`). A case
    in still air with ideal instruments has no random input: its seeds would fly the same
    flights, so it is one search (``n_seeds`` 1), and the campaign's still-air and disturbed
    cases share the columns."""
    from gtm_adaptive.delay_margin import search, search_seeds
    from gtm_adaptive.scenario import is_disturbed

    if seeds is not None:
        result = search_seeds(scenario, range(seeds) if is_disturbed(scenario) else [None],
                              resolution_s=resolution_s, max_delay_s=max_delay_s, workers=1,
                              plant=plant)
        d = result.to_json()
        searches = d.pop("searches")
        for key in ("scenario", "criterion"):
            d.pop(key, None)
        d["tolerated_delay_s"] = d["median_s"]
        d["per_seed"] = [{**r, "bracket_s": list(r["bracket_s"])} for r in d["per_seed"]]
        d["n_seeds"] = len(searches)
        d["n_probes"] = sum(len(r["probes"]) for r in searches)
        d["unstable_without_delay"] = all(r["unstable_without_delay"] for r in searches)
        return d
    result = search(scenario, resolution_s=resolution_s, max_delay_s=max_delay_s, workers=1,
                    plant=plant)
    d = result.to_json()
    probes = d.pop("probes")
    for key in ("logs", "scenario", "criterion", "seed"):
        d.pop(key, None)
    d["n_probes"] = len(probes)
    d["probes"] = probes
    return d


def design_gamma_alpha0(scenario, axis: str) -> float:
    """The ``Gamma alpha0`` the case's adaptive law holds on ``axis`` (see the module text).

    Tuned: the law's own tuner analysis (:func:`gtm_adaptive.fcc.laws.axis_analysis`) gives the
    gain that holds the target at ``alpha0 = basis_scale**2``, within the tuner's clamps; fixed:
    that axis' ``gamma`` times the same ``alpha0``; no adaptation: 0.

    Raises
    ------
    UserError
        For a law of another structure than MRAC's family (L1), which has no ``Gamma alpha0``.
    """
    from gtm_adaptive.assembly import fcc_parameters
    from gtm_adaptive.errors import UserError
    from gtm_adaptive.fcc.laws import axis_analysis, law_module
    from gtm_adaptive.fcc.loop import LoopConstants

    j = "pqr".index(axis)
    a, t = scenario.adaptation, scenario.tuner
    if a.mode == "off":
        return 0.0
    if not hasattr(law_module(a.law), "LAW"):
        raise UserError(f"adaptation.law = {a.law!r}: the margins measure takes a law of the "
                        "MRAC family, whose linear equivalent has a Gamma alpha0; measure "
                        "fly and delay_margin for this law")
    alpha0 = a.basis_scale ** 2
    if a.mode == "fixed":
        return float(a.gamma[j]) * alpha0
    params = fcc_parameters(scenario)
    loops = LoopConstants.from_gains(params.kp, params.ki, params.lyapunov_q)
    analysis = axis_analysis(a.law, loops, j, dict(params.law_settings), params.dt)
    gamma = analysis.gamma_for_target(t.target_pm_deg, alpha0, t.gamma_min, t.gamma_max)
    return float(gamma) * alpha0


def measure_margins(scenario, axis: str | None = None) -> dict:
    """The BLSA margins at the case's ``Gamma alpha0``: the ideal loop (eq 30), the off-nominal
    loop of the damaged aircraft (eq 29) and the three axes (ideal, ideal with the actuators and
    hold, damaged with them), as the row of ``margins --gamma-alpha0 --gammas G --off-nominal
    --mimo --json`` (:mod:`gtm_adaptive.margins`), with ``axis`` and ``gamma_alpha0``."""
    from gtm_adaptive import margins

    axis = axis or scenario.tuner.axes[0]
    g = margins.scenario_axis_gains(scenario, axis)
    rows = margins.table(g, [design_gamma_alpha0(scenario, axis)])
    margins.add_off_nominal(rows, g, margins.off_nominal_plant(axis, scenario))
    margins.add_three_axis(rows, scenario, scenario.source_name)
    return {"axis": axis, **rows[0]}


def measure_modes(scenario) -> dict:
    """The modes and levels of the case's aircraft at its trim (see the module text)."""
    from gtm_adaptive.modes import of_scenario

    return of_scenario(scenario).measure()


@functools.lru_cache(maxsize=1)
def _version_columns() -> dict:
    from gtm_adaptive.flightlog.format import versions

    v = versions()
    return {f"version.{k}": v[k] for k in ("gtm_adaptive", "jsbsim", "python", "numpy",
                                           "source_revision", "source_modified")}


def run_case(payload: dict) -> dict:
    """Measure one case (a dict of :meth:`gtm_adaptive.campaign.engine.payload`); never raises
    for a failing case: the row then has ``case.status = "failed"`` and ``case.error``."""
    from gtm_adaptive.scenario import parse_scenario

    started = time.time()
    t0 = time.perf_counter()
    c0 = time.process_time()
    row: dict = {"case.id": payload["id"], "case.index": payload["index"],
                 "case.status": "ok", "case.error": None,
                 "case.attempts": payload.get("attempt", 1)}
    try:
        if payload.get("registered"):
            from gtm_adaptive.registry import restore

            restore(payload["registered"])
        sc = parse_scenario(payload["scenario_toml"], source=payload["source"])
        for name, opts in payload["measures"].items():
            m = MEASURES.get(name)
            extra = {"log": payload.get("log")} if m.keeps_log else {}
            row.update(flatten_measure(m.compute(sc, **opts, **extra), name))
    except Exception as exc:  # noqa: BLE001 - one bad case is a row, not the end of the campaign
        last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
        where = f" (at {last[0].filename.rsplit('/', 1)[-1]}:{last[0].lineno})" if last else ""
        row["case.status"] = "failed"
        row["case.error"] = f"{type(exc).__name__}: {exc}{where}"
    row["case.wall_s"] = time.perf_counter() - t0
    row["case.cpu_s"] = time.process_time() - c0
    row["case.started"] = started
    row["case.worker"] = f"{socket.gethostname()}:{os.getpid()}"
    row.update(_version_columns())
    return row


def run_batch(payloads: list[dict]) -> list[dict]:
    """The task a worker runs: the cases of a batch, one after the other."""
    return [run_case(p) for p in payloads]


#: Rough cost of a closed-loop step and of setting a flight up (trim), for batching only.
STEP_S = 6.0e-5
FLIGHT_SETUP_S = 0.03
MARGINS_S = 0.5
MODES_S = 0.5


def estimate_s(scenario, measures: dict) -> float:
    """A rough run time of a case (s), used only to size batches: the sum of its measures'
    :meth:`~gtm_adaptive.campaign.measure.Measure.estimate_s`."""
    return sum(MEASURES.get(name).estimate_s(scenario, opts) for name, opts in measures.items())


def _flight_s(scenario) -> float:
    return scenario.n_steps * STEP_S + FLIGHT_SETUP_S


def flight_budget(scenario, measures: dict) -> tuple[int, int, float]:
    """What a case flies, as bounds that hold whatever the flights do: ``(fewest flights, most
    flights, most simulated seconds)`` (a departure ends a flight at any moment: there is no
    useful fewest). Counted for the package's flying measures; another measure counts none.

    ``fly`` is one flight of ``duration_s``. A delay-margin search flies, per seed, the flight
    without added delay and the largest delay, then :data:`gtm_adaptive.delay_margin.CUTS`
    probes a bisection round while the bracket is wider than the resolution; a probe is flown to
    its ``duration_s`` and on while the criterion is undecided (a flight shorter than twice the
    criterion's shortest tail always is), up to the cap (:data:`gtm_adaptive.outcome.CAP_S`);
    in disturbed air the flight without delay is the reference, flown to the cap. The wall time
    of a simulated second depends on the machine and the law, and is not guessed here: the
    campaign reports the rate it ran at.
    """
    from gtm_adaptive.delay_margin import CUTS
    from gtm_adaptive.outcome import CAP_S

    duration = scenario.duration_s
    f_lo = f_hi = 0
    s_hi = 0.0
    for name, opts in measures.items():
        if name == "fly":
            f_lo, f_hi, s_hi = f_lo + 1, f_hi + 1, s_hi + duration
        elif name == "delay_margin":
            dt = scenario.dt_s
            hi = max(2, math.floor(opts["max_delay_s"] / dt + 1e-9))
            res = max(1, math.ceil(opts["resolution_s"] / dt - 1e-9))
            rounds = max(1, math.ceil(math.log(max(hi / res, 2.0), CUTS + 1)))
            seeds = opts.get("seeds", 1)
            probes = 2 + CUTS * rounds
            f_lo += seeds  # the flight without added delay, unstable: the search ends there
            f_hi += seeds * probes
            s_hi += seeds * probes * max(duration, CAP_S)
    return f_lo, f_hi, s_hi


def _delay_margin_s(scenario, opts: dict) -> float:
    flight = _flight_s(scenario)
    dt = scenario.dt_s
    hi = max(2, math.floor(opts["max_delay_s"] / dt + 1e-9))
    res = max(1, math.ceil(opts["resolution_s"] / dt - 1e-9))
    rounds = max(1, math.ceil(math.log(max(hi / res, 2.0), 3)))
    return (2 + 2 * rounds) * flight * opts.get("seeds", 1)


# ---------------------------------------------------------------------------------------------
# the options of the package's measures (the campaign file's [delay_margin] and [margins])


def _delay_margin_options(ck, dm: dict) -> dict:
    res = ck.value(dm, K.key(K.DELAY_MARGIN, "resolution_s"), "delay_margin.")
    mx = ck.value(dm, K.key(K.DELAY_MARGIN, "max_delay_s"), "delay_margin.")
    if res > mx:
        raise ck.error("delay_margin.resolution_s", f"{res:g} is above max_delay_s = "
                       f"{mx:g}; allowed: a resolution below the largest delay")
    plant = ck.value(dm, K.plant_key(), "delay_margin.")
    options = {"resolution_s": float(res), "max_delay_s": float(mx), "plant": plant}
    seeds = ck.value(dm, K.key(K.DELAY_MARGIN, "seeds"), "delay_margin.")
    if seeds is not None:  # only when given: the cases of a campaign without it keep theirs
        options["seeds"] = int(seeds)
    return options


def _delay_margin_case(scenario, dm: dict) -> str | None:
    dt = scenario.dt_s
    if dm["max_delay_s"] < dt - 1e-12:
        return (f"delay_margin.max_delay_s = {dm['max_delay_s']:g} is below one step "
                f"({dt:.6g} s); allowed: {dt:.6g} s <= max_delay_s <= "
                f"{K.MAX_DELAY_LIMIT_S:g} s")
    # delay_margin.seeds on a case without random input (still air, ideal instruments, no added
    # noise) is one search: a campaign may mix such cases with disturbed ones (an axis on
    # sensors.model) and keeps one set of columns
    return None


FLY = Measure(
    "fly", "the flight's summary, as fly --json prints it", measure_fly,
    columns={"fly.status": "", "fly.duration_s": "s", "fly.rms_error_dps.p": "deg/s",
             "fly.rms_error_dps.q": "deg/s", "fly.rms_error_dps.r": "deg/s",
             "fly.log": ""},
    estimate=lambda scenario, opts: _flight_s(scenario),
    figure=("fly.rms_error_dps.q", "fly.rms_error_dps.p"),
    labels={"fly.rms_error_dps.p": "roll-rate RMS error (deg/s)",
            "fly.rms_error_dps.q": "pitch-rate RMS error (deg/s)",
            "fly.rms_error_dps.r": "yaw-rate RMS error (deg/s)"},
    figure_order=1, departed=lambda r: r.get("fly.status") == "departed", keeps_log=True)

DELAY_MARGIN = Measure(
    "delay_margin", "the tolerated added delay, as delay-margin --json prints it",
    measure_delay_margin,
    columns={"delay_margin.tolerated_delay_s": "s", "delay_margin.bracket_s": "s",
             "delay_margin.tdm_estimate_s": "s", "delay_margin.resolution_s": "s",
             "delay_margin.unstable_without_delay": "", "delay_margin.n_probes": "",
             "delay_margin.median_s": "s", "delay_margin.p05_s": "s",
             "delay_margin.p95_s": "s"},
    options=K.DELAY_MARGIN,
    estimate=_delay_margin_s, figure=("delay_margin.tolerated_delay_s",),
    labels={"delay_margin.tolerated_delay_s": "tolerated delay (s)",
            "delay_margin.tdm_estimate_s": "BLSA TDM estimate (s)"},
    figure_order=0, departed=lambda r: r.get("delay_margin.unstable_without_delay") is True,
    check_case=_delay_margin_case, parse_options=_delay_margin_options)

MARGINS = Measure(
    "margins", "the BLSA margins at the case's Gamma alpha0, as margins --json prints them",
    measure_margins,
    columns={"margins.gamma_alpha0": "", "margins.tdm_s": "s", "margins.pm_deg": "deg",
             "margins.tdm_offnominal_s": "s", "margins.pm_offnominal_deg": "deg",
             "margins.mimo_ideal_lags.tdm_s": "s", "margins.mimo_damaged.tdm_s": "s"},
    options=K.MARGINS,
    estimate=MARGINS_S, figure=("margins.mimo_damaged.tdm_s",),
    labels={"margins.mimo_damaged.tdm_s": "3-axis delay margin,\ndamaged + lags (s)",
            "margins.mimo_ideal_lags.tdm_s": "3-axis delay margin,\nideal + lags (s)",
            "margins.tdm_offnominal_s": "TDM, off-nominal eq 29 (s)",
            "margins.pm_offnominal_deg": "PM, off-nominal eq 29 (deg)",
            "margins.tdm_s": "TDM, G* eq 30 (s)"},
    figure_order=2)

MODES = Measure(
    "modes", "the aircraft's modes and handling-quality levels at its trim, as modes --json",
    measure_modes,
    columns={"modes.dutch_roll.zeta": "", "modes.short_period.zeta": "",
             "modes.worst_level": ""},
    estimate=MODES_S, figure=("modes.dutch_roll.zeta", "modes.short_period.zeta"),
    labels={"modes.dutch_roll.zeta": "Dutch-roll damping ratio",
            "modes.short_period.zeta": "short-period damping ratio",
            "modes.worst_level": "worst handling-quality level"},
    figure_order=3)
