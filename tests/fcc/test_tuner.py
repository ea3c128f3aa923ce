"""The metrics-driven gain tuner fed synthetic beta sequences, and its fixed-gain counterpart."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive import blsa
from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.fcc.laws.mrac import MRAC
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.tuner import FixedGain, MetricsTuner, WindowRecord, window_steps_for

KP, KI = blsa.pi_gains(2.5)
_P = blsa.lyapunov_p(KP, KI)
P12, P22 = float(_P[0, 1]), float(_P[1, 1])
N = 6  # steps per window in these tests


def pitch_analysis(kp=KP, ki=KI):
    """The MRAC law's BLSA analysis of the pitch axis with these PI gains."""
    loops = LoopConstants.from_gains([kp] * 3, [ki] * 3)
    return MRAC(7, loops, [1000.0] * 3, 1.0 / 120.0, math.inf).analysis(1)


def make(**over) -> MetricsTuner:
    kw = {"analysis": pitch_analysis(), "target_pm_deg": 45.0,
          "window_steps": N, "gamma_init": 1000.0, "gamma_min": 10.0, "gamma_max": 5000.0}
    kw.update(over)
    return MetricsTuner(**kw)


def g_star_of(tuner) -> float:
    """(Gamma alpha0)* of the tuner's target, from its law's closed form."""
    return tuner.analysis.gamma_alpha0_star(tuner.target_pm_deg)


def feed(tuner, window_values):
    """Feed one window of beta'beta values; return the flags update returned."""
    return [tuner.update(float(v)) for v in window_values]


def window(mean: float, rng: np.random.Generator) -> np.ndarray:
    """N non-negative values whose mean is ``mean``."""
    v = rng.uniform(0.2, 1.8, N)
    return v * (mean / v.mean())


def test_gamma_follows_the_target_window_by_window():
    rng = np.random.default_rng(3)
    tuner = make()
    g_star = blsa.solve_gamma_alpha0(45.0, KP, KI, P12, P22).gamma_alpha0
    assert g_star_of(tuner) == pytest.approx(g_star)
    assert tuner.gamma == 1000.0 and tuner.last is None
    means = [0.37, 0.5, 0.2, 1.3, 0.05, 0.37]
    gamma_in_effect = 1000.0
    for k, mean in enumerate(means):
        flags = feed(tuner, window(mean, rng))
        assert flags == [False] * (N - 1) + [True]
        rec = tuner.last
        assert isinstance(rec, WindowRecord)
        assert rec.index == k
        assert rec.alpha0 == pytest.approx(mean, rel=1e-12)
        assert rec.gamma == pytest.approx(gamma_in_effect)
        assert rec.gamma_next == pytest.approx(g_star / mean)
        assert tuner.gamma == rec.gamma_next
        gamma_in_effect = rec.gamma_next


def test_first_window_uses_gamma_init_and_gain_holds_within_a_window():
    tuner = make(gamma_init=777.0)
    for _ in range(N - 1):
        assert not tuner.update(0.4)
        assert tuner.gamma == 777.0
    assert tuner.update(0.4)
    assert tuner.last.gamma == 777.0
    assert tuner.last.gamma_alpha0 == pytest.approx(777.0 * 0.4)


def test_estimates_are_the_ideal_margins_of_the_gain_in_effect():
    tuner = make()
    for mean in (0.37, 0.37, 0.9):
        feed(tuner, [mean] * N)
        rec = tuner.last
        m = blsa.ideal_margins(KP, KI, rec.gamma * rec.alpha0, P12, P22)
        assert rec.gamma_alpha0 == pytest.approx(rec.gamma * rec.alpha0)
        assert (rec.pm_est_deg, rec.tdm_est_s, rec.wg_rad_s) == pytest.approx(
            (m.pm_deg, m.tdm_s, m.wg_rad_s))
    # the first window (Gamma = 1000, alpha0 = 0.37) is the paper's low-margin case ...
    first = make()
    feed(first, [0.37] * N)
    assert first.last.pm_est_deg == pytest.approx(21.6, abs=0.3)
    # ... and with a steady alpha0 every later window sits on the 45 deg target
    for _ in range(4):
        feed(first, [0.37] * N)
        assert first.last.pm_est_deg == pytest.approx(45.0, abs=1e-6)
        assert first.last.tdm_est_s == pytest.approx(0.167, abs=0.005)


