"""A campaign's output folder: the campaign's alone, written only inside it, never through a link.

Layout (see :mod:`gtm_adaptive.campaign.table` for the table, :mod:`.logs` for the logs)::

    DIR/.gtm-adaptive-campaign   the marker: this folder is a campaign's (its name, when made)
    DIR/.campaign.lock           held by the command writing into DIR (:func:`hold`)
    DIR/campaign.toml, campaign.json, runs.json, results.parquet, report.md, figure.png (.pdf, .svg)
    DIR/parts/, DIR/logs/

The rules every writer follows:

- **Whose folder.** A campaign writes only into an empty (or new) folder, which it marks as its
  own with :data:`MARKER`, or into a folder so marked (:func:`inspect`). A folder that is
  neither, a user's folder with files of the same names say, is refused with what it holds,
  before anything is written into it. A folder of an earlier version (no marker, but nothing
  besides a campaign's own files and a ``campaign.json`` of a campaign) counts as marked.
- **Which campaign.** A marked folder belongs to the campaign whose cases it records
  (``campaign.json``): the engine continues it (``--resume``) with a campaign file that has
  every one of those cases, and refuses any other (:func:`read_campaign_json`).
- **No links.** Every file and subfolder is opened relative to the folder's own descriptor with
  ``O_NOFOLLOW``: a symbolic link inside the folder is refused, named, never followed, so that
  nothing is written outside ``DIR``. Every file is written to a temporary name of its writer's
  own (process id and a random part, created exclusively) and renamed into place, so two
  writers never share a temporary file and a file is whole or absent.
- **One writer at a time.** :func:`hold` takes an exclusive ``flock`` on the lock file, which
  the system releases however the process ends. A campaign holds it while it runs; so does
  ``campaign-report`` while it gathers the table and writes the report. A holder that is a
  report is waited for (a report takes seconds); a running campaign is refused with its
  process id.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import stat
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: folders are not guarded
    fcntl = None

from gtm_adaptive import paths
from gtm_adaptive.campaign.spec import CampaignError

MARKER = ".gtm-adaptive-campaign"
LOCK = ".campaign.lock"
PARTS = "parts"
LOGS = "logs"
RESULTS = "results.parquet"
CAMPAIGN_JSON = "campaign.json"
#: The files and folders a campaign writes into its folder (and nothing else).
FILES = ("campaign.toml", CAMPAIGN_JSON, "runs.json", RESULTS, "report.md", "figure.png",
         "figure.pdf", "figure.svg")
FOLDERS = (PARTS, LOGS)
OWN = (MARKER, LOCK, *FILES, *FOLDERS)
#: Largest JSON file of the folder read (campaign.json of MAX_CASES cases is about 20 MB).
MAX_JSON_BYTES = 256 << 20
#: How long a writer waits for a campaign-report that holds the folder (s).
REPORT_WAIT_S = 120.0
_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_DIRECTORY = getattr(os, "O_DIRECTORY", 0)

__all__ = ["FILES", "LOCK", "MARKER", "OWN", "Folder", "FolderState", "hold"]


@dataclass
class FolderState:
    """What a folder holds: ``kind`` is ``"empty"`` (nothing, or only the lock), ``"campaign"``
    (marked, or of an earlier version: ``earlier``), or ``"foreign"``."""

    kind: str
    entries: list[str] = field(default_factory=list)
    marker: dict | None = None
    earlier: bool = False
    problems: list[str] = field(default_factory=list)  # links and wrong kinds among its own


_SHOWN = 6  # names a message lists


def _listing(names: list[str], limit: int = _SHOWN) -> str:
    shown = [paths.shown(n) for n in names[:limit]]
    more = len(names) - limit
    return ", ".join(shown) + (f" and {more} more" if more > 0 else "")


class Folder:
    """A campaign folder, its files reached only through its own descriptor, never a link.

    Parameters
    ----------
    path : path
        The folder (a link given as the folder itself is followed; none inside it is).
    note : callable, optional
        Called with a one-line message about something skipped (a damaged part); default:
        collected in :attr:`notes`.
    """

    def __init__(self, path: str | os.PathLike, note: Callable[[str], None] | None = None):
        self.given = Path(path)
        self.notes: list[str] = []
        self._note = note

    @property
    def path(self) -> Path:
        return self.given

    def __fspath__(self) -> str:
        return os.fspath(self.given)

    def __str__(self) -> str:
        return str(self.given)

    def note(self, message: str) -> None:
        if message in self.notes:
            return
        self.notes.append(message)
        if self._note is not None:
            self._note(message)

    def shown(self, *parts: str) -> str:
        return paths.shown(self.given.joinpath(*parts))

    # -- descriptors ----------------------------------------------------------------------------
    @contextlib.contextmanager
    def _dir(self, sub: str | None = None, create: bool = False) -> Iterator[int]:
        """The folder's descriptor (or its subfolder ``sub``'s, reached with no-follow)."""
        try:
            top = os.open(self.given, os.O_RDONLY | _DIRECTORY | os.O_CLOEXEC)
        except (OSError, ValueError) as exc:
            raise CampaignError(f"{self.shown()}: cannot open the folder: "
                                f"{paths._reason(exc)}") from None
        try:
            if sub is None:
                yield top
                return
            if create:
                try:
                    os.mkdir(sub, 0o777, dir_fd=top)
                except FileExistsError:
                    pass  # a folder (or a link or a file, refused just below)
                except OSError as exc:
                    raise CampaignError(f"cannot create {self.shown(sub)}: "
                                        f"{paths._reason(exc)}") from None
            try:
                fd = os.open(sub, os.O_RDONLY | _DIRECTORY | _NOFOLLOW | os.O_CLOEXEC,
                             dir_fd=top)
            except FileNotFoundError:
                raise
            except OSError as exc:
                raise CampaignError(self._not_kind(sub, "a folder", top, exc)) from None
            try:
                yield fd
            finally:
                os.close(fd)
        finally:
            os.close(top)

    def _not_kind(self, name: str, kind: str, dir_fd: int, exc: OSError | None = None,
                  where: str | None = None) -> str:
        where = self.shown(name) if where is None else where
        try:
            info = os.stat(name, dir_fd=dir_fd, follow_symlinks=False)
        except OSError:
            info = None
        if info is not None and stat.S_ISLNK(info.st_mode):
            try:
                target = f" (to {paths.shown(os.readlink(name, dir_fd=dir_fd))})"
            except OSError:
                target = ""
            return (f"{where} is a symbolic link{target}; a campaign folder holds "
                    f"no links (nothing is written outside it): remove the link, or choose "
                    f"another folder")
        what = ("not readable" if info is None else "a regular file"
                if stat.S_ISREG(info.st_mode) else paths.file_kind(info.st_mode))
        reason = f" ({paths._reason(exc)})" if exc is not None and info is None else ""
        return (f"{where} is {what}{reason}; allowed: {kind} (the campaign's own), "
                f"or nothing of that name")

    # -- what it holds ---------------------------------------------------------------------------
    def exists(self) -> bool:
        try:
            return stat.S_ISDIR(os.stat(self.given).st_mode)
        except (OSError, ValueError):
            return False

    def entries(self) -> list[str]:
        with self._dir() as fd:
            return os.listdir(fd)

    def kind_of(self, name: str, sub: str | None = None) -> int | None:
        """The mode of ``name`` (not following a link), None when there is none."""
        try:
            with self._dir(sub) as fd:
                return os.stat(name, dir_fd=fd, follow_symlinks=False).st_mode
        except FileNotFoundError:
            return None

    def inspect(self) -> FolderState:
        """Whether the folder is empty, a campaign's, or someone else's (see the module)."""
        names = self.entries()
        others = [n for n in names if n != LOCK]
        problems = []
        with self._dir() as fd:
            for name in names:
                if name not in OWN:
                    continue
                try:
                    mode = os.stat(name, dir_fd=fd, follow_symlinks=False).st_mode
                except FileNotFoundError:  # gone meanwhile
                    continue
                want = stat.S_ISDIR if name in FOLDERS else stat.S_ISREG
                if not want(mode):
                    problems.append(self._not_kind(name, "a folder" if name in FOLDERS
                                                   else "a regular file", fd))
        if not others:
            return FolderState("empty", names, problems=problems)
        if MARKER in names:
            marker = self._read_marker()
            return FolderState("campaign", names, marker=marker, problems=problems)
        if (CAMPAIGN_JSON in names and all(n in OWN or self._temporary(n) for n in names)
                and not problems and self._campaign_json_or_none() is not None):
            return FolderState("campaign", names, earlier=True)
        return FolderState("foreign", names, problems=problems)

    @staticmethod
    def _temporary(name: str) -> bool:
        return name.startswith(".") and name.endswith(".tmp")

    def refuse_foreign(self, state: FolderState, flag: str = "--out") -> None:
        """Raise the refusal of a folder that is not a campaign's, naming what it holds."""
        entries = sorted(n for n in state.entries if n != LOCK)
        names = []
        for n in entries[:_SHOWN]:
            mode = self.kind_of(n)
            names.append(f"{n} (a symbolic link)" if mode is not None and stat.S_ISLNK(mode)
                         else f"{n}/" if mode is not None and stat.S_ISDIR(mode) else n)
        names += entries[_SHOWN:]
        raise CampaignError(
            f"{flag} {self.shown()}: is not a campaign folder (it holds {_listing(names)}, and "
            f"no {MARKER} marker); a campaign writes only into a new or empty folder or its "
            "own: choose another folder")

    def refuse_problems(self, state: FolderState) -> None:
        if state.problems:
            raise CampaignError(state.problems[0])

    def _read_marker(self) -> dict:
        try:
            data = json.loads(self.read_bytes(MARKER, 1 << 16))
        except (CampaignError, ValueError, RecursionError):
            return {}
        return data if isinstance(data, dict) else {}

    def _campaign_json_or_none(self) -> dict | None:
        try:
            return read_campaign_json(self)
        except CampaignError:
            return None

    def mark(self, name: str) -> None:
        """Mark the folder as the campaign ``name``'s (once: an existing marker is kept)."""
        from gtm_adaptive._version import __version__

        if self.kind_of(MARKER) is not None:
            return
        text = json.dumps({"campaign": name, "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
                           "gtm_adaptive": __version__}) + "\n"
        self.write_bytes(MARKER, text.encode())

    # -- reading and writing ---------------------------------------------------------------------
    def open_read(self, name: str, sub: str | None = None, what: str = "file") -> int:
        """A descriptor of the regular file ``name`` (never a link), for reading."""
        with self._dir(sub) as dfd:
            fd, _ = paths.open_regular(name, what, CampaignError, nofollow=True, dir_fd=dfd,
                                       shown_as=self.shown(*(p for p in (sub, name) if p)),
                                       allowed="a regular file (a campaign folder holds no "
                                               "links)")
            return fd

    def read_bytes(self, name: str, max_bytes: int, sub: str | None = None) -> bytes:
        with self._dir(sub) as dfd:
            return paths.read_regular(name, "file", CampaignError, max_bytes=max_bytes,
                                      nofollow=True, dir_fd=dfd,
                                      shown_as=self.shown(*(p for p in (sub, name) if p)))

    def subfolder(self, name: str) -> Path:
        """The subfolder ``name``, made if missing; a link or a file of that name is refused."""
        with self._dir(name, create=True):
            pass
        return self.given / name

    def write_bytes(self, name: str, data: bytes | Callable, sub: str | None = None,
                    fsync: bool = False) -> Path:
        """Write ``name`` (in ``sub``) whole: to a temporary name of this writer's own, then
        renamed into place. ``data`` is the bytes, or ``data(file)`` writes them.

        Raises
        ------
        CampaignError
            A link or folder of that name, or the file cannot be written (a full disk): the
            message names the file and the reason.
        """
        where = self.shown(*(p for p in (sub, name) if p))
        with self._dir(sub, create=sub is not None) as dfd:
            with contextlib.suppress(FileNotFoundError):
                mode = os.stat(name, dir_fd=dfd, follow_symlinks=False).st_mode
                if not stat.S_ISREG(mode):
                    raise CampaignError(self._not_kind(name, "a regular file", dfd,
                                                       where=where))
            tmp = f".{name}.{os.getpid()}-{uuid.uuid4().hex[:12]}.tmp"
            try:
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | _NOFOLLOW
                             | os.O_CLOEXEC, 0o666, dir_fd=dfd)
            except OSError as exc:
                raise CampaignError(f"cannot write {where}: {paths._reason(exc)}") from None
            try:
                with os.fdopen(fd, "wb") as fh:
                    if callable(data):
                        data(fh)
                    else:
                        fh.write(data)
                    fh.flush()
                    if fsync:
                        os.fsync(fh.fileno())
                os.replace(tmp, name, src_dir_fd=dfd, dst_dir_fd=dfd)
            except BaseException as exc:
                with contextlib.suppress(OSError):
                    os.unlink(tmp, dir_fd=dfd)
                if isinstance(exc, OSError):
                    raise CampaignError(f"cannot write {where}: {paths._reason(exc)}") from None
                raise
        return self.given / name if sub is None else self.given / sub / name

    def write_text(self, name: str, text: str) -> Path:
        return self.write_bytes(name, text.encode("utf-8"))

    def list_names(self, sub: str) -> list[str]:
        """The names in the subfolder ``sub`` (none when it is missing)."""
        try:
            with self._dir(sub) as fd:
                return os.listdir(fd)
        except FileNotFoundError:
            return []

    def unlink(self, name: str, sub: str | None = None) -> bool:
        try:
            with self._dir(sub) as fd:
                os.unlink(name, dir_fd=fd)
            return True
        except OSError:
            return False


