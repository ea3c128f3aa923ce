"""``gtm-adaptive reproduce --out DIR``: run the paper's experiments and write a report.

Flies the paper's cases (adjusted Γ against fixed Γ = 1000, Γ = 50 against Γ = 700), searches the
tolerated transport delays, draws one figure per paper figure (Figs 2-4, 6-13; PNG, or
``--format pdf`` / ``svg`` for a paper, ``--dpi`` for a PNG's resolution) and writes
``DIR/report.md``: a table of paper figure, the paper's value, this project's value and the
command that reproduces it; the paper's claims, each checked PASS or FAIL; and the
studies beyond the paper (tuner window T, the tuner on all three axes, actuator dynamics).
``--quick`` runs a reduced version (30 s flights, coarse bisection, fewer study points) for CI.

Exit code: 0 the report was written, 2 bad input, 130 interrupted.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from gtm_adaptive.commands._common import (
    add_figure_arguments,
    figure_options,
    os_errors_as_user_errors,
    output_folder,
    plain_text,
    sigterm_as_interrupt,
)
from gtm_adaptive.commands.delay_margin import check_workers
from gtm_adaptive.delay_margin import default_workers


def add_parser(sub) -> None:
    p = sub.add_parser(
        "reproduce",
        help="run the paper's experiments and write DIR/report.md with every figure",
        description=plain_text(__doc__.split("\n\n", 1)[1]) if __doc__ else None,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--out", required=True, metavar="DIR",
                   help="folder for report.md and the figures (created)")
    p.add_argument("--quick", action="store_true",
                   help="reduced run for CI: 30 s flights, bisection to 0.02 s, fewer points")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help=f"parallel flights per delay-margin search (default and largest: the "
                        f"cores, {default_workers()}); the results do not depend on it")
    p.add_argument("--oversubscribe", action="store_true",
                   help="allow --workers above the number of cores")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    add_figure_arguments(p)
    p.set_defaults(func=run)


def _out_dir(text: str) -> Path:
    return output_folder(text, "--out")


def run(args) -> int:
    from gtm_adaptive.plots import output
    from gtm_adaptive.reproduce import reproduce

    check_workers(args.workers, args.oversubscribe)
    fmt, dpi = figure_options(args)
    out = _out_dir(args.out)
    t0 = time.monotonic()

    def log(message: str) -> None:
        if not args.quiet:
            print(f"[{time.monotonic() - t0:6.1f} s] {message}", file=sys.stderr, flush=True)

    # a disk that fills, or a folder that becomes unwritable, while the report is written
    with sigterm_as_interrupt(), os_errors_as_user_errors(f"--out {out}"), output(fmt, dpi):
        report = reproduce(out, quick=args.quick, workers=args.workers, log=log)
    failed = [c for c in report.checks if not c.ok]
    print(f"report: {report.path}")
    print(f"figures: {len(report.figures)} {fmt.upper()} files in {out}")
    for c in report.checks:
        print(f"  {'PASS' if c.ok else 'FAIL'}  {c.claim}")
    print(f"{len(report.checks) - len(failed)} of {len(report.checks)} checks pass; "
          f"run time {report.elapsed_s:.0f} s")
    return 0
