"""The BLSA margins of each adaptive law (its linear equivalent, or L1's loop L0), against
python-control and the figures of the laws' notes, and the tuner's gain for a target."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from gtm_adaptive import blsa
from gtm_adaptive.fcc.laws import axis_analysis, law_module, law_names
from gtm_adaptive.fcc.laws.ocm import ocm_constant
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.tuner import MetricsTuner

KP, KI = blsa.pi_gains(2.5)
LOOPS = LoopConstants.from_gains([KP] * 3, [KI] * 3)
P12, P22 = LOOPS.q.p12, LOOPS.q.p22
DT = 1 / 120


def law(name, **settings):
    return law_module(name).LAW(7, LOOPS, [1000.0] * 3, DT, math.inf, settings)


def control_margins(tf):
    _gm, pm, _sm, _wpc, wgc, _wms = control.stability_margins(tf)
    return float(pm), float(wgc)


def test_the_ocm_constant_is_negative_and_matches_its_definition():
    a_c = np.array([[0.0, 1.0], [-KI, -KP]])
    b = np.array([0.0, 1.0])
    p = blsa.lyapunov_p(KP, KI)
    c = b @ p @ np.linalg.solve(a_c, b)
    assert ocm_constant(LOOPS.q) == pytest.approx(c, rel=1e-12)
    assert c == pytest.approx(-0.0128, rel=1e-9)   # -q / (2 k_i^2), the notes' figure


@pytest.mark.parametrize("name, settings, leak", [
    ("mrac", {}, lambda g, a0: 0.0),
    ("projection", {}, lambda g, a0: 0.0),
    ("sigma", {"sigma": 0.01}, lambda g, a0: 0.01 * g),
    ("ocm", {"nu": 0.3}, lambda g, a0: 0.3 * g * a0 * 0.0128),
])
def test_linear_equivalent_leakage(name, settings, leak):
    lw = law(name, **settings)
    for gamma, a0 in ((57.4 / 0.37, 0.37), (1000.0, 0.36), (20.0, 1.3)):
        le = lw.linear_equivalent(1, gamma, a0)
        assert le.gamma_alpha0 == pytest.approx(gamma * a0)
        assert le.leakage == pytest.approx(leak(gamma, a0), rel=1e-12, abs=1e-15)


def test_emod_leakage_is_mu_gamma_times_the_window_mean_of_abs_epb():
    lw = law("emod", mu=2.0)
    assert lw.linear_equivalent(1, 500.0, 0.4).leakage == 0.0    # no window yet: MRAC's
    rng = np.random.default_rng(1)
    w = (0.0,) * 21
    a_abs = []
    for _ in range(30):
        e, z = tuple(rng.normal(size=3) * 0.01), tuple(rng.normal(size=3) * 0.01)
        a_abs.append(abs(P12 * z[1] + P22 * e[1]))
        w, _ = lw.fused_update(w, (0.6,) + (0.0,) * 6, e, z, lw.gamma)
    assert lw.window_mean_abs_epb(1) == pytest.approx(np.mean(a_abs), rel=1e-12)
    assert lw.linear_equivalent(1, 500.0, 0.4).leakage == pytest.approx(
        2.0 * 500.0 * np.mean(a_abs), rel=1e-12)
    analysis = lw.analysis(1)
    analysis.end_window()
    assert lw.window_mean_abs_epb(1) == 0.0 and lw.window_mean_abs_epb(0) > 0.0


@pytest.mark.parametrize("name, settings", [
    ("sigma", {"sigma": 0.001}), ("sigma", {"sigma": 0.01}), ("sigma", {"sigma": 0.1}),
    ("ocm", {"nu": 0.1}), ("ocm", {"nu": 1.0}), ("mrac", {}), ("projection", {})])
@pytest.mark.parametrize("gamma", [20.0, 155.0, 1000.0, 1.0e4])
def test_law_margins_match_python_control(name, settings, gamma):
    analysis = law(name, **settings).analysis(1)
    a0 = 0.37
    m = analysis.margins(gamma, a0)
    le = analysis.law.linear_equivalent(1, gamma, a0)
    pm, wg = control_margins(blsa.loop_open_loop(KP, KI, le.gamma_alpha0, P12, P22,
                                                 le.leakage))
    assert m.pm_deg == pytest.approx(pm, abs=1e-6)
    assert m.wg_rad_s == pytest.approx(wg, rel=1e-6)
    assert m.tdm_s == pytest.approx(math.radians(pm) / wg, rel=1e-6)


# the notes' table: Gamma alpha0 -> (phi_m deg, TDM s); sigma-mod with alpha0 = 0.37
NOTES = {
    ("ocm", 0.1): {57.4: (45.4, 0.168), 370: (24.3, 0.049), 3700: (17.6, 0.012)},
    ("ocm", 1.0): {57.4: (48.5, 0.174), 370: (44.5, 0.089), 3700: (73.0, 0.081)},
    ("sigma", 0.01): {57.4: (52.1, 0.183), 370: (60.6, 0.131), 3700: (80.9, 0.146)},
    ("sigma", 0.1): {57.4: (68.1, 0.270), 370: (69.9, 0.277), 3700: (70.2, 0.278)},
}


@pytest.mark.parametrize("key", list(NOTES))
def test_law_margins_reproduce_the_notes_table(key):
    name, value = key
    settings = {"nu": value} if name == "ocm" else {"sigma": value}
    analysis = law(name, **settings).analysis(1)
    a0 = 0.37
    for g, (pm, tdm) in NOTES[key].items():
        m = analysis.margins(g / a0, a0)
        assert m.pm_deg == pytest.approx(pm, abs=0.06), (key, g)
        assert m.tdm_s == pytest.approx(tdm, abs=6e-4), (key, g)


@pytest.mark.parametrize("nu, pm_inf, big", [(0.1, 89.8, 1e9), (1.0, 87.3, 1e7)])
def test_ocm_margin_tends_to_its_high_gain_limit(nu, pm_inf, big):
    analysis = law("ocm", nu=nu).analysis(1)
    high = analysis.high_gain_limit()
    assert high.pm_deg == pytest.approx(pm_inf, abs=0.05)
    # the limit is approached as 1/Gamma (the closed form holds to leakages of about 1e6 1/s)
    assert analysis.margins(big, 0.37).pm_deg == pytest.approx(high.pm_deg, abs=0.02)
    assert analysis.max_phase_margin().pm_deg == high.pm_deg
    assert law("ocm", nu=0.0).analysis(1).high_gain_limit() is None   # nu = 0 is MRAC


def scan(analysis, target, a0, lo, hi, n=20000):
    """The first-interval rule of gamma_for_target by a dense scan: the largest gain before the
    metric first drops below the target (after first reaching it)."""
    g = np.geomspace(lo, hi, n)
    v = np.array([analysis.metric(x, a0) for x in g]) - analysis.target_value(target)
    ok = v >= 0
    if not ok.any():
        return None
    start = int(np.argmax(ok))
    bad = np.nonzero(~ok[start:])[0]
    return hi if len(bad) == 0 else g[start + bad[0] - 1]


@pytest.mark.parametrize("name, settings, target, a0", [
    ("sigma", {"sigma": 0.001}, 45.0, 0.36),
    ("sigma", {"sigma": 0.003}, 40.0, 0.5),
    ("ocm", {"nu": 0.1}, 45.0, 0.36),
    ("ocm", {"nu": 1.0}, 43.0, 0.36),       # a shallow dip below the target
    ("emod", {"mu": 1.0}, 45.0, 0.36),
    ("projection", {}, 45.0, 0.37),
    ("mrac", {}, 30.0, 0.2),
    ("l1", {}, 45.0, 1.0),
    ("l1", {"target_tdm_s": 0.1}, 45.0, 1.0),
])
def test_gamma_for_target_is_the_first_crossing(name, settings, target, a0):
    analysis = axis_analysis(name, LOOPS, 1, settings)
    lo, hi = 1.0, 1.0e5
    got = analysis.gamma_for_target(target, a0, lo, hi)
    want = scan(analysis, target, a0, lo, hi)
    assert want is not None and want < hi
    assert got == pytest.approx(want, rel=2e-3)
    # on the target (phase margin, or L1's time-delay margin), with every smaller gain above it
    assert analysis.metric(got, a0) == pytest.approx(analysis.target_value(target), abs=1e-6)
    assert all(analysis.metric(g, a0) >= analysis.target_value(target) - 1e-9
               for g in np.geomspace(lo, got, 200))


def test_sigma_with_a_large_leakage_holds_the_target_for_every_gain_at_the_dip():
    analysis = law("sigma", sigma=0.01).analysis(1)
    # the notes: sigma = 0.01, alpha0 = 0.37 keeps the margin above 45 deg for every gain
    gains = np.geomspace(1.0, 1e5, 4000)
    pms = np.array([analysis.margins(g, 0.37).pm_deg for g in gains])
    assert pms.min() > 45.0
    # not gamma_max (where the stepped update diverges) but the end of the falling branch:
    # the gain of the margin's minimum, beyond which the delay margin no longer follows it
    g = analysis.gamma_for_target(45.0, 0.37, 1.0, 1e5)
    assert g == pytest.approx(gains[pms.argmin()], rel=0.01)
    assert analysis.margins(g, 0.37).pm_deg == pytest.approx(pms.min(), abs=1e-3)
    tdm = [analysis.margins(x, 0.37).tdm_s for x in (g, 10 * g, 1e5)]
    assert tdm[0] > tdm[1] and tdm[0] > tdm[2]
    # and a target above the dip is met at the first crossing
    dip = pms.min()
    g = analysis.gamma_for_target(dip + 3.0, 0.37, 1.0, 1e5)
    assert analysis.margins(g, 0.37).pm_deg == pytest.approx(dip + 3.0, abs=1e-6)


def test_a_target_only_the_rising_branch_reaches_takes_its_smallest_gain():
    analysis = law("ocm", nu=1.0).analysis(1)
    # above the Gamma -> 0 limit (65.5 deg), only the high-gain branch reaches 70 deg; with the
    # gains capped at 100, none does: the lowest gain has the most margin
    assert analysis.gamma_for_target(70.0, 0.36, 1.0, 100.0) == 1.0
    # with the bracket open upwards, the smallest gain of the high-gain branch that holds it
    g = analysis.gamma_for_target(70.0, 0.36, 1.0, 1e6)
    assert analysis.margins(g, 0.36).pm_deg == pytest.approx(70.0, abs=1e-6)
    assert analysis.margins(0.99 * g, 0.36).pm_deg < 70.0 < analysis.margins(2 * g, 0.36).pm_deg


def test_stepped_limit_is_the_laws_own_statement():
    a0 = 0.36
    sigma = law("sigma", sigma=0.01)        # dt Gamma sigma < 2
    assert sigma.stepped_limit(1, a0) == pytest.approx(2.0 / (DT * 0.01), rel=1e-12)
    ocm = law("ocm", nu=1.0)                # dt Gamma nu |c| alpha0 < 2
    assert ocm.stepped_limit(1, a0) == pytest.approx(2.0 / (DT * abs(ocm.c[1]) * a0),
                                                     rel=1e-12)
    assert law("mrac").stepped_limit(1, a0) == math.inf
    assert law("projection").stepped_limit(1, a0) == math.inf


def test_the_gain_never_exceeds_half_the_stepped_limit():
    lw = law("sigma", sigma=10.0)  # limit 2 / (dt sigma) = 24 at 120 Hz
    analysis = lw.analysis(1)
    limit = lw.stepped_limit(1, 0.36)
    assert limit == pytest.approx(24.0)
    for target in (20.0, 45.0, 60.0):
        g = analysis.gamma_for_target(target, 0.36, 1.0, 1e5)
        assert g <= 0.5 * limit and lw.dt * g * lw.sigma <= 1.0


def test_emod_stepped_limit_takes_the_largest_error_of_the_window():
    lw = law("emod", mu=10.0)
    assert lw.stepped_limit(1, 0.36) == math.inf  # no error yet
    w = lw.weights
    for e in (0.01, -0.05, 0.02):
        w, _ = lw.fused_update(w, (0.6,) + (0.0,) * 6, (0.0, e, 0.0), (0.0, 0.0, 0.0),
                               (100.0,) * 3)
    peak = abs(-0.05 * lw.p22[1])
    assert lw.stepped_limit(1, 0.36) == pytest.approx(2.0 / (lw.dt * 10.0 * peak))
    lw.start_window(1)
    assert lw.stepped_limit(1, 0.36) == math.inf


def test_stated_figures_are_the_codes():
    # sigma-mod's 45 deg gain at alpha0 = 0.37 (its module text), the OCM's, and MRAC's margin at
    # the fixed gain's Gamma alpha0: 21.60 deg at 370, 21.88 at the flights' 360 (the basis in
    # docs/explanation/method.md)
    assert law("sigma").analysis(1).gamma_for_target(45.0, 0.37, 1.0, 1e5) * 0.37 == \
        pytest.approx(61.15, abs=0.005)
    assert law("ocm").analysis(1).gamma_for_target(45.0, 0.37, 1.0, 1e5) * 0.37 == \
        pytest.approx(59.06, abs=0.005)
    mrac = law("mrac").analysis(1)
    assert mrac.margins(370.0, 1.0).pm_deg == pytest.approx(21.60, abs=0.005)
    assert mrac.margins(360.0, 1.0).pm_deg == pytest.approx(21.88, abs=0.005)


def test_mrac_closed_form_and_generic_search_agree():
    generic = law("sigma", sigma=0.0).analysis(1)    # sigma = 0 is MRAC, searched numerically
    closed = law("mrac").analysis(1)
    for target, a0 in ((45.0, 0.36), (21.5, 0.37), (60.0, 1.0)):
        assert generic.gamma_for_target(target, a0, 1.0, 1e5) == pytest.approx(
            closed.gamma_for_target(target, a0, 1.0, 1e5), rel=1e-9)


@pytest.mark.parametrize("omega_c", [0.0, 0.3, 1.0, 3.6, 20.0, 200.0])
def test_l1_loop_margins_match_python_control(omega_c):
    m = blsa.l1_margins(KP, KI, omega_c)
    pm, wg = control_margins(blsa.l1_open_loop(KP, KI, omega_c))
    assert m.pm_deg == pytest.approx(pm, abs=1e-6)
    assert m.wg_rad_s == pytest.approx(wg, rel=1e-6)
    # L0 = (K + C s) / (s (1 - C)) built from its parts
    s = control.tf("s")
    c = omega_c / (s + omega_c)
    k = KP + KI / s
    parts = control.minreal((k + c * s) / (s * (1 - c)), verbose=False)
    pm2, wg2 = control_margins(parts)
    assert pm2 == pytest.approx(pm, abs=1e-4) and wg2 == pytest.approx(wg, rel=1e-5)


def test_l1_delay_margin_falls_with_the_filter_bandwidth_and_its_phase_margin_stays_high():
    wcs = np.geomspace(1e-3, 1e3, 300)
    m = [blsa.l1_margins(KP, KI, w) for w in wcs]
    tdm = np.array([x.tdm_s for x in m])
    assert np.all(np.diff(tdm) < 0)
    assert tdm[0] == pytest.approx(blsa.max_phase_margin(KP, KI, P12, P22).tdm_s, rel=1e-3)
    assert min(x.pm_deg for x in m) > 64.0       # no phase-margin target below 64 deg binds


def test_l1_holds_the_delay_margin_of_g_star_at_the_target():
    analysis = axis_analysis("l1", LOOPS, 1)
    want = blsa.solve_gamma_alpha0(45.0, KP, KI, P12, P22).tdm_s
    assert analysis.target_value(45.0) == pytest.approx(want)
    wc = analysis.gamma_for_target(45.0, 1.0, 1.0, 1e5)
    assert blsa.l1_margins(KP, KI, wc).tdm_s == pytest.approx(want, rel=1e-9)
    assert 3.0 < wc < 4.0


@pytest.mark.parametrize("name, settings, target, limit", [
    ("sigma", {}, 70.0, "65.53"), ("emod", {}, 66.0, "65.53"), ("mrac", {}, 66.0, "65.53"),
    ("projection", {}, 66.0, "65.53"), ("ocm", {"nu": 0.1}, 90.0, "89.77"),
    ("ocm", {"nu": 0.0}, 66.0, "65.53"),
    ("l1", {"target_tdm_s": 0.3}, 45.0, "0.2944"), ("l1", {}, 70.0, "0.2944")])
def test_an_unreachable_target_is_refused_naming_the_law_limit(name, settings, target, limit):
    analysis = axis_analysis(name, LOOPS, 1, settings)
    with pytest.raises(blsa.UnreachableMarginError, match=limit):
        analysis.check_target(target)
    with pytest.raises(blsa.UnreachableMarginError, match="tuner.target_pm_deg"):
        MetricsTuner(analysis=analysis, target_pm_deg=target, window_steps=10,
                     gamma_init=10.0, gamma_min=1.0, gamma_max=1e5)


def test_ocm_reaches_targets_above_the_low_gain_limit_within_its_stepped_limit():
    analysis = axis_analysis("ocm", LOOPS, 1, {"nu": 1.0})
    analysis.check_target(78.0)
    g = analysis.gamma_for_target(78.0, 0.36, 1.0, 1e7)
    assert analysis.margins(g, 0.36).pm_deg >= 78.0 - 1e-9 and g <= analysis.gamma_limit(0.36)
    # nu = 0.1 reaches 80 deg only far beyond its stepped limit: the gain stops at the limit
    weak = axis_analysis("ocm", LOOPS, 1, {"nu": 0.1})
    weak.check_target(80.0)
    g = weak.gamma_for_target(80.0, 0.36, 1.0, 1e7)
    assert g == weak.gamma_limit(0.36) and weak.margins(g, 0.36).pm_deg < 80.0


@pytest.mark.parametrize("name", law_names())
def test_the_tuner_holds_each_law_target_window_by_window(name):
    settings = {"target_tdm_s": 0.12} if name == "l1" else {}
    analysis = axis_analysis(name, LOOPS, 1, settings)
    tuner = MetricsTuner(analysis=analysis, target_pm_deg=45.0, window_steps=5,
                         gamma_init=1000.0, gamma_min=1.0, gamma_max=1e5)
    target = analysis.target_value(45.0)
    for a0 in (0.36, 0.5, 0.2):
        a0 = 1.0 if name == "l1" else a0
        for _ in range(5):
            done = tuner.update(a0)
        assert done
        rec = tuner.last
        assert analysis.metric(rec.gamma_next, a0) == pytest.approx(target, abs=1e-6)
