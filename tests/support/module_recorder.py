"""Which modules of the package the tests of a run exercise: a pytest plugin that
``tests/conftest.py`` loads only when ``GTM_ADAPTIVE_MODULE_COVER`` names a file
(``tools/module_cover.py`` sets it).

A module counts as exercised when one of its own functions or methods runs while a test runs
(its setup, call or teardown), in the test process or one of its threads: importing it is not
enough, nor its code run at import (module and class bodies, comprehensions, lambdas). A module
that defines no function (a package's ``__init__`` re-exporting names, a table of constants, a
protocol whose methods are stubs) counts when it was imported. Code run in other processes (a CLI run as a
subprocess, Dask workers) is not seen, so the count errs on the side of too little.

At the end of the session the plugin writes, as JSON, each module of the package with
``"ran"``, ``"imported"`` (no function to run) or ``"missed"``.
"""

from __future__ import annotations

import ast
import inspect
import json
import sys
import threading
from pathlib import Path

import pytest

PACKAGE = "gtm_adaptive"


def package_modules(root: Path) -> dict[str, Path]:
    """Every module of the package below ``root`` (the folder ``gtm_adaptive``), by its dotted
    name, except ``__main__``."""
    modules = {}
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root.parent).with_suffix("").parts
        if parts[-1] == "__main__":
            continue
        if parts[-1] == "__init__":
            parts = parts[:-1]
        modules[".".join(parts)] = path.resolve()
    return modules


def _is_stub(node: ast.FunctionDef | ast.AsyncFunctionDef) -> bool:
    """A body of a docstring and ``...`` or ``pass`` only (a protocol's method)."""
    body = node.body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str):
        body = body[1:]
    return all(isinstance(s, ast.Pass) or (isinstance(s, ast.Expr)
               and isinstance(s.value, ast.Constant) and s.value.value is Ellipsis)
               for s in body)


def defines_functions(path: Path) -> bool:
    """Whether the module's source defines a function or a method, other than a stub, anywhere."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return any(isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not _is_stub(node)
               for node in ast.walk(tree))


class ModuleCover:
    """Records the files whose functions ran while a test ran."""

    def __init__(self, out: Path) -> None:
        self.out = out
        self.ran: set[str] = set()
        self.active = False

    def _profile(self, frame, event, arg):
        if event == "call" and self.active:
            code = frame.f_code
            if code.co_flags & inspect.CO_OPTIMIZED and not code.co_name.startswith("<"):
                self.ran.add(code.co_filename)

    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_protocol(self, item, nextitem):
        self.active = True
        try:
            yield
        finally:
            self.active = False

    def pytest_sessionstart(self, session) -> None:
        sys.setprofile(self._profile)
        threading.setprofile(self._profile)

    def pytest_sessionfinish(self, session, exitstatus) -> None:
        sys.setprofile(None)
        threading.setprofile(None)
        import gtm_adaptive

        ran = {str(Path(f).resolve()) for f in self.ran if f.endswith(".py")}
        imported = {name for name in sys.modules if name.split(".")[0] == PACKAGE}
        report = {}
        for name, path in package_modules(Path(gtm_adaptive.__file__).parent).items():
            if str(path) in ran:
                report[name] = "ran"
            elif name in imported and not defines_functions(path):
                report[name] = "imported"
            else:
                report[name] = "missed"
        self.out.write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
