"""Fixtures of the CLI tests: run the command line in-process, expect a refusal."""

from __future__ import annotations

import pytest

from fdstudio.cli import run_cli


def _run(capsys, *args) -> tuple[int, str, str]:
    """Exit status, stdout and stderr of ``fdstudio ARGS``."""
    code = run_cli([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def _refuse(capsys, args, needle: str) -> str:
    """Assert ``fdstudio ARGS`` exits 2 with one stderr line holding ``needle``; return it."""
    code, out, err = _run(capsys, *args)
    assert code == 2 and out == "", err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("fdstudio: error: "), err
    assert needle in lines[0], lines[0]
    return lines[0]


@pytest.fixture
def run():
    """``run(capsys, *args)``: exit status, stdout and stderr of ``fdstudio ARGS``."""
    return _run


@pytest.fixture
def refuse():
    """``refuse(capsys, args, needle)``: asserts ``fdstudio ARGS`` exits 2 with one stderr
    line holding ``needle``; returns that line."""
    return _refuse
