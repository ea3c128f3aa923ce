"""The shipped damage-case script runs in plain JSBSim (the jsbsim package's runner)."""

from __future__ import annotations

import csv
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.paths import aircraft_dir, jsbsim_root

SCRIPT = aircraft_dir() / "gtm" / "scripts" / "damage_case.xml"


def runner() -> list[str]:
    """The ``jsbsim`` console script next to this interpreter (else its module)."""
    exe = shutil.which("jsbsim", path=str(Path(sys.executable).parent))
    return [exe] if exe else [sys.executable, "-m", "jsbsim.script"]


@pytest.fixture(scope="module")
def flight(tmp_path_factory):
    out = tmp_path_factory.mktemp("jsbsim_script")
    proc = subprocess.run(
        [*runner(), f"--root={jsbsim_root()}", f"--script={SCRIPT}", f"--outputpath={out}",
         "--nohighlight"],
        check=False, cwd=out, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    with open(out / "damage_case.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {k.strip().removeprefix("/fdm/jsbsim/"): np.array([float(r[k]) for r in rows])
               for k in rows[0]}
    return proc.stdout, columns


def test_script_trims_and_loses_the_tip_at_2_s(flight):
    stdout, c = flight
    assert "Trim successful" in stdout
    t, loss = c["Time"], c["damage/left-wingtip-loss"]
    assert t[-1] == pytest.approx(8.0, abs=0.05)
    assert np.all(loss[t < 1.99] == 0.0) and np.all(loss[t > 2.01] == 1.0)
    weight = c["inertia/weight-lbs"]
    assert weight[t < 1.99][-1] - weight[t > 2.01][0] == pytest.approx(3065.0, rel=0.01)
    assert c["inertia/cg-y-in"][t > 2.01][0] == pytest.approx(11.4, rel=0.05)


def test_script_rolls_off_to_the_left(flight):
    _, c = flight
    t, p, phi = c["Time"], c["velocities/p-rad_sec"], c["attitude/phi-rad"]
    assert np.all(np.abs(p[t < 1.99]) < 1e-3)  # trimmed and steady before the loss
    after = (t > 2.1) & (t <= 3.0)
    assert np.all(p[after] < 0.0)
    assert p[np.argmin(np.abs(t - 3.0))] < -0.05
    assert phi[np.argmin(np.abs(t - 3.0))] < np.radians(-2.0)
    # Controls held: the surfaces stay at their trim positions.
    assert np.ptp(c["fcs/elevator-pos-rad"][t > 0.1]) < 1e-9
    assert np.ptp(c["fcs/right-aileron-pos-rad"][t > 0.1]) < 1e-9
