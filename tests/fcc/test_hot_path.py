"""Invariants the per-step path relies on: the FCC's step (its blocks' and law's kernels,
compiled) against its blocks and the paper's equations, the compiled kernels against the same
kernels run as Python, the loop helpers against their array forms, and the bulk MCAP writer
against the mcap library's writer."""

from __future__ import annotations

import io
import math
from types import SimpleNamespace

import law_equations
import numpy as np
import pytest
import zstandard
from mcap.writer import CompressionType, Writer

from gtm_adaptive import jit
from gtm_adaptive.delay import TransportDelay
from gtm_adaptive.fcc.basis import RatesAnglesBasis
from gtm_adaptive.fcc.computer import FCCParameters, FlightControlComputer
from gtm_adaptive.fcc.inversion import DynamicInversion
from gtm_adaptive.fcc.laws import law_module
from gtm_adaptive.fcc.laws.mrac import MRAC
from gtm_adaptive.fcc.loop import LoopConstants
from gtm_adaptive.fcc.pi import PIController
from gtm_adaptive.fcc.reference_model import ReferenceModel
from gtm_adaptive.flight import record_step
from gtm_adaptive.flightdata import FCC, STEP_CHANNELS, FlightData
from gtm_adaptive.flightlog.chunks import ChunkedWriter
from gtm_adaptive.outcome import Limits

DT = 1 / 120
KP = (4.95, 3.54, 3.54)
KI = (12.25, 6.25, 6.25)


def random_model(rng):
    return SimpleNamespace(
        A1=rng.normal(size=(3, 3)), A2=rng.normal(size=(3, 4)),
        B=np.diag([2.0, -3.0, 1.5]) + 0.1 * rng.normal(size=(3, 3)),
        sigma_trim=np.array([0.05, 0.001, -0.002, 0.6]),
        delta_trim_rad=np.array([0.001, -0.03, 0.002]))


def params(adaptation="fixed", weight_limit=1e6, tuned=(), state_scale=1.0):
    return FCCParameters(
        dt=DT, reference_bandwidth=(3.5, 2.5, 2.0), kp=KP, ki=KI, lyapunov_q=(1.0, 2.0, 1.0),
        adaptation=adaptation, gamma=(800.0, 1000.0, 600.0), basis="rates_angles",
        basis_scale=0.6, weight_limit=weight_limit, tuned_axes=tuned, gamma_apply_to="all",
        target_pm_deg=45.0, window_steps=20, gamma_min=1.0, gamma_max=1e4,
        basis_state_scale=state_scale)


def inputs(rng, n):
    """Commands and sensed signals of ``n`` steps (large enough to saturate now and then)."""
    cmd = rng.normal(scale=0.05, size=(n, 3))
    omega = rng.normal(scale=0.1, size=(n, 3))
    sigma = np.array([0.05, 0.001, -0.002, 0.6]) + rng.normal(scale=[0.05, 0.02, 0.2, 0.0],
                                                              size=(n, 4))
    return cmd, omega, sigma


def rates_angles(p: FCCParameters, model, om, sg):
    """The basis of eq 7 with numpy (:mod:`gtm_adaptive.fcc.basis`)."""
    return p.basis_scale * np.concatenate(
        ([1.0], p.basis_state_scale * om, p.basis_state_scale * (sg[:3] - model.sigma_trim[:3])))


