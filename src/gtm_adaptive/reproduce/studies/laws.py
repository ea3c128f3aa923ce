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

from gtm_adaptive import margins
from gtm_adaptive.fcc.laws import DEFAULT_LAW, law_module, law_names
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    Experiments,
    FlightRun,
    command,
    delay_override,
    estimate_standing,
    tolerated,
)
from gtm_adaptive.reproduce.measures import uad_roughness
from gtm_adaptive.reproduce.studies.actuators import CASES_FULL
from gtm_adaptive.reproduce.study import Results, Study
from gtm_adaptive.reproduce.text import fmt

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
SURFACES = {"aileron": ("aileron_left_rad", "aileron_right_rad"), "elevator": ("elevator_rad",),
            "rudder": ("rudder_rad",)}
_STANDING = {"below": "yes", "bracket": "at the bracket", "above": "no"}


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


# -- the section -----------------------------------------------------------------------------------

def _gain_text(r: Row) -> str:
    if is_filtered(r.law):
        return f"ω_c {fmt(r.gain, '.3g')} rad/s"
    return f"Γ {fmt(r.gain, '.4g')}"


def _bracket_text(bracket) -> str:
    lo, hi = bracket
    if lo is None:
        return "0 (unstable without delay)"
    return f"{lo:.3f} ({fmt(hi)})"


def _tol(bracket) -> str:
    """A tolerated delay in text, with its unit."""
    return "unstable without delay" if bracket[0] is None else f"{bracket[0]:.3f} s"


def _verb(items, singular: str, plural: str) -> str:
    return singular if len(list(items)) == 1 else plural


def _names(items) -> str:
    items = list(items)
    if len(items) <= 2:
        return " and ".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def _rate_limits(setup: Setup) -> dict[str, float]:
    """The setup's rate limit of each surface of :data:`SURFACES` (deg/s), from its overrides."""
    out = {}
    for o in setup.overrides:
        key, _, value = o.partition("=")
        name = key.removeprefix("aircraft.").removesuffix("_rate_limit_deg_s")
        if name in SURFACES and key.endswith("_rate_limit_deg_s"):
            out[name] = float(value)
    return out


