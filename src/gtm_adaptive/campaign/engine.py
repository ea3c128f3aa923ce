"""Running a campaign's cases as Dask futures, writing each finished task's rows at once.

- **Cluster.** :func:`open_client` starts a ``LocalCluster`` of worker processes with one thread
  each (the FCC holds the GIL, and each process keeps one JSBSim FDM), or connects to an
  existing scheduler by address, whose workers must have this package installed (checked before
  anything is submitted).
- **Tasks.** Each task is :func:`gtm_adaptive.campaign.measures.run_batch` over a batch of cases
  given as plain data (the resolved scenario's TOML text). Cases shorter than
  :data:`TARGET_TASK_S` are batched together, but never so many that there are fewer than
  :data:`TASKS_PER_WORKER` tasks per worker to share out.
- **Results** stream back with ``as_completed``; every finished task's rows are written as one
  Parquet part (:class:`~gtm_adaptive.campaign.table.PartWriter`) before the next result is
  read, with the case's scenario columns added.
- **Failures.** A case that raises is a row with its error (the task catches it). A task whose
  worker died (``KilledWorker``: the local cluster's scheduler allows no silent retry, an
  existing cluster its own ``allowed-failures``) is split and each of its cases submitted once
  more on its own; a case whose worker dies again is a row with that error. Any other task error
  makes rows with the error for its cases. One bad case never stops the campaign.
- **Resume.** Cases whose id already has an ``ok`` row in the folder are skipped (with
  ``keep_logs``: an ``ok`` row that names its log, so that a case measured without one flies
  again for it).
- **Logs.** With the campaign's ``keep_logs`` each case's ``fly`` measure writes its MCAP log,
  in the worker, to ``DIR/logs/`` (:mod:`gtm_adaptive.campaign.logs`); a run first removes the
  partial logs of the cases a kill left unfinished.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import logging
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from gtm_adaptive import paths
from gtm_adaptive.campaign import folder as campaign_folder
from gtm_adaptive.campaign import logs, measures, table
from gtm_adaptive.campaign.folder import Folder, as_folder
from gtm_adaptive.campaign.spec import Campaign, CampaignError, Case, toml_value, value_at
from gtm_adaptive.errors import UserError
from gtm_adaptive.registry import registered
from gtm_adaptive.signals import held_signals

#: A task should take about this long (s). A task costs the scheduler about a millisecond and the
#: client 10-25 ms of its own CPU (its part written and fsynced, read back into
#: ``results.parquet`` at the end), which on a machine whose cores the workers fill is taken from
#: them: the shipped campaign of 1,008 delay-margin searches (some 1.5 s of CPU each) in tasks of
#: one case cost the client 25 s of CPU, in tasks of three 12 s (measured with a task that
#: returns at once, load average 13 on 2 cores).
TARGET_TASK_S = 5.0
#: At least this many tasks per worker, so that the last tasks share out evenly.
TASKS_PER_WORKER = 4
#: How long an existing cluster is given to have a worker, and to answer at all (s).
WORKER_WAIT_S = 30.0
CONNECT_TIMEOUT_S = 10.0

CASE_COLUMNS = ("case.index", "case.id", "case.status", "case.error", "case.attempts",
                "case.wall_s", "case.cpu_s", "case.started", "case.worker", "case.overrides")

__all__ = [
    "TARGET_TASK_S",
    "TASKS_PER_WORKER",
    "RunResult",
    "batches",
    "open_client",
    "payload",
    "run",
]


@dataclass
class RunResult:
    """What one run of a campaign did."""

    total: int = 0          # cases in the campaign
    skipped: int = 0        # already done in the folder (resume)
    submitted: int = 0      # cases run this time
    ok: int = 0
    failed: int = 0
    departed: int = 0
    retried: int = 0        # cases submitted again after their worker died
    workers_left: list = field(default_factory=list)    # workers that left during the run
    workers_joined: list = field(default_factory=list)  # ... and that joined (restarted)
    tasks: int = 0
    workers: int = 0
    elapsed_s: float = 0.0  # from the first submit to the last result
    case_s: float = 0.0     # sum of the cases' own wall times
    cpu_s: float = 0.0      # sum of the cases' CPU times (below case_s on a shared machine)
    gap_s: float = 0.0      # sum over workers of the time between one case's end and the next
    interrupted: bool = False
    lost: str = ""          # why the cluster was lost, if it was
    error: str = ""         # why a part or the table could not be written (a full disk)
    results: str | None = None

    @property
    def scheduling_cost(self) -> float:
        """Time the workers wait between cases (dispatch, results, the client's writing) as a
        share of the time they spend in cases: ``gap_s / case_s``."""
        return self.gap_s / self.case_s if self.case_s > 0 else math.nan

    @property
    def idle(self) -> float:
        """``1 - case time / (workers x elapsed)``: the share of worker time not spent in cases,
        the scheduling cost and the last tasks' imbalance together."""
        if self.elapsed_s <= 0 or self.workers <= 0:
            return math.nan
        return 1.0 - self.case_s / (self.workers * self.elapsed_s)

    def as_dict(self) -> dict:
        d = asdict(self)
        for name in ("scheduling_cost", "idle"):
            v = getattr(self, name)
            d[name] = v if math.isfinite(v) else None
        return d


# ---------------------------------------------------------------------------------------------
# cluster


def _worker_check() -> dict:
    """Runs on each worker: the package and what a case flies import (so the first case's wall
    time is its own), and the package's version."""
    import gtm_adaptive.delay_margin
    import gtm_adaptive.flight
    import gtm_adaptive.mimo
    import gtm_adaptive.summary  # noqa: F401
    from gtm_adaptive._version import __version__

    return {"gtm_adaptive": __version__}


#: Where a local cluster serves its dashboard: this machine only, as its scheduler and workers.
DASHBOARD_ADDRESS = "127.0.0.1:8787"
#: The largest handshake a Dask scheduler's first message may be (it is a few hundred bytes).
MAX_HANDSHAKE_BYTES = 1 << 16


def scheduler_address(text: str, flag: str = "--scheduler") -> tuple[str, str, int]:
    """``(tcp://HOST:PORT, HOST, PORT)`` of a scheduler address given as ``tcp://HOST:PORT`` or
    ``HOST:PORT`` (an IPv6 host in brackets).

    Raises
    ------
    UserError
        Anything else (another scheme, no port, a port out of range), naming what is allowed.
    """
    allowed = ("allowed: tcp://HOST:PORT, the address that `dask scheduler` prints (e.g. "
               "tcp://192.168.1.5:8786)")
    raw = text.strip()
    shown = paths.shown(text) if raw and raw == text else repr(text)
    scheme, sep, rest = raw.partition("://")
    if not sep:
        scheme, rest = "tcp", raw
    if scheme.lower() != "tcp":
        raise UserError(f"{flag} {shown}: the {paths.shown(scheme)}:// protocol is not supported "
                        f"(a campaign connects over TCP); {allowed}")
    host, colon, port_text = rest.rpartition(":")
    if host.startswith("[") and host.endswith("]"):
        host = host[1:-1]
    if not colon or not host or not port_text.isdigit() or any(
            c in host for c in "/[]@ ") or not 0 < int(port_text) < 65536:
        raise UserError(f"{flag} {shown}: is not an address of a Dask scheduler; {allowed}")
    port = int(port_text)
    shown_host = f"[{host}]" if ":" in host else host
    return f"tcp://{shown_host}:{port}", host, port


def probe_scheduler(host: str, port: int, timeout_s: float, flag: str = "--scheduler") -> None:
    """Check, within ``timeout_s``, that a Dask scheduler listens at ``host:port``: one sends its
    handshake as soon as a connection is made (a length-prefixed msgpack message). What comes
    back is checked before anything is sized by it: its length must be that of a handshake, and
    it must decode to one. Nothing is sent.

    Raises
    ------
    UserError
        Nothing listens, nothing answers in time, or the answer is not Dask's.
    """
    import socket
    import struct

    where = f"{flag} tcp://{host}:{port}" if ":" not in host else f"{flag} tcp://[{host}]:{port}"
    deadline = time.monotonic() + timeout_s

    def recv_exactly(sock, n: int) -> bytes:
        data = b""
        while len(data) < n:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError
            sock.settimeout(left)
            chunk = sock.recv(n - len(data))
            if not chunk:
                raise EOFError
            data += chunk
        return data

    try:
        sock = socket.create_connection((host, port), timeout=timeout_s)
    except (OSError, ValueError, UnicodeError) as exc:
        reason = "timed out" if isinstance(exc, TimeoutError) else paths._reason(exc)
        raise UserError(f"{where}: cannot connect to the Dask scheduler ({reason}); allowed: "
                        "the tcp://HOST:PORT address that `dask scheduler` prints") from None
    try:
        with sock:
            head = recv_exactly(sock, 8)
            (size,) = struct.unpack("<Q", head)
            if not 16 <= size <= MAX_HANDSHAKE_BYTES:
                raise ValueError(f"it began with {head!r}")
            body = recv_exactly(sock, size)
            (frames,) = struct.unpack_from("<Q", body)
            if not 1 <= frames <= (size - 8) // 8:
                raise ValueError("its frame count does not fit its length")
            from distributed.protocol import loads
            from distributed.protocol.utils import unpack_frames

            message = loads(unpack_frames(body))
            if not isinstance(message, dict) or "python" not in message:
                raise ValueError("its first message is not a Dask handshake")
    except TimeoutError:
        raise UserError(f"{where}: nothing answered within {timeout_s:g} s as a Dask scheduler "
                        "does at once; it is not a Dask scheduler, or not reachable") from None
    except EOFError:
        raise UserError(f"{where}: the server closed the connection without the handshake a "
                        "Dask scheduler sends; it is not a Dask scheduler") from None
    except OSError as exc:
        raise UserError(f"{where}: the connection failed ({paths._reason(exc)})") from None
    except Exception as exc:  # noqa: BLE001 - anything else came back
        raise UserError(f"{where}: the server answered, but not with Dask's protocol "
                        f"({paths.shown(str(exc))[:100]}); it is not a Dask scheduler") from None


@contextlib.contextmanager
def open_client(scheduler: str | None = None, workers: int | None = None,
                dashboard_address: str | None = DASHBOARD_ADDRESS):
    """A Dask client: on a new local cluster, or on the scheduler at ``scheduler``.

    Parameters
    ----------
    scheduler : str, optional
        ``tcp://HOST:PORT`` of an existing scheduler.
    workers : int, optional
        Worker processes of the local cluster (default: the cores this process may use).
    dashboard_address : str or None
        Where the local cluster serves its dashboard (default :data:`DASHBOARD_ADDRESS`, this
        machine only; ``"127.0.0.1:0"``: any free port; None: none).

    Raises
    ------
    UserError
        The scheduler cannot be reached, has no worker, or its workers cannot import the
        package.
    """
    import dask
    from distributed import Client, LocalCluster

    with _quiet_distributed(), _open_client(Client, LocalCluster, dask, scheduler, workers,
                                            dashboard_address) as client:
        yield client


@contextlib.contextmanager
def _quiet_distributed():
    """Dask's own log records stay off the terminal: the campaign reports what happened (a
    worker's death, a lost scheduler) in its rows and its messages."""
    names = ["distributed", *(n for n in list(logging.root.manager.loggerDict)
                              if n.startswith("distributed."))]
    logs = [logging.getLogger(n) for n in names]  # some have levels of their own (config)
    levels = [log.level for log in logs]
    for log in logs:
        log.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for log, level in zip(logs, levels):
            log.setLevel(level)


@contextlib.contextmanager
def _open_client(Client, LocalCluster, dask, scheduler, workers, dashboard_address):
    if scheduler:
        scheduler, host, port = scheduler_address(scheduler)
        probe_scheduler(host, port, CONNECT_TIMEOUT_S)
        try:
            client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            raise UserError(f"--scheduler {scheduler}: cannot connect to the Dask scheduler: "
                            f"{exc}; allowed: the tcp://HOST:PORT address that `dask "
                            "scheduler` prints") from None
        try:
            try:
                client.wait_for_workers(1, timeout=WORKER_WAIT_S)
            except TimeoutError:
                raise UserError(f"--scheduler {scheduler}: no worker joined the scheduler "
                                f"within {WORKER_WAIT_S:g} s; start some with `dask worker "
                                f"{scheduler}`") from None
            try:
                client.run(_worker_check)
            except Exception as exc:  # noqa: BLE001 - any failure of the import on a worker
                raise UserError(f"--scheduler {scheduler}: the cluster's workers cannot run "
                                f"campaign tasks ({type(exc).__name__}: {exc}); install "
                                "gtm-adaptive on every worker's Python") from None
            yield client
        finally:
            client.close()
        return
    from gtm_adaptive.delay_margin import default_workers

    n = workers or default_workers()
    # One task per worker thread at a time (no task waits on a worker), so a worker that dies
    # takes only the task it was running with it; no silent retry by the scheduler.
    with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                          "distributed.scheduler.worker-saturation": 1.0}):
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=dashboard_address, silence_logs=logging.CRITICAL,
                               scheduler_kwargs={"allowed_failures": 0},
                               preload=["gtm_adaptive.campaign.worker_setup"])
    try:
        client = Client(cluster)
        try:
            client.run(_worker_check)
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def dashboard_link(client) -> str | None:
    """The address of the cluster's dashboard, if it serves one."""
    try:
        if "dashboard" not in client.scheduler_info().get("services", {}):
            return None
        return client.dashboard_link
    except Exception:  # noqa: BLE001 - no dashboard to show
        return None


