"""The margins library: one axis' loop from designs, gains and scenarios; the allowed ranges."""

from __future__ import annotations

import itertools
import math

import pytest

from gtm_adaptive import blsa, margins


def test_axis_gains_precedence():
    default = margins.axis_gains("q")
    assert (default.kp, default.ki) == pytest.approx(blsa.pi_gains(2.5))
    assert (default.omega_n, default.zeta, default.q) == (2.5, margins.DEFAULT_ZETA, 1.0)
    roll = margins.axis_gains("p", zeta=0.9)
    assert (roll.kp, roll.ki) == pytest.approx(blsa.pi_gains(3.5, 0.9))
    given = margins.axis_gains("q", omega_n=3.0, kp=4.0)
    assert given.kp == 4.0 and given.ki == pytest.approx(9.0) and given.omega_n is None
    weighted = margins.axis_gains("q", omega_n=3.0, kp=4.0, q=2.0)
    p12 = 2.0 / (2 * 9.0)  # P12 = q / (2 k_i), P22 = (P12 + q / 2) / k_p
    assert (weighted.p12, weighted.p22) == pytest.approx((p12, (p12 + 1.0) / 4.0))


def test_scenario_gains_unless_a_design_is_given():
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    sc = load_scenario(default_scenario_path(), ["controller.pi_omega_n_rad_s=[3.5, 4.0, 2.0]",
                                                 "tuner.target_pm_deg=50"])
    g = margins.scenario_axis_gains(sc, "q", "x.toml")
    assert (g.kp, g.ki) == pytest.approx(blsa.pi_gains(4.0))
    assert (g.target_pm_deg, g.scenario, g.scenario_gamma) == (50.0, "x.toml", 1000.0)
    assert g.omega_n is None
    designed = margins.axis_gains("q", scenario=sc, omega_n=2.5)
    assert (designed.kp, designed.ki) == pytest.approx(blsa.pi_gains(2.5))
    assert designed.target_pm_deg == 50.0


def test_table_is_blsas_and_the_target_is_solved():
    g = margins.axis_gains("q")
    rows = margins.table(g, [50.0, 700.0], alpha0=0.36)
    assert rows == blsa.margins_table(*g.gains, [50.0, 700.0], alpha0=0.36)
    t = margins.target_margins(g)
    assert t.pm_deg == pytest.approx(45.0) and t.gamma_alpha0 == pytest.approx(57.4, abs=0.05)
    assert margins.reachable_limit(g).pm_deg == pytest.approx(65.53, abs=0.01)


@pytest.mark.parametrize("name, value", [
    ("alpha0", 1e300), ("alpha0", 0.0), ("gamma", 1e300), ("gamma", -1.0),
    ("gamma_alpha0", 1e300), ("kp", 1e300), ("ki", 1e-300), ("q", 1e300), ("omega_n", 1e300),
    ("zeta", 0.0), ("target_pm_deg", 1e-300), ("alpha0", math.nan), ("kp", math.inf),
])
def test_values_outside_the_ranges_are_refused(name, value):
    with pytest.raises(margins.MarginsError, match=r"^--flag: .*(is out of range|got nan); allowed: .* <= x <"):
        margins.check(name, value, "--flag")


def test_the_analysis_is_finite_at_every_corner_of_the_ranges():
    """What the ranges promise: no allowed input overflows (an unreachable target is refused
    by name, which is a result, not an overflow)."""
    R = margins.RANGES
    corners = [(R[k].lo, R[k].hi) for k in ("kp", "ki", "q", "alpha0")]
    for kp, ki, q, alpha0 in itertools.product(*corners):
        g = margins.axis_gains("q", kp=kp, ki=ki, q=q)
        for gamma in (0.0, R["gamma"].hi):
            for row in (*margins.table(g, [gamma], alpha0),
                        *margins.table(g, [min(gamma, R["gamma_alpha0"].hi)])):
                assert all(math.isfinite(row[k]) for k in ("pm_deg", "tdm_s", "wg_rad_s"))
        assert math.isfinite(margins.reachable_limit(g).pm_deg)


def test_the_ranges_are_the_scenarios():
    """A gain the scenario refuses is refused here too, with the same bounds."""
    from gtm_adaptive.errors import ScenarioError
    from gtm_adaptive.scenario import default_scenario_path, load_scenario, schema

    keys = {k.name: k for k in schema()["controller"]}
    for name, key in (("kp", "kp"), ("ki", "ki"), ("q", "lyapunov_q"),
                      ("omega_n", "pi_omega_n_rad_s"), ("zeta", "pi_zeta")):
        r = margins.RANGES[name]
        assert (r.lo, r.hi) == (keys[key].lo, keys[key].hi) and f"controller.{key}" in r.doc
    with pytest.raises(ScenarioError, match=r"0\.01 <= x <= 100"):
        load_scenario(default_scenario_path(), ["controller.kp=[150.0, 150.0, 150.0]"])
    with pytest.raises(margins.MarginsError, match=r"0\.01 <= x <= 100 \(1/s\)"):
        margins.axis_gains("q", kp=150.0)
