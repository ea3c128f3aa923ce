"""Hostile scenario input: deep nesting, values that would overflow, files that are not files,
names that are paths. Each is refused with a ScenarioError (exit code 2 from the CLI) naming
what was wrong and what is allowed, never a traceback."""

from __future__ import annotations

import math
import os
import threading

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import MAX_FILE_BYTES, load_scenario, parse_scenario, schema
from gtm_adaptive.scenario.tables import max_nesting

FIXED = '\n[adaptation]\nmode = "fixed"\n'  # last in a text; most cases need no BLSA check
DAMAGED = str(scenarios_dir() / "damaged_fixed_gain.toml")


def refused(text: str, *fragments: str, overrides=(), source="bad.toml") -> str:
    with pytest.raises(ScenarioError) as info:
        parse_scenario(text, source=source, overrides=overrides)
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    assert "\n" not in message
    return message


def cli_refuses(args, capsys, *fragments: str) -> str:
    """Run the CLI in this process (a deeper stack than a shell's); exit 2 with one line."""
    code = main(list(args))
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    for fragment in fragments:
        assert fragment in err, f"{fragment!r} not in {err!r}"
    return err


def fixed(text: str) -> str:
    """``text`` with ``adaptation.mode = "fixed"`` (in its [adaptation] table, or added last)."""
    if "[adaptation]\n" in text:
        return text.replace("[adaptation]\n", FIXED.lstrip())
    return text + FIXED


def arrays(n: int) -> str:
    return "[" * n + "]" * n


def tables(n: int) -> str:
    return "{a = " * n + "1" + "}" * n


# --- nesting ------------------------------------------------------------------------------------


def test_the_schema_nests_four_levels():
    assert max_nesting() == 4  # commands.q[0].kind


@pytest.mark.parametrize("depth", [330, 495, 5000])
@pytest.mark.parametrize("where", ["x = {}\n", "[trim]\naltitude_ft = {}\n",
                                   "[[commands.q]]\nkind = {}\n", "[controller]\nkp = [1, {}]\n"])
@pytest.mark.parametrize("make", [arrays, tables])
def test_deep_arrays_and_inline_tables_are_refused_before_parsing(depth, where, make):
    text = where.format(make(depth))
    line = text[: text.index("{" if make is tables else "[" * 3)].count("\n") + 1
    refused(text, "bad.toml", f"line {line}", "nest deeper than 3", "at most 3")


def test_the_reproduction_file_of_662_bytes(tmp_path, capsys):
    f = tmp_path / "deep.toml"
    f.write_text("a=" + arrays(330))
    assert f.stat().st_size == 662
    for command in ("fly", "trim", "margins"):
        cli_refuses([command, str(f)], capsys, "deep.toml", "nest deeper than 3")


def test_deep_values_in_an_override_are_refused(capsys):
    for value in (arrays(330), tables(330), arrays(495)):
        refused(FIXED, "override --set duration_s=", "at most 3 levels under duration_s",
                overrides=[f"duration_s={value}"])
    cli_refuses(["fly", DAMAGED, "--set", f"trim.altitude_ft={arrays(330)}"], capsys,
                "at most 2 levels under trim.altitude_ft")
    cli_refuses(["trim", DAMAGED, "--set", f"x={tables(495)}"], capsys, "at most 3 levels")


def test_nesting_by_dotted_keys_and_headers_is_refused():
    # refused by the scan before tomllib, which takes quadratic time over a long dotted key
    for text in ("a" + ".a" * 500_000 + " = 1\n", "[" + "a." * 500_000 + "b]\n",
                 "x = {" + "a." * 500_000 + "b = 1}\n", "x = 1\n[trim]\ny.y.y.y.y = 1\n"):
        line = text.count("\n")
        refused(text, f"line {line}: a dotted key or table header has more than 4 parts")
    # within the scan's bounds, headers, dotted keys and brackets add up
    refused("[adaptation.x.y]\nz.w = 1\n", "adaptation.x.y.z.w...: nests deeper than 4 levels")
    refused("[commands.q]\nx = {y = [1]}\n", "commands.q.x.y[0]...: nests deeper than 4")
    refused(FIXED, "the key has 20001 levels", "at most 4",
            overrides=["a" + ".a" * 20000 + "=1"])
    refused(FIXED, "at most 0 levels under commands.q[0].x",
            overrides=["commands.q[0].x={a = {b = 1}}"])
    refused(FIXED, "at most 2 levels under commands.q", overrides=["commands.q={a.b.c.d.e = 1}"])
    refused(FIXED, "commands.q.a.b.c...: nests deeper than 4 levels",
            overrides=["commands.q={a.b.c.d = 1}"])


