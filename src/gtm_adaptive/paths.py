"""Where the project's files are, and the rules for the files it writes.

Data files: a wheel carries ``aircraft/`` and ``scenarios/`` inside the package as
``gtm_adaptive/_data``; an editable install or a plain checkout uses the folders at the top of
the repository.

Input files (scenarios, campaign files, flight logs, a campaign folder's own files) are opened by
:func:`open_regular` and read by :func:`read_regular`: a regular file only (a device, a pipe, a
folder is refused without being read or waited on), of a bounded size.

Output files (flight logs, Rerun recordings): :func:`check_writable` refuses, before any work, a
path that cannot be written; :func:`claim_file` takes the file when the work starts, atomically,
so that no two writers share a file and no file is overwritten unless that was asked for;
:func:`safe_file_stem` makes any text (a flight's name) fit to be part of a file name.
"""

from __future__ import annotations

import errno
import os
import re
import stat
import unicodedata
from dataclasses import dataclass
from pathlib import Path

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: no locks, the exclusive creation holds
    fcntl = None

_PACKAGE = Path(__file__).resolve().parent
_REPO = _PACKAGE.parent.parent


def _data_dir(name: str) -> Path:
    for candidate in (_PACKAGE / "_data" / name, _REPO / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(
        f"the project's '{name}' folder was found neither in the package "
        f"({_PACKAGE / '_data' / name}) nor in the source tree ({_REPO / name})"
    )


def jsbsim_root() -> Path:
    """Root folder for JSBSim: it holds ``aircraft/<name>/<name>.xml`` and ``aircraft/engine``.

    Returns
    -------
    pathlib.Path
        The folder whose ``aircraft`` subfolder is the project's aircraft folder.
    """
    return _data_dir("aircraft").parent


def aircraft_dir() -> Path:
    """The project's ``aircraft/`` folder."""
    return _data_dir("aircraft")


def scenarios_dir() -> Path:
    """The project's ``scenarios/`` folder (shipped scenario files)."""
    return _data_dir("scenarios")


NAME_MAX_BYTES = 255
"""Longest file name (one path component) most file systems take, bytes (UTF-8)."""

IF_EXISTS = ("refuse", "replace", "rename")
"""What :func:`claim_file` does with a file that exists: refuse it, replace it (a regular file
only, and only once no other writer holds it), or take the first free name ``<stem>-2<suffix>``,
``<stem>-3<suffix>``, ..."""

_MAX_RENAMES = 10_000


def shown(path: object) -> str:
    """A path as a message shows it: as it is when printable, else quoted with escapes."""
    text = os.fspath(path) if isinstance(path, (str, os.PathLike)) else str(path)
    if isinstance(text, bytes):
        text = os.fsdecode(text)
    return text if text.isprintable() else repr(text)


def _reason(exc: BaseException) -> str:
    if isinstance(exc, ValueError):
        return "the path contains a NUL character" if "null" in str(exc) else str(exc)
    if isinstance(exc, OSError) and exc.errno == errno.ENAMETOOLONG:
        return "a name in the path is too long for the file system (at most about "\
               f"{NAME_MAX_BYTES} bytes a name)"
    return (exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)) or \
        type(exc).__name__


def file_kind(mode: int) -> str:
    """What a file that is not a regular file is, for a message ("a pipe")."""
    for test, name in ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a pipe"),
                       (stat.S_ISSOCK, "a socket"), (stat.S_ISLNK, "a symbolic link")):
        if test(mode):
            return name
    return "not a regular file"


