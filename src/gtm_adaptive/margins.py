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

For any registered adaptive law (:mod:`gtm_adaptive.fcc.laws`), the same against the law's own
gain: :func:`law_axis` builds the law's analysis of one axis with its scenario keys,
:func:`law_table` gives its margins against ``Gamma`` (the MRAC family: its linear equivalent
over a window, with MRAC's ``G*`` beside it) or against the filter bandwidth ``omega_c`` (L1:
its loop ``L0``), :func:`law_limit` its largest margin and :func:`law_target` the gain of the
tuner's target; :func:`lagged_tdm` takes the actuator's and the hold's lags, which every one of
these loops leaves out, off a margin.

For the three axes at the surface commands (:mod:`gtm_adaptive.mimo`): :func:`add_three_axis`
adds their margins to the rows and :func:`three_axis_delay_margins` gives the delay margins of
given loop gains with the scenario's actuators and hold. :func:`tuned_gain_tdm` is one axis'
estimate at the ``Gamma alpha0`` that the pitch tuner holds.

Every input has an allowed range (:data:`RANGES`), that of the same scenario key where there is
one, within which the analysis stays finite: a value outside it is refused with a
:class:`MarginsError` that names it and the range.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from gtm_adaptive import blsa
from gtm_adaptive.fcc.loop import AXES, AxisLoop, LoopConstants
from gtm_adaptive.parameters import REQUIRED, Key

__all__ = ["AXES", "AXIS_NAMES", "RANGES", "AxisGains", "LawAxis", "LawTarget", "MarginsError",
           "add_off_nominal", "add_three_axis", "axis_gains", "check", "lagged_tdm", "law_axis",
           "law_limit", "law_table", "law_target", "margins_at", "off_nominal_plant",
           "reachable_limit", "scenario_axis_gains", "table", "target_margins",
           "three_axis_delay_margins", "tuned_gain_tdm"]


class MarginsError(ValueError):
    """An input of the margin analysis outside its range, or a question it cannot answer (a law
    without the asked-for gain); the message names the input and what is allowed. The command
    line reports it as bad input (exit code 2)."""


AXIS_NAMES = {"p": "roll", "q": "pitch", "r": "yaw"}
#: Natural frequencies of the PI error dynamics per axis when none is given (rad/s).
DEFAULT_OMEGA_N = {"p": 3.5, "q": 2.5, "r": 2.0}
DEFAULT_ZETA = 1.0 / math.sqrt(2.0)
DEFAULT_ALPHA0 = 0.37
DEFAULT_TARGET_PM_DEG = 45.0
#: Default abscissae of the Fig 2 table: Gamma at one alpha0, or Gamma alpha0.
GAMMA_GRID = (10, 20, 50, 100, 200, 300, 500, 700, 1000, 1500, 2000, 3000)
GAMMA_ALPHA0_GRID = (0, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000)
#: Default abscissae of a law's table whose gain is a filter bandwidth (L1's omega_c, rad/s).
OMEGA_C_GRID = (0, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200)
#: Default bracket of the tuner's gain, when no scenario gives one (``tuner.gamma_min``,
#: ``tuner.gamma_max``).
DEFAULT_GAMMA_BOUNDS = (1.0, 1.0e5)
#: The paper's fixed adaptive gain, marked on Fig 2 when no scenario gives one.
PAPER_FIXED_GAMMA = 1000.0


def _input(what: str, unit: str, lo: float, hi: float) -> Key:
    """An input of the analysis that no scenario key matches."""
    return Key("", "float", REQUIRED, f"the {what}", unit, lo, hi)


def _of_key(what: str, table: str, name: str, low: float | None = None) -> Key:
    """The scenario key ``table.name`` as an input of the analysis (one number; for a per-axis
    key, each item's range), its lower bound replaced by ``low`` (included) when given."""
    from gtm_adaptive.scenario import schema

    key = next(k for k in schema()[table] if k.name == name)
    return dataclasses.replace(
        key, name="", kind="float", default=REQUIRED, length=None,
        doc=f"the {what}, as {table}.{name} of a scenario",
        lo=key.lo if low is None else low, lo_open=key.lo_open if low is None else False)


