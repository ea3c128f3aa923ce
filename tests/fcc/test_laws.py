"""The adaptive laws of :mod:`gtm_adaptive.fcc.laws`: their declarations, their fused steps
against their equations in numpy, and what each claims on its own and on a small linear plant."""

from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest
from test_hot_path import inputs, numpy_fcc, params, random_model

from gtm_adaptive import blsa
from gtm_adaptive.errors import ScenarioError, UserError
from gtm_adaptive.fcc.computer import FCCParameters, FlightControlComputer
from gtm_adaptive.fcc.controller import OUT_ADAPTIVE, OUT_ERROR, OUT_UAD, OUTPUT_SIZE
from gtm_adaptive.fcc.laws import DEFAULT_LAW, LAWS, law_module, law_names
from gtm_adaptive.fcc.laws.base import resolve_settings, setting_error
from gtm_adaptive.fcc.loop import LoopConstants

FAMILY = [n for n in law_names() if hasattr(law_module(n), "LAW")]
DT = 1 / 120


# -- declarations -------------------------------------------------------------------------------
def test_registry_lists_the_six_laws_mrac_first():
    assert law_names() == ("mrac", "sigma", "emod", "projection", "ocm", "l1")
    assert DEFAULT_LAW == "mrac"


@pytest.mark.parametrize("name", list(LAWS))
def test_each_module_declares_itself(name):
    mod = law_module(name)
    assert mod.NAME == name and mod.TITLE
    assert hasattr(mod, "LAW") != hasattr(mod, "make_controller")
    assert mod.__doc__ and "Source" in mod.__doc__   # the equation's source is cited
    defaults = resolve_settings(name, mod.PARAMETERS, {})
    assert defaults == {p.name: p.default for p in mod.PARAMETERS}
    for p in mod.PARAMETERS:
        assert p.doc and p.check(p.default, name, setting_error) == p.default


def test_settings_take_the_defaults_and_refuse_bad_keys_and_values():
    loops = LoopConstants.from_gains([3.5] * 3, [6.25] * 3)
    sig = law_module("sigma").LAW(7, loops, [1.0] * 3, DT, math.inf)
    assert sig.sigma == 1e-3
    assert law_module("sigma").LAW(7, loops, [1.0] * 3, DT, math.inf, {"sigma": 0.2}).sigma == 0.2
    with pytest.raises(ScenarioError, match=r"adaptation\.sigma: unknown key\(s\) mu; .* sigma"):
        law_module("sigma").LAW(7, loops, [1.0] * 3, DT, math.inf, {"mu": 1.0})
    with pytest.raises(ScenarioError, match=r"adaptation\.sigma\.sigma: -1 is out of range; allowed: 0 <= x <= 10"):
        law_module("sigma").LAW(7, loops, [1.0] * 3, DT, math.inf, {"sigma": -1})
    with pytest.raises(ScenarioError, match=r"adaptation\.projection\.bound: 0 is out of range; allowed: 0 < x"):
        law_module("projection").LAW(7, loops, [1.0] * 3, DT, math.inf, {"bound": 0.0})
    with pytest.raises(ScenarioError, match=r"adaptation\.l1\.omega_c_rad_s: must be a number"):
        resolve_settings("l1", law_module("l1").PARAMETERS, {"omega_c_rad_s": "fast"})
    with pytest.raises(ScenarioError, match=r"the mrac law takes no keys"):
        law_module("mrac").LAW(7, loops, [1.0] * 3, DT, math.inf, {"nu": 1.0})
    assert issubclass(ScenarioError, UserError)


# -- the fused steps against the equations -------------------------------------------------------
STRONG = {"mrac": (), "sigma": (("sigma", 0.5),), "emod": (("mu", 40.0),),
          "projection": (("bound", 0.05), ("epsilon", 0.3)), "ocm": (("nu", 2.0),)}