def test_brackets_in_strings_comments_and_headers_do_not_count():
    deep = arrays(495)
    sc = parse_scenario(fixed(f"description = \"{deep}\"  # {deep}\nname = '[{{[x'\n"))
    assert sc.description == deep and sc.name == "[{[x"
    sc = parse_scenario(fixed(f'description = """\n{deep}\n\\"""{deep}"""\n'))
    assert deep in sc.description
    # the deepest the schema allows, inline
    sc = parse_scenario(fixed('[commands]\nq = [{kind = "step", amplitude_deg_s = 1}]\n'))
    assert sc.commands.q[0].kind == "step"
    sc = parse_scenario('commands = {q = [{kind = "step", amplitude_deg_s = 1}]}\n' + FIXED)
    assert sc.commands.q[0].amplitude_deg_s == 1.0


# --- values that would overflow ---------------------------------------------------------------


@pytest.mark.parametrize("text, key, allowed", [
    ("[controller]\nlyapunov_q = [1e300, 1e300, 1e300]\n", "controller.lyapunov_q[0]",
     "0.001 <= x <= 1000"),
    ("[controller]\nlyapunov_q = [1e-300, 1, 1]\n", "controller.lyapunov_q[0]", "0.001 <= x"),
    ("[adaptation]\nbasis_scale = 1e100\n", "adaptation.basis_scale", "0.001 <= x <= 10"),
    ("[adaptation]\nbasis_scale = 1e-200\n", "adaptation.basis_scale", "0.001 <= x <= 10"),
    ("[controller]\nkp = [1e300, 1, 1]\n", "controller.kp[0]", "0.01 <= x <= 100"),
    ("[controller]\nki = [1, 1e300, 1]\n", "controller.ki[1]", "0.001 <= x <= 1000"),
    ("[controller]\nkp = [1e-300, 1, 1]\n", "controller.kp[0]", "0.01 <= x <= 100"),
    ("[tuner]\ngamma_max = 1e300\n", "tuner.gamma_max", "0 < x <= 1000000"),
    ("[tuner]\ngamma_min = inf\n", "tuner.gamma_min", "0 < x <= 1000000"),
    ("[damage]\ntime_s = inf\n", "damage.time_s", "0 <= x <= 3600"),
    ("[[commands.p]]\nkind = 'step'\nstart_s = 1e308\namplitude_deg_s = 1\n",
     "commands.p[0].start_s", "0 <= x <= 3600"),
    ("[[commands.p]]\nkind = 'step'\namplitude_deg_s = 1\nduration_s = 1e308\n",
     "commands.p[0].duration_s", "0 < x <= 3600"),
    ("duration_s = " + "9" * 400 + "\n", "duration_s", "0 < x <= 3600"),
    ("duration_s = 0x" + "f" * 2000 + "\n", "duration_s", "an integer of 8000 bits"),
    ("[sensors]\nseed = " + "9" * 30 + "\n", "sensors.seed", "0 <= x <= 9223372036854775807"),
    ("[limits]\nmin_altitude_ft = inf\n", "limits.min_altitude_ft", "0 <= x <= 45000"),
])
def test_values_that_would_overflow_are_out_of_range(text, key, allowed):
    refused(fixed(text), f"{key}: ", "out of range", allowed)


