"""``gtm-adaptive campaign-report DIR``: rebuild a campaign's report from its table.

Reads ``DIR/campaign.json`` and the table (gathered again from ``DIR/parts/`` into
``DIR/results.parquet``, so a run killed without finishing is reported too) and writes
``DIR/report.md`` and ``DIR/figure.png`` (``--format pdf`` or ``svg``: ``figure.pdf``,
``figure.svg``): for one swept numeric axis a line per series (a
controller, a law), for two a heat map, otherwise the spread; failed and departed cases are
marked. It holds the folder as a campaign does: it is refused while a campaign runs into DIR,
and waits for another report. A part it cannot read is skipped, and named.
"""

from __future__ import annotations

import argparse

from gtm_adaptive.commands._common import add_figure_arguments, figure_options, plain_text


def add_parser(sub) -> None:
    p = sub.add_parser("campaign-report", help="rebuild a campaign's report.md from its table",
                       description=plain_text(__doc__.split("\n\n", 1)[1]) if __doc__ else None,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", metavar="DIR", help="the --out folder of `gtm-adaptive campaign`")
    add_figure_arguments(p, "the report's figure")
    p.set_defaults(func=run)


def run(args) -> int:
    import sys

    from gtm_adaptive.campaign.folder import Folder, hold
    from gtm_adaptive.campaign.report import write_report
    from gtm_adaptive.errors import UserError

    fmt, dpi = figure_options(args)

    def note(message: str) -> None:
        print(f"gtm-adaptive campaign-report: {message}", file=sys.stderr, flush=True)

    out = Folder(args.out, note=note)
    if not out.exists():
        raise UserError(f"DIR {out.shown()}: is not a folder; allowed: the --out folder of "
                        "`gtm-adaptive campaign`")
    # under the folder's hold: never while a campaign writes into it, one report at a time
    with hold(out, command="campaign-report", flag="DIR", existing=True):
        print(write_report(out, fmt, dpi))
    return 0
