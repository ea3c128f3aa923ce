"""The stability criterion (gtm_adaptive.outcome) on synthetic histories whose answer is known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.outcome import (
    FLAT_PER_S,
    SETTLED_DPS,
    envelope,
    growth_rate,
    judge_errors,
)

DT = 1.0 / 120.0
T = np.arange(int(40.0 / DT) + 1) * DT
NOISE_DPS = 0.83  # about the T2 rate sensors' noise through the loop (deg/s, per axis)


def axes(q, p=None, r=None) -> np.ndarray:
    """A (n, 3) tracking error with ``q`` on pitch and the other axes zero unless given."""
    z = np.zeros_like(q)
    return np.column_stack([z if p is None else p, q, z if r is None else r])


def noise(seed: int = 1) -> np.ndarray:
    return np.random.default_rng(seed).standard_normal((T.size, 3)) * NOISE_DPS


def test_growth_rate_of_an_exponential_is_its_exponent_with_a_narrow_interval():
    env = 0.2 * np.exp(0.05 * np.arange(30))
    b, c = growth_rate(env)
    assert b == pytest.approx(0.05, rel=1e-9) and c < 1e-9


def test_growing_oscillation_is_growing_with_its_rate():
    v = judge_errors(axes(0.01 * np.exp(T / 8.0) * np.sin(4 * T)), "completed", DT)
    assert v.kind == "growing" and not v.stable
    assert v.growth_per_s == pytest.approx(1 / 8.0, rel=0.05)
    assert "growing at 0.12" in v.reason


def test_small_oscillation_doubling_every_5_s_is_growing_not_settled():
    # the old floor rule called this stable (tail RMS about 0.02 deg/s)
    a = 0.02 * math.sqrt(2.0 * 3.0) / 2.0 ** (40.0 / 5.0)
    v = judge_errors(axes(a * 2.0 ** (T / 5.0) * np.sin(4 * T)), "completed", DT)
    assert v.tail_rms_dps < SETTLED_DPS
    assert v.kind == "growing"
    assert v.growth_per_s == pytest.approx(math.log(2.0) / 5.0, rel=0.05)


def test_decaying_oscillation_is_settled():
    v = judge_errors(axes(3.0 * np.exp(-T / 2.0) * np.sin(4 * T)), "completed", DT)
    assert v.kind == "settled" and v.stable and v.decided


def test_slowly_decaying_transient_still_large_is_undecided():
    v = judge_errors(axes(2.0 * np.exp(-T / 20.0) * np.sin(4 * T)), "completed", DT)
    assert v.kind == "undecided" and not v.stable and not v.decided
    assert "still decaying" in v.reason
    assert "at the cap" in v.at_cap().reason and not v.at_cap().stable


def test_constant_amplitude_sine_is_a_limit_cycle_of_its_amplitude():
    v = judge_errors(axes(2.0 * np.sin(5 * T)), "completed", DT)
    assert v.kind == "limit cycle" and not v.stable
    assert abs(v.growth_per_s) + v.growth_ci_per_s < FLAT_PER_S
    # RMS over the three axes together: the pitch sine's RMS over sqrt(3)
    assert v.amplitude_dps == pytest.approx(2.0 / math.sqrt(2.0) / math.sqrt(3.0), rel=0.02)
    assert "limit cycle of amplitude" in v.reason


def test_constant_offset_is_settled_with_its_offset_named():
    v = judge_errors(axes(np.full_like(T, 0.6)), "completed", DT)
    assert v.kind == "settled" and v.growth_per_s == 0.0
    assert v.tail_rms_dps == pytest.approx(0.6 / math.sqrt(3.0))
    assert "steady offset 0.346" in v.reason


def test_a_drifting_offset_is_growing():
    v = judge_errors(axes(0.05 * np.exp(T / 10.0)), "completed", DT)
    assert v.kind == "growing"


def test_noise_alone_is_a_limit_cycle_in_still_air_terms_but_settled_against_its_reference():
    n = noise()
    assert judge_errors(n, "completed", DT).kind == "limit cycle"
    assert judge_errors(n, "completed", DT, envelope(n, DT)).stable


def test_noisy_decaying_is_settled_against_the_same_seed():
    n = noise()
    err = n + axes(3.0 * np.exp(-T / 2.0) * np.sin(4 * T))
    v = judge_errors(err, "completed", DT, envelope(n, DT))
    assert v.kind == "settled", v.reason


def test_noisy_growing_is_growing_against_the_same_seed():
    n = noise()
    err = n + axes(0.01 * np.exp(T / 6.0) * np.sin(4 * T))
    v = judge_errors(err, "completed", DT, envelope(n, DT))
    assert v.kind == "growing", v.reason


def test_noisy_limit_cycle_is_a_limit_cycle_against_the_same_seed():
    n = noise()
    err = n + axes(3.0 * np.sin(5 * T))
    v = judge_errors(err, "completed", DT, envelope(n, DT))
    assert v.kind == "limit cycle", v.reason
    assert v.amplitude_dps == pytest.approx(3.0 / math.sqrt(6.0), rel=0.1)


def test_departed_and_too_short():
    v = judge_errors(axes(np.zeros_like(T)), "departed", DT, reason="bank 80 deg beyond 75")
    assert v.kind == "departed" and "bank 80" in v.reason
    assert judge_errors(axes(np.zeros(int(10 / DT))), "completed", DT).kind == "undecided"


def test_reference_shorter_than_the_flight_is_an_error():
    with pytest.raises(ValueError, match="shorter"):
        judge_errors(noise(), "completed", DT, envelope(noise()[: T.size // 2], DT))
