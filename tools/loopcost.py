"""Instructions per closed-loop step of a flight, counted with callgrind (not timed).

``tools/bench.py`` times the flight loop, but the machine is shared, so two builds of the
package compare better by what they execute. This tool counts, for the default damaged
scenario, the instructions of one step of the whole flight process:

``loop``
    the closed loop with no sink (plant, sensors, FCC, tuner, delay, the flight's own rows);
``log``
    the same with the MCAP log written by its writer process (the default): the flight's own
    instructions, and the writer process's apart;
``log-in-process``
    the same with the log encoded and written in the flight's process;
``log-foxglove-sdk``
    the same messages written by the Foxglove SDK's MCAP writer (Rust, in the flight's process
    and its threads; :class:`gtm_adaptive.flightlog.foxglove_server.FoxgloveMcap`), only when
    asked for (``--config``).

How: each configuration is flown twice under ``valgrind --tool=callgrind``, for ``--short`` and
``--long`` seconds of flight; everything but the extra steps is the same in the two processes,
so the difference of their counts divided by the extra steps is the cost of one step (start-up,
trim and the first windows cancel). BLAS thread pools are held to one thread
(``OPENBLAS_NUM_THREADS=1`` and the like), whose idle spinning would otherwise be counted.
The flight's kernels are compiled (``GTM_ADAPTIVE_JIT=1``; ``--python`` counts them run as
Python), and the flight is flown once natively first, so that their compiled code is in the
on-disk cache (:mod:`gtm_adaptive.jit`) before valgrind runs.

``--marks`` counts in one process per configuration instead: valgrind runs the start-up
uninstrumented (``--instr-atstart=no``, several times faster: loading numba's compiled code
under full instrumentation takes many minutes) and a tiny helper library, compiled here with the
system's C compiler and valgrind's ``callgrind.h``, switches instrumentation on for the steps
from ``--short`` to ``--long`` seconds and off after them, so the count is of those steps alone.
The ``log`` configuration's writer process is then counted on its own: the flight runs natively
and only its writer process runs under callgrind (a wrapper given to the sink as the
interpreter to start), for the two flight lengths, so that the writer's start-up cancels. On a
busy machine this takes minutes where the full count takes an hour.

About 1,000 instructions a step move between two runs of the same process (libc's ``strncmp``,
which depends on the memory layout; see ``tools/stepcost.py``).

Usage (from the repository root)::

    python tools/loopcost.py                        # this checkout
    python tools/loopcost.py --src ../other/src     # another checkout's package, same scenario
    python tools/loopcost.py --marks --config loop  # one process, the steps alone (faster)
    python tools/loopcost.py --marks --config loop --config log   # the log, flight and writer
    python tools/loopcost.py --json
    python tools/loopcost.py --scenario turbulence_moderate.toml --config log
    python tools/loopcost.py --config loop --config log-foxglove-sdk
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = "damaged_metrics_driven.toml"
THREAD_POOLS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
CONFIGS = ("loop", "log", "log-in-process")
EXTRA_CONFIGS = ("log-foxglove-sdk",)

#: The flight run under callgrind: argv = config, duration (s), scratch folder, scenario.
FLY = """
import sys
from pathlib import Path
from gtm_adaptive.flight import Flight
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario
config, duration, scratch, name = sys.argv[1], sys.argv[2], Path(sys.argv[3]), sys.argv[4]
scenario = load_scenario(scenarios_dir() / name, [f"duration_s={duration}"])
sinks = []
if config == "log-foxglove-sdk":
    from gtm_adaptive.flightlog.foxglove_server import FoxgloveMcap
    sinks = [FoxgloveMcap(scratch / "flight.mcap")]
elif config != "loop":
    from gtm_adaptive.flightlog import McapSink
    sinks = [McapSink(scratch / "flight.mcap", background=(config == "log"))]
