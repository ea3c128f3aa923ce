"""Scenario files: shipped scenarios, defaults, round trip, overrides, commands and every kind of
bad input (each refused with a message naming the key and what is allowed)."""

from __future__ import annotations

import math
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.errors import ScenarioError, UserError
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import (
    Scenario,
    default_scenario_path,
    load_scenario,
    parse_scenario,
    schema,
    to_toml,
)

SHIPPED = sorted(p.name for p in scenarios_dir().glob("*.toml"))
REQUIRED_SHIPPED = {"nominal.toml", "damaged_fixed_gain.toml", "damaged_no_adaptation.toml",
                    "damaged_metrics_driven.toml"}

FIXED = 'adaptation.mode = "fixed"\n'  # most error cases need no BLSA reachability check


def fixed(text: str) -> str:
    """``text`` with ``adaptation.mode = "fixed"`` unless it sets the mode itself."""
    if "[adaptation]" in text:
        return text if "mode =" in text else text.replace(
            "[adaptation]\n", '[adaptation]\nmode = "fixed"\n')
    return FIXED + text


def refused(text: str, *fragments: str, overrides=(), source: str = "bad.toml") -> str:
    """Parse ``text``; assert it is refused with a message containing every fragment."""
    with pytest.raises(ScenarioError) as info:
        parse_scenario(text, source=source, overrides=overrides)
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    return message


# --- good inputs --------------------------------------------------------------------------------


def test_the_required_scenarios_are_shipped_and_default_is_metrics_driven():
    assert REQUIRED_SHIPPED <= set(SHIPPED)
    assert default_scenario_path().name == "damaged_metrics_driven.toml"
    assert default_scenario_path().is_file()


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scenarios_load_and_round_trip(name, tmp_path):
    sc = load_scenario(scenarios_dir() / name)
    assert sc.name == Path(name).stem
    assert sc.source_text == (scenarios_dir() / name).read_text()
    text = to_toml(sc.resolved())
    again_text = parse_scenario(text, source="resolved.toml")
    assert again_text == sc
    out = tmp_path / "resolved.toml"
    out.write_text(text)
    again = load_scenario(out)
    assert again == sc
    assert again.resolved() == sc.resolved()


def test_shipped_scenarios_say_what_they_are():
    by_name = {n: load_scenario(scenarios_dir() / n) for n in REQUIRED_SHIPPED}
    assert not by_name["nominal.toml"].damage.enabled
    for n in ("damaged_fixed_gain.toml", "damaged_no_adaptation.toml",
              "damaged_metrics_driven.toml"):
        sc = by_name[n]
        assert sc.damage.enabled and sc.damage.time_s == 2.0 and sc.damage.severity == 1.0
        (doublet,) = sc.commands.q
        assert doublet.kind == "doublet"
        assert sc.commands.p == () and sc.commands.r == ()
    assert by_name["damaged_fixed_gain.toml"].adaptation.mode == "fixed"
    assert by_name["damaged_fixed_gain.toml"].adaptation.gamma == (1000.0, 1000.0, 1000.0)
    assert by_name["damaged_no_adaptation.toml"].adaptation.mode == "off"
    mdc = by_name["damaged_metrics_driven.toml"]
    assert mdc.adaptation.mode == "tuned"
    assert mdc.tuner.target_pm_deg == 45.0 and mdc.tuner.window_s == 0.65
    assert mdc.tuner.axes == ("q",)
    for n in REQUIRED_SHIPPED:
        directive, first = (scenarios_dir() / n).read_text().splitlines()[:2]
        assert directive == "#:schema ./scenario.schema.json"  # for TOML language servers
        assert first.startswith("# "), f"{n} lacks its comment header"


