"""Helpers shared by the CLI tests: run the command line in-process, expect a refusal."""

from __future__ import annotations

from fdstudio.cli import run_cli


def run(capsys, *args) -> tuple[int, str, str]:
    """Exit status, stdout and stderr of ``fdstudio ARGS``."""
    code = run_cli([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def refuse(capsys, args, needle: str) -> str:
    """Assert ``fdstudio ARGS`` exits 2 with one stderr line holding ``needle``; return it."""
    code, out, err = run(capsys, *args)
    assert code == 2 and out == "", err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("fdstudio: error: "), err
    assert needle in lines[0], lines[0]
    return lines[0]