def test_inf_only_where_it_is_a_bound():
    assert parse_scenario(fixed("[adaptation]\nweight_limit = inf\n")).adaptation.weight_limit \
        == math.inf
    assert parse_scenario(fixed("[adaptation]\nweight_limit = 1e400\n")).adaptation \
        .weight_limit == math.inf
    refused(fixed("duration_s = inf\n"), "duration_s", "out of range")


def test_every_numeric_key_has_a_finite_range_or_inf_as_a_bound():
    for table, keys in schema().items():
        for key in keys:
            if key.kind in ("float", "int", "floats"):
                assert key.lo is not None and key.hi is not None, (table, key.name)
                assert math.isfinite(key.lo), (table, key.name)


@pytest.mark.parametrize("kp, ki, q", [(0.01, 0.001, 0.001), (0.01, 0.001, 1000.0),
                                       (100.0, 1000.0, 0.001), (100.0, 0.001, 1000.0),
                                       (0.01, 1000.0, 1000.0), (100.0, 1000.0, 1000.0)])
def test_the_reachability_check_copes_at_the_corners_of_the_ranges(kp, ki, q):
    text = (f"[controller]\nkp = [{kp}, {kp}, {kp}]\nki = [{ki}, {ki}, {ki}]\n"
            f"lyapunov_q = [{q}, {q}, {q}]\n[tuner]\naxes = ['p', 'q', 'r']\n")
    for target in (1.0, 30.0, 89.999):
        try:
            sc = parse_scenario(text + f"target_pm_deg = {target}\n")
        except ScenarioError as exc:
            assert "tuner.target_pm_deg" in str(exc) and ("cannot be reached" in str(exc) or (
                "only with a gain outside" in str(exc)))
        else:
            assert sc.controller.kp[0] == kp


# --- files that are not files -------------------------------------------------------------------


def test_dev_zero_is_refused_without_reading_it(capsys):
    with pytest.raises(ScenarioError, match=r"'/dev/zero' is a character device; allowed: a "
                                            r"regular file of at most 1048576 bytes"):
        load_scenario("/dev/zero")
    cli_refuses(["fly", "/dev/zero"], capsys, "/dev/zero", "regular file", "1048576 bytes")


def test_a_pipe_is_refused_without_waiting_for_a_writer(tmp_path):
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    outcome = []
    reader = threading.Thread(target=lambda: outcome.append(_error_of(fifo)), daemon=True)
    reader.start()
    reader.join(timeout=30)
    if reader.is_alive():  # free the blocked reader before failing
        with open(fifo, "w"):
            pass
        reader.join(timeout=5)
        pytest.fail("load_scenario blocked on a pipe")
    assert "is a pipe" in outcome[0] and "regular file" in outcome[0]


def _error_of(path) -> str:
    try:
        load_scenario(path)
    except ScenarioError as exc:
        return str(exc)
    return "accepted"


def test_a_directory_is_refused(tmp_path):
    with pytest.raises(ScenarioError, match="is a directory; allowed: a regular file"):
        load_scenario(tmp_path)


def test_a_file_over_the_cap_is_refused_and_one_at_the_cap_read(tmp_path):
    assert MAX_FILE_BYTES == 1 << 20
    head = FIXED + "# "
    at_cap = tmp_path / "at_cap.toml"
    at_cap.write_text(head + "x" * (MAX_FILE_BYTES - len(head) - 1) + "\n")
    assert at_cap.stat().st_size == MAX_FILE_BYTES
    assert load_scenario(at_cap).adaptation.mode == "fixed"
    over = tmp_path / "over.toml"
    over.write_text(head + "x" * (MAX_FILE_BYTES - len(head)) + "\n")
    with pytest.raises(ScenarioError, match=r"over\.toml' is 1048577 bytes; allowed: at most "
                                            r"1048576 bytes"):
        load_scenario(over)
    with pytest.raises(ScenarioError, match="at most 1048576"):
        parse_scenario("#" * (MAX_FILE_BYTES + 1))


def test_a_file_that_is_not_utf8_is_refused(tmp_path):
    f = tmp_path / "latin1.toml"
    f.write_bytes(b'description = "caf\xe9"\n')
    with pytest.raises(ScenarioError, match=r"latin1\.toml' is not UTF-8 text"):
        load_scenario(f)


