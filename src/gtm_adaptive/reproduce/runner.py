"""Run the studies, check the paper's claims and write the report."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from gtm_adaptive.reproduce import results as results_file
from gtm_adaptive.reproduce.experiments import Experiments, Options
from gtm_adaptive.reproduce.paper import CHECKS, Check, evaluate
from gtm_adaptive.reproduce.report import Report, markdown
from gtm_adaptive.reproduce.study import PARTS, Study


def reproduce(out_dir: str | Path, *, quick: bool = False, workers: int | None = None,
              root: str | Path | None = None, log: Callable[[str], None] | None = None,
              studies: Sequence[Study] | None = None,
              checks: Sequence[Check] = CHECKS) -> Report:
    """Run every study, draw every figure, check the paper's claims, write ``out_dir/report.md``
    and its results as data, ``out_dir/results.json`` (:mod:`gtm_adaptive.reproduce.results`).

    Parameters
    ----------
    out_dir : path
        Folder for ``report.md`` and the figures (created; PNG unless
        :func:`gtm_adaptive.plots.output` says another format).
    quick : bool
        Reduced run for CI: 30 s flights, bisection to 0.02 s, fewer study points.
    workers : int, optional
        Parallel flights of each delay-margin search (default: the machine's cores).
    root : path, optional
        Folder that holds ``scenarios/`` (default: the installed package's scenarios).
    log : callable, optional
        ``log(message)`` for progress.
    studies : sequence of Study, optional
        The studies, in order (default :data:`gtm_adaptive.reproduce.studies.STUDIES`).
    checks : sequence of Check
        The claims to check; those whose studies did not run are left out.

    Returns
    -------
    Report
    """
    from gtm_adaptive.paths import scenarios_dir

    if studies is None:
        from gtm_adaptive.reproduce.studies import STUDIES as studies
    t_start = time.monotonic()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    root = Path(root) if root is not None else scenarios_dir().parent
    log = log or (lambda msg: None)
    opts = Options(quick=quick, workers=workers)
    ex = Experiments(root, opts, log)
    rep = Report(out, quick)
    sections: dict[str, list[str]] = {part: [] for part in PARTS}
    by_study: dict[str, dict[str, list[str]]] = {}
    studies = list(studies)
    for i, study in enumerate(studies, 1):
        missing = [k for k in study.needs if k not in rep.results]
        if missing:
            raise ValueError(f"study {study.key!r} needs {', '.join(missing)}, which must run "
                             "before it")
        t0 = time.monotonic()
        result = study.run(ex, rep.results)
        rep.results[study.key] = result
        figures = study.draw(result, out)
        rep.figures.update(figures)
        written = study.write(result, figures)
        for part, lines in written.items():
            if part not in sections:
                raise ValueError(f"study {study.key!r} writes to part {part!r}; the report's "
                                 f"parts are {', '.join(PARTS)}")
            sections[part].extend(lines)
        by_study[study.key] = {part: list(lines) for part, lines in written.items()}
        elapsed = time.monotonic() - t_start
        left = (f", about {_duration(elapsed / i * (len(studies) - i))} left (if the studies "
                "left take as long as those done, on average)" if i < len(studies) else "")
        log(f"{study.title}: done ({time.monotonic() - t0:.1f} s); study {i} of "
            f"{len(studies)}, {_duration(elapsed)} elapsed{left}")
    rep.checks = evaluate(rep.results, checks)
    rep.elapsed_s = time.monotonic() - t_start
    rep.path.write_text(markdown(rep, sections, opts), encoding="utf-8")
    results_file.write(rep.results_path, results_file.document(rep, by_study))
    log(f"wrote {rep.path} ({rep.elapsed_s:.0f} s)")
    return rep


def _duration(s: float) -> str:
    s = max(0.0, s)
    if s < 60:
        return f"{s:.0f} s"
    if s < 3600:
        return f"{int(s // 60)} min {int(s % 60):02d} s"
    return f"{int(s // 3600)} h {int(s % 3600 // 60):02d} min"