def _table(rows: list[Row], setup: Setup) -> list[str]:
    limits = _rate_limits(setup)
    L = [("| law | gain | tolerated delay (first unstable), s | BLSA estimate (s) | estimate "
          "conservative? | estimate less the lags (s) | RMS error p / q / r (deg/s) | RMS "
          "du_ad/dt p / q / r (rad/s³) | peak surface rate aileron / elevator / rudder (deg/s) |"
          " flight without added delay |"),
         "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        tuning = TUNINGS[r.tuning][1]
        rms = " / ".join(f"{r.rms[a]:.3f}" for a in AXES)
        rough = " / ".join(fmt(r.roughness[a], ".3g") for a in AXES)
        rates = " / ".join(f"{r.rates[k]:.0f}" + ("*" if k in limits
                                                   and r.rates[k] >= 0.99 * limits[k] else "")
                           for k in SURFACES)
        L.append(f"| {r.label} | {tuning}, {_gain_text(r)} | {_bracket_text(r.bracket)} | "
                 f"{fmt(r.est, '.4f')} | {_STANDING[r.standing]} | {fmt(r.est_lagged, '.4f')} | "
                 f"{rms} | {rough} | {rates} | {r.outcome} |")
    L.append("")
    if limits:
        L.append("\\* at the surface's rate limit (" + ", ".join(
            f"{k} {v:g}" for k, v in limits.items()) + " °/s): rate-saturated.")
        L.append("")
    return L


def _commands(s: LawStudy) -> list[str]:
    example = next((r for r in s.rows if r.law != DEFAULT_LAW and r.tuning == "fixed"
                    and r.setup == "paper" and not r.keys), None)
    if example is None:
        return []
    return [(f"Each row is a `gtm-adaptive delay-margin` search, e.g. "
            f"`{command('delay-margin', example.path, example.overrides)}`, and a "
            "`gtm-adaptive fly … --json` flight without added delay: the fixed gains from "
            f"`{FIXED}`, the metrics-driven ones from `{ADJUSTED}`, with `--set "
            "adaptation.law=LAW`, the stronger key (`--set adaptation.sigma.sigma=0.01`, …) "
            "and, for the transport actuators, the overrides of the actuator study. The BLSA "
            "margins of each law against its gain: `gtm-adaptive margins --law LAW`."), ""]


#: Where each law's robustness claim is made.
SOURCES = {
    "sigma": "Ioannou and Kokotovic (1984); Ioannou and Sun, *Robust Adaptive Control* (1996)",
    "emod": "Narendra and Annaswamy, IEEE TAC 32(2) (1987)",
    "projection": "Pomet and Praly (1992); Lavretsky and Wise (2013), §11.4",
    "ocm": "Nguyen, Krishnakumar and Boskovic (2008); Nguyen, *Syst. Control Lett.* 61(4) "
           "(2012)",
    "l1": "Cao and Hovakimyan, IEEE TAC 53(2) (2008) and 55(2) (2010)",
}


def _conditions(s: LawStudy, law: str) -> list[tuple[str, tuple, tuple]]:
    """``(condition, the law's bracket, MRAC's bracket)`` for each condition of the high-gain
    claim that was flown."""
    out = []
    strong = STRONGER.get(law, "").split(".", 2)[-1]
    mrac = {k: s.row(k, DEFAULT_LAW, "fixed") for k in ("paper", "transport")}
    for setup, where in (("paper", "Γ = 1000"), ("transport", "transport actuators, Γ = 1000")):
        base = s.row(setup, law, "fixed")
        if base is None or mrac[setup] is None:
            continue
        if is_filtered(law):
            where = where.replace("Γ = 1000", f"ω_c = {base.gain:g} rad/s against Γ = 1000")
        out.append((where, base.bracket, mrac[setup].bracket))
        st = s.row(setup, law, "fixed", strong) if strong else None
        if st is not None:
            out.append((f"{where}, {strong}", st.bracket, mrac[setup].bracket))
    high = s.high.get((DEFAULT_LAW, ""))
    if high is not None:
        if is_filtered(law):
            base = s.row("paper", law, "fixed")
            if base is not None:
                out.append((f"ω_c = {base.gain:g} rad/s against Γ = 10⁴", base.bracket, high))
        else:
            for keys in ("", strong):
                if (law, keys) in s.high:
                    out.append((f"Γ = 10⁴{', ' + keys if keys else ''}", s.high[(law, keys)],
                                high))
    return out


def _claims(s: LawStudy) -> list[str]:
    """The literature's claims as found: one row each, with its verdict."""
    rows = []
    for law in s.laws:
        if law == DEFAULT_LAW:
            continue
        conds = _conditions(s, law)
        if not conds:
            continue
        found = "; ".join(f"{c}: {_tol(b)} (MRAC: {_tol(m)})" for c, b, m in conds)
        beats = [c for c, b, m in conds if tolerated(b) > tolerated(m)]
        if len(beats) == len(conds):
            verdict = "**holds**"
        elif beats:
            verdict = f"**holds in part**: at {'; '.join(beats)}"
        else:
            verdict = "**does not hold**"
        claim = ("keeps a tolerated delay at high gain that plain MRAC loses" if not
                 is_filtered(law) else "adapts as fast as it samples and keeps a tolerated "
                 "delay, set by its filter, that MRAC's high gain loses")
        rows.append(f"| {law}: {claim} | {SOURCES.get(law, '')} | {found} | {verdict} |")
    est = [r for r in s.rows if not r.keys and math.isfinite(r.est)]
    by = {k: [r for r in est if r.standing == k] for k in _STANDING}
    off = by["above"] + by["bracket"]
    lagged = {k: [r for r in off if estimate_standing(r.est_lagged, r.bracket) == k]
              for k in _STANDING}
    if est:
        above = ", ".join(f"{r.law} {r.tuning} ({r.setup})" for r in by["above"])
        rows.append(
            "| the BLSA estimate of each law is conservative: estimate ≤ tolerated delay | the "
            "seed paper (Fig 10); for L1 the L0 bound of Cao and Hovakimyan (2010) | "
            f"{len(by['below'])} of {len(est)} flights at their default keys below their "
            f"tolerated delay, {len(by['bracket'])} inside the final bracket, "
            f"{len(by['above'])} above" + (f" ({above})" if above else "") + "; less the "
            f"actuator's and the hold's lags, of the {len(off)} not below "
            f"{len(lagged['below'])} fall below and {len(lagged['bracket'])} inside the bracket"
            " | " + ("**holds**" if not by["above"] else "**does not hold**") + " |")
    if not rows:
        return []
    L = [("The literature's claims, as the flights find them. A law keeps more delay than "
         "MRAC when it tolerates more than MRAC under the same condition (one step at least):"),
         "", "| claim | source | found | verdict |", "|---|---|---|---|", *rows, ""]
    rest = lagged["above"]
    if off:
        text = ("Where an estimate is not conservative, it is first because it leaves out the "
                "actuator and the sample-and-hold, as G* does: less those lags, "
                f"{len(lagged['below']) + len(lagged['bracket'])} of the {len(off)} are at or "
                "below the tolerated delay, or inside the final bracket.")
        lost = [f"{r.law} {r.tuning}" for r in rest if r.setup == "paper" and r.tuning == "fixed"
                and not is_filtered(r.law)]
        limited = [f"{r.law} {r.tuning}" for r in rest if r.setup == "transport"]
        other = [f"{r.law} {r.tuning} ({r.setup})" for r in rest
                 if f"{r.law} {r.tuning}" not in (lost if r.setup == "paper" else limited)]
        if lost:
            text += (f" On the paper actuators the rest ({_names(lost)}) "
                     f"{_verb(lost, 'is a fixed gain that loses', 'are fixed gains that lose')}"
                     " the margin that the state neurons give MRAC (below).")
        if limited:
            text += (f" On the transport actuators the rest ({_names(limited)}) also "
                     f"{_verb(limited, 'runs', 'run')} the surfaces into their rate limits, "
                     "which no linear estimate sees.")
        if other:
            text += f" Still above: {_names(other)}."
        L += [text, ""]
    return L


def _why(s: LawStudy) -> list[str]:
    """Why the fixed-gain modifications tolerate less than MRAC, from the flights."""
    mrac = s.row("paper", DEFAULT_LAW, "fixed")
    family = [x for x in s.laws if not is_filtered(x) and x in s.bias_only
              and s.row("paper", x, "fixed") is not None]
    mods = [x for x in family if x != DEFAULT_LAW]
    if mrac is None or DEFAULT_LAW not in family or not mods:
        return []
    t0 = {x: tolerated(s.bias_only[x]) for x in family}
    t1 = {x: s.row("paper", x, "fixed").tolerated_s for x in family}
    below = [x for x in mods if t1[x] < t1[DEFAULT_LAW]]
    L = [(f"#### Why fixed-gain {_names(below) if below else 'modifications'} "
         f"{_verb(below, 'tolerates', 'tolerate')} less delay than MRAC"), "",
         ("The fixed-Γ = 1000 flights again with the bias neuron alone (`--set "
          f"{BIAS_ONLY}`, k = 0, where each law is its linear equivalent, eq 27 with its "
          "leakage, exactly) beside the default basis (k = 1); and each law flown at fixed "
          f"MRAC's tolerated delay ({mrac.tolerated_s:.3f} s, k = 1), with the largest norm of "
          "its weights on each axis (`/adaptive` `wnorm_*`) there and without added delay:"),
         "",
         ("| law | tolerated delay, k = 0 (s) | tolerated delay, k = 1 (s) | largest ‖W‖ p / q / r,"
         " no added delay | at MRAC's tolerated delay | that flight |"),
         "|---|---|---|---|---|---|"]
    for law in family:
        r = s.row("paper", law, "fixed")
        p = s.probes.get(law)
        w0 = " / ".join(f"{r.wnorm_max[a]:.2f}" for a in AXES)
        w1 = " / ".join(f"{p.wnorm_max[a]:.2f}" for a in AXES) if p else "–"
        L.append(f"| {law} | {_bracket_text(s.bias_only[law])} | {_bracket_text(r.bracket)} | "
                 f"{w0} | {w1} | {p.outcome if p else '–'} |")
    L.append("")
    ge = [x for x in mods if t0[x] >= t0[DEFAULT_LAW]]
    lt = [x for x in mods if t0[x] < t0[DEFAULT_LAW]]
    text = (f"- **With the bias neuron alone** fixed-gain MRAC tolerates {t0[DEFAULT_LAW]:.3f} s"
            f" and {', '.join(f'{x} {t0[x]:.3f} s' for x in mods)}: ")
    if not lt:
        text += ("every modification at least as much as MRAC. Where eq 27 is exact the "
                 "leakages do not cost delay margin, as their linear equivalents say.")
    else:
        text += f"{_names(lt)} less than MRAC" + (f", {_names(ge)} at least as much." if ge
                                                   else ".")
    L.append(text)
    added = (t1[DEFAULT_LAW] - t0[DEFAULT_LAW]) * 1000
    L.append(f"- **The state neurons** (k = 0 → 1) add {added:+.0f} ms to MRAC's tolerated delay, "
             + ", ".join(f"{(t1[x] - t0[x]) * 1000:+.0f} ms to {x}'s" for x in mods)
             + ". Their weights form an adapted state feedback outside eq 27, the source of "
             "fixed-gain MRAC's margin beyond its estimate (the basis study above).")
    if DEFAULT_LAW in s.probes:
        pm = s.probes[DEFAULT_LAW]
        probed = [x for x in family if x in s.probes]
        settled = [x for x in probed if s.probes[x].stable]
        small = [x for x in mods if x in s.probes and not s.probes[x].stable
                 and s.probes[x].wnorm_max["q"] < 0.5 * pm.wnorm_max["q"]]
        grown = ", ".join(f"{x} {s.probes[x].wnorm_max['q']:.2f} / "
                          f"{s.probes[x].wnorm_max['r']:.2f}" for x in probed)
        base = max(s.row("paper", x, "fixed").wnorm_max["q"] for x in family)
        text = (f"- **At MRAC's tolerated delay** the pitch and yaw weights grow from at most "
                f"{base:.2f} without added delay to {grown} (largest ‖W‖, "
                f"pitch / yaw). The flights that settle ({_names(settled) or 'none'}) are "
                "those whose weights grow as MRAC's do.")
        mech = {"sigma": "σ-modification's leakage σΓ W pulls every weight towards zero at a "
                         "fixed rate",
                "emod": "e-modification's μΓ|e'Pb| W does so the harder the larger the "
                        "oscillation, and holds each weight column within |β|/μ",
                "projection": "projection stops the weights at its bound W_max"}
        named = [mech[x] for x in small if x in mech]
        if named:
            text += (" Of the others, " + "; ".join(named) + f". So {_names(small)} "
                     f"{_verb(small, 'takes', 'take')} away the state feedback that the "
                     "oscillation would have the state neurons learn, and with it MRAC's extra "
                     "margin.")
        if "ocm" in settled:
            text += (" The optimal control modification's term, ν u_ad β, acts only along β, "
                     "which the bias neuron dominates: it leaves the state weights to grow, and "
                     "keeps MRAC's margin.")
        L.append(text)
    if s.bounds:
        L.append("- **Projection's bound**: W_max = "
                 + ", ".join(f"{b:g} tolerates {_tol(br)}" for b, br in sorted(s.bounds.items()))
                 + f", MRAC (no bound) {t1[DEFAULT_LAW]:.3f} s: the looser the bound, the nearer "
                 "MRAC.")
    both = [x for x in below if t0[x] >= t0[DEFAULT_LAW]]
    if both:
        L.append(f"- So {_names(both)} {_verb(both, 'tolerates', 'tolerate')} less than MRAC "
                 "at fixed Γ = 1000 not because the modification costs margin where eq 27 holds "
                 "(with the bias neuron alone it does not) but because it removes the adapted "
                 "state feedback on which MRAC's extra margin rests.")
    L.append("")
    return L


def _findings(s: LawStudy) -> list[str]:
    L = []
    spans = []
    for setup in SETUPS:
        tuned = [r for r in s.table(setup.key) if r.tuning == "tuned"]
        if len(tuned) > 1:
            lo = min(tuned, key=lambda r: r.tolerated_s)
            hi = max(tuned, key=lambda r: r.tolerated_s)
            spans.append(f"{lo.tolerated_s:.3f}–{hi.tolerated_s:.3f} s on the {setup.key} "
                         f"actuators ({lo.law} least, {hi.law} most)")
    if spans:
        L.append(f"- **Metrics-driven**, every law tolerates {' and '.join(spans)}. The tuner "
                 "holds each law's own estimate at the 45° target (L1: its L0 delay margin at "
                 "G*'s), so the laws differ little once tuned.")
    tr_fixed = [r for r in s.table("transport") if r.tuning == "fixed" and not r.keys]
    if tr_fixed:
        dead = [r.law for r in tr_fixed if r.bracket[0] is None]
        alive = [f"{r.law} {r.tolerated_s:.3f} s" for r in tr_fixed if r.bracket[0] is not None]
        text = "- **Fixed gains, transport actuators**: "
        text += (f"{_names(dead)} {_verb(dead, 'is', 'are')} unstable without added delay, "
                 "their surfaces at their rate limits" if dead else
                 "every law tolerates some delay")
        L.append(text + (f"; {_names(alive)}." if alive else "."))
    strong = [r for r in s.rows if r.keys and r.setup == "paper"]
    tuned = s.row("paper", DEFAULT_LAW, "tuned")
    if strong:
        parts = []
        for r in strong:
            base = s.row("paper", r.law, "fixed")
            parts.append(f"{r.label} {r.tolerated_s:.3f} s (default key {base.tolerated_s:.3f} s),"
                         f" roll RMS error {r.rms['p']:.3f} deg/s ({base.rms['p']:.3f})")
        text = "- **Stronger keys**, fixed Γ = 1000: " + "; ".join(parts) + "."
        if tuned is not None:
            text += (f" Metrics-driven MRAC: {tuned.tolerated_s:.3f} s, roll "
                     f"{tuned.rms['p']:.3f} deg/s.")
        if s.baseline:
            b = s.baseline
            text += (f" The baseline controller without adaptation (`{BASELINE}`): "
                     f"{_tol(b['bracket'])}, roll {b['rms']['p']:.3f} deg/s.")
        gained = [r for r in strong if r.tolerated_s > s.row("paper", r.law, "fixed").tolerated_s]
        if gained and tuned is not None:
            text += (f" What {_names(r.label for r in gained)} gain in delay margin "
                     f"{_verb(gained, 'it pays', 'they pay')} for in tracking: the leakage "
                     "holds the weights back, the more so the stronger it is, and the adaptive "
                     "signal cancels less of the damage.")
        L.append(text)
    l1 = [r for r in s.rows if r.law == "l1" and not r.keys]
    if l1:
        parts = [f"{TUNINGS[r.tuning][1]}, {r.setup} actuators: estimate {r.est:.3f} s, less "
                 f"the lags {fmt(r.est_lagged)} s, tolerated {_tol(r.bracket)}" for r in l1]
        L.append("- **L1's L0 bound** leaves out the actuators and the sample-and-hold, as G* "
                 "does: " + "; ".join(parts) + ".")
    elevator = {round(r.rates["elevator"]) for r in s.table("paper")}
    if len(elevator) == 1:
        L.append(f"- **Peak surface rates**: with the paper actuators the elevator's peak, "
                 f"{elevator.pop()} °/s in every flight, comes at the doublet's steps; the "
                 "aileron's and rudder's follow the adaptive signal.")
    L.append("")
    return L


def write(s: LawStudy, figures) -> dict[str, list[str]]:
    stronger = [STRONGER[x] for x in s.laws if x in STRONGER and any(
        r.law == x and r.keys for r in s.rows)]
    L = ["### The adaptive laws compared", "",
         (f"The adaptive laws ({', '.join(s.laws)}) on the wing-tip case, each with a fixed "
          "gain (Γ = 1000; L1 its fixed filter bandwidth ω_c) and metrics-driven at 45°, at "
          "their default keys"
          + (f"; the fixed gains also with each modification's key stronger "
             f"({', '.join(f'`{x}`' for x in stronger)})" if stronger else "")
          + ". Per flight: the tolerated delay as everywhere in this report (whole flights, "
          "the stability criterion); the BLSA estimate (median over the windows after the "
          "first: the law's linear equivalent, L1's loop L0); that estimate less the lags it "
          "leaves out (the actuator's phase at the crossover and half a step of hold, "
          "`gtm_adaptive.margins.lagged_tdm`); and, without added delay, the RMS tracking error "
          "and the RMS of du_ad/dt after the damage per axis and the peak surface rates."), ""]
    L += _commands(s)
    for setup in SETUPS:
        rows = s.table(setup.key)
        if rows:
            L += [f"With {setup.label}:", ""] + _table(rows, setup)
    if "laws" in figures:
        L += [f"![The adaptive laws]({figures['laws']})", "",
              ("Tolerated delay against the RMS tracking error of each flight (filled: "
               "metrics-driven; open squares: fixed gain; triangles: a stronger key), each "
               "joined to its BLSA estimate (cross)."), ""]
    L += _findings(s)
    L += _claims(s)
    L += _why(s)
    return {"beyond": L}


STUDY = Study(key="laws", title="the adaptive laws compared", run=run, draw=draw, write=write)
