"""Property-based fuzzing of scenario loading: random and mutated files and ``--set`` strings.

The only allowed outcomes are a :class:`Scenario` (which must then write itself back exactly,
``parse_scenario(sc.to_toml()) == sc``) or the project's own :class:`ScenarioError` with a
one-line message; any other exception fails the test. The example counts keep the whole file to
a few seconds.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import Scenario, load_scenario, parse_scenario, schema, to_toml
from gtm_adaptive.scenario.tables import COMMAND_ELEMENT, TABLES, TOP
from gtm_adaptive.tomltext import toml_value

FUZZ = settings(deadline=None, database=None, max_examples=100,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
SHIPPED = {p.name: p.read_text() for p in sorted(scenarios_dir().glob("*.toml"))}
FIXED = '[adaptation]\nmode = "fixed"\n'


def outcome(text: str, overrides=(), source: str = "fuzz.toml") -> Scenario | None:
    """Load ``text``: a Scenario that round-trips, or None for a ScenarioError; else raise."""
    try:
        sc = parse_scenario(text, source=source, overrides=list(overrides))
    except ScenarioError as exc:
        message = str(exc)
        assert message and "\n" not in message, repr(message)
        message.encode("utf-8")  # printable on any UTF-8 terminal
        return None
    check_round_trip(sc)
    return sc


def check_round_trip(sc: Scenario) -> None:
    text = sc.to_toml()
    again = parse_scenario(text, source="resolved.toml")
    assert again == sc, text
    assert again.resolved() == sc.resolved()
    assert again.to_toml() == text


# --- what the fuzzer writes with -----------------------------------------------------------------

KEY_NAMES = sorted({k.name for keys in schema().values() for k in keys}
                   | {t.name for t in TABLES} | {"commands", "mrac", "p", "q", "r", "x"})
TOKENS = [
    *KEY_NAMES, *(f"[{t.name}]\n" for t in TABLES), "[[commands.q]]\n", "[[commands.p]]\n",
    "[adaptation.mrac]\n", " = ", "=", " ", "\n", ".", ",", "[", "]", "{", "}", "[[", "]]", "#",
    '"', "'", '"""', "'''", "\\", "\\u0000", "\\n", "0", "1", "-1", "1.5", "-0.0", "1e400",
    "1e-400", "inf", "-inf", "nan", "0x7f", "1_000", "9" * 30, "true", "false", "1979-05-27",
    "07:32:00", '"fixed"', '"tuned"', '"off"', '"step"', '"doublet"', '"q"', '["p", "q"]',
    "[1, 2, 3]", "[3.5, 2.5, 2.0]", "{kind = 'step', amplitude_deg_s = 1}", "é", "\u2028",
    "\x00", "\x7f", "\ud800", "../", "/", "\t", "\r\n",
]
token_text = st.lists(st.sampled_from(TOKENS), max_size=40).map("".join)

scalars = st.one_of(
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, 1.0, -1.0, 1e300, -1e300, 5e-324, 1e-3, 3600.0, 0.65, 45.0, 120.0]),
    st.text(max_size=12),
    st.sampled_from(["fixed", "tuned", "off", "step", "doublet", "q", "exact", "interpolate",
                     "gtm", "mrac", "left_wingtip", "../x", "a\x00b"]),
)
plain_keys = st.one_of(st.sampled_from(KEY_NAMES), st.text(max_size=6))
values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=4)
                      | st.dictionaries(plain_keys, inner, max_size=3), max_leaves=10)


@st.composite
def documents(draw) -> dict:
    """Data shaped like a scenario: schema tables and keys with random values, and strays."""
    doc: dict = {}
    for key in draw(st.lists(st.sampled_from(TOP.keys), max_size=4, unique=True)):
        doc[key.name] = draw(values)
    for table in draw(st.lists(st.sampled_from(TABLES), max_size=5, unique=True)):
        if table.name == "commands":
            doc["commands"] = {axis: draw(st.lists(st.dictionaries(
                st.sampled_from([k.name for k in COMMAND_ELEMENT.keys] + ["x"]), values,
                max_size=5), max_size=3)) for axis in draw(st.sets(st.sampled_from("pqrx")))}
            continue
        doc[table.name] = {k.name: draw(values) for k in draw(
            st.lists(st.sampled_from(table.keys), max_size=4, unique=True))}
    if draw(st.booleans()):
        doc[draw(plain_keys)] = draw(values)
    return doc


