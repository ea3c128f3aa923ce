"""Bounded linear stability analysis: the ideal and off-nominal open loops and their margins."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from scipy.linalg import solve_continuous_lyapunov

from gtm_adaptive import blsa
from gtm_adaptive.cli import exit_code


@pytest.fixture(scope="module")
def pitch():
    """The paper's pitch-axis gains (blsa-notes): w_n = 2.5 rad/s, zeta = 1/sqrt(2), Q = I."""
    kp, ki = blsa.pi_gains(2.5)
    p = blsa.lyapunov_p(kp, ki, 1.0)
    return kp, ki, float(p[0, 1]), float(p[1, 1])


def test_pi_gains():
    kp, ki = blsa.pi_gains(2.5, 0.5)
    assert kp == pytest.approx(2.5)
    assert ki == pytest.approx(6.25)
    with pytest.raises(blsa.BLSAError, match="omega_n"):
        blsa.pi_gains(-1.0)


@pytest.mark.parametrize("kp, ki, q", [
    (3.5355, 6.25, 1.0), (1.0, 0.3, 2.0), (7.0, 40.0, 0.1),
    (2.0, 3.0, [[2.0, 0.3], [0.3, 0.5]]),
])
def test_lyapunov_p_solves_the_equation(kp, ki, q):
    p = blsa.lyapunov_p(kp, ki, q)
    a_c = np.array([[0.0, 1.0], [-ki, -kp]])
    qm = np.eye(2) * q if np.ndim(q) == 0 else np.asarray(q)
    np.testing.assert_allclose(p @ a_c + a_c.T @ p, -qm, atol=1e-12)
    np.testing.assert_allclose(p, solve_continuous_lyapunov(a_c.T, -qm), rtol=1e-10)
    assert np.all(np.linalg.eigvalsh(p) > 0)


def test_lyapunov_p_pitch_values(pitch):
    kp, ki, _, _ = pitch
    np.testing.assert_allclose(blsa.lyapunov_p(kp, ki), [[1.30815, 0.08], [0.08, 0.16405]],
                               atol=1e-5)


@pytest.mark.parametrize("q", [0.0, -1.0, [[1.0, 2.0], [2.0, 1.0]], [[1.0, 0.0], [0.5, 1.0]],
                               [1.0, 2.0, 3.0]])
def test_lyapunov_p_refuses_bad_q(q):
    with pytest.raises(blsa.BLSAError, match="Q"):
        blsa.lyapunov_p(3.0, 6.0, q)


def test_largest_reachable_margin(pitch):
    m = blsa.max_phase_margin(*pitch)
    assert m.pm_deg == pytest.approx(65.53, abs=0.1)
    assert m.wg_rad_s == pytest.approx(3.884, abs=0.005)
    assert m.gamma_alpha0 == 0.0
    # the limit is the margin of (k_p s + k_i) / s^2
    kp, ki, _, _ = pitch
    _gm, pm, _sm, _wpc, wgc, _ = control.stability_margins(control.tf([kp, ki], [1, 0, 0]))
    assert m.pm_deg == pytest.approx(pm, abs=1e-6)
    assert m.wg_rad_s == pytest.approx(wgc, rel=1e-8)


@pytest.mark.parametrize("target, g, tdm, g_tol, tdm_tol", [
    (45.0, 57.4, 0.167, 0.5, 0.005),
    (21.5, 374.0, 0.044, 3.0, 0.003),
])
def test_solve_gamma_alpha0_paper_points(pitch, target, g, tdm, g_tol, tdm_tol):
    m = blsa.solve_gamma_alpha0(target, *pitch)
    assert m.pm_deg == pytest.approx(target, abs=1e-9)
    assert m.gamma_alpha0 == pytest.approx(g, abs=g_tol)
    assert m.tdm_s == pytest.approx(tdm, abs=tdm_tol)
    assert m.tdm_s == pytest.approx(math.radians(m.pm_deg) / m.wg_rad_s)


def test_solution_is_an_intersection_of_eqs_31_and_32(pitch):
    for target in (10.0, 30.0, 45.0, 60.0, 65.0):
        m = blsa.solve_gamma_alpha0(target, *pitch)
        on_phase = blsa.gamma_alpha0_on_phase_curve(target, m.wg_rad_s, *pitch)
        on_gain = blsa.gamma_alpha0_on_unit_gain_curve(m.wg_rad_s, *pitch)
        assert float(on_phase) == pytest.approx(m.gamma_alpha0, rel=1e-7, abs=1e-9)
        assert float(on_gain) == pytest.approx(m.gamma_alpha0, rel=1e-7, abs=1e-7)


def test_tdm_is_the_delay_that_puts_the_loop_on_minus_one(pitch):
    kp, ki, p12, p22 = pitch
    for g in (0.0, 57.4, 374.0, 3000.0):
        m = blsa.ideal_margins(kp, ki, g, p12, p22)
        s = 1j * m.wg_rad_s
        loop = (kp * s**2 + (ki + g * p22) * s + g * p12) / s**3
        assert loop * np.exp(-s * m.tdm_s) == pytest.approx(-1.0, abs=1e-9)