def test_defaults_fill_everything():
    sc = parse_scenario("")
    assert sc.name == "scenario"
    assert (sc.duration_s, sc.delay_s, sc.rate_hz, sc.delay_mode) == (40.0, 0.0, 120.0, "exact")
    assert (sc.trim.altitude_ft, sc.trim.mach, sc.trim.kcas) == (15000.0, 0.6, None)
    assert sc.controller.reference_model_rad_s == (3.5, 2.5, 2.0)
    assert sc.controller.pi_omega_n_rad_s == (3.5, 2.5, 2.0)
    zeta = 1.0 / math.sqrt(2.0)
    assert sc.controller.kp == pytest.approx([2 * zeta * w for w in (3.5, 2.5, 2.0)])
    assert sc.controller.ki == pytest.approx([w * w for w in (3.5, 2.5, 2.0)])
    assert sc.adaptation.mode == "tuned" and sc.tuner.axes == ("q",)
    assert sc.tuner.window_s == 0.65 and sc.window_steps == 78
    assert sc.n_steps == 4800 and sc.dt_s == pytest.approx(1 / 120)
    (doublet,) = sc.commands.q
    assert (doublet.start_s, doublet.amplitude_deg_s, doublet.half_period_s) == (5.0, 3.0, 2.5)
    assert sc.limits.max_rate_rad_s == pytest.approx(math.radians(60.0))
    assert sc.outputs.mcap and sc.outputs.rerun == "off"
    # every key of the schema appears in resolved()
    resolved = sc.resolved()
    for table, keys in schema().items():
        if table.startswith("commands"):
            continue
        section = resolved
        for part in table.split(".") if table else ():
            section = section.get(part, {})  # a law table without keys is left out
        optional = ("kcas", "ramp_start_s", "ramp_duration_s", "ramp_to_speed_kt",
                    "ramp_to_from_deg")  # not set unless given (a ramp's only with its start)
        missing = [k.name for k in keys if k.name not in section and k.name not in optional]
        assert not missing, (table, missing)


def test_name_defaults_to_the_file_stem_and_can_be_given(tmp_path):
    f = tmp_path / "my_flight.toml"
    f.write_text(FIXED)
    assert load_scenario(f).name == "my_flight"
    f.write_text('name = "other"\n' + FIXED)
    assert load_scenario(f).name == "other"


def test_kcas_replaces_the_default_mach_and_round_trips():
    sc = parse_scenario(FIXED + "[trim]\nkcas = 250\n")
    assert sc.trim.kcas == 250.0 and sc.trim.mach is None
    assert isinstance(sc.trim.kcas, float)
    assert "mach" not in sc.resolved()["trim"]
    assert parse_scenario(to_toml(sc.resolved())) == sc


def test_explicit_pi_gains_and_frequencies():
    sc = parse_scenario(FIXED + "[controller]\npi_omega_n_rad_s = [2, 2, 2]\nkp = [1, 2, 3]\n")
    assert sc.controller.kp == (1.0, 2.0, 3.0)
    assert sc.controller.ki == (4.0, 4.0, 4.0)


def test_overrides_change_values():
    path = scenarios_dir() / "damaged_fixed_gain.toml"
    sc = load_scenario(path, ["duration_s=120", "delay_s=0.1", "adaptation.mode=off",
                              "sensors.noise=true", 'outputs.rerun="save"',
                              "controller.lyapunov_q=[2.0, 2, 2.0]"])
    assert sc.duration_s == 120.0 and sc.n_steps == 14400
    assert sc.delay_s == 0.1 and sc.delay_steps == 12.0
    assert sc.adaptation.mode == "off" and sc.sensors.noise and sc.outputs.rerun == "save"
    assert sc.controller.lyapunov_q == (2.0, 2.0, 2.0)
    assert sc.overrides[0] == "duration_s=120"
    base = load_scenario(path)
    assert base.duration_s == 40.0 and base != sc


def test_indexed_overrides():
    path = scenarios_dir() / "damaged_fixed_gain.toml"
    sc = load_scenario(path, ["adaptation.gamma[1]=500", "controller.kp[0]=3",
                              "commands.q[0].amplitude_deg_s=-5",
                              'commands.r[0]={kind = "step", start_s = 1, amplitude_deg_s = 2}'])
    assert sc.adaptation.gamma == (1000.0, 500.0, 1000.0)
    assert sc.controller.kp[0] == 3.0
    assert sc.controller.kp[1] == pytest.approx(2.5 * math.sqrt(2.0))  # default kept
    assert sc.commands.q[0].amplitude_deg_s == -5.0
    assert sc.commands.r[0].kind == "step" and sc.commands.r[0].duration_s is None


def test_override_of_kcas_replaces_the_files_mach():
    sc = load_scenario(scenarios_dir() / "damaged_fixed_gain.toml", ["trim.kcas=260"])
    assert sc.trim.kcas == 260.0 and sc.trim.mach is None


def test_interpolated_delay_is_accepted():
    sc = parse_scenario(FIXED, overrides=["delay_s=0.105", "delay_mode=interpolate"])
    assert sc.delay_steps == pytest.approx(12.6)


