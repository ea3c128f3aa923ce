"""The FCC's blocks alone, against their textbook behaviour."""

import math

import numpy as np

from gtm_adaptive.fcc.inversion import DynamicInversion
from gtm_adaptive.fcc.pi import PIController
from gtm_adaptive.fcc.reference_model import ReferenceModel


def test_reference_model_is_first_order_with_unit_dc_gain():
    dt = 1 / 120
    ref = ReferenceModel([3.5, 2.5, 2.0], dt)
    cmd = np.array([0.1, -0.2, 0.05])
    t_one = [None] * 3
    for k in range(1, 1200):
        ref.output(cmd)
        ref.advance(cmd)
        for j, w in enumerate((3.5, 2.5, 2.0)):
            # time constant 1/w: 63.2 % of the step at t = 1/w
            if t_one[j] is None and ref.omega_m[j] / cmd[j] >= 1 - math.exp(-1):
                t_one[j] = k * dt
    np.testing.assert_allclose(ref.omega_m, cmd, rtol=1e-7)
    for j, w in enumerate((3.5, 2.5, 2.0)):
        assert abs(t_one[j] - 1 / w) <= dt


def test_reference_model_acceleration_is_its_derivative():
    ref = ReferenceModel([2.5, 2.5, 2.5], 1e-4)
    cmd = np.array([1.0, 0.0, -1.0])
    ref.output(cmd)
    before = ref.omega_m.copy()
    acc = ref.omega_m_dot.copy()
    ref.advance(cmd)
    np.testing.assert_allclose((ref.omega_m - before) / 1e-4, acc, rtol=1e-3)


def test_pi_integrator_holds_while_saturated():
    pi = PIController([1.0, 2.0, 3.0], [4.0, 5.0, 6.0], 0.01)
    err = np.array([1.0, 1.0, 1.0])
    sat = np.array([False, True, False])
    for _ in range(100):
        pi.advance(err, sat)
    np.testing.assert_allclose(pi.z, [1.0, 0.0, 1.0])
    pi.output(err)
    np.testing.assert_allclose(pi.u_e, [1.0 + 4.0, 2.0, 3.0 + 6.0])


def test_inversion_gives_the_desired_acceleration_on_the_nominal_model():
    rng = np.random.default_rng(1)
    a1 = rng.normal(size=(3, 3))
    a2 = rng.normal(size=(3, 4))
    b = np.diag([2.0, -3.0, 1.5]) + 0.1 * rng.normal(size=(3, 3))
    sig0 = np.array([0.07, 0.0, 0.0, 0.6])
    d0 = np.array([0.0, -0.01, 0.0])
    inv = DynamicInversion(a1, a2, b, sig0, d0, delta_max=[1.0, 1.0, 1.0])
    omega = np.array([0.01, -0.02, 0.005])
    sigma = sig0 + [0.01, 0.002, -0.03, 0.0]
    want = np.array([0.05, -0.1, 0.02])
    inv.output(want, omega, sigma)
    # the nominal model's acceleration about the trim equals the demand
    got = a1 @ omega + a2 @ (sigma - sig0) + b @ (inv.delta - d0)
    np.testing.assert_allclose(got, want, atol=1e-12)
    assert not inv.saturated.any()
    inv.output(want * 1e3, omega, sigma)
    assert inv.saturated.all() and np.all(np.abs(inv.delta) == 1.0)