Flight(scenario, sinks=sinks).run()
"""


#: The flight of ``--marks``: argv = config, short (s), long (s), scratch, scenario, helper.
FLY_MARKED = """
import ctypes, sys
from pathlib import Path
from gtm_adaptive.flight import Flight
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario
config, short, long_, scratch, name = (sys.argv[1], float(sys.argv[2]), float(sys.argv[3]),
                                       Path(sys.argv[4]), sys.argv[5])
marks = ctypes.CDLL(sys.argv[6])
scenario = load_scenario(scenarios_dir() / name, [f"duration_s={long_ + 1.0}"])
sinks = []
if config == "log-foxglove-sdk":
    from gtm_adaptive.flightlog.foxglove_server import FoxgloveMcap
    sinks = [FoxgloveMcap(scratch / "flight.mcap")]
elif config != "loop":
    from gtm_adaptive.flightlog import McapSink
    sinks = [McapSink(scratch / "flight.mcap", background=(config == "log"))]
flight = Flight(scenario, sinks=sinks)
flight.reset()
n1, n2 = round(short * scenario.rate_hz), round(long_ * scenario.rate_hz)
step = flight.step
while flight.k < n1:
    step()
marks.gtm_start()
while flight.k < n2:
    step()
marks.gtm_stop()
while flight.status.status == "running":
    step()
"""

#: The flight of ``--marks`` whose log's writer process alone runs under callgrind: argv =
#: duration (s), scratch, scenario, the wrapper that starts the writer under valgrind.
FLY_WRITER = """
import sys
from pathlib import Path
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightlog import McapSink
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario
duration, scratch, name, wrapper = sys.argv[1], Path(sys.argv[2]), sys.argv[3], sys.argv[4]
scenario = load_scenario(scenarios_dir() / name, [f"duration_s={duration}"])
real, sys.executable = sys.executable, wrapper  # the writer process is started through it
sink = McapSink(scratch / "flight.mcap")
sys.executable = real
if not sink.background:
    raise SystemExit("the log's writer process did not start")