def as_folder(out: str | os.PathLike | Folder) -> Folder:
    return out if isinstance(out, Folder) else Folder(out)


# -- campaign.json -------------------------------------------------------------------------------

def _check(cond: bool, where: str, what: str) -> None:
    if not cond:
        raise CampaignError(f"{where}: {what}; it is not the campaign.json a campaign writes")


def _strings(v) -> bool:
    return isinstance(v, list) and all(isinstance(s, str) for s in v)


def read_campaign_json(folder: Folder) -> dict:
    """``DIR/campaign.json``, checked to have the shape a campaign writes.

    Raises
    ------
    CampaignError
        Missing, a link, not JSON, or a field of another type: the message names the field.
    """
    where = folder.shown(CAMPAIGN_JSON)
    try:
        raw = folder.read_bytes(CAMPAIGN_JSON, MAX_JSON_BYTES)
    except CampaignError as exc:
        if folder.kind_of(CAMPAIGN_JSON) is None:
            raise CampaignError(f"{folder.shown()}: no {CAMPAIGN_JSON}; allowed: the --out "
                                "folder of `gtm-adaptive campaign`") from None
        raise exc from None
    try:
        spec = json.loads(raw.decode("utf-8"))
    except (ValueError, RecursionError) as exc:
        raise CampaignError(f"{where} cannot be read: {paths.shown(str(exc))[:200]}") from None
    _check(isinstance(spec, dict), where, "it is not a JSON object")
    for key in ("name", "description", "scenario", "combine", "source"):
        _check(spec.get(key) is None or isinstance(spec[key], str), f"{where}: {key}",
               "is not text")
    for key in ("measures", "set"):
        _check(spec.get(key) is None or _strings(spec[key]), f"{where}: {key}",
               "is not a list of text")
    for key in ("n", "seed"):
        v = spec.get(key)
        _check(v is None or (isinstance(v, int) and not isinstance(v, bool)),
               f"{where}: {key}", "is not an integer")
    options = spec.get("options", {})
    _check(isinstance(options, dict) and all(isinstance(v, dict) for v in options.values()),
           f"{where}: options", "is not an object of objects")
    report = spec.get("report", {})
    _check(isinstance(report, dict), f"{where}: report", "is not an object")
    _check(report.get("metrics") is None or _strings(report["metrics"]),
           f"{where}: report.metrics", "is not a list of text")
    axes = spec.get("axes", [])
    _check(isinstance(axes, list), f"{where}: axes", "is not a list")
    for i, a in enumerate(axes):
        _check(isinstance(a, dict) and isinstance(a.get("key"), str)
               and isinstance(a.get("label", ""), str), f"{where}: axes[{i}]",
               "is not an axis (an object with a key and a label)")
    cases = spec.get("cases", [])
    _check(isinstance(cases, list), f"{where}: cases", "is not a list")
    for i, c in enumerate(cases):
        _check(isinstance(c, dict) and isinstance(c.get("id"), str)
               and isinstance(c.get("index"), int) and not isinstance(c.get("index"), bool),
               f"{where}: cases[{i}]", "is not a case (an object with an id and an index)")
    _check(spec.get("scenario_columns") is None or _strings(spec["scenario_columns"]),
           f"{where}: scenario_columns", "is not a list of text")
    return spec


