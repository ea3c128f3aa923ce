"""What a user meets first: the usage without a command, --help texts without markup."""

from __future__ import annotations

import pytest

from gtm_adaptive.cli import main

COMMANDS = ("fly", "trim", "linearize", "modes", "margins", "replay", "delay-margin",
            "reproduce", "campaign", "campaign-report", "schema")


def test_no_command_prints_the_usage_and_exits_2(capsys):
    assert main([]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "usage: gtm-adaptive" in captured.err
    assert "gtm-adaptive fly" in captured.err  # names the command that flies


@pytest.mark.parametrize("command", COMMANDS)
def test_help_shows_no_restructuredtext(command, capsys):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    for markup in ("``", ":mod:`", ":func:`", ":data:`", ":class:`", ":meth:`"):
        assert markup not in text, (command, markup)


def test_fly_help_gives_the_exit_codes(capsys):
    with pytest.raises(SystemExit):
        main(["fly", "--help"])
    text = capsys.readouterr().out
    assert "Exit code: 0 the flight completed" in text and "1 it departed" in text


def test_a_rerun_recording_is_not_called_a_log(tmp_path, capsys):
    rrd = tmp_path / "a.rrd"
    assert main(["fly", "--set", "duration_s=3", "--no-log", "--quiet",
                 "--rerun-save", str(rrd)]) == 0
    out = capsys.readouterr().out
    assert f"rerun recording: {rrd}" in out and "log:" not in out
    assert main(["fly", "--set", "duration_s=3", "--no-log", "--serve-for", "1"]) == 2
    assert "--serve-for: only with --rerun-serve" in capsys.readouterr().err
