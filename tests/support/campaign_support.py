"""What the campaign tests share: the base scenario, writing a campaign file, reading its table
(the local cluster they run on is the fixture ``client`` of ``conftest.py``)."""

from __future__ import annotations

import json
from pathlib import Path

import pyarrow.parquet as pq

from gtm_adaptive.campaign.columns import plain_rows
from gtm_adaptive.paths import scenarios_dir

BASE = scenarios_dir() / "damaged_metrics_driven.toml"


def write_campaign(path: Path, body: str, overrides) -> Path:
    """A campaign file at ``path`` over :data:`BASE` with ``overrides`` set and ``body`` after."""
    sets = ", ".join(json.dumps(s) for s in overrides)
    path.write_text(f'scenario = "{BASE}"\nset = [{sets}]\n{body}')
    return path


def rows_of(folder: Path) -> list[dict]:
    """The rows of a campaign folder's results table, keyed by JSON path as measured
    (``case.started`` in Unix seconds; the table's own names are ``case_started``, ...)."""
    return plain_rows(pq.read_table(folder / "results.parquet"))
