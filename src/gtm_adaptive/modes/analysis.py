"""The modes and handling-quality levels of the aircraft, per damage case and flight condition.

:func:`analyse_model` takes a full linear model (:mod:`gtm_adaptive.plant.linear_model`), finds
its modes and names them (:mod:`~gtm_adaptive.modes.eigen`), rates them
(:mod:`~gtm_adaptive.modes.handling`) and says how much the axes couple: the largest share of the
other axis in any named mode, and how far each named mode of the decoupled subsystems (the
longitudinal and lateral-directional blocks alone) lies from the full model's. :func:`analyse`
trims and linearizes first; :func:`sweep` does it over conditions and cases, the way
``gtm-adaptive modes`` does; :func:`of_scenario` for a scenario's own trim and damage (the
campaign measure ``modes``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from gtm_adaptive.errors import TrimError
from gtm_adaptive.modes import eigen, handling
from gtm_adaptive.plant.damage import Damage, case_names
from gtm_adaptive.plant.linear_model import FullModel
from gtm_adaptive.plant.model import FlightCondition

#: The name of the aircraft without damage among the cases.
UNDAMAGED = "undamaged"

#: Stability derivatives read from the model: name -> (row state, column state, meaning).
DERIVATIVES = {
    "M_alpha": ("q_rad_s", "alpha_rad", "pitch stiffness, q_dot per rad of alpha (1/s^2)"),
    "M_q": ("q_rad_s", "q_rad_s", "pitch damping (1/s)"),
    "N_beta": ("r_rad_s", "beta_rad", "directional stability, r_dot per rad of beta (1/s^2)"),
    "N_r": ("r_rad_s", "r_rad_s", "yaw damping (1/s)"),
    "L_beta": ("p_rad_s", "beta_rad", "dihedral effect, p_dot per rad of beta (1/s^2)"),
    "L_p": ("p_rad_s", "p_rad_s", "roll damping (1/s)"),
    "Y_beta": ("beta_rad", "beta_rad", "side force, beta_dot per rad of beta (1/s)"),
}


def all_cases() -> tuple[str, ...]:
    """:data:`UNDAMAGED` and every registered damage case, in the registry's order."""
    return (UNDAMAGED, *case_names())


def damage_for(case: str, severity: float = 1.0) -> Damage | None:
    """The :class:`~gtm_adaptive.plant.damage.Damage` of a case name (None: undamaged)."""
    return None if case == UNDAMAGED else Damage.named(case, severity)


@dataclass
class CaseModes:
    """The modes of one case at one condition.

    Attributes
    ----------
    case : str
        :data:`UNDAMAGED` or a damage case.
    severity : float
    condition : FlightCondition
    flight_phase : str
        ``cruise`` or ``approach`` (:data:`~gtm_adaptive.modes.handling.FLIGHT_PHASES`).
    model : FullModel or None
        The linear model (None when the trim failed).
    modes : list of Mode
        Every mode, fastest first.
    named : dict
        Classical name -> :class:`~gtm_adaptive.modes.eigen.Named`.
    others : list of Mode
        The modes without a classical name.
    ratings : dict
        Criterion -> :class:`~gtm_adaptive.modes.handling.Rating`.
    coupling : dict
        ``cross_share``: the largest share of the other axis in a named mode, and which;
        ``decoupled_shift``: per named mode, ``|lambda_sub - lambda| / |lambda|`` of the decoupled
        subsystems' mode of the same name (nan when that subsystem has no such mode).
    derivatives : dict
        :data:`DERIVATIVES` read from the model.
    error : str
        The trim's message when the case does not trim at the condition ("" otherwise).
    """

    case: str
    severity: float
    condition: FlightCondition
    flight_phase: str
    model: FullModel | None = None
    modes: list = field(default_factory=list)
    named: dict = field(default_factory=dict)
    others: list = field(default_factory=list)
    ratings: dict = field(default_factory=dict)
    coupling: dict = field(default_factory=dict)
    derivatives: dict = field(default_factory=dict)
    error: str = ""

    @property
    def category(self) -> str:
        return handling.category_of(self.flight_phase)

    @property
    def ok(self) -> bool:
        return not self.error

    def as_dict(self) -> dict[str, object]:
        """JSON-ready; the keys of the campaign measure ``modes``."""
        c = self.condition
        out: dict[str, object] = {
            "case": self.case, "severity": self.severity,
            "condition": {"altitude_ft": c.altitude_ft, "mach": c.mach, "kcas": c.kcas},
            "flight_phase": self.flight_phase, "category": self.category,
            "aircraft_class": handling.AIRCRAFT_CLASS, "error": self.error or None}
        if not self.ok:
            return out
        out["trim"] = self.model.trim.as_dict() if self.model.trim is not None else None
        out["modes"] = {n: (self.named[n].as_dict() if n in self.named else None)
                        for n in eigen.NAMES}
        out["levels"] = {k: r.as_dict() for k, r in self.ratings.items()}
        out["worst_level"] = worst_level(self.ratings)
        out["other_modes"] = [m.as_dict() for m in self.others]
        out["coupling"] = self.coupling
        out["derivatives"] = self.derivatives
        return out


    def measure(self) -> dict[str, object]:
        """The campaign measure ``modes``: :meth:`as_dict` without the trim, the unnamed modes
        and the participation factors, each named mode's dominant states as text, and the
        levels as numbers (flat enough for a table's columns)."""
        d = self.as_dict()
        if not self.ok:
            return {k: d[k] for k in ("case", "severity", "flight_phase", "category", "error")}
        out: dict[str, object] = {k: d[k] for k in ("case", "severity", "flight_phase",
                                                    "category", "worst_level", "derivatives")}
        for name in eigen.NAMES:
            m = self.named.get(name)
            row = {k: v for k, v in (m.as_dict().items() if m else ())
                   if k not in ("name", "title", "dominant", "eigenvalues", "score",
                                "axis_share")}
            if m is not None:
                row["dominant"] = m.dominant_text()
            out[name] = row or None
        out["levels"] = {k: r.level for k, r in self.ratings.items()}
        out["coupling"] = {"cross_share": self.coupling["cross_share"]["largest"],
                           "decoupled_shift": dict(self.coupling["decoupled_shift"])}
        return out