def test_round_trip_over_targets(pitch):
    limit = blsa.max_phase_margin(*pitch).pm_deg
    for target in np.linspace(0.5, limit, 40):
        m = blsa.solve_gamma_alpha0(float(target), *pitch)
        again = blsa.ideal_margins(pitch[0], pitch[1], m.gamma_alpha0, pitch[2], pitch[3])
        assert again.pm_deg == pytest.approx(target, abs=1e-7)
        assert again.wg_rad_s == pytest.approx(m.wg_rad_s, rel=1e-9)


def test_analysis_agrees_with_python_control_over_a_grid():
    worst = 0.0
    for omega_n in (0.5, 1.0, 2.5, 6.0):
        for zeta in (0.4, 1 / math.sqrt(2), 1.5):
            for q in (0.2, 1.0, 5.0):
                kp, ki = blsa.pi_gains(omega_n, zeta)
                p = blsa.lyapunov_p(kp, ki, q)
                for g in (0.0, 1e-3, 0.5, 5.0, 57.4, 374.0, 2e3, 3e4):
                    analytic, numerical = blsa.crosscheck_with_control(kp, ki, g, p[0, 1],
                                                                       p[1, 1])
                    worst = max(worst, abs(analytic.pm_deg - numerical.pm_deg))
                    assert analytic.wg_rad_s == pytest.approx(numerical.wg_rad_s, rel=1e-6)
                    assert analytic.tdm_s == pytest.approx(numerical.tdm_s, rel=1e-6)
    assert worst < 0.1


def test_phase_margin_decreases_strictly_with_gamma_alpha0():
    gs = np.concatenate([[0.0], np.logspace(-4, 6, 400)])
    for omega_n, zeta in ((2.5, 1 / math.sqrt(2)), (1.0, 0.5), (5.0, 1.2)):
        kp, ki = blsa.pi_gains(omega_n, zeta)
        p = blsa.lyapunov_p(kp, ki)
        assert blsa.single_crossover(kp, ki, p[0, 1], p[1, 1])
        pm = np.array([blsa.ideal_margins(kp, ki, g, p[0, 1], p[1, 1]).pm_deg for g in gs])
        assert np.all(np.diff(pm) < 0)
        assert pm[0] == pytest.approx(blsa.max_phase_margin(kp, ki, p[0, 1], p[1, 1]).pm_deg)
        assert pm[-1] < 0.1 * pm[0]


def test_unreachable_target_names_the_limit(pitch):
    with pytest.raises(blsa.UnreachableMarginError) as err:
        blsa.solve_gamma_alpha0(70.0, *pitch)
    text = str(err.value)
    assert "65.5" in text and "70" in text and "k_p" in text
    assert isinstance(err.value, blsa.BLSAError) and exit_code(err.value) == 2


@pytest.mark.parametrize("target", [0.0, -5.0, float("nan"), "abc"])
def test_non_positive_target_is_refused(pitch, target):
    with pytest.raises(blsa.UnreachableMarginError, match="65.53"):
        blsa.solve_gamma_alpha0(target, *pitch)


def test_target_at_the_limit_gives_zero_gain(pitch):
    limit = blsa.max_phase_margin(*pitch)
    m = blsa.solve_gamma_alpha0(limit.pm_deg, *pitch)
    assert m.gamma_alpha0 == pytest.approx(0.0, abs=1e-9)
    near = blsa.solve_gamma_alpha0(limit.pm_deg - 0.01, *pitch)
    assert 0.0 < near.gamma_alpha0 < 1.0


@pytest.mark.parametrize("args, name", [
    ((-1.0, 6.25, 1.0, 0.08, 0.16), "kp"),
    ((3.5, 0.0, 1.0, 0.08, 0.16), "ki"),
    ((3.5, 6.25, -1.0, 0.08, 0.16), "gamma_alpha0"),
    ((3.5, 6.25, float("inf"), 0.08, 0.16), "gamma_alpha0"),
    ((3.5, 6.25, 1.0, 0.0, 0.16), "P12"),
    ((3.5, 6.25, 1.0, 0.08, float("nan")), "P22"),
])
def test_ideal_margins_refuses_bad_input(args, name):
    with pytest.raises(blsa.BLSAError, match=name):
        blsa.ideal_margins(*args)


def test_ideal_open_loop_is_eq_30(pitch):
    kp, ki, p12, p22 = pitch
    tf = blsa.ideal_open_loop(kp, ki, 57.4, p12, p22)
    for w in (0.3, 2.0, 11.0):
        s = 1j * w
        expected = (kp * s**2 + (ki + 57.4 * p22) * s + 57.4 * p12) / s**3
        assert complex(tf(s)) == pytest.approx(expected, rel=1e-12)
    tf0 = blsa.ideal_open_loop(kp, ki, 0.0, p12, p22)
    assert complex(tf0(2j)) == pytest.approx((kp * 2j + ki) / (2j) ** 2, rel=1e-12)


