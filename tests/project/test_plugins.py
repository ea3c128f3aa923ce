"""A plugin package (a law, a plant, a measure) installed from a temporary folder, flown,
searched and measured through the command line: the open registries (entry-point groups
``gtm_adaptive.laws``, ``gtm_adaptive.plants``, ``gtm_adaptive.measures``) seen by the CLI, the
scenario schema, the delay-margin workers and the campaign's Dask workers, with nothing of the
plugin under ``src/``."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from gtm_adaptive.paths import scenarios_dir

NOMINAL = scenarios_dir() / "nominal.toml"

LAW = '''\
"""sigma-modification under another name: a law module of the package's shape, elsewhere."""

from gtm_adaptive.fcc.laws.sigma import LAW as _Sigma
from gtm_adaptive.fcc.laws.sigma import PARAMETERS

NAME = "leaky"
TITLE = "sigma-modification, from a plugin"


class Leaky(_Sigma):
    name = NAME


LAW = Leaky
'''

PLANT = '''\
"""A plant of the plugin: the linear rate model with the undamaged dynamics, by another name."""

from gtm_adaptive.assembly import PlantEntry, make_plant

LINEAR = PlantEntry("the plugin's linear rate model",
                    lambda scenario: make_plant(scenario, "linear-nominal"))
'''

MEASURE = '''\
"""A measure of the plugin: the largest rate command on an axis (deg/s)."""

import numpy as np

from gtm_adaptive.campaign.measure import Measure
from gtm_adaptive.parameters import choice


def peak(scenario, axis):
    t = np.arange(scenario.n_steps + 1) * scenario.dt_s
    command = scenario.commands.rate_command_array(t)[:, "pqr".index(axis)]
    return {"peak_dps": float(np.degrees(np.abs(command).max())), "axis": axis}


PEAK_RATE = Measure(
    "peak_rate", "the largest rate command on an axis", peak,
    columns={"peak_rate.peak_dps": "deg/s"},
    options=(choice("q", ("p", "q", "r"), "The axis.", name="axis"),),
    estimate=0.001, figure=("peak_rate.peak_dps",))
'''

ENTRY_POINTS = '''\
[gtm_adaptive.laws]
leaky = gtm_plugin_demo.law

[gtm_adaptive.plants]
demo-linear = gtm_plugin_demo.plant:LINEAR