def _ranges() -> dict[str, Key]:
    gamma = _of_key("adaptive gain Gamma", "adaptation", "gamma", low=0.0)
    alpha0 = _input("window mean alpha0 of beta'beta", "", 1e-6, 1e4)
    return {
        "omega_n": _of_key("natural frequency of the PI error dynamics", "controller",
                           "pi_omega_n_rad_s"),
        "zeta": _of_key("damping ratio of the PI error dynamics", "controller", "pi_zeta"),
        "kp": _of_key("proportional gain k_p", "controller", "kp"),
        "ki": _of_key("integral gain k_i", "controller", "ki"),
        "q": _of_key("Lyapunov weight q, Q = q I", "controller", "lyapunov_q"),
        "target_pm_deg": _of_key("target phase margin", "tuner", "target_pm_deg"),
        "gamma": gamma,
        "alpha0": alpha0,
        "gamma_alpha0": _input("product Gamma*alpha0", "1/s", 0.0, gamma.hi * alpha0.hi),
        "omega_c": _of_key("filter bandwidth omega_c of the l1 law", "adaptation.l1",
                           "omega_c_rad_s", low=0.0),
        "abs_epb": _input("window mean of |e'Pb| of the emod law", "rad/s", 0.0, 10.0),
    }


#: Allowed inputs (:class:`~gtm_adaptive.parameters.Key`, the one declaration of a parameter):
#: the PI design, gains, Lyapunov weight, Gamma and target margin as a scenario allows them
#: (Gamma also 0, the Fig 4 limit); alpha0 from the tuner's floor for a vanished excitation
#: (1e-6) to far above any basis of this aircraft; Gamma*alpha0 up to the product of the two;
#: L1's omega_c as its scenario key allows it (also 0, the PI loop); e-modification's window mean
#: of ``|e'Pb|`` up to 10 (an error of tens of rad/s). Within them eqs 29-32 and the laws' loops
#: stay finite; beyond them (e.g. alpha0 = 1e300) they overflow.
RANGES = _ranges()


