"""Instructions per bare JSBSim step of the aircraft, counted with callgrind (not timed).

Counts what ``tools/bench.py`` times as its measure (a), with its code: ``fdm.run()`` plus
reading every property the sensors read and writing the three commands, through held property
nodes, with the commands a closed-loop flight of the scenario sent. Instructions do not depend on the load of a
shared machine, so two builds of the aircraft compare exactly.

How: the closed loop is flown once here (natively) to record its commands. Then, for each of two
step counts ``n1 < n2``, a process under ``valgrind --tool=callgrind`` loads and trims the
aircraft and replays the first ``n1`` (``n2``) commands; everything but the replayed steps is the
same in both processes, so the difference of their counts over ``n2 - n1`` is the cost of one
step, flown from ``n1 / rate`` to ``n2 / rate`` seconds. The same difference is taken function by
function (``callgrind_annotate``), inclusive, to show where a step's instructions go.

Usage (from the repository root)::

    python tools/stepcost.py                    # undamaged (nominal.toml) and damaged (the default)
    python tools/stepcost.py --top 30           # the 30 costliest functions per step
    python tools/stepcost.py --case left_stabilizer   # the damaged flight with another case
    python tools/stepcost.py --json

The damaged flight is ``damaged_metrics_driven.toml`` (damage at 2 s), the undamaged one
``nominal.toml``; the counted steps are those from 3 s to 9 s (the pitch doublet included), so
every counted step of the damaged flight is damaged.

Counts repeat exactly but for one function: libc's ``strncmp``, which JSBSim's atmosphere calls
every step to look properties up by name, takes more or fewer instructions with the alignment
of the strings in memory, and that differs between two runs of the same process (about 1,400
instructions a step, +-600). It is left out of the totals and of the inclusive costs of
``FGFDMExec::Run`` and ``FGAtmosphere::Run``, and reported on its own. It does not depend on
the aircraft.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: Where the two processes' files go: a fixed folder per checkout (see :func:`measure`).
WORKDIR = (Path(tempfile.gettempdir())
           / f"gtm-stepcost-{hashlib.sha256(str(ROOT).encode()).hexdigest()[:8]}")
FLIGHTS = {"undamaged": "nominal.toml", "damaged": "damaged_metrics_driven.toml"}
#: The counted window: steps from T1_S to T2_S of the flight (the damage is at 2 s).
T1_S, T2_S = 3.0, 9.0
#: Functions whose inclusive cost per step is always reported (JSBSim's executive and models).
RUN, ATMOSPHERE = "JSBSim::FGFDMExec::Run()", "JSBSim::FGAtmosphere::Run(bool)"
#: Functions whose count depends on the memory layout (see :func:`measure`).
LAYOUT_DEPENDENT = re.compile(r"strncmp")
MODELS = (RUN, "JSBSim::FGAerodynamics::Run(bool)",
          "JSBSim::FGFCS::Run(bool)", "JSBSim::FGMassBalance::Run(bool)",
          "JSBSim::FGPropagate::Run(bool)", "JSBSim::FGAuxiliary::Run(bool)",
          "JSBSim::FGPropulsion::Run(bool)", ATMOSPHERE,
          "JSBSim::FGAccelerations::Run(bool)", "JSBSim::FGAircraft::Run(bool)")


def record_commands(scenario_name: str, overrides: list[str]) -> tuple[list, float]:
    """The normalised commands the closed loop sent, step by step, and the step rate (Hz)."""
    import numpy as np

    from gtm_adaptive.flight import DELAYED, Flight
    from gtm_adaptive.flightdata import FCC
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import load_scenario

    scenario = load_scenario(scenarios_dir() / scenario_name,
                             overrides=(f"duration_s={T2_S + 1.0!r}", *overrides))
    flight = Flight(scenario)
    flight.reset()
    while flight.step().status == "running":
        pass
    if flight.status.status != "completed":
        raise SystemExit(f"the closed-loop flight of {scenario_name} did not complete: "
                         f"{flight.status.as_dict()}")
    inv = 1.0 / flight.delta_max
    n = flight.data.n
    commands = [[float(x) for x in np.clip(d * inv, -1.0, 1.0)]
                for d in flight.data.arrays[FCC.topic][: n - 1, DELAYED]]
    return commands, scenario.rate_hz


def replay(spec_path: str, steps: int) -> None:
    """Load and trim the scenario's aircraft, then replay its first ``steps`` commands bare:
    ``tools/bench.py``'s measure (a) itself. This is what runs under callgrind."""
    spec = json.loads(Path(spec_path).read_text())
    from bench import bare  # tools/, this script's folder

    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import load_scenario

    scenario = load_scenario(scenarios_dir() / spec["scenario"], overrides=spec["overrides"])
    bare(scenario, spec["commands"][:steps])


