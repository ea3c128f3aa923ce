"""Scenario keys read from the registries: ``damage.case`` and ``adaptation.law`` with each law's
own table ``[adaptation.<law>]``. A law or a case registered here, in the test, is picked up by
the schema, the validation, the overrides, the writer and the documentation with no change to the
scenario package."""

from __future__ import annotations

import math
import sys
import types

import pytest

from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.fcc import laws
from gtm_adaptive.parameters import number
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.plant import damage
from gtm_adaptive.scenario import docs, parse_scenario, schema, to_toml

FIXED = 'adaptation.mode = "fixed"\n'  # dotted, so a text may add keys to [adaptation] dotted too


def refused(text: str, *fragments: str, overrides=()) -> str:
    with pytest.raises(ScenarioError) as info:
        parse_scenario(text, source="bad.toml", overrides=overrides)
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    return message


def register_law(monkeypatch, name: str, parameters: tuple, title: str = "a test law") -> None:
    """Register a law module ``name`` with ``parameters``, as a new law module would be."""
    module = types.ModuleType(f"scenario_test_law_{name}")
    module.NAME = name
    module.TITLE = title
    module.PARAMETERS = parameters
    module.LAW = type("Law", (), {})  # never flown here
    monkeypatch.setitem(sys.modules, module.__name__, module)
    # the registry forgets the law when the test ends
    monkeypatch.setattr(laws.LAWS, "_added", dict(laws.LAWS._added))
    monkeypatch.setattr(laws.LAWS, "_loaded", dict(laws.LAWS._loaded))
    laws.register_law(module.__name__)


OCM = (
    number(0.1, "Modification weight nu.", "", 0.0, 10.0, name="nu"),
    number(30.0, "A filter frequency.", "deg/s", 0.0, 1000.0, lo_open=True, name="omega_c_deg_s"),
)


@pytest.fixture
def ocm(monkeypatch):
    register_law(monkeypatch, "tocm", OCM, "optimal control modification")


# --- the defaults come from the registries -----------------------------------------------------


def test_the_defaults_are_the_registries_defaults():
    sc = parse_scenario(FIXED)
    assert sc.damage.case == damage.DEFAULT_CASE == "left_wingtip"
    assert sc.adaptation.law == laws.DEFAULT_LAW == "mrac"
    assert sc.adaptation.law_settings() == {}
    assert set(sc.adaptation.laws) == set(laws.law_names())
    resolved = sc.resolved()
    assert resolved["damage"]["case"] == "left_wingtip"
    assert resolved["adaptation"]["law"] == "mrac"
    assert "mrac" not in resolved["adaptation"]  # a law without keys writes no table


def test_the_case_is_one_of_the_registered_cases():
    refused(FIXED + '[damage]\ncase = "right_wingtip"\n', "damage.case",
            '"right_wingtip" is not allowed', '"left_wingtip"', 'did you mean "left_wingtip"')
    refused(FIXED + "[damage]\ncase = 4\n", "damage.case", "must be a string")


def test_a_registered_case_is_accepted_and_a_new_default_followed(monkeypatch):
    extra = damage.DamageCase("rudder_off", 1, "rudder lost", "damage/rudder-off")
    monkeypatch.setitem(damage.CASES, "rudder_off", extra)
    sc = parse_scenario(FIXED + '[damage]\nenabled = true\ncase = "rudder_off"\n')
    assert sc.damage.case == "rudder_off"
    assert parse_scenario(sc.to_toml()) == sc
    message = refused(FIXED + '[damage]\ncase = "tail_off"\n', "damage.case")
    assert '"rudder_off"' in message and '"left_wingtip"' in message
    monkeypatch.setattr(damage, "DEFAULT_CASE", "rudder_off")
    assert parse_scenario(FIXED).damage.case == "rudder_off"
    assert "rudder_off" in docs.generated_blocks()["keys"]


def test_the_law_is_one_of_the_registered_laws():
    refused('[adaptation]\nmode = "fixed"\nlaw = "l2"\n', "adaptation.law", '"l2" is not allowed',
            'one of "mrac"')
    refused(FIXED, "adaptation.law", "override --set adaptation.law=mrca", 'did you mean "mrac"',
            overrides=["adaptation.law=mrca"])


def test_mrac_has_an_empty_table_that_refuses_keys():
    refused(FIXED + "[adaptation.mrac]\nnu = 1\n", "adaptation.mrac.nu", "unknown key",
            "allowed keys in [adaptation.mrac]: (none)")
    assert parse_scenario(FIXED + "[adaptation.mrac]\n").adaptation.law_settings("mrac") == {}


# --- a law with keys of its own, registered in the test ----------------------------------------