@pytest.mark.slow
@pytest.mark.parametrize("name", FAMILY)
@pytest.mark.parametrize("weight_limit, state_scale", [(1e6, 1.0), (0.04, 1.0), (1e6, 0.0)])
def test_fused_step_of_each_law_matches_its_equation_in_numpy(name, weight_limit, state_scale):
    rng = np.random.default_rng(13)
    model = random_model(rng)
    delta_max = np.array([0.4, 0.3, 0.5])
    p = dataclasses.replace(params("fixed", weight_limit, state_scale=state_scale), law=name,
                            law_settings=STRONG[name])
    cmd, omega, sigma = inputs(rng, 400)
    fcc = FlightControlComputer(p, model, delta_max)
    assert fcc.law.name == name
    got = np.array([fcc.compute(tuple(c), tuple(o), tuple(s))
                    for c, o, s in zip(cmd.tolist(), omega.tolist(), sigma.tolist())])
    want = numpy_fcc(p, model, delta_max, cmd, omega, sigma)
    scale = np.maximum(np.abs(want).max(axis=0), 1.0)
    assert np.all(np.abs(got - want) <= 1e-12 * scale)
    if name == "projection" and weight_limit > 1:   # the projection was exercised
        norms = got[:, 21:24]
        assert norms.max() > 0.05 / math.sqrt(1.3) and norms.max() <= 0.05 * 1.001


@pytest.mark.parametrize("name", [n for n in FAMILY if n != "mrac"])
def test_each_law_changes_the_weights_otherwise_than_mrac(name):
    """The oracle test above would pass for a law that ignored its own term: this one fails
    then."""
    rng = np.random.default_rng(14)
    model = random_model(rng)
    cmd, omega, sigma = (x.tolist() for x in inputs(rng, 200))
    outs = {}
    for law in ("mrac", name):
        p = dataclasses.replace(params("fixed"), law=law, law_settings=STRONG[law])
        fcc = FlightControlComputer(p, model, np.full(3, 0.4))
        outs[law] = [fcc.compute(*x) for x in zip(cmd, omega, sigma)][-1]
    assert outs["mrac"][21:24] != outs[name][21:24]


def numpy_l1(p: FCCParameters, settings: dict, model, delta_max, cmd, omega, sigma):
    """The L1 FCC of :mod:`gtm_adaptive.fcc.laws.l1` with numpy arrays, from its docstring."""
    w = np.array(p.reference_bandwidth)
    decay = np.exp(-w * p.dt)
    kp, ki = np.array(p.kp), np.array(p.ki)
    a = -settings["predictor_pole_rad_s"]
    n_s = max(1, round(settings["sample_time_s"] / p.dt)) if settings["sample_time_s"] else 1
    ts = n_s * p.dt
    wc = np.full(3, settings["omega_c_rad_s"] if p.adaptation != "off" else 0.0)
    b_inv = np.linalg.inv(model.B)
    omega_m, z, sigma_hat, uad = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3)
    omega_hat = None
    out = []
    for k, (c, om, sg) in enumerate(zip(cmd, omega, sigma)):
        e = omega_m - om
        u_e = kp * e + ki * z
        v = w * (c - omega_m) + u_e - uad
        dsig = sg - model.sigma_trim
        delta = model.delta_trim_rad + b_inv @ (v - model.A1 @ om - model.A2 @ dsig)
        sat = np.abs(delta) >= delta_max
        delta = np.clip(delta, -delta_max, delta_max)
        if omega_hat is None:
            omega_hat = om.copy()
        x_tilde = omega_hat - om
        if p.adaptation != "off" and k % n_s == 0:
            phi_ts = (np.exp(a * ts) - 1.0) / a
            sigma_hat = -np.exp(a * ts) / phi_ts * x_tilde
        out.append(np.concatenate((c, omega_m, e, u_e, uad, delta, wc, np.abs(sigma_hat),
                                   [x_tilde @ x_tilde])))
        if p.adaptation != "off":
            v_applied = model.A1 @ om + model.A2 @ dsig + model.B @ (delta - model.delta_trim_rad)
            omega_hat = (np.exp(a * p.dt) * omega_hat
                         + (np.exp(a * p.dt) - 1.0) / a * (v_applied + sigma_hat - a * om))
            uad = np.exp(-wc * p.dt) * uad + (1.0 - np.exp(-wc * p.dt)) * sigma_hat
        z = z + np.where(sat, 0.0, e * p.dt)
        omega_m = c + (omega_m - c) * decay
    return np.array(out)


@pytest.mark.slow
@pytest.mark.parametrize("adaptation, settings", [
    ("fixed", {}), ("fixed", {"omega_c_rad_s": 80.0, "predictor_pole_rad_s": 2.0}),
    ("fixed", {"sample_time_s": 0.04}), ("off", {})])
