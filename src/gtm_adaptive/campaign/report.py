"""``DIR/report.md`` and its figure, from a campaign's table (``gtm-adaptive campaign-report``).

The figure has one panel row per metric (``[report] metrics``, default by measure: the
tolerated delay, the pitch and roll RMS tracking errors, the three-axis damaged delay margin).
The swept axes whose values are numbers set the layout; the others (a controller, a law, a
damage case) make the series, except that a grid of categorical axes alone is a heat map of the
first two with several values (laws x damage cases):

- a grid over one numeric axis: a line per series against it;
- a grid over two numeric axes: a heat map per series;
- a grid over none: bars per series;
- anything else (three or more numeric axes, random or Latin-hypercube samples): the spread, a
  histogram per series and the metric against each numeric axis.

Failed cases (no measure) are marked with a red ``x`` at the bottom of the panel (a hatched cell
in a heat map); departed cases (the flight departed, or the flight without added delay was
already unstable) with a black triangle (a ``D`` in a heat map).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from gtm_adaptive.campaign.folder import (
    MAX_JSON_BYTES,
    RESULTS,
    Folder,
    as_folder,
    read_campaign_json,
)
from gtm_adaptive.campaign.measure import MEASURES
from gtm_adaptive.campaign.spec import CampaignError

FIGURE = "figure.png"


def figure_name(fmt: str = "png") -> str:
    """The report's figure file in a format (``figure.png``, ``figure.pdf``, ``figure.svg``)."""
    return f"figure.{fmt}"


MAX_TABLE_ROWS = 200

__all__ = ["FIGURE", "default_metrics", "layout", "load", "metrics_of", "write_report"]


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def load(out_dir) -> tuple[dict, list[dict], list[dict]]:
    """The campaign (``campaign.json``), the table's rows and the runs of a campaign folder.

    ``results.parquet`` is gathered again from the parts first (what cannot be read is skipped
    and named in the folder's notes).

    Raises
    ------
    CampaignError
        The folder holds no campaign, a ``campaign.json`` of another shape, or no table.
    """
    from gtm_adaptive.campaign.table import gather, write_results

    out = as_folder(out_dir)
    spec = read_campaign_json(out)
    # the parts are what was measured: gather them again (a run killed with -9 left no table)
    order = {c["id"]: c["index"] for c in spec.get("cases", [])} or None
    write_results(out, order)
    table = gather(out, order)  # what was just written (or the table alone, its parts gone)
    if table is None or table.num_rows == 0:
        raise CampaignError(f"{out.shown()}: no finished case yet (no readable {RESULTS} and "
                            "no parts)")
    from gtm_adaptive.campaign.columns import plain_rows

    rows = [{k: _plain(v) for k, v in r.items()} for r in plain_rows(table)]
    return spec, rows, _runs(out)


def _plain(v):
    """A table value as the report handles it: numbers, text, booleans, None, and lists or
    objects of those; anything else (bytes, dates a crafted part may hold) as text."""
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    if isinstance(v, list):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    return str(v)


def _runs(out: Folder) -> list[dict]:
    """The runs of ``runs.json`` that have the shape a campaign writes (others are left out)."""
    try:
        runs = json.loads(out.read_bytes("runs.json", MAX_JSON_BYTES))
    except (CampaignError, ValueError, RecursionError):
        return []
    if not isinstance(runs, list):
        return []
    numbers = ("submitted", "tasks", "workers", "elapsed_s")
    return [r for r in runs if isinstance(r, dict)
            and all(_num(r.get(k)) for k in numbers)
            and (r.get("scheduling_cost") is None or _num(r["scheduling_cost"]))]


def metrics_of(spec: dict, rows: list[dict]) -> list[str]:
    """The columns drawn: ``[report] metrics``, or the defaults of the measures present."""
    names = set().union(*(r.keys() for r in rows)) if rows else set()
    chosen = spec.get("report", {}).get("metrics")
    if chosen:
        from gtm_adaptive.campaign.columns import column_name

        by_name = {column_name(k): k for k in names}  # the table's name of a path is taken too
        chosen = [m if m in names else by_name.get(m, m) for m in chosen]
        for i, m in enumerate(chosen):
            if m not in names:
                numeric = sorted(k for k in names if any(_num(r.get(k)) for r in rows)
                                 and not k.startswith(("case.", "version.")))
                raise CampaignError(f"report.metrics[{i}]: {json.dumps(m)} is not a column "
                                    f"of the table; allowed: {', '.join(numeric)}")
        return list(chosen)
    return [m for m in default_metrics(spec.get("measures", [])) if m in names]