# --- commands -----------------------------------------------------------------------------------


def test_doublet_has_the_right_amplitude_and_timing_and_integrates_to_zero():
    sc = parse_scenario(FIXED + "[[commands.q]]\nkind = 'doublet'\nstart_s = 5\n"
                        "amplitude_deg_s = 3\nhalf_period_s = 2.5\n")
    a = math.radians(3.0)
    dt = 1.0 / 1200.0
    t = np.arange(0.0, 20.0, dt)
    cmd = sc.commands.rate_command_array(t)
    assert cmd.shape == (t.size, 3)
    assert np.all(cmd[:, [0, 2]] == 0.0)
    q = cmd[:, 1]
    assert np.all(q[t < 5.0] == 0.0)
    assert np.all(q[(t >= 5.0) & (t < 7.5)] == pytest.approx(a))
    assert np.all(q[(t >= 7.5) & (t < 10.0)] == pytest.approx(-a))
    assert np.all(q[t >= 10.0 + 1e-9] == 0.0)
    assert abs(np.sum(q) * dt) < 1e-9
    assert np.max(q) == pytest.approx(a) and np.min(q) == pytest.approx(-a)
    for tk in (0.0, 5.0, 6.0, 7.5, 9.99, 10.0, 12.0):
        assert sc.commands.rate_command(tk) == pytest.approx(
            tuple(sc.commands.rate_command_array(np.array([tk]))[0]))


def test_steps_and_sums_per_axis():
    text = FIXED + """
[commands]
q = []
[[commands.p]]
kind = "step"
start_s = 1.0
amplitude_deg_s = 2.0
duration_s = 3.0
[[commands.p]]
kind = "step"
start_s = 2.0
amplitude_deg_s = -1.0
[[commands.r]]
kind = "doublet"
start_s = 0.0
amplitude_deg_s = 1.0
half_period_s = 1.0
"""
    sc = parse_scenario(text)
    d = math.radians
    assert sc.commands.q == ()
    assert sc.commands.rate_command(0.5) == pytest.approx((0.0, 0.0, d(1.0)))
    assert sc.commands.rate_command(1.5) == pytest.approx((d(2.0), 0.0, -d(1.0)))
    assert sc.commands.rate_command(3.0) == pytest.approx((d(1.0), 0.0, 0.0))
    assert sc.commands.rate_command(100.0) == pytest.approx((-d(1.0), 0.0, 0.0))
    assert parse_scenario(to_toml(sc.resolved())) == sc


# --- bad inputs ---------------------------------------------------------------------------------

UNKNOWN_KEYS = [
    ("duraton_s = 5\n", "duraton_s", "duration_s"),
    ("[trim]\nmachh = 0.5\n", "trim.machh", "mach"),
    ("[adaptation]\ngama = [1.0, 1.0, 1.0]\n", "adaptation.gama", "gamma"),
    ("[wind]\nspeed = 3\n", "wind", "outputs"),
    ("[[commands.q]]\nkind = 'doublet'\namplitude_deg_s = 1\nhalf_period_s = 1\nstrat_s = 1\n",
     "commands.q[0].strat_s", "start_s"),
    ("[commands]\ny = []\n", "commands.y", "p, q, r"),
]


@pytest.mark.parametrize("text, key, allowed", UNKNOWN_KEYS)
def test_unknown_key_is_refused_listing_the_allowed_keys(text, key, allowed):
    message = refused(fixed(text), "bad.toml", key, "unknown key", allowed)
    assert "allowed keys" in message


def test_unknown_key_suggests_the_closest():
    refused(FIXED + "[tuner]\nwindow = 1.0\n", 'did you mean "window_s"')


@pytest.mark.parametrize("override, key", [
    ("adaptation.gama=5", "adaptation.gama"),
    ("duraton_s=5", "duraton_s"),
    ("sensor.noise=true", "sensor"),
])
def test_unknown_key_in_an_override_names_the_override(override, key):
    refused(FIXED, key, "unknown key", f"override --set {override}", overrides=[override])


def test_key_of_the_wrong_kind_of_element_is_refused():
    refused(FIXED + "[[commands.q]]\nkind = 'doublet'\namplitude_deg_s = 1\nhalf_period_s = 1\n"
            "duration_s = 3\n", "commands.q[0].duration_s", "not used by a doublet",
            "half_period_s")