def test_l1_step_matches_its_equations_in_numpy(adaptation, settings):
    rng = np.random.default_rng(15)
    model = random_model(rng)
    delta_max = np.array([0.4, 0.3, 0.5])
    p = dataclasses.replace(params(adaptation), law="l1", law_settings=tuple(settings.items()))
    l1 = law_module("l1")
    fcc = l1.make_controller(p, model, delta_max)
    cmd, omega, sigma = inputs(rng, 400)
    got = np.array([fcc.compute(tuple(c), tuple(o), tuple(s))
                    for c, o, s in zip(cmd.tolist(), omega.tolist(), sigma.tolist())])
    assert got.shape == (400, OUTPUT_SIZE)
    full = resolve_settings("l1", l1.PARAMETERS, settings)
    want = numpy_l1(p, full, model, delta_max, cmd, omega, sigma)
    scale = np.maximum(np.abs(want).max(axis=0), 1.0)
    assert np.all(np.abs(got - want) <= 1e-11 * scale)
    assert 0 < np.mean(np.abs(got[:, 15:18]) == delta_max) < 1   # some steps saturated
    if adaptation == "off":
        assert np.all(got[:, OUT_UAD] == 0.0)
    else:
        assert np.abs(got[:, OUT_UAD]).max() > 0.0
    fcc.reset()
    again = [fcc.compute(tuple(c), tuple(o), tuple(s))
             for c, o, s in zip(cmd.tolist(), omega.tolist(), sigma.tolist())]
    assert np.array_equal(np.array(again), got)


def test_l1_tuner_sets_the_filter_bandwidth_of_every_axis():
    rng = np.random.default_rng(16)
    p = dataclasses.replace(params("tuned", tuned=("q",)), law="l1", window_steps=20)
    fcc = law_module("l1").make_controller(p, random_model(rng), np.full(3, 0.4))
    cmd, omega, sigma = (x.tolist() for x in inputs(rng, 45))
    records = []
    for k, x in enumerate(zip(cmd, omega, sigma)):
        out = fcc.compute(*x)
        records += fcc.windows
        if k < 20:
            assert out[OUT_ADAPTIVE][:3] == (20.0, 20.0, 20.0)
    axis, rec = records[0]
    assert axis == "q" and rec.alpha0 == 1.0 and rec.gamma == 20.0
    assert rec.tdm_est_s == pytest.approx(0.0608, abs=1e-4)      # L0 at omega_c = 20 rad/s
    assert fcc.omega_c == [rec.gamma_next] * 3
    assert out[OUT_ADAPTIVE][:3] == (rec.gamma_next,) * 3
    q = fcc.loops.q       # its target: the time-delay margin of G* at 45 deg on these gains
    want = blsa.solve_gamma_alpha0(45.0, q.kp, q.ki, q.p12, q.p22).tdm_s
    assert records[1][1].tdm_est_s == pytest.approx(want, rel=1e-9)


# -- what each law claims, on its own --------------------------------------------------------------
def drift(name, settings, steps, gamma=100.0):
    """Weights after ``steps`` updates under a persistent error the weights cannot remove (no
    plant: e and z held), from zero."""
    loops = LoopConstants.from_gains([3.5] * 3, [6.25] * 3)
    law = law_module(name).LAW(7, loops, [gamma] * 3, DT, math.inf, settings)
    beta = (0.6, 0.01, -0.02, 0.005, 0.01, 0.0, -0.01)
    e, z = (0.02, -0.01, 0.005), (0.01, 0.02, -0.004)
    w = law.weights
    norms = []
    for _ in range(steps):
        w, n = law.fused_update(w, beta, e, z, law.gamma)
        norms.append(n)
    return np.array(norms), law, np.linalg.norm(beta)


