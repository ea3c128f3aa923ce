"""The per-step kernels' one source (:mod:`gtm_adaptive.jit`): compiled with numba and run as
Python they fly the same flight bit for bit, for every law; the compiled code's cache key follows
the code compiled into it; a cache that cannot be written is no obstacle; and the start-up paths
import only what they need."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from gtm_adaptive import jit
from gtm_adaptive.fcc.basis import rates_angles
from gtm_adaptive.fcc.computer import family_step
from gtm_adaptive.fcc.laws import law_names, mrac, sigma
from gtm_adaptive.flight import Flight, loop_step
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

DAMAGED = scenarios_dir() / "damaged_metrics_driven.toml"


def _bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a).view(np.int64)


@pytest.mark.parametrize("law", law_names())
def test_a_flight_is_the_same_compiled_and_as_python(law, monkeypatch):
    """Noise, a fractional delay, the damage, saturation and the tuner's windows: every kernel
    of the loop runs in both forms."""
    sc = load_scenario(DAMAGED, ["duration_s=4", "damage.time_s=0.5", f"adaptation.law={law}",
                                 "sensors.noise=true", 'delay_mode="interpolate"',
                                 "delay_s=0.0541", "aircraft.elevator_rate_limit_deg_s=40",
                                 ('commands.q[0]={kind = "doublet", start_s = 1, '
                                  'amplitude_deg_s = 15, half_period_s = 1}')])
    flights = {}
    for mode in ("1", "0"):
        monkeypatch.setenv("GTM_ADAPTIVE_JIT", mode)
        flight = Flight(sc)
        flight.run()
        flights[mode] = flight
    compiled, python = flights["1"], flights["0"]
    assert compiled.compiled and not python.compiled
    assert compiled.status.as_dict() == python.status.as_dict()
    for topic, array in compiled.data.arrays.items():
        assert np.array_equal(_bits(array), _bits(python.data.arrays[topic])), topic
    assert np.array_equal(_bits(compiled.data.t), _bits(python.data.t))
    assert compiled.data.events == python.data.events
    assert compiled.data.windows == python.data.windows
    assert len(compiled.data.windows["q"]) == 6                  # the tuner ran
    kinds = {kind for _, kind, _ in compiled.data.events}
    assert "damage" in kinds                                     # and the events fired
    if law == "mrac":                                            # MRAC saturates the elevator
        assert "saturation_start" in kinds


def test_auto_compiles_once_the_process_has_flown_enough(monkeypatch):
    monkeypatch.setenv("GTM_ADAPTIVE_JIT", "auto")
    monkeypatch.setitem(jit._STATE, "planned", 0)
    monkeypatch.setattr(jit, "_numba_loaded", lambda: False)     # as in a fresh process
    assert not jit.plan(jit.AUTO_STEPS // 2)
    assert jit.plan(jit.AUTO_STEPS // 2 + 1)                   # more than AUTO_STEPS in all
    monkeypatch.setitem(jit._STATE, "planned", 0)
    monkeypatch.setenv("GTM_ADAPTIVE_JIT", "0")
    assert not jit.plan(10 * jit.AUTO_STEPS)
    monkeypatch.setenv("GTM_ADAPTIVE_JIT", "on")
    assert jit.plan(1)


def test_the_cache_key_follows_the_code_compiled_in():
    def step(law):
        return jit.bind(loop_step, controller_step=jit.bind(family_step, law_update=law.update,
                                                            basis=rates_angles))

    assert step(mrac) is step(mrac)                              # one copy per binding
    assert jit.key(step(mrac)) == jit.key(step(mrac))
    assert jit.key(step(mrac)) != jit.key(step(sigma))           # the law is compiled in
    assert jit.key(_add_one) != jit.key(_add_two)                # so is a kernel's code


@jit.kernel
def _add_one(x):
    return x + 1.0


@jit.kernel
def _add_two(x):
    return x + 2.0


@jit.kernel
def _triple(x):
    return 3.0 * x


def test_a_cache_that_cannot_be_written_compiles_in_the_process(tmp_path, monkeypatch, capsys):
    blocked = tmp_path / "a-file"
    blocked.write_text("not a folder")
    monkeypatch.setenv("GTM_ADAPTIVE_CACHE_DIR", str(blocked / "cache"))
    monkeypatch.setenv("GTM_ADAPTIVE_JIT", "1")
    triple = jit.compiled(_triple)
    assert triple(2.0) == 6.0 and triple is not _triple
    err = capsys.readouterr().err
    assert "cannot be cached" in err and "GTM_ADAPTIVE_CACHE_DIR" in err


def test_a_closure_is_refused_as_a_kernel():
    k = 2.0
    with pytest.raises(TypeError, match="closure"):
        jit.kernel(lambda x: k * x)


def _imported_after(code: str) -> list[str]:
    probe = (f"import sys\n{code}\nprint(sorted(m for m in sys.modules if m in "
             "('numpy', 'numba', 'scipy', 'scipy.linalg', 'scipy.optimize', 'jsbsim') or "
             "m.startswith('gtm_adaptive.commands.')))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True).stdout
    return eval(out.strip().splitlines()[-1])


def test_help_imports_no_command_and_no_numpy():
    assert _imported_after("from gtm_adaptive.cli import main\n"
                           "try:\n    main(['--help'])\nexcept SystemExit:\n    pass") == []


def test_a_command_imports_its_own_module_only():
    got = _imported_after("from gtm_adaptive.cli import main\n"
                          "try:\n    main(['trim', '--help'])\nexcept SystemExit:\n    pass")
    assert [m for m in got if m.startswith("gtm_adaptive.commands.")] == [
        "gtm_adaptive.commands._common", "gtm_adaptive.commands.trim"]


def test_the_scripting_api_imports_no_scipy_nor_numba():
    got = _imported_after("from gtm_adaptive import Flight")
    assert "numpy" in got and not {"scipy", "scipy.linalg", "numba"} & set(got)


def test_help_lists_each_command_with_its_own_help_line():
    from gtm_adaptive.cli import COMMANDS, build_parser

    for name, line in COMMANDS.items():
        sub = next(a for a in build_parser(name)._actions if a.dest == "command")
        helps = {a.dest: a.help for a in sub._choices_actions}
        assert helps[name] == line, name