[gtm_adaptive.measures]
peak_rate = gtm_plugin_demo.measure:PEAK_RATE
'''


@pytest.fixture(scope="module")
def plugin(tmp_path_factory) -> Path:
    """The plugin's package and its ``.dist-info`` (as ``pip install --target`` leaves them) in
    a folder of their own, which the commands below have on their path."""
    site = tmp_path_factory.mktemp("site")
    pkg = site / "gtm_plugin_demo"
    pkg.mkdir()
    (pkg / "__init__.py").write_text('"""A gtm-adaptive plugin for the tests."""\n')
    (pkg / "law.py").write_text(LAW)
    (pkg / "plant.py").write_text(PLANT)
    (pkg / "measure.py").write_text(MEASURE)
    info = site / "gtm_plugin_demo-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: gtm-plugin-demo\n"
                                   "Version: 0.1\n")
    (info / "entry_points.txt").write_text(ENTRY_POINTS)
    (info / "top_level.txt").write_text("gtm_plugin_demo\n")
    return site


def _run(plugin: Path, *args: str, cwd: Path | None = None, timeout: float = 600):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(plugin), env.get("PYTHONPATH", "")]).rstrip(
        os.pathsep)
    return subprocess.run([sys.executable, "-m", "gtm_adaptive", *args], capture_output=True,
                          text=True, env=env, cwd=cwd, timeout=timeout, check=False)


def test_the_plugin_is_not_part_of_the_package():
    src = Path(__file__).resolve().parents[2] / "src"
    assert not any("gtm_plugin_demo" in p.read_text() for p in src.rglob("*.py"))
    from gtm_adaptive.assembly import PLANTS
    from gtm_adaptive.campaign.measure import MEASURES
    from gtm_adaptive.fcc.laws import LAWS

    assert "leaky" not in LAWS and "demo-linear" not in PLANTS and "peak_rate" not in MEASURES


@pytest.mark.slow
def test_the_cli_flies_the_plugins_law_and_plant_and_its_schema_has_the_law(plugin):
    r = _run(plugin, "fly", str(NOMINAL), "--plant", "demo-linear", "--set",
             "adaptation.law=leaky", "--set", "adaptation.leaky.sigma=0.002", "--set",
             "duration_s=4", "--no-log", "--quiet", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["flown"]["law"] == "leaky" and out["status"] == "completed"
    bad = _run(plugin, "fly", str(NOMINAL), "--set", "adaptation.law=leaky", "--set",
               "adaptation.leaky.sigma=-1", "--no-log", "--quiet")
    assert bad.returncode == 2 and "adaptation.leaky.sigma" in bad.stderr
    assert "Traceback" not in bad.stderr and bad.stderr.count("\n") == 1
    schema = json.loads(_run(plugin, "schema").stdout)
    assert "leaky" in json.dumps(schema["properties"]["adaptation"])


@pytest.mark.slow
def test_delay_margin_searches_with_the_plugin_in_its_worker_processes(plugin):
    r = _run(plugin, "delay-margin", str(NOMINAL), "--plant", "demo-linear", "--set",
             "adaptation.law=leaky", "--set", "duration_s=4", "--max-delay-s", "0.2",
             "--resolution-s", "0.05", "--workers", "2", "--no-keep", "--quiet", "--json")
    assert r.returncode in (0, 1), r.stderr
    out = json.loads(r.stdout)
    assert out["plant"] == "demo-linear" and len(out["probes"]) >= 2
    text = _run(plugin, "delay-margin", str(NOMINAL), "--plant", "demo-linear", "--set",
                "adaptation.law=leaky", "--set", "duration_s=4", "--max-delay-s", "0.2",
                "--resolution-s", "0.05", "--workers", "1", "--no-keep", "--quiet")
    assert "plant: the plugin's linear rate model" in text.stdout, text.stderr


@pytest.mark.slow
def test_a_campaign_measures_with_the_plugin_on_dask_workers(plugin, tmp_path):
    campaign = tmp_path / "plugin.toml"
    campaign.write_text(textwrap.dedent(f'''\
        scenario = {json.dumps(str(NOMINAL))}
        measure = ["fly", "delay_margin", "peak_rate"]
        set = ["duration_s=8"]

        [[axes]]
        key = "adaptation.law"
        values = ["mrac", "leaky"]

        [delay_margin]
        plant = "demo-linear"
        max_delay_s = 0.2
        resolution_s = 0.05

        [peak_rate]
        axis = "q"
        '''))
    out = tmp_path / "out"
    r = _run(plugin, "campaign", str(campaign), "--out", str(out), "--workers", "1",
             "--quiet", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    import pyarrow.parquet as pq

    from gtm_adaptive.campaign.columns import plain_rows

    table = pq.read_table(out / "results.parquet")
    # a plugin's measure columns are named and given units as the package's are
    meta = table.schema.field("peak_rate_peak_dps").metadata
    assert meta[b"path"] == b"peak_rate.peak_dps" and meta[b"unit"] == b"deg/s"
    rows = plain_rows(table)  # keyed by JSON path
    assert [r["adaptation.law"] for r in rows] == ["mrac", "leaky"]
    assert all(r["case.status"] == "ok" for r in rows), [r["case.error"] for r in rows]
    import tomllib

    amplitude = tomllib.loads(NOMINAL.read_text())["commands"]["q"][0]["amplitude_deg_s"]
    assert all(r["peak_rate.axis"] == "q" for r in rows)
    assert [r["peak_rate.peak_dps"] for r in rows] == pytest.approx([amplitude] * 2)
    assert all(r["delay_margin.plant"] == "demo-linear" for r in rows)
    assert "peak_rate" in (out / "report.md").read_text()
    bad = campaign.read_text().replace('axis = "q"', 'axis = "x"')
    campaign.write_text(bad)
    r = _run(plugin, "campaign", str(campaign), "--out", str(tmp_path / "o2"), "--dry-run")
    assert r.returncode == 2 and "peak_rate.axis" in r.stderr and "Traceback" not in r.stderr


SCRIPT = '''\
import json, multiprocessing, sys
from gtm_adaptive.assembly import register_plant
from gtm_adaptive.campaign.engine import payload
from gtm_adaptive.campaign.measure import register_measure
from gtm_adaptive.campaign.spec import parse_campaign
from gtm_adaptive.delay_margin import search
from gtm_adaptive.fcc.laws import register_law
from gtm_adaptive.scenario import load_scenario

