"""Refusals: exit status 2, exactly one ``fdstudio: error:`` line, no output file, no traceback."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fdstudio.cli import MAX_SAMPLES, SUBCOMMANDS, run_cli

ROOT = Path(__file__).resolve().parents[2]


def refuse(capsys, args, needle: str) -> str:
    code = run_cli([str(a) for a in args])
    out, err = capsys.readouterr()
    assert code == 2, err
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert err.endswith("\n")
    assert lines[0].startswith("fdstudio: error: ")
    assert needle in lines[0], lines[0]
    return lines[0]


def export(out, *extra, start="circle", end="star:5", mode="hfs", frames=19):
    return ["export", "--start", start, "--end", end, "--mode", mode, "--frames", frames,
            "-o", out, *extra]


@pytest.fixture
def nan_csv(tmp_path):
    p = tmp_path / "nan.csv"
    p.write_text("x,y\n0,0\n1,0\nnan,1\n0,1\n")
    return p


@pytest.fixture
def two_points(tmp_path):
    p = tmp_path / "two.csv"
    p.write_text("0,0\n1,1\n")
    return p


CASES = [
    ("bad preset", dict(end="blob"), [], "unknown shape 'blob': not a preset"),
    ("bad preset args", dict(end="star:five"), [], "bad preset parameters in 'star:five'"),
    ("missing file", dict(start="nowhere/shape.csv"), [], "nowhere/shape.csv: no such file"),
    ("nan", dict(start="{nan}"), [], "line 4: coordinate 'nan' is not finite"),
    ("too few", dict(end="{two}"), [], "a closed curve needs at least 3 distinct vertices"),
    ("phases count", dict(mode="cast"), ["--phases", "8,3"], "expected three frame counts"),
    ("phases words", dict(mode="cast"), ["--phases", "a,b,c"], "expected three whole numbers"),
    ("phases zero", dict(mode="cast"), ["--phases", "0,10,9"], "each phase needs at least 1"),
    ("phases sum", dict(mode="cast"), ["--phases", "8,3,9"],
     "--phases 8,3,9 adds up to 20, but --frames is 19"),
    ("phases not cast", {}, ["--phases", "8,3,8"], "--phases only applies to --mode cast"),
    ("nu not cast", dict(mode="linear"), ["--nu", "3"], "--nu only applies to --mode cast"),
    ("nu zero", dict(mode="cast"), ["--nu", "0"], "--nu must be at least 1"),
    ("cast short", dict(mode="cast", frames=2), [], "--mode cast needs --frames of at least 3"),
    ("phase modes", dict(mode="cast"), ["--phase-modes", "hfs,cast,hfs"], "expected three of"),
    ("frames zero", dict(frames=0), [], "--frames must be at least 1 and at most 100,000, got 0"),
    ("frames word", dict(frames="many"), [],
     "--frames must be a whole number from 1 to 100,000, got 'many'"),
    ("frames over", dict(frames=100_001), [],
     "--frames must be at least 1 and at most 100,000, got 100001"),
    ("points", {}, ["--points", "2"], "--points must be at least 3 and at most 262,144"),
    ("ratio", {}, ["--law", "linear", "--ratio", "-1"], "must be a finite number > 0"),
    ("ratio nan", {}, ["--ratio", "nan"], "must be a finite number > 0"),
    ("law", {}, ["--law", "bounce"], "argument --law: invalid choice: 'bounce'"),
    ("mode", dict(mode="morph"), [], "argument --mode: invalid choice: 'morph'"),
    ("synthesis", dict(mode="linear"), ["--synthesis", "incremental"],
     "--synthesis only applies to --mode hfs"),
    ("writer option", {}, ["-O", "novalue"], "expected KEY=VALUE"),
    ("unknown flag", {}, ["--colour", "red"], "unrecognized arguments: --colour red"),
    ("too big", dict(frames=20_000), ["--points", "1024"], "above the limit of 16,777,216"),
]


@pytest.mark.parametrize(("name", "kw", "extra", "needle"), CASES, ids=[c[0] for c in CASES])
def test_export_refusals(tmp_path, capsys, nan_csv, two_points, name, kw, extra, needle):
    kw = {k: str(v).format(nan=nan_csv, two=two_points) for k, v in kw.items()}
    out = tmp_path / "out.npz"
    refuse(capsys, export(out, *extra, **kw), needle)
    assert not out.exists()
    assert sorted(os.listdir(tmp_path)) == sorted([nan_csv.name, two_points.name])


def test_samples_cap_is_checked_after_matching(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr("fdstudio.cli.output.MAX_SAMPLES", 1000)
    refuse(capsys, export(tmp_path / "o.npz", frames=20), "21 frames of 64 vertices is 1,344")
    assert MAX_SAMPLES == 2**24


def test_output_refusals(tmp_path, capsys):
    refuse(capsys, export(tmp_path / "o.xyz"),
           "cannot write .xyz files (known: .anim.svg, .csv, .gif, .json")
    refuse(capsys, export(tmp_path / "noext"), "cannot write a file without an extension")
    refuse(capsys, export(tmp_path / "missing" / "o.npz"), "the folder")
    d = tmp_path / "d.npz"
    d.mkdir()
    refuse(capsys, export(d, "--force"), "is a folder, not a file")


def test_missing_arguments_are_one_line(capsys):
    refuse(capsys, ["export", "--start", "circle"],
           "the following arguments are required: --mode, --frames/-Q, -o/--output")
    refuse(capsys, ["export", "--start", "circle", "--mode", "linear", "-Q", "3", "-o", "x.npz"],
           "--end is missing (give --start and --end, or two or more --key)")
    refuse(capsys, ["info"], "the following arguments are required: SHAPE")
    refuse(capsys, [], "the following arguments are required: COMMAND")
    refuse(capsys, ["frobnicate"], "argument COMMAND: invalid choice: 'frobnicate'")


def test_info_refusals(tmp_path, capsys, nan_csv):
    refuse(capsys, ["info", "blob"], "unknown shape 'blob'")
    refuse(capsys, ["info", nan_csv], f"{nan_csv}: line 4")
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    refuse(capsys, ["info", bad], "is not valid JSON")
    refuse(capsys, ["info", "circle", "--points", "1"], "--points must be at least 3")


def test_help_exits_zero(capsys):
    assert run_cli(["--help"]) == 0
    assert "export" in capsys.readouterr().out
    for sub in SUBCOMMANDS:
        assert run_cli([sub, "--help"]) == 0
        assert f"usage: fdstudio {sub}" in capsys.readouterr().out


def test_version(capsys):
    assert run_cli(["--version"]) == 0
    assert capsys.readouterr().out == "fdstudio 0.1.0\n"


def test_interrupt_is_reported(monkeypatch, tmp_path, capsys):
    def interrupted(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr("fdstudio.cli.export.interpolate", interrupted)
    assert run_cli(export(tmp_path / "o.npz")) == 130
    assert capsys.readouterr().err == "fdstudio: error: interrupted\n"
    assert not (tmp_path / "o.npz").exists()


# -- real processes ------------------------------------------------------------------


def fdstudio(*args, cwd):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return subprocess.run(
        [sys.executable, "-m", "fdstudio", *map(str, args)],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=120,
    )


def test_subprocess_version(tmp_path):
    r = fdstudio("--version", cwd=tmp_path)
    assert (r.returncode, r.stdout, r.stderr) == (0, "fdstudio 0.1.0\n", "")


def test_subprocess_refusal_exit_code(tmp_path):
    r = fdstudio("export", "--start", "circle", "--end", "blob", "--mode", "hfs", "--frames",
                 "5", "-o", "o.npz", cwd=tmp_path)
    assert r.returncode == 2
    assert r.stdout == ""
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert r.stderr.startswith("fdstudio: error: unknown shape 'blob'")
    assert os.listdir(tmp_path) == []
    r = fdstudio("export", "--start", "circle", "--mode", "warp", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert r.stderr.startswith("fdstudio: error: argument --mode: invalid choice: 'warp'")


def test_subprocess_export_round_trip(tmp_path):
    r = fdstudio("export", "--start", "fig1c", "--end", "heart", "--mode", "cast", "--frames",
                 "19", "--phases", "8,3,8", "-o", "fig3.npz", cwd=tmp_path)
    assert (r.returncode, r.stderr) == (0, "")
    with np.load(tmp_path / "fig3.npz") as z:
        assert z["frames"].shape == (20, 64)
    again = fdstudio("export", "--start", "fig1c", "--end", "heart", "--mode", "cast",
                     "--frames", "19", "-o", "fig3.npz", cwd=tmp_path)
    assert again.returncode == 2 and "already exists" in again.stderr