def numpy_fcc(p: FCCParameters, model, delta_max, cmd, omega, sigma, basis=rates_angles):
    """Eqs 20-23 evaluated with numpy arrays, straight from the paper, and the adaptive law's
    equation (``tests/support/law_equations.py``)."""
    w = np.array(p.reference_bandwidth)
    decay = np.exp(-w * p.dt)
    kp, ki = np.array(p.kp), np.array(p.ki)
    gamma = np.zeros(3) if p.adaptation == "off" else np.array(p.gamma)
    loops = LoopConstants.from_gains(p.kp, p.ki, p.lyapunov_q)
    n_basis = len(basis(p, model, omega[0], sigma[0]))
    law = law_module(p.law).LAW(n_basis, loops, gamma, p.dt, p.weight_limit,
                                dict(p.law_settings))
    b_inv = np.linalg.inv(model.B)
    omega_m, z, weights = np.zeros(3), np.zeros(3), np.zeros((n_basis, 3))
    out = []
    for c, om, sg in zip(cmd, omega, sigma):
        e = omega_m - om
        omega_m_dot = w * (c - omega_m)                                    # eq 20
        u_e = kp * e + ki * z                                              # eq 21
        beta = basis(p, model, om, sg)
        u_ad = weights.T @ beta                                            # eq 7
        acc_d = omega_m_dot + u_e - u_ad                                   # eq 22
        delta = model.delta_trim_rad + b_inv @ (acc_d - model.A1 @ om
                                                - model.A2 @ (sg - model.sigma_trim))  # eq 23
        sat = np.abs(delta) >= delta_max
        delta = np.clip(delta, -delta_max, delta_max)
        out.append(np.concatenate((c, omega_m, e, u_e, u_ad, delta, gamma,
                                   np.linalg.norm(weights, axis=0), [beta @ beta])))
        weights = law_equations.update(law, weights, beta, z, e, gamma)       # e.g. eq 10
        z = z + np.where(sat, 0.0, e * p.dt)
        omega_m = c + (omega_m - c) * decay
    return np.array(out)


@pytest.mark.slow
@pytest.mark.parametrize("adaptation, weight_limit, state_scale",
                         [("fixed", 1e6, 1.0), ("fixed", 0.05, 1.0), ("off", 1e6, 1.0),
                          ("fixed", 1e6, 0.0), ("fixed", 1e6, 2.5)])
def test_fused_step_matches_the_equations_in_numpy(adaptation, weight_limit, state_scale):
    rng = np.random.default_rng(3)
    model = random_model(rng)
    delta_max = np.array([0.4, 0.3, 0.5])
    p = params(adaptation, weight_limit, state_scale=state_scale)
    cmd, omega, sigma = inputs(rng, 400)
    fcc = FlightControlComputer(p, model, delta_max)
    got = np.array([fcc.compute(tuple(c), tuple(o), tuple(s))
                    for c, o, s in zip(cmd.tolist(), omega.tolist(), sigma.tolist())])
    want = numpy_fcc(p, model, delta_max, cmd, omega, sigma)
    scale = np.maximum(np.abs(want).max(axis=0), 1.0)
    assert np.all(np.abs(got - want) <= 1e-12 * scale)
    if weight_limit < 1:  # the projection was exercised
        assert np.isclose(got[:, 21:24].max(), weight_limit)
    assert 0 < np.mean(np.abs(got[:, 15:18]) == delta_max) < 1  # some steps saturated


def test_fused_step_equals_its_blocks_bit_for_bit():
    rng = np.random.default_rng(4)
    model = random_model(rng)
    delta_max = np.array([0.4, 0.3, 0.5])
    p = params("fixed", 0.08, state_scale=0.5)
    fcc = FlightControlComputer(p, model, delta_max)
    ref = ReferenceModel(p.reference_bandwidth, DT)
    pi = PIController(p.kp, p.ki, DT)
    inv = DynamicInversion(model.A1, model.A2, model.B, model.sigma_trim, model.delta_trim_rad,
                           delta_max)
    basis = RatesAnglesBasis(p.basis_scale, model.sigma_trim, p.basis_state_scale)
    mrac = MRAC(7, fcc.loops, p.gamma, DT, p.weight_limit)
    cmd, omega, sigma = inputs(rng, 300)
    for c, o, s in zip(cmd.tolist(), omega.tolist(), sigma.tolist()):
        out = fcc.compute(c, o, s)
        e = tuple(m - x for m, x in zip(ref.m, o))
        m_now, norms = ref.m, mrac.norms
        m_dot = ref.output(c)
        u_e = pi.output(e)
        beta_sq = basis.output(o, s)
        u_ad = mrac.output(basis.values)
        d = [a + b - u for a, b, u in zip(m_dot, u_e, u_ad)]
        delta = inv.output(d, o, s)
        assert out == (*c, *m_now, *e, *u_e, *u_ad, *delta, *mrac.gamma, *norms, beta_sq)
        assert fcc.sat == inv.sat
        mrac.advance(basis.values, pi.state, e)
        pi.advance(e, inv.sat)
        ref.advance(c)
    assert fcc.law.weights == mrac.weights
    assert np.array_equal(fcc.law.w, mrac.w) and np.array_equal(fcc.pi.z, pi.z)