WRONG_TYPES = [
    ('duration_s = "long"\n', "duration_s", "must be a number", 'string "long"'),
    ("duration_s = true\n", "duration_s", "must be a number", "boolean true"),
    ("duration_s = [1.0]\n", "duration_s", "must be a number", "array"),
    ("duration_s = {a = 1}\n", "duration_s", "must be a number", "table"),
    ("[damage]\nenabled = 1\n", "damage.enabled", "must be a boolean", "integer 1"),
    ("[sensors]\nseed = 1.5\n", "sensors.seed", "must be an integer", "float 1.5"),
    ("[controller]\nreference_model_rad_s = [1.0, 2.0]\n", "controller.reference_model_rad_s",
     "list of 3 numbers", "array [1.0, 2.0]"),
    ("[controller]\nreference_model_rad_s = [1.0, true, 2.0]\n",
     "controller.reference_model_rad_s[1]", "must be a number", "boolean true"),
    ("[adaptation]\nmode = 1\n", "adaptation.mode", "must be a string", '"tuned"'),
    ("trim = 5\n", "trim", "must be a table", "integer 5"),
    ("[commands]\nq = 3\n", "commands.q", "array of tables", "integer 3"),
    ("[outputs]\ndirectory = 3\n", "outputs.directory", "must be a string", "integer 3"),
]


@pytest.mark.parametrize("text, key, problem, given", WRONG_TYPES)
def test_wrong_type_is_refused(text, key, problem, given):
    refused(fixed(text), "bad.toml", f"{key}: ", problem, given)


def test_ints_are_accepted_for_floats():
    sc = parse_scenario(FIXED + "duration_s = 10\n[trim]\naltitude_ft = 20000\n")
    assert sc.duration_s == 10.0 and isinstance(sc.duration_s, float)
    assert isinstance(sc.trim.altitude_ft, float)


