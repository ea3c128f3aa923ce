"""Open registries: what the package ships, what installed plugins declare, what scripts add.

A :class:`Registry` holds named entries of one kind (adaptive laws, plants, campaign measures).
An entry comes from one of three places, looked up in this order:

1. the package itself (its built-in entries, by the dotted path of the module or object);
2. an installed distribution's entry point in the registry's group (``gtm_adaptive.laws``,
   ``gtm_adaptive.plants``, ``gtm_adaptive.measures``), declared in its ``pyproject.toml``::

       [project.entry-points."gtm_adaptive.laws"]
       my_law = "my_package.my_law"

   the entry point's name is the entry's name and its value the dotted path of the module (or
   ``module:attribute``) that defines it;
3. a script's :meth:`Registry.register` call, by dotted path too.

Everything is kept by dotted path and imported when first used, so that the command line, the
scenario schema and its documentation, the delay-margin search's worker processes and a
campaign's Dask workers all see the same entries: an installed plugin is found by every process
of the environment, and a script's registrations are handed to worker processes by path
(:func:`registered`, :func:`restore`).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator
from typing import Any

__all__ = ["Registry", "load", "path_of", "registered", "restore"]

_REGISTRIES: dict[str, Registry] = {}
#: The module that defines each of the package's registries (imported by :func:`restore`).
HOMES = {"gtm_adaptive.laws": "gtm_adaptive.fcc.laws",
         "gtm_adaptive.plants": "gtm_adaptive.assembly",
         "gtm_adaptive.measures": "gtm_adaptive.campaign.measure"}


class Registry:
    """Named entries of one kind, built in, installed (entry points) or registered by a script.

    Parameters
    ----------
    group : str
        The entry-point group (``gtm_adaptive.laws``).
    builtins : dict of str to str
        The package's own entries: name -> dotted path (``module`` or ``module:attribute``), in
        the order listings show them (the first is the default).
    what : str
        What an entry is, for messages (``adaptive law``).
    check : callable, optional
        ``check(name, entry)`` raises :class:`TypeError` naming what is wrong with a loaded entry
        (a law module without ``NAME``...); called once per entry when it is first loaded.
    """

    def __init__(self, group: str, builtins: dict[str, str], what: str,
                 check: Callable[[str, Any], None] | None = None) -> None:
        self.group = group
        self.what = what
        self._builtins = dict(builtins)
        self._check = check
        self._added: dict[str, str] = {}
        self._installed: dict[str, str] | None = None
        self._loaded: dict[str, Any] = {}
        _REGISTRIES[group] = self

    # -- where the entries are -------------------------------------------------------------------
    def installed(self) -> dict[str, str]:
        """The entries of installed distributions' entry points (read once)."""
        if self._installed is None:
            from importlib.metadata import entry_points

            found: dict[str, str] = {}
            for ep in entry_points(group=self.group):
                found.setdefault(ep.name, ep.value)
            self._installed = found
        return self._installed

    def paths(self) -> dict[str, str]:
        """Every entry's dotted path by name: built in, then installed, then registered."""
        out = dict(self._builtins)
        for name, path in self.installed().items():
            out.setdefault(name, path)
        for name, path in self._added.items():
            out.setdefault(name, path)
        return out

    def names(self) -> tuple[str, ...]:
        """The entries' names, the built-in default first."""
        return tuple(self.paths())

    @property
    def default(self) -> str:
        """The first built-in entry's name."""
        return next(iter(self._builtins))

    def __contains__(self, name: object) -> bool:
        return name in self.paths()

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    # -- using them ------------------------------------------------------------------------------
    def get(self, name: str) -> Any:
        """The entry ``name``, imported and checked on first use.

        Raises
        ------
        KeyError
            For a name that is not registered (the message lists the registered ones).
        """
        if name in self._loaded:
            return self._loaded[name]
        paths = self.paths()
        if name not in paths:
            raise KeyError(f"unknown {self.what} {name!r}; known: {', '.join(paths)}")
        entry = load(paths[name])
        if self._check is not None:
            self._check(name, entry)
        self._loaded[name] = entry
        return entry

    def register(self, name: str, path: str) -> None:
        """Add the entry ``name`` at the dotted ``path`` (``module`` or ``module:attribute``),
        importing and checking it now so that a fault shows where it is made.

        Raises
        ------
        ValueError
            For a name that a built-in or installed entry already has.
        TypeError
            For an entry that is not of this registry's kind (the registry's check).
        """
        if not isinstance(name, str) or not name.replace("-", "_").isidentifier():
            raise ValueError(f"{self.what} name {name!r}: allowed: a Python identifier (with "
                             "hyphens)")
        taken = {**self._builtins, **self.installed()}
        if name in taken and taken[name] != path:
            raise ValueError(f"{self.what} {name!r} is already {taken[name]}")
        entry = load(path)
        if self._check is not None:
            self._check(name, entry)
        self._added[name] = path
        self._loaded[name] = entry

    def unregister(self, name: str) -> None:
        """Remove an entry a script registered (for tests and interactive use)."""
        self._added.pop(name, None)
        self._loaded.pop(name, None)


def load(path: str) -> Any:
    """The module at a dotted ``path``, or the attribute of ``module:attribute``."""
    module_path, _, attribute = path.partition(":")
    module = importlib.import_module(module_path)
    if not attribute:
        return module
    obj: Any = module
    for part in attribute.split("."):
        obj = getattr(obj, part)
    return obj


def path_of(obj: Any, anchor: Any = None) -> str:
    """``module:attribute`` of a module-level object, found by identity in the module that
    defines ``anchor`` (default ``obj``; a function of the object, for an instance).

    Raises
    ------
    TypeError
        When that module holds no attribute that is ``obj``.
    """
    import sys

    module = getattr(anchor if anchor is not None else obj, "__module__", None)
    for attribute, value in vars(sys.modules.get(module) or _Empty).items():
        if value is obj:
            return f"{module}:{attribute}"
    raise TypeError(f"{obj!r}: allowed: a module-level attribute of an importable module "
                    "(or its dotted path module:attribute)")


class _Empty:
    pass


def registered() -> dict[str, dict[str, str]]:
    """What scripts registered, by group: to hand to worker processes (:func:`restore`)."""
    return {group: dict(r._added) for group, r in _REGISTRIES.items() if r._added}


def restore(state: dict[str, dict[str, str]]) -> None:
    """Register in this process what :func:`registered` gave in another (a worker's set-up).

    The package's registries are imported here when needed (:data:`HOMES`); another group must
    have been imported by the caller.

    Raises
    ------
    KeyError
        For a group no imported module defines.
    """
    for group, entries in (state or {}).items():
        if group not in _REGISTRIES and group in HOMES:
            importlib.import_module(HOMES[group])
        reg = _REGISTRIES[group]
        for name, path in entries.items():
            if name not in reg.paths():
                reg.register(name, path)
