"""The shipped damage-case scripts run in plain JSBSim (the jsbsim package's runner).

One script per case (``aircraft/gtm/scripts/damage_case_<name>.xml``): the aircraft trims at the
design point, the case happens at 2 s with every control held, the flight ends at 20 s.
"""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.paths import aircraft_dir, jsbsim_root
from gtm_adaptive.plant import damage

SCRIPTS = aircraft_dir() / "gtm" / "scripts"
DB = json.loads((aircraft_dir() / "gtm" / "data" / "gtm-aero-tables.json").read_text())


def runner() -> list[str]:
    """The ``jsbsim`` console script next to this interpreter (else its module)."""
    exe = shutil.which("jsbsim", path=str(Path(sys.executable).parent))
    return [exe] if exe else [sys.executable, "-m", "jsbsim.script"]


def fly(name: str, out: Path) -> tuple[str, dict[str, np.ndarray]]:
    script = SCRIPTS / f"damage_case_{name}.xml"
    proc = subprocess.run(
        [*runner(), f"--root={jsbsim_root()}", f"--script={script}", f"--outputpath={out}",
         "--nohighlight"],
        check=False, cwd=out, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    with open(out / f"damage_case_{name}.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {k.strip().removeprefix("/fdm/jsbsim/"): np.array([float(r[k]) for r in rows])
               for k in rows[0]}
    return proc.stdout, columns


@pytest.fixture(scope="module")
def flights(tmp_path_factory):
    out = tmp_path_factory.mktemp("jsbsim_scripts")
    return {name: fly(name, out) for name in damage.case_names()}


def test_there_is_one_script_per_case():
    assert sorted(p.stem for p in SCRIPTS.glob("damage_case_*.xml")) == sorted(
        f"damage_case_{n}" for n in damage.case_names())


@pytest.mark.slow
@pytest.mark.parametrize("name", damage.case_names())
def test_script_trims_and_damages_at_2_s(flights, name):
    stdout, c = flights[name]
    case = damage.get_case(name)
    assert "Trim successful" in stdout
    t, state = c["Time"], c[case.state_property]
    assert t[-1] == pytest.approx(20.0, abs=0.05)
    assert np.all(state[t < 1.99] == 0.0) and np.all(state[t > 2.01] == 1.0)
    assert np.all(c["damage/state"] == state)
    weight = c["inertia/weight-lbs"]
    dw = next(x for x in DB["damage_cases"] if x["case"] == case.number)["full_scale"]
    assert weight[t > 2.01][0] - weight[t < 1.99][-1] == pytest.approx(dw["dweight_lb"],
                                                                      rel=0.01)
    p, q = c["velocities/p-rad_sec"], c["velocities/q-rad_sec"]
    assert np.all(np.abs(p[t < 1.99]) < 1e-3) and np.all(np.abs(q[t < 1.99]) < 1e-3)
    # Controls held: the surfaces stay at their trim positions.
    for surface in ("elevator", "right-aileron", "rudder", "stabilizer"):
        assert np.ptp(c[f"fcs/{surface}-pos-rad"][t > 0.1]) < 1e-9


def at(c: dict[str, np.ndarray], key: str, t_s: float) -> float:
    return float(np.degrees(c[key][np.argmin(np.abs(c["Time"] - t_s))]))


@pytest.mark.slow
def test_rudder_loss_only_pitches_the_nose_down(flights):
    _, c = flights["rudder"]
    after = c["Time"] > 2.1
    assert np.max(np.abs(np.degrees(c["velocities/p-rad_sec"][after]))) < 0.01
    assert np.max(np.degrees(c["velocities/q-rad_sec"][after])) < 0.0
    assert at(c, "attitude/theta-rad", 20.0) < at(c, "attitude/theta-rad", 1.9) - 3.0


@pytest.mark.slow
def test_vertical_tail_loss_diverges_in_yaw(flights):
    _, c = flights["vertical_tail"]
    beta = np.abs([at(c, "aero/beta-rad", t) for t in (8.0, 12.0, 16.0)])
    assert beta[0] < 0.1 and beta[1] > 5 * beta[0] and beta[2] > 10.0


@pytest.mark.slow
@pytest.mark.parametrize("name", ["left_outboard_flap", "left_wingtip"])
def test_wing_damage_rolls_off_to_the_left(flights, name):
    _, c = flights[name]
    t, p = c["Time"], np.degrees(c["velocities/p-rad_sec"])
    assert np.all(p[(t > 2.1) & (t <= 4.0)] < 0.0)
    assert at(c, "velocities/p-rad_sec", 3.0) < -10.0
    assert at(c, "attitude/phi-rad", 4.0) < -20.0


@pytest.mark.slow
def test_left_elevator_loss_pitches_down_and_rolls_left(flights):
    _, c = flights["left_elevator"]
    assert at(c, "velocities/q-rad_sec", 3.0) < -1.0
    assert -60.0 < at(c, "attitude/phi-rad", 20.0) < -20.0


@pytest.mark.slow
def test_left_stabilizer_loss_pitches_down_hard(flights):
    _, c = flights["left_stabilizer"]
    assert at(c, "velocities/q-rad_sec", 3.0) < -3.0
    assert at(c, "attitude/theta-rad", 12.0) < -15.0
    assert at(c, "aero/alpha-rad", 4.0) < 0.0


# --- the turbulent damaged flight (tools/scenario_script.py) ----------------------------------


def _scenario_script_tool():
    import importlib.util

    root = Path(__file__).resolve().parents[2]
    sys.path.insert(0, str(root / "tools"))
    spec = importlib.util.spec_from_file_location("scenario_script",
                                                  root / "tools" / "scenario_script.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_turbulence_script_is_what_its_tool_writes():
    assert _scenario_script_tool().main(["--check"]) == 0, "run python tools/scenario_script.py"


def test_the_turbulent_damaged_flight_flies_in_plain_jsbsim(tmp_path):
    """The script of scenarios/turbulence_moderate.toml: trimmed in still air, then turbulence
    from the trim on, the T2 instruments measuring, the wing tip lost at 2 s."""
    from gtm_adaptive.plant.instruments import GTM_T2

    script = SCRIPTS / "turbulence_moderate.xml"
    proc = subprocess.run(
        [*runner(), f"--root={jsbsim_root()}", f"--script={script}", f"--outputpath={tmp_path}",
         "--nohighlight"], check=False, cwd=tmp_path, capture_output=True, text=True,
        timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "Trim successful" in proc.stdout
    with open(tmp_path / "turbulence_moderate.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    c = {k.strip().removeprefix("/fdm/jsbsim/"): np.array([float(r[k]) for r in rows])
         for k in rows[0]}
    t = c["Time"]
    assert t[-1] == pytest.approx(40.0, abs=0.05)
    assert c["atmosphere/turb-down-fps"][0] == 0.0 and np.std(c["atmosphere/turb-down-fps"]) > 2
    assert np.all(c["damage/state"][t < 1.99] == 0.0) and np.all(c["damage/state"][t > 2.1] == 1)
    err = np.degrees(c["sensors/q-rad_sec"] - c["velocities/q-rad_sec"])[t > 0.1]
    assert float(np.std(err)) == pytest.approx(GTM_T2["noise"]["q"], rel=0.15)