def test_array_interface_gives_the_fused_result():
    rng = np.random.default_rng(5)
    model = random_model(rng)
    a = FlightControlComputer(params(), model, np.full(3, 0.4))
    b = FlightControlComputer(params(), model, np.full(3, 0.4))
    fcc_row, ad_row = np.zeros(21), np.zeros(7)
    for c, o, s in zip(*inputs(rng, 50)):
        delta = a.step(c, o, s, fcc_row, ad_row)
        out = b.compute(tuple(c.tolist()), tuple(o.tolist()), tuple(s.tolist()))
        assert fcc_row[:18].tolist() == list(out[:18]) and ad_row.tolist() == list(out[18:])
        assert delta.tolist() == list(out[15:18])


def test_reset_repeats_a_run_exactly():
    rng = np.random.default_rng(6)
    fcc = FlightControlComputer(params("tuned", tuned=("q",)), random_model(rng), np.full(3, 0.4))
    cmd, omega, sigma = (x.tolist() for x in inputs(rng, 100))
    first = [fcc.compute(*x) for x in zip(cmd, omega, sigma)]
    fcc.reset()
    assert [fcc.compute(*x) for x in zip(cmd, omega, sigma)] == first


@pytest.mark.parametrize("steps", [0, 3, 2.25])
def test_delay_push_equals_array_step(steps):
    rng = np.random.default_rng(7)
    a, b = TransportDelay(steps, [0.1, 0.2, 0.3]), TransportDelay(steps, [0.1, 0.2, 0.3])
    for u in rng.normal(size=(20, 3)):
        assert list(a.push(tuple(u.tolist()))) == b.step(u).tolist()


