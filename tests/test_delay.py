import numpy as np
import pytest

from gtm_adaptive.delay import TransportDelay, delay_steps


def test_exact_delay_shifts_by_whole_steps():
    d = TransportDelay(3, initial=[0.0, 0.0, 0.0])
    outs = [d.step(np.array([k, 2 * k, 3 * k], dtype=float)).copy() for k in range(1, 10)]
    # nothing of the input reaches the output before three steps have passed
    assert all((o == 0).all() for o in outs[:3])
    for k in range(4, 10):
        np.testing.assert_array_equal(outs[k - 1], [k - 3, 2 * (k - 3), 3 * (k - 3)])


def test_zero_delay_is_identity():
    d = TransportDelay(0, initial=[1.0])
    assert d.step(np.array([5.0]))[0] == 5.0
    assert d.step(np.array([6.0]))[0] == 6.0


def test_fractional_delay_interpolates_linearly():
    d = TransportDelay(1.25, initial=[0.0])
    ramp = [d.step(np.array([float(k)]))[0] for k in range(10)]
    # a ramp delayed by 1.25 steps
    np.testing.assert_allclose(ramp[3:], np.arange(3, 10) - 1.25)


@pytest.mark.parametrize("bad", [-0.01, float("nan"), 5.0])
def test_negative_or_absurd_delay_refused(bad):
    with pytest.raises(ValueError, match="delay_s"):
        delay_steps(bad, 1 / 120, exact=False)


def test_exact_mode_refuses_fraction_and_names_neighbours():
    assert delay_steps(0.1, 1 / 120, exact=True) == 12
    with pytest.raises(ValueError, match="not a whole number") as exc:
        delay_steps(0.105, 1 / 120, exact=True)
    assert "0.1" in str(exc.value) and "0.108333" in str(exc.value)
