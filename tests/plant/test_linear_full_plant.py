"""``--plant linear-full``: the full linear model flown by the FCC, against the JSBSim aircraft."""

from __future__ import annotations

import numpy as np
import pytest

from gtm_adaptive import assembly
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.plant import FlightCondition
from gtm_adaptive.plant.aircraft import JSBSimAircraft
from gtm_adaptive.plant.damage import Damage
from gtm_adaptive.plant.linear_full import LinearFullPlant
from gtm_adaptive.scenario import load_scenario

CONDITION = FlightCondition(15000.0, 0.6)
SCENARIO = "scenarios/damaged_metrics_driven.toml"


def test_it_is_a_plant_of_the_flight():
    assert "linear-full" in assembly.PLANTS
    sc = load_scenario(SCENARIO, ["duration_s=3"])
    plant = assembly.make_plant(sc, "linear-full")
    assert isinstance(plant, LinearFullPlant) and plant.name == "linear-full"


@pytest.mark.slow
def test_held_at_its_trim_it_stays_there_and_the_damage_moves_it_as_jsbsim_does():
    """Open loop, the trim commands held: the undamaged model stays at its trim; from the
    wing-tip loss at 0.5 s the aircraft rolls left, on the model as on JSBSim."""
    dmg = Damage.named("left_wingtip")
    dt, n, k_dmg = 1.0 / 120.0, 180, 60
    lin = LinearFullPlant(assembly.full_model(CONDITION), dt, 20.0,
                          damaged=assembly.full_model(CONDITION, dmg), damage_time_s=0.5,
                          severity=1.0)
    jsb = JSBSimAircraft(dt=dt, condition=CONDITION, damage=dmg, damage_time_s=0.5)
    rows = {}
    for name, plant in (("linear", lin), ("jsbsim", jsb)):
        out = [plant.reset()[:len(AIRCRAFT.fields)].copy()]  # the row is refilled each step
        trim = np.array(assembly.nominal_model(load_scenario(SCENARIO)).delta_trim_rad)
        for _ in range(n):
            out.append(plant.step(trim)[:len(AIRCRAFT.fields)].copy())
        rows[name] = np.array(out)
    p = AIRCRAFT.index("p_rad_s")
    before = rows["linear"][:k_dmg]
    assert np.max(np.abs(before[:, :3])) < 1e-9  # at the trim, nothing moves
    assert rows["linear"][0, AIRCRAFT.index("alpha_rad")] == pytest.approx(
        rows["jsbsim"][0, AIRCRAFT.index("alpha_rad")], abs=1e-9)
    # one second after the damage: both roll left at about the same rate
    p_lin, p_jsb = rows["linear"][-1, p], rows["jsbsim"][-1, p]
    assert p_jsb < -0.01 and p_lin < -0.01
    assert p_lin == pytest.approx(p_jsb, rel=0.25)
    assert rows["linear"][-1, AIRCRAFT.index("damage_norm")] == 1.0


@pytest.mark.slow
def test_the_fcc_flies_it_with_every_state_free():
    sc = load_scenario(SCENARIO, ["duration_s=12"])
    full = Flight(sc, plant="linear-full")
    assert full.run().status == "completed"
    jsb = Flight(sc)
    jsb.run()
    alpha = full.data.column(AIRCRAFT, "alpha_rad")
    assert np.ptp(alpha) > 1e-3  # the rate plant holds alpha; this one does not
    # the damaged aircraft's roll, as the FCC holds it, is about JSBSim's
    for name in ("phi_rad", "p_rad_s"):
        a, b = full.data.column(AIRCRAFT, name), jsb.data.column(AIRCRAFT, name)
        assert np.sqrt(np.mean((a - b) ** 2)) < 0.3 * np.sqrt(np.mean(b ** 2)), name


@pytest.mark.slow
def test_the_finless_aircraft_departs_in_sideslip_on_the_model_as_on_jsbsim():
    sc = load_scenario(SCENARIO, ["damage.case=vertical_tail", "duration_s=30"])
    ends = {}
    for plant in ("jsbsim", "linear-full"):
        st = Flight(sc, plant=plant).run()
        assert st.status == "departed" and "sideslip" in st.reason, plant
        ends[plant] = st.t_end_s
    assert ends["linear-full"] == pytest.approx(ends["jsbsim"], abs=2.0)