def test_limits_fast_test_agrees_with_the_reasons():
    lim = Limits(max_rate=1.0, max_bank=1.2, max_pitch=0.8, max_alpha=0.3, min_alpha=-0.1,
                 max_beta=0.2, min_altitude_ft=1000.0)
    rng = np.random.default_rng(8)
    rows = rng.uniform(-1.3, 1.3, size=(3000, 20))
    rows[:, 9] = rng.uniform(900.0, 1100.0, size=3000)
    specials = (math.nan, math.inf, -math.inf)
    for i in range(0, 3000, 50):  # non-finite values in the checked and unchecked columns
        rows[i, rng.integers(0, 12)] = specials[(i // 50) % 3]
    for row in rows:
        assert lim.exceeded(row.tolist()) == bool(lim.check(row))
    assert not lim.exceeded([0.0] * 9 + [1500.0] + [0.0] * 10)


@pytest.mark.parametrize("form", ["python", "compiled"])
def test_the_loop_records_the_rows_bit_for_bit(form):
    record = record_step if form == "python" else jit.compiled(record_step)
    times, aircraft, fcc, adaptive = (np.full(4, np.nan), np.full((4, 5), np.nan),
                                      np.full((4, 21), np.nan), np.full((4, 7), np.nan))
    values = np.array([1.0, -0.0, math.nan, 1e-300, math.pi, 7.0])  # the row may be longer
    out = np.arange(25.0) * -1e-310                                    # subnormal, -0.0
    delayed = np.array([-0.0, math.inf, 2.5])
    record(2, 0.25, values, out, delayed, times, aircraft, fcc, adaptive)
    want = np.full((4, 5), np.nan)
    want[2] = values[:5]
    assert np.array_equal(aircraft.view(np.int64), want.view(np.int64))   # NaN and -0.0 too
    assert np.array_equal(fcc[2].view(np.int64), np.concatenate((out[:18], delayed)).view(np.int64))
    assert np.array_equal(adaptive[2].view(np.int64), out[18:].view(np.int64))
    assert times[2] == 0.25 and np.isnan(times[[0, 1, 3]]).all()


def test_step_records_of_a_batch_equal_message_by_message_encoding():
    """The packed records of a batch: per step, each step channel's message in its layout and
    the transform, with MCAP heads whose lengths, channels, sequences and times are right."""
    from gtm_adaptive.flightlog import wire
    from gtm_adaptive.flightlog.encoding import HEAD, StepRecords
    from gtm_adaptive.flightlog.format import message_fields

    rng = np.random.default_rng(11)
    data = FlightData(130)
    data.t[:] = np.arange(130) / 120
    for a in data.arrays.values():
        a[:] = rng.normal(size=a.shape)
    data.arrays[FCC.topic][7, 4] = math.nan
    data.n = 130
    base = 1_767_225_600_987_654_321
    enc = StepRecords([3, 4, 5], 9, base)
    batch = enc.encode(data.t, data.arrays, 5, 125, 105)
    assert batch.per_row == len(STEP_CHANNELS) + 1 and len(batch.data) == 120 * batch.width
    msgs = list(batch.messages())
    assert len(msgs) == 120 * batch.per_row
    for i in range(120):
        ns = base + round(data.t[5 + i] * 1e9)
        for c, spec in enumerate(STEP_CHANNELS):
            cid, lt, payload = msgs[i * batch.per_row + c]
            row = np.concatenate(([data.t[5 + i]], data.arrays[spec.topic][5 + i]))
            assert (cid, lt) == (3 + c, ns)
            assert payload == wire.DoubleLayout(message_fields(spec)).encode(row[None])
            head = np.frombuffer(batch.data, HEAD, 1, batch.offsets[i * batch.per_row + c])[0]
            assert head["sequence"] == 105 + i and head["publish_time"] == ns
            assert head["length"] == HEAD.itemsize - 9 + len(payload)
        assert msgs[i * batch.per_row + batch.per_row - 1][:2] == (9, ns)


class _LibraryCompression:
    """The compression call of mcap's own writer (zstd, level 3, one shot)."""

    compress = staticmethod(zstandard.compress)


def test_chunked_writer_writes_what_the_library_writer_writes():
    rng = np.random.default_rng(10)

    def write(w, bulk: bool) -> None:
        w.start(profile="p", library="l")
        sid = w.register_schema("s", "jsonschema", b"{}")
        cids = [w.register_channel(f"/c{i}", "json", sid) for i in range(3)]
        w.add_metadata("m", {"k": "v"})
        w.add_attachment(create_time=5, log_time=0, name="a.toml", media_type="application/toml",
                         data=b"x = 1")
        t = 0
        for batch in range(4):
            msgs = []
            for _ in range(int(rng.integers(1, 30))):
                t += int(rng.integers(0, 3))
                cid = cids[int(rng.integers(0, 3))] if batch != 2 else cids[1]
                msgs.append((cid, t, bytes(rng.integers(65, 90, size=int(rng.integers(1, 40)),
                                                        dtype=np.uint8)), t, batch))
            if bulk:
                w.add_messages(*map(list, zip(*msgs)))
            else:
                for cid, lt, data, pt, seq in msgs:
                    w.add_message(cid, lt, data, pt, seq)
            w.flush()
        w.add_message(cids[0], t, b"last", t, 0)
        w.add_metadata("flight", {"status": "completed"})
        w.finish()

    state = rng.bit_generator.state
    lib = io.BytesIO()
    write(Writer(lib, chunk_size=32 * 1024 * 1024, compression=CompressionType.ZSTD), False)
    rng.bit_generator.state = state
    ours = io.BytesIO()
    w = ChunkedWriter(ours, frame_checksum=False)  # the library writer's CRC-32 of a chunk
    w._zstd = _LibraryCompression
    write(w, True)
    assert ours.getvalue() == lib.getvalue()
