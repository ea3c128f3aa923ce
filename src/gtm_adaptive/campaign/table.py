"""The campaign's Parquet table: written in parts as cases finish, gathered into one file.

Layout of a campaign's output folder (:mod:`gtm_adaptive.campaign.folder` says whose it is and
how every file in it is written: never through a link, always whole)::

    DIR/.gtm-adaptive-campaign   the marker: the folder is this campaign's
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
the cases of the tasks still running. :func:`gather` reads the table gathered before, then
every part (columns missing in a part are null; an integer column meeting a float one becomes
float) and keeps each case once: its latest ``ok`` row, else its latest row. Reading the table
too keeps the cases of a folder whose parts were deleted to save space. A part that cannot be
read, lacks the ``case_id`` or ``case_status`` column, or has a column of a type the others
cannot take (``case_id`` of integers) is skipped, and named in the folder's notes. Columns are
named, typed and described by :mod:`gtm_adaptive.campaign.columns` (a part of the older layout,
with dotted names, is read as one of today's).
"""

from __future__ import annotations

import os
import time
import uuid
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from gtm_adaptive.campaign import columns
from gtm_adaptive.campaign.folder import LOCK, PARTS, RESULTS, Folder, as_folder
from gtm_adaptive.campaign.folder import hold as hold_folder
from gtm_adaptive.campaign.spec import CampaignError

__all__ = ["LOCK", "PARTS", "RESULTS", "PartWriter", "TableWriteError", "done_ids", "gather",
           "hold_folder", "read_parts", "rows_table", "write_results"]


class TableWriteError(CampaignError):
    """A part or the table cannot be written (a full disk): what was written is kept."""


def rows_table(rows: list[dict], first: list[str] = ()) -> pa.Table:
    """Rows (dicts keyed by JSON path) as a table with the union of their columns, ``first``
    leading, named, typed and described as :mod:`gtm_adaptive.campaign.columns` says."""
    return columns.build(rows, first)


class PartWriter:
    """Writes each batch of finished rows as one part file, atomically."""

    def __init__(self, out_dir: str | Path | Folder) -> None:
        self.out = as_folder(out_dir)
        self.folder = self.out.subfolder(PARTS)
        # unique to this writer (two runs of one process in one second must not share names)
        # and in the order the writers were made
        self.stem = f"part-{time.time_ns():020d}-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self.count = 0

    def write(self, rows: list[dict], first: list[str] = ()) -> Path:
        """Write the rows as the next part.

        Raises
        ------
        TableWriteError
            The part cannot be written (a full disk): the parts written before are kept.
        """
        table = rows_table(rows, first)
        name = f"{self.stem}-{self.count:06d}.parquet"
        try:
            path = self.out.write_bytes(name, lambda f: pq.write_table(table, f), sub=PARTS,
                                        fsync=True)
        except CampaignError as exc:
            raise TableWriteError(f"{exc}; the {self.count} parts this run wrote before it, and "
                                  "those of earlier runs, are kept") from None
        self.count += 1
        return path


#: The columns every part has, with the type they must have.
KEY_COLUMNS = {"case_id": pa.string(), "case_status": pa.string()}


def _read_one(out: Folder, name: str, sub: str | None) -> pa.Table | None:
    where = out.shown(*(p for p in (sub, name) if p))
    try:
        fd = out.open_read(name, sub, what="part" if sub else "table")
    except CampaignError as exc:
        out.note(f"skipped {exc}")
        return None
    try:
        with os.fdopen(fd, "rb") as f:
            table = columns.normalize(pq.read_table(f))
    except Exception as exc:  # noqa: BLE001 - any damage: the part is skipped and named
        out.note(f"skipped {where}: it is not a readable Parquet table "
                 f"({type(exc).__name__}: {str(exc)[:120]})")
        return None
    for col, kind in KEY_COLUMNS.items():
        if col not in table.column_names:
            out.note(f"skipped {where}: it has no {col} column")
            return None
        got = table.schema.field(col).type
        if got != kind and not (pa.types.is_large_string(got) or pa.types.is_null(got)):
            out.note(f"skipped {where}: its {col} column holds {got}, not text")
            return None
    return table


