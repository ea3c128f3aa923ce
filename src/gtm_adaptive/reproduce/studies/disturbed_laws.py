"""The adaptive laws compared in disturbed air: still air against moderate turbulence on the T2
instruments.

Each registered law, with a fixed gain (Γ = 1000) and metrics-driven, on the wing-tip case: in
still air with ideal instruments (the scenarios of the laws study: one flight, one search) and in
moderate Dryden turbulence on the GTM T2's instruments (``scenarios/turbulence_moderate.toml``,
the same case otherwise: one search per seed, every random draw seeded from it). Per law and
air: the tolerated delay (median and 5-95 % over the seeds), and from each seed's flight without
added delay, from the damage to the scenario's end, the RMS tracking error, the RMS surface rates
and the RMS of u_ad above 2 Hz (:mod:`gtm_adaptive.activity`); and how much the weights' norm
grows from the scenario's end to the end of that flight (flown on to the criterion's cap in
disturbed air). The campaigns ``scenarios/campaigns/laws_in_still_air.toml`` and
``laws_in_turbulence.toml`` measure the same cases with ``gtm-adaptive campaign``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gtm_adaptive.delay_margin import SeedsResult
from gtm_adaptive.fcc.laws import law_names
from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, Experiments
from gtm_adaptive.reproduce.studies.laws import law_overrides
from gtm_adaptive.reproduce.study import Results, Study

#: The turbulent scenario (metrics-driven); its fixed-gain form adds ``adaptation.mode=fixed``.
TURBULENT = "scenarios/turbulence_moderate.toml"
SEEDS_FULL = 20
SEEDS_QUICK = 2
LAWS_QUICK = ("mrac", "sigma")
#: The two gains: key -> (still-air scenario, overrides of the turbulent one, label).
TUNINGS = {"fixed": (FIXED, ["adaptation.mode=fixed"], "fixed Γ = 1000"),
           "tuned": (ADJUSTED, [], "metrics-driven 45°")}
AIRS = ("still", "turbulent")
AIR_LABELS = {"still": "still air, ideal instruments",
              "turbulent": "moderate turbulence, T2 instruments"}


@dataclass
class Cell:
    """One law, gain and air: the tolerated delay over the seeds and the activity figures
    (``{figure: {key: {"median", "p05", "p95"}}}``, :meth:`SeedsResult.activity`)."""

    law: str
    tuning: str
    air: str
    seeds: int
    median_s: float
    p05_s: float
    p95_s: float
    activity: dict = field(default_factory=dict)

    def figure(self, name: str, key: str, stat: str = "median") -> float:
        v = self.activity.get(name, {}).get(key, {}).get(stat)
        return math.nan if v is None else float(v)


@dataclass
class DisturbedStudy:
    laws: tuple[str, ...]
    cells: list[Cell]
    quick: bool = False

    def cell(self, law: str, tuning: str, air: str) -> Cell | None:
        return next((c for c in self.cells if (c.law, c.tuning, c.air) == (law, tuning, air)),
                    None)


def from_json(d: dict) -> DisturbedStudy:
    """The study's result from its form in ``results.json`` (``results["disturbed_laws"]``):
    the same section is written from it as from the run that stored it."""
    return DisturbedStudy(tuple(d["laws"]), [Cell(**c) for c in d["cells"]],
                          bool(d.get("quick", False)))


def run(ex: Experiments, done: Results) -> DisturbedStudy:
    quick = ex.options.quick
    laws = tuple(x for x in law_names() if not quick or x in LAWS_QUICK)
    seeds = list(range(SEEDS_QUICK if quick else SEEDS_FULL))
    cells = []
    for law in laws:
        for tuning, (still_path, turbulent_ov, label) in TUNINGS.items():
            ov = law_overrides(law)
            # still air: the laws study's own search (one flight: nothing random)
            search = ex.delay_margin(f"{law}, {label}, paper actuators", still_path, ov)
            still = SeedsResult(search.scenario, search.criterion, [None], [search])
            turb = ex.delay_margin_seeds(f"{law}, {label}, turbulence", TURBULENT,
                                         [*ov, *turbulent_ov], seeds)
            for air, result in (("still", still), ("turbulent", turb)):
                s = result.summary()
                cells.append(Cell(law, tuning, air, len(result.seeds), s["median_s"],
                                  s["p05_s"], s["p95_s"], s["activity"]))
    return DisturbedStudy(laws, cells, quick)


# -- the figure ------------------------------------------------------------------------------------

def draw(s: DisturbedStudy, out: Path) -> dict[str, str]:
    """``disturbed_laws.png``: tolerated delay against the elevator's RMS rate, with the 5-95 %
    bars over the seeds, a colour per law, filled metrics-driven, open fixed; still air left,
    turbulence right."""
    from matplotlib.lines import Line2D

    from gtm_adaptive.plots import pyplot, save

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2), sharey=True)
    colors = {law: f"C{i}" for i, law in enumerate(law_names())}
    for ax, air in zip(axes, AIRS):
        for c in (c for c in s.cells if c.air == air):
            x = c.figure("rms_surface_rate_deg_s", "elevator")
            xlo = c.figure("rms_surface_rate_deg_s", "elevator", "p05")
            xhi = c.figure("rms_surface_rate_deg_s", "elevator", "p95")
            ax.errorbar([x], [c.median_s],
                        xerr=[[max(0.0, x - xlo)], [max(0.0, xhi - x)]],
                        yerr=[[c.median_s - c.p05_s], [c.p95_s - c.median_s]],
                        fmt="o", ms=8, color=colors[c.law], capsize=3,
                        mfc=colors[c.law] if c.tuning == "tuned" else "white")
        ax.set_title(AIR_LABELS[air] + ("" if air == "still" else
                                        f" ({s.cells[-1].seeds} seeds, 5–95 %)"))
        ax.set_xscale("log")
        ax.set_xlabel("RMS elevator rate from the damage on, no added delay (deg/s)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("tolerated added delay (s)")
    handles = [Line2D([], [], marker="o", ls="", color=colors[law], label=law) for law in s.laws]
    handles += [Line2D([], [], marker="o", ls="", color="k", label="metrics-driven"),
                Line2D([], [], marker="o", ls="", color="k", mfc="white", label="fixed Γ = 1000")]
    axes[1].legend(handles=handles, fontsize=8, loc="best")
    fig.suptitle("Beyond the paper: the adaptive laws in still air and in moderate turbulence "
                 "(wing-tip case)")
    fig.tight_layout()
    return {"disturbed laws": save(fig, Path(out) / "disturbed_laws.png")}


# -- the section -----------------------------------------------------------------------------------

#: A weight norm that grows by less than this fraction of MRAC's growth counts as bounded
#: better than MRAC's (closer is the same, within what one realisation of the air gives).
WEIGHT_MARGIN = 0.9


def _ranking(s: DisturbedStudy, tuning: str, air: str) -> list[tuple[str, ...]]:
    """The laws by median tolerated delay, largest first; laws of the same delay (the search
    steps in whole FCC steps, so ties are common) in one group."""
    cells = sorted((c for c in (s.cell(law, tuning, air) for law in s.laws) if c is not None),
                   key=lambda c: (-c.median_s, c.law))
    groups: list[list] = []
    for c in cells:
        if groups and abs(groups[-1][0].median_s - c.median_s) < 1e-9:
            groups[-1].append(c)
        else:
            groups.append([c])
    return [tuple(c.law for c in g) for g in groups]


def numbers(s: DisturbedStudy) -> dict:
    """What the section says, as numbers and names: the template
    ``templates/disturbed_laws.md`` words them."""
    def figures(c: Cell) -> dict:
        return {"law": c.law, "tuning": c.tuning, "air": c.air, "median_s": c.median_s,
                "p05_s": c.p05_s, "p95_s": c.p95_s,
                "rms_error_q": c.figure("rms_error_dps", "q"),
                "elevator": c.figure("rms_surface_rate_deg_s", "elevator"),
                "aileron": c.figure("rms_surface_rate_deg_s", "aileron"),
                "uad_q": c.figure("uad_hf_rms", "q"), "growth_q": c.figure("wnorm_growth", "q")}

    out: dict = {
        "turbulent_path": TURBULENT,
        "seeds": max((c.seeds for c in s.cells if c.air == "turbulent"), default=0),
        "gain_labels": {k: v[2] for k, v in TUNINGS.items()},
        "cells": [figures(c) for c in s.cells],
        "mrac": None, "noise": [], "weights": None, "rankings": [], "medians": None,
        "weight_margin": WEIGHT_MARGIN}
    fixed, tuned = (s.cell("mrac", t, "turbulent") for t in ("fixed", "tuned"))
    if fixed is not None and tuned is not None:
        out["mrac"] = {"fixed": figures(fixed), "tuned": figures(tuned)}
    for tuning in TUNINGS:
        cells = [c for c in s.cells if c.air == "turbulent" and c.tuning == tuning]
        if cells:
            out["noise"].append({
                "tuning": tuning,
                "most": figures(max(cells, key=lambda c: c.figure("uad_hf_rms", "q"))),
                "least": figures(min(cells, key=lambda c: c.figure("uad_hf_rms", "q")))})
    drift = {c.law: c.figure("wnorm_growth", "q") for c in s.cells
             if c.air == "turbulent" and c.tuning == "fixed"}
    if "mrac" in drift:
        mods = {law: g for law, g in sorted(drift.items())
                if law not in ("mrac", "l1") and math.isfinite(g)}
        below = sorted(law for law, g in mods.items() if g < WEIGHT_MARGIN * drift["mrac"])
        out["weights"] = {"mrac": drift["mrac"], "mods": mods, "l1": drift.get("l1"),
                          "below": below,
                          "drifting": sorted(law for law in mods if law not in below)}
    for tuning in TUNINGS:
        out["rankings"].append({"tuning": tuning,
                                "still": [list(g) for g in _ranking(s, tuning, "still")],
                                "turbulent": [list(g) for g in _ranking(s, tuning, "turbulent")]})
    tol = [c.median_s for c in s.cells if c.air == "turbulent"]
    still_tol = [c.median_s for c in s.cells if c.air == "still"]
    if tol and still_tol:
        out["medians"] = {"turbulent_s": float(np.median(tol)),
                          "still_s": float(np.median(still_tol))}
    return out


def write(s: DisturbedStudy, figures: dict[str, str]) -> dict[str, list[str]]:
    """The section *The laws in disturbed air*: ``templates/disturbed_laws.md`` filled with
    :func:`numbers`."""
    from gtm_adaptive.reproduce.prose import render

    return {"beyond": render("disturbed_laws.md", **numbers(s), figures=figures)}


STUDY = Study(key="disturbed_laws", title="the laws in disturbed air", run=run, draw=draw,
              write=write, needs=())