OUT_OF_RANGE = [
    ("duration_s = 0\n", "duration_s", "0 < x <= 3600"),
    ("delay_s = -0.1\n", "delay_s", "0 <= x <= 1"),
    ("rate_hz = 10\n", "rate_hz", "20 <= x <= 1000"),
    ('delay_mode = "round"\n', "delay_mode", '"exact", "interpolate"'),
    ('[aircraft]\nmodel = "b747"\n', "aircraft.model", '"gtm"'),
    ("[trim]\naltitude_ft = 60000\n", "trim.altitude_ft", "1000 <= x <= 45000"),
    ("[trim]\nmach = 0.95\n", "trim.mach", "0.2 <= x <= 0.9"),
    ("[trim]\nkcas = 50\n", "trim.kcas", "100 <= x <= 400"),
    ("[damage]\nseverity = 1.5\n", "damage.severity", "0 <= x <= 1"),
    ("[damage]\ntime_s = -1\n", "damage.time_s", "0 <= x <= 3600"),
    ("[[commands.q]]\nkind = 'doublet'\namplitude_deg_s = 40\nhalf_period_s = 1\n",
     "commands.q[0].amplitude_deg_s", "-30 <= x <= 30"),
    ("[[commands.q]]\nkind = 'doublet'\namplitude_deg_s = 1\nhalf_period_s = 0\n",
     "commands.q[0].half_period_s", "0 < x <= 30"),
    ("[[commands.p]]\nkind = 'ramp'\namplitude_deg_s = 1\n", "commands.p[0].kind",
     '"doublet", "step"'),
    ("[[commands.p]]\nkind = 'step'\n", "commands.p[0].amplitude_deg_s", "is required"),
    ("[controller]\nreference_model_rad_s = [3.5, -1.0, 2.0]\n",
     "controller.reference_model_rad_s[1]", "0.1 <= x <= 20"),
    ("[controller]\nki = [1.0, 0.0, 1.0]\n", "controller.ki[1]", "0.001 <= x <= 1000"),
    ("[controller]\npi_zeta = 3\n", "controller.pi_zeta", "0.1 <= x <= 2"),
    ("[adaptation]\ngamma = [1000.0, 2e6, 1000.0]\n", "adaptation.gamma[1]", "0 < x <= 1000000"),
    ('[adaptation]\nbasis = "rates"\n', "adaptation.basis", '"rates_angles"'),
    ("[adaptation]\nbasis_scale = 0\n", "adaptation.basis_scale", "0.001 <= x <= 10"),
    ("[adaptation]\nweight_limit = -1\n", "adaptation.weight_limit", "0 < x <= inf"),
    ('[adaptation]\nintegration = "rk4"\n', "adaptation.integration", '"euler"'),
    ("[tuner]\ntarget_pm_deg = 0.5\n", "tuner.target_pm_deg", "1 <= x < 90"),
    ("[tuner]\naxes = ['q', 'x']\n", "tuner.axes[1]", '"p", "q", "r"'),
    ("[tuner]\naxes = ['q', 'q']\n", "tuner.axes[1]", "repeated"),
    ("[tuner]\naxes = []\n", "tuner.axes", "one or more"),
    ("[trim]\nbank_deg = 85\n", "trim.bank_deg", "-80 <= x <= 80"),
    ('[atmosphere.turbulence]\nmodel = "kolmogorov"\n', "atmosphere.turbulence.model",
     '"none", "dryden", "tustin"'),
    ('[atmosphere.turbulence]\nseverity = "strong"\n', "atmosphere.turbulence.severity",
     '"light", "moderate", "severe", or an integer 1 <= x <= 7'),
    ("[atmosphere.turbulence]\nseverity = 8\n", "atmosphere.turbulence.severity",
     "or an integer 1 <= x <= 7"),
    ("[atmosphere.wind]\nspeed_kt = -5\n", "atmosphere.wind.speed_kt", "0 <= x <= 200"),
    ("[[atmosphere.gusts]]\nstart_s = 1\nmagnitude_fps = 10\nrise_s = -1\n",
     "atmosphere.gusts[0].rise_s", "0 <= x <= 600"),
    ('[sensors]\nmodel = "t2"\n', "sensors.model", '"ideal", "gtm_t2"'),
    ("[sensors]\nrate_noise_rad_s = -1e-3\n", "sensors.rate_noise_rad_s", "0 <= x <= 1"),
    ("[sensors]\nseed = -1\n", "sensors.seed", "0 <= x"),
    ("[limits]\nmax_bank_deg = 200\n", "limits.max_bank_deg", "0 < x <= 180"),
    ("[limits]\nmin_alpha_deg = 5\n", "limits.min_alpha_deg", "-90 <= x < 0"),
    ('[outputs]\nrerun = "web"\n', "outputs.rerun", '"off", "spawn", "serve", "save"'),
    ("duration_s = nan\n", "duration_s", "0 < x <= 3600"),
]


@pytest.mark.parametrize("text, key, allowed", OUT_OF_RANGE)
def test_out_of_range_is_refused_with_the_range(text, key, allowed):
    refused(fixed(text), "bad.toml", f"{key}: ", allowed)


def test_every_section_has_an_out_of_range_case():
    covered = {key.split(".")[0].split("[")[0] for _, key, _ in OUT_OF_RANGE if "." in key}
    tables = {t for t in schema() if t and "." not in t}  # the law tables have their own test
    assert covered >= tables - {"commands"}
    assert "commands" in covered


CROSS_FIELD = [
    ("duration_s = 10\n[damage]\nenabled = true\ntime_s = 10\n", "damage.time_s",
     "duration_s = 10"),
    ("rate_hz = 100\n[tuner]\nwindow_s = 0.015\n", "tuner.window_s",
     "rate_hz = 100", "at least two steps", ">= 0.02 s"),
    ("delay_s = 0.105\n", "delay_s", "rate_hz = 120", "12.6 steps", "0.1 s", "0.108333 s",
     "interpolate"),
    ("[trim]\nmach = 0.6\nkcas = 250\n", "trim.mach and trim.kcas are both given", "exactly one"),
    ("[tuner]\ngamma_min = 10\ngamma_max = 5\n", "tuner.gamma_max", "gamma_min = 10"),
    ("[tuner]\ngamma_min = 0\n", "tuner.gamma_min", "0 < x <= 1000000"),
    ("[tuner]\ngamma_max = -5\n", "tuner.gamma_max", "0 < x <= 1000000"),
    ("[limits]\nmin_altitude_ft = 20000\n", "limits.min_altitude_ft", "trim.altitude_ft = 15000"),
]


@pytest.mark.parametrize("case", CROSS_FIELD)
def test_cross_field_checks(case):
    text, *fragments = case
    refused(fixed(text), "bad.toml", *fragments)


