"""BLSA margins against the adaptive gain: one axis (the paper's Figs 2 and 4, eq 29) and three.

Plain functions over numbers and scenarios that return plain results: ``gtm-adaptive margins``
prints them and :mod:`gtm_adaptive.reproduce` reports them. For one axis:

* :func:`axis_gains` resolves the axis' PI gains, Lyapunov weight and target margin from design
  values (``omega_n``, ``zeta``), explicit gains or a scenario, each checked against
  :data:`RANGES`;
* :func:`reachable_limit` and :func:`target_margins` give the Fig 4 limit (the largest
  reachable phase margin) and the ``Gamma alpha0`` of the target margin;
* :func:`table` gives the Fig 2 rows (margins of ``G*``, eq 30, against ``Gamma`` at one
  ``alpha0`` or against ``Gamma alpha0``); :func:`add_off_nominal` adds eq 29's margins with
  the damaged aircraft's own linearization (:func:`off_nominal_plant`).

For the three axes at the surface commands (:mod:`gtm_adaptive.mimo`): :func:`add_three_axis`
adds their margins to the rows and :func:`three_axis_delay_margins` gives the delay margins of
given loop gains with the scenario's actuators and hold. :func:`tuned_gain_tdm` is one axis'
estimate at the ``Gamma alpha0`` that the pitch tuner holds.

Every input has an allowed range (:data:`RANGES`), that of the same scenario key where there is
one, within which the analysis stays finite: a value outside it is refused with a
:class:`~gtm_adaptive.errors.UserError` that names it and the range.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from gtm_adaptive import blsa
from gtm_adaptive.errors import UserError
from gtm_adaptive.fcc.loop import AXES, AxisLoop, LoopConstants

__all__ = ["AXES", "AXIS_NAMES", "RANGES", "AxisGains", "Range", "add_off_nominal",
           "add_three_axis", "axis_gains", "check", "margins_at", "off_nominal_plant",
           "reachable_limit", "scenario_axis_gains", "table",
           "target_margins", "three_axis_delay_margins", "tuned_gain_tdm"]

AXIS_NAMES = {"p": "roll", "q": "pitch", "r": "yaw"}
#: Natural frequencies of the PI error dynamics per axis when none is given (rad/s).
DEFAULT_OMEGA_N = {"p": 3.5, "q": 2.5, "r": 2.0}
DEFAULT_ZETA = 1.0 / math.sqrt(2.0)
DEFAULT_ALPHA0 = 0.37
DEFAULT_TARGET_PM_DEG = 45.0
#: Default abscissae of the Fig 2 table: Gamma at one alpha0, or Gamma alpha0.
GAMMA_GRID = (10, 20, 50, 100, 200, 300, 500, 700, 1000, 1500, 2000, 3000)
GAMMA_ALPHA0_GRID = (0, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000)
#: The paper's fixed adaptive gain, marked on Fig 2 when no scenario gives one.
PAPER_FIXED_GAMMA = 1000.0


@dataclass(frozen=True)
class Range:
    """The allowed values of one input of the analysis: ``low (<|<=) x (<|<=) high``.

    Attributes
    ----------
    what : str
        What the input is, for the error message.
    unit : str
    low, high : float
    low_open, high_open : bool
        Whether the bound itself is excluded.
    source : str
        The scenario key whose range it is ("" for the analysis' own).
    """

    what: str
    unit: str
    low: float
    high: float
    low_open: bool = False
    high_open: bool = False
    source: str = ""

    @classmethod
    def of_key(cls, what: str, table: str, name: str, low: float | None = None) -> Range:
        """The range of the scenario key ``table.name`` (:func:`gtm_adaptive.scenario.schema`),
        its lower bound replaced by ``low`` (included) when given."""
        from gtm_adaptive.scenario import schema

        key = next(k for k in schema()[table] if k.name == name)
        return cls(what, key.unit, key.lo if low is None else low, key.hi,
                   key.lo_open if low is None else False, key.hi_open, f"{table}.{name}")

    def text(self) -> str:
        """The range as the error messages state it, e.g. ``0.01 <= x <= 100 1/s``."""
        unit = f" {self.unit}" if self.unit else ""
        return (f"{self.low:g} {'<' if self.low_open else '<='} x "
                f"{'<' if self.high_open else '<='} {self.high:g}{unit}")

    def check(self, value: float, label: str) -> float:
        """``value`` as a float if it is in the range; else a :class:`UserError` naming
        ``label``, the value and the range."""
        v = float(value)
        above = v > self.low if self.low_open else v >= self.low
        below = v < self.high if self.high_open else v <= self.high
        if not (math.isfinite(v) and above and below):
            of = f", as {self.source} of a scenario" if self.source else ""
            raise UserError(f"{label} {value:g} is out of range; allowed: {self.text()} "
                            f"(the {self.what}{of})")
        return v


def _ranges() -> dict[str, Range]:
    gamma = Range.of_key("adaptive gain Gamma", "adaptation", "gamma", low=0.0)
    alpha0 = Range("window mean alpha0 of beta'beta", "", 1e-6, 1e4)
    return {
        "omega_n": Range.of_key("natural frequency of the PI error dynamics", "controller",
                                "pi_omega_n_rad_s"),
        "zeta": Range.of_key("damping ratio of the PI error dynamics", "controller",
                             "pi_zeta"),
        "kp": Range.of_key("proportional gain k_p", "controller", "kp"),
        "ki": Range.of_key("integral gain k_i", "controller", "ki"),
        "q": Range.of_key("Lyapunov weight q, Q = q I", "controller", "lyapunov_q"),
        "target_pm_deg": Range.of_key("target phase margin", "tuner", "target_pm_deg"),
        "gamma": gamma,
        "alpha0": alpha0,
        "gamma_alpha0": Range("product Gamma*alpha0", "1/s", 0.0, gamma.high * alpha0.high),
    }


#: Allowed inputs: the PI design, gains, Lyapunov weight, Gamma and target margin as a scenario
#: allows them (Gamma also 0, the Fig 4 limit); alpha0 from the tuner's floor for a vanished
#: excitation (1e-6) to far above any basis of this aircraft; Gamma*alpha0 up to the product of
#: the two. Within them eqs 29-32 stay finite; beyond them (e.g. alpha0 = 1e300) they overflow.
RANGES = _ranges()


def check(name: str, value: float | None, label: str | None = None) -> float | None:
    """Check ``value`` against ``RANGES[name]`` (None passes); ``label`` names it in the error."""
    if value is None:
        return None
    return RANGES[name].check(value, label or name)


@dataclass(frozen=True)
class AxisGains:
    """One axis' loop as the analysis takes it.

    Attributes
    ----------
    axis : str
        ``"p"``, ``"q"`` or ``"r"``.
    kp, ki, q, p12, p22 : float
        PI gains, Lyapunov weight and the entries of ``P``
        (:class:`~gtm_adaptive.fcc.loop.AxisLoop`).
    omega_n, zeta : float or None
        The PI design the gains come from; None when the gains were given or read from a
        scenario.
    target_pm_deg : float
        Target phase margin of the tuner (deg).
    scenario : str or None
        The scenario the values were read from.
    scenario_gamma : float or None
        That scenario's fixed ``Gamma`` of the axis.
    """

    axis: str
    kp: float
    ki: float
    q: float
    p12: float
    p22: float
    omega_n: float | None
    zeta: float | None
    target_pm_deg: float
    scenario: str | None = None
    scenario_gamma: float | None = None

    @property
    def gains(self) -> tuple[float, float, float, float]:
        """``(kp, ki, p12, p22)``, the arguments of the :mod:`gtm_adaptive.blsa` functions."""
        return self.kp, self.ki, self.p12, self.p22

    def as_dict(self) -> dict:
        """The gains as ``gtm-adaptive margins --json`` prints them."""
        return {k: getattr(self, k) for k in ("kp", "ki", "omega_n", "zeta", "q", "p12", "p22")}


def axis_gains(axis: str = "q", *, scenario=None, source: str | None = None,
               omega_n: float | None = None, zeta: float | None = None,
               kp: float | None = None, ki: float | None = None, q: float | None = None,
               target_pm_deg: float | None = None,
               labels: Mapping[str, str] | None = None) -> AxisGains:
    """Resolve one axis' loop from design values, explicit gains and a scenario.

    Precedence: ``kp`` and ``ki`` given replace the gains; else ``omega_n`` or ``zeta`` given
    design them (``k_p = 2 zeta omega_n``, ``k_i = omega_n^2``, the axis' default frequency and
    ``1/sqrt(2)`` filling in the other); else the scenario's gains; else the default design.
    ``q`` and ``target_pm_deg`` given replace the scenario's (default 1 and 45 deg).

    Parameters
    ----------
    axis : {"p", "q", "r"}
    scenario : Scenario, optional
        Takes the axis' gains, Lyapunov weight, target margin and fixed Gamma from it.
    source : str, optional
        What to call the scenario (its path).
    omega_n, zeta, kp, ki, q, target_pm_deg : float, optional
        As above; each is checked against :data:`RANGES`.
    labels : mapping, optional
        What to call each input in an error message (e.g. ``{"kp": "--kp"}``); default its name.

    Returns
    -------
    AxisGains

    Raises
    ------
    UserError
        An input outside its range (the scenario's own values are checked by the scenario).
    """
    if axis not in AXES:
        raise UserError(f"axis {axis!r}: allowed: one of {', '.join(AXES)}")
    labels = labels or {}
    given = {"omega_n": omega_n, "zeta": zeta, "kp": kp, "ki": ki, "q": q,
             "target_pm_deg": target_pm_deg}
    for name, value in given.items():
        check(name, value, labels.get(name))
    design_omega_n = omega_n if omega_n is not None else DEFAULT_OMEGA_N[axis]
    design_zeta = zeta if zeta is not None else DEFAULT_ZETA
    scn = {}
    if scenario is not None:
        j = AXES.index(axis)
        c = scenario.controller
        scn = {"kp": float(c.kp[j]), "ki": float(c.ki[j]), "q": float(c.lyapunov_q[j]),
               "target": float(scenario.tuner.target_pm_deg),
               "gamma": float(scenario.adaptation.gamma[j])}
    if scn and omega_n is None and zeta is None:
        gain_p, gain_i = scn["kp"], scn["ki"]
        design_omega_n = design_zeta = None
    else:
        gain_p, gain_i = blsa.pi_gains(design_omega_n, design_zeta)
    if kp is not None:
        gain_p = kp
    if ki is not None:
        gain_i = ki
    if kp is not None or ki is not None:
        design_omega_n = design_zeta = None
    weight = q if q is not None else scn.get("q", 1.0)
    loop = AxisLoop.from_gains(gain_p, gain_i, weight)
    target = (target_pm_deg if target_pm_deg is not None
              else scn.get("target", DEFAULT_TARGET_PM_DEG))
    return AxisGains(axis, loop.kp, loop.ki, loop.q, loop.p12, loop.p22, design_omega_n,
                     design_zeta, target, str(source) if scenario is not None else None,
                     scn.get("gamma"))


def scenario_axis_gains(scenario, axis: str = "q", source: str | None = None) -> AxisGains:
    """:func:`axis_gains` of a scenario alone."""
    return axis_gains(axis, scenario=scenario, source=source)


def reachable_limit(g: AxisGains) -> blsa.Margins:
    """The largest reachable phase margin (Fig 4): ``G*`` as ``Gamma alpha0 -> 0``."""
    return blsa.max_phase_margin(*g.gains)


def target_margins(g: AxisGains) -> blsa.Margins:
    """Margins at the ``Gamma alpha0`` that gives the target phase margin (eqs 31-32).

    Raises
    ------
    UnreachableMarginError
        The target is above :func:`reachable_limit`.
    """
    return blsa.solve_gamma_alpha0(g.target_pm_deg, *g.gains)


def margins_at(g: AxisGains, gamma_alpha0: float) -> blsa.Margins:
    """Margins of ``G*`` (eq 30) at one ``Gamma alpha0``."""
    return blsa.ideal_margins(g.kp, g.ki, gamma_alpha0, g.p12, g.p22)


def table(g: AxisGains, grid: Iterable[float], alpha0: float | None = None, *,
          labels: Mapping[str, str] | None = None) -> list[dict]:
    """The Fig 2 rows: margins of ``G*`` against ``Gamma`` at ``alpha0``, or against
    ``Gamma alpha0`` when ``alpha0`` is None.

    Parameters
    ----------
    g : AxisGains
    grid : iterable of float
        Values of ``Gamma`` (or of ``Gamma alpha0``), each in its range of :data:`RANGES`.
    alpha0 : float, optional
    labels : mapping, optional
        What to call ``grid`` (key ``"grid"``) and ``alpha0`` in an error message.

    Returns
    -------
    list of dict
        As :func:`gtm_adaptive.blsa.margins_table`.
    """
    labels = labels or {}
    check("alpha0", alpha0, labels.get("alpha0"))
    name = "gamma_alpha0" if alpha0 is None else "gamma"
    values = [check(name, v, labels.get("grid")) for v in grid]
    rows = blsa.margins_table(*g.gains, values, alpha0=alpha0)
    for r in rows:
        if not all(math.isfinite(r[k]) for k in ("pm_deg", "tdm_s", "wg_rad_s")):
            raise UserError(f"the margins at Gamma*alpha0 = {r['gamma_alpha0']:g} are not "
                            f"finite for k_p = {g.kp:g}, k_i = {g.ki:g}, q = {g.q:g}; choose "
                            "gains and values nearer the defaults")
    return rows


def off_nominal_plant(axis: str, scenario) -> dict:
    """The axis' rate model entries of the damaged aircraft (``a_true``, ``b_true``: the
    scenario's damage case at its severity) and of the undamaged one (``a_nom``, ``b_nom``), from
    JSBSim's linearizations at the scenario's trim condition."""
    from gtm_adaptive.assembly import damaged_model, nominal_model

    j = AXES.index(axis)
    nominal, damaged = nominal_model(scenario), damaged_model(scenario)
    return {"a_true": float(damaged.A1[j, j]), "b_true": float(damaged.B[j, j]),
            "a_nom": float(nominal.A1[j, j]), "b_nom": float(nominal.B[j, j])}


def add_off_nominal(rows: list[dict], g: AxisGains, plant: Mapping[str, float]) -> None:
    """Add eq 29's margins with ``plant`` (:func:`off_nominal_plant`) to every row:
    ``pm_offnominal_deg`` and ``tdm_offnominal_s``."""
    for r in rows:
        m = blsa.offnominal_margins(g.kp, g.ki, r["gamma_alpha0"], g.p12, g.p22, **plant)
        r["pm_offnominal_deg"] = m.pm_deg
        r["tdm_offnominal_s"] = m.tdm_s


def add_three_axis(rows: list[dict], scenario, source: str) -> dict:
    """Add the three-axis margins at each row's ``Gamma alpha0`` (the one scalar on all axes).

    Every row gets ``mimo_ideal`` (the undamaged model, no actuators), ``mimo_ideal_lags`` (with
    the scenario's actuators and hold) and ``mimo_damaged`` (the damaged model with them), each
    :meth:`gtm_adaptive.mimo.MimoMargins.as_dict`.

    Returns
    -------
    dict
        The loop they belong to: ``scenario`` (``source``), the per-axis ``kp``, ``ki``,
        ``p12``, ``p22``, ``actuator_bandwidth_rad_s`` and ``hold_s``.
    """
    from gtm_adaptive import mimo

    for r in rows:
        ga = r["gamma_alpha0"]
        r["mimo_ideal"] = mimo.scenario_margins(scenario, ga).as_dict()
        r["mimo_ideal_lags"] = mimo.scenario_margins(scenario, ga, lags=True).as_dict()
        r["mimo_damaged"] = mimo.scenario_margins(scenario, ga, damaged=True,
                                                  lags=True).as_dict()
    loops = LoopConstants.from_controller(scenario.controller)
    return {"scenario": str(source), **loops.keywords(),
            "actuator_bandwidth_rad_s": float(scenario.aircraft.actuator_bandwidth_rad_s),
            "hold_s": scenario.dt_s}


def three_axis_delay_margins(scenario, gamma_alpha0: float) -> dict[str, float]:
    """Three-axis delay margins (s) of one ``Gamma alpha0``'s linear-equivalent loop with the
    scenario's actuators and hold: ``nominal`` (the ideal plant) and ``damaged``."""
    from gtm_adaptive import mimo

    return {name: mimo.scenario_margins(scenario, gamma_alpha0, damaged=name == "damaged",
                                        lags=True).tdm_s
            for name in ("nominal", "damaged")}


def tuned_gain_tdm(scenario, axis: str) -> float:
    """BLSA delay-margin estimate (s) of ``axis`` at the ``Gamma alpha0`` that the pitch tuner
    holds for the scenario's target (the one scalar Gamma of eq 10)."""
    loops = LoopConstants.from_controller(scenario.controller)
    target = blsa.solve_gamma_alpha0(scenario.tuner.target_pm_deg, *loops.q.gains)
    kp, ki, p12, p22 = loops[axis].gains
    return blsa.ideal_margins(kp, ki, target.gamma_alpha0, p12, p22).tdm_s
