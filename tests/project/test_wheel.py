"""The package works installed from a wheel as well as from the source tree."""

import json
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

import gtm_adaptive
from gtm_adaptive import paths

REPO = Path(__file__).resolve().parents[2]


def test_source_tree_finds_the_aircraft_and_scenarios():
    assert (paths.aircraft_dir() / "gtm" / "gtm.xml").is_file()
    assert (paths.scenarios_dir() / "damaged_metrics_driven.toml").is_file()


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(out), str(REPO)], check=True)
    (whl,) = out.glob("gtm_adaptive-*.whl")
    return whl


@pytest.mark.slow
def test_wheel_carries_the_aircraft_and_scenarios(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    assert "gtm_adaptive/_data/aircraft/gtm/gtm.xml" in names
    assert "gtm_adaptive/_data/aircraft/gtm/Engines/gtm_turbofan.xml" in names
    assert "gtm_adaptive/_data/aircraft/gtm/Systems/damage.xml" in names
    assert "gtm_adaptive/_data/scenarios/damaged_metrics_driven.toml" in names


@pytest.mark.slow
def test_wheel_installs_in_a_fresh_venv_and_trims(wheel, tmp_path):
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    py = env_dir / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--no-deps", "--no-index",
                    str(wheel)], check=True)
    # The dependencies come from this interpreter's site-packages (a path entry only: the
    # editable install's own hook there is not processed), so the test needs no download.
    code = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    purelib = subprocess.run([str(py), "-c", code], check=True, capture_output=True,
                             text=True).stdout.strip()
    Path(purelib, "borrowed_dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    code = ("import gtm_adaptive, gtm_adaptive.paths as p; "
            "print(gtm_adaptive.__file__); print(p.aircraft_dir())")
    where = subprocess.run([str(py), "-c", code], check=True, capture_output=True, text=True,
                           cwd=tmp_path).stdout.split()
    assert where[0].startswith(str(env_dir)), where
    assert where[1].startswith(str(env_dir)), where
    assert not where[0].startswith(str(Path(gtm_adaptive.__file__).parent))
    run = subprocess.run([str(env_dir / "bin" / "gtm-adaptive"), "trim", "--json"],
                         capture_output=True, text=True, cwd=tmp_path, check=False)
    assert run.returncode == 0, run.stderr
    trim = json.loads(run.stdout)
    assert abs(trim["alpha_deg"] - 4.0) < 1.0
    assert trim["altitude_ft"] == pytest.approx(15000.0)
