"""The six damage cases inside the aircraft: arming, mass properties, lost surfaces, split tail.

Mass figures are the release's full-scale increments (``full_scale`` in
``aircraft/gtm/data/gtm-aero-tables.json``): weight, CG shift in body axes (forward, right,
down) and the change of the inertia about the CG, products as integrals over body axes.
"""

from __future__ import annotations

import json
import math
import shutil
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from gtm_adaptive.paths import aircraft_dir
from gtm_adaptive.plant import FlightCondition, aero_coefficients, damage, load_fdm, set_condition

DB = json.loads((aircraft_dir() / "gtm" / "data" / "gtm-aero-tables.json").read_text())
CONDITION = FlightCondition(15000.0, 0.6)
#: The release's last digits at full scale (the T2's 0.001 in and 1e-5 slug ft2 scaled by
#: 1/0.055 and 0.6295/0.055^5): the floor of the 1 % tolerance for entries near zero.
CG_FLOOR_IN = 0.001 / 0.055
INERTIA_FLOOR = 1e-5 * 0.6295 / 0.055 ** 5


def mass_state(fdm) -> np.ndarray:
    """Weight, CG (body axes: forward, right, down), Ixx, Iyy, Izz, Ixz, Iyz, Ixy (integrals)."""
    i = {n: fdm[f"inertia/{n}-slugs_ft2"] for n in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
    # JSBSim reports Ixy and Iyz as the integrals of x y dm and y z dm, Ixz negated.
    return np.array([fdm["inertia/weight-lbs"], -fdm["inertia/cg-x-in"], fdm["inertia/cg-y-in"],
                     -fdm["inertia/cg-z-in"], i["ixx"], i["iyy"], i["izz"], -i["ixz"], i["iyz"],
                     i["ixy"]])


def figures(case: int) -> np.ndarray:
    f = next(c for c in DB["damage_cases"] if c["case"] == case)["full_scale"]
    return np.array([f["dweight_lb"], *f["dcg_in"], *f["dinertia_slugft2_Ixx_Iyy_Izz_Ixz_Iyz_Ixy"]])


def tolerance(expected: np.ndarray) -> np.ndarray:
    floor = np.array([0.0] + [CG_FLOOR_IN] * 3 + [INERTIA_FLOOR] * 6)
    return np.maximum(0.01 * np.abs(expected), floor)


def armed(case: damage.DamageCase | None, *, severity: float = 1.0, trigger_s=-1.0):
    fdm = load_fdm()
    damage.arm(fdm, damage.Damage(case, severity) if case is not None else None, trigger_s)
    set_condition(fdm, CONDITION)
    return fdm


#: The release's six cases, as the registry names and numbers them.
RELEASE = {"rudder": 1, "vertical_tail": 2, "left_outboard_flap": 3, "left_wingtip": 4,
           "left_elevator": 5, "left_stabilizer": 6}


def test_the_registry_carries_the_release_cases_each_with_its_data():
    assert {n: damage.get_case(n).number for n in RELEASE} == RELEASE
    assert damage.get_case("left_wingtip").state_property == "damage/left-wingtip-loss"
    numbers = [damage.get_case(n).number for n in damage.case_names()]
    assert numbers == sorted(set(numbers)) and numbers[0] >= 1  # release order, one each
    assert len({c.state_property for c in damage.CASES.values()}) == len(damage.CASES)
    assert all(name == c.name for name, c in damage.CASES.items())
    assert damage.DEFAULT_CASE in damage.CASES
    data = {c["case"] for c in DB["damage_cases"]}
    assert set(numbers) <= data, "every registered case needs its entry in the data file"


@pytest.mark.parametrize("name", damage.case_names())
def test_each_case_reports_itself_and_only_itself(name):
    case = damage.get_case(name)
    fdm = armed(case, severity=0.7, trigger_s=0.05)
    states = [c.state_property for c in damage.CASES.values()]
    assert all(fdm[s] == 0.0 for s in states) and fdm[damage.STATE] == 0.0  # before
    while fdm.get_sim_time() < 0.1:
        fdm.run()
    assert fdm[case.state_property] == pytest.approx(0.7)
    assert fdm[damage.STATE] == pytest.approx(0.7)
    assert all(fdm[s] == 0.0 for s in states if s != case.state_property)


def test_without_a_case_command_the_trigger_arms_the_default_case():
    fdm = load_fdm()
    fdm[damage.TRIGGER_TIME] = -1.0
    set_condition(fdm, CONDITION)
    assert fdm[damage.CASE_CMD] == damage.get_case(damage.DEFAULT_CASE).number
    assert fdm[damage.get_case(damage.DEFAULT_CASE).state_property] == 1.0
    none = armed(None)
    assert none[damage.STATE] == 0.0


def test_nominal_aircraft_is_symmetric():
    fdm = armed(None)
    s = mass_state(fdm)
    assert s[0] == pytest.approx(218500.0, abs=1e-3)
    assert abs(s[2]) < 1e-6  # CG on the centre line
    assert abs(s[8]) < 1e-3 and abs(s[9]) < 1e-3  # no Iyz, Ixy


@pytest.mark.parametrize("name", damage.case_names())
def test_mass_cg_and_inertia_change_as_published(name):
    case = damage.get_case(name)
    fdm = armed(case, trigger_s=None)
    before = mass_state(fdm)
    damage.arm(fdm, damage.Damage(case), trigger_time_s=-1.0)
    fdm.run_ic()
    got = mass_state(fdm) - before
    expected = figures(case.number)
    assert np.all(np.abs(got - expected) <= tolerance(expected)), np.c_[got, expected]


def test_half_severity_gives_about_half_the_mass_change():
    case = damage.get_case("vertical_tail")
    base = mass_state(armed(None))
    half = mass_state(armed(case, severity=0.5)) - base
    expected = 0.5 * figures(case.number)
    assert half[0] == pytest.approx(expected[0], rel=1e-9)
    big = np.abs(expected) > 100 * tolerance(expected)
    np.testing.assert_allclose(half[big], expected[big], rtol=0.03)


def _system_outputs(channels: tuple[str, ...]) -> list[str]:
    """Every property the damage system's ``channels`` write: their components and outputs."""
    system = ET.parse(aircraft_dir() / "gtm" / "Systems" / "damage.xml").getroot()
    out = []
    for channel in system.iter("channel"):
        if channel.get("name") in channels:
            for component in channel:
                out += [component.get("name")] + [o.text.strip() for o in component.iter("output")]
    return out


#: Everything the damage system writes: case states, lost surfaces, point masses.
DAMAGE_OUTPUTS = _system_outputs(("Damage cases", "Lost surfaces", "Mass"))


def test_the_damage_outputs_are_the_cases_the_lost_surfaces_and_the_point_masses():
    assert {c.state_property for c in damage.CASES.values()} | {damage.STATE} <= set(
        DAMAGE_OUTPUTS)
    assert "damage/left-aileron-effectiveness" in DAMAGE_OUTPUTS
    fdm = armed(None)
    count = next(i for i in range(1000) if not fdm.get_property_manager().hasNode(
        f"inertia/pointmass-weight-lbs[{i}]"))
    assert count >= 20
    assert {f"inertia/pointmass-weight-lbs[{i}]" for i in range(2, count)} <= set(DAMAGE_OUTPUTS)
    assert {f"inertia/pointmass-location-{a}-inches[{i}]" for a in "XYZ" for i in (0, 1)} <= set(
        DAMAGE_OUTPUTS)


def damage_outputs(fdm) -> list[float]:
    return [fdm[p] for p in DAMAGE_OUTPUTS] + list(mass_state(fdm))


def test_the_damage_system_runs_only_when_its_arming_changes():
    fdm = armed(damage.get_case("left_elevator"), trigger_s=0.05)
    assert fdm["damage/update"] == 0.0  # the initial conditions ran it; nothing changed since
    fdm.run()
    assert fdm["damage/update"] == 0.0
    while fdm.get_sim_time() < 0.05:
        fdm.run()
    assert fdm["damage/update"] == 1.0  # the step that reached the trigger
    fdm.run()
    assert fdm["damage/update"] == 0.0 and fdm["damage/left-elevator-loss"] == 1.0


@pytest.mark.parametrize("change", ["cancel", "other case", "severity"])
def test_a_change_of_arming_gives_the_outputs_of_an_aircraft_armed_so_from_the_start(change):
    fdm = armed(damage.get_case("vertical_tail"), trigger_s=-1.0)
    if change == "cancel":
        fdm[damage.TRIGGER_TIME] = 1.0e9
        fresh = armed(None)
    elif change == "other case":
        fdm[damage.CASE_CMD] = 6.0
        fresh = armed(damage.get_case("left_stabilizer"), trigger_s=-1.0)
    else:
        fdm[damage.SEVERITY_CMD] = 0.25
        fresh = armed(damage.get_case("vertical_tail"), severity=0.25, trigger_s=-1.0)
    for _ in range(2):  # JSBSim's mass balance runs before the systems: one step later
        fdm.run()
        fresh.run()
    assert damage_outputs(fdm) == damage_outputs(fresh)  # to the bit


# --- lost surfaces ----------------------------------------------------------------------------

SURFACES = {  # test offsets added after the actuators of the surfaces a case can lose
    "rudder": "fcs/rudder-test-offset-rad",
    "left aileron": "fcs/left-aileron-test-offset-rad",
    "left elevator": "fcs/left-elevator-test-offset-rad",
    "left stabilizer": "fcs/left-stabilizer-test-offset-rad",
}
#: (case, surface) for every surface a registered case loses that the clean aircraft deflects:
#: it has no flaps deployed, so a lost flap has nothing to deflect.
LOST = [(name, surface) for name in damage.case_names()
        for surface in next(c for c in DB["damage_cases"]
                            if c["case"] == damage.get_case(name).number)["surfaces_lost"]
        if "flap" not in surface]
LOADS = [f"forces/fb{a}-aero-lbs" for a in "xyz"] + [f"moments/{a}-aero-lbsft" for a in "lmn"]


def test_every_lost_surface_has_a_test_offset():
    assert {s for _, s in LOST} <= set(SURFACES), "a lost surface needs its test offset"
    assert ("left_wingtip", "left aileron") in LOST and ("left_stabilizer", "left elevator") in LOST


@pytest.mark.parametrize("damaged", [False, True], ids=["before", "after"])
@pytest.mark.parametrize(("name", "surface"), LOST, ids=[f"{n}-{s}" for n, s in LOST])
def test_lost_surface_acts_until_the_damage_and_not_after(name, surface, damaged):
    fdm = armed(damage.get_case(name), trigger_s=-1.0 if damaged else None)
    fdm.suspend_integration()

    def loads(offset_rad: float) -> np.ndarray:
        fdm[SURFACES[surface]] = offset_rad
        fdm.run()
        return np.array([fdm[n] for n in LOADS])

    down, up = loads(0.1), loads(-0.1)
    if damaged:
        np.testing.assert_allclose(down, up, rtol=1e-12, atol=1e-6)
    else:  # 11 deg of the surface moves the loads by thousands of lbf or lbf ft
        assert np.max(np.abs(down - up)) > 1.0e3


def _deflect(fdm, elevator_rad: float = 0.0, left_offset_rad: float = 0.0):
    """Elevator command through the actuators (trim mode passes it through) and a left offset."""
    fdm["fcs/elevator-cmd-norm"] = elevator_rad / fdm["fcs/elevator-cmd-max-rad"]
    fdm["fcs/left-elevator-test-offset-rad"] = left_offset_rad
    fdm.set_trim_status(True)
    fdm.run()
    fdm.set_trim_status(False)
    return aero_coefficients(fdm)


def test_split_elevator_each_half_half_the_pitch_and_its_own_roll():
    fdm = armed(None)
    fdm.suspend_integration()
    d = math.radians(5.0)
    zero = _deflect(fdm)
    both = _deflect(fdm, elevator_rad=d)
    left = _deflect(fdm, left_offset_rad=d)
    cm_elev = -0.0322  # per deg at alpha 4 deg, the whole elevator (figures)
    assert fdm["aero/alpha-deg"] == pytest.approx(4.0, abs=1e-9)
    assert both.Cm - zero.Cm == pytest.approx(cm_elev * 5.0, rel=1e-6)
    assert left.Cm - zero.Cm == pytest.approx(0.5 * (both.Cm - zero.Cm), rel=1e-9)
    assert abs(both.Cl - zero.Cl) < 1e-12  # the two halves' rolls cancel
    arm_ft = fdm["aero/elevator-half-arm-ft"]
    assert left.Cl - zero.Cl == pytest.approx(0.5 * (both.CL - zero.CL) * arm_ft / 124.5,
                                              rel=1e-6)
    assert left.Cl - zero.Cl > 0  # the left half's lift rolls right
    assert fdm["fcs/elevator-pos-rad"] == pytest.approx(0.5 * d)


def test_without_its_left_half_the_elevator_pitches_half_and_rolls():
    intact = armed(None)
    lost = armed(damage.get_case("left_elevator"))
    for fdm in (intact, lost):
        fdm.suspend_integration()
    d = math.radians(5.0)
    di = (_deflect(intact, elevator_rad=d), _deflect(intact))
    dl = (_deflect(lost, elevator_rad=d), _deflect(lost))
    pitch_i, pitch_l = di[0].Cm - di[1].Cm, dl[0].Cm - dl[1].Cm
    assert pitch_l == pytest.approx(0.5 * pitch_i, rel=0.01)
    assert dl[0].Cl - dl[1].Cl < -1e-3  # trailing edge down on the right: rolls left


def test_without_its_left_half_the_stabilizer_pitches_half_and_rolls():
    def stab_effect(fdm):
        fdm.suspend_integration()
        out = []
        for cmd in (0.2, 0.0):
            fdm["fcs/pitch-trim-cmd-norm"] = cmd
            fdm.set_trim_status(True)
            fdm.run()
            fdm.set_trim_status(False)
            out.append(aero_coefficients(fdm))
        return out[0].Cm - out[1].Cm, out[0].Cl - out[1].Cl

    pitch_i, roll_i = stab_effect(armed(None))
    pitch_l, roll_l = stab_effect(armed(damage.get_case("left_stabilizer")))
    assert pitch_i < -0.05 and abs(roll_i) < 1e-12
    assert pitch_l == pytest.approx(0.5 * pitch_i, rel=0.01)
    assert roll_l < -1e-3


def _tool(name: str):
    """The generator ``tools/<name>.py`` as a module."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        name, aircraft_dir().parent / "tools" / f"{name}.py")
    tool = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = tool  # a dataclass looks its module up
    spec.loader.exec_module(tool)
    return tool


def test_the_generated_mass_model_is_the_tools_solution():
    tool = _tool("gtm_mass_cases")
    gtm, dmg = tool.render(tool.solve(DB))
    assert gtm == tool.GTM_XML.read_text(), "run python tools/gtm_mass_cases.py"
    assert dmg == tool.DAMAGE_XML.read_text(), "run python tools/gtm_mass_cases.py"


def test_the_case_channel_and_the_scripts_are_the_registrys():
    tool = _tool("gtm_damage_cases")
    rendered = tool.render()
    assert sorted(p.name for p, text in rendered.items() if text is not None) == sorted(
        ["damage.xml"] + [f"damage_case_{n}.xml" for n in damage.case_names()])
    assert tool.stale(rendered) == [], "run python tools/gtm_damage_cases.py"


def test_the_case_tool_finds_a_stale_file_and_rewrites_it(tmp_path, monkeypatch, capsys):
    tool = _tool("gtm_damage_cases")
    gtm = tmp_path / "aircraft" / "gtm"
    shutil.copytree(tool.AIRCRAFT / "Systems", gtm / "Systems")
    shutil.copytree(tool.SCRIPTS, gtm / "scripts")
    monkeypatch.setattr(tool, "ROOT", tmp_path)
    monkeypatch.setattr(tool, "DAMAGE_XML", gtm / "Systems" / "damage.xml")
    monkeypatch.setattr(tool, "SCRIPTS", gtm / "scripts")
    assert tool.main(["--check"]) == 0
    good = {p: p.read_text() for p in [tool.DAMAGE_XML, *tool.SCRIPTS.iterdir()]}
    wingtip = tool.SCRIPTS / "damage_case_left_wingtip.xml"
    wingtip.write_text(wingtip.read_text().replace('"damage/case-cmd" value="4"',
                                                   '"damage/case-cmd" value="5"'))
    tool.DAMAGE_XML.write_text(tool.DAMAGE_XML.read_text().replace("case-cmd EQ 6",
                                                                   "case-cmd EQ 7"))
    gone = tool.SCRIPTS / "damage_case_no_such_case.xml"
    gone.write_text(wingtip.read_text())
    capsys.readouterr()
    assert tool.main(["--check"]) == 1
    out = capsys.readouterr().out
    assert all(p.name in out for p in (wingtip, tool.DAMAGE_XML, gone)), out
    assert tool.main([]) == 0
    assert not gone.exists()
    assert {p: p.read_text() for p in [tool.DAMAGE_XML, *tool.SCRIPTS.iterdir()]} == good
    assert tool.main(["--check"]) == 0