# -- the hold ------------------------------------------------------------------------------------

@contextlib.contextmanager
def hold(out: str | os.PathLike | Folder, command: str = "campaign",
         flag: str = "--out", existing: bool = False) -> Iterator[Folder]:
    """Hold the campaign folder for this process while the block runs.

    Two writers into one folder at once would mix their parts and overwrite each other's
    table. The hold is an exclusive ``flock`` on ``DIR/.campaign.lock`` (opened with no-follow:
    a link there is refused), which the operating system releases when the process ends however
    it ends, so a campaign killed midway leaves no stale hold. A folder that is not a campaign's
    is refused before the lock file is made in it.

    ``existing``: the folder must already be a campaign's (for ``campaign-report``).

    Raises
    ------
    CampaignError
        The folder is someone else's, or another campaign is running into it (named in the
        message, with its process id).
    """
    folder = as_folder(out)
    state = folder.inspect()
    if state.kind == "foreign":
        folder.refuse_foreign(state, flag)
    if existing and state.kind != "campaign":
        raise CampaignError(f"{flag} {folder.shown()}: holds no campaign (it is empty); allowed: "
                            "the --out folder of `gtm-adaptive campaign`")
    if fcntl is None:  # pragma: no cover - not POSIX
        yield folder
        return
    with folder._dir() as dfd:
        try:
            fd = os.open(LOCK, os.O_RDWR | os.O_CREAT | _NOFOLLOW | os.O_CLOEXEC, 0o644,
                         dir_fd=dfd)
        except OSError as exc:
            if exc.errno == errno.ELOOP:
                raise CampaignError(folder._not_kind(LOCK, "a regular file", dfd)) from None
            raise CampaignError(f"{flag} {folder.shown()}: cannot take the folder's lock "
                                f"{folder.shown(LOCK)}: {paths._reason(exc)}") from None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):  # pragma: no cover - O_NOFOLLOW, O_CREAT
            raise CampaignError(f"{folder.shown(LOCK)} is not a regular file")
        t0 = time.monotonic()
        empty_since = None
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                text = os.pread(fd, 64, 0).decode("ascii", "replace").split()
                pid = text[0] if text else ""
                holder = text[1] if len(text) > 1 else "campaign"
                now = time.monotonic()
                if not text:  # a holder that has just taken the lock says who it is at once
                    empty_since = now if empty_since is None else empty_since
                    if now - empty_since < 2.0:
                        time.sleep(0.05)
                        continue
                else:
                    empty_since = None
                    if holder == "campaign-report" and now - t0 < REPORT_WAIT_S:
                        time.sleep(0.05)  # a report takes seconds
                        continue
                who = f" (process {pid})" if pid.isdigit() else ""
                if holder == "campaign-report":
                    raise CampaignError(f"{flag} {folder.shown()}: a campaign-report{who} has "
                                        f"held this folder for {REPORT_WAIT_S:g} s; wait for it "
                                        "to end") from None
                raise CampaignError(f"{flag} {folder.shown()}: another campaign is running into "
                                    f"this folder{who}; wait for it to end, or choose another "
                                    "folder") from None
        who = f"{os.getpid()} {command}\n".encode()
        os.pwrite(fd, who, 0)  # then cut: the file never reads empty to a waiting writer
        os.ftruncate(fd, len(who))
        yield folder
    finally:
        os.close(fd)
