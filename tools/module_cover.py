"""Does the quick subset of the tests (``pytest -m "not slow"``) exercise every module of the
package? Runs that subset once, in one process, with the recorder of
``tests/support/module_recorder.py`` (a module counts when one of its functions runs during a
test; a module without functions when it is imported), prints the modules it misses and exits
1 if there is one::

    python tools/module_cover.py            # the "not slow" subset
    python tools/module_cover.py -m slow    # any other marker expression
    python tools/module_cover.py --all      # every module's verdict, not only the misses
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-m", dest="marker", default="not slow",
                        help='the pytest marker expression (default: "not slow")')
    parser.add_argument("--all", action="store_true", help="print every module's verdict")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "modules.json"
        env = {**os.environ, "GTM_ADAPTIVE_MODULE_COVER": str(out)}
        # one process: the recorder sees only the process it runs in
        one = ["-n", "0"] if importlib.util.find_spec("xdist") else []
        start = time.perf_counter()
        run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                              *one, "-m", args.marker], check=False, cwd=ROOT, env=env)
        wall = time.perf_counter() - start
        if not out.exists():
            print(f"pytest ended with {run.returncode} and wrote no module list", file=sys.stderr)
            return 2
        report = json.loads(out.read_text(encoding="utf-8"))
    missed = sorted(name for name, verdict in report.items() if verdict == "missed")
    for name, verdict in sorted(report.items()):
        if args.all or verdict == "missed":
            print(f"{verdict:9s}{name}")
    print(f'-m "{args.marker}": {len(report) - len(missed)} of {len(report)} modules exercised '
          f"({wall:.0f} s with the recorder; pytest exit {run.returncode})")
    if run.returncode:
        # the verdicts stand whatever the tests' outcome; a test that times a signal's delivery
        # to the bytecode can fail under the recorder's profile function alone
        print("some tests failed under the recorder: run them without it before believing them",
              file=sys.stderr)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
