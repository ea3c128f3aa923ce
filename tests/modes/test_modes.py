"""The modes (eigen-analysis and names), the MIL-F-8785C levels, and the modes of the aircraft's
damage cases: against textbook systems, python-control's ``damp`` and the tables' boundaries."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.modes import eigen, handling
from gtm_adaptive.modes.analysis import analyse, analyse_model, sweep
from gtm_adaptive.plant import FlightCondition
from gtm_adaptive.plant.linear_model import STATES, FullModel

NAMES = tuple(v[0] for v in STATES.values())
CONDITION = FlightCondition(15000.0, 0.6)


def _block(sigma: float, omega: float) -> np.ndarray:
    """A 2x2 block with eigenvalues sigma +- j omega."""
    return np.array([[sigma, omega], [-omega, sigma]])


def textbook(split=None) -> np.ndarray:
    """A decoupled aircraft with chosen modes, states in the model's order: short period in
    (alpha, q), phugoid in (Vt, theta), Dutch roll in (beta, r) (or, with ``split``, two real
    roots there), roll in p, spiral in phi, height in h, heading in psi."""
    A = np.zeros((10, 10))
    i = {n: NAMES.index(n) for n in NAMES}
    for (a, b), blk in ((("alpha_rad", "q_rad_s"), _block(-0.8, 1.7)),
                        (("vt_fps", "theta_rad"), _block(-0.003, 0.066))):
        A[np.ix_([i[a], i[b]], [i[a], i[b]])] = blk
    b, r = i["beta_rad"], i["r_rad_s"]
    if split is None:
        A[np.ix_([b, r], [b, r])] = _block(-0.18, 1.6)
    else:
        A[b, b], A[r, r] = split
        A[b, r] = 0.3  # a coupling that keeps the roots real
    A[i["p_rad_s"], i["p_rad_s"]] = -1.8
    A[i["phi_rad"], i["phi_rad"]] = -0.007
    A[i["altitude_ft"], i["altitude_ft"]] = -0.0014
    return A


def test_textbook_modes_are_named_with_their_frequency_and_damping():
    named, others = eigen.identify(eigen.modes_of(textbook(), NAMES))
    assert set(named) == set(eigen.NAMES)
    sp, ph, dr = named["short_period"], named["phugoid"], named["dutch_roll"]
    assert sp.wn_rad_s == pytest.approx(math.hypot(0.8, 1.7))
    assert sp.zeta == pytest.approx(0.8 / math.hypot(0.8, 1.7))
    assert ph.wn_rad_s == pytest.approx(math.hypot(0.003, 0.066))
    assert dr.zeta == pytest.approx(0.18 / math.hypot(0.18, 1.6))
    assert named["roll"].tau_s == pytest.approx(1 / 1.8)
    assert named["spiral"].t_half_s == pytest.approx(math.log(2) / 0.007)
    assert math.isnan(named["spiral"].t_double_s)
    assert all(n.clear and not n.split for n in named.values())
    # the height and heading modes are left unnamed, with their states
    assert [m.dominant()[0][0] for m in others] == ["altitude_ft", "psi_rad"]
    for m in eigen.modes_of(textbook(), NAMES):
        assert sum(m.participation.values()) == pytest.approx(1.0)
    ratings = handling.rate(named, "B")
    assert {r.level for r in ratings.values()} == {1}


def test_a_dutch_roll_split_into_a_divergence_is_found_and_rated_worse_than_level_3():
    named, _ = eigen.identify(eigen.modes_of(textbook(split=(0.76, -0.82)), NAMES))
    dr = named["dutch_roll"]
    assert dr.split and not dr.stable and math.isnan(dr.wn_rad_s)
    assert dr.t_double_s == pytest.approx(math.log(2) / 0.76)
    ratings = handling.rate(named, "B")
    assert ratings["dutch_roll_frequency"].level == handling.BEYOND
    assert ratings["dutch_roll_damping"].level == handling.BEYOND
    assert ratings["short_period_damping"].level == 1


@pytest.mark.parametrize(("zeta", "category", "level"), [
    (0.31, "B", 1), (0.29, "B", 2), (0.19, "B", 3), (0.14, "B", 4), (2.1, "B", 3),
    (0.34, "C", 2), (0.36, "C", 1), (1.4, "C", 2), (0.24, "C", 3)])
def test_short_period_damping_levels_of_table_iv(zeta, category, level):
    assert handling.short_period_level(zeta, category) == level


def test_lateral_levels_of_tables_vi_viii_ix():
    # Table VI: zeta_d omega_nd >= 0.15 for Level 1 in Category B, 0.10 in Category C
    assert handling.dutch_roll_damping_level(0.09, 1.6, "B") == 2  # 0.144 rad/s
    assert handling.dutch_roll_damping_level(0.09, 1.6, "C") == 1
    assert handling.dutch_roll_damping_level(0.01, 1.6, "B") == 3
    assert handling.dutch_roll_damping_level(-0.01, 1.6, "B") == handling.BEYOND
    assert handling.dutch_roll_frequency_level(0.39, "B") == handling.BEYOND
    # §3.3.1.1: omega_nd^2 |phi/beta| = 45 raises the Level 1 zeta_d omega_nd by 0.35
    assert handling.dutch_roll_damping_minimum(1, "B", 3.0, 5.0) == pytest.approx(0.5 / 3.0)
    # Table IX, Class III: 1.4 / 3.0 / 10 s
    assert [handling.roll_level(t, "B") for t in (1.3, 2.9, 9.0, 11.0)] == [1, 2, 3, 4]
    # Table VIII: 20 / 8 / 4 s in Category B, 12 / 8 / 4 s in C; a stable spiral meets it
    assert [handling.spiral_level(t, "B") for t in (25.0, 15.0, 5.0, 3.0)] == [1, 2, 3, 4]
    assert handling.spiral_level(15.0, "C") == 1 and handling.spiral_level(math.nan, "B") == 1
    # §3.2.1.2
    assert [handling.phugoid_level(z, math.nan) for z in (0.05, 0.02)] == [1, 2]
    assert handling.phugoid_level(-0.01, 60.0) == 3
    assert handling.phugoid_level(-0.1, 30.0) == handling.BEYOND


def test_the_scenario_names_the_flight_phases_the_levels_know():
    from gtm_adaptive.scenario.tables import Trim

    key = next(k for k in Trim.__table__.keys if k.name == "flight_phase")
    assert tuple(key.allowed) == tuple(handling.FLIGHT_PHASES)
    assert handling.category_of("cruise") == "B" and handling.category_of("approach") == "C"


@pytest.fixture(scope="module")
def cases():
    return {c: analyse(CONDITION, c) for c in ("undamaged", "rudder", "vertical_tail",
                                              "left_wingtip")}


def test_eigenvalues_agree_with_python_controls_damp(cases):
    import control

    for name, r in cases.items():
        wn, zeta, poles = control.damp(r.model.to_statespace(), doprint=False)
        for m in r.modes:
            k = int(np.argmin(np.abs(poles - m.eigenvalue)))
            assert abs(poles[k] - m.eigenvalue) < 1e-9 * max(1.0, abs(m.eigenvalue)), name
            if m.wn_rad_s > 1e-6:
                assert wn[k] == pytest.approx(m.wn_rad_s, rel=1e-9)
                assert zeta[k] == pytest.approx(m.zeta, rel=1e-9, abs=1e-12)
        assert len(r.modes) == sum(1 for p in poles if p.imag >= -1e-7)


def test_the_damage_cases_modes_at_the_paper_condition(cases):
    und, rud, vt, wt = (cases[c] for c in ("undamaged", "rudder", "vertical_tail",
                                          "left_wingtip"))
    assert {r.level for r in und.ratings.values()} == {1}
    assert all(n.clear for n in und.named.values())
    # the finless aircraft: N_beta < 0, its Dutch roll two real roots, one divergent
    assert und.derivatives["N_beta"] > 0 > vt.derivatives["N_beta"]
    dr = vt.named["dutch_roll"]
    assert dr.split and not dr.stable and dr.t_double_s < 2.0
    assert vt.ratings["dutch_roll_damping"].level == handling.BEYOND
    # without the rudder the yaw damping, and the Dutch roll's damping, fall
    assert rud.named["dutch_roll"].zeta < und.named["dutch_roll"].zeta
    assert rud.derivatives["N_r"] > und.derivatives["N_r"]
    # the wing tip couples the spiral with the height and heading: shown by its states
    assert wt.named["spiral"].coupled
    assert wt.coupling["decoupled_shift"]["spiral"] > 0.1
    assert wt.as_dict()["modes"]["spiral"]["coupled"] is True


def test_a_sweep_keeps_the_conditions_that_trim_and_says_why_the_others_do_not():
    out = sweep([FlightCondition(35000.0, 0.4), CONDITION], ["undamaged"])
    assert not out[0].ok and "cannot trim" in out[0].error and "35,000 ft" in out[0].error
    assert out[1].ok and out[1].named["short_period"].zeta > 0.3
    assert out[0].as_dict()["error"] == out[0].error


def test_analyse_model_takes_any_full_model():
    A = textbook()
    m = FullModel(A=A, B=np.zeros((10, 4)), C=np.eye(10), D=np.zeros((10, 4)),
                  x0=np.zeros(10), u0=np.zeros(4), states=NAMES,
                  inputs=("throttle_norm", "aileron_rad", "elevator_rad", "rudder_rad"),
                  outputs=NAMES, state_units=("",) * 10, input_units=("",) * 4,
                  output_units=("",) * 10)
    r = analyse_model(m, condition=CONDITION, flight_phase="approach")
    assert r.category == "C" and r.coupling["cross_share"]["largest"] == 0.0
    assert r.measure()["levels"]["short_period_damping"] == 1
