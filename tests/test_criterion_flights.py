"""The stability criterion on the flights whose old verdicts were wrong: one verdict whatever the
flight length, transients flown on until decided, sensor noise judged against its own seed."""

from __future__ import annotations

import pytest

from gtm_adaptive.delay_margin import fly_judged, probe
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

ADJUSTED = scenarios_dir() / "damaged_metrics_driven.toml"
FIXED = scenarios_dir() / "damaged_fixed_gain.toml"
T2_NOISE = ["sensors.noise=true", "sensors.rate_noise_rad_s=0.00827",
            "sensors.angle_noise_rad=0.00054"]


def text(path, overrides=()) -> str:
    return load_scenario(path, overrides=list(overrides)).to_toml()


@pytest.mark.slow
@pytest.mark.parametrize("duration_s", [30, 35, 40, 50])
def test_sigma_mod_at_0_0333_s_has_one_verdict_whatever_the_flight_length(duration_s):
    # the old rule: stable in a 35 s flight, unstable in a 40 s one
    _, v, _ = fly_judged(text(FIXED, ["adaptation.law=sigma", f"duration_s={duration_s}"]),
                         "test", ["delay_s=0.03333333333"])
    assert not v.stable and v.kind in ("growing", "limit cycle"), v.reason


@pytest.mark.slow
def test_mrac_transient_at_0_025_s_is_flown_on_until_it_settles():
    _, v, _ = fly_judged(text(FIXED), "test", ["delay_s=0.025"])
    assert v.kind == "settled", v.reason
    assert v.judged_s > 45.0  # still decaying from about 0.4 deg/s at 40 s


@pytest.mark.slow
def test_t2_sensor_noise_is_not_instability():
    sc = text(ADJUSTED, T2_NOISE)
    ref = probe(sc, 0.0, "test", reference="self")
    assert ref.stable and ref.tail_rms_dps > 0.4  # noise alone: 0.48 deg/s
    _, _, env = fly_judged(sc, "test", ["delay_s=0"], reference="self")
    # 0.125 s: the old criterion's 0.503 deg/s crossed its 0.5 bound
    assert probe(sc, 0.125, "test", reference=env).stable
