"""``gtm-adaptive modes`` and ``linearize --full``: output, files and bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gtm_adaptive.cli import main

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow
def test_modes_prints_every_case_and_its_levels(capsys):
    assert main(["modes", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "Modes at 15,000 ft, Mach 0.60, cruise" in out and "Category B" in out
    from gtm_adaptive.modes import all_cases

    for case in all_cases():
        assert f"\n  {case} " in out
    assert "vertical_tail: Dutch roll split into two real roots" in out
    assert "left_wingtip: spiral coupled with the other axis" in out


def test_modes_json_of_a_scenario_in_its_flight_phase(capsys):
    assert main(["modes", "scenarios/nominal.toml", "--set", "trim.flight_phase=approach",
                 "--case", "undamaged,vertical_tail", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["flight_phase"] == "approach" and d["category"] == "C"
    assert [p["case"] for p in d["points"]] == ["undamaged", "vertical_tail"]
    und, vt = d["points"]
    assert und["levels"]["dutch_roll_damping"]["level"] == 1
    assert und["levels"]["roll_time_constant"]["source"] == "MIL-F-8785C Table IX (§3.3.1.2)"
    assert vt["modes"]["dutch_roll"]["split"] is True and vt["worst_level"] == 4
    assert vt["derivatives"]["N_beta"] < 0 < und["derivatives"]["N_beta"]


@pytest.mark.slow
def test_a_sweep_plots_the_modes_and_reports_what_does_not_trim(tmp_path, capsys):
    png = tmp_path / "modes.png"
    assert main(["modes", "--quiet", "--case", "undamaged", "--altitude-ft", "35000",
                 "--mach", "0.4,0.6", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "no trim: linearize: cannot trim the undamaged aircraft at 35,000 ft, Mach 0.40" in out
    assert png.read_bytes()[:8] == PNG_MAGIC
    assert main(["modes", "--quiet", "--case", "undamaged", "--plot", str(png)]) == 2
    assert "already exists" in capsys.readouterr().err


@pytest.mark.parametrize(("args", "message"), [
    (["--case", "left_wing"], "--case 'left_wing': unknown case; allowed: undamaged, rudder"),
    (["--altitude-ft", "35000", "--mach", "0.4"], ("cannot trim the undamaged aircraft at "
                                                   "35,000 ft, Mach 0.40")),
    (["--mach", "1.5"], "mach: 1.5 is outside the allowed range [0.1, 0.9]"),
    (["--severity", "2", "--case", "rudder"], "--severity 2: allowed: 0 <= severity <= 1"),
    (["--plot", "x.jpg"], "--plot x.jpg: allowed: a file name ending in .png, .pdf, .svg"),
    (["--set", "trim.mach=0.5"], "--set changes a scenario"),
])
def test_bad_input_is_one_line_and_exit_2(args, message, capsys):
    assert main(["modes", "--quiet", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and err.count("\n") == 1


def test_a_list_that_is_not_numbers_is_refused_by_the_parser(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["modes", "--mach", "0.5,fast"])
    assert exc.value.code == 2
    assert "allowed: a number or comma-separated numbers" in capsys.readouterr().err


@pytest.mark.slow
def test_linearize_full_json_npz_and_bad_input(tmp_path, capsys):
    assert main(["linearize", "--full", "--damage", "left_wingtip", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["states"][0] == "vt_fps" and d["input_units"] == ["norm", "rad", "rad", "rad"]
    assert np.asarray(d["cross_coupling"]["B_lon_lat"]).shape == (5, 2)
    npz = tmp_path / "m.npz"
    assert main(["linearize", "--full", "--npz", str(npz)]) == 0
    out = capsys.readouterr().out
    assert "largest share of the other axis' states in a mode: 0.0 %" in out
    with np.load(npz) as z:
        assert z["A"].shape == (10, 10) and list(z["states"])[3] == "q_rad_s"
    assert main(["linearize", "--full", "--npz", str(npz)]) == 2
    assert "already exists" in capsys.readouterr().err
    for args, message in ((["--npz", "m.npz"], "--npz: only with --full"),
                          (["--full", "--fit"], "--fit: only with --compare"),
                          (["--full", "--rate-hz", "10"], "--rate-hz 10: allowed: 60 to 2400")):
        assert main(["linearize", *args]) == 2
        assert message in capsys.readouterr().err


def test_fly_takes_the_full_linear_plant(capsys):
    assert main(["fly", "--plant", "linear-full", "--set", "duration_s=4", "--no-log",
                 "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["status"] == "completed"