def parallelism(client) -> int:
    """Threads the cluster runs tasks on (one per worker process here)."""
    try:
        return max(1, sum(client.nthreads().values()))
    except Exception:  # noqa: BLE001 - a cluster that cannot say: take one
        return 1


# ---------------------------------------------------------------------------------------------
# tasks


def payload(case: Case, campaign: Campaign, attempt: int = 1, *,
            log_folder: str | Path | None = None, log_name: str | None = None) -> dict:
    """A case as the plain data a task receives; with ``log_folder`` (absolute: the workers
    write there on their own file system) the ``fly`` measure keeps its log as ``log_name``
    (default :func:`gtm_adaptive.campaign.logs.log_name`)."""
    p = {"id": case.id, "index": case.index, "scenario_toml": case.scenario.to_toml(),
         "source": f"{campaign.scenario_path.name} (campaign {campaign.name}, case "
                   f"{case.index})",
         "measures": campaign.measure_spec(), "attempt": attempt}
    added = registered()
    if added:  # what this process' scripts registered: the workers register it too
        p["registered"] = added
    if log_folder is not None and "fly" in p["measures"]:
        name = log_name or logs.log_name(case.index, case.id)
        p["log"] = {"folder": str(log_folder), "name": name,
                    "relative": f"{logs.LOGS}/{name}", "background": logs.BACKGROUND}
    return p