def test_gamma_is_clamped_at_both_bounds():
    tuner = make(gamma_min=50.0, gamma_max=400.0)
    g_star = g_star_of(tuner)
    feed(tuner, [10.0] * N)          # strong excitation: g*/alpha0 = 5.7 < gamma_min
    assert g_star / 10.0 < 50.0
    assert tuner.gamma == 50.0 and tuner.last.gamma_next == 50.0
    feed(tuner, [0.01] * N)          # weak excitation: g*/alpha0 = 5740 > gamma_max
    assert tuner.gamma == 400.0
    feed(tuner, [0.3] * N)           # inside the bounds
    assert tuner.gamma == pytest.approx(g_star / 0.3)


def test_vanishing_alpha0_gives_gamma_max():
    tuner = make(alpha0_floor=1e-4)
    feed(tuner, [0.0] * N)
    rec = tuner.last
    assert rec.alpha0 == 0.0 and tuner.gamma == 5000.0
    # no excitation: the estimate is the largest reachable margin
    assert rec.pm_est_deg == pytest.approx(blsa.max_phase_margin(KP, KI, P12, P22).pm_deg)
    feed(tuner, [5e-5] * N)          # positive but below the floor
    assert tuner.gamma == 5000.0
    feed(tuner, [2e-4] * N)          # above the floor: g*/alpha0 is clamped at gamma_max
    assert tuner.gamma == 5000.0
    feed(tuner, [0.1] * N)
    assert tuner.gamma == pytest.approx(g_star_of(tuner) / 0.1)


def test_non_finite_alpha0_falls_back_to_gamma_min():
    tuner = make()
    feed(tuner, [0.3] * (N - 1) + [math.inf])
    assert tuner.gamma == 10.0
    assert math.isnan(tuner.last.pm_est_deg)
    feed(tuner, [0.3] * N)  # the next window starts afresh
    assert tuner.last.alpha0 == pytest.approx(0.3)


def test_reset_returns_to_the_initial_state():
    tuner = make()
    feed(tuner, [0.5] * N)
    tuner.update(0.5)
    tuner.reset()
    assert tuner.gamma == 1000.0 and tuner.last is None
    feed(tuner, [0.2] * N)
    assert tuner.last.index == 0 and tuner.last.alpha0 == pytest.approx(0.2)


def test_fixed_gain_reports_margins_without_changing_gamma():
    fixed = FixedGain(analysis=pitch_analysis(), window_steps=N, gamma_init=1000.0)
    for k, mean in enumerate((0.37, 0.1, 2.0)):
        flags = feed(fixed, [mean] * N)
        assert flags[-1] and not any(flags[:-1])
        rec = fixed.last
        assert rec.index == k and rec.gamma == 1000.0 and rec.gamma_next == 1000.0
        m = blsa.ideal_margins(KP, KI, 1000.0 * mean, P12, P22)
        assert rec.pm_est_deg == pytest.approx(m.pm_deg)
        assert fixed.gamma == 1000.0


def test_accepts_numpy_scalars():
    tuner = make(analysis=pitch_analysis(np.float64(KP), np.float64(KI)),
                 window_steps=np.int64(N))
    assert tuner.window_steps == N
    feed(tuner, np.full(N, 0.37))
    assert tuner.last.alpha0 == pytest.approx(0.37)


@pytest.mark.parametrize("over, exc, words", [
    ({"window_steps": 1}, ScenarioError, ["tuner.window_s", "2"]),
    ({"window_steps": 2.5}, ScenarioError, ["tuner.window_s"]),
    ({"gamma_min": 0.0}, ScenarioError, ["tuner.gamma_min", "positive"]),
    ({"gamma_max": -3.0}, ScenarioError, ["tuner.gamma_max", "positive"]),
    ({"gamma_min": 600.0, "gamma_max": 500.0}, ScenarioError,
     ["tuner.gamma_min", "tuner.gamma_max"]),
    ({"target_pm_deg": 70.0}, blsa.UnreachableMarginError, ["tuner.target_pm_deg", "65.5"]),
    ({"target_pm_deg": 0.0}, blsa.UnreachableMarginError, ["tuner.target_pm_deg"]),
    ({"gamma_init": 0.0}, ScenarioError, ["gamma"]),
])
def test_bad_settings_are_refused_with_the_field_named(over, exc, words):
    with pytest.raises(exc) as err:
        make(**over)
    for w in words:
        assert w in str(err.value)


def test_window_steps_for_seconds():
    assert window_steps_for(0.65, 1.0 / 120.0) == 78
    assert window_steps_for(2.0 / 120.0, 1.0 / 120.0) == 2
    with pytest.raises(ScenarioError, match="tuner.window_s"):
        window_steps_for(0.01, 1.0 / 120.0)
    with pytest.raises(ScenarioError, match="tuner.window_s"):
        window_steps_for(float("nan"), 1.0 / 120.0)
