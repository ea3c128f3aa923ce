"""The JSON Schema of scenario files (``gtm-adaptive schema``): written from the declarations,
shipped beside the scenarios that point to it, and agreeing with the program's own checks."""

from __future__ import annotations

import json
import math
import tomllib

import jsonschema
import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.commands.schema import schema_text, shipped_path
from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import parse_scenario, shipped_scenarios
from gtm_adaptive.scenario.tables import TOP

SCHEMA = json.loads(schema_text("scenario"))
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)


def test_the_schema_is_a_valid_json_schema():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


def test_the_command_prints_the_shipped_copy(capsys):
    assert main(["schema"]) == 0
    assert capsys.readouterr().out == shipped_path("scenario").read_text(encoding="utf-8"), (
        "scenarios/scenario.schema.json is stale: run `gtm-adaptive schema --write`")


@pytest.mark.parametrize("name", shipped_scenarios())
def test_every_shipped_scenario_points_to_the_schema_and_validates(name):
    text = (scenarios_dir() / name).read_text(encoding="utf-8")
    assert text.splitlines()[0] == "#:schema ./scenario.schema.json"
    errors = list(VALIDATOR.iter_errors(tomllib.loads(text)))
    assert not errors, [e.message for e in errors]


def test_a_fully_resolved_scenario_validates():
    data = parse_scenario("").resolved()
    data["adaptation"]["weight_limit"] = 1000.0
    assert not list(VALIDATOR.iter_errors(data))


@pytest.mark.parametrize("data, where", [
    ({"duration": 40.0}, "duration"),                                   # unknown key
    ({"duration_s": -1.0}, "duration_s"),                               # out of range
    ({"duration_s": "long"}, "duration_s"),                             # wrong type
    ({"trim": {"mach": 1.5}}, "mach"),
    ({"adaptation": {"mode": "sometimes"}}, "mode"),                    # not an allowed string
    ({"adaptation": {"law": "pid"}}, "law"),                            # not a registered law
    ({"adaptation": {"gamma": [1.0, 2.0]}}, "gamma"),                   # wrong length
    ({"adaptation": {"sigma": {"sigma": 20.0}}}, "sigma"),              # a law's own key
    ({"tuner": {"axes": ["q", "q"]}}, "axes"),                          # repeated
    ({"commands": {"q": [{"kind": "doublet", "amplitude_deg_s": 3.0}]}}, "q"),  # required key
    ({"commands": {"q": [{"kind": "step", "amplitude_deg_s": 3.0, "half_period_s": 1.0}]}},
     "q"),                                                              # a doublet's key on a step
    ({"name": "a/b"}, "name"),                                          # a path, not a name
])
def test_hostile_documents_fail_the_schema(data, where):
    errors = list(VALIDATOR.iter_errors(data))
    assert errors
    assert any(where in "/".join(map(str, e.absolute_path)) + e.message for e in errors)


def _bounded_keys():
    for table in TOP.walk(registries=False):
        for key in table.keys:
            if key.kind in ("float", "int") and key.hi is not None and math.isfinite(key.hi):
                yield table.name, key


@pytest.mark.parametrize("table, key", list(_bounded_keys()),
                         ids=lambda x: getattr(x, "name", x))
def test_the_schema_and_the_loader_refuse_the_same_values(table, key):
    """Just beyond each key's upper bound both refuse; at the bound both accept the value
    (cross-key checks aside, which only the loader makes)."""
    beyond = key.hi + (1 if key.kind == "int" else max(1e-9, abs(key.hi) * 1e-6))
    doc = _document(table, key.name, beyond)
    assert list(VALIDATOR.iter_errors(doc))
    with pytest.raises(ScenarioError, match=r"is out of range"):
        parse_scenario(tomllib_dump(doc))
    at = key.hi if not key.hi_open else None
    if at is not None:
        doc = _document(table, key.name, at)
        assert not list(VALIDATOR.iter_errors(doc))


