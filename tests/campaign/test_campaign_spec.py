"""Campaign files: axes, combinations, case validation and digests, refusals (no flights)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gtm_adaptive.campaign import spec as spec_module
from gtm_adaptive.campaign.spec import CampaignError, parse_campaign
from gtm_adaptive.cli import main
from gtm_adaptive.commands import delay_margin as dm_command
from gtm_adaptive.paths import scenarios_dir

BASE = scenarios_dir() / "damaged_metrics_driven.toml"


def campaign(text: str, tmp_path=None):
    return parse_campaign(f'scenario = "{BASE}"\n' + text, source="test.toml")


def test_grid_is_every_combination_first_axis_slowest():
    c = campaign("""
measure = ["fly", "delay_margin"]
[[axes]]
key = "damage.severity"
values = [0.0, 0.5, 1.0]
[[axes]]
key = "adaptation.mode"
values = ["tuned", "fixed"]
""")
    cases = c.cases()
    assert [tuple(k.values.values()) for k in cases] == [
        (0.0, "tuned"), (0.0, "fixed"), (0.5, "tuned"), (0.5, "fixed"), (1.0, "tuned"),
        (1.0, "fixed")]
    assert cases[3].overrides == ("damage.severity=0.5", 'adaptation.mode="fixed"')
    assert cases[3].scenario.damage.severity == 0.5
    assert cases[3].scenario.adaptation.mode == "fixed"
    assert len({k.id for k in cases}) == 6
    assert c.measure_spec()["delay_margin"] == {"resolution_s": 0.005, "max_delay_s": 0.5,
                                                "plant": "jsbsim"}


def test_delay_margin_defaults_are_the_commands():
    assert spec_module.DEFAULT_RESOLUTION_S == dm_command.DEFAULT_RESOLUTION_S
    assert spec_module.DEFAULT_MAX_DELAY_S == dm_command.DEFAULT_MAX_DELAY_S
    assert spec_module.MAX_DELAY_LIMIT_S == dm_command.MAX_DELAY_LIMIT_S


def test_ranges_by_step_and_count_and_all_choices():
    c = campaign("""
[[axes]]
key = "damage.severity"
start = 0.0
stop = 1.0
step = 0.1
[[axes]]
key = "trim.altitude_ft"
start = 10000
stop = 20000
count = 3
[[axes]]
key = "adaptation.law"
values = "all"
""")
    sev, alt, law = c.axes
    assert sev.values == (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
    assert alt.values == (10000.0, 15000.0, 20000.0)
    from gtm_adaptive.fcc.laws import law_names

    assert law.values == tuple(law_names())
    assert len(c.cases()) == 11 * 3 * len(law_names())


def test_digest_depends_on_the_resolved_scenario_and_the_measures_only():
    a = campaign('set = ["duration_s=10"]\n[[axes]]\nkey = "delay_s"\nvalues = [0.0]\n')
    b = campaign('[[axes]]\nkey = "duration_s"\nvalues = [10.0]\n')
    c = campaign('measure = ["fly", "margins"]\n[[axes]]\nkey = "duration_s"\nvalues = [10.0]\n')
    assert a.cases()[0].id == b.cases()[0].id  # same flight, however it is reached
    assert c.cases()[0].id != b.cases()[0].id


def test_keep_logs_is_off_by_default_and_leaves_the_cases_as_they_are():
    axis = '[[axes]]\nkey = "damage.severity"\nvalues = [0.0, 1.0]\n'
    plain, kept = campaign(axis), campaign("keep_logs = true\n" + axis)
    assert plain.keep_logs is False and kept.keep_logs is True
    assert kept.to_dict()["keep_logs"] is True
    # the same flights measured the same way: the same cases, for --resume
    assert [c.id for c in kept.cases()] == [c.id for c in plain.cases()]


def test_keep_logs_wrong_type_says_what_is_allowed(tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text(f'scenario = "{BASE}"\nkeep_logs = "yes"\n')
    assert main(["campaign", str(path), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert 'bad.toml: keep_logs: must be a boolean (true or false), got string "yes"' in err


def test_keep_logs_flag_without_a_fly_measure_is_refused(tmp_path, capsys):
    path = tmp_path / "c.toml"
    path.write_text(f'scenario = "{BASE}"\nmeasure = ["margins"]\n')
    assert main(["campaign", str(path), "--out", str(tmp_path / "out"), "--keep-logs"]) == 2
    err = capsys.readouterr().err
    assert "--keep-logs" in err and '"fly"' in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_same_resolved_case_twice_is_one_case():
    c = campaign('[[axes]]\nkey = "duration_s"\nvalues = [10.0, 10, 12.0]\n')
    assert [k.values["duration_s"] for k in c.cases()] == [10.0, 12.0]


def test_latin_hypercube_puts_one_case_in_each_stratum_and_is_seeded():
    text = """
