"""Every figure command writes PNG, PDF and SVG (``--format``, ``--dpi``), symbols as mathtext."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.plots import mathtext

MAGIC = {"png": b"\x89PNG\r\n\x1a\n", "pdf": b"%PDF-", "svg": b"<?xml"}


def is_format(path, fmt: str) -> bool:
    data = path.read_bytes()
    return data.startswith(MAGIC[fmt]) and (fmt != "svg" or b"<svg" in data[:2000])


@pytest.mark.parametrize("text, math", [
    ("adaptive gain Gamma", r"adaptive gain $\Gamma$"),
    ("Gamma * alpha0", r"$\Gamma\alpha_0$"),
    ("time-delay margin phi_m / w_g (s)", r"time-delay margin $\phi_m/\omega_g$ (s)"),
    ("u_ad, roll (rad/s^2)", r"$u_{ad}$, roll (rad/s$^2$)"),
    ("command omega_c", r"command $\omega_c$"),
    ("tracking error q_m - q (deg/s)", r"tracking error $q_m$ - q (deg/s)"),
    ("fly.rms_error_dps.q", "fly.rms_error_dps.q"),  # a column name is left as it is
    (r"already $\Gamma$ = 1", r"already $\Gamma$ = 1"),
])
def test_symbols_become_mathtext(text, math):
    assert mathtext(text) == math


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["pdf", "svg"])
def test_margins_plot_writes_each_format_the_same_file_twice(tmp_path, capsys, fmt):
    a, b = tmp_path / f"a.{fmt}", tmp_path / f"b.{fmt}"
    assert main(["margins", "--plot", str(a)]) == 0
    assert main(["margins", "--plot", str(tmp_path / "b"), "--format", fmt]) == 0  # suffix added
    assert is_format(a, fmt) and a.read_bytes() == b.read_bytes()  # no date: reproducible
    assert f"plot: {b}" in capsys.readouterr().out


@pytest.mark.slow
def test_margins_dpi_sets_a_pngs_resolution_and_bad_figure_flags_are_refused(tmp_path, capsys):
    from PIL import Image

    small, large = tmp_path / "s.png", tmp_path / "l.png"
    assert main(["margins", "--plot", str(small), "--dpi", "50"]) == 0
    assert main(["margins", "--plot", str(large), "--dpi", "200"]) == 0
    assert Image.open(large).size[0] == pytest.approx(4 * Image.open(small).size[0], rel=0.02)
    capsys.readouterr()
    for argv, needle in ((["--plot", "x.svg", "--format", "pdf"], "a .svg file but --format pdf"),
                         (["--plot", "x.png", "--dpi", "5"], "--dpi 5: allowed: 20 to 1200"),
                         (["--dpi", "100"], "--format and --dpi: only with --plot FILE")):
        assert main(["margins", *argv]) == 2
        err = capsys.readouterr().err
        assert needle in err and "Traceback" not in err and err.count("\n") == 1


@pytest.mark.parametrize("fmt", ["pdf", "svg"])
def test_campaign_report_writes_its_figure_in_each_format(tmp_path, capsys, fmt):
    sys.path.insert(0, str(Path(__file__).parents[1] / "campaign"))
    from test_campaign_folder import measured_folder

    out, _ = measured_folder(tmp_path)
    assert main(["campaign-report", str(out), "--format", fmt]) == 0
    assert is_format(out / f"figure.{fmt}", fmt)
    assert f"](figure.{fmt})" in (out / "report.md").read_text()


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["pdf", "svg"])
def test_reproduce_writes_its_figures_in_each_format(tmp_path, capsys, monkeypatch, fmt):
    from gtm_adaptive.plots import pyplot, save
    from gtm_adaptive.reproduce import studies
    from gtm_adaptive.reproduce.study import Study

    def draw(result, out):
        fig, ax = pyplot().subplots()
        ax.plot([0.0, 1.0], [0.0, 1.0])
        ax.set_xlabel("adaptive gain Gamma")
        return {"fig": save(fig, out / "fig.png")}  # the study names a png: the run's format

    study = Study(key="one", title="one figure", run=lambda ex, done: {}, draw=draw,
                  write=lambda r, figures: {"beyond": [f"![fig]({figures['fig']})", ""]})
    monkeypatch.setattr(studies, "STUDIES", (study,))
    assert main(["reproduce", "--quick", "--quiet", "--out", str(tmp_path), "--format",
                 fmt]) == 0
    assert is_format(tmp_path / f"fig.{fmt}", fmt) and not (tmp_path / "fig.png").exists()
    assert f"![fig](fig.{fmt})" in (tmp_path / "report.md").read_text()
    assert f"1 {fmt.upper()} files" in capsys.readouterr().out


def test_modes_plot_writes_svg(tmp_path, capsys):
    path = tmp_path / "modes.svg"
    assert main(["modes", "--quiet", "--case", "undamaged", "--plot", str(path)]) == 0
    assert is_format(path, "svg")