def _known(measures) -> list:
    """The registered measures among ``measures`` (a plugin uninstalled since the campaign ran
    has none: its columns are drawn as any others)."""
    out = []
    for name in measures if isinstance(measures, (list, tuple)) else ():
        if isinstance(name, str) and name in MEASURES:
            try:
                out.append(MEASURES.get(name))
            except (ImportError, AttributeError, TypeError):
                pass
    return out


def default_metrics(measures) -> list[str]:
    """The columns the figure draws by default: each measure's :attr:`figure`, the measures in
    their :attr:`figure_order`."""
    ordered = sorted(_known(measures), key=lambda m: m.figure_order)
    return [c for m in ordered for c in m.figure]


def _departure(spec: dict):
    """``departed(row)``: whether a row's case departed by one of the campaign's measures (the
    flight departed, the flight without added delay was already unstable)."""
    tests = [m.departed for m in _known(spec.get("measures", [])) if m.departed is not None]
    return lambda r: any(t(r) for t in tests)


def layout(spec: dict, rows: list[dict]) -> tuple[str, list[dict], list[dict]]:
    """``(kind, plotted axes, series axes)``; kind is ``lines``, ``heatmap``, ``bars`` or
    ``spread``. The plotted axes are the numeric ones with more than one value; a grid of none
    but two or more categorical axes with several values (laws x damage cases) is a heat map of
    the first two of those."""
    numeric, series = [], []
    for axis in spec.get("axes", []):
        values = [r.get(axis["key"]) for r in rows]
        distinct = {json.dumps(v, sort_keys=True) for v in values}
        if all(_num(v) for v in values if v is not None):
            if len(distinct) > 1:
                numeric.append(axis)
        else:
            series.append(axis)  # named in the labels even with one value (one law today)
    if spec.get("combine", "grid") != "grid" or len(numeric) > 2:
        return "spread", numeric, series
    if not numeric:
        several = [a for a in series
                   if len({json.dumps(r.get(a["key"])) for r in rows}) > 1]
        if len(several) >= 2:
            return "heatmap", several[:2], [a for a in series if a not in several[:2]]
    return {0: "bars", 1: "lines", 2: "heatmap"}[len(numeric)], numeric, series


def _levels(rows: list[dict], key: str) -> list:
    """An axis' values in the table: sorted numbers, or other values in order of appearance."""
    values = [r.get(key) for r in rows]
    if all(_num(v) for v in values if v is not None):
        return sorted({v for v in values if v is not None})
    seen: list = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def _series_of(rows: list[dict], series_axes: list[dict]) -> dict[str, list[dict]]:
    groups: dict[str, list[dict]] = {}
    for r in rows:
        label = ", ".join(f"{a['label']} = {_text(r.get(a['key']))}" for a in series_axes)
        groups.setdefault(label or "all cases", []).append(r)
    return groups


def _text(v) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def _failed(r: dict) -> bool:
    return r.get("case.status") != "ok"


def _value(r: dict, metric: str) -> float:
    v = r.get(metric)
    return float(v) if _num(v) and not _failed(r) else math.nan


def _spread(r: dict, metric: str) -> tuple[float, float]:
    """How far below and above a row's value its true value may lie: for the tolerated delay,
    its bisection bracket (the delay tolerated .. the first found unstable, which the true
    margin lies between) or, searched over seeds, the 5-95 % range of the seeds; 0 otherwise."""
    v = _value(r, metric)
    if metric != "delay_margin.tolerated_delay_s" or not math.isfinite(v):
        return 0.0, 0.0
    lo, hi = r.get("delay_margin.p05_s"), r.get("delay_margin.p95_s")
    if _num(lo) and _num(hi):
        return max(v - lo, 0.0), max(hi - v, 0.0)
    bracket = r.get("delay_margin.bracket_s")
    if isinstance(bracket, list) and len(bracket) == 2 and _num(bracket[1]):
        return 0.0, max(bracket[1] - v, 0.0)
    return 0.0, 0.0