def test_margins_table_rows(pitch):
    rows = blsa.margins_table(*pitch, [10.0, 100.0, 1000.0], alpha0=0.37)
    assert [r["gamma"] for r in rows] == [10.0, 100.0, 1000.0]
    for r in rows:
        m = blsa.ideal_margins(pitch[0], pitch[1], r["gamma"] * 0.37, pitch[2], pitch[3])
        assert r["gamma_alpha0"] == pytest.approx(r["gamma"] * 0.37)
        assert (r["pm_deg"], r["tdm_s"], r["wg_rad_s"]) == (m.pm_deg, m.tdm_s, m.wg_rad_s)
    # fixed Gamma = 1000 at alpha0 = 0.37 is the paper's low-margin case (about 21.5 deg)
    assert rows[-1]["pm_deg"] == pytest.approx(21.5, abs=0.5)
    raw = blsa.margins_table(*pitch, [0.0, 57.4])
    assert "gamma" not in raw[0]
    assert raw[0]["pm_deg"] == pytest.approx(blsa.max_phase_margin(*pitch).pm_deg)
    with pytest.raises(blsa.BLSAError, match="alpha0"):
        blsa.margins_table(*pitch, [1.0], alpha0=0.0)


# ---------------------------------------------------------------------------- off-nominal


@pytest.mark.parametrize("g", [0.0, 20.0, 57.4, 374.0])
@pytest.mark.parametrize("a, b", [(-1.2, -5.0), (0.4, 3.0)])
def test_offnominal_equals_ideal_for_the_nominal_plant(pitch, g, a, b):
    kp, ki, p12, p22 = pitch
    off = blsa.offnominal_margins(kp, ki, g, p12, p22, a, b, a, b)
    ideal = blsa.ideal_margins(kp, ki, g, p12, p22)
    assert off.pm_deg == pytest.approx(ideal.pm_deg, abs=1e-6)
    assert off.wg_rad_s == pytest.approx(ideal.wg_rad_s, rel=1e-8)
    assert off.tdm_s == pytest.approx(ideal.tdm_s, rel=1e-7)


def test_offnominal_differs_for_a_damaged_plant(pitch):
    kp, ki, p12, p22 = pitch
    ideal = blsa.ideal_margins(kp, ki, 57.4, p12, p22)
    less_damping = blsa.offnominal_margins(kp, ki, 57.4, p12, p22, -0.3, -4.0, -1.2, -5.0)
    less_power = blsa.offnominal_margins(kp, ki, 57.4, p12, p22, -1.2, -3.0, -1.2, -5.0)
    assert abs(less_damping.pm_deg - ideal.pm_deg) > 0.5
    assert abs(less_power.pm_deg - ideal.pm_deg) > 0.5
    assert less_power.wg_rad_s < ideal.wg_rad_s  # less control power, lower crossover


def test_offnominal_loop_matches_the_block_diagram(pitch):
    """Eq 29 against the loop built from its blocks: plant, inversion, PI and the BLSA bound."""
    kp, ki, p12, p22 = pitch
    g, a, b, a_nom, b_nom = 57.4, -0.4, -3.1, -1.2, -5.0
    s = control.tf("s")
    c = kp + ki / s + g * (p22 * s + p12) / s**2        # u_e - u_ad per unit w_e
    plant = b / (s - a)                                  # delta -> w
    inner = control.feedback(plant, a_nom / b_nom)       # delta = (w'_d - a* w) / b*
    blocks = c * (1.0 / b_nom) * inner
    eq29 = blsa.offnominal_open_loop(kp, ki, g, p12, p22, a, b, a_nom, b_nom)
    for w in (0.1, 1.0, 4.7, 30.0):
        assert complex(eq29(1j * w)) == pytest.approx(complex(blocks(1j * w)), rel=1e-9)


def test_offnominal_refuses_zero_nominal_control_power(pitch):
    with pytest.raises(blsa.BLSAError, match="b_nom"):
        blsa.offnominal_open_loop(*pitch[:2], 1.0, *pitch[2:], -1.0, -5.0, -1.0, 0.0)


@pytest.mark.parametrize("leak", [1e-3, 1.0, 1e3, 3e4, 1e5, 1e6, 1e7])
@pytest.mark.parametrize("g", [0.0, 1.0, 370.0, 1e4, 1e6])
def test_the_leaky_loop_margins_hold_at_large_leakages(leak, g):
    """sigma = 10 at Gamma = 1e5 is a leakage of 1e6 1/s: the closed form must not lose the
    crossover to cancellation there (python-control's margins of the same loop)."""
    import control

    kp, ki = blsa.pi_gains(2.5)
    p = blsa.lyapunov_p(kp, ki)
    p12, p22 = p[0, 1], p[1, 1]
    m = blsa.loop_margins(kp, ki, g, p12, p22, leak)
    _gm, pm, _sm, _wpc, wgc, _wms = control.stability_margins(
        blsa.loop_open_loop(kp, ki, g, p12, p22, leak))
    assert m.pm_deg == pytest.approx(float(pm), abs=1e-5)
    assert m.wg_rad_s == pytest.approx(float(wgc), rel=1e-6)
