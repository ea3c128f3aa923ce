"""Where the project's data files are, in a source checkout and in an installed wheel.

A wheel carries ``aircraft/`` and ``scenarios/`` inside the package as ``gtm_adaptive/_data``;
an editable install or a plain checkout uses the folders at the top of the repository.
"""

from __future__ import annotations

import os
from pathlib import Path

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


def check_writable(path: Path, what: str, error: type[Exception]) -> None:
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
    """
    if path.is_dir():
        raise error(f"cannot write {what} {path}: it is a directory")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise error(f"cannot write {what} {path}: cannot create its folder {path.parent} "
                    f"({exc.strerror or exc})") from None
    if not os.access(path.parent, os.W_OK | os.X_OK):
        raise error(f"cannot write {what} {path}: permission denied on {path.parent}")
    if path.exists() and not os.access(path, os.W_OK):
        raise error(f"cannot write {what} {path}: permission denied")
