"""The plain-Python Brent root finder (gtm_adaptive.roots) returns scipy's brentq's root to the
last bit, on the phase-margin equation blsa solves and on other functions."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq as scipy_brentq

from gtm_adaptive.roots import brentq


def test_the_phase_margin_equation_gives_scipys_root_bit_for_bit():
    rng = np.random.default_rng(3)
    n = 0
    for kp, ki, p12, p22, target in zip(rng.uniform(0.5, 10, 3000), rng.uniform(0.1, 40, 3000),
                                        rng.uniform(0.01, 2, 3000), rng.uniform(0.01, 2, 3000),
                                        rng.uniform(1, 80, 3000)):
        phi = math.radians(target)
        s, c = math.sin(phi), math.cos(phi)
        a3, a2, a0 = p22 * s, p12 * c - p22 * kp, -ki * p12

        def f(w, a3=a3, a2=a2, a0=a0):
            return (a3 * w + a2) * w * w + a0

        lo, hi = math.sqrt(ki / c), 2.0 * max(1.0, math.sqrt(ki / c), (abs(a2) - a0) / a3)
        if not f(lo) < 0.0 < f(hi):
            continue
        n += 1
        kw = {"xtol": 1e-13, "rtol": 4.0 * 2.0**-52}
        assert brentq(f, lo, hi, **kw) == scipy_brentq(f, lo, hi, **kw)
    assert n > 2000


@pytest.mark.parametrize("k", [0.3, 1.0, 3.0])
def test_other_functions_and_the_default_tolerances_give_scipys_root(k):
    def f(x):
        return math.tanh(k * x) - 0.3 + 0.1 * math.sin(7 * x)

    for a, b in ((-2.0, 3.0), (-0.5, 4.0), (0.0, 1.5)):
        assert brentq(f, a, b) == scipy_brentq(f, a, b)
    assert brentq(lambda x: x - 1.0, 1.0, 2.0) == 1.0  # a bracket end that is the root


def test_a_bracket_without_a_sign_change_is_refused():
    with pytest.raises(ValueError, match="different signs"):
        brentq(lambda x: x * x + 1.0, -1.0, 1.0)


def test_a_function_that_gives_nan_is_refused_as_scipy_refuses_it():
    with pytest.raises(ValueError, match="NaN"):
        brentq(lambda x: math.nan if x > 0.5 else x - 1.0, 0.0, 2.0)
    with pytest.raises(ValueError):
        scipy_brentq(lambda x: math.nan if x > 0.5 else x - 1.0, 0.0, 2.0)