def callgrind(spec_path: Path, steps: int) -> Path:
    """Run :func:`replay` of ``steps`` steps under callgrind; the path of its output file.

    The two processes of a measurement differ only in the digits of their step count (paths
    and arguments of the same length), so that their memory layouts, on which some library
    routines' instruction counts depend, are alike.
    """
    out = spec_path.parent / f"callgrind-{steps:06d}.out"
    # one BLAS thread: an idle BLAS worker spinning would be counted with the steps
    env = {**os.environ, "PYTHONHASHSEED": "0", "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
           sys.executable, str(Path(__file__).resolve()), "--replay", str(spec_path),
           f"{steps:06d}"]
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise SystemExit(f"callgrind failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    return out


LINE = re.compile(r"^\s*([\d,]+)\s+\([^)]*\)\s+(?:\*\s+)?(.*)$|^\s*([\d,]+)\s+(?:\*\s+)?(.*)$")


def annotate(out: Path, inclusive: bool) -> tuple[int, dict[str, int]]:
    """Total instructions and instructions per function (inclusive or self) of one output."""
    cmd = ["callgrind_annotate", f"--inclusive={'yes' if inclusive else 'no'}",
           "--threshold=100", str(out)]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    total, funcs = None, {}
    for line in text.splitlines():
        m = LINE.match(line)
        if not m:
            continue
        count = int((m.group(1) or m.group(3)).replace(",", ""))
        name = (m.group(2) or m.group(4)).strip()
        if name.startswith("PROGRAM TOTALS"):
            total = count
            continue
        # "file:function [object]": keep the function and the object's base name
        name = re.sub(r"^[^:]*?:(?=[^:])", "", name, count=1) if ":" in name else name
        funcs[name] = funcs.get(name, 0) + count
    if total is None:
        raise SystemExit(f"callgrind_annotate gave no total for {out}")
    return total, funcs


def _key(name: str) -> str:
    """A function's name without its object file."""
    return re.sub(r"\s+\[[^\]]*\]$", "", name)


def measure(label: str, scenario: str, overrides: list[str], top: int,
            keep: Path | None = None) -> dict[str, object]:
    """Instructions per step (total and by function) of one flight; ``keep``: a folder to copy
    the two callgrind output files to (``<flight>-<steps>.callgrind``)."""
    commands, rate = record_commands(scenario, overrides)
    n1, n2 = round(T1_S * rate), round(T2_S * rate)
    spec = {"scenario": scenario, "overrides": overrides, "commands": commands[:n2]}
    # A fixed folder, not a random one: the paths are part of what the processes allocate, and
    # so of the memory layout the counts depend on (by a few hundred instructions a step).
    tmp = WORKDIR / label
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    try:
        spec_path = tmp / "spec.json"
        spec_path.write_text(json.dumps(spec))
        with ThreadPoolExecutor(max_workers=2) as pool:
            outs = list(pool.map(lambda n: callgrind(spec_path, n), (n1, n2)))
        (t1, inc1), (t2, inc2) = annotate(outs[0], True), annotate(outs[1], True)
        (_, self1), (_, self2) = annotate(outs[0], False), annotate(outs[1], False)
        if keep is not None:
            keep.mkdir(parents=True, exist_ok=True)
            for n, out in zip((n1, n2), outs):
                shutil.copy(out, keep / f"{label}-{n}.callgrind")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    steps = n2 - n1

    def per_step(a: dict[str, int], b: dict[str, int]) -> dict[str, float]:
        keys = {_key(k) for k in b}
        fa = {}
        for k, v in a.items():
            fa[_key(k)] = fa.get(_key(k), 0) + v
        fb = {}
        for k, v in b.items():
            fb[_key(k)] = fb.get(_key(k), 0) + v
        return {k: (fb.get(k, 0) - fa.get(k, 0)) / steps for k in keys}

    inclusive, self_cost = per_step(inc1, inc2), per_step(self1, self2)
    # libc's strncmp, called in a step only by JSBSim's own property look-ups in FGAtmosphere,
    # takes more or fewer instructions with the alignment of the strings it compares, which
    # differs between two runs of the same process by up to +-600 instructions a step: it is
    # left out of the totals (and reported on its own) so that two builds compare exactly.
    layout = sum(v for k, v in self_cost.items() if LAYOUT_DEPENDENT.search(k))
    models = {m: inclusive.get(m, 0.0) - (layout if m in (RUN, ATMOSPHERE) else 0.0)
              for m in MODELS}
    return {
        "flight": label, "scenario": scenario, "overrides": overrides, "rate_hz": rate,
        "counted_steps": steps, "window_s": [T1_S, T2_S],
        "instructions_per_step": (t2 - t1) / steps - layout,
        "strncmp_per_step": layout,
        "models_per_step": models,
        "top_self": sorted(((k, v) for k, v in self_cost.items() if v > 0),
                           key=lambda kv: -kv[1])[:top],
        "top_inclusive": sorted(((k, v) for k, v in inclusive.items() if v > 0),
                                key=lambda kv: -kv[1])[:top],
    }


def report(r: dict[str, object]) -> str:
    flown = " ".join([r["scenario"], *r["overrides"]])
    lines = [(f"{r['flight']} ({flown}; steps {r['window_s'][0]:g}-{r['window_s'][1]:g} s, "
              f"{r['counted_steps']} steps): {r['instructions_per_step']:,.0f} instructions per "
              f"step (and {r['strncmp_per_step']:,.0f} in libc's strncmp, left out)")]
    lines.append("  JSBSim models, inclusive, per step:")
    for m, v in r["models_per_step"].items():
        lines.append(f"    {v:10,.0f}  {m}")
    lines.append("  costliest functions, self, per step:")
    for k, v in r["top_self"]:
        lines.append(f"    {v:10,.0f}  {k}")
    lines.append("  costliest functions, inclusive, per step:")
    for k, v in r["top_inclusive"]:
        lines.append(f"    {v:10,.0f}  {k}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--top", type=int, default=15, help="functions listed per flight (default 15)")
    p.add_argument("--case", default=None,
                   help="damage case of the damaged flight (default: the scenario's, left_wingtip)")
    p.add_argument("--only", choices=tuple(FLIGHTS), default=None, help="count one flight only")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--keep", type=Path, default=None, metavar="DIR",
                   help="keep the callgrind output files in DIR (for callgrind_annotate)")
    p.add_argument("--replay", nargs=2, metavar=("SPEC", "STEPS"), help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.replay:
        replay(args.replay[0], int(args.replay[1]))
        return 0
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        print("stepcost: valgrind (with callgrind_annotate) is not installed", file=sys.stderr)
        return 2
    if args.top < 0:
        print("stepcost: --top must be 0 or more", file=sys.stderr)
        return 2
    results = []
    for label, scenario in FLIGHTS.items():
        if args.only and label != args.only:
            continue
        overrides = [f"damage.case={args.case}"] if args.case and label == "damaged" else []
        results.append(measure(label, scenario, overrides, args.top, args.keep))
        if not args.json:
            print(report(results[-1]), flush=True)
    if args.json:
        json.dump(results, sys.stdout, indent=2)
        sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