multiprocessing.set_start_method("spawn")  # the workers inherit nothing: restore() registers
assert register_law("gtm_plugin_demo.law") == "leaky"
register_plant("demo-linear", "gtm_plugin_demo.plant:LINEAR")
import gtm_plugin_demo.measure as m
assert register_measure(m.PEAK_RATE) == "peak_rate"
sc = load_scenario(sys.argv[1], overrides=["adaptation.law=leaky", "duration_s=4"])
r = search(sc, resolution_s=0.05, max_delay_s=0.2, workers=2, plant="demo-linear")
c = parse_campaign(f"scenario = {json.dumps(sys.argv[1])}\\nmeasure = ['peak_rate']\\n"
                   "set = ['adaptation.law=leaky', 'duration_s=8']\\n[peak_rate]\\naxis = 'q'\\n")
print(json.dumps({"plant": r.plant, "probes": len(r.probes),
                  "payload": payload(c.cases()[0], c)}))
'''


@pytest.mark.slow
def test_what_a_script_registers_reaches_the_search_workers_and_a_campaign_worker(plugin,
                                                                                 tmp_path):
    code = tmp_path / "code"  # the plugin's code alone, without its entry points
    code.mkdir()
    (code / "gtm_plugin_demo").symlink_to(plugin / "gtm_plugin_demo")
    env = {**os.environ, "PYTHONPATH": str(code)}
    r = subprocess.run([sys.executable, "-c", SCRIPT, str(NOMINAL)], capture_output=True,
                       text=True, env=env, timeout=600, check=False)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["plant"] == "demo-linear" and out["probes"] >= 2
    assert set(out["payload"]["registered"]) == {"gtm_adaptive.laws", "gtm_adaptive.plants",
                                                 "gtm_adaptive.measures"}
    task = ("import json, sys; from gtm_adaptive.campaign.measures import run_case; "
            "print(json.dumps(run_case(json.load(sys.stdin))))")
    worker = subprocess.run(  # a campaign worker: a fresh process given the task's payload
        [sys.executable, "-c", task], input=json.dumps(out["payload"]), capture_output=True,
        text=True, env=env, timeout=600, check=False)
    row = json.loads(worker.stdout)
    assert row["case.status"] == "ok", row["case.error"]
    assert row["peak_rate.axis"] == "q" and row["peak_rate.peak_dps"] > 0


def test_a_flight_takes_a_controller_as_it_takes_a_plant():
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.flightdata import FCC
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario(NOMINAL, overrides=["duration_s=7"])
    own = Flight(sc, plant="linear-nominal")
    own.run()

    class Counting:
        """The scenario's FCC, counting its steps."""

        def __init__(self, fcc):
            self.fcc, self.steps = fcc, 0

        def __getattr__(self, name):
            return getattr(self.fcc, name)

        def reset(self):
            self.steps = 0
            self.fcc.reset()

        def compute(self, *args):
            self.steps += 1
            return self.fcc.compute(*args)

    given = Counting(own.fcc)  # flown once already: the flight resets it
    again = Flight(sc, plant="linear-nominal", controller=given)
    again.run()
    assert given.steps == again.data.n == own.data.n
    a, b = own.data.arrays[FCC.topic], again.data.arrays[FCC.topic]
    assert (a[:own.data.n] == b[:own.data.n]).all()