Flight(scenario, sinks=[sink]).run()
"""

#: The wrapper of ``FLY_WRITER``: the writer process under callgrind, its count to a file.
WRAPPER = """#!/bin/sh
exec valgrind --tool=callgrind --callgrind-out-file={out} {python} "$@" 2>>{err}
"""


def count_writer(src: Path, duration_s: float, jit: str, scenario: str = SCENARIO) -> int:
    """Instructions of the log's writer process of a flight of ``duration_s`` (the flight
    itself runs natively)."""
    with tempfile.TemporaryDirectory(prefix="gtm-loopcost-") as tmp:
        err = Path(tmp) / "valgrind.err"
        wrapper = Path(tmp) / "writer-under-valgrind"
        wrapper.write_text(WRAPPER.format(out=Path(tmp) / "callgrind.%p.out",
                                          python=sys.executable, err=err))
        wrapper.chmod(0o755)
        script = Path(tmp) / "fly.py"
        script.write_text(FLY_WRITER)
        proc = subprocess.run([sys.executable, str(script), str(duration_s), tmp, scenario,
                               str(wrapper)], env=_env(src, jit), capture_output=True,
                              text=True, check=False)
        if proc.returncode != 0:
            raise SystemExit(f"loopcost: the writer's flight failed:\n{proc.stderr[-2000:]}")
        text = err.read_text() if err.exists() else ""
        counts = [int(n.replace(",", "")) for n in
                  re.findall(r"==\d+== Collected : ([\d,]+)", text)]
        if len(counts) != 1:
            raise SystemExit(f"loopcost: no count of the writer process:\n{text[-1000:]}")
        return counts[0]


#: The helper of ``--marks``: callgrind's client requests as two C functions.
MARKS_C = """
#include <valgrind/callgrind.h>
void gtm_start(void) { CALLGRIND_ZERO_STATS; CALLGRIND_START_INSTRUMENTATION; }
void gtm_stop(void) { CALLGRIND_STOP_INSTRUMENTATION; }
"""


def _env(src: Path, jit: str) -> dict[str, str]:
    return {**os.environ, **dict.fromkeys(THREAD_POOLS, "1"), "GTM_ADAPTIVE_JIT": jit,
            "PYTHONPATH": os.pathsep.join([str(src), os.environ.get("PYTHONPATH", "")])}


def warm(src: Path, jit: str, scenario: str = SCENARIO) -> None:
    """Fly the loop once natively, so that the compiled kernels are cached."""
    with tempfile.TemporaryDirectory(prefix="gtm-loopcost-") as tmp:
        script = Path(tmp) / "fly.py"
        script.write_text(FLY)
        proc = subprocess.run([sys.executable, str(script), "loop", "3.0", tmp, scenario],
                              env=_env(src, jit), capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise SystemExit(f"loopcost: the warm-up flight failed:\n{proc.stderr[-2000:]}")


def marks_library(folder: Path) -> Path:
    """Compile the ``--marks`` helper into ``folder``."""
    src, lib = folder / "marks.c", folder / "libgtmmarks.so"
    src.write_text(MARKS_C)
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        raise SystemExit("loopcost --marks: needs a C compiler (cc) and valgrind's headers")
    proc = subprocess.run([cc, "-O1", "-shared", "-fPIC", "-o", str(lib), str(src)],
                          capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise SystemExit(f"loopcost --marks: the helper did not compile:\n{proc.stderr[-1000:]}")
    return lib


def count_marked(src: Path, config: str, short_s: float, long_s: float, jit: str,
                 scenario: str = SCENARIO) -> int:
    """Instructions of the flight process over the steps from ``short_s`` to ``long_s``."""
    with tempfile.TemporaryDirectory(prefix="gtm-loopcost-") as tmp:
        lib = marks_library(Path(tmp))
        script = Path(tmp) / "fly.py"
        script.write_text(FLY_MARKED)
        proc = subprocess.run(
            ["valgrind", "--tool=callgrind", "--instr-atstart=no",
             f"--callgrind-out-file={Path(tmp) / 'callgrind.%p.out'}", sys.executable,
             str(script), config, str(short_s), str(long_s), tmp, scenario, str(lib)],
            env=_env(src, jit), capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise SystemExit(f"loopcost: the {config} flight failed:\n{proc.stderr[-2000:]}")
        counts = [int(n.replace(",", "")) for n in
                  re.findall(r"==\d+== Collected : ([\d,]+)", proc.stderr)]
        if not counts:
            raise SystemExit("loopcost: valgrind reported no count")
        return counts[0]


def count(src: Path, config: str, duration_s: float, scenario: str = SCENARIO,
          jit: str = "1") -> tuple[int, int]:
    """Instructions of the flight process and of its writer process (0 if none)."""
    with tempfile.TemporaryDirectory(prefix="gtm-loopcost-") as tmp:
        out = Path(tmp) / "callgrind.%p.out"
        env = _env(src, jit)
        script = Path(tmp) / "fly.py"
        script.write_text(FLY)
        proc = subprocess.run(
            ["valgrind", "--tool=callgrind", "--trace-children=yes",
             f"--callgrind-out-file={out}", sys.executable, str(script), config,
             str(duration_s), tmp, scenario],
            env=env, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise SystemExit(f"loopcost: the {config} flight failed:\n{proc.stderr[-2000:]}")
        by_pid = {int(pid): int(n.replace(",", "")) for pid, n in
                  re.findall(r"==(\d+)== Collected : ([\d,]+)", proc.stderr)}
        if not by_pid:
            raise SystemExit("loopcost: valgrind reported no count")
        first = min(by_pid)  # the flight starts first, its writer process after it
        flight = by_pid[first]
        writer = sum(n for pid, n in by_pid.items() if pid != first)
        return flight, writer


def measure(src: Path, short_s: float, long_s: float, scenario: str = SCENARIO,
            configs=CONFIGS, jit: str = "1", marks: bool = False) -> dict[str, object]:
    """Instructions per step of each configuration (see the module docstring)."""
    rate_hz = 120.0
    steps = round((long_s - short_s) * rate_hz)
    result: dict[str, object] = {"src": str(src), "scenario": scenario, "steps": steps,
                                 "jit": jit, "marks": marks}
    warm(src, jit, scenario)
    for config in configs:
        if marks:
            n = count_marked(src, config, short_s, long_s, jit, scenario)
            writer = 0.0
            if config == "log":
                w1 = count_writer(src, short_s, jit, scenario)
                w2 = count_writer(src, long_s, jit, scenario)
                writer = (w2 - w1) / steps
            result[config] = {"flight": n / steps, "writer": writer}
            continue
        f1, w1 = count(src, config, short_s, scenario, jit)
        f2, w2 = count(src, config, long_s, scenario, jit)
        result[config] = {"flight": (f2 - f1) / steps, "writer": (w2 - w1) / steps}
    return result


LABELS = {"log": "+ MCAP log (writer process)", "log-in-process": "+ MCAP log in the process",
          "log-foxglove-sdk": "+ Foxglove SDK's MCAP writer"}


def report(r: dict[str, object]) -> str:
    kernels = "compiled" if r.get("jit", "1") == "1" else "run as Python"
    marks = ("; --marks: the steps alone, the writer process apart" if r.get("marks")
             else "")
    lines = [(f"{r['scenario']} from {r['src']}: instructions per step, over {r['steps']} "
              f"steps (kernels {kernels}{marks})")]
    loop = r["loop"]["flight"] if "loop" in r else None
    if loop is not None:
        lines.append(f"  {'closed loop, no log':<30}{loop:9,.0f}")
    for config, label in LABELS.items():
        if config not in r:
            continue
        c = r[config]
        total = c["flight"] + c["writer"]
        line = f"  {label:<30}{c['flight']:9,.0f}"
        if loop is not None:
            line += f"   (logging {total - loop:,.0f} in all"
            line += f": flight {c['flight'] - loop:,.0f}, writer process {c['writer']:,.0f})" \
                if c["writer"] else ")"
        lines.append(line)
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--src", type=Path, default=ROOT / "src",
                   help="the folder holding the gtm_adaptive package to count (default: this "
                        "checkout's src)")
    p.add_argument("--short", type=float, default=5.0, help="shorter flight, s (default 5)")
    p.add_argument("--long", type=float, default=15.0, help="longer flight, s (default 15)")
    p.add_argument("--scenario", default=SCENARIO,
                   help=f"a shipped scenario's file name (default {SCENARIO})")
    p.add_argument("--config", action="append", choices=CONFIGS + EXTRA_CONFIGS,
                   help="a configuration to count (repeat; default: " + ", ".join(CONFIGS) + ")")
    p.add_argument("--python", action="store_true",
                   help="count the kernels run as Python (GTM_ADAPTIVE_JIT=0), not compiled")
    p.add_argument("--marks", action="store_true",
                   help="count the steps alone in one process per configuration, the start-up "
                        "uninstrumented (needs cc and valgrind's headers; the log's writer "
                        "process is counted apart, the flight running natively)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    a = p.parse_args(argv)
    if shutil.which("valgrind") is None:
        print("loopcost: valgrind is not installed", file=sys.stderr)
        return 2
    if not (a.src / "gtm_adaptive").is_dir():
        print(f"loopcost: --src {a.src}: no gtm_adaptive package there", file=sys.stderr)
        return 2
    if not 0 < a.short < a.long:
        print("loopcost: need 0 < --short < --long", file=sys.stderr)
        return 2
    if not (a.src.parent / "scenarios" / a.scenario).is_file():
        print(f"loopcost: --scenario {a.scenario}: not a scenario in "
              f"{a.src.parent / 'scenarios'}", file=sys.stderr)
        return 2
    r = measure(a.src.resolve(), a.short, a.long, a.scenario, tuple(a.config or CONFIGS),
                "0" if a.python else "1", a.marks)
    print(json.dumps(r, indent=2) if a.json else report(r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
