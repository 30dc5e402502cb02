"""``--cutoff`` on the command line (docs/math.md §8, soft casting): the soft frames
written and stored in the metadata, sharp the default, a project's cut-off rendered and
listed, a bad value or another mode refused."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio import io as fio
from fdstudio.io.project import load_project, save_project
from fdstudio.resources import resource_path

FLAGS = ("--start", "circle", "--end", "star:5", "--mode", "cast", "--nu", "2",
         "--frames", "20")


def _export(run, capsys, out, *args):
    code, stdout, err = run(capsys, "export", *args, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out, allow_pickle=False) as z:
        return z["frames"], json.loads(str(z["meta"]))


def test_soft_casting_is_written(tmp_path, capsys, run):
    frames, meta = _export(run, capsys, tmp_path / "s.npz", *FLAGS, "--cutoff", "soft")
    a, b = core.match_pair(fio.load_shape("circle"), fio.load_shape("star:5"))
    want = core.interpolate(a, b, 20, "cast", law="uniform", ratio=3.0, translation="law",
                            order="high-first", alpha="complex", nu=2, cutoff="soft")
    np.testing.assert_array_equal(frames, want)
    assert meta["cutoff"] == "soft"
    plain, plain_meta = _export(run, capsys, tmp_path / "p.npz", *FLAGS)
    assert "cutoff" not in plain_meta
    assert frames[0].tobytes() == plain[0].tobytes()
    assert frames[-1].tobytes() == plain[-1].tobytes()
    assert not np.allclose(frames[1:-1], plain[1:-1])
    sharp, _ = _export(run, capsys, tmp_path / "h.npz", *FLAGS, "--cutoff", "sharp")
    assert sharp.tobytes() == plain.tobytes()


def test_soft_casting_with_phase_modes_uses_the_middle_one(tmp_path, capsys, run):
    frames, _ = _export(run, capsys, tmp_path / "m.npz", *FLAGS, "--cutoff", "soft",
                        "--phase-modes", "hfs,linear,hfs")
    a, b = core.match_pair(fio.load_shape("circle"), fio.load_shape("star:5"))
    want = core.interpolate(a, b, 20, "cast", law="uniform", nu=2, cutoff="soft",
                            phase_modes=("polar", "linear", "linear"))
    np.testing.assert_allclose(frames, want, atol=1e-12)


def test_a_project_with_soft_casting_renders_and_lists_it(tmp_path, capsys, run):
    state = load_project(resource_path("examples") / "fig3-casting.fdstudio")
    kf = state.keyframes
    segs = tuple(dataclasses.replace(s, settings=s.settings.replace(cutoff="soft"))
                 for s in kf.segments)
    state = dataclasses.replace(state, keyframes=dataclasses.replace(kf, segments=segs))
    path = tmp_path / "fig3.fdstudio"
    save_project(path, state)
    out = tmp_path / "fig3.npz"
    code, _, err = run(capsys, "render", path, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out, allow_pickle=False) as z:
        np.testing.assert_array_equal(z["frames"], state.animation().frames().frames)
    code, stdout, err = run(capsys, "info", path)
    assert (code, err) == (0, "")
    segment_lines = [ln for ln in stdout.splitlines() if ln.strip().startswith("segment ")]
    assert segment_lines and all("cutoff=soft" in ln for ln in segment_lines)


@pytest.mark.parametrize("value", ["gauss", "Soft", ""])
def test_a_bad_cutoff_is_refused(tmp_path, capsys, refuse, value):
    out = tmp_path / "x.npz"
    line = refuse(capsys, ["export", *FLAGS, "--cutoff", value, "-o", out], "--cutoff")
    assert "invalid choice" in line and "'sharp', 'soft'" in line
    assert not out.exists()


@pytest.mark.parametrize("mode", ["linear", "hfs", "polar", "auto"])
def test_cutoff_is_refused_outside_casting(tmp_path, capsys, refuse, mode):
    out = tmp_path / "x.npz"
    line = refuse(capsys, ["export", "--start", "circle", "--end", "star:5", "--mode", mode,
                           "-Q", "9", "--cutoff", "soft", "-o", out],
                  f"--cutoff only applies to --mode cast (the mode is {mode})")
    assert line.endswith("(auto chooses it)") == (mode == "auto")
    assert not out.exists()