def worst_level(ratings: dict) -> int | None:
    """The worst level among ``ratings`` (None when none has a level)."""
    levels = [r.level for r in ratings.values() if r.level is not None]
    return max(levels) if levels else None


def _coupling(model: FullModel, named: dict) -> dict:
    cross = {n: 1.0 - v.axis_share for n, v in named.items()}
    worst = max(cross, key=cross.get) if cross else None
    shifts: dict[str, float] = {}
    for axis, names in (("longitudinal", ("short_period", "phugoid")),
                        ("lateral", ("dutch_roll", "roll", "spiral"))):
        sub = model.subsystem(axis)
        sub_named, _ = eigen.identify(eigen.modes_of(sub.A, sub.states), names)
        for n in names:
            if n in named and n in sub_named:
                full = named[n].modes[0].eigenvalue
                part = sub_named[n].modes[0].eigenvalue
                shifts[n] = float(abs(part - full) / max(abs(full), eigen.NEUTRAL))
            else:
                shifts[n] = math.nan
    return {"cross_share": {"largest": cross[worst] if worst else 0.0, "mode": worst,
                            "by_mode": cross},
            "decoupled_shift": shifts}


def analyse_model(model: FullModel, *, case: str = UNDAMAGED, severity: float = 1.0,
                  flight_phase: str = "cruise",
                  condition: FlightCondition | None = None) -> CaseModes:
    """The modes, names, levels and coupling of a full linear model.

    Parameters
    ----------
    model : FullModel
    case, severity : str, float
        What the model is of (recorded in the result).
    flight_phase : str
        ``cruise`` (Category B) or ``approach`` (C).
    condition : FlightCondition, optional
        Recorded in the result (default: the model's trim altitude and Mach).

    Returns
    -------
    CaseModes
    """
    category = handling.category_of(flight_phase)
    if condition is None:
        t = model.trim
        condition = FlightCondition(altitude_ft=round(t.altitude_ft, 6), mach=round(t.mach, 6))
    modes = eigen.modes_of(model.A, model.states)
    named, others = eigen.identify(modes)
    derivs = {k: float(model.A[model.state_index(r), model.state_index(c)])
              for k, (r, c, _) in DERIVATIVES.items()}
    return CaseModes(case=case, severity=float(severity), condition=condition,
                     flight_phase=flight_phase, model=model, modes=modes, named=named,
                     others=others, ratings=handling.rate(named, category),
                     coupling=_coupling(model, named), derivatives=derivs)


def analyse(condition: FlightCondition, case: str = UNDAMAGED, *, severity: float = 1.0,
            flight_phase: str = "cruise") -> CaseModes:
    """Trim and linearize ``case`` at ``condition`` (once per process:
    :func:`gtm_adaptive.assembly.full_model`), then :func:`analyse_model`.

    Raises
    ------
    TrimError
        When the case does not trim at the condition (the trim's own message).
    """
    from gtm_adaptive.assembly import full_model

    model = full_model(condition, damage_for(case, severity))
    return analyse_model(model, case=case, severity=severity, flight_phase=flight_phase,
                         condition=condition)


def sweep(conditions: Sequence[FlightCondition], cases: Sequence[str] | None = None, *,
          severity: float = 1.0, flight_phase: str = "cruise", keep_going: bool = True,
          progress: Callable[[int, int], None] | None = None) -> list[CaseModes]:
    """:func:`analyse` for every condition and case (condition-major order).

    Parameters
    ----------
    conditions : sequence of FlightCondition
    cases : sequence of str, optional
        Default :func:`all_cases`.
    severity : float
        Of every damage case.
    flight_phase : str
    keep_going : bool
        A point that does not trim is a result with its ``error`` (True), or raises (False).
    progress : callable, optional
        ``progress(done, total)`` after each point.
    """
    cases = tuple(cases) if cases is not None else all_cases()
    out = []
    total = len(conditions) * len(cases)
    for cond in conditions:
        for case in cases:
            try:
                out.append(analyse(cond, case, severity=severity, flight_phase=flight_phase))
            except TrimError as exc:
                if not keep_going:
                    raise
                out.append(CaseModes(case=case, severity=float(severity), condition=cond,
                                     flight_phase=flight_phase, error=str(exc)))
            if progress is not None:
                progress(len(out), total)
    return out


def of_scenario(scenario) -> CaseModes:
    """The modes of a scenario's aircraft at its trim: its damage case and severity when
    ``damage.enabled`` (the aircraft as it flies after the damage), undamaged otherwise, in its
    ``trim.flight_phase``."""
    tr, d = scenario.trim, scenario.damage
    condition = FlightCondition(altitude_ft=tr.altitude_ft, mach=tr.mach, kcas=tr.kcas)
    case = d.case if d.enabled else UNDAMAGED
    return analyse(condition, case, severity=d.severity if d.enabled else 1.0,
                   flight_phase=tr.flight_phase)