@pytest.mark.slow
def test_mrac_drifts_under_a_persistent_error_and_every_modification_bounds_it():
    n = 6000
    mrac, _, _ = drift("mrac", {}, n)
    # MRAC: the weights grow in proportion to time (parameter drift)
    assert np.allclose(mrac[-1], 2.0 * mrac[n // 2 - 1], rtol=1e-9)
    loops = LoopConstants.from_gains([3.5] * 3, [6.25] * 3)
    a = np.array([loops[j].p12 * z + loops[j].p22 * e
                  for j, (e, z) in enumerate(zip((0.02, -0.01, 0.005), (0.01, 0.02, -0.004)))])
    for name, settings, bound in (
            ("sigma", {"sigma": 0.05}, lambda bn: bn * np.abs(a) / 0.05),
            ("emod", {"mu": 2.0}, lambda bn: np.full(3, bn / 2.0)),
            ("ocm", {"nu": 1.0}, None),
            ("projection", {"bound": 0.05, "epsilon": 0.1}, lambda bn: np.full(3, 0.05))):
        norms, law, bn = drift(name, settings, n)
        if bound is None:  # OCM: u_ad settles where a = nu c u_ad, so |W| = |u_ad| / |beta|
            bound = lambda bn, law=law: np.abs(a / (1.0 * np.array(law.c))) / bn
        assert np.all(norms[-1] < mrac[-1]), name
        assert np.all(norms.max(axis=0) <= bound(bn) * (1 + 1e-6)), name
        if name != "emod":   # e-modification's leakage acts at the rate of the error: slower
            assert np.allclose(norms[-1], norms[-101], rtol=1e-3), name   # settled


def test_projection_keeps_each_column_inside_its_bound_at_high_gain():
    norms, law, _ = drift("projection", {"bound": 0.3, "epsilon": 0.2}, 4000, gamma=1e4)
    lo, hi = law.band()
    assert lo == pytest.approx(0.3 / math.sqrt(1.2))
    assert norms.max() > lo                       # the band was reached
    assert norms.max() <= hi * (1 + 1e-3)         # and the bound held (Euler: second order)
    assert norms.max() <= hi * (1 + law.epsilon)


# -- on a small linear plant with a matched uncertainty -------------------------------------
A1_NOM = np.array([[-1.2, 0.0, 0.3], [0.0, -0.9, 0.0], [-0.05, 0.0, -0.4]])
B_NOM = np.diag([2.0, -3.0, 1.5])
DA = np.array([[0.6, 0.2, 0.0], [0.1, -0.5, 0.0], [0.0, 0.3, 0.2]])
BIAS = np.array([-0.3, 0.2, 0.05])


def controller(name, settings=(), gamma=50.0):
    model = SimpleNamespace(A1=A1_NOM, A2=np.zeros((3, 4)), B=B_NOM,
                            sigma_trim=np.zeros(4), delta_trim_rad=np.zeros(3))
    w, zeta = np.array([3.5, 2.5, 2.0]), 1 / np.sqrt(2)
    p = FCCParameters(
        dt=DT, reference_bandwidth=tuple(w), kp=tuple(2 * zeta * w), ki=tuple(w**2),
        lyapunov_q=(1.0, 1.0, 1.0), adaptation="fixed" if gamma else "off",
        gamma=(gamma,) * 3, basis="rates_angles", basis_scale=0.6, weight_limit=1e6,
        tuned_axes=(), gamma_apply_to="all", target_pm_deg=45.0, window_steps=78,
        gamma_min=1.0, gamma_max=1e5, law=name, law_settings=tuple(settings))
    build = getattr(law_module(name), "make_controller", None)
    return (build or FlightControlComputer)(p, model, np.full(3, 10.0))


def fly_linear(fcc, seconds=60.0, disturbance=0.0):
    """Pitch doublets on the true plant (matched uncertainty and a moment bias, plus an optional
    sinusoidal moment outside the basis); returns the tracking errors and the adaptive rows."""
    n = int(seconds / DT)
    omega, sigma = np.zeros(3), (0.0,) * 4
    err, adaptive = np.zeros((n, 3)), np.zeros((n, 7))
    for k in range(n):
        t = k * DT
        cmd = (0.0, 0.05 * math.copysign(1.0, math.sin(2 * math.pi * t / 10.0)), 0.0)
        out = fcc.compute(cmd, tuple(omega.tolist()), sigma)
        err[k] = out[OUT_ERROR]
        adaptive[k] = out[OUT_ADAPTIVE]
        d = disturbance * np.array([math.sin(7.0 * t), math.sin(5.0 * t), math.sin(3.0 * t)])
        omega = omega + DT * ((A1_NOM + DA) @ omega + B_NOM @ np.array(out[15:18]) + BIAS + d)
    return err, adaptive


@pytest.fixture(scope="module")
def baseline_error():
    err, _ = fly_linear(controller("mrac", gamma=0.0))
    return np.sqrt(np.mean(err[-int(10 / DT):] ** 2, axis=0))


@pytest.mark.parametrize("name, settings", [
    ("mrac", ()), ("sigma", ()), ("emod", ()), ("projection", ()), ("ocm", ()),
    ("l1", (("omega_c_rad_s", 5.0),))])
def test_each_law_removes_the_matched_uncertainty(name, settings, baseline_error):
    err, adaptive = fly_linear(controller(name, settings))
    period = int(10 / DT)
    first = np.sqrt(np.mean(err[:period] ** 2, axis=0))
    last = np.sqrt(np.mean(err[-period:] ** 2, axis=0))
    assert np.all(np.isfinite(adaptive))
    assert np.all(last < baseline_error), (last, baseline_error)
    if name != "l1":     # the weights learn; L1 estimates afresh every step
        assert np.all(last < 0.5 * first), (first, last)


@pytest.mark.slow
def test_leakage_bounds_the_weights_under_a_persistent_disturbance_where_mrac_grows():
    """A sinusoidal moment outside the basis' span keeps the error persistent at a high gain:
    MRAC's weights keep growing; sigma- and e-modification's level off (e-modification's at
    about |beta| / mu), the projection's stay on its bound. The optimal control modification's
    stay below MRAC's but still grow here: its damping acts on u_ad = W' beta, not on the
    weights' norm."""
    peaks = {}
    for name, settings in (("mrac", ()), ("sigma", (("sigma", 0.05),)), ("emod", (("mu", 1.0),)),
                           ("ocm", (("nu", 5.0),)), ("projection", (("bound", 1.0),))):
        _, adaptive = fly_linear(controller(name, settings, gamma=2000.0), 60.0, 2.0)
        wnorm = adaptive[:, 3:6]
        half = len(wnorm) // 2
        peaks[name] = (wnorm[:half].max(axis=0), wnorm[half:].max(axis=0))
    first, second = peaks["mrac"]
    assert np.all(second > 1.3 * first)                               # drift
    for name in ("sigma", "emod"):
        a, b = peaks[name]
        assert np.all(b <= 1.01 * a), (name, a, b)                     # levelled off
        assert np.all(b < 0.2 * second), (name, b, second)
    assert np.all(peaks["emod"][1] < 0.6 / 1.0 * 1.25)                # about |beta| / mu
    assert np.all(peaks["projection"][1] <= 1.0 + 1e-12)
    assert np.all(peaks["ocm"][1] < second)


def test_the_three_axis_analysis_refuses_l1_naming_the_laws_it_takes():
    from gtm_adaptive.mimo import MIMOError, scenario_margins
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario("scenarios/damaged_metrics_driven.toml", ["adaptation.law=l1"])
    with pytest.raises(MIMOError, match=r"adaptation.law = 'l1'.*mrac, sigma, emod"):
        scenario_margins(sc, 57.4)
    sc = load_scenario("scenarios/damaged_metrics_driven.toml", ["adaptation.law=sigma"])
    with_leak = scenario_margins(sc, 57.4)
    mrac = scenario_margins(load_scenario("scenarios/damaged_metrics_driven.toml"), 57.4)
    assert with_leak.tdm_s != mrac.tdm_s


# -- e-modification's size of the error: each axis' own, or the norm over the axes -------------
def test_emod_norm_over_the_axes_matches_its_equation_and_differs_from_each_axis_own():
    rng = np.random.default_rng(13)
    model = random_model(rng)
    delta_max = np.array([0.4, 0.3, 0.5])
    cmd, omega, sigma = inputs(rng, 400)
    runs = {}
    for norm in ("axis", "all"):
        p = dataclasses.replace(params("fixed", 1e6), law="emod",
                                law_settings=(("mu", 40.0), ("norm", norm)))
        fcc = FlightControlComputer(p, model, delta_max)
        assert fcc.law.norm_all == (norm == "all")
        got = np.array([fcc.compute(tuple(c), tuple(o), tuple(s))
                        for c, o, s in zip(cmd.tolist(), omega.tolist(), sigma.tolist())])
        want = numpy_fcc(p, model, delta_max, cmd, omega, sigma)
        scale = np.maximum(np.abs(want).max(axis=0), 1.0)
        assert np.all(np.abs(got - want) <= 1e-12 * scale)
        runs[norm] = got
    assert not np.allclose(runs["axis"], runs["all"])


def test_emod_norm_defaults_to_each_axis_and_refuses_other_words():
    loops = LoopConstants.from_gains([3.5] * 3, [6.25] * 3)
    emod = law_module("emod").LAW
    assert emod(7, loops, [1.0] * 3, DT, math.inf).settings["norm"] == "axis"
    with pytest.raises(ScenarioError, match=r'adaptation\.emod\.norm: "sum" .* "axis", "all"'):
        emod(7, loops, [1.0] * 3, DT, math.inf, {"norm": "sum"})