def batches(costs: list[float], workers: int, size: int | None = None) -> list[list[int]]:
    """Consecutive groups of case positions: about :data:`TARGET_TASK_S` of work each, at least
    :data:`TASKS_PER_WORKER` groups per worker when there are enough cases (or ``size`` each)."""
    n = len(costs)
    if n == 0:
        return []
    if size is None:
        mean = sum(costs) / n
        by_cost = max(1, math.ceil(TARGET_TASK_S / max(mean, 1e-3)))
        by_balance = max(1, n // (TASKS_PER_WORKER * max(1, workers)))
        size = min(by_cost, by_balance)
    return [list(range(i, min(n, i + size))) for i in range(0, n, size)]


def _scenario_values(case: Case, columns: list[str], axis_keys: set[str]) -> dict:
    resolved = case.scenario.resolved()
    out = {}
    for k in columns:
        v = value_at(resolved, k)
        if k in axis_keys and isinstance(v, (list, dict)):
            v = toml_value(v)
        out[k] = v
    return out


def _failed_row(case: Case, error: str, attempts: int) -> dict:
    return {"case.id": case.id, "case.index": case.index, "case.status": "failed",
            "case.error": error, "case.attempts": attempts, "case.wall_s": None,
            "case.cpu_s": None, "case.started": None, "case.worker": None}


def _is_worker_death(exc: BaseException) -> bool:
    from distributed import KilledWorker

    return isinstance(exc, KilledWorker)


def _write_json(out: Folder, name: str, obj) -> None:
    out.write_text(name, json.dumps(obj, indent=1, default=str) + "\n")


def _example(spec_cases: list, missing: set[str]) -> str:
    for c in spec_cases:
        if isinstance(c, dict) and c.get("id") in missing:
            values = c.get("values")
            if isinstance(values, dict) and values:
                text = ", ".join(f"{k}={json.dumps(v)}" for k, v in values.items())
                return f" (e.g. its case {c.get('index')}: {paths.shown(text)[:120]})"
            return f" (e.g. its case {c.get('index')})"
    return ""


def check_folder(campaign: Campaign, out_dir, resume: bool, cases: list[Case]) -> Folder:
    """Refuse a folder the campaign may not write into (see :mod:`.folder`): someone else's, one
    holding a link of a campaign file's name, another campaign's, or this campaign's results
    without ``resume``. Returns the folder."""
    out = as_folder(out_dir)
    state = out.inspect()
    if state.kind == "foreign":
        out.refuse_foreign(state)
    out.refuse_problems(state)
    if state.kind != "campaign":
        return out
    try:
        spec = campaign_folder.read_campaign_json(out)
        name, recorded = spec.get("name") or "", [c["id"] for c in spec.get("cases", [])]
    except CampaignError:  # marked, but its campaign.json is gone or damaged: its rows say
        spec, name = {}, (state.marker or {}).get("campaign", "")
        recorded = sorted(table.all_ids(out))
    ids = {c.id for c in cases}
    missing = {i for i in recorded if i not in ids}
    what = f"the campaign {json.dumps(name)}" if isinstance(name, str) and name else \
        "another campaign"
    if missing:
        raise CampaignError(
            f"--out {out.shown()}: holds {what} ({len(recorded)} cases), which is not the "
            f"campaign of {paths.shown(campaign.source)}: {len(missing)} of its cases are not "
            f"cases of this file{_example(spec.get('cases', []), missing)}; "
            + ("--resume continues a campaign only with a file that has every one of its "
               "cases (an edited campaign may add cases); " if resume else "")
            + "choose another folder")
    if not resume:
        measured = table.all_ids(out)
        if measured:
            done = len(table.done_ids(out) & ids)
            raise CampaignError(f"--out {out.shown()}: holds the results of this campaign "
                                f"({done} of its {len(cases)} cases done); add --resume to "
                                "continue it, or choose another folder")
    return out


def prepare(campaign: Campaign, out_dir, resume: bool) -> tuple[list[Case], set]:
    """Check the folder (:func:`check_folder`), mark it as the campaign's and write the
    campaign into it; the cases and the ids already done (with ``keep_logs``: whose ``ok`` row
    names its log)."""
    cases = campaign.cases()
    out = check_folder(campaign, out_dir, resume, cases)
    done = set(logs.done_logs(out)) if campaign.keep_logs else table.done_ids(out)
    out.mark(campaign.name)
    out.write_text("campaign.toml", campaign.text)
    _write_json(out, campaign_folder.CAMPAIGN_JSON, {
        **campaign.to_dict(),
        "scenario_columns": campaign.scenario_columns(cases),
        "cases": [{"index": c.index, "id": c.id, "values": c.values,
                   "overrides": list(c.overrides)} for c in cases]})
    return cases, done


def run(campaign: Campaign, out_dir: str | Path, client, *, resume: bool = False,
        batch_size: int | None = None, progress=None, task=None) -> RunResult:
    """Run the campaign's cases not yet done in ``out_dir`` on ``client``'s cluster.

    Parameters
    ----------
    campaign : Campaign
    out_dir : path
        The campaign folder (created by the caller).
    client : distributed.Client
    resume : bool
        Continue the campaign already in ``out_dir`` (without it a folder with results is
        refused).
    batch_size : int, optional
        Cases per task (default: sized by :func:`batches`).
    progress : callable, optional
        ``progress(done, failed, total)`` after each finished task (``done`` counts the cases
        already in the folder).
    task : callable, optional
        The task function (default :func:`gtm_adaptive.campaign.measures.run_batch`).

    Returns
    -------
    RunResult
        Also on Ctrl-C (``interrupted``) and when the cluster is lost (``lost``): every case
        whose task finished is in the folder's parts and in ``results.parquet``.
    """
    from distributed import as_completed

    task = task or measures.run_batch
    out = as_folder(out_dir)
    started = time.time()
    cases, done = prepare(campaign, out, resume)
    order = {c.id: c.index for c in cases}
    todo = [c for c in cases if c.id not in done]
    result = RunResult(total=len(cases), skipped=len(cases) - len(todo))
    columns = campaign.scenario_columns(cases)
    axis_keys = {a.key for a in campaign.axes}
    first = [*CASE_COLUMNS, *columns]
    by_id = {c.id: c for c in todo}
    log_folder = None
    log_names: dict[str, str] = {}
    if campaign.keep_logs:
        out.subfolder(logs.LOGS)  # made here, and never a link
        log_folder = Path(out.path).resolve() / logs.LOGS
        logs.remove_partials(out)  # no case is running into the folder (it is held)
        taken = set(logs.done_logs(out).values())
        log_names = {c.id: logs.log_name(c.index, c.id, taken) for c in todo}
    writer = table.PartWriter(out)
    workers = parallelism(client)
    result.workers = workers
    spec = campaign.measure_spec()
    groups = batches([measures.estimate_s(c.scenario, spec) for c in todo], workers,
                     batch_size)
    pending: dict = {}
    spans: dict = {}  # worker -> (start, end) of its cases, for the gaps between them
    t0 = time.perf_counter()
    watch = _WorkerWatch(client, out.note)

    def submit(group: list[Case], attempt: int) -> None:
        fut = client.submit(task, [payload(c, campaign, attempt, log_folder=log_folder,
                                           log_name=log_names.get(c.id)) for c in group],
                            pure=False)
        pending[fut] = (group, attempt)
        result.tasks += 1
        ac.add(fut)

    def record(rows: list[dict]) -> None:
        # whole or not at all: a Ctrl-C here waits for the part to be written and counted, so
        # that the summary counts exactly the rows the table keeps
        with held_signals():
            _record(rows)

    def _record(rows: list[dict]) -> None:
        for r in rows:
            case = by_id[r["case.id"]]
            r["case.overrides"] = list(case.overrides)
            r.update(_scenario_values(case, columns, axis_keys))
        writer.write(rows, first)
        for r in rows:
            if r.get("case.status") == "ok":
                result.ok += 1
                if r.get("fly.status") == "departed":
                    result.departed += 1
            else:
                result.failed += 1
            if r.get("case.wall_s"):
                result.case_s += r["case.wall_s"]
                result.cpu_s += r.get("case.cpu_s") or 0.0
                spans.setdefault(r.get("case.worker"), []).append(
                    (r["case.started"], r["case.started"] + r["case.wall_s"]))

    ac = as_completed()
    result.submitted = len(todo)
    if progress:
        progress(result.skipped, 0, result.total)
    try:
        for g in groups:
            submit([todo[i] for i in g], 1)
        for fut in ac:
            group, attempt = pending.pop(fut)
            if fut.status == "finished":
                rows = fut.result()
            else:
                exc = fut.exception() if fut.status == "error" else None
                if exc is None:  # cancelled: the scheduler went away
                    result.lost = (f"the task was cancelled ({fut.status}); the connection "
                                   "to the scheduler was lost")
                    break
                if _is_worker_death(exc) and attempt == 1:
                    for c in group:
                        submit([c], 2)
                        result.retried += 1
                    continue
                what = ("the worker running it died" + (" again" if attempt > 1 else "")
                        if _is_worker_death(exc) else "the task failed")
                rows = [_failed_row(c, f"{what}: {type(exc).__name__}: {exc}", attempt)
                        for c in group]
            record(rows)
            watch.check(result)
            if progress:
                progress(result.skipped + result.ok + result.failed, result.failed,
                         result.total)
    except KeyboardInterrupt:
        result.interrupted = True
    except table.TableWriteError as exc:  # a full disk: the parts written are kept
        result.error = str(exc)
    except OSError as exc:  # the connection to an existing scheduler broke
        result.lost = f"{type(exc).__name__}: {exc}"
    finally:
        result.elapsed_s = time.perf_counter() - t0
        watch.check(result, force=True)
        for worker_spans in spans.values():
            worker_spans.sort()
            result.gap_s += sum(max(0.0, b[0] - a[1])
                                for a, b in itertools.pairwise(worker_spans))
        if pending:
            with contextlib.suppress(Exception):
                client.cancel(list(pending))
        try:
            path = table.write_results(out, order)
            result.results = str(path) if path else None
        except table.TableWriteError as exc:
            result.error = result.error or str(exc)
        try:
            _append_run(out, started, result)
        except CampaignError as exc:
            out.note(f"the run was not recorded in runs.json: {exc}")
    return result


class _WorkerWatch:
    """Notices workers that leave the cluster or join it during a run (a worker killed and
    restarted by its nanny, one added to an existing cluster), at most once a second, and says
    so through ``note``."""

    def __init__(self, client, note, every_s: float = 1.0) -> None:
        self.client, self.note, self.every_s = client, note, every_s
        self.known = self._workers()
        self.last = time.monotonic()

    def _workers(self) -> set[str] | None:
        try:
            return set(self.client.scheduler_info().get("workers", {}))
        except Exception:  # noqa: BLE001 - a lost scheduler is the run's own error to report
            return None

    def check(self, result: RunResult, force: bool = False) -> None:
        if self.known is None or (not force and time.monotonic() - self.last < self.every_s):
            return
        self.last = time.monotonic()
        now = self._workers()
        if now is None:
            return
        for w in sorted(self.known - now):
            result.workers_left.append(w)
            self.note(f"worker {w} left the cluster; the case it was running, if any, is run "
                      "again")
        for w in sorted(now - self.known):
            result.workers_joined.append(w)
            self.note(f"worker {w} joined the cluster")
        self.known = now


def _append_run(out: Folder, started: float, result: RunResult) -> None:
    runs: list | None = []
    why = "not a list"
    if out.kind_of("runs.json") is not None:
        try:
            runs = json.loads(out.read_bytes("runs.json", campaign_folder.MAX_JSON_BYTES))
        except (CampaignError, ValueError, RecursionError) as exc:
            runs, why = None, str(exc)[:120]
        if not isinstance(runs, list):  # kept aside, not lost: it is the folder's history
            aside = f"runs-unreadable-{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.json"
            try:
                with out._dir() as fd:
                    os.replace("runs.json", aside, src_dir_fd=fd, dst_dir_fd=fd)
            except OSError as exc:
                out.note(f"{out.shown('runs.json')} could not be read ({why}) nor kept aside "
                         f"({exc.strerror or exc}); this run is not added to it")
                return
            out.note(f"{out.shown('runs.json')} could not be read ({why}); kept as "
                     f"{out.shown(aside)}, and a new one begun")
            runs = []
    runs.append({"started": time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(started)),
                 "finished": time.strftime("%Y-%m-%dT%H:%M:%S"), **result.as_dict()})
    _write_json(out, "runs.json", runs)