def in_range(key, draw) -> object:
    """A value of ``key`` that its own checks accept."""
    if key.kind in ("float", "floats"):
        lo, hi = key.lo, key.hi
        if math.isinf(hi) and draw(st.booleans()):
            x = st.just(math.inf)
        else:
            hi = min(hi, 1e6)
            x = st.floats(lo, hi, exclude_min=key.lo_open, exclude_max=key.hi_open,
                          allow_nan=False, allow_infinity=False)
        if key.kind == "float":
            return draw(x)
        return draw(st.lists(x, min_size=3, max_size=3))
    if key.kind == "int":
        return draw(st.integers(int(key.lo), int(key.hi)))
    if key.kind == "bool":
        return draw(st.booleans())
    if key.kind == "choice":
        return draw(st.sampled_from(key.allowed))
    if key.kind == "level":
        return draw(st.one_of(st.sampled_from(key.allowed),
                              st.integers(int(key.lo), int(key.hi))))
    if key.kind == "choices":
        return draw(st.lists(st.sampled_from(key.allowed), min_size=1, unique=True))
    if key.kind == "name":
        return draw(st.text(st.characters(blacklist_categories=("Cc", "Cs"),
                                           blacklist_characters="/\\."), min_size=1,
                            max_size=30))
    if key.kind in ("str", "path"):
        return draw(st.text(st.characters(blacklist_categories=("Cs",),
                                           blacklist_characters="\x00"), max_size=30))
    raise AssertionError(key.kind)


@st.composite
def valid_documents(draw) -> dict:
    """Scenarios that validate by construction, but for a tuned margin that may be out of reach."""
    doc: dict = {}
    for key in TOP.keys:
        if draw(st.booleans()):
            doc[key.name] = in_range(key, draw)
    doc["delay_mode"] = "interpolate"  # any delay is then allowed
    rate = doc.setdefault("rate_hz", 120.0)
    duration = doc.get("duration_s", 40.0)
    for table in TABLES:
        if table.name in ("commands", "aircraft") and draw(st.booleans()):
            continue
        section = {}
        for key in table.keys:
            if key.kind == "elements" or key.name in ("model", "kcas") or draw(st.booleans()):
                continue
            section[key.name] = in_range(key, draw)
        doc[table.name] = section
    if "commands" in doc:
        doc["commands"] = {"q": [{"kind": "step", "start_s": draw(st.floats(0, 3600)),
                                  "amplitude_deg_s": draw(st.floats(-30, 30))}],
                           "r": [{"kind": "doublet", "amplitude_deg_s": 1.0,
                                  "half_period_s": draw(st.floats(0.01, 30))}]}
    damage, tuner, limits = doc["damage"], doc["tuner"], doc["limits"]
    damage["time_s"] = min(damage.get("time_s", 2.0), duration / 2)
    tuner["window_s"] = max(tuner.get("window_s", 0.65), 2.0 / rate)
    low, high = sorted((tuner.get("gamma_min", 1.0), tuner.get("gamma_max", 1e5)))
    tuner["gamma_min"], tuner["gamma_max"] = (low, high) if low < high else (1.0, 1e5)
    if limits.get("min_altitude_ft", 500.0) >= doc["trim"].get("altitude_ft", 15000.0):
        limits["min_altitude_ft"] = 0.0
    # a manoeuvring trim is checked by trimming it (tests/test_disturbed_scenario.py), which a
    # random condition may not reach; the instruments' errors are the gtm_t2 model's keys
    doc["trim"].pop("bank_deg", None)
    doc["trim"].pop("gamma_deg", None)
    if any(k.endswith(("_noise_deg", "_noise_deg_s", "_bias_deg", "_bias_deg_s"))
           for k in doc["sensors"]):
        doc["sensors"]["model"] = "gtm_t2"
    return doc