combine = "latin_hypercube"
n = 16
seed = 7
[[axes]]
key = "damage.time_s"
start = 1.0
stop = 3.0
[[axes]]
key = "sensors.seed"
start = 0
stop = 999
[[axes]]
key = "adaptation.mode"
values = ["tuned", "fixed"]
"""
    a, b = campaign(text), campaign(text)
    va = a.assignments()
    assert va == b.assignments()
    t = np.array([v["damage.time_s"] for v in va])
    assert sorted(np.floor((t - 1.0) / 2.0 * 16).astype(int)) == list(range(16))
    seeds = [v["sensors.seed"] for v in va]
    assert all(isinstance(s, int) and 0 <= s <= 999 for s in seeds)
    assert sorted(np.floor(np.array(seeds) / 1000 * 16).astype(int)) == list(range(16))
    modes = [v["adaptation.mode"] for v in va]
    assert modes.count("tuned") == modes.count("fixed") == 8
    other = campaign(text.replace("seed = 7", "seed = 8")).assignments()
    assert other != va


def test_random_draws_n_cases_within_the_range():
    c = campaign('combine = "random"\nn = 20\n[[axes]]\nkey = "tuner.target_pm_deg"\n'
                 'start = 20.0\nstop = 60.0\nscale = "log"\n')
    values = [v["tuner.target_pm_deg"] for v in c.assignments()]
    assert len(values) == 20 and all(20.0 <= v <= 60.0 for v in values)
    assert len(c.cases()) == 20


@pytest.mark.parametrize("text, key", [
    ('bogus = 1', "bogus"),
    ('measure = ["fly", "delay-margin"]', "measure[1]"),
    ('[[axes]]\nkey = "damage.sevrity"\nvalues = [0.5]', "damage.sevrity"),
    ('[[axes]]\nkey = "damage.severity"\nvalues = [0.5, 1.5]', "damage.severity"),
    ('[[axes]]\nkey = "damage.severity"\nstart = 0.0\nstop = 1.0', "axes[0].step"),
    ('[[axes]]\nkey = "damage.severity"\nvalues = "all"', "axes[0].values"),
    ('[[axes]]\nkey = "damage.severity"\nvalues = [0.5]\nstep = 0.1', "axes[0].values"),
    ('n = 5\n[[axes]]\nkey = "damage.severity"\nvalues = [0.5]', "n"),
    ('combine = "random"\n[[axes]]\nkey = "damage.severity"\nvalues = [0.5]', "n"),
    ('combine = "sobol"', "combine"),
    ('[delay_margin]\nresolution_s = 0.01', "delay_margin"),
    ('measure = ["delay_margin"]\n[delay_margin]\nmax_delay_s = 2.0',
     "delay_margin.max_delay_s"),
    ('measure = ["delay_margin"]\n[delay_margin]\nplant = "linear"', "delay_margin.plant"),
    ('set = ["duration_s"]', "set[0]"),
    ('set = ["delay_s=0.001"]', "delay_s"),
    ('keep_logs = "yes"', "keep_logs"),
    ('keep_logs = 1', "keep_logs"),
    ('measure = ["margins"]\nkeep_logs = true', "keep_logs"),
])
def test_bad_campaign_is_refused_naming_the_key(tmp_path, capsys, text, key):
    path = tmp_path / "bad.toml"
    path.write_text(f'scenario = "{BASE}"\n{text}\n')
    assert main(["campaign", str(path), "--out", str(tmp_path / "out"), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and key in err and "bad.toml" in err
    assert not (tmp_path / "out").exists()


def test_out_is_required_to_run(tmp_path, capsys):
    path = tmp_path / "c.toml"
    path.write_text(f'scenario = "{BASE}"\n')
    assert main(["campaign", str(path)]) == 2
    assert "--out DIR is required" in capsys.readouterr().err


def test_missing_scenario_and_missing_file_are_refused(tmp_path, capsys):
    path = tmp_path / "c.toml"
    path.write_text('scenario = "nowhere.toml"\n')
    assert main(["campaign", str(path), "--out", str(tmp_path / "o"), "--dry-run"]) == 2
    assert "scenario" in capsys.readouterr().err
    assert main(["campaign", str(tmp_path / "none.toml"), "--out", str(tmp_path / "o")]) == 2
    assert "none.toml" in capsys.readouterr().err
    with pytest.raises(CampaignError, match="scenario: is required"):
        parse_campaign("measure = ['fly']")


def test_a_case_that_does_not_validate_names_the_case_and_the_key(tmp_path, capsys):
    path = tmp_path / "c.toml"
    path.write_text(f'scenario = "{BASE}"\n[[axes]]\nkey = "damage.time_s"\n'
                    'values = [1.0, 50.0]\n')
    assert main(["campaign", str(path), "--out", str(tmp_path / "o"), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert "case 2 of 2" in err and "damage.time_s=50.0" in err and "duration_s" in err


def test_scenario_path_is_relative_to_the_campaign_file(tmp_path, capsys):
    sub = tmp_path / "campaigns"
    sub.mkdir()
    (tmp_path / "base.toml").write_text(BASE.read_text())
    path = sub / "c.toml"
    path.write_text('scenario = "../base.toml"\nmeasure = "fly"\n[[axes]]\n'
                    'key = "adaptation.mode"\nvalues = ["tuned", "fixed", "off"]\n')
    assert main(["campaign", str(path), "--out", str(tmp_path / "o"), "--dry-run",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [c["overrides"] for c in out["cases"]] == [
        ['adaptation.mode="tuned"'], ['adaptation.mode="fixed"'], ['adaptation.mode="off"']]


@pytest.mark.slow
def test_shipped_campaigns_validate(capsys):
    folder = scenarios_dir() / "campaigns"
    files = sorted(folder.glob("*.toml"))
    assert {f.name for f in files} >= {"damage_severity.toml", "envelope.toml",
                                       "monte_carlo.toml", "laws_and_cases.toml"}
    for f in files:
        assert main(["campaign", str(f), "--out", "unused", "--dry-run", "--json"]) == 0, f
        assert json.loads(capsys.readouterr().out)["cases"]


# ---------------------------------------------------------------------------------------------
# every refusal a message, and bounded work, whatever the file


@pytest.mark.parametrize("text, needle", [
    ('[[axes]]\nkey = "damage.severity"\nvalues = ' + "[" * 2000 + "]" * 2000,
     "line 4: arrays and inline tables nest deeper than 8"),
    ("x = " + "{a = " * 2000 + "1" + "}" * 2000, "nest deeper than 8"),
    ("a" + ".a" * 500 + " = 1", "has more than 4 parts"),
    ('[[axes]]\nkey = "damage.severity"\nstart = -1e308\nstop = 1e308\nstep = 1.0',
     "axes[0].step: gives more values from -1e+308 to 1e+308 by 1.0; allowed: at most 100000"),
    ('[[axes]]\nkey = "damage.severity"\nstart = 0.0\nstop = 1.0\nstep = 1e-9',
     "axes[0].step: gives 1e+09 values"),
    (('[[axes]]\nkey = "damage.severity"\nstart = 0.0\nstop = 1.0\ncount = 1000\n[[axes]]\n'
      'key = "sensors.seed"\nstart = 0\nstop = 999\nstep = 1'),
     "the grid has 1000000 cases; allowed: at most 100000"),
    (('combine = "random"\nn = 1000000000\n[[axes]]\nkey = "damage.severity"\nstart = 0.0\n'
      'stop = 1.0'), "n: the draw has 1000000000 cases"),
    ('name = "a\\u001b[2Jred"', "name: \"a\\u001b[2Jred\" holds the control character U+001B"),
    ('description = "x"\nscenario = "a\\u0000b"', "the path holds a NUL character"),
])
def test_hostile_campaign_files_are_refused_with_one_line(tmp_path, capsys, text, needle):
    path = tmp_path / "bad.toml"
    path.write_text(f'scenario = "{BASE}"\n{text}\n' if "scenario =" not in text else text)
    assert main(["campaign", str(path), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1 and needle in err, err


def test_a_campaign_files_stem_with_a_control_character_needs_a_name(tmp_path, capsys):
    path = tmp_path / "c\x1b[31m.toml"
    path.write_text(f'scenario = "{BASE}"\n')
    assert main(["campaign", str(path), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert "the default name, the file's stem" in err and "U+001B" in err and "\x1b" not in err
    path.write_text(f'name = "plain"\nscenario = "{BASE}"\n')
    assert main(["campaign", str(path), "--dry-run"]) == 0
    assert "campaign plain:" in capsys.readouterr().out


def test_special_files_are_refused_as_campaigns_and_as_their_scenario(tmp_path, capsys):
    import os
    import threading

    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    for special, kind in (("/dev/zero", "a character device"), ("/dev/null",
                          "a character device"), (str(fifo), "a pipe"), (str(tmp_path),
                                                                        "a directory")):
        holder = tmp_path / "c.toml"
        holder.write_text(f"scenario = {json.dumps(special)}\n")
        for target, what in ((special, "campaign file"), (str(holder), "scenario file")):
            outcome: list = []
            t = threading.Thread(target=lambda o=outcome, f=target: o.append(
                main(["campaign", f, "--dry-run"])), daemon=True)
            t.start()
            t.join(30)  # a pipe is never waited on, /dev/zero never read
            assert outcome == [2], (target, "blocked" if t.is_alive() else outcome)
            err = capsys.readouterr().err
            assert f"{what} " in err and f"is {kind}; allowed: a regular file" in err, err
    # a NUL in the campaign's own path, through the API (a command line cannot hold one)
    assert main(["campaign", "c\x00.toml", "--dry-run"]) == 2
    assert "the path holds a NUL character" in capsys.readouterr().err


def test_the_dry_run_lists_each_case_as_it_is_validated(tmp_path, capsys):
    # the fourth case does not validate: the three before it are listed first, so a large
    # campaign prints at once and keeps no case
    path = tmp_path / "c.toml"
    path.write_text(f'scenario = "{BASE}"\n[[axes]]\nkey = "damage.time_s"\n'
                    'values = [1.0, 2.0, 3.0, 99.0]\n')
    assert main(["campaign", str(path), "--dry-run"]) == 2
    captured = capsys.readouterr()
    assert captured.out.count("damage.time_s=") == 3 and "case 4 of 4" in captured.err
    path.write_text(f'scenario = "{BASE}"\n[[axes]]\nkey = "damage.time_s"\n'
                    'values = [1.0, 2.0, 3.0]\n')
    assert main(["campaign", str(path), "--dry-run", "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)  # streamed, and one JSON document
    assert [c["values"]["damage.time_s"] for c in listed["cases"]] == [1.0, 2.0, 3.0]
    assert listed["flights"] == [3, 3] and listed["name"] == "c"  # one flight a case
    assert listed["simulated_s_at_most"] == pytest.approx(3 * 40.0)
