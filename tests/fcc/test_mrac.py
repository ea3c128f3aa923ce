"""MRAC alone, on a linear three-axis plant with a matched uncertainty (the FCC's own loop)."""

from types import SimpleNamespace

import numpy as np
import pytest

from gtm_adaptive.fcc.computer import FCCParameters, FlightControlComputer
from gtm_adaptive.flightdata import ADAPTIVE, FCC

DT = 1 / 120
A1_NOM = np.array([[-1.2, 0.0, 0.3], [0.0, -0.9, 0.0], [-0.05, 0.0, -0.4]])
B_NOM = np.diag([2.0, -3.0, 1.5])
# matched uncertainty: changed rate dynamics and a constant moment bias (like the wing loss)
DA = np.array([[0.6, 0.2, 0.0], [0.1, -0.5, 0.0], [0.0, 0.3, 0.2]])
BIAS = np.array([-0.3, 0.2, 0.05])
SCALE = 0.6


def make_fcc(gamma):
    model = SimpleNamespace(A1=A1_NOM, A2=np.zeros((3, 4)), B=B_NOM,
                            sigma_trim=np.zeros(4), delta_trim_rad=np.zeros(3))
    w, zeta = np.array([3.5, 2.5, 2.0]), 1 / np.sqrt(2)
    params = FCCParameters(
        dt=DT, reference_bandwidth=tuple(w), kp=tuple(2 * zeta * w), ki=tuple(w**2),
        lyapunov_q=(1.0, 1.0, 1.0), adaptation="fixed" if gamma else "off",
        gamma=(gamma, gamma, gamma), basis="rates_angles", basis_scale=SCALE,
        weight_limit=1e6, tuned_axes=(), gamma_apply_to="all", target_pm_deg=45.0, window_steps=78,
        gamma_min=1.0, gamma_max=1e5)
    return FlightControlComputer(params, model, delta_max=np.full(3, 10.0))


def fly_linear(gamma, seconds=60.0):
    """Repeated pitch doublets on the true plant; returns errors, V and weight norms."""
    fcc = make_fcc(gamma)
    n = int(seconds / DT)
    omega = np.zeros(3)
    sigma = np.zeros(4)
    fcc_rows = np.zeros((n, len(FCC.fields)))
    ad_rows = np.zeros((n, len(ADAPTIVE.fields)))
    # ideal weights: W*' beta = DA omega + BIAS with beta = s [1, p, q, r, 0, 0, 0]
    w_star = np.zeros((7, 3))
    w_star[0] = BIAS / SCALE
    w_star[1:4] = DA.T / SCALE
    v = np.zeros(n)
    err = np.zeros((n, 3))
    for k in range(n):
        t = k * DT
        cmd = np.array([0.0, 0.05 * np.sign(np.sin(2 * np.pi * t / 10.0)), 0.0])
        w_tilde = fcc.law.w - w_star
        e_i, e_p = fcc.pi.z, fcc.ref.omega_m - omega
        v[k] = sum(
            np.array([e_i[j], e_p[j]]) @ fcc_p(fcc, j) @ np.array([e_i[j], e_p[j]])
            + (w_tilde[:, j] @ w_tilde[:, j] / gamma if gamma else 0.0)
            for j in range(3))
        delta = fcc.step(cmd, omega, sigma, fcc_rows[k], ad_rows[k])
        err[k] = fcc.omega_e
        omega = omega + DT * ((A1_NOM + DA) @ omega + B_NOM @ delta + BIAS)
    return err, v, ad_rows[:, 3:6], fcc


def fcc_p(fcc, j):
    a = fcc.loops[j]
    return np.array([[a.p11, a.p12], [a.p12, a.p22]])


@pytest.fixture(scope="module")
def adaptive_run():
    return fly_linear(gamma=50.0)


def test_tracking_error_decreases_with_adaptation(adaptive_run):
    err, _, _, _ = adaptive_run
    period = int(10.0 / DT)
    first = np.sqrt(np.mean(err[:period] ** 2, axis=0))
    last = np.sqrt(np.mean(err[-period:] ** 2, axis=0))
    assert np.all(last < 0.5 * first), (first, last)
    baseline, _, _, _ = fly_linear(gamma=0.0)
    base_last = np.sqrt(np.mean(baseline[-period:] ** 2, axis=0))
    assert np.all(last < base_last), (last, base_last)


def test_lyapunov_function_decreases(adaptive_run):
    _, v, _, _ = adaptive_run
    assert v[-1] < 0.9 * v[0]
    # non-increasing, up to the discretisation of the loop (tiny rises where the command jumps)
    assert np.max(np.diff(v)) <= 1e-4 * v[0]
    assert np.sum(np.diff(v) > 0) < 0.01 * len(v)


def test_weights_stay_bounded(adaptive_run):
    _, _, wnorm, _ = adaptive_run
    assert np.all(np.isfinite(wnorm))
    w_star_norm = np.linalg.norm(np.vstack([BIAS, DA.T]) / SCALE, axis=0)
    assert np.all(wnorm.max(axis=0) < 3 * w_star_norm + 1.0)
