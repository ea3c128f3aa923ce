"""One source for the per-step arithmetic, run as Python or compiled with numba.

The flight's per-step arithmetic (the FCC's blocks and adaptive laws, the transport delay, the
measurement, the departure limits, the loop that wires them) is written as *kernels*: plain
Python functions over numpy arrays and floats, marked with :func:`kernel`. A kernel runs as
written wherever it is called from Python (the tests, the blocks' own classes), and
:func:`compiled` gives the same function compiled by numba. Nothing is written twice: the
compiled step is the Python source, and both give the same flight bit for bit (IEEE double
arithmetic in the order written, no fused multiply-add; the tests fly both).

Which one a flight steps (:func:`plan`), by ``GTM_ADAPTIVE_JIT``:

- ``auto`` (the default): compiled once this process has flown, or is about to fly, more than
  :data:`AUTO_STEPS` steps in all, or has numba loaded already; before that, Python. Loading
  numba and its compiled code costs about 0.8 s of CPU per process, as much as some 6,000 steps
  of the Python kernels (about 0.14 ms a step, measured on the 2-core development machine), so
  a ``gtm-adaptive fly`` of less than 50 s (at 120 Hz) runs them as Python, and a campaign, a
  delay-margin search or a longer flight compiles.
- ``1`` (``on``): always compiled; ``0`` (``off``): always Python (a debugger steps through the
  FCC's equations).

Kernels call kernels by name. A kernel that is one of a family (an adaptive law's update, a
basis, an FCC's step) is passed to its caller by :func:`bind`, which gives a copy of the caller
with that name bound, so that each combination is its own compiled function.

Arrays a kernel receives from Python cost a conversion each call (numba builds a view of every
array argument), so the states and parameters of a block diagram live in one float64 buffer,
laid out by a :class:`Layout` of named fields, which :func:`vector`, :func:`matrix` and
:func:`scalar` read inside the kernels.

Compiled code is cached on disk, so that only the first run on a machine compiles (some
seconds per FCC and law; later processes load it in milliseconds):

- where: ``$GTM_ADAPTIVE_CACHE_DIR``, else ``$XDG_CACHE_HOME/gtm-adaptive``, else
  ``~/.cache/gtm-adaptive``; under it ``numba-<version>/<key>/``, the key a hash of everything
  compiled in (the code of every kernel it calls and the constants they read, numba, numpy and
  Python versions), so an edited kernel compiles afresh and never loads stale code. The folder
  can be deleted at any time.
- an installation that cannot be written (site-packages read-only) is no obstacle: the cache
  is not next to the sources. If the cache folder cannot be written either, the kernels are
  compiled in every process (a one-line note on stderr says so and names the variable).
- ``import numba`` happens at the first compiled kernel, not at import of the package, so
  commands that do not fly do not pay for it.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
import tempfile
import time
import types
from collections import namedtuple
from pathlib import Path

import numpy as np

__all__ = ["AUTO_STEPS", "Layout", "bind", "cache_root", "compiled", "enabled", "in_use",
           "interpreted", "kernel", "matrix", "matrix_row", "mode", "plan", "scalar", "vector", "views"]

#: Steps a process flies (in all) as Python before ``auto`` compiles (see the module docstring).
AUTO_STEPS = 6_000

_MARK = "__gtm_kernel__"
_BOUND: dict = {}
_COMPILED: dict = {}
_NESTED: dict = {}
_INTERPRETED: dict = {}
_STATE: dict = {"planned": 0}


def kernel(func):
    """Mark ``func`` as a kernel: plain Python over arrays and floats that :func:`compiled`
    can compile (numba's nopython subset: no Python objects, no allocation on the hot path).
    The function itself is returned unchanged."""
    if func.__code__.co_freevars:
        raise TypeError(f"kernel {func.__qualname__} must not be a closure")
    setattr(func, _MARK, True)
    return func


def is_kernel(obj) -> bool:
    return isinstance(obj, types.FunctionType) and getattr(obj, _MARK, False)


def bind(func, **kernels):
    """A copy of kernel ``func`` in which the global names ``kernels`` mean the given kernels.

    The same arguments give the same copy (so its compiled form is made once per process).

    Examples
    --------
    ``bind(family_step, law_update=mrac.update, basis=rates_angles)`` is the FCC step of MRAC
    with the rates-and-angles basis.
    """
    for name, k in kernels.items():
        if not is_kernel(k):
            raise TypeError(f"bind: {name} = {k!r} is not a kernel")
    key = (func, tuple(sorted(kernels.items())))
    if key not in _BOUND:
        g = dict(func.__globals__)
        g.update(kernels)
        copy = types.FunctionType(func.__code__, g, func.__name__, func.__defaults__)
        copy.__qualname__ = (f"{func.__qualname__}["
                             + ",".join(f"{n}={_label(k)}" for n, k in sorted(kernels.items()))
                             + "]")
        copy.__module__ = func.__module__
        copy.__doc__ = func.__doc__
        setattr(copy, _MARK, True)
        _BOUND[key] = copy
    return _BOUND[key]


def _label(func) -> str:
    return f"{func.__module__.rsplit('.', 1)[-1]}.{func.__qualname__}"


def mode() -> str:
    """``"auto"``, ``"on"`` or ``"off"``, from ``GTM_ADAPTIVE_JIT`` (module docstring)."""
    flag = os.environ.get("GTM_ADAPTIVE_JIT", "auto").strip().lower()
    if flag in ("0", "off", "false", "no"):
        return "off"
    if flag in ("1", "on", "true", "yes"):
        return "on"
    return "auto"


def enabled() -> bool:
    """Whether kernels can be compiled: not with ``GTM_ADAPTIVE_JIT=0``, nor when numba cannot
    be imported (then a one-line note goes to stderr, once)."""
    if mode() == "off":
        return False
    if "numba" not in _STATE:
        try:
            import numba  # noqa: F401
        except ImportError as exc:  # pragma: no cover - numba is a dependency
            _note(f"numba cannot be imported ({exc}); the flight runs its Python source, "
                  "uncompiled")
            _STATE["numba"] = False
        else:
            _STATE["numba"] = True
    return _STATE["numba"]


def plan(steps: int) -> bool:
    """Whether the next ``steps`` steps (a flight's) run compiled; counts them for ``auto``."""
    _STATE["planned"] += int(steps)
    m = mode()
    if m == "off":
        return False
    if m == "auto" and _STATE["planned"] <= AUTO_STEPS and not _numba_loaded():
        return False
    return enabled()


def in_use() -> bool:
    """Whether this process runs compiled kernels already (numba loaded, compiling not off):
    arithmetic outside the flight's step (the metrics tuner's gain search) then takes the
    compiled form of its kernels too, at no start-up cost of its own."""
    return mode() != "off" and _numba_loaded() and enabled()


def _numba_loaded() -> bool:
    return "numba" in sys.modules


def cache_root() -> Path:
    """Where compiled kernels are cached (see the module docstring)."""
    env = os.environ.get("GTM_ADAPTIVE_CACHE_DIR")
    if env:
        return Path(env).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "gtm-adaptive"


def compiled(func):
    """The compiled form of kernel ``func`` (a numba dispatcher, cached on disk), or its
    :func:`interpreted` form when compiling is off (:func:`enabled`)."""
    if not is_kernel(func):
        raise TypeError(f"compiled: {func!r} is not a kernel")
    if not enabled():
        return interpreted(func)
    if func not in _COMPILED:
        _COMPILED[func] = _dispatcher(func, cache_dir=_cache_dir(func))
    return _COMPILED[func]


def interpreted(func):
    """Kernel ``func`` to run as Python on :func:`views` of its buffers: the same code, with
    :func:`matrix` taking a memoryview (whose elements Python reads several times faster than a
    numpy array's)."""
    if not is_kernel(func):
        raise TypeError(f"interpreted: {func!r} is not a kernel")
    if func not in _INTERPRETED:
        g = dict(func.__globals__)
        for n in _names(func.__code__):
            v = g.get(n)
            if v is matrix:
                g[n] = _memoryview_matrix
            elif is_kernel(v):
                g[n] = interpreted(v)
        copy = types.FunctionType(func.__code__, g, func.__name__, func.__defaults__)
        copy.__qualname__ = func.__qualname__
        copy.__module__ = func.__module__
        copy.__doc__ = func.__doc__
        _INTERPRETED[func] = copy
    return _INTERPRETED[func]


def views(*arrays):
    """The arrays as :func:`interpreted` kernels take them (memoryviews; 2-D ones cast)."""
    return tuple(memoryview(a) if a.ndim == 1 else memoryview(a.ravel()).cast("B").cast(
        "d", a.shape) for a in arrays)


def _note(text: str) -> None:
    if text not in _STATE.setdefault("notes", set()):
        _STATE["notes"].add(text)
        sys.stderr.write(f"gtm-adaptive: {text}\n")


def _names(code) -> set[str]:
    names = set(code.co_names)
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= _names(const)
    return names


def _kernels_called(func) -> list:
    """The kernels ``func`` refers to by a global name."""
    g = func.__globals__
    return [g[n] for n in sorted(_names(func.__code__)) if is_kernel(g.get(n))]


def _closure(func) -> list:
    """``func`` and every kernel it calls, directly or not, in a fixed order."""
    seen, order, todo = set(), [], [func]
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        order.append(f)
        todo.extend(_kernels_called(f))
    return sorted(order, key=lambda f: (f.__module__, f.__qualname__))


def _code_digest(code, h) -> None:
    h.update(code.co_code)
    h.update(repr(code.co_names).encode())
    h.update(repr(code.co_varnames).encode())
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            _code_digest(const, h)
        else:
            h.update(repr(const).encode())


def key(func) -> str:
    """The cache key of kernel ``func``: a hash of the code of every kernel it calls, the values
    of the other globals they read, and the versions of numba, numpy and Python."""
    import numba

    h = hashlib.sha256()
    h.update(f"{numba.__version__} {np.__version__} {sys.version}".encode())
    for f in _closure(func):
        h.update(f"{f.__module__}.{f.__qualname__}".encode())
        _code_digest(f.__code__, h)
        g = f.__globals__
        for n in sorted(_names(f.__code__)):
            v = g.get(n)
            if is_kernel(v):
                h.update(f"{n}->{v.__module__}.{v.__qualname__}".encode())
            elif isinstance(v, types.ModuleType):
                h.update(f"{n}->module {v.__name__}".encode())
            elif v is not None:
                h.update(f"{n}={v!r}".encode())
    return h.hexdigest()[:16]


#: A cached kernel not used for this long is removed (when another is cached beside it).
STALE_S = 30 * 86400.0


def _cache_dir(func) -> Path | None:
    import numba

    folder = cache_root() / f"numba-{numba.__version__}" / key(func)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
        os.utime(folder)
        old = time.time() - STALE_S
        for other in folder.parent.iterdir():
            if other != folder and other.is_dir() and other.stat().st_mtime < old:
                shutil.rmtree(other, ignore_errors=True)
    except OSError as exc:
        _note(f"compiled kernels cannot be cached in {cache_root()} "
              f"({exc.strerror or exc}); they are compiled again in every process (set "
              "GTM_ADAPTIVE_CACHE_DIR to a writable folder)")
        return None
    return folder


def _math_overloads() -> None:
    """Teach numba the functions of :mod:`math` that kernels call and numba lacks: ``math.cbrt``
    (Python 3.11), as numba's ``np.cbrt`` of a float, the C library's ``cbrt`` that Python
    calls (the tests check the two bit for bit)."""
    if _STATE.get("overloads"):
        return
    import math

    from numba import extending
    from numba import types as nb_types

    @extending.overload(math.cbrt)
    def _cbrt(x):
        if isinstance(x, nb_types.Float):
            return lambda x: np.cbrt(x)
        return None

    _STATE["overloads"] = True


def _dispatcher(func, cache_dir: Path | None):
    """numba's compiled ``func``: its kernel globals replaced by their compiled forms; cached in
    ``cache_dir`` (None: not cached, for the kernels inlined into a cached caller)."""
    import numba
    from numba.core import config

    _math_overloads()

    g = dict(func.__globals__)
    for n in _names(func.__code__):
        if is_kernel(g.get(n)):
            g[n] = _nested(g[n])
    copy = types.FunctionType(func.__code__, g, func.__name__, func.__defaults__)
    copy.__qualname__ = func.__qualname__
    copy.__module__ = func.__module__
    copy.__doc__ = func.__doc__
    if cache_dir is None:
        return numba.njit(copy)
    saved = config.CACHE_DIR
    config.CACHE_DIR = str(cache_dir)
    try:
        return numba.njit(cache=True)(copy)
    finally:
        config.CACHE_DIR = saved


def _nested(func):
    if func not in _NESTED:
        _NESTED[func] = _dispatcher(func, cache_dir=None)
    return _NESTED[func]


# -- one buffer of named fields ------------------------------------------------------------------
class Layout:
    """Named float64 fields (scalars, vectors, matrices) laid out in one buffer.

    The buffer starts with a header of three numbers per field (offset, rows, columns; columns 0
    for a vector), so that a kernel finds a field by its index alone: :func:`vector`,
    :func:`matrix`, :func:`scalar`. A field's size may be named (``"n"``) and given when the
    buffer is made.

    Parameters
    ----------
    name : str
        What the buffer holds (for the field index type's name).
    fields : sequence of (str, shape)
        Each field's name and shape: ``1`` (a scalar), ``3`` or ``"n"`` (a vector), ``(3, 4)``
        or ``("n", 3)`` (a matrix, row-major).

    Attributes
    ----------
    fields : namedtuple of int
        The index of each field by name, for the kernels (``vector(mem, F.kp)``).
    """

    def __init__(self, name: str, fields) -> None:
        self.specs = tuple((n, s if isinstance(s, tuple) else (s,)) for n, s in fields)
        names = [n for n, _ in self.specs]
        if len(set(names)) != len(names):
            raise ValueError(f"{name}: duplicate field names")
        self.fields = namedtuple(f"{name}Fields", names)(*range(len(names)))
        self._views = namedtuple(f"{name}Views", names)

    def _shapes(self, sizes) -> list[tuple[int, ...]]:
        try:
            return [tuple(int(sizes[d]) if isinstance(d, str) else int(d) for d in s)
                    for _, s in self.specs]
        except KeyError as exc:
            raise ValueError(f"the size {exc} of the layout is not given") from None

    def allocate(self, **sizes) -> np.ndarray:
        """A zeroed buffer for the given named sizes, its header written."""
        shapes = self._shapes(sizes)
        offset = 3 * len(shapes)
        header = []
        for shape in shapes:
            rows, cols = shape[0], (shape[1] if len(shape) > 1 else 0)
            header += [offset, rows, cols]
            offset += rows * max(cols, 1)
        mem = np.zeros(offset)
        mem[:len(header)] = header
        return mem

    def views(self, mem: np.ndarray):
        """The fields of ``mem`` as numpy views (writing one writes the buffer)."""
        out = []
        for i, (_, spec) in enumerate(self.specs):
            o, rows, cols = (int(x) for x in mem[3 * i:3 * i + 3])
            out.append(mem[o:o + rows * max(cols, 1)].reshape((rows, cols)) if cols
                       else mem[o:o + rows])
        return self._views(*out)


@kernel
def vector(mem, i):
    """Field ``i`` of a :class:`Layout` buffer as a vector (a view)."""
    o = int(mem[3 * i])
    return mem[o:o + int(mem[3 * i + 1])]


@kernel
def matrix(mem, i):
    """Field ``i`` of a :class:`Layout` buffer as a matrix (a view)."""
    o = int(mem[3 * i])
    rows = int(mem[3 * i + 1])
    cols = int(mem[3 * i + 2])
    return mem[o:o + rows * cols].reshape((rows, cols))


@kernel
def matrix_row(mem, i, k):
    """Row ``k`` of the matrix field ``i`` of a :class:`Layout` buffer (a view)."""
    cols = int(mem[3 * i + 2])
    o = int(mem[3 * i]) + k * cols
    return mem[o:o + cols]


@kernel
def scalar(mem, i):
    """The value of the one-element field ``i`` of a :class:`Layout` buffer."""
    return mem[int(mem[3 * i])]


def _memoryview_matrix(mem, i):
    """:func:`matrix` of a memoryview buffer, for :func:`interpreted` kernels."""
    o = int(mem[3 * i])
    rows = int(mem[3 * i + 1])
    cols = int(mem[3 * i + 2])
    if rows * cols == 0:  # a memoryview cannot have an empty dimension
        return np.zeros((rows, cols))
    return mem[o:o + rows * cols].cast("B").cast("d", (rows, cols))
