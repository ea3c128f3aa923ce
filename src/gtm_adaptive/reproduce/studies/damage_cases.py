"""The FCC against every damage case the aircraft carries, where the paper flew the wing tip.

For the undamaged aircraft (``--set damage.enabled=false``) and each damage case
(``--set damage.case=CASE``) it flies the paper's pitch doublet with three controllers: no
adaptation (``damaged_no_adaptation.toml``), the fixed Γ = 1000 (``damaged_fixed_gain.toml``)
and the metrics-driven Γ (``damaged_metrics_driven.toml``), and searches each one's tolerated
delay. It flies the same flights again with a yaw-rate doublet added, the manoeuvre that asks for
the rudder, and takes each case's linear rate model (eq 19) at the trim, whose control
derivatives say how much of each axis' surface the case left.

Every explanation in the section is read from the data: a flight's departure (its time and the
limit crossed), its saturation events and time at the limit (``saturated_s``), the peak of each
surface command after the damage, the adaptive weights at the end, and the control derivatives
and static stability (M_α, N_β) of the case's linear model. The FCC is the same on every case:
its inversion keeps the undamaged model, so it still commands a surface the case removed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gtm_adaptive.errors import TrimError
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC
from gtm_adaptive.margins import AXIS_NAMES
from gtm_adaptive.plant.damage import DEFAULT_CASE, case_names, get_case
from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    Experiments,
    FlightRun,
)
from gtm_adaptive.reproduce.study import Results, Study

#: The baseline controller alone (reference model, PI, dynamic inversion).
NO_ADAPTATION = "scenarios/damaged_no_adaptation.toml"
#: The row of the aircraft without damage, the reference of every case.
UNDAMAGED = "undamaged"
#: The surface each axis' command drives (the FCC's delta_a, delta_e, delta_r).
SURFACE_OF_AXIS = {"p": "aileron", "q": "elevator", "r": "rudder"}
#: A case leaves an axis without control when the damaged model's control derivative of that
#: axis' own surface is below this fraction of the undamaged one.
NO_AUTHORITY = 0.05
#: A case weakens an axis when that derivative is below this fraction of the undamaged one.
REDUCED = 0.9
#: The yaw-rate doublet of the second set of flights, after the pitch doublet (5-10 s).
YAW_DOUBLET = {"start_s": 12.0, "amplitude_deg_s": 1.0, "half_period_s": 2.5}


@dataclass(frozen=True)
class Controller:
    """One of the three controllers: its key, its label and its scenario."""

    key: str
    label: str
    path: str


CONTROLLERS = (
    Controller("none", "no adaptation", NO_ADAPTATION),
    Controller("fixed", "fixed Γ = 1000", FIXED),
    Controller("adjusted", "metrics-driven Γ", ADJUSTED),
)


@dataclass(frozen=True)
class Plan:
    """What the study flies.

    Attributes
    ----------
    cases : tuple of str
        :data:`UNDAMAGED` and damage case names, in the order of the tables.
    overrides : tuple of str
        Added to every flight and search of the study (after the run's own).
    """

    cases: tuple[str, ...]
    overrides: tuple[str, ...] = ()


PLAN_FULL = Plan((UNDAMAGED, *case_names()))
#: The quick run: the paper's case (whose flights and searches the paper's figures share) and
#: the case that departs.
PLAN_QUICK = Plan((UNDAMAGED, DEFAULT_CASE, "vertical_tail"))


def case_overrides(case: str) -> list[str]:
    """The ``--set`` overrides that pick ``case`` (none for the scenarios' own wing tip, so that
    those flights and searches are the paper's)."""
    if case == UNDAMAGED:
        return ["damage.enabled=false"]
    get_case(case)
    return [] if case == DEFAULT_CASE else [f"damage.case={case}"]


def yaw_doublet_override(doublet: dict = YAW_DOUBLET) -> str:
    """The ``--set`` override that adds the yaw-rate doublet."""
    return ("commands.r[0]={kind = \"doublet\", "
            + ", ".join(f"{k} = {v:g}" for k, v in doublet.items()) + "}")


# ---------------------------------------------------------------------------------------------
# What one flight shows


@dataclass
class Saturation:
    """One axis' surface command at its limit during a flight."""

    surface: str
    first_s: float
    total_s: float


@dataclass
class Flown:
    """One controller on one case: the flight, read for the report.

    Attributes
    ----------
    run : FlightRun
        The flight (its data for the figures).
    outcome : str
        ``departed at T s``, ``stable`` or ``unstable (criterion)``.
    status, reason : str
        The flight's status and its departure reason.
    t_end_s : float
    rms_dps : dict
        RMS rate tracking error per axis over the flight (deg/s).
    pm_est_deg, tdm_est_s : float
        The pitch tuner's BLSA estimates, median over the windows after the first (nan without
        adaptation).
    peak_cmd_deg : dict
        Largest absolute surface command per axis after the damage (deg).
    saturations : dict
        Axis -> :class:`Saturation`, for the axes whose command reached its limit.
    wnorm_end : dict
        ‖W‖ per axis at the end of the flight.
    peak_beta_deg : float
        Largest absolute sideslip after the damage (deg).
    bracket : tuple
        The delay-margin search's final bracket (None for the yaw-doublet flights).
    """

    run: FlightRun
    outcome: str
    status: str
    reason: str
    t_end_s: float
    rms_dps: dict
    pm_est_deg: float
    tdm_est_s: float
    peak_cmd_deg: dict
    saturations: dict
    wnorm_end: dict
    peak_beta_deg: float
    bracket: tuple | None = None

    @property
    def tolerated_s(self) -> float:
        """The tolerated delay (0 when the flight is unstable without delay)."""
        return self.bracket[0] if self.bracket and self.bracket[0] is not None else 0.0


def read_flight(run: FlightRun, bracket=None) -> Flown:
    """What the report reads from a flight (and its search's bracket)."""
    t = run.t
    damaged = [e[0] for e in run.data.events if e[1] == "damage"]
    after = t >= damaged[0] if damaged else np.ones(t.shape, dtype=bool)
    peak = {}
    for axis, s in zip(AXES, ("delta_a_cmd_rad", "delta_e_cmd_rad", "delta_r_cmd_rad")):
        cmd = run.series(FCC, s)[after]
        peak[axis] = math.degrees(float(np.max(np.abs(cmd)))) if cmd.size else math.nan
    beta = run.series(AIRCRAFT, "beta_rad")[after]
    sats = {}
    total = run.summary.get("saturated_s", {})
    for tt, kind, detail in run.data.events:
        if kind == "saturation_start" and detail["axis"] not in sats:
            sats[detail["axis"]] = Saturation(detail["surface"], float(tt),
                                              float(total.get(detail["axis"], math.nan)))
    return Flown(
        run=run, outcome=run.outcome, status=run.status["status"],
        reason=run.status.get("reason", ""), t_end_s=float(run.status["t_end_s"]),
        rms_dps={a: run.rms_dps(a) for a in AXES},
        pm_est_deg=run.window_median("pm_est_deg"), tdm_est_s=run.window_median("tdm_est_s"),
        peak_cmd_deg=peak, saturations=sats,
        wnorm_end={a: float(run.series(ADAPTIVE, f"wnorm_{a}")[-1]) for a in AXES},
        peak_beta_deg=math.degrees(float(np.max(np.abs(beta)))) if beta.size else math.nan,
        bracket=bracket)


# ---------------------------------------------------------------------------------------------
# What the case's linear model shows


@dataclass
class Authority:
    """A case's linear rate model against the undamaged one, at the scenarios' trim.

    Attributes
    ----------
    effectiveness : dict
        Axis -> the control derivative of the axis' own surface, damaged over undamaged.
    m_alpha, n_beta : float
        Pitch acceleration per rad of α and yaw acceleration per rad of β (1/s²), damaged.
    m_alpha_nominal, n_beta_nominal : float
        The same for the undamaged aircraft.
    cross : tuple
        The cross term of B (axis, surface axis, damaged, undamaged) that changed most.
    trim_deg : tuple
        The case's trim commands: aileron, elevator, rudder (deg).
    aileron_per_yaw : float
        The inversion's aileron command per rad/s² of yaw acceleration it demands
        ((B*⁻¹)[a, r] of the undamaged model, rad per rad/s²).
    error : str
        Why there is no model (the trim failed); empty otherwise.
    """

    effectiveness: dict = field(default_factory=dict)
    m_alpha: float = math.nan
    n_beta: float = math.nan
    m_alpha_nominal: float = math.nan
    n_beta_nominal: float = math.nan
    cross: tuple | None = None
    aileron_per_yaw: float = math.nan
    trim_deg: tuple = ()
    error: str = ""

    def without_control(self) -> list[str]:
        """The axes the case left without their surface (:data:`NO_AUTHORITY`)."""
        return [a for a, v in self.effectiveness.items() if abs(v) < NO_AUTHORITY]

    def reduced(self) -> list[str]:
        """The axes whose surface the case weakened or removed (:data:`REDUCED`)."""
        return [a for a, v in self.effectiveness.items() if v < REDUCED]


def authority(ex: Experiments, case: str) -> Authority:
    """The case's linear model read against the undamaged one."""
    from gtm_adaptive import assembly

    sc = ex.scenario(NO_ADAPTATION, case_overrides(case))
    nom = assembly.nominal_model(sc)
    if case == UNDAMAGED:
        dmg = nom
    else:
        try:
            dmg = assembly.damaged_model(sc)
        except TrimError as exc:
            return Authority(error=str(exc))
    eff = {a: float(dmg.B[j, j] / nom.B[j, j]) for j, a in enumerate(AXES)}
    dB = np.abs(dmg.B - nom.B)
    np.fill_diagonal(dB, -1.0)
    i, j = np.unravel_index(int(np.argmax(dB)), dB.shape)
    return Authority(effectiveness=eff, m_alpha=float(dmg.A2[1, 0]), n_beta=float(dmg.A2[2, 1]),
                     m_alpha_nominal=float(nom.A2[1, 0]), n_beta_nominal=float(nom.A2[2, 1]),
                     cross=(AXES[i], AXES[j], float(dmg.B[i, j]), float(nom.B[i, j])),
                     aileron_per_yaw=float(np.linalg.inv(nom.B)[0, 2]),
                     trim_deg=tuple(math.degrees(float(v)) for v in dmg.delta_trim_rad))


# ---------------------------------------------------------------------------------------------
# The study


@dataclass
class CaseResult:
    """One row group: a case (or the undamaged aircraft) under the three controllers."""

    case: str
    title: str
    authority: Authority
    doublet: dict  # controller key -> Flown (the pitch doublet, with its search)
    yaw: dict      # controller key -> Flown (the pitch and the yaw doublet)


@dataclass
class DamageCases:
    """The study's result: one :class:`CaseResult` per case of the plan, in order."""

    cases: list
    base: list

    @property
    def reference(self) -> CaseResult | None:
        """The undamaged aircraft's row group, when the plan flies it."""
        return next((c for c in self.cases if c.case == UNDAMAGED), None)


def _number(v) -> float:
    return math.nan if v is None else float(v)


def _flown(d: dict) -> Flown:
    """A flight read back from its ``results.json`` form (without its data: ``run`` is the
    flight's summary as stored)."""
    return Flown(
        run=d["run"], outcome=d["outcome"], status=d["status"], reason=d["reason"],
        t_end_s=_number(d["t_end_s"]), rms_dps={a: _number(v) for a, v in d["rms_dps"].items()},
        pm_est_deg=_number(d["pm_est_deg"]), tdm_est_s=_number(d["tdm_est_s"]),
        peak_cmd_deg={a: _number(v) for a, v in d["peak_cmd_deg"].items()},
        saturations={a: Saturation(x["surface"], _number(x["first_s"]), _number(x["total_s"]))
                     for a, x in d["saturations"].items()},
        wnorm_end={a: _number(v) for a, v in d["wnorm_end"].items()},
        peak_beta_deg=_number(d["peak_beta_deg"]),
        bracket=None if d.get("bracket") is None else tuple(d["bracket"]))


def from_json(d: dict) -> DamageCases:
    """The study's result from its form in ``results.json`` (``results["damage_cases"]``): the
    same section is written from it as from the run that stored it."""
    cases = []
    for c in d["cases"]:
        a = c["authority"]
        auth = Authority(
            effectiveness={k: _number(v) for k, v in a["effectiveness"].items()},
            m_alpha=_number(a["m_alpha"]), n_beta=_number(a["n_beta"]),
            m_alpha_nominal=_number(a["m_alpha_nominal"]),
            n_beta_nominal=_number(a["n_beta_nominal"]),
            cross=None if a["cross"] is None else (a["cross"][0], a["cross"][1],
                                                   _number(a["cross"][2]),
                                                   _number(a["cross"][3])),
            aileron_per_yaw=_number(a["aileron_per_yaw"]),
            trim_deg=tuple(_number(v) for v in a["trim_deg"]), error=a["error"])
        cases.append(CaseResult(c["case"], c["title"], auth,
                                {k: _flown(f) for k, f in c["doublet"].items()},
                                {k: _flown(f) for k, f in c["yaw"].items()}))
    return DamageCases(cases, list(d["base"]))


def run_plan(ex: Experiments, plan: Plan) -> DamageCases:
    """Fly and search every case of ``plan`` with every controller."""
    yaw = yaw_doublet_override()
    rows = []
    for case in plan.cases:
        ov = [*case_overrides(case), *plan.overrides]
        doublet, yawed = {}, {}
        for c in CONTROLLERS:
            label = f"{c.label}, {case}"
            flight = ex.fly(label, c.path, ov)
            dm = ex.delay_margin(label, c.path, ov)
            doublet[c.key] = read_flight(flight, dm.bracket_s)
            yawed[c.key] = read_flight(ex.fly(f"{label}, yaw doublet", c.path, [*ov, yaw]))
        title = "no damage" if case == UNDAMAGED else get_case(case).title
        rows.append(CaseResult(case, title, authority(ex, case), doublet, yawed))
    return DamageCases(rows, ex.options.base_overrides)


def _pct(v: float) -> str:
    """A fraction as a whole percentage (no negative zero)."""
    return f"{round(100 * v):d}"


def write(r: DamageCases, figures) -> dict[str, list[str]]:
    """The study's section: ``templates/damage_cases.md`` filled with the numbers of
    :func:`gtm_adaptive.reproduce.studies.damage_cases_numbers.numbers` (why each flight ended
    as it did, the tables, the findings)."""
    from gtm_adaptive.reproduce.prose import render
    from gtm_adaptive.reproduce.studies.damage_cases_numbers import numbers

    return {"beyond": render("damage_cases.md", **numbers(r), figures=figures)}


# ---------------------------------------------------------------------------------------------
# Figures


_COLOR = {"none": "0.35", "fixed": "C3", "adjusted": "C0"}


def draw(r: DamageCases, out: Path) -> dict[str, str]:
    """The summary of tolerated delays, one figure per damage case and the yaw doublets."""
    figs = {"damage cases delay": draw_delays(Path(out) / "damage_cases_delay.png", r)}
    for c in r.cases:
        if c.case != UNDAMAGED:
            figs[f"damage case {c.case}"] = draw_case(Path(out) / f"damage_case_{c.case}.png",
                                                      c, r.reference)
    figs["damage cases yaw"] = draw_yaw(Path(out) / "damage_cases_yaw.png", r)
    return figs


def draw_case(path: Path, c: CaseResult, ref: CaseResult | None) -> str:
    """Rates (left) and surface commands (right) of the three controllers after the damage."""
    from gtm_adaptive.plots import pyplot, save

    plt = pyplot()
    fig, ax = plt.subplots(3, 2, figsize=(13, 8.6), sharex=True)
    first = c.doublet["adjusted"].run
    t0 = 1.0
    lost = c.authority.without_control()
    for row, axis in enumerate(AXES):
        a = ax[row, 0]
        keep = first.t >= t0
        a.plot(first.t[keep], np.degrees(first.series(FCC, f"ref_{axis}_rad_s")[keep]),
               color="k", ls="--", lw=1, label="reference model")
        for ctl in CONTROLLERS:
            run = c.doublet[ctl.key].run
            k = run.t >= t0
            a.plot(run.t[k], np.degrees(run.series(AIRCRAFT, f"{axis}_rad_s")[k]),
                   color=_COLOR[ctl.key], lw=1.1, label=ctl.label.replace("Γ", "Gamma"))
        a.set_ylabel(f"{AXIS_NAMES[axis]} rate {axis} (deg/s)")
        b = ax[row, 1]
        name = ("delta_a_cmd_rad", "delta_e_cmd_rad", "delta_r_cmd_rad")[row]
        if ref is not None:
            run = ref.doublet["adjusted"].run
            k = run.t >= t0
            b.plot(run.t[k], np.degrees(run.series(FCC, name)[k]), color="0.7", lw=1,
                   label="undamaged, metrics-driven Gamma")
        for ctl in CONTROLLERS:
            run = c.doublet[ctl.key].run
            k = run.t >= t0
            b.plot(run.t[k], np.degrees(run.series(FCC, name)[k]), color=_COLOR[ctl.key],
                   lw=1.1, label=ctl.label.replace("Γ", "Gamma"))
        surface = SURFACE_OF_AXIS[axis]
        b.set_ylabel(f"{surface} command (deg)")
        if axis in lost:
            b.set_title(f"the {surface} is lost: {_pct(c.authority.effectiveness[axis])} % "
                        "effective", fontsize=9)
        for x in (a, b):
            x.axvline(2.0, color="0.5", ls=":", lw=1)
            x.grid(alpha=0.3)
    for ctl in CONTROLLERS:
        f = c.doublet[ctl.key]
        if f.status == "departed":
            for x in ax.ravel():
                x.axvline(f.t_end_s, color=_COLOR[ctl.key], ls="-.", lw=0.8)
    ax[0, 0].legend(fontsize=8, loc="upper right")
    ax[0, 1].legend(fontsize=8, loc="upper right")
    for x in ax[-1]:
        x.set_xlabel("time (s); damage at 2 s (dotted), departures dash-dotted")
    fig.suptitle(f"Damage case {c.case}: {c.title}; pitch doublet, the three controllers")
    fig.tight_layout()
    return save(fig, path)


def draw_delays(path: Path, r: DamageCases) -> str:
    """Tolerated delay by case and controller, with the first unstable probe and the BLSA
    estimates."""
    from gtm_adaptive.plots import pyplot, save

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(max(9.0, 1.6 * len(r.cases) + 2), 4.8))
    x = np.arange(len(r.cases))
    w = 0.26
    top = 0.0
    for i, ctl in enumerate(CONTROLLERS):
        xs = x + (i - 1) * w
        flown = [c.doublet[ctl.key] for c in r.cases]
        tol = [f.tolerated_s for f in flown]
        ax.bar(xs, tol, width=w * 0.92, color=_COLOR[ctl.key],
               label=f"{ctl.label.replace('Γ', 'Gamma')}: tolerated")
        for xi, f in zip(xs, flown):
            lo, hi = f.bracket
            if hi is not None:
                ax.plot([xi - w * 0.45, xi + w * 0.45], [hi, hi], color="k", lw=1.2)
                top = max(top, hi)
            if lo is None:
                ax.plot(xi, 0.0, "x", color=_COLOR[ctl.key], ms=9, mew=2, clip_on=False)
            if math.isfinite(f.tdm_est_s):
                ax.plot([xi - w * 0.45, xi + w * 0.45], [f.tdm_est_s] * 2, color="0.2",
                        ls="--", lw=1)
                top = max(top, f.tdm_est_s)
    ax.plot([], [], color="k", lw=1.2, label="first unstable probe")
    ax.plot([], [], color="0.2", ls="--", lw=1, label="BLSA estimate (pitch)")
    ax.plot([], [], "x", color="0.3", ms=8, mew=2, label="unstable without delay")
    ax.set_xticks(x, [c.case.replace("_", "\n") for c in r.cases])
    ax.set_ylabel("added time delay (s)")
    ax.set_ylim(0, 1.3 * top + 1e-3)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8, loc="upper right", ncol=2)
    ax.set_title("Tolerated delay by damage case and controller (pitch doublet)")
    fig.tight_layout()
    return save(fig, path)


