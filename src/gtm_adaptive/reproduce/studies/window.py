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
from gtm_adaptive.reproduce.text import fmt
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
    L = ["### The tuner window T", "",
         (f"The paper used T = {PAPER['window_s']:g} s and asked for a study of T. Adjusted Γ, "
          "damaged aircraft, every T otherwise the same flight (`--set tuner.window_s=T`):"), "",
         ("| T (s) | tolerated delay (s) | first unstable (s) | BLSA estimate (s) | φm estimate "
          "range (°) | RMS error pitch / roll / yaw (deg/s) |"),
         "|---|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r['window_s']:g} | {fmt(r['bracket'][0])} | {fmt(r['bracket'][1])} | "
                 f"{fmt(r['tdm_est_s'], '.4f')} | {fmt(r['pm_min_deg'], '.1f')}–"
                 f"{fmt(r['pm_max_deg'], '.1f')} | {r['rms_q_dps']:.3f} / "
                 f"{r['rms_p_dps']:.3f} / {r['rms_r_dps']:.3f} |")
    tol = [r["tolerated_s"] for r in rows]
    lows = [g[0] for g in (r["gamma_range"] for r in rows) if g[0] is not None]
    highs = [g[1] for g in (r["gamma_range"] for r in rows) if g[1] is not None]
    L.append("")
    L.append(f"Across T the tolerated delay spans {min(tol):.3f}–{max(tol):.3f} s (spread "
             f"{(max(tol) - min(tol)) * 1000:.0f} ms) and the tuned Γ after the first window "
             f"stays within {fmt(min(lows, default=None), '.1f')}–"
             f"{fmt(max(highs, default=None), '.1f')} for every T. On this "
             "flight α₀ = mean βᵀβ hardly moves (it is dominated by the basis' constant bias "
             "term, s² = 0.36, and changes by about 1 % during the doublet; Fig 6), so the "
             "tuner asks for nearly the same Γ in every window whatever its length; and the "
             "first window, flown at the initial Γ = 1000, ends at T ≤ 2 s, before or at the "
             "damage, when there is nothing to adapt to yet. T therefore barely changes the "
             "flight here. It would matter with a basis whose βᵀβ varies with the manoeuvre, "
             "or with damage inside the first window.")
    L += ["", f"![window study]({figures['window study']})", ""]
    return {"beyond": L}


STUDY = Study(key="window", title="the tuner window T", run=run, draw=draw, write=write)