def test_a_path_with_a_nul_is_refused():
    with pytest.raises(ScenarioError, match="NUL"):
        load_scenario("bad\x00.toml")


# --- names are file names -----------------------------------------------------------------------


@pytest.mark.parametrize("name, problem", [
    ("../../escaped", "path separator"),
    ("/tmp/escaped", "path separator"),
    ("a\\\\b", "path separator"),
    ("..", '".."'),
    ("a..b", '".."'),
    (".", '"."'),
    ("", "is empty"),
    ("a\\u0000b", "control character U+0000"),
    ("a\\nb", "control character U+000A"),
    ("a\\u007fb", "control character U+007F"),
    ("x" * 201, "is 201 bytes long"),
    ("é" * 101, "is 202 bytes long"),
])
def test_a_name_that_is_not_a_file_name_is_refused(name, problem):
    message = refused(fixed(f'name = "{name}"\n'), "bad.toml: name: ", problem,
                      "a file name of 1 to 200 bytes")
    assert "\x00" not in message
    refused(FIXED, "override --set name=", problem, overrides=[f'name="{name}"'])


def test_names_that_are_file_names_are_accepted():
    for name in ("flight-1", "x" * 200, "é" * 100, "with space", "a.b", "-dash", "ünïcode"):
        assert parse_scenario(fixed(f'name = "{name}"\n')).name == name


def test_a_default_name_from_an_unfit_file_stem_is_refused(tmp_path):
    f = tmp_path / "bad\x01name.toml"
    f.write_text(FIXED)
    with pytest.raises(ScenarioError, match=r"name: the default name, the file's stem .* holds "
                                            r"the control character U\+0001; give a name"):
        load_scenario(f)
    f2 = tmp_path / "..toml"  # its stem is "."
    f2.write_text(FIXED)
    with pytest.raises(ScenarioError, match='is "."'):
        load_scenario(f2)


def test_an_escaping_name_writes_nothing_outside(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    outputs = tmp_path / "a" / "b"
    f = tmp_path / "escape.toml"
    f.write_text(fixed(f'name = "../../escaped"\n[outputs]\ndirectory = "{outputs}"\n'))
    cli_refuses(["fly", str(f)], capsys, "escape.toml: name: ", "path separator")
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["escape.toml"]


def test_a_nul_in_the_output_directory_is_refused():
    refused(fixed('[outputs]\ndirectory = "flights\\u0000x"\n'), "outputs.directory",
            "NUL character")
    assert parse_scenario(fixed('[outputs]\ndirectory = "/tmp/a b/ü"\n')).outputs.directory \
        == "/tmp/a b/ü"


# --- messages stay on one line ------------------------------------------------------------------


@pytest.mark.parametrize("text, fragment", [
    ('"a\\nb" = 1\n', '"a\\nb": unknown key'),
    ('[trim]\n"x\\ty" = 1\n', 'trim."x\\ty": unknown key'),
    ('description = "\\ud800"\n', "not valid TOML"),
    ("duration_s = 1979-05-27\n", "got date/time 1979-05-27"),
    ("duration_s = " + "1" * 5000 + "\n", "not valid TOML"),
])
def test_odd_keys_and_values_give_one_line_messages(text, fragment):
    refused(fixed(text), fragment)


def test_a_lone_surrogate_in_text_is_refused():
    refused(fixed('description = "\ud800"\n'), "description", "lone surrogate")


def test_odd_overrides_give_one_line_messages():
    refused(FIXED, "override --set", "expected key=value", overrides=["line\nbreak"])
    refused(FIXED, "is not a key", overrides=["a\nb=1"])
    refused(FIXED, "is not a key", overrides=["gamma[" + "9" * 5000 + "]=1"])
    refused(FIXED, "not a TOML value", overrides=["duration_s=[1,\n"])
    refused(FIXED, "not a TOML value (more than one value)", overrides=["duration_s=1\nx = 2"])
    refused(FIXED, "source\\nfile", overrides=["duration_s=x"], source="source\nfile")