def read_parts(out_dir: str | Path | Folder, *, table: bool = True) -> pa.Table | None:
    """The table gathered before (``results.parquet``, with ``table``) and every part of a
    campaign folder, as one table, oldest first (None when there is none); what cannot be read
    or merged is skipped and named in the folder's notes."""
    out = as_folder(out_dir)
    sources: list[tuple[str, str | None]] = []
    if table and out.kind_of(RESULTS) is not None:
        sources.append((RESULTS, None))
    sources += [(n, PARTS) for n in sorted(out.list_names(PARTS))
                if n.startswith("part-") and n.endswith(".parquet")]
    tables, schema = [], None
    for name, sub in sources:
        t = _read_one(out, name, sub)
        if t is None:
            continue
        try:
            merged = t.schema if schema is None else pa.unify_schemas(
                [schema, t.schema], promote_options="permissive")
        except (pa.ArrowInvalid, pa.ArrowTypeError) as exc:
            out.note(f"skipped {out.shown(*(p for p in (sub, name) if p))}: its columns do not "
                     f"match the other parts' ({str(exc)[:120]})")
            continue
        schema = merged
        tables.append(t)
    if not tables:
        return None
    return pa.concat_tables(tables, promote_options="permissive")


def done_ids(out_dir: str | Path | Folder) -> set[str]:
    """The ids of the cases a campaign folder holds an ``ok`` row for."""
    table = read_parts(out_dir)
    if table is None:
        return set()
    ids = table.column("case_id").to_pylist()
    status = table.column("case_status").to_pylist()
    return {i for i, s in zip(ids, status) if s == "ok"}


def all_ids(out_dir: str | Path | Folder) -> set[str]:
    """The ids of every case a campaign folder holds a row for (any status)."""
    table = read_parts(out_dir)
    return set() if table is None else set(table.column("case_id").to_pylist())


def gather(out_dir: str | Path | Folder, order: dict[str, int] | None = None) -> pa.Table | None:
    """Each case once, from the table and the parts: its latest ``ok`` row, else its latest row.

    Parameters
    ----------
    out_dir : path
        The campaign folder.
    order : dict, optional
        ``case.id -> index`` of the campaign's cases: only those are kept, in that order, and
        ``case_index`` is set from it.
    """
    table = read_parts(out_dir)
    if table is None:
        return None
    ids = table.column("case_id").to_pylist()
    status = table.column("case_status").to_pylist()
    best: dict[str, int] = {}
    for i, (cid, st) in enumerate(zip(ids, status)):
        if cid is None or (order is not None and cid not in order):
            continue
        prev = best.get(cid)
        if prev is None or st == "ok" or status[prev] != "ok":
            best[cid] = i
    keep = sorted(best.values(), key=lambda i: (order[ids[i]] if order else i))
    out = table.take(pa.array(keep, type=pa.int64()))
    if order is not None:
        index = pa.array([order[c] for c in out.column("case_id").to_pylist()], type=pa.int64())
        col = out.schema.get_field_index("case_index")
        field = columns.field_for("case.index", pa.int64())
        out = (out.set_column(col, field, index) if col >= 0
               else out.add_column(0, field, index))
    return columns.annotate(out)


def write_results(out_dir: str | Path | Folder, order: dict[str, int] | None = None
                  ) -> Path | None:
    """Gather the parts into ``DIR/results.parquet`` (atomically); None when there is no part.

    Raises
    ------
    TableWriteError
        The table cannot be written (a full disk): the message says that the parts are kept
        and that gathering them again (``--resume``, ``campaign-report``) finishes the table.
    """
    out = as_folder(out_dir)
    table = gather(out, order)
    if table is None:
        return None
    try:
        return out.write_bytes(RESULTS, lambda f: pq.write_table(table, f))
    except CampaignError as exc:
        raise TableWriteError(
            f"{exc}; every finished case is kept in {out.shown(PARTS)} (and the table written "
            f"before, if any): once the cause is fixed, `gtm-adaptive campaign FILE --out "
            f"{out.shown()} --resume` or `gtm-adaptive campaign-report {out.shown()}` gathers "
            "them") from None
