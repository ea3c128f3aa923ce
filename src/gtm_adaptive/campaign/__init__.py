"""Campaigns: many flights of one base scenario, swept or sampled, run on a Dask cluster.

A campaign file (TOML) names a base scenario, the scenario keys to vary (the axes, as ``--set``
names them), how to combine them (a grid, random or Latin-hypercube samples) and what to measure
per case (the flight's summary, the tolerated delay, the BLSA margins). The parts:

- :mod:`~gtm_adaptive.campaign.spec`: the campaign file, its checks and its cases (each case's
  scenario validated before anything flies; a case is keyed by a digest of its resolved scenario
  and measures);
- :mod:`~gtm_adaptive.campaign.measures`: what a worker does with one case, from plain scenario
  text (a JSBSim FDM cannot be pickled, so each task builds its own);
- :mod:`~gtm_adaptive.campaign.table`: the Parquet table, written in parts as cases finish;
- :mod:`~gtm_adaptive.campaign.logs`: the cases' MCAP logs, kept with ``keep_logs``;
- :mod:`~gtm_adaptive.campaign.engine`: the Dask futures that run the cases (a local cluster of
  worker processes, or an existing cluster by address), with batching, retries and resume;
- :mod:`~gtm_adaptive.campaign.report`: ``report.md`` and its figures, from the table.
"""

from __future__ import annotations

__all__ = ["engine", "logs", "measures", "report", "spec", "table"]
