"""The aircraft's static and rate aerodynamics against the GTM database, nominal and every case.

The reference is the database file the aircraft is built from
(``aircraft/gtm/data/gtm-aero-tables.json``). Coefficients are measured from JSBSim's forces and
moments (:func:`gtm_adaptive.plant.aero_coefficients`, body axes about 25 % MAC): the aircraft is
placed at each grid point by initial conditions (no rates, surfaces at zero, stabilizer 0) and
``run_ic`` evaluates it once.
"""

from __future__ import annotations

import importlib.util
import json
import math

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from gtm_adaptive.paths import aircraft_dir
from gtm_adaptive.plant import FlightCondition, aero_coefficients, load_fdm, set_condition

DB = json.loads((aircraft_dir() / "gtm" / "data" / "gtm-aero-tables.json").read_text())
COEFFICIENTS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
CASES = sorted(c["case"] for c in DB["damage_cases"])
CONDITION = FlightCondition(15000.0, 0.6)
#: The figures' nominal rate derivatives (over alpha 0..12 deg, held beyond), which the cases scale.
FIG_ALPHA = [0, 2, 4, 6, 8, 10, 12]
FIG_RATE = {
    "CL_qhat": [22.3, 23.62, 24.96, 33.59, 42.32, 48.85, 49.71],
    "Cm_qhat": [-44.89, -43.26, -41.63, -40.03, -38.43, -34.5, -32.11],
    "Cl_phat": [-0.3609, -0.3623, -0.3637, -0.327, -0.2902, -0.119, 0.01696],
    "Cn_phat": [-0.002291, -0.03073, -0.05916, -0.074, -0.08884, 0.0618, 0.07336],
    "Cl_rhat": [0.07169, 0.09784, 0.124, 0.1594, 0.1948, 0.3193, 0.3549],
    "Cn_rhat": [-0.3088, -0.3141, -0.3193, -0.3262, -0.3331, -0.3218, -0.377],
    "CY_rhat": [0.809, 0.8239, 0.8388, 0.8466, 0.8543, 0.8939, 0.9172],
}


def close(measured: float, expected: float) -> bool:
    """Within 5 %, or 1e-4 absolute (the tables' last digit) for small terms."""
    return abs(measured - expected) <= max(0.05 * abs(expected), 1e-4)


def nominal_at(alpha_deg: float, beta_deg: float) -> dict[str, float]:
    """The database's nominal coefficients, interpolated linearly as the release does."""
    g = DB["nominal_grid"]
    return {k: float(RegularGridInterpolator((g["alpha_deg"], g["beta_deg"]),
                                             np.array(DB["nominal"][k]))([alpha_deg, beta_deg])[0])
            for k in COEFFICIENTS}


@pytest.fixture(scope="module")
def fdm():
    fdm = load_fdm()
    set_condition(fdm, CONDITION)
    return fdm


def arm(fdm, case: int | None, severity: float = 1.0) -> None:
    fdm["damage/case-cmd"] = float(case or 0)
    fdm["damage/severity-cmd"] = severity
    fdm["damage/trigger-time-s"] = -1.0 if case else 1.0e9


def coefficients(fdm, alpha_deg: float, beta_deg: float = 0.0, **rates_rad_s: float):
    fdm["ic/alpha-deg"] = alpha_deg
    fdm["ic/beta-deg"] = beta_deg
    for axis in "pqr":
        fdm[f"ic/{axis}-rad_sec"] = rates_rad_s.get(axis, 0.0)
    fdm.run_ic()
    assert fdm["aero/alpha-deg"] == pytest.approx(alpha_deg, abs=1e-9)
    assert fdm["aero/beta-deg"] == pytest.approx(beta_deg, abs=1e-9)
    return aero_coefficients(fdm)


def test_nominal_coefficients_are_the_tables_at_every_grid_point(fdm):
    arm(fdm, None)
    g = DB["nominal_grid"]
    bad = []
    for i, a in enumerate(g["alpha_deg"]):
        for j, b in enumerate(g["beta_deg"]):
            c = coefficients(fdm, a, b)
            bad += [(a, b, k, getattr(c, k), DB["nominal"][k][i][j]) for k in COEFFICIENTS
                    if not close(getattr(c, k), DB["nominal"][k][i][j])]
    assert not bad, bad[:10]


def test_drag_changes_with_sideslip_as_the_tables_do(fdm):
    """At alpha 9 deg, beta 4 deg the drag is 4.8 % above its beta = 0 value (tables)."""
    arm(fdm, None)
    c0, c4 = coefficients(fdm, 9.0, 0.0), coefficients(fdm, 9.0, 4.0)
    assert c4.CD / c0.CD == pytest.approx(1.0479, abs=0.002)
    assert c4.Cm - c0.Cm == pytest.approx(nominal_at(9, 4)["Cm"] - nominal_at(9, 0)["Cm"],
                                          abs=1e-6)


