"""The tuner window T, which the paper fixed at 0.65 s and left to study.

Flies the adjusted case and searches its tolerated delay for each window length T
(``--set tuner.window_s=T``); returns per T the bracket, the estimates and the tracking errors,
draws them against T and writes the section *The tuner window T*.
"""

from __future__ import annotations

from pathlib import Path

from gtm_adaptive.reproduce.experiments import ADJUSTED, Experiments
from gtm_adaptive.reproduce.paper import PAPER
from gtm_adaptive.reproduce.study import Results, Study
from gtm_adaptive.stats import finite_range

#: Window lengths T (s).
WINDOWS_FULL = (0.1, 0.2, 0.35, 0.65, 1.0, 1.5, 2.0)
WINDOWS_QUICK = (0.2, 0.65, 2.0)


def run(ex: Experiments, done: Results) -> list[dict]:
    """One row per T: ``window_s``, ``tolerated_s``, ``bracket``, ``tdm_est_s``, ``pm_min_deg``,
    ``pm_max_deg``, ``rms_{p,q,r}_dps``, ``status``, ``gamma_range`` and ``overrides``."""
    rows = []
    for T in WINDOWS_QUICK if ex.options.quick else WINDOWS_FULL:
        ov = [f"tuner.window_s={T:g}"] if T != PAPER["window_s"] else []
        flight = ex.fly(f"adjusted Gamma, T = {T:g} s", ADJUSTED, ov)
        dm = ex.delay_margin(f"adjusted Gamma, T = {T:g} s", ADJUSTED, ov)
        pm = finite_range(flight.window_values("pm_est_deg")) or {}
        gamma = finite_range(flight.window_values("gamma")) or {}
        rows.append({
            "window_s": T, "tolerated_s": dm.tolerated_delay_s, "bracket": dm.bracket_s,
            "tdm_est_s": flight.window_median("tdm_est_s"),
            "pm_min_deg": pm.get("min"), "pm_max_deg": pm.get("max"),
            "rms_p_dps": flight.rms_dps("p"), "rms_q_dps": flight.rms_dps("q"),
            "rms_r_dps": flight.rms_dps("r"), "status": flight.status["status"],
            "gamma_range": (gamma.get("min"), gamma.get("max")), "overrides": ov})
    return rows


def from_json(rows: list) -> list[dict]:
    """The study's result from its form in ``results.json`` (``results["window"]``): the same
    section is written from it as from the run that stored it."""
    return [dict(r) for r in rows]


def draw(rows: list[dict], out: Path) -> dict[str, str]:
    from gtm_adaptive.plots.delays import against_window

    return {"window study": against_window(
        Path(out) / "window_study.png", [r["window_s"] for r in rows],
        [r["tolerated_s"] for r in rows], [r["bracket"][1] for r in rows],
        [r["tdm_est_s"] for r in rows],
        {"pitch": [r["rms_q_dps"] for r in rows], "roll": [r["rms_p_dps"] for r in rows],
         "yaw": [r["rms_r_dps"] for r in rows]},
        PAPER["window_s"],
        "Beyond the paper: the tuner window T (adjusted Gamma, damaged aircraft)")}


def write(rows: list[dict], figures: dict[str, str]) -> dict[str, list[str]]:
    """The section *The tuner window T*: ``templates/window.md`` filled with the rows and the
    ranges over them."""
    from gtm_adaptive.reproduce.prose import render

    lows = [g[0] for g in (r["gamma_range"] for r in rows) if g[0] is not None]
    highs = [g[1] for g in (r["gamma_range"] for r in rows) if g[1] is not None]
    tol = [r["tolerated_s"] for r in rows]
    return {"beyond": render("window.md", paper_window_s=PAPER["window_s"], rows=rows,
                             tolerated=[min(tol), max(tol)],
                             gamma=[min(lows, default=None), max(highs, default=None)],
                             figures=figures)}


STUDY = Study(key="window", title="the tuner window T", run=run, draw=draw, write=write)