@st.composite
def overrides(draw) -> str:
    """A ``--set`` string: a known or odd key path, ``=``, a TOML value or odd text."""
    paths = ["duration_s", "delay_s", "name", "description", "tuner.window_s", "tuner.axes",
             "adaptation.mode", "adaptation.law", "adaptation.gamma[1]", "adaptation.gamma[3]",
             "controller.kp[0]", "controller.lyapunov_q", "trim.kcas", "trim.mach",
             "commands.q[0].amplitude_deg_s", "commands.q[1]", "commands.r[0]",
             "commands.p[0].kind", "damage.case", "adaptation.mrac.x", "outputs.directory",
             "sensors.seed", "limits.min_altitude_ft", "x.y", "trim[0]", "adaptation.mode.x"]
    key = draw(st.one_of(st.sampled_from(paths), token_text))
    value = draw(st.one_of(values.map(toml_value), token_text, st.text(max_size=20)))
    return draw(st.sampled_from([f"{key}={value}", f"{key} = {value}", key, f"{key}=={value}"]))


# --- the properties -----------------------------------------------------------------------------


@FUZZ
@given(token_text)
def test_random_text_loads_or_is_refused(text):
    outcome(text)
    outcome(FIXED + text)


@FUZZ
@given(st.sampled_from(sorted(SHIPPED)), st.data())
def test_mutated_shipped_scenarios_load_or_are_refused(name, data):
    text = SHIPPED[name]
    for _ in range(data.draw(st.integers(1, 3))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 20)))
        token = data.draw(st.sampled_from(TOKENS))
        text = data.draw(st.sampled_from([text[:i] + token + text[i:], text[:i] + text[j:],
                                          text[:i] + token + text[j:],
                                          text[:i] + text[i:j] * 2 + text[j:]]))
    outcome(text, source=name)


@pytest.mark.slow
@settings(FUZZ, max_examples=60)
@given(documents())
def test_documents_of_random_values_load_or_are_refused(doc):
    outcome(to_toml(doc))


@pytest.mark.slow
@settings(FUZZ, max_examples=80)
@given(valid_documents())
def test_every_scenario_that_validates_round_trips(doc):
    try:
        sc = parse_scenario(to_toml(doc), source="valid.toml")
    except ScenarioError as exc:  # the one check the construction does not meet
        assert "tuner.target_pm_deg" in str(exc) and ("cannot be reached" in str(exc) or (
            "only with a gain outside" in str(exc)) or (
            "beyond the stability limit of its stepped update" in str(exc))), str(exc)
        doc["adaptation"]["mode"] = "fixed"
        sc = parse_scenario(to_toml(doc), source="valid.toml")
    check_round_trip(sc)


@pytest.mark.slow
@FUZZ
@given(st.lists(overrides(), min_size=1, max_size=3), st.sampled_from(["", FIXED, *SHIPPED]))
def test_overrides_apply_or_are_refused(items, base):
    outcome(SHIPPED.get(base, base), overrides=items)


@settings(FUZZ, max_examples=60)
@given(st.one_of(st.binary(max_size=200), token_text.map(
    lambda t: t.encode("utf-8", "surrogatepass"))))
def test_random_files_load_or_are_refused(data):
    fd, name = tempfile.mkstemp(suffix=".toml")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        try:
            sc = load_scenario(name)
        except ScenarioError as exc:
            assert "\n" not in str(exc)
        else:
            check_round_trip(sc)
    finally:
        os.unlink(name)


@pytest.mark.slow
def test_bad_files_through_the_command_line(tmp_path):
    """``gtm-adaptive fly BAD.toml``: exit code 2 and one line on stderr, no traceback."""
    cli = Path(sys.executable).parent / "gtm-adaptive"
    cases = {
        "deep.toml": "a=" + "[" * 330 + "]" * 330,
        "fuzzed.toml": SHIPPED["damaged_metrics_driven.toml"].replace("[tuner]", "[tuner\n{")
        + '\nname = "../../x"\n',
    }
    for name, text in cases.items():
        (tmp_path / name).write_text(text)
        run = subprocess.run([str(cli), "fly", str(tmp_path / name), "--no-log", "--quiet"],
                             capture_output=True, text=True, cwd=tmp_path, timeout=120,
                             check=False)
        assert run.returncode == 2, run.stderr
        assert run.stderr.count("\n") == 1 and run.stderr.startswith("gtm-adaptive fly: error: ")
        assert name in run.stderr and "Traceback" not in run.stderr
        assert run.stdout == ""
