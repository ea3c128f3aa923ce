"""The paper-figures study's captions (gtm_adaptive.reproduce.studies.paper_figures) from a
made-up result: one per figure of the paper's list, each stating the run's numbers. Its flights
and figures are those of the quick reproduction (tests/reproduce/test_reproduce.py, slow)."""

from __future__ import annotations

from types import SimpleNamespace

from gtm_adaptive.reproduce.paper import FIGURES, PAPER
from gtm_adaptive.reproduce.studies import paper_figures


def test_every_paper_figure_has_a_caption_with_the_runs_numbers():
    r = SimpleNamespace(td=0.123, alpha0=0.456, limit=SimpleNamespace(pm_deg=54.321),
                        window_s=0.65)
    captions = paper_figures._captions(r)
    assert set(captions) == {fig.removesuffix(" left").removesuffix(" right")
                             for fig, _, _ in FIGURES}
    assert "(0.456;" in captions["Fig 2"]
    assert "54.32°" in captions["Fig 4"] and f"{PAPER['pm_limit_deg']:g}°" in captions["Fig 4"]
    assert "each 0.65 s window" in captions["Fig 6"]
    assert all("0.123 s" in captions[f] for f in ("Fig 11", "Fig 12", "Fig 13"))
