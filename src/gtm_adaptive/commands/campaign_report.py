"""``gtm-adaptive campaign-report DIR``: rebuild a campaign's report from its table.

Reads ``DIR/campaign.json`` and the table (gathered again from ``DIR/parts/`` into
``DIR/results.parquet``, so a run killed without finishing is reported too) and writes
``DIR/report.md`` and ``DIR/figure.png``: for one swept numeric axis a line per series (a
controller, a law), for two a heat map, otherwise the spread; failed and departed cases are
marked.
"""

from __future__ import annotations

import argparse


def add_parser(sub) -> None:
    p = sub.add_parser("campaign-report", help="rebuild a campaign's report.md from its table",
                       description=__doc__.split("\n\n", 1)[1] if __doc__ else None,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", metavar="DIR", help="the --out folder of `gtm-adaptive campaign`")
    p.set_defaults(func=run)


def run(args) -> int:
    from pathlib import Path

    from gtm_adaptive.campaign.report import write_report
    from gtm_adaptive.errors import UserError

    if not Path(args.out).is_dir():
        raise UserError(f"DIR {args.out}: is not a folder; allowed: the --out folder of "
                        "`gtm-adaptive campaign`")
    print(write_report(args.out))
    return 0
