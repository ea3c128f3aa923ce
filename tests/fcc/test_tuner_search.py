"""The tuner's gain search with its one-argument metric (AxisAnalysis.metric_function) gives
the gains of the search on AxisAnalysis.metric itself, bit for bit, on random loops, laws,
excitations and targets."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive import blsa, jit
from gtm_adaptive.blsa import l1 as blsa_l1
from gtm_adaptive.blsa import loops
from gtm_adaptive.fcc.laws import axis_analysis, law_module
from gtm_adaptive.fcc.laws.base import AxisAnalysis
from gtm_adaptive.fcc.loop import LoopConstants

DT = 1 / 120
GAMMA_MIN, GAMMA_MAX = 1.0, 1e5  # the shipped scenarios' tuner bounds


def _random_loops(rng) -> LoopConstants:
    kp, ki = blsa.pi_gains(float(rng.uniform(0.5, 8.0)), float(rng.uniform(0.4, 1.2)))
    return LoopConstants.from_gains([kp] * 3, [ki] * 3, [float(rng.uniform(0.3, 3.0))] * 3)


def _analysis(name: str, rng):
    loops = _random_loops(rng)
    if name == "sigma":
        settings = {"sigma": float(10.0 ** rng.uniform(-4, 0))}
    elif name == "ocm":
        settings = {"nu": float(10.0 ** rng.uniform(-2, 0.5))}
    elif name == "emod":
        settings = {"mu": float(10.0 ** rng.uniform(-1, 1))}
    elif name == "l1":
        settings = {"target_tdm_s": float(rng.uniform(0.02, 0.3))}
    else:
        settings = {}
    if name == "l1":
        return axis_analysis(name, loops, 1, settings)
    law = law_module(name).LAW(7, loops, [1000.0] * 3, DT, math.inf, settings)
    if name == "emod":  # a window of errors, so that its leakage is not zero
        w = (0.0,) * 21
        for _ in range(int(rng.integers(1, 20))):
            e, z = tuple(rng.normal(size=3) * 0.05), tuple(rng.normal(size=3) * 0.05)
            w, _ = law.fused_update(w, (0.6,) + (0.0,) * 6, e, z, law.gamma)
    return law.analysis(1)


def _reference_gain(analysis, target_pm_deg, alpha0, lo, hi):
    """The search as it was: every evaluation through analysis.metric."""
    plain = type(analysis)
    original = plain.metric_function
    try:
        plain.metric_function = lambda self, a0: (lambda g: self.metric(g, a0))
        return analysis.gamma_for_target(target_pm_deg, alpha0, lo, hi)
    finally:
        plain.metric_function = original


def _same(a, b) -> bool:
    return all(x == y or (math.isnan(x) and math.isnan(y)) for x, y in zip(a, b, strict=True))


@pytest.mark.parametrize("compiled", [False, True])
@pytest.mark.parametrize("name", ["sigma", "ocm", "emod", "l1"])
def test_the_search_gives_the_gain_of_the_metric_search_bit_for_bit(name, compiled, monkeypatch):
    monkeypatch.setenv("GTM_ADAPTIVE_JIT", "1" if compiled else "0")
    if compiled:
        jit.compiled(loops._leaky)  # numba loaded: the search takes the compiled closed forms
    assert jit.in_use() is compiled
    rng = np.random.default_rng(sum(map(ord, name)))
    branches = set()
    for _ in range(60):
        analysis = _analysis(name, rng)
        alpha0 = 1.0 if name == "l1" else float(10.0 ** rng.uniform(-4, 1))
        limit = analysis.max_phase_margin().pm_deg
        target = float(rng.uniform(5.0, min(limit, 80.0)))
        lo, hi = ((GAMMA_MIN, GAMMA_MAX) if rng.random() < 0.5 else
                  tuple(sorted(10.0 ** rng.uniform(-2, 6, size=2))))
        new = analysis.gamma_for_target(target, alpha0, lo, hi)
        old = _reference_gain(analysis, target, alpha0, lo, hi)
        assert new == old or (math.isnan(new) and math.isnan(old)), (name, target, alpha0)
        branches.add("bound" if new in (lo, hi) else "inside")
    assert branches == {"bound", "inside"}  # both kinds of answer were checked


@pytest.mark.parametrize("name", ["mrac", "sigma", "ocm", "emod", "projection", "l1"])
def test_the_one_argument_metric_is_the_metric(name):
    rng = np.random.default_rng(7)
    for _ in range(10):
        analysis = _analysis(name, rng)
        alpha0 = float(10.0 ** rng.uniform(-4, 1))
        metric = analysis.metric_function(alpha0)
        for g in [*10.0 ** rng.uniform(-3, 7, size=50), 1.0, GAMMA_MAX]:
            assert metric(float(g)) == analysis.metric(float(g), alpha0)


def test_a_gain_the_metric_refuses_is_refused_as_before():
    analysis = _analysis("sigma", np.random.default_rng(3))
    metric = analysis.metric_function(0.5)
    for bad in (-1.0, math.nan, math.inf):
        with pytest.raises(blsa.BLSAError):
            analysis.metric(bad, 0.5)
        with pytest.raises(blsa.BLSAError):
            metric(bad)


def test_an_analysis_with_its_own_metric_keeps_it():
    class Doubled(AxisAnalysis):
        def metric(self, gamma, alpha0):
            return 2.0 * super().metric(gamma, alpha0)

    base = _analysis("sigma", np.random.default_rng(5))
    doubled = Doubled(base.law, 1)
    assert doubled.metric_function(0.4)(50.0) == 2.0 * base.metric(50.0, 0.4)


def test_the_compiled_closed_forms_are_the_python_ones_bit_for_bit(monkeypatch):
    monkeypatch.setenv("GTM_ADAPTIVE_JIT", "1")
    leaky, cubic = jit.compiled(loops._leaky), jit.compiled(blsa_l1._cubic_loop)
    rng = np.random.default_rng(11)
    for _ in range(20000):
        kp, ki, g, p12, p22 = (float(v) for v in 10.0 ** rng.uniform(-3, 4, size=5))
        lam = float(10.0 ** rng.uniform(-8, 8))  # both sides of STIFF_LEAKAGE
        assert _same(leaky(kp, ki, g, p12, p22, lam), loops._leaky(kp, ki, g, p12, p22, lam))
        assert _same(cubic(kp, ki, g), blsa_l1._cubic_loop(kp, ki, g))
    roots = jit.compiled(loops._cubic_real_roots)
    for b, c, d in [(0.0, 0.0, -1e-300), (0.0, 0.0, 1e300), (-3.0, 3.0, -1.0), (0.0, 0.0, 0.0),
                    *(10.0 ** rng.uniform(-6, 6, size=(2000, 3)) * rng.choice([-1, 1], (2000, 3)))]:
        assert _same(roots(float(b), float(c), float(d)),
                     loops._cubic_real_roots(float(b), float(c), float(d)))
