"""The JSBSim aircraft against the reference figures: mass, coefficients, the default damage.

Coefficients are measured from the running model's aerodynamic forces and moments
(:func:`gtm_adaptive.plant.aero_coefficients`): the aircraft is placed at each tabulated angle of
attack by initial conditions (beta = 0, no rates, surfaces at zero) and ``run_ic`` evaluates the
model once, without integrating. The alpha-beta tables and the six damage cases are checked in
``test_aircraft_tables.py`` and ``test_aircraft_cases.py``; here the aircraft meets the figures'
beta = 0 curves and flies the default case (the wing tip).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.plant import (
    FlightCondition,
    aero_coefficients,
    load_fdm,
    set_condition,
    set_damage,
    trim,
)

ALPHAS = [0, 2, 4, 6, 8, 10, 12]
FIG = {
    "CL": [0.022, 0.2031, 0.3754, 0.5409, 0.6969, 0.8469, 0.9246],
    "CD": [0.02839, 0.03096, 0.03595, 0.05827, 0.06883, 0.08405, 0.1453],
    "Cm": [0.1556, 0.1024, 0.04596, -0.01165, -0.0526, -0.08117, -0.1123],
    "Cl_beta": [-0.1271, -0.136, -0.142, -0.1466, -0.1472, -0.1584, -0.1271],
    "Cn_beta": [0.2217, 0.2203, 0.2176, 0.2136, 0.2076, 0.1923, 0.1952],
}
DMG = {
    "CL": [0.002915, -0.02228, -0.04043, -0.05451, -0.05819, -0.07817, -0.0643],
    "CD": [0.0003966, -0.0009226, -0.0005804, -0.0007638, 0.002034, -0.002226, -0.01134],
    "CY": [-0.0009001, -0.001226, -0.002592, -0.00379, -0.00634, -0.00685, -0.00762],
    "Cl": [0.0006997, -0.005324, -0.01105, -0.01636, -0.02073, -0.02415, -0.02148],
    "Cm": [-0.003443, 0.007222, 0.02097, 0.03042, 0.04148, 0.04597, 0.04416],
    "Cn": [0.0006089, 0.0004501, -0.0004075, -0.00148, -0.002736, -0.002309, -0.0006336],
}
CONDITION = FlightCondition(15000.0, 0.6)


def close(measured: float, expected: float) -> bool:
    """Within 5 %, or 0.002 absolute for small terms."""
    return abs(measured - expected) <= max(0.05 * abs(expected), 0.002)


@pytest.fixture(scope="module")
def fdm():
    return load_fdm()


def coefficients_at(fdm, alpha_deg: float, *, damaged: bool, beta_deg: float = 0.0):
    set_damage(fdm, trigger_time_s=-1.0 if damaged else None)
    for cmd in ("fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm",
                "fcs/pitch-trim-cmd-norm"):
        fdm[cmd] = 0.0
    set_condition(fdm, CONDITION, alpha_deg=alpha_deg)
    if beta_deg:
        fdm["ic/beta-deg"] = beta_deg
        fdm.run_ic()
    assert fdm["aero/alpha-deg"] == pytest.approx(alpha_deg, abs=1e-9)
    return aero_coefficients(fdm)


def test_nominal_mass_properties(fdm):
    set_damage(fdm, trigger_time_s=None)
    set_condition(fdm, CONDITION)
    assert fdm["inertia/weight-lbs"] == pytest.approx(218500.0, rel=1e-4)
    for axis, value in (("xx", 1.527e6), ("yy", 5.822e6), ("zz", 6.988e6)):
        assert fdm[f"inertia/i{axis}-slugs_ft2"] == pytest.approx(value, rel=1e-3)
    assert abs(fdm["inertia/ixz-slugs_ft2"]) == pytest.approx(0.343e6, rel=1e-3)
    # CG at 21.99 % MAC: 3.01 % of the chord ahead of the 25 % MAC reference point.
    cbar_in = fdm["metrics/cbarw-ft"] * 12.0
    assert 1100.0 - fdm["inertia/cg-x-in"] == pytest.approx(0.0301 * cbar_in, rel=1e-3)
    assert fdm["inertia/cg-y-in"] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("i", range(len(ALPHAS)), ids=[f"alpha{a}" for a in ALPHAS])
def test_nominal_coefficients_match_figures(fdm, i):
    c = coefficients_at(fdm, ALPHAS[i], damaged=False)
    for name in ("CL", "CD", "Cm"):
        assert close(getattr(c, name), FIG[name][i]), (name, getattr(c, name), FIG[name][i])
    for name in ("CY", "Cl", "Cn"):
        assert abs(getattr(c, name)) < 1e-9, name


@pytest.mark.parametrize("i", range(len(ALPHAS)), ids=[f"alpha{a}" for a in ALPHAS])
def test_damaged_coefficients_match_figures(fdm, i):
    c = coefficients_at(fdm, ALPHAS[i], damaged=True)
    for name in ("CL", "CD", "Cm"):
        expected = FIG[name][i] + DMG[name][i]
        assert close(getattr(c, name), expected), (name, getattr(c, name), expected)
    for name in ("CY", "Cl", "Cn"):
        assert close(getattr(c, name), DMG[name][i]), (name, getattr(c, name), DMG[name][i])


@pytest.mark.parametrize("damaged", [False, True])
def test_sideslip_derivatives(fdm, damaged):
    """At small sideslip the rolling and yawing moments follow the tables' slope from beta = 0.

    Nominal, it is the figures' Cl_beta and Cn_beta (the tables are odd in beta); damaged, the
    slope of case 4's increments from beta = 0 to 2 deg, which is not their central difference
    (the figures' dmg_dCl_beta, dmg_dCn_beta) since the increments are not odd in beta.
    """
    i = ALPHAS.index(4)
    base = coefficients_at(fdm, 4.0, damaged=damaged)
    side = coefficients_at(fdm, 4.0, damaged=damaged, beta_deg=1.0)
    beta = math.radians(1.0)
    # Case 4 increments at alpha 4 deg, beta 0 and 2 deg (database grid).
    extra = ({"Cl": (-0.01057941 + 0.01105315) / math.radians(2.0),
              "Cn": (-0.00032073 + 0.00040748) / math.radians(2.0)} if damaged
             else {"Cl": 0.0, "Cn": 0.0})
    assert close((side.Cl - base.Cl) / beta, FIG["Cl_beta"][i] + extra["Cl"])
    assert close((side.Cn - base.Cn) / beta, FIG["Cn_beta"][i] + extra["Cn"])


def run_to(fdm, t_end: float) -> None:
    while fdm.get_sim_time() < t_end - 1e-9:
        fdm.run()


@pytest.fixture(scope="module")
def damage_flight(fdm):
    """Trimmed at the design point, damage at t = 2 s, controls held; samples around it."""
    trim(fdm, CONDITION)
    set_damage(fdm, trigger_time_s=2.0)
    record = {}
    run_to(fdm, 1.95)
    record["before"] = {k: fdm[k] for k in ("inertia/weight-lbs", "inertia/cg-x-in",
                                            "inertia/cg-y-in", "inertia/cg-z-in",
                                            "inertia/ixx-slugs_ft2", "velocities/p-rad_sec")}
    run_to(fdm, 2.05)
    record["after"] = {k: fdm[k] for k in record["before"]}
    record["loss"] = fdm["damage/left-wingtip-loss"]
    p = []
    while fdm.get_sim_time() < 3.0 - 1e-9:
        fdm.run()
        p.append(fdm["velocities/p-rad_sec"])
    record["p"] = np.array(p)
    return record


def test_damage_changes_mass_properties(damage_flight):
    b, a = damage_flight["before"], damage_flight["after"]
    assert damage_flight["loss"] == 1.0
    assert b["inertia/weight-lbs"] - a["inertia/weight-lbs"] == pytest.approx(3065.0, rel=0.01)
    assert a["inertia/cg-y-in"] - b["inertia/cg-y-in"] == pytest.approx(11.4, rel=0.05)
    assert b["inertia/cg-x-in"] - a["inertia/cg-x-in"] > 2.0  # forward (x aft in the structure)
    assert b["inertia/cg-z-in"] - a["inertia/cg-z-in"] > 0.3  # down (z up in the structure)
    d_ixx = b["inertia/ixx-slugs_ft2"] - a["inertia/ixx-slugs_ft2"]
    assert d_ixx == pytest.approx(323000.0, rel=0.05)


def test_aircraft_rolls_left_within_one_second(damage_flight):
    assert abs(damage_flight["before"]["velocities/p-rad_sec"]) < 1e-3
    assert damage_flight["p"][-1] < -0.05
    assert np.all(damage_flight["p"][10:] < 0.0)
