"""A tolerated delay in disturbed air is a distribution over seeds: one search per seed, every
random draw seeded from it, the same numbers twice and with any number of workers."""

from __future__ import annotations

import json

import pytest

from gtm_adaptive.campaign.measures import measure_delay_margin
from gtm_adaptive.campaign.spec import CampaignError, parse_campaign
from gtm_adaptive.cli import main
from gtm_adaptive.delay_margin import search_seeds
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import SEED_KEYS, is_disturbed, load_scenario, seed_overrides

BASE = scenarios_dir() / "damaged_metrics_driven.toml"
NOISE = ["sensors.noise=true", "sensors.rate_noise_rad_s=0.00827",
         "sensors.angle_noise_rad=0.00054"]
# short flights and a coarse search: the point is the seeding, not the figure
CHEAP = [*NOISE, "duration_s=20"]


def test_seed_overrides_seed_every_random_draw_and_disturbed_air_is_recognised():
    assert [o.split("=")[0] for o in seed_overrides(5)] == list(SEED_KEYS)
    values = [int(o.split("=")[1]) for o in seed_overrides(5)]
    assert len(set(values)) == 2 and values != [int(o.split("=")[1]) for o in seed_overrides(6)]
    sc = load_scenario(BASE, overrides=[*NOISE, *seed_overrides(7)])
    assert sc.sensors.seed == int(seed_overrides(7)[1].split("=")[1]) and is_disturbed(sc)
    assert not is_disturbed(load_scenario(BASE))
    turbulent = load_scenario(scenarios_dir() / "turbulence_moderate.toml")
    assert is_disturbed(turbulent)
    assert not is_disturbed(load_scenario(BASE, overrides=[
        "atmosphere.wind.from_deg=90", "atmosphere.wind.speed_kt=20"]))


@pytest.mark.slow
def test_campaign_measure_and_command_give_the_same_numbers_with_any_workers():
    sc = load_scenario(BASE, overrides=CHEAP)
    got = measure_delay_margin(sc, 0.2, 0.4, seeds=2)  # workers=1 inside the task
    result = search_seeds(sc, [0, 1], resolution_s=0.2, max_delay_s=0.4, workers=2)
    want = result.summary()
    assert got["median_s"] == want["median_s"] == got["tolerated_delay_s"]
    assert got["per_seed"] == want["per_seed"] and got["n_seeds"] == 2
    assert want["p05_s"] <= want["median_s"] <= want["p95_s"]
    assert got["n_probes"] == sum(len(r.probes) for r in result.results)
    # every probe of a seed is judged against that seed's flight without added delay
    for seed, r in zip((0, 1), result.results):
        assert r.seed == seed and any(p.delay_s == 0.0 and p.stable for p in r.probes)


def test_cli_refuses_seeds_in_still_air(capsys):
    assert main(["delay-margin", str(BASE), "--seeds", "4", "--quiet", "--no-keep"]) == 2
    assert "--seeds: the scenario has no random input" in capsys.readouterr().err


@pytest.mark.parametrize("flag", [["--seeds", "0"], ["--seed-list", "1,x"],
                                  ["--seed-list", "1,1"]])
def test_cli_refuses_bad_seeds(capsys, flag):
    args = ["delay-margin", str(BASE), *flag, "--quiet", "--no-keep"]
    for o in NOISE:
        args += ["--set", o]
    assert main(args) == 2
    assert flag[0] in capsys.readouterr().err


def test_campaign_seeds_option_is_checked():
    text = f'scenario = "{BASE}"\nmeasure = ["delay_margin"]\n[delay_margin]\nseeds = 3\n'
    # a case in still air takes the option too: its measure is one search (a campaign may mix
    # still and disturbed cases and keeps one set of columns)
    assert parse_campaign(text, source="t.toml").cases()[0].scenario.sensors.noise is False
    noisy = text.replace("measure", f"set = {json.dumps(NOISE)}\nmeasure")
    c = parse_campaign(noisy, source="t.toml")
    assert c.cases()[0].scenario.sensors.noise
    assert c.measure_spec()["delay_margin"]["seeds"] == 3
    with pytest.raises(CampaignError, match="seeds"):
        parse_campaign(text.replace("seeds = 3", "seeds = 0.5"), source="t.toml")
    with pytest.raises(CampaignError, match=r"seeds: 1001 is out of range; allowed: 1 <= x <= 1000"):
        parse_campaign(text.replace("seeds = 3", "seeds = 1001"), source="t.toml")
