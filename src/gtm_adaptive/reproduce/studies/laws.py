"""The adaptive laws compared on the wing-tip case, and the literature's claims for them checked.

Every registered law (:mod:`gtm_adaptive.fcc.laws`) flies the paper's two cases, a fixed gain
(Γ = 1000; L1 its fixed filter bandwidth ω_c) and metrics-driven at 45°, with the paper
scenarios' fast actuators and with the aircraft's transport actuators (20 rad/s and rate
limits, the last case of the actuator study). Per flight: the tolerated delay (searched through
:class:`~gtm_adaptive.reproduce.experiments.Experiments`, so each search runs once), the BLSA
estimate and where it stands against the search's bracket, that estimate less the lags it
leaves out (:func:`gtm_adaptive.margins.lagged_tdm`), the RMS rate-tracking error per axis,
the RMS of du_ad/dt per axis and the peak surface rates.

The literature's claims (the modifications and L1 keep a tolerated delay at high gain that
plain MRAC loses; the BLSA estimates are conservative) are checked on the flights: the fixed
gains again with each modification's key ten times stronger and at Γ = 10⁴. Why the fixed-gain
σ-modification, e-modification and projection tolerate less delay than MRAC is taken apart with
the bias neuron alone (k = 0, where eq 27 is exact), the weights' norms at MRAC's tolerated
delay, and projection's bound. Writes the section *The adaptive laws compared* and its figure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gtm_adaptive import activity, margins
from gtm_adaptive.fcc.laws import DEFAULT_LAW, law_module, law_names
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    Experiments,
    FlightRun,
    delay_override,
    estimate_standing,
    tolerated,
)
from gtm_adaptive.reproduce.measures import uad_roughness
from gtm_adaptive.reproduce.studies.actuators import CASES_FULL
from gtm_adaptive.reproduce.study import Results, Study

#: The laws of the quick run (the full run flies every registered law), and those it also flies
#: metrics-driven (the others fixed only, whose searches are short).
LAWS_QUICK = ("mrac", "sigma", "l1")
TUNED_QUICK = ("mrac",)
#: The fixed gain of the high-gain check, beside the paper's Γ = 1000.
HIGH_GAMMA = 10000.0
#: Each modification's key ten times stronger than its default (projection: a bound half as
#: large), for the high-gain check.
STRONGER = {"sigma": "adaptation.sigma.sigma=0.01", "emod": "adaptation.emod.mu=10",
            "ocm": "adaptation.ocm.nu=1", "projection": "adaptation.projection.bound=1"}
#: Projection bounds W_max of the study of why projection tolerates less than MRAC (its
#: default is 2).
PROJECTION_BOUNDS = (1.0, 2.0, 5.0)
#: The state weight k of the basis with the bias neuron alone (eq 27 exact).
BIAS_ONLY = "adaptation.basis_state_scale=0"
#: The baseline controller (PI and inversion, no adaptation) on the same case.
BASELINE = "scenarios/damaged_no_adaptation.toml"
#: The primary surfaces whose peak rates are reported: label -> the aircraft's channels.
SURFACES = activity.SURFACES
#: Where a BLSA estimate stands against its search's bracket (:func:`estimate_standing`).
STANDINGS = ("below", "bracket", "above")


@dataclass(frozen=True)
class Setup:
    """The actuators a comparison flies: ``overrides`` of the paper scenarios."""

    key: str
    label: str
    overrides: tuple[str, ...]
    bandwidth_rad_s: float


_TRANSPORT = CASES_FULL[-1]
SETUPS = (
    Setup("paper", "the paper scenarios' actuators (100 rad/s lag, no rate limits)", (), 100.0),
    Setup("transport", f"the transport actuators ({_TRANSPORT.describe()})",
          tuple(_TRANSPORT.overrides()), _TRANSPORT.bandwidth_rad_s),
)

#: The two tunings: key -> (scenario, label).
TUNINGS = {"fixed": (FIXED, "fixed"), "tuned": (ADJUSTED, "metrics-driven 45°")}


def law_overrides(law: str) -> list[str]:
    """``adaptation.law=…`` for a law other than the default (none for MRAC, so that its flights
    and searches are the other studies')."""
    return [] if law == DEFAULT_LAW else [f"adaptation.law={law}"]


def is_filtered(law: str) -> bool:
    """Whether the law's gain is a filter bandwidth (L1) rather than Γ."""
    return not hasattr(law_module(law), "LAW")


def peak_rates_dps(run: FlightRun) -> dict[str, float]:
    """Largest surface rate (deg/s) of each primary surface over the flight (the larger of the
    two ailerons)."""
    out = {}
    for label, channels in SURFACES.items():
        peak = 0.0
        for ch in channels:
            x = run.series(AIRCRAFT, ch)
            if len(x) > 1:
                peak = max(peak, float(np.max(np.abs(np.diff(x)))) / run.dt)
        out[label] = math.degrees(peak)
    return out


def lagged_estimate(run: FlightRun, bandwidth_rad_s: float) -> float:
    """The median over the windows after the first of the pitch estimate less the actuator's
    and the hold's (half a step) lags (:func:`gtm_adaptive.margins.lagged_tdm`)."""
    rows = run.windows("q")[1:]
    vals = [margins.lagged_tdm(r["pm_est_deg"], r["wg_rad_s"], bandwidth_rad_s, 0.5 * run.dt)
            for _, r in rows]
    vals = [v for v in vals if math.isfinite(v)]
    return float(np.median(vals)) if vals else math.nan


@dataclass
class Row:
    """One law, tuning and set of actuators: its flight without added delay and its search.

    Attributes
    ----------
    setup, law, tuning : str
        Keys of :data:`SETUPS`, the law and :data:`TUNINGS`.
    keys : str
        The law's keys that differ from its defaults ("" for none).
    path : str
        The scenario flown.
    overrides : list of str
        Its overrides (``--set``).
    gain : float
        The fixed gain, or the metrics-driven median over the windows after the first: Γ, or
        ω_c (rad/s) for L1.
    bracket : tuple
        The search's final bracket (s).
    est, est_lagged : float
        The BLSA estimate (s, median over the windows after the first) and that estimate less
        the actuator's and the hold's lags.
    rms, roughness : dict
        Per axis: RMS rate-tracking error (deg/s) and RMS of du_ad/dt after the damage
        (rad/s³), of the flight without added delay.
    rates : dict
        Peak surface rates (deg/s), :data:`SURFACES`.
    wnorm_max : dict
        Per axis: the largest norm of the weights ``‖W_j‖`` (``/adaptive`` ``wnorm_*``; for L1
        the estimate ``|sigma_hat|``).
    outcome : str
        How the flight without added delay ended (:attr:`FlightRun.outcome`).
    """

    setup: str
    law: str
    tuning: str
    keys: str
    path: str
    overrides: list
    gain: float
    bracket: tuple
    est: float
    est_lagged: float
    rms: dict
    roughness: dict
    rates: dict
    wnorm_max: dict
    outcome: str

    @property
    def tolerated_s(self) -> float:
        return tolerated(self.bracket)

    @property
    def rms_all(self) -> float:
        """RMS tracking error of the three axes together (deg/s)."""
        return math.sqrt(sum(v * v for v in self.rms.values()) / len(self.rms))

    @property
    def standing(self) -> str:
        return estimate_standing(self.est, self.bracket)

    @property
    def label(self) -> str:
        return self.law + (f" ({self.keys})" if self.keys else "")


def _row(ex: Experiments, setup: Setup, law: str, tuning: str, extra=()) -> Row:
    path, _ = TUNINGS[tuning]
    ov = [*setup.overrides, *law_overrides(law), *extra]
    label = f"{law}{' ' + ' '.join(extra) if extra else ''}, {tuning}, {setup.key} actuators"
    flight = ex.fly(label, path, ov)
    dm = ex.delay_margin(label, path, ov)
    return Row(setup.key, law, tuning, ", ".join(x.split(".", 2)[-1] for x in extra
                                                  if x.startswith(f"adaptation.{law}.")),
               path, ov, flight.window_median("gamma"), dm.bracket_s,
               flight.window_median("tdm_est_s"), lagged_estimate(flight, setup.bandwidth_rad_s),
               {a: flight.rms_dps(a) for a in AXES},
               {a: uad_roughness(flight, a) for a in AXES}, peak_rates_dps(flight),
               wnorm_max(flight), flight.outcome)


def wnorm_max(run: FlightRun) -> dict[str, float]:
    """Per axis, the largest logged norm of the weights over the flight."""
    return {a: float(np.max(run.series(ADAPTIVE, f"wnorm_{a}"))) for a in AXES}


@dataclass
class WeightProbe:
    """A fixed-gain flight at fixed-gain MRAC's tolerated delay: the weights' largest norms."""

    law: str
    delay_s: float
    stable: bool
    outcome: str
    wnorm_max: dict


@dataclass
class LawStudy:
    """What the comparison found.

    Attributes
    ----------
    laws : tuple of str
        The laws flown.
    rows : list of Row
        Every law at its default keys, fixed and metrics-driven, on each of :data:`SETUPS`; and
        the fixed gains with :data:`STRONGER` keys.
    high : dict
        ``(law, keys) -> bracket`` of the fixed Γ = :data:`HIGH_GAMMA` on the paper actuators
        (``keys`` "" or the stronger key).
    bias_only : dict
        Law -> bracket of the fixed Γ = 1000 with the bias neuron alone (k = 0).
    probes : dict
        Law -> :class:`WeightProbe` at fixed-gain MRAC's tolerated delay (k = 1).
    bounds : dict
        Projection bound -> bracket of the fixed Γ = 1000.
    baseline : dict
        The baseline controller without adaptation (paper actuators): ``bracket`` and ``rms``
        (per axis, deg/s); empty in the quick run.
    quick : bool
    """

    laws: tuple
    rows: list
    high: dict = field(default_factory=dict)
    bias_only: dict = field(default_factory=dict)
    probes: dict = field(default_factory=dict)
    bounds: dict = field(default_factory=dict)
    baseline: dict = field(default_factory=dict)
    quick: bool = False

    def row(self, setup: str, law: str, tuning: str, keys: str = "") -> Row | None:
        for r in self.rows:
            if (r.setup, r.law, r.tuning, r.keys) == (setup, law, tuning, keys):
                return r
        return None

    def table(self, setup: str) -> list[Row]:
        return [r for r in self.rows if r.setup == setup]


def _number(v) -> float:
    """A stored number: ``null`` (a non-finite value in ``results.json``) read as NaN."""
    return math.nan if v is None else float(v)


def _bracket(v) -> tuple:
    return tuple(v)


def from_json(d: dict) -> LawStudy:
    """The study's result from its form in ``results.json`` (``results["laws"]``): the same
    section is written from it as from the run that stored it."""
    import ast

    rows = [Row(**{**r, "overrides": list(r["overrides"]), "bracket": _bracket(r["bracket"]),
                   "gain": _number(r["gain"]), "est": _number(r["est"]),
                   "est_lagged": _number(r["est_lagged"]),
                   **{k: {a: _number(v) for a, v in r[k].items()}
                      for k in ("rms", "roughness", "rates", "wnorm_max")}})
            for r in d["rows"]]
    return LawStudy(
        tuple(d["laws"]), rows,
        {tuple(ast.literal_eval(k)): _bracket(v) for k, v in d.get("high", {}).items()},
        {k: _bracket(v) for k, v in d.get("bias_only", {}).items()},
        {k: WeightProbe(**{**p, "wnorm_max": {a: _number(v) for a, v in p["wnorm_max"].items()}})
         for k, p in d.get("probes", {}).items()},
        {float(k): _bracket(v) for k, v in d.get("bounds", {}).items()},
        dict(d.get("baseline", {})), bool(d.get("quick", False)))


def run(ex: Experiments, done: Results) -> LawStudy:
    quick = ex.options.quick
    laws = tuple(x for x in law_names() if not quick or x in LAWS_QUICK)
    family = [x for x in laws if not is_filtered(x)]
    rows = []
    for setup in SETUPS:
        for law in laws:
            for tuning in TUNINGS:
                if tuning == "fixed" or not quick or law in TUNED_QUICK:
                    rows.append(_row(ex, setup, law, tuning))
        for law in family:
            if law in STRONGER and not quick:
                rows.append(_row(ex, setup, law, "fixed", [STRONGER[law]]))
    study = LawStudy(laws, rows, quick=quick)
    paper = SETUPS[0]
    high = f"adaptation.gamma=[{HIGH_GAMMA:.1f}, {HIGH_GAMMA:.1f}, {HIGH_GAMMA:.1f}]"
    for law in family:
        ov = law_overrides(law)
        if not quick:
            study.high[(law, "")] = ex.delay_margin(f"{law}, fixed Gamma = {HIGH_GAMMA:g}",
                                                    FIXED, [*ov, high]).bracket_s
            if law in STRONGER:
                study.high[(law, STRONGER[law].split(".", 2)[-1])] = ex.delay_margin(
                    f"{law} {STRONGER[law]}, fixed Gamma = {HIGH_GAMMA:g}", FIXED,
                    [*ov, STRONGER[law], high]).bracket_s
        study.bias_only[law] = ex.delay_margin(f"{law}, fixed, bias neuron alone", FIXED,
                                               [*ov, BIAS_ONLY]).bracket_s
    mrac = study.row(paper.key, DEFAULT_LAW, "fixed")
    if mrac is not None and mrac.tolerated_s > 0.0:
        for law in family:
            ov = [*law_overrides(law), delay_override(mrac.tolerated_s)]
            f = ex.fly(f"{law}, fixed, at fixed MRAC's tolerated delay", FIXED, ov)
            study.probes[law] = WeightProbe(law, mrac.tolerated_s, f.stable, f.outcome,
                                            wnorm_max(f))
    if not quick:
        f = ex.fly("no adaptation", BASELINE)
        study.baseline = {"bracket": ex.delay_margin("no adaptation", BASELINE).bracket_s,
                          "rms": {a: f.rms_dps(a) for a in AXES}}
    if "projection" in laws and not quick:
        for b in PROJECTION_BOUNDS:
            ov = [*law_overrides("projection"), f"adaptation.projection.bound={b:g}"]
            key = study.row(paper.key, "projection", "fixed") if b == 2.0 else None
            study.bounds[b] = (key.bracket if key is not None else
                               ex.delay_margin(f"projection bound {b:g}, fixed", FIXED,
                                               ov).bracket_s)
    return study


# -- the figure ------------------------------------------------------------------------------------

def draw(s: LawStudy, out: Path) -> dict[str, str]:
    """``laws.png``: tolerated delay against the RMS tracking error, a panel per setup."""
    from matplotlib.lines import Line2D
    from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter

    from gtm_adaptive.plots import pyplot, save

    plt = pyplot()
    fig, axes = plt.subplots(1, len(SETUPS), figsize=(13, 5.6), sharey=True)
    axes = np.atleast_1d(axes)
    colors = {law: f"C{i}" for i, law in enumerate(law_names())}
    for ax, setup in zip(axes, SETUPS):
        for r in s.table(setup.key):
            c = colors[r.law]
            if r.keys:
                marker, face = "^", "none"
            elif r.tuning == "tuned":
                marker, face = "o", c
            else:
                marker, face = "s", "none"
            ax.plot([r.rms_all], [r.tolerated_s], marker, ms=9, mec=c, mfc=face, mew=1.6)
            if math.isfinite(r.est):
                ax.plot([r.rms_all, r.rms_all], [r.tolerated_s, r.est], ":", color=c, lw=1)
                ax.plot([r.rms_all], [r.est], "x", color=c, ms=5)
            if r.keys:
                ax.annotate(r.keys, (r.rms_all, r.tolerated_s), textcoords="offset points",
                            xytext=(6, -3), fontsize=7, color=c)
        if setup.key == "paper" and s.baseline:
            rms = math.sqrt(sum(v * v for v in s.baseline["rms"].values()) / len(AXES))
            ax.plot([rms], [tolerated(s.baseline["bracket"])], "*", ms=11, color="0.4")
            ax.annotate("no adaptation", (rms, tolerated(s.baseline["bracket"])),
                        textcoords="offset points", xytext=(6, 3), fontsize=7, color="0.4")
        ax.set_xscale("log")
        ax.xaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("RMS rate-tracking error of p, q, r together, no added delay (deg/s)")
        ax.set_title(setup.label, fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("tolerated added delay (s)")
    axes[0].set_ylim(bottom=-0.005)
    handles = [Line2D([], [], marker="o", ls="none", color=colors[law], label=law)
               for law in s.laws]
    handles += [Line2D([], [], marker="o", ls="none", color="0.3", label="metrics-driven 45°"),
               Line2D([], [], marker="s", ls="none", mfc="none", color="0.3",
                      label="fixed: Γ = 1000, l1 ω_c"),
               Line2D([], [], marker="^", ls="none", mfc="none", color="0.3",
                      label="fixed, stronger key"),
               Line2D([], [], marker="x", ls=":", color="0.3", label="its BLSA estimate")]
    fig.legend(handles=handles, fontsize=8, loc="lower center", ncol=len(handles))
    fig.suptitle("The adaptive laws: tolerated delay against tracking error (25 % wing-tip loss)")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return {"laws": save(fig, Path(out) / "laws.png")}


def write(s: LawStudy, figures) -> dict[str, list[str]]:
    """The section *The adaptive laws compared*: ``templates/laws.md`` filled with the numbers
    of :func:`gtm_adaptive.reproduce.studies.laws_numbers.numbers`."""
    from gtm_adaptive.reproduce.prose import render
    from gtm_adaptive.reproduce.studies.laws_numbers import numbers

    return {"beyond": render("laws.md", **numbers(s), figures=figures)}


STUDY = Study(key="laws", title="the adaptive laws compared", run=run, draw=draw, write=write)