def _spread_label(rows: list[dict]) -> str:
    seeded = any(_num(r.get("delay_margin.p05_s")) for r in rows)
    return ("bar: the seeds' 5-95 % range" if seeded
            else "bar: bisection bracket, up to the first unstable delay")


def _label(metric: str) -> str:
    prefix = metric.split(".", 1)[0]
    m = _known([prefix])
    return m[0].label(metric) if m else metric


def draw(path, spec: dict, rows: list[dict], metrics: list[str], fmt: str = "png",
         dpi: int | None = None) -> str:
    """Draw the campaign's figure into ``path`` (a file name or a binary file) as ``fmt`` (png,
    pdf, svg) at ``dpi`` (png; default 110); returns the layout's kind."""
    import numpy as np

    from gtm_adaptive.plots import pyplot

    plt = pyplot()
    _departed = _departure(spec)
    kind, numeric, series_axes = layout(spec, rows)
    groups = _series_of(rows, series_axes)
    nm = max(1, len(metrics))
    if kind == "heatmap":
        ncols = len(groups)
        fig, axs = plt.subplots(nm, ncols, figsize=(4.2 * ncols + 1, 3.4 * nm), squeeze=False)
    elif kind == "spread":
        ncols = 1 + len(numeric)
        fig, axs = plt.subplots(nm, ncols, figsize=(3.8 * ncols, 2.9 * nm), squeeze=False)
    else:
        fig, axs = plt.subplots(nm, 1, figsize=(7.0, 2.8 * nm + 0.4), squeeze=False,
                                sharex=True)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    marked = {"failed": False, "departed": False}
    spread_drawn: dict[str, bool] = {}

    def mark(ax, xs, rs, ys):
        for x, r, y in zip(xs, rs, ys):
            if _failed(r):
                ax.plot([x], [0.0], "x", color="red", ms=9, mew=2, zorder=5,
                        transform=ax.get_xaxis_transform())
                marked["failed"] = True
            elif _departed(r):
                ax.plot([x], [y if math.isfinite(y) else 0.0], "v", color="black", ms=8,
                        zorder=5)
                marked["departed"] = True

    for i, metric in enumerate(metrics):
        if kind == "lines":
            ax = axs[i][0]
            key = numeric[0]["key"]
            for j, (label, rs) in enumerate(groups.items()):
                rs = sorted(rs, key=lambda r: r.get(key))
                xs = [r.get(key) for r in rs]
                ys = [_value(r, metric) for r in rs]
                ax.plot(xs, ys, "o-", color=colors[j % len(colors)], label=label, ms=4)
                err = [_spread(r, metric) for r in rs]
                if any(e != (0.0, 0.0) for e in err):
                    ax.errorbar(xs, ys, yerr=np.array(err).T, fmt="none", capsize=3, lw=1,
                                ecolor=colors[j % len(colors)], alpha=0.8)
                    spread_drawn[metric] = True
                mark(ax, xs, rs, ys)
            ax.set_ylabel(_label(metric))
            ax.grid(True, alpha=0.3)
            if spread_drawn.get(metric):
                ax.text(0.01, 0.97, _spread_label(rows), transform=ax.transAxes, fontsize=7,
                        va="top", color="0.3")
            if i == nm - 1:
                ax.set_xlabel(numeric[0]["label"])
        elif kind == "bars":
            ax = axs[i][0]
            labels = list(groups)
            ys = [float(np.nanmedian([_value(r, metric) for r in rs]))
                  if any(math.isfinite(_value(r, metric)) for r in rs) else math.nan
                  for rs in groups.values()]
            ax.bar(range(len(labels)), [0.0 if math.isnan(y) else y for y in ys],
                   color=[colors[j % len(colors)] for j in range(len(labels))])
            if metric == "delay_margin.tolerated_delay_s":
                # each case's own value and spread (the bar is the series' median)
                for j, rs in enumerate(groups.values()):
                    vals = [_value(r, metric) for r in rs]
                    err = [_spread(r, metric) for r in rs]
                    if any(e != (0.0, 0.0) for e in err):
                        ax.errorbar([j] * len(rs), vals, yerr=np.array(err).T, fmt="_",
                                    color="k", capsize=4, lw=1, ms=10)
                        spread_drawn[metric] = True
                if spread_drawn.get(metric):
                    ax.text(0.01, 0.97, _spread_label(rows), transform=ax.transAxes,
                            fontsize=7, va="top", color="0.3")
            for j, rs in enumerate(groups.values()):
                mark(ax, [j] * len(rs), rs, [_value(r, metric) for r in rs])
            ax.set_xticks(range(len(labels)), labels, rotation=20, ha="right", fontsize=8)
            ax.set_ylabel(_label(metric))
            ax.grid(True, axis="y", alpha=0.3)
        elif kind == "heatmap":
            ky, kx = numeric[0]["key"], numeric[1]["key"]
            yv = _levels(rows, ky)
            xv = _levels(rows, kx)
            finite = [_value(r, metric) for r in rows if math.isfinite(_value(r, metric))]
            vmin, vmax = (min(finite), max(finite)) if finite else (0.0, 1.0)
            for j, (label, rs) in enumerate(groups.items()):
                ax = axs[i][j]
                grid = np.full((len(yv), len(xv)), np.nan)
                for r in rs:
                    grid[yv.index(r.get(ky)), xv.index(r.get(kx))] = _value(r, metric)
                # numbers grow upwards; categories (laws, cases) read from the top
                im = ax.imshow(grid, origin="lower" if all(_num(v) for v in yv) else "upper",
                               aspect="auto", cmap="viridis", vmin=vmin, vmax=vmax)
                for r in rs:
                    yi, xi = yv.index(r.get(ky)), xv.index(r.get(kx))
                    v = grid[yi, xi]
                    if _failed(r):
                        ax.add_patch(plt.Rectangle((xi - 0.5, yi - 0.5), 1, 1, fill=False,
                                                   hatch="xx", edgecolor="red", lw=0))
                        ax.text(xi, yi, "failed", ha="center", va="center", color="red",
                                fontsize=7)
                        marked["failed"] = True
                    else:
                        text = f"{v:.3g}" + (" D" if _departed(r) else "")
                        marked["departed"] |= _departed(r)
                        ax.text(xi, yi, text, ha="center", va="center", fontsize=7,
                                color="white" if v < (vmin + vmax) / 2 else "black")
                ax.set_xticks(range(len(xv)), [_text(v) for v in xv], fontsize=8,
                              rotation=0 if all(_num(v) for v in xv) else 30,
                              ha="center" if all(_num(v) for v in xv) else "right")
                ax.set_yticks(range(len(yv)), [_text(v) for v in yv], fontsize=8)
                ax.set_xlabel(numeric[1]["label"])
                ax.set_ylabel(numeric[0]["label"])
                ax.set_title(f"{label}: {_label(metric)}".replace("\n", " "), fontsize=9)
                fig.colorbar(im, ax=ax, shrink=0.85)
        else:  # spread
            ax = axs[i][0]
            every = [v for v in (_value(r, metric) for r in rows) if math.isfinite(v)]
            edges = (np.histogram_bin_edges(every, bins=min(30, max(8, len(every) // 3)))
                     if every else 10)
            for j, (label, rs) in enumerate(groups.items()):
                ys = [v for v in (_value(r, metric) for r in rs) if math.isfinite(v)]
                if ys:
                    ax.hist(ys, bins=edges, alpha=0.55, color=colors[j % len(colors)],
                            label=label)
                    ax.axvline(float(np.median(ys)), color=colors[j % len(colors)], ls="--")
            ax.set_xlabel(_label(metric))
            ax.set_ylabel("cases")
            for c, axis in enumerate(numeric):
                ax2 = axs[i][c + 1]
                for j, (label, rs) in enumerate(groups.items()):
                    xs = [r.get(axis["key"]) for r in rs]
                    ys = [_value(r, metric) for r in rs]
                    ax2.plot(xs, ys, "o", ms=3, alpha=0.7, color=colors[j % len(colors)])
                    mark(ax2, xs, rs, ys)
                ax2.set_xlabel(axis["label"])
                ax2.set_ylabel(_label(metric))
                ax2.grid(True, alpha=0.3)
    handles, labels = [], []
    for ax in fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    from matplotlib.lines import Line2D

    if marked["failed"]:
        handles.append(Line2D([], [], ls="", marker="x", color="red", mew=2))
        labels.append("failed (no measure)")
    if marked["departed"]:
        handles.append(Line2D([], [], ls="", marker="v", color="black"))
        labels.append("departed / unstable without delay" if kind != "heatmap"
                      else "D: departed / unstable without delay")
    title = spec.get("name", "campaign")
    height = fig.get_size_inches()[1]
    top = 1.0 - 0.45 / height  # the title's strip, in inches whatever the figure's height
    fig.suptitle(title, fontsize=11, y=1.0 - 0.12 / height, va="top")
    if handles:
        rows_needed = math.ceil(len(labels) / 4)
        fig.legend(handles, labels, loc="upper center", ncol=min(4, len(labels)), fontsize=8,
                   frameon=False, bbox_to_anchor=(0.5, top + 0.05 / height))
        top -= (0.22 * rows_needed + 0.05) / height
    fig.tight_layout(rect=(0, 0, 1, top))
    from gtm_adaptive.plots import write

    try:
        write(fig, path, dpi=dpi or 110, fmt=fmt)
    finally:
        plt.close(fig)
    return kind


def _stats(values: list[float]) -> str:
    vs = sorted(v for v in values if math.isfinite(v))
    if not vs:
        return "-"
    med = vs[len(vs) // 2] if len(vs) % 2 else 0.5 * (vs[len(vs) // 2 - 1] + vs[len(vs) // 2])
    return f"{med:.4g} [{vs[0]:.4g}, {vs[-1]:.4g}]"


def _search_options(options: dict, rows: list[dict]) -> str:
    """The delay-margin options as the campaign gave them, the resolution with what the
    searches resolved (whole simulation steps: at 120 Hz a resolution_s below 1/120 s is one
    step, as the table's ``delay_margin_resolution_s`` says)."""
    done = sorted({r["delay_margin.resolution_s"] for r in rows
                   if _num(r.get("delay_margin.resolution_s"))})
    out = []
    for k, v in options.items():
        text = f"{k} = {v}"
        if k == "resolution_s" and done and any(abs(d - v) > 1e-12 for d in done):
            text += (" (searched to " + ", ".join(f"{d:.4g}" for d in done)
                     + " s: whole simulation steps)")
        out.append(text)
    return ", ".join(out)


def write_report(out_dir, fmt: str = "png", dpi: int | None = None) -> Path:
    """Write ``DIR/report.md`` and its figure (``DIR/figure.png``, or ``.pdf``, ``.svg`` with
    ``fmt``; ``dpi`` for a png) from the folder's table; returns the path.

    Both are written as every file of the folder is (:mod:`gtm_adaptive.campaign.folder`):
    whole, never through a link; a folder or a link of either name is refused.

    Raises
    ------
    CampaignError
        The folder holds no campaign or table, or ``[report] metrics`` names a column the table
        does not have, or a file cannot be written.
    """
    out = as_folder(out_dir)
    spec, rows, runs = load(out)
    metrics = metrics_of(spec, rows)
    kind = None
    if rows and metrics:
        kinds = []
        try:
            out.write_bytes(figure_name(fmt),
                            lambda f: kinds.append(draw(f, spec, rows, metrics, fmt, dpi)))
            kind = kinds[0]
        except CampaignError:
            raise
        except Exception as exc:  # noqa: BLE001 - a table of values no figure can take
            out.note(f"the figure was not drawn: the table holds values it cannot show "
                     f"({type(exc).__name__}: {str(exc)[:120]})")
    axes = spec.get("axes", [])
    n_failed = sum(_failed(r) for r in rows)
    _departed = _departure(spec)
    n_dep = sum(_departed(r) and not _failed(r) for r in rows)
    total = len(spec.get("cases", rows))
    L = [f"# Campaign {spec.get('name', '')}", ""]
    if spec.get("description"):
        L += [spec["description"], ""]
    combine = spec.get("combine", "grid")
    how = combine if combine == "grid" else f"{combine}, n = {spec.get('n')}, seed = " \
                                            f"{spec.get('seed')}"
    L += [f"- base scenario: `{spec.get('scenario')}`"
          + (f", with `{'`, `'.join(spec['set'])}`" if spec.get("set") else ""),
          f"- axes ({how}): " + ", ".join(f"`{a['key']}`" for a in axes),
          f"- measures: {', '.join(spec.get('measures', []))}"
          + ("; delay-margin search: " + _search_options(spec["options"]["delay_margin"],
                                                          rows)
             if "delay_margin" in spec.get("options", {}) else ""),
          (f"- cases: {total} in the campaign, {len(rows)} in the table, "
          f"{len(rows) - n_failed} measured, {n_failed} failed, {n_dep} departed")]
    for r in runs:
        if r.get("submitted"):
            cost = r.get("scheduling_cost")
            L.append(f"- run {r.get('started')}: {r['submitted']} cases in {r['tasks']} tasks "
                     f"on {r['workers']} workers, {r['elapsed_s']:.1f} s"
                     + (f", scheduling cost {100 * cost:.1f} % of case time"
                        if cost is not None else "")
                     + (" (interrupted)" if r.get("interrupted") else "")
                     + (f" (cluster lost: {r['lost']})" if r.get("lost") else ""))
    versions = sorted({(r.get("version.gtm_adaptive"), r.get("version.source_revision"))
                       for r in rows if r.get("version.gtm_adaptive")})
    if versions:
        L.append("- flown by: " + "; ".join(f"gtm-adaptive {v} at {rev[:12]}"
                                            for v, rev in versions))
    L.append("")
    if kind:
        L += [f"![{spec.get('name')}]({figure_name(fmt)})", "",
              f"Layout: {kind}. " + {
                  "lines": "one line per series against the numeric axis.",
                  "heatmap": "one heat map per series; D marks a departure.",
                  "bars": "the median per series.",
                  "spread": "histograms (median dashed) and each metric against each numeric "
                            "axis.",
              }[kind], ""]
    _, _numeric, series_axes = layout(spec, rows)
    groups = _series_of(rows, series_axes)
    if metrics:
        L += ["## Per series: median [min, max]", "",
              "| series | cases | " + " | ".join(f"`{m}`" for m in metrics) + " |",
              "|---|---|" + "---|" * len(metrics)]
        for label, rs in groups.items():
            L.append(f"| {label} | {len(rs)} | "
                     + " | ".join(_stats([_value(r, m) for r in rs]) for m in metrics) + " |")
        L.append("")
    if rows and len(rows) <= MAX_TABLE_ROWS:
        keys = [a["key"] for a in axes]
        status_col = "fly.status" if any("fly.status" in r for r in rows) else None
        L += ["## Cases", "",
              "| # | " + " | ".join(f"`{k}`" for k in keys)
              + " | " + " | ".join(f"`{m}`" for m in metrics)
              + (" | flight" if status_col else "") + " | case |",
              "|---|" + "---|" * (len(keys) + len(metrics) + (1 if status_col else 0) + 1)]
        for r in rows:
            vals = [_text(r.get(k)) for k in keys]
            ms = ["-" if not math.isfinite(_value(r, m)) else f"{_value(r, m):.4g}"
                  for m in metrics]
            st = [str(r.get(status_col) or "-")] if status_col else []
            L.append(f"| {r.get('case.index')} | " + " | ".join(vals + ms + st)
                     + f" | {r.get('case.status')} |")
        L.append("")
    failed = [r for r in rows if _failed(r)]
    if failed:
        L += ["## Failed cases", ""]
        for r in failed[:50]:
            L.append(f"- case {r.get('case.index')} (`{'` `'.join(r.get('case.overrides') or [])}`"
                     f"): {r.get('case.error')}")
        if len(failed) > 50:
            L.append(f"- ... and {len(failed) - 50} more (see the table's `case.error`)")
        L.append("")
    L += ["## The table", "",
          (f"`{RESULTS}` has one row per case: `case_*` (id, status, error, attempts, wall time, "
          "start as a UTC timestamp, worker, the `--set` overrides that fly it alone), the swept "
          "keys and every other scenario key that differs from the base, the measures "
          "(`fly_*`, `delay_margin_*`, `margins_*`, `modes_*`: the JSON paths of `fly --json`, "
          "`delay-margin --json`, `margins --json`, `modes --json`, each `.` made `_`; the "
          "probes a list of structs) and `version_*`. Each column's Arrow metadata holds its "
          "JSON `path`, `unit` and `description`; the names need no quoting:"), "",
          "```python",
          "import duckdb",
          f"duckdb.sql(\"SELECT case_id, case_started, case_wall_s FROM '{RESULTS}' WHERE case_status = 'ok'\")",
          f"import pandas; pandas.read_parquet(\"{RESULTS}\").query(\"case_status == 'ok'\")",
          "```", ""]
    return out.write_text("report.md", "\n".join(L))
