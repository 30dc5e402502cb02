"""The engine's refusals (docs/math.md §1) reach the command line as one line.

The engine checks the sample budget with the CLI's own number (one definition, in
``fdstudio.core.valid``); were the CLI's check missed, the engine's refusal is what the
user sees: one ``fdstudio: error:`` line, exit status 2, no file written, nothing of the
size of the frames allocated.
"""

from __future__ import annotations

import tracemalloc

import pytest

import fdstudio.cli.output
import fdstudio.io.limits
from fdstudio import core
from fdstudio.cli import run_cli
from fdstudio.core import MAX_SAMPLES


def test_the_budget_is_the_clis_with_the_same_numbers():
    # one definition, imported: the project reader's, the window's and the CLI's
    assert fdstudio.io.limits.MAX_SAMPLES is MAX_SAMPLES
    assert fdstudio.cli.output.MAX_SAMPLES is MAX_SAMPLES
    for n in (3, 64, 1000, 4096, 262_144):
        q = fdstudio.io.limits.largest_frames(n)
        assert fdstudio.io.limits.frame_budget_problem(q, n) is None
        core.valid.frame_budget("frames", q, n)  # accepted: the CLI accepts it
        assert fdstudio.io.limits.frame_budget_problem(q + 1, n) is not None
        with pytest.raises(ValueError, match=f"at most Q = {q:,} fits"):
            core.valid.frame_budget("frames", q + 1, n)


def _past_the_engine(monkeypatch) -> None:
    """The CLI's and the readers' own views of the budget raised far past the engine's
    (the names they read it by), so the engine's check is the one that refuses."""
    assert 81_924_096 > MAX_SAMPLES  # the requests below are over the engine's budget
    monkeypatch.setattr("fdstudio.cli.output.MAX_SAMPLES", 2**40)
    monkeypatch.setattr("fdstudio.io.limits.MAX_SAMPLES", 2**40)


def test_an_engine_refusal_is_one_cli_line_with_status_2(tmp_path, capsys, monkeypatch):
    """Were the CLI's own budget check missed (here: its copies set past the engine's),
    the engine's refusal is what the user sees: one ``fdstudio: error:`` line, status 2,
    no file."""
    _past_the_engine(monkeypatch)
    out = tmp_path / "o.npz"
    tracemalloc.start()
    try:
        code = run_cli(["export", "--start", "circle", "--end", "star:5", "--mode", "linear",
                        "--frames", "20000", "--points", "4096", "-o", str(out)])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    stdout, stderr = capsys.readouterr()
    assert code == 2 and stdout == ""
    lines = stderr.splitlines()
    assert len(lines) == 1 and stderr.endswith("\n"), stderr
    assert lines[0].startswith("fdstudio: error: frames: Q = 20,000 frames of N = 4,096 "
                               "vertices is 81,924,096 samples, above the budget of "
                               f"{MAX_SAMPLES:,}"), lines[0]
    assert not out.exists()
    assert peak < 50_000_000  # the two shapes and the CLI's own checks; the frames: 1.3 GB


def test_an_engine_refusal_of_key_frames_is_one_cli_line(tmp_path, capsys, monkeypatch):
    _past_the_engine(monkeypatch)
    out = tmp_path / "o.npz"
    code = run_cli(["export", "--key", "circle", "--key", "star:5", "--key", "heart",
                    "--mode", "linear", "--frames", "6,20000", "--points", "4096",
                    "-o", str(out)])
    stdout, stderr = capsys.readouterr()
    assert code == 2 and stdout == ""
    lines = stderr.splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith("fdstudio: error: key_frames: Q = 20,006 frames of N = 4,096 "
                               "vertices"), lines[0]
    assert not out.exists()