def _document(table: str, name: str, value) -> dict:
    """A document setting ``name`` in ``table`` (dotted for a nested table) to ``value``."""
    doc = {name: value}
    for part in reversed(table.split(".") if table else []):
        doc = {part: doc}
    return doc


def tomllib_dump(doc: dict) -> str:
    from gtm_adaptive.tomltext import to_toml

    return to_toml(doc)


# -- campaign files ---------------------------------------------------------------------------

CAMPAIGN_SCHEMA = json.loads(schema_text("campaign"))
CAMPAIGN_VALIDATOR = jsonschema.Draft202012Validator(CAMPAIGN_SCHEMA)
CAMPAIGNS = sorted((scenarios_dir() / "campaigns").glob("*.toml"))


def test_the_campaign_schema_is_valid_and_shipped(capsys):
    jsonschema.Draft202012Validator.check_schema(CAMPAIGN_SCHEMA)
    assert main(["schema", "campaign"]) == 0
    assert capsys.readouterr().out == shipped_path("campaign").read_text(encoding="utf-8"), (
        "scenarios/campaigns/campaign.schema.json is stale: run "
        "`gtm-adaptive schema campaign --write`")


@pytest.mark.parametrize("path", CAMPAIGNS, ids=lambda p: p.name)
def test_every_shipped_campaign_points_to_its_schema_and_validates(path):
    text = path.read_text(encoding="utf-8")
    assert text.splitlines()[0] == "#:schema ./campaign.schema.json"
    errors = list(CAMPAIGN_VALIDATOR.iter_errors(tomllib.loads(text)))
    assert not errors, [e.message for e in errors]


@pytest.mark.parametrize("data, where", [
    ({"scenario": "a.toml", "measure": ["fly", "shake"]}, "measure"),
    ({"scenario": "a.toml", "combine": "sobol"}, "combine"),
    ({"scenario": "a.toml", "measure": ["delay_margin"], "delay_margin": {"max_delay_s": 2.0}},
     "max_delay_s"),
    ({"scenario": "a.toml", "measure": ["delay_margin"], "delay_margin": {"seeds": 0}},
     "seeds"),
    ({"scenario": "a.toml", "axes": [{"key": "damage.severity", "valuez": [1]}]}, "valuez"),
    ({"scenario": "a.toml", "axes": [{"key": "damage.severity", "values": []}]}, "values"),
    ({"scenario": "a.toml", "keep_logs": "yes"}, "keep_logs"),
    ({"measure": ["fly"]}, "scenario"),
])
def test_hostile_campaigns_fail_the_schema_and_the_loader(tmp_path, data, where):
    from gtm_adaptive.campaign.spec import CampaignError, parse_campaign
    from gtm_adaptive.tomltext import to_toml

    errors = list(CAMPAIGN_VALIDATOR.iter_errors(data))
    assert errors and any(where in "/".join(map(str, e.absolute_path)) + e.message
                          for e in errors)
    base = scenarios_dir() / "damaged_metrics_driven.toml"
    doc = {**data, "scenario": str(base)} if "scenario" in data else data
    with pytest.raises(CampaignError, match=where):
        parse_campaign(to_toml(doc), source="bad.toml").cases()


def test_only_the_parameters_package_words_a_range_refusal():
    """One validator: every "is out of range" of a parameter comes from
    gtm_adaptive.parameters (a list index out of range is another message)."""
    import pathlib

    import gtm_adaptive

    root = pathlib.Path(gtm_adaptive.__file__).parent
    offenders = []
    for path in root.rglob("*.py"):
        if path.parent.name == "parameters":
            continue
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if ("is out of range; allowed" in line and "index" not in line
                    and not line.lstrip().startswith("``")):  # a docstring quoting the format
                offenders.append(f"{path.relative_to(root)}:{n}")
    assert not offenders, offenders