def open_regular(path: str | os.PathLike, what: str, error: type[Exception], *,
                 allowed: str = "a regular file", missing: str = "", shown_as: str | None = None,
                 nofollow: bool = False, dir_fd: int | None = None) -> tuple[int, int]:
    """Open an input file for reading: a regular file only, never waited on.

    The file is opened non-blocking (opening a pipe must not wait for a writer) and checked on
    its descriptor, so what is read is what was checked.

    Parameters
    ----------
    path : path
        The file (relative to ``dir_fd`` when given).
    what : str
        What it is, for messages ("scenario file").
    error : exception class
        Raised with a message naming the file, why, and ``allowed``.
    allowed : str
        What is allowed, for the messages that refuse a kind of file.
    missing : str
        Appended to the message of a file that does not exist.
    shown_as : str, optional
        The path as messages show it (default :func:`shown`).
    nofollow : bool
        Refuse a symbolic link (the last component) instead of following it.
    dir_fd : int, optional
        A folder's descriptor that ``path`` is relative to.

    Returns
    -------
    (int, int)
        The descriptor (the caller closes it) and the file's size in bytes.
    """
    where = shown(path) if shown_as is None else shown_as
    flags = (os.O_RDONLY | os.O_CLOEXEC | getattr(os, "O_NONBLOCK", 0)
             | getattr(os, "O_NOCTTY", 0) | (getattr(os, "O_NOFOLLOW", 0) if nofollow else 0))
    try:
        fd = os.open(path, flags, dir_fd=dir_fd)
    except FileNotFoundError:
        raise error(f"{what} {where} does not exist{missing}") from None
    except ValueError:  # a NUL in the path
        raise error(f"{what} {where} cannot be read: the path holds a NUL character") from None
    except OSError as exc:
        if nofollow and exc.errno == errno.ELOOP:
            raise error(f"{what} {where} is a symbolic link; allowed: {allowed}") from None
        raise error(f"{what} {where} cannot be read: {_reason(exc)}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise error(f"{what} {where} is {file_kind(info.st_mode)}; allowed: {allowed}")
        os.set_blocking(fd, True)
    except BaseException as exc:
        os.close(fd)
        if isinstance(exc, OSError):
            raise error(f"{what} {where} cannot be read: {_reason(exc)}") from None
        raise
    return fd, info.st_size


def read_regular(path: str | os.PathLike, what: str, error: type[Exception], *,
                 max_bytes: int, missing: str = "", shown_as: str | None = None,
                 nofollow: bool = False, dir_fd: int | None = None) -> bytes:
    """The bytes of an input file: a regular file (:func:`open_regular`) of at most
    ``max_bytes``; one that is larger, or grows beyond it while it is read, is refused."""
    where = shown(path) if shown_as is None else shown_as
    cap = f"at most {max_bytes} bytes" + (f" ({max_bytes >> 20} MiB)"
                                          if max_bytes >= 1 << 20 and not max_bytes % (1 << 20)
                                          else "")
    fd, size = open_regular(path, what, error, allowed=f"a regular file of {cap}",
                            missing=missing, shown_as=where, nofollow=nofollow, dir_fd=dir_fd)
    with os.fdopen(fd, "rb") as fh:
        if size > max_bytes:
            raise error(f"{what} {where} is {size} bytes; allowed: {cap}")
        try:
            data = fh.read(max_bytes + 1)
        except OSError as exc:
            raise error(f"{what} {where} cannot be read: {_reason(exc)}") from None
    if len(data) > max_bytes:
        raise error(f"{what} {where} grew beyond {cap} while it was read")
    return data


def read_text(path: str | os.PathLike, what: str, error: type[Exception], *, max_bytes: int,
              missing: str = "", shown_as: str | None = None, nofollow: bool = False,
              dir_fd: int | None = None) -> str:
    """The UTF-8 text of an input file (:func:`read_regular`); text that is not UTF-8 is
    refused."""
    data = read_regular(path, what, error, max_bytes=max_bytes, missing=missing,
                        shown_as=shown_as, nofollow=nofollow, dir_fd=dir_fd)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        where = shown(path) if shown_as is None else shown_as
        raise error(f"{what} {where} is not UTF-8 text: {exc}") from None


def check_writable(path: Path, what: str, error: type[Exception], *,
                   exists_ok: bool = True, hint: str = "") -> None:
    """Refuse, before any work, an output path that cannot be written.

    Missing parent folders are created.

    Parameters
    ----------
    path : Path
        The file to be written.
    what : str
        What it is, for the message ("the flight log").
    error : exception class
        Raised with a message naming the path and why.
    exists_ok : bool
        False: a path that exists is refused too (``hint`` says what to do instead).
    hint : str
        Appended to the message that refuses an existing file.
    """
    where = shown(path)
    try:
        path = Path(path)
        info = _lstat(path)
        if info is not None and stat.S_ISLNK(info.st_mode):
            target = _stat(path)
            info = target if target is not None else info
        if info is not None:
            if stat.S_ISDIR(info.st_mode):
                raise error(f"cannot write {what} {where}: it is a directory")
            if not stat.S_ISREG(info.st_mode) and not stat.S_ISLNK(info.st_mode):
                raise error(f"cannot write {what} {where}: it exists and is not a regular file "
                            "(a device, a pipe or a socket); allowed: a new file, or a regular "
                            "file to replace")
            if not exists_ok:
                raise error(f"{what} {where} already exists and is not overwritten"
                            + (f"; {hint}" if hint else ""))
        parent = path.parent
        try:
            parent.mkdir(parents=True, exist_ok=True)
        except (OSError, ValueError) as exc:
            raise error(f"cannot write {what} {where}: cannot create its folder "
                        f"{shown(parent)} ({_reason(exc)})") from None
        if not os.access(parent, os.W_OK | os.X_OK):
            raise error(f"cannot write {what} {where}: permission denied on {shown(parent)}")
        if info is not None and not os.access(path, os.W_OK):
            raise error(f"cannot write {what} {where}: permission denied")
        _check_name_length(path)
    except error:
        raise
    except (OSError, ValueError) as exc:
        raise error(f"cannot write {what} {where}: {_reason(exc)}") from None


def _lstat(path: Path) -> os.stat_result | None:
    try:
        return os.lstat(path)
    except FileNotFoundError:
        return None
    except NotADirectoryError:
        return None


def _stat(path: Path) -> os.stat_result | None:
    try:
        return os.stat(path)
    except (FileNotFoundError, NotADirectoryError):
        return None


def _check_name_length(path: Path) -> None:
    try:
        limit = os.pathconf(path.parent, "PC_NAME_MAX")
    except (OSError, ValueError):
        limit = NAME_MAX_BYTES
    if len(os.fsencode(path.name)) > limit:
        raise OSError(errno.ENAMETOOLONG, os.strerror(errno.ENAMETOOLONG))


@dataclass
class Claim:
    """A file taken by :func:`claim_file`.

    Attributes
    ----------
    fd : int
        Open for writing, at the start of an empty file, locked (``flock``) for as long as any
        copy of it is open. Whoever holds it closes it (:meth:`close`, or a file object made
        from it).
    path : Path
        The file (another name than asked for in ``rename`` mode).
    created : bool
        Whether the claim created the file (it did not exist before).
    identity : tuple of int
        The file's device and inode.
    """

    fd: int
    path: Path
    created: bool
    identity: tuple[int, int] = (0, 0)

    def close(self) -> None:
        """Close the descriptor (the lock goes when no copy of it is open)."""
        try:
            os.close(self.fd)
        except OSError:
            pass

    def remove(self) -> None:
        """Delete the file, if this claim created it and the path still names it (a file that
        was there before, or that someone put in its place since, is never deleted)."""
        if not self.created:
            return
        now = _lstat(self.path)
        if now is not None and (now.st_dev, now.st_ino) == self.identity:
            try:
                os.unlink(self.path)
            except OSError:
                pass


def claim_file(path: Path, what: str, error: type[Exception], *, if_exists: str = "refuse",
               hint: str = "") -> Claim:
    """Take an output file for writing, atomically, at the moment the work starts.

    A new file is created exclusively (``O_EXCL``): of two writers asking for the same new
    file, one gets it and the other is refused (or, in ``rename`` mode, gets the next free
    name). The file is then locked (``flock``), and a file held by another writer is refused
    in every mode. Nothing is truncated before the file is taken.

    Parameters
    ----------
    path : Path
        The file.
    what : str
        What it is, for messages.
    error : exception class
        Raised, with a message naming the path, when the file cannot be taken.
    if_exists : {"refuse", "replace", "rename"}
        See :data:`IF_EXISTS`. Only a regular file is ever replaced.
    hint : str
        Appended to the message that refuses an existing file.

    Returns
    -------
    Claim
    """
    if if_exists not in IF_EXISTS:
        raise ValueError(f"if_exists={if_exists!r}; allowed: {', '.join(IF_EXISTS)}")
    path = Path(path)
    check_writable(path, what, error, exists_ok=if_exists != "refuse", hint=hint)
    candidates = [path]
    if if_exists == "rename":
        candidates = (path if k == 1 else path.with_name(f"{path.stem}-{k}{path.suffix}")
                      for k in range(1, _MAX_RENAMES + 1))
    flags = os.O_WRONLY | os.O_CLOEXEC | getattr(os, "O_NOFOLLOW", 0)
    for candidate in candidates:
        try:
            fd = os.open(candidate, flags | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            if if_exists == "rename":
                continue
            if if_exists == "refuse":
                raise error(f"{what} {shown(candidate)} already exists and is not overwritten"
                            + (f"; {hint}" if hint else "")) from None
            return _replace(candidate, what, error)
        except (OSError, ValueError) as exc:
            raise error(f"cannot write {what} {shown(candidate)}: {_reason(exc)}") from None
        claim = Claim(fd, candidate, True, _identity(fd))
        _lock(claim, what, error)
        return claim
    raise error(f"cannot write {what}: {shown(path)} and the {_MAX_RENAMES - 1} names after it "
                "are taken")


def _replace(path: Path, what: str, error: type[Exception]) -> Claim:
    """Take an existing regular file, emptying it once it is locked."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CLOEXEC | os.O_NONBLOCK)
    except (OSError, ValueError) as exc:
        raise error(f"cannot write {what} {shown(path)}: {_reason(exc)}") from None
    claim = Claim(fd, path, False, _identity(fd))
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise error(f"cannot write {what} {shown(path)}: it exists and is not a regular "
                        "file (a device, a pipe or a socket); it is never replaced")
        _lock(claim, what, error)
        os.set_blocking(fd, True)
        os.ftruncate(fd, 0)
    except error:
        claim.close()
        raise
    except OSError as exc:
        claim.close()
        raise error(f"cannot write {what} {shown(path)}: {_reason(exc)}") from None
    return claim


def _identity(fd: int) -> tuple[int, int]:
    info = os.fstat(fd)
    return info.st_dev, info.st_ino


def _lock(claim: Claim, what: str, error: type[Exception]) -> None:
    if fcntl is None:  # pragma: no cover
        return
    try:
        fcntl.flock(claim.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        claim.close()
        raise error(f"cannot write {what} {shown(claim.path)}: another flight is writing it; "
                    "allowed: a file no other writer holds") from None
    except OSError:
        pass  # a file system without locks: the exclusive creation still holds


_UNSAFE = re.compile(r"[^\w.+-]+")


def safe_file_stem(text: str, *, max_bytes: int = 120, default: str = "flight") -> str:
    """``text`` made fit to be part of one file name, whatever it holds.

    Letters, digits, ``.``, ``+``, ``-`` and ``_`` are kept; every other run of characters (path
    separators, spaces, control characters, ...) becomes one ``_``. Leading dots are dropped (no
    hidden files, no ``..``), and the result is cut to at most ``max_bytes`` bytes of UTF-8 (on
    a character boundary). An empty result is ``default``.
    """
    text = unicodedata.normalize("NFC", str(text))
    text = "".join(c if c.isprintable() and _encodable(c) else "_" for c in text)
    stem = _UNSAFE.sub("_", text).lstrip(".")
    raw = stem.encode("utf-8")
    if len(raw) > max_bytes:
        stem = raw[:max_bytes].decode("utf-8", errors="ignore")
    stem = stem.rstrip(".")
    return stem or default


def _encodable(c: str) -> bool:
    try:
        c.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True
