"""The actuator settings a scenario writes really change the aircraft's surface response."""

import math

import pytest

from gtm_adaptive.plant import FlightCondition, load_fdm, trim


def elevator_after(seconds, **props):
    fdm = load_fdm(1 / 120)
    for name, value in props.items():
        fdm[name] = value
    trim(fdm, FlightCondition())
    start = fdm["fcs/elevator-pos-rad"]
    fdm["fcs/elevator-cmd-norm"] = 0.2  # 6 deg trailing edge down
    for _ in range(round(seconds * 120)):
        fdm.run()
    return fdm["fcs/elevator-pos-rad"] - start


def test_actuator_bandwidth_property_sets_the_lag():
    target = 0.2 * math.radians(30)
    no_rate_limit = {"fcs/elevator-rate-limit-rad_s": 100.0}
    slow = elevator_after(0.1, **{"fcs/actuator-bandwidth-rad_s": 5.0}, **no_rate_limit)
    fast = elevator_after(0.1, **{"fcs/actuator-bandwidth-rad_s": 100.0}, **no_rate_limit)
    # first order: 1 - exp(-C t) of the step after t = 0.1 s
    assert slow == pytest.approx(target * (1 - math.exp(-0.5)), rel=0.05)
    assert fast == pytest.approx(target, rel=0.01)


def test_rate_limit_property_sets_the_rate():
    moved = elevator_after(0.05, **{"fcs/actuator-bandwidth-rad_s": 1000.0,
                                    "fcs/elevator-rate-limit-rad_s": math.radians(20)})
    assert moved == pytest.approx(math.radians(20) * 0.05, rel=0.05)