def test_damage_time_is_free_when_there_is_no_damage():
    assert parse_scenario(FIXED + "duration_s = 1\n[damage]\ntime_s = 5\n").duration_s == 1.0


def test_delay_multiple_of_the_step_in_exact_mode():
    assert parse_scenario(FIXED, overrides=["delay_s=0.1"]).delay_steps == 12.0
    refused(FIXED, "delay_s", "override --set delay_s=0.105", "0.1 s",
            overrides=["delay_s=0.105"])


def test_missing_file_is_named():
    with pytest.raises(ScenarioError, match=r"no_such\.toml.*does not exist.*nominal\.toml"):
        load_scenario("no_such.toml")


def test_toml_syntax_error_names_the_line(tmp_path):
    f = tmp_path / "broken.toml"
    f.write_text('duration_s = 40.0\n[trim\naltitude_ft = 1\n')
    with pytest.raises(ScenarioError) as info:
        load_scenario(f)
    message = str(info.value)
    assert "broken.toml" in message and "not valid TOML" in message
    assert re.search(r"line 2", message), message


@pytest.mark.parametrize("override, fragment", [
    ("duration_s", "expected key=value"),
    ("controller..kp=1", "is not a key"),
    ("adaptation.gamma=[1.0, 2.0", "not a TOML value"),
    ("adaptation.gamma[5]=1.0", "index 5 is out of range"),
    ("adaptation.mode.x=1", "adaptation.mode is not a table"),
    ("duration_s=abc", "must be a number"),
])
def test_malformed_overrides(override, fragment):
    refused(FIXED, fragment, override.split("=")[0].strip() if "=" in override else override,
            overrides=[override])


def test_errors_are_user_errors():
    assert issubclass(ScenarioError, UserError)


# --- reachability of the target margin (uses the BLSA analysis) ---------------------------------


def test_unreachable_target_margin_is_refused():
    message = refused('adaptation.mode = "tuned"\n[tuner]\ntarget_pm_deg = 70\n',
                      "tuner.target_pm_deg", "70 deg", "axis q")
    assert re.search(r"65\.\d", message), message  # the limit (65.53 deg for the pitch gains)


def test_unreachable_target_in_an_override_and_on_every_tuned_axis():
    refused("", "tuner.target_pm_deg", "override --set tuner.target_pm_deg=70",
            overrides=["tuner.target_pm_deg=70"])
    # a reachable target for the default pitch gains is accepted on all three axes
    sc = parse_scenario('[tuner]\naxes = ["p", "q", "r"]\ntarget_pm_deg = 45\n')
    assert sc.tuner.axis_indices == (0, 1, 2)


def test_unreachable_target_is_not_checked_without_tuning():
    sc = parse_scenario('[adaptation]\nmode = "fixed"\n[tuner]\ntarget_pm_deg = 70\n')
    assert sc.tuner.target_pm_deg == 70.0


# --- the documentation --------------------------------------------------------------------------


def test_readme_documents_every_key():
    readme = (scenarios_dir() / "README.md").read_text()
    for table, keys in schema().items():
        for key in keys:
            assert f"`{key.name}`" in readme, f"{table}.{key.name} is not documented"
        if table and not table.startswith("commands"):
            assert f"`[{table}]`" in readme, f"[{table}] is not documented"
    assert "`[commands]`" in readme and "[[commands.q]]" in readme


def test_readme_key_tables_are_written_from_the_schema():
    from gtm_adaptive.scenario import docs

    readme = (scenarios_dir() / "README.md").read_text()
    assert docs.render(readme) == readme, (
        "scenarios/README.md is out of date: run python -m gtm_adaptive.scenario.docs --write")
    for table in schema():
        if table and table != "commands.<axis>":
            assert f"`[{table}]`" in readme


def test_to_toml_writes_plain_types():
    data = {"a": 1, "b": 1e-5, "c": "x \"y\"\n", "d": [1.0, 2.0], "e": True, "f": math.inf,
            "t": {"u": [], "v": [{"w": 1}, {"w": 2}], "s": {"z": "ok"}}}
    assert tomllib.loads(to_toml(data)) == data


def test_scenario_is_frozen():
    sc = parse_scenario(FIXED)
    assert isinstance(sc, Scenario)
    with pytest.raises(AttributeError):
        sc.duration_s = 1.0  # type: ignore[misc]