@pytest.mark.parametrize("case", CASES)
def test_every_case_adds_its_increments_at_its_grid_points(fdm, case):
    data = next(c for c in DB["damage_cases"] if c["case"] == case)
    arm(fdm, case)
    g = DB["damage_grid"]
    bad = []
    for i, a in enumerate(g["alpha_deg"]):
        for j, b in enumerate(g["beta_deg"]):
            c = coefficients(fdm, a, b)
            nominal = nominal_at(a, b)
            for k in COEFFICIENTS:
                expected = nominal[k] + data["static_increment"][k][i][j]
                if not close(getattr(c, k), expected):
                    bad.append((a, b, k, getattr(c, k), expected))
    assert fdm["damage/state"] == 1.0
    assert not bad, bad[:10]


def test_severity_scales_the_static_increments(fdm):
    data = next(c for c in DB["damage_cases"] if c["case"] == 6)
    g = DB["damage_grid"]
    i, j = g["alpha_deg"].index(4.0), g["beta_deg"].index(4.0)
    arm(fdm, 6, severity=0.4)
    c = coefficients(fdm, 4.0, 4.0)
    for k in COEFFICIENTS:
        expected = nominal_at(4, 4)[k] + 0.4 * data["static_increment"][k][i][j]
        assert getattr(c, k) == pytest.approx(expected, abs=1e-9), k


def _nominal_rate_derivative(key: str, alpha_deg: float) -> float:
    s, c = math.sin(math.radians(alpha_deg)), math.cos(math.radians(alpha_deg))
    if key == "CX_qhat":  # lift due to pitch rate, in body axes
        return float(np.interp(alpha_deg, FIG_ALPHA, FIG_RATE["CL_qhat"])) * s
    if key == "CZ_qhat":
        return -float(np.interp(alpha_deg, FIG_ALPHA, FIG_RATE["CL_qhat"])) * c
    if key == "Cl_qhat":  # not in the nominal aircraft
        return 0.0
    return float(np.interp(alpha_deg, FIG_ALPHA, FIG_RATE[key]))


def _rate_derivative(fdm, key: str, alpha_deg: float) -> float:
    coef, rate = key.split("_")
    axis = rate[0]
    base = getattr(coefficients(fdm, alpha_deg), coef)
    moved = coefficients(fdm, alpha_deg, **{axis: 0.02})
    hat = fdm[f"velocities/{axis}-aero-rad_sec"] * fdm["aero/ci2vel" if axis == "q"
                                                       else "aero/bi2vel"]
    return (getattr(moved, coef) - base) / hat


@pytest.mark.parametrize("case", CASES)
def test_every_case_scales_and_adds_its_rate_derivatives(fdm, case):
    data = next(c for c in DB["damage_cases"] if c["case"] == case)
    keys = sorted(set(data["rate_damping_scale"]) | set(data["rate_derivative_increment"]))
    assert keys
    arm(fdm, case)
    for key in keys:
        for i, a in enumerate(DB["rate_grid"]["alpha_deg"]):
            expected = (_nominal_rate_derivative(key, a)
                        * data["rate_damping_scale"].get(key, [1.0] * 11)[i]
                        + data["rate_derivative_increment"].get(key, [0.0] * 11)[i])
            assert close(_rate_derivative(fdm, key, a), expected), (key, a)
    arm(fdm, None)  # and the undamaged aircraft has the nominal ones
    for key in keys:
        assert close(_rate_derivative(fdm, key, 8.0), _nominal_rate_derivative(key, 8.0)), key


def test_beyond_the_tables_the_lift_curve_bends_over(fdm):
    arm(fdm, None)
    cl = {a: coefficients(fdm, a).CL for a in (0, 10, 12, 14, 16, 18, 20, 25, 30)}
    assert cl[14] - cl[12] < 0.5 * (cl[10] - cl[0]) / 5  # flatter than the linear range
    assert max(cl.values()) < 1.0 and max(cl, key=cl.get) in (16, 18)
    assert cl[20] < cl[16] - 0.03 and cl[30] < cl[25] < cl[20]
    cd = [coefficients(fdm, a).CD for a in (16, 20, 25, 30)]
    assert all(np.diff(cd) > 0) and cd[-1] > 0.4
    cm = [coefficients(fdm, a).Cm for a in (16, 20, 30)]
    assert cm[0] > cm[1] > cm[2]  # still statically stable
    # The sideslip shape of the last row is kept: the drag still rises with beta.
    assert coefficients(fdm, 20.0, 8.0).CD > coefficients(fdm, 20.0, 0.0).CD


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, aircraft_dir().parent / "tools"
                                                  / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_case4_beta0_slice_is_the_figures_damage_curves():
    """The tables' case 4 at beta = 0 is what the aircraft flew before (the figures' dmg_*)."""
    lines = _tool("gtm_aero_tables").case4_against_figures(DB)
    worst = float(lines[-1].split(":")[1])
    assert worst < 1e-5


def test_the_generated_tables_are_those_of_the_data():
    tool = _tool("gtm_aero_tables")
    text = tool.GTM_XML.read_text()
    assert tool.render(text, DB) == text, "run python tools/gtm_aero_tables.py"