def check(name: str, value: float | None, label: str | None = None) -> float | None:
    """Check ``value`` against ``RANGES[name]`` (None passes); ``label`` names it in the error.

    Raises
    ------
    MarginsError
        ``<label>: <value> is out of range; allowed: <range> (<unit>) (<what it is>)``.
    """
    if value is None:
        return None
    key = RANGES[name]
    return float(key.check(value, label or name,
                           lambda path, message: MarginsError(f"{path}: {message} ({key.doc})")))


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
    MarginsError
        An input outside its range (the scenario's own values are checked by the scenario).
    """
    if axis not in AXES:
        raise MarginsError(f"axis {axis!r}: allowed: one of {', '.join(AXES)}")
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
            raise MarginsError(f"the margins at Gamma*alpha0 = {r['gamma_alpha0']:g} are not "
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


# -- any registered adaptive law ------------------------------------------------------------------


@dataclass(frozen=True)
class LawAxis:
    """One adaptive law's BLSA analysis of one axis.

    Attributes
    ----------
    law : str
        The registered name (``adaptation.law``).
    title : str
        The law's one-line title.
    settings : dict
        Its keys ``[adaptation.<law>]``, every one filled in.
    gains : AxisGains
        The axis' loop.
    analysis : AxisAnalysis
        The law's analysis of the axis (:func:`gtm_adaptive.fcc.laws.axis_analysis`): its
        margins against the gain, its limit and the gain of a target.
    abs_epb : float or None
        The window mean of ``|e'Pb|`` that e-modification's leakage takes (None for the other
        laws).
    """

    law: str
    title: str
    settings: dict
    gains: AxisGains
    analysis: object
    abs_epb: float | None = None

    @property
    def filtered(self) -> bool:
        """Whether the law's gain is a filter bandwidth (L1's ``omega_c``) rather than
        ``Gamma`` of the MRAC family (whose linear equivalent is that of eq 27 with a leakage)."""
        from gtm_adaptive.fcc.laws import law_module

        return not hasattr(law_module(self.law), "LAW")

    def leakage(self, gamma: float, alpha0: float) -> float:
        """The leakage ``lambda`` (1/s) of the linear equivalent at ``gamma`` and ``alpha0``."""
        return self.analysis.law.linear_equivalent(self.analysis.axis, gamma, alpha0).leakage

    def product_only(self) -> bool:
        """Whether the linear equivalent depends on ``Gamma alpha0`` alone (MRAC, projection,
        optimal control modification), so that a table against the product means something."""
        for g in (1.0, 57.4, 1000.0):
            a = self.analysis.law.linear_equivalent(self.analysis.axis, g, 1.0)
            b = self.analysis.law.linear_equivalent(self.analysis.axis, g / 4.0, 4.0)
            if not (math.isclose(a.gamma_alpha0, b.gamma_alpha0, rel_tol=1e-12)
                    and math.isclose(a.leakage, b.leakage, rel_tol=1e-12, abs_tol=1e-300)):
                return False
        return True


def law_axis(g: AxisGains, law: str, settings: Mapping[str, float] | None = None, *,
             abs_epb: float | None = None, labels: Mapping[str, str] | None = None) -> LawAxis:
    """The analysis of law ``law`` on the axis of ``g``.

    Parameters
    ----------
    g : AxisGains
    law : str
        A registered law.
    settings : mapping, optional
        The law's keys (those not given take their defaults), e.g.
        ``scenario.adaptation.law_settings(law)``.
    abs_epb : float, optional
        e-modification only: the window mean of ``|e'Pb|`` in its leakage
        ``mu Gamma mean|e'Pb|`` (default 0, where its linear equivalent is MRAC's).
    labels : mapping, optional
        What to call ``abs_epb`` in an error message.

    Raises
    ------
    MarginsError
        A law that is not registered, ``abs_epb`` for a law other than e-modification or out
        of its range, or settings the law does not take (a ScenarioError naming the key).
    """
    from gtm_adaptive.fcc.laws import axis_analysis, law_module, law_names

    labels = labels or {}
    if law not in law_names():
        raise MarginsError(f"adaptive law {law!r} is not registered; allowed: "
                        f"{', '.join(law_names())}")
    module = law_module(law)
    j = AXES.index(g.axis)
    loops = LoopConstants.from_gains([g.kp] * 3, [g.ki] * 3, [g.q] * 3)
    analysis = axis_analysis(law, loops, j, dict(settings or {}))
    has_window = hasattr(getattr(analysis, "law", None), "abs_epb_sum")
    if abs_epb is not None and not has_window:
        raise MarginsError(f"{labels.get('abs_epb', 'abs_epb')} applies to the emod law only "
                        f"(its leakage mu Gamma mean|e'Pb|); the {law} law has no such term")
    if has_window:
        abs_epb = check("abs_epb", 0.0 if abs_epb is None else abs_epb, labels.get("abs_epb"))
        analysis.law.abs_epb_sum[j] = abs_epb
        analysis.law.abs_epb_count[j] = 1
    owner = getattr(analysis, "law", None)
    resolved = dict(getattr(owner, "settings", None) or {})
    return LawAxis(law, module.TITLE, resolved, g, analysis, abs_epb if has_window else None)


def law_table(la: LawAxis, grid: Iterable[float], alpha0: float | None = None, *,
              labels: Mapping[str, str] | None = None) -> list[dict]:
    """The law's margins against its gain.

    Parameters
    ----------
    la : LawAxis
    grid : iterable of float
        ``Gamma`` at ``alpha0``, or ``Gamma alpha0`` when ``alpha0`` is None (a law whose linear
        equivalent depends on the product alone); for a filtered law (L1) ``omega_c`` (rad/s),
        and ``alpha0`` must be None.
    alpha0 : float, optional
    labels : mapping, optional
        What to call ``grid`` (key ``"grid"``) and ``alpha0`` in an error message.

    Returns
    -------
    list of dict
        The MRAC family: ``gamma`` and ``alpha0`` (with ``alpha0`` given), ``gamma_alpha0``,
        ``leakage_1_s``, ``pm_deg``, ``wg_rad_s``, ``tdm_s``, and MRAC's ``G*`` (eq 30) at the
        same ``Gamma alpha0``: ``mrac_pm_deg``, ``mrac_tdm_s``. L1: ``omega_c_rad_s``,
        ``pm_deg``, ``wg_rad_s``, ``tdm_s`` of ``L0``.

    Raises
    ------
    MarginsError
        A value out of its range, ``alpha0`` for L1, a table against ``Gamma alpha0`` for a law
        whose leakage needs ``Gamma`` and ``alpha0`` apart, or margins that are not finite.
    """
    labels = labels or {}
    g = la.gains
    check("alpha0", alpha0, labels.get("alpha0"))
    rows = []
    if la.filtered:
        if alpha0 is not None:
            raise MarginsError(f"{labels.get('alpha0', 'alpha0')}: the {la.law} law's gain is the "
                            "filter bandwidth omega_c, which no alpha0 scales; give omega_c "
                            "values alone")
        for v in grid:
            wc = check("omega_c", v, labels.get("grid"))
            m = la.analysis.margins(wc, 1.0)
            rows.append({"omega_c_rad_s": wc, "pm_deg": m.pm_deg, "wg_rad_s": m.wg_rad_s,
                         "tdm_s": m.tdm_s})
    else:
        if alpha0 is None and not la.product_only():
            raise MarginsError(f"the {la.law} law's linear equivalent depends on Gamma and alpha0 "
                            f"apart (its leakage at Gamma = 1000: {la.leakage(1000.0, 1.0):g} "
                            "1/s at alpha0 = 1, "
                            f"{la.leakage(250.0, 4.0):g} 1/s at Gamma = 250, alpha0 = 4); "
                            "tabulate against Gamma at one alpha0 instead")
        for v in grid:
            if alpha0 is None:
                ga = check("gamma_alpha0", v, labels.get("grid"))
                gamma, a0 = ga, 1.0
            else:
                gamma, a0 = check("gamma", v, labels.get("grid")), alpha0
            m = la.analysis.margins(gamma, a0)
            mrac = blsa.ideal_margins(g.kp, g.ki, gamma * a0, g.p12, g.p22)
            row: dict = {}
            if alpha0 is not None:
                row.update(gamma=gamma, alpha0=a0)
            row.update(gamma_alpha0=gamma * a0, leakage_1_s=la.leakage(gamma, a0),
                       pm_deg=m.pm_deg, wg_rad_s=m.wg_rad_s, tdm_s=m.tdm_s,
                       mrac_pm_deg=mrac.pm_deg, mrac_tdm_s=mrac.tdm_s)
            rows.append(row)
    for r in rows:
        if not all(math.isfinite(r[k]) for k in ("pm_deg", "tdm_s", "wg_rad_s")):
            at = r.get("omega_c_rad_s", r.get("gamma", r.get("gamma_alpha0")))
            raise MarginsError(f"the {la.law} law's margins at {at:g} are not finite for "
                            f"k_p = {g.kp:g}, k_i = {g.ki:g}, q = {g.q:g} and "
                            f"{la.settings}; choose values nearer the defaults")
    return rows


def law_limit(la: LawAxis) -> blsa.Margins:
    """The law's largest reachable phase margin (its ``Gamma -> 0`` limit, or for the optimal
    control modification the larger of that and its ``Gamma -> inf`` limit); for L1 the
    ``omega_c -> 0`` limit of ``L0``, whose ``tdm_s`` is the largest time-delay margin."""
    return la.analysis.max_phase_margin()


@dataclass(frozen=True)
class LawTarget:
    """The gain the metrics tuner would set for the target, and its margins.

    Attributes
    ----------
    target_pm_deg : float
        The target phase margin (deg).
    target_value : float
        What the tuner holds: the phase margin (deg), or for L1 the time-delay margin of ``L0``
        (s) that corresponds to it.
    gain : float
        ``Gamma`` (at the ``alpha0`` of the search; ``Gamma alpha0`` when it is 1), or L1's
        ``omega_c`` (rad/s).
    alpha0 : float
        The ``alpha0`` of the search (1 for L1 and for a table against ``Gamma alpha0``).
    margins : Margins
        The law's margins at ``gain``.
    every_gain : bool
        Whether the target holds at every gain of the bracket (a leakage that keeps the margin
        above it): the tuner then takes the gain of the margin's dip, the end of the branch
        that keeps the delay margin, instead of a crossing.
    gamma_min, gamma_max : float
        The bracket of the search.
    """

    target_pm_deg: float
    target_value: float
    gain: float
    alpha0: float
    margins: blsa.Margins
    every_gain: bool
    gamma_min: float
    gamma_max: float


def law_target(la: LawAxis, alpha0: float | None = None,
               bounds: tuple[float, float] = DEFAULT_GAMMA_BOUNDS) -> LawTarget:
    """The gain that holds the axis' target (``la.gains.target_pm_deg``), as the metrics tuner
    finds it (:meth:`~gtm_adaptive.fcc.laws.base.AxisAnalysis.gamma_for_target`).

    Parameters
    ----------
    la : LawAxis
    alpha0 : float, optional
        The window's ``alpha0`` (None: 1, the gain is then ``Gamma alpha0``; L1 ignores it).
    bounds : (float, float)
        ``(tuner.gamma_min, tuner.gamma_max)``.

    Raises
    ------
    UnreachableMarginError
        A target the law cannot reach on this axis (naming its limit).
    """
    t = la.gains.target_pm_deg
    la.analysis.check_target(t)
    a0 = 1.0 if (alpha0 is None or la.filtered) else float(alpha0)
    lo, hi = (float(b) for b in bounds)
    gain = la.analysis.gamma_for_target(t, a0, lo, hi)
    target = la.analysis.target_value(t)
    m = la.analysis.margins(gain, a0)
    every = la.analysis.metric(hi, a0) >= target and m.pm_deg > t + 1e-6 and not la.filtered
    return LawTarget(t, target, gain, a0, m, every, lo, hi)


def lagged_tdm(pm_deg: float, wg_rad_s: float, actuator_bandwidth_rad_s: float,
               hold_s: float) -> float:
    """The time-delay margin of a loop once the lags that the BLSA loops leave out are added:
    a first-order actuator and a hold, to first order (the crossover kept where it is).

    ``(phi_m - atan(w_g / w_a) - w_g hold) / w_g``: the actuator's phase at the crossover and
    the hold's delay (half a step for a zero-order hold) come off the phase margin.

    Parameters
    ----------
    pm_deg, wg_rad_s : float
        The loop's phase margin (deg) and gain crossover (rad/s), e.g. a window's estimate.
    actuator_bandwidth_rad_s : float
        ``w_a`` of the lag ``w_a / (s + w_a)`` (inf: none).
    hold_s : float
        The hold's equivalent delay (s).

    Returns
    -------
    float
        nan when the crossover is not finite and positive.
    """
    if not (math.isfinite(wg_rad_s) and wg_rad_s > 0.0 and math.isfinite(pm_deg)):
        return math.nan
    lag = math.atan(wg_rad_s / actuator_bandwidth_rad_s) if actuator_bandwidth_rad_s else 0.0
    return (math.radians(pm_deg) - lag - wg_rad_s * hold_s) / wg_rad_s
