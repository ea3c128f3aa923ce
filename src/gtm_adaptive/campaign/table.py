"""The campaign's Parquet table: written in parts as cases finish, gathered into one file.

Layout of a campaign's output folder::

    DIR/campaign.toml        the campaign file as given
    DIR/campaign.json        the campaign as data, with its cases (index, id, overrides)
    DIR/parts/part-*.parquet one file per finished task, written as it finishes
    DIR/logs/case-*.mcap     each case's flight log, with keep_logs (:mod:`.logs`)
    DIR/results.parquet      every case of the campaign once, in campaign order
    DIR/runs.json            each run: start, end, workers, cases run and failed
    DIR/report.md            the report and its figures
    DIR/.campaign.lock       held by the campaign running into DIR (see :func:`hold_folder`)

A part is written to a temporary name and renamed into place, so a part is either whole or
absent: a crash, Ctrl-C or a lost scheduler loses no case whose part was written, and at most
the cases of the tasks still running. :func:`gather` reads every part (columns missing in a part
are null; an integer column meeting a float one becomes float) and keeps each case once: its
latest ``ok`` row, else its latest row.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: folders are not guarded
    fcntl = None

import pyarrow as pa
import pyarrow.parquet as pq

from gtm_adaptive.campaign.spec import CampaignError

PARTS = "parts"
RESULTS = "results.parquet"
LOCK = ".campaign.lock"

__all__ = ["LOCK", "PARTS", "RESULTS", "PartWriter", "done_ids", "gather", "hold_folder",
           "read_parts", "rows_table", "write_results"]


@contextlib.contextmanager
def hold_folder(out_dir: str | Path) -> Iterator[None]:
    """Hold the campaign folder ``out_dir`` for this process while the block runs.

    Two campaigns running into one folder at once would mix their parts and overwrite each
    other's table. The hold is an exclusive ``flock`` on ``DIR/.campaign.lock``, which the
    operating system releases when the process ends however it ends, so a campaign killed
    midway leaves no stale hold for ``--resume`` to clear.

    Raises
    ------
    CampaignError
        Another process holds the folder (named in the message, with its process id).
    """
    if fcntl is None:  # pragma: no cover - not POSIX
        yield
        return
    folder = Path(out_dir)
    fd = os.open(folder / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            pid = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
            who = f" (process {pid})" if pid else ""
            raise CampaignError(f"--out {out_dir}: another campaign is running into this "
                                f"folder{who}; wait for it to end, or choose another folder"
                                ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        os.close(fd)


def _column(values: list) -> pa.Array:
    try:
        return pa.array(values)
    except (pa.ArrowInvalid, pa.ArrowTypeError):  # mixed types: keep them readable as JSON text
        return pa.array([None if v is None else json.dumps(v, default=str) for v in values],
                        type=pa.string())


def rows_table(rows: list[dict], first: list[str] = ()) -> pa.Table:
    """Rows (dicts) as a table with the union of their columns, ``first`` leading."""
    names: dict[str, None] = {k: None for k in first}
    for r in rows:
        for k in r:
            names.setdefault(k, None)
    return pa.table({k: _column([r.get(k) for r in rows]) for k in names})


class PartWriter:
    """Writes each batch of finished rows as one part file, atomically."""

    def __init__(self, out_dir: str | Path) -> None:
        self.folder = Path(out_dir) / PARTS
        self.folder.mkdir(parents=True, exist_ok=True)
        # unique to this writer (two runs of one process in one second must not share names)
        # and in the order the writers were made
        self.stem = f"part-{time.time_ns():020d}-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self.count = 0

    def write(self, rows: list[dict], first: list[str] = ()) -> Path:
        table = rows_table(rows, first)
        path = self.folder / f"{self.stem}-{self.count:06d}.parquet"
        tmp = path.with_suffix(".parquet.tmp")
        pq.write_table(table, tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
        self.count += 1
        return path


def read_parts(out_dir: str | Path) -> pa.Table | None:
    """Every part of a campaign folder as one table (None when there is none)."""
    folder = Path(out_dir) / PARTS
    files = sorted(folder.glob("part-*.parquet")) if folder.is_dir() else []
    tables = []
    for f in files:
        try:
            tables.append(pq.read_table(f))
        except (OSError, pa.ArrowInvalid):  # pragma: no cover - a part is written atomically
            continue
    if not tables:
        return None
    return pa.concat_tables(tables, promote_options="permissive")


def done_ids(out_dir: str | Path) -> set[str]:
    """The ids of the cases a campaign folder holds an ``ok`` row for."""
    table = read_parts(out_dir)
    if table is None:
        return set()
    ids = table.column("case.id").to_pylist()
    status = table.column("case.status").to_pylist()
    return {i for i, s in zip(ids, status) if s == "ok"}


def gather(out_dir: str | Path, order: dict[str, int] | None = None) -> pa.Table | None:
    """Each case once, from the parts: its latest ``ok`` row, else its latest row.

    Parameters
    ----------
    out_dir : path
        The campaign folder.
    order : dict, optional
        ``case.id -> index`` of the campaign's cases: only those are kept, in that order, and
        ``case.index`` is set from it.
    """
    table = read_parts(out_dir)
    if table is None:
        return None
    ids = table.column("case.id").to_pylist()
    status = table.column("case.status").to_pylist()
    best: dict[str, int] = {}
    for i, (cid, st) in enumerate(zip(ids, status)):
        if order is not None and cid not in order:
            continue
        prev = best.get(cid)
        if prev is None or st == "ok" or status[prev] != "ok":
            best[cid] = i
    keep = sorted(best.values(), key=lambda i: (order[ids[i]] if order else i))
    out = table.take(pa.array(keep, type=pa.int64()))
    if order is not None:
        col = out.schema.get_field_index("case.index")
        out = out.set_column(col, "case.index",
                             pa.array([order[c] for c in out.column("case.id").to_pylist()],
                                      type=pa.int64()))
    return out


def write_results(out_dir: str | Path, order: dict[str, int] | None = None) -> Path | None:
    """Gather the parts into ``DIR/results.parquet`` (atomically); None when there is no part."""
    table = gather(out_dir, order)
    if table is None:
        return None
    path = Path(out_dir) / RESULTS
    tmp = path.with_suffix(".parquet.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)
    return path