def test_a_registered_law_is_selectable_and_its_keys_default(ocm):
    sc = parse_scenario(FIXED)
    assert sc.adaptation.law == "mrac"
    # every registered law's keys are accepted and defaulted, whichever law is selected
    assert sc.adaptation.law_settings("tocm") == {"nu": 0.1, "omega_c_deg_s": 30.0}
    assert sc.resolved()["adaptation"]["tocm"] == {"nu": 0.1, "omega_c_deg_s": 30.0}
    sc = parse_scenario('[adaptation]\nmode = "fixed"\nlaw = "tocm"\n[adaptation.tocm]\nnu = 0.5\n')
    settings = sc.adaptation.law_settings()
    assert settings == {"nu": 0.5, "omega_c_deg_s": 30.0} and settings["nu"] == 0.5
    assert settings.nu == 0.5
    assert settings.omega_c_rad_s == pytest.approx(math.radians(30.0))  # the radian twin
    with pytest.raises(KeyError, match="tocm"):
        sc.adaptation.law_settings("l2")


def test_a_laws_keys_are_set_from_the_command_line(ocm):
    sc = parse_scenario(FIXED, overrides=["adaptation.law=tocm", "adaptation.tocm.nu=0.5"])
    assert sc.adaptation.law == "tocm" and sc.adaptation.law_settings()["nu"] == 0.5
    refused(FIXED, "adaptation.tocm.nu", "override --set adaptation.tocm.nu=20",
            "0 <= x <= 10", overrides=["adaptation.tocm.nu=20"])


@pytest.mark.parametrize("text, fragments", [
    ("[adaptation.tocm]\nnu = -1\n", ("adaptation.tocm.nu", "-1 is out of range", "0 <= x <= 10")),
    ("[adaptation.tocm]\nnu = inf\n", ("adaptation.tocm.nu", "inf is out of range")),
    ("[adaptation.tocm]\nomega_c_deg_s = 0\n", ("adaptation.tocm.omega_c_deg_s",
                                                "0 < x <= 1000 (deg/s)")),
    ('[adaptation.tocm]\nnu = "big"\n', ("adaptation.tocm.nu", "must be a number")),
    ("[adaptation.tocm]\nnuu = 1\n", ("adaptation.tocm.nuu", "unknown key",
                                     "allowed keys in [adaptation.tocm]: nu, omega_c_deg_s",
                                     'did you mean "nu"')),
    ("adaptation.tocm = 1\n", ("adaptation.tocm", "must be a table")),
    ("[adaptation.l2]\nx = 1\n", ("adaptation.l2", "unknown key",
                                   "the tables of mrac, sigma, emod, projection, ocm, l1, tocm")),
])
def test_a_laws_keys_are_checked(ocm, text, fragments):
    refused(FIXED + text, "bad.toml", *fragments)


def test_a_laws_table_round_trips_and_is_documented(ocm):
    sc = parse_scenario('[adaptation]\nmode = "fixed"\nlaw = "tocm"\n[adaptation.tocm]\nnu = 2\n')
    text = sc.to_toml()
    assert "[adaptation.tocm]\nnu = 2.0\nomega_c_deg_s = 30.0\n" in text
    assert parse_scenario(text) == sc
    assert parse_scenario(to_toml(sc.resolved())).resolved() == sc.resolved()
    assert [k.name for k in schema()["adaptation.tocm"]] == ["nu", "omega_c_deg_s"]
    block = docs.generated_blocks()["keys"]
    assert "#### `[adaptation.tocm]`: optimal control modification" in block
    assert "| `nu` | Modification weight nu. | – | `0.1` | 0 ≤ x ≤ 10 |" in block
    # the shipped README lists today's registry only, so it now needs regenerating
    readme = (scenarios_dir() / "README.md").read_text()
    assert docs.render(readme) != readme


def test_a_law_named_like_a_shared_key_is_a_fault_of_the_law(monkeypatch):
    register_law(monkeypatch, "gamma", ())
    with pytest.raises(ValueError, match=r"'gamma'.*also a key of \[adaptation\]"):
        parse_scenario(FIXED)


def test_a_law_default_outside_its_range_is_a_fault_of_the_law(monkeypatch):
    register_law(monkeypatch, "bad", (number(20.0, "weight", "", 0.0, 10.0, name="nu"),))
    with pytest.raises(ValueError, match=r"'bad'.*nu has the default 20, outside its range"):
        parse_scenario(FIXED)


def test_a_target_the_law_holds_only_outside_the_gain_bounds_is_refused():
    """OCM's margin rises again at very high gain (to 89.8 deg for nu = 0.1): 70 deg is within
    its limit but needs a gain far above tuner.gamma_max; the flight would sit at a bound."""
    from gtm_adaptive.errors import ScenarioError
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import load_scenario

    path = scenarios_dir() / "damaged_metrics_driven.toml"
    with pytest.raises(ScenarioError, match=r"tuner.target_pm_deg.*ocm law reaches it only "
                                            r"with a gain outside \[tuner.gamma_min"):
        load_scenario(path, ["adaptation.law=ocm", "tuner.target_pm_deg=70"])
    for law in ("mrac", "sigma", "emod", "projection", "ocm", "l1"):
        load_scenario(path, [f"adaptation.law={law}"])  # 45 deg is held by every law
