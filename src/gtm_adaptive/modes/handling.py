"""Handling-quality levels of the bare aircraft's modes, MIL-F-8785C for a Class III aircraft.

The limits are those of MIL-F-8785C, *Flying Qualities of Piloted Airplanes* (5 November 1980),
which MIL-HDBK-1797 (and MIL-STD-1797A before it) keeps as its recommended values, for a
Class III aircraft (large, heavy, low-to-medium manoeuvrability: a transport). The flight-phase
category is the scenario's ``trim.flight_phase``: cruise is Category B, approach (terminal flight
phase, PA) Category C. Each limit below cites the table or paragraph it is from.

Level 1 is "clearly adequate for the mission flight phase", Level 2 "adequate, with some increase
in pilot workload or degradation in mission effectiveness", Level 3 "the airplane can be
controlled safely, but workload is excessive or effectiveness inadequate". A mode that does not
meet Level 3 gets level 4 here (:data:`BEYOND`): worse than Level 3, as the vertical-tail case's
directional divergence is. A criterion whose mode was not found has no level (None).

The criteria are those of the modes themselves (the "bare airframe"): the short-period damping
ratio, the phugoid damping, the Dutch-roll frequency and damping, the roll-mode time constant and
the spiral's time to double amplitude. They say what the damage did to the aircraft; the flight-
control computer, which adds rate feedback on every axis, flies a different closed loop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Flight phase (``trim.flight_phase``) -> MIL-F-8785C flight-phase category (§1.5).
FLIGHT_PHASES = {"cruise": "B", "approach": "C"}
AIRCRAFT_CLASS = "III"
#: The level of a value that does not meet Level 3.
BEYOND = 4
SPEC = "MIL-F-8785C"

# ---------------------------------------------------------------------------------------------
# The limits, Class III. Each: level -> (lower bound, upper bound); None for no bound.

#: Short-period damping ratio zeta_sp. MIL-F-8785C Table IV (§3.2.2.1.2), "Short-period
#: damping ratio limits". Level 3's 0.15 may be reduced above 20,000 ft if approved (its note).
SHORT_PERIOD_ZETA = {
    "A": {1: (0.35, 1.30), 2: (0.25, 2.00), 3: (0.15, None)},
    "B": {1: (0.30, 2.00), 2: (0.20, 2.00), 3: (0.15, None)},
    "C": {1: (0.35, 1.30), 2: (0.25, 2.00), 3: (0.15, None)},
}
#: Phugoid. MIL-F-8785C §3.2.1.2, "Phugoid stability": zeta_p >= 0.04 (Level 1), >= 0
#: (Level 2), time to double amplitude T2 >= 55 s (Level 3); every flight phase.
PHUGOID_ZETA_MIN = {1: 0.04, 2: 0.0}
PHUGOID_T2_MIN_S = 55.0
#: Dutch roll, minimum zeta_d, zeta_d omega_nd (rad/s) and omega_nd (rad/s). MIL-F-8785C
#: Table VI (§3.3.1.1), "Minimum Dutch roll frequency and damping", rows of Class III.
#: The governing damping is the one that gives the larger zeta_d. Its note: a Class III
#: aircraft may be excepted from the minimum omega_nd, subject to approval.
DUTCH_ROLL_MIN = {
    "A": {1: (0.19, 0.35, 0.4), 2: (0.02, 0.05, 0.4), 3: (0.0, None, 0.4)},
    "B": {1: (0.08, 0.15, 0.4), 2: (0.02, 0.05, 0.4), 3: (0.0, None, 0.4)},
    "C": {1: (0.08, 0.10, 0.4), 2: (0.02, 0.05, 0.4), 3: (0.0, None, 0.4)},
}
#: MIL-F-8785C §3.3.1.1: when ``omega_nd^2 |phi/beta|_d`` exceeds 20 (rad/s)^2, the minimum
#: zeta_d omega_nd is raised by ``K (omega_nd^2 |phi/beta|_d - 20)``, K per level.
DUTCH_ROLL_PHI_BETA_K = {1: 0.014, 2: 0.009, 3: 0.005}
DUTCH_ROLL_PHI_BETA_LIMIT = 20.0
#: Roll-mode time constant tau_R, maximum (s). MIL-F-8785C Table IX (§3.3.1.2), "Maximum
#: roll-mode time constant": Class III, Category A (II, III), B (all) and C (II-L, III).
ROLL_TAU_MAX_S = {"A": {1: 1.4, 2: 3.0, 3: 10.0}, "B": {1: 1.4, 2: 3.0, 3: 10.0},
                  "C": {1: 1.4, 2: 3.0, 3: 10.0}}
#: Spiral stability, minimum time to double amplitude T2 (s). MIL-F-8785C Table VIII
#: (§3.3.1.3), "Spiral stability - minimum time to double amplitude". A stable spiral meets it.
SPIRAL_T2_MIN_S = {"A": {1: 12.0, 2: 8.0, 3: 4.0}, "B": {1: 20.0, 2: 8.0, 3: 4.0},
                   "C": {1: 12.0, 2: 8.0, 3: 4.0}}

#: Criterion key -> (what, unit, source).
CRITERIA = {
    "short_period_damping": ("short-period damping ratio ζsp", "",
                             f"{SPEC} Table IV (§3.2.2.1.2)"),
    "phugoid_damping": ("phugoid damping ratio ζp", "", f"{SPEC} §3.2.1.2"),
    "dutch_roll_frequency": ("Dutch-roll frequency ωnd", "rad/s",
                             f"{SPEC} Table VI (§3.3.1.1)"),
    "dutch_roll_damping": ("Dutch-roll damping ζd and ζd·ωnd", "",
                           f"{SPEC} Table VI (§3.3.1.1)"),
    "roll_time_constant": ("roll-mode time constant τR", "s", f"{SPEC} Table IX (§3.3.1.2)"),
    "spiral_time_to_double": ("spiral time to double amplitude T2", "s",
                              f"{SPEC} Table VIII (§3.3.1.3)"),
}


def category_of(flight_phase: str) -> str:
    """The flight-phase category of ``flight_phase`` (``cruise``: B, ``approach``: C)."""
    try:
        return FLIGHT_PHASES[flight_phase]
    except KeyError:
        raise ValueError(f"flight phase {flight_phase!r}; allowed: "
                         f"{', '.join(FLIGHT_PHASES)}") from None


@dataclass(frozen=True)
class Rating:
    """One criterion's level.

    Attributes
    ----------
    criterion : str
        A key of :data:`CRITERIA`.
    value : float
        The mode's figure the criterion takes (nan when it has none, e.g. a divergent Dutch
        roll's frequency).
    level : int or None
        1, 2, 3, :data:`BEYOND` (worse than Level 3), or None when the mode was not found.
    detail : str
        What decided the level, for listings.
    """

    criterion: str
    value: float
    level: int | None
    detail: str = ""

    @property
    def source(self) -> str:
        return CRITERIA[self.criterion][2]

    @property
    def level_text(self) -> str:
        if self.level is None:
            return "–"
        return "worse than 3" if self.level == BEYOND else str(self.level)

    def as_dict(self) -> dict[str, object]:
        return {"value": self.value, "level": self.level, "level_text": self.level_text,
                "detail": self.detail, "source": self.source,
                "what": CRITERIA[self.criterion][0]}


def _within(value: float, bounds) -> bool:
    lo, hi = bounds
    return (math.isfinite(value) and (lo is None or value >= lo)
            and (hi is None or value <= hi))


def _first_level(test) -> int:
    return next((lvl for lvl in (1, 2, 3) if test(lvl)), BEYOND)


def short_period_level(zeta: float, category: str) -> int:
    """Level of a short-period damping ratio (Table IV)."""
    limits = SHORT_PERIOD_ZETA[category]
    return _first_level(lambda lvl: _within(zeta, limits[lvl]))


def phugoid_level(zeta: float, t_double_s: float) -> int:
    """Level of the phugoid (§3.2.1.2): its damping ratio, or when unstable its time to
    double (nan for a stable one)."""
    if math.isfinite(zeta) and zeta >= PHUGOID_ZETA_MIN[1]:
        return 1
    if math.isfinite(zeta) and zeta >= PHUGOID_ZETA_MIN[2]:
        return 2
    return 3 if math.isfinite(t_double_s) and t_double_s >= PHUGOID_T2_MIN_S else BEYOND


def dutch_roll_frequency_level(wn: float, category: str) -> int:
    """Level of the Dutch-roll frequency (Table VI's minimum omega_nd)."""
    limits = DUTCH_ROLL_MIN[category]
    return _first_level(lambda lvl: math.isfinite(wn) and wn >= limits[lvl][2])


def dutch_roll_damping_minimum(level: int, category: str, wn: float,
                               phi_beta: float) -> float:
    """The smallest zeta_d that meets ``level`` at ``wn``: the larger of Table VI's zeta_d and
    its zeta_d omega_nd / omega_nd, the latter raised by §3.3.1.1's ``|phi/beta|`` term."""
    z_min, zw_min, _ = DUTCH_ROLL_MIN[category][level]
    zw = zw_min if zw_min is not None else 0.0
    x = wn * wn * phi_beta if math.isfinite(phi_beta) else 0.0
    if x > DUTCH_ROLL_PHI_BETA_LIMIT:
        zw += DUTCH_ROLL_PHI_BETA_K[level] * (x - DUTCH_ROLL_PHI_BETA_LIMIT)
    return max(z_min, zw / wn if wn > 0 else math.inf)


def dutch_roll_damping_level(zeta: float, wn: float, category: str,
                             phi_beta: float = math.nan) -> int:
    """Level of the Dutch-roll damping (Table VI and §3.3.1.1)."""
    if not (math.isfinite(zeta) and math.isfinite(wn)):
        return BEYOND
    return _first_level(
        lambda lvl: zeta >= dutch_roll_damping_minimum(lvl, category, wn, phi_beta))


def roll_level(tau_s: float, category: str) -> int:
    """Level of the roll-mode time constant (Table IX; nan, an unstable roll mode: beyond)."""
    limits = ROLL_TAU_MAX_S[category]
    return _first_level(lambda lvl: math.isfinite(tau_s) and 0 < tau_s <= limits[lvl])


def spiral_level(t_double_s: float, category: str) -> int:
    """Level of the spiral (Table VIII): a stable spiral (``t_double_s`` nan) is Level 1."""
    if not math.isfinite(t_double_s):
        return 1
    limits = SPIRAL_T2_MIN_S[category]
    return _first_level(lambda lvl: t_double_s >= limits[lvl])


def rate(named: dict, category: str) -> dict[str, Rating]:
    """The levels of a model's named modes (:func:`gtm_adaptive.modes.eigen.identify`).

    Parameters
    ----------
    named : dict
        Name -> :class:`~gtm_adaptive.modes.eigen.Named`.
    category : str
        ``"A"``, ``"B"`` or ``"C"``.

    Returns
    -------
    dict
        Criterion key (:data:`CRITERIA`) -> :class:`Rating`.
    """
    if category not in SHORT_PERIOD_ZETA:
        raise ValueError(f"category {category!r}; allowed: A, B, C")
    out: dict[str, Rating] = {}
    sp = named.get("short_period")
    if sp is None:
        out["short_period_damping"] = Rating("short_period_damping", math.nan, None,
                                             "no short period found")
    else:
        z = sp.zeta
        out["short_period_damping"] = Rating(
            "short_period_damping", z, short_period_level(z, category),
            "divergent" if not sp.stable else f"ζ = {z:.3f}")
    ph = named.get("phugoid")
    if ph is None:
        out["phugoid_damping"] = Rating("phugoid_damping", math.nan, None, "no phugoid found")
    else:
        out["phugoid_damping"] = Rating(
            "phugoid_damping", ph.zeta, phugoid_level(ph.zeta, ph.t_double_s),
            f"ζ = {ph.zeta:.3f}" + ("" if ph.stable else f", T2 = {ph.t_double_s:.0f} s"))
    dr = named.get("dutch_roll")
    if dr is None:
        for key in ("dutch_roll_frequency", "dutch_roll_damping"):
            out[key] = Rating(key, math.nan, None, "no Dutch roll found")
    else:
        wn, z = dr.wn_rad_s, dr.zeta
        phi_beta = (dr.modes[0].amplitude_ratio("phi_rad", "beta_rad")
                    if dr.oscillatory else math.nan)
        why = ("its β-r pair is two real roots, one divergent (T2 = "
               f"{dr.t_double_s:.2f} s)") if dr.split and not dr.stable else (
            "its β-r pair is two real roots" if dr.split else "")
        out["dutch_roll_frequency"] = Rating(
            "dutch_roll_frequency", wn, dutch_roll_frequency_level(wn, category),
            why or f"ωn = {wn:.2f} rad/s")
        detail = why or (f"ζ = {z:.3f}, ζωn = {z * wn:.3f} rad/s"
                         + (f", ωn²|φ/β| = {wn * wn * phi_beta:.1f}"
                            if math.isfinite(phi_beta) else ""))
        out["dutch_roll_damping"] = Rating(
            "dutch_roll_damping", z, dutch_roll_damping_level(z, wn, category, phi_beta),
            detail)
    ro = named.get("roll")
    if ro is None:
        out["roll_time_constant"] = Rating("roll_time_constant", math.nan, None,
                                           "no roll subsidence found")
    else:
        out["roll_time_constant"] = Rating(
            "roll_time_constant", ro.tau_s, roll_level(ro.tau_s, category),
            f"τR = {ro.tau_s:.2f} s" if ro.stable else "divergent")
    sps = named.get("spiral")
    if sps is None:
        out["spiral_time_to_double"] = Rating("spiral_time_to_double", math.nan, None,
                                              "no spiral found")
    else:
        t2 = sps.t_double_s
        out["spiral_time_to_double"] = Rating(
            "spiral_time_to_double", t2, spiral_level(t2, category),
            f"divergent, T2 = {t2:.1f} s" if math.isfinite(t2)
            else f"stable, time to half {sps.t_half_s:.0f} s")
    return out


def limits(criterion: str, category: str) -> list[tuple[int, str, float]]:
    """The boundaries of ``criterion`` for drawing: ``(level, "min" | "max", value)``.

    The value is in the unit a plot takes: the damping ratios, ωnd (rad/s), τR (s), and for the
    spiral the largest real part its time to double allows, ln 2 / T2 (1/s).
    """
    out: list[tuple[int, str, float]] = []
    if criterion == "short_period_damping":
        for lvl, (lo, hi) in SHORT_PERIOD_ZETA[category].items():
            if lo is not None:
                out.append((lvl, "min", lo))
            if hi is not None:
                out.append((lvl, "max", hi))
    elif criterion == "phugoid_damping":
        out = [(lvl, "min", v) for lvl, v in PHUGOID_ZETA_MIN.items()]
    elif criterion == "dutch_roll_frequency":
        out = [(3, "min", DUTCH_ROLL_MIN[category][3][2])]
    elif criterion == "dutch_roll_damping":
        out = [(lvl, "min", v[0]) for lvl, v in DUTCH_ROLL_MIN[category].items()]
    elif criterion == "roll_time_constant":
        out = [(lvl, "max", v) for lvl, v in ROLL_TAU_MAX_S[category].items()]
    elif criterion == "spiral_time_to_double":
        out = [(lvl, "max", math.log(2.0) / v) for lvl, v in SPIRAL_T2_MIN_S[category].items()]
    else:
        raise KeyError(f"unknown criterion {criterion!r}; known: {', '.join(CRITERIA)}")
    return out