def draw_yaw(path: Path, r: DamageCases) -> str:
    """Yaw rate (left) and rudder command (right) of the yaw-doublet flights, a row per case."""
    from gtm_adaptive.plots import pyplot, save

    plt = pyplot()
    n = len(r.cases)
    fig, ax = plt.subplots(n, 2, figsize=(13, 1.9 * n + 0.8), sharex=True, squeeze=False)
    t0 = YAW_DOUBLET["start_s"] - 2.0
    for row, c in enumerate(r.cases):
        first = c.yaw["adjusted"].run
        k = first.t >= t0
        ax[row, 0].plot(first.t[k], np.degrees(first.series(FCC, "ref_r_rad_s")[k]),
                        color="k", ls="--", lw=1, label="reference model")
        for ctl in CONTROLLERS:
            run = c.yaw[ctl.key].run
            k = run.t >= t0
            ax[row, 0].plot(run.t[k], np.degrees(run.series(AIRCRAFT, "r_rad_s")[k]),
                            color=_COLOR[ctl.key], lw=1.1,
                            label=ctl.label.replace("Γ", "Gamma"))
            ax[row, 1].plot(run.t[k], np.degrees(run.series(FCC, "delta_r_cmd_rad")[k]),
                            color=_COLOR[ctl.key], lw=1.1)
        ax[row, 0].set_ylabel(f"{c.case}\nr (deg/s)", fontsize=8)
        ax[row, 1].set_ylabel("rudder cmd (deg)", fontsize=8)
        for a in ax[row]:
            a.grid(alpha=0.3)
    ax[0, 0].legend(fontsize=7, loc="upper right", ncol=2)
    for a in ax[-1]:
        a.set_xlabel("time (s)")
    fig.suptitle("Beyond the paper: a yaw-rate doublet on every damage case")
    fig.tight_layout()
    return save(fig, path)


# ---------------------------------------------------------------------------------------------


def make_study(full: Plan = PLAN_FULL, quick: Plan = PLAN_QUICK) -> Study:
    """The study over ``full`` (``quick`` in the quick run)."""

    def run(ex: Experiments, done: Results) -> DamageCases:
        return run_plan(ex, quick if ex.options.quick else full)

    return Study(key="damage_cases", title="the FCC against every damage case", run=run,
                 draw=draw, write=write)


STUDY = make_study()
