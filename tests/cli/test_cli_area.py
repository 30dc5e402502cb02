"""``--area`` on the command line (docs/math.md §22): the ramped frames written, the
setting stored, the default today's frames, a project's area rendered and listed, a bad
value refused."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio import io as fio
from fdstudio.core.area_ramp import frame_areas
from fdstudio.core.compound_quality import filled_areas
from fdstudio.io.project import load_project, save_project
from fdstudio.resources import resource_path

CAST = ("--start", "circle", "--end", "star:5", "--mode", "cast", "--nu", "4",
        "--frames", "20")


def _export(run, capsys, out, *args):
    code, stdout, err = run(capsys, "export", *args, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out, allow_pickle=False) as z:
        return z["frames"], z["descriptors"], json.loads(str(z["meta"])), stdout


def _on_ramp(area: np.ndarray, s: np.ndarray) -> None:
    np.testing.assert_allclose(area, (1 - s) * area[0] + s * area[-1], rtol=1e-12)


def test_two_outlines_keep_their_area_true(tmp_path, capsys, run):
    frames, descs, meta, _ = _export(run, capsys, tmp_path / "r.npz", *CAST, "--area", "ramp")
    plain, *_ = _export(run, capsys, tmp_path / "p.npz", *CAST)
    a, b = core.match_pair(fio.load_shape("circle"), fio.load_shape("star:5"))
    want = core.interpolate(a, b, 20, "cast", law="uniform", ratio=3.0, translation="law",
                            order="high-first", alpha="complex", nu=4, area="ramp")
    np.testing.assert_array_equal(frames, want)
    assert meta["area"] == "ramp"
    np.testing.assert_allclose(descs, core.descriptors(frames), atol=1e-12)
    assert frames[0].tobytes() == plain[0].tobytes()
    assert frames[-1].tobytes() == plain[-1].tobytes()
    _on_ramp(frame_areas(frames), np.linspace(0, 1, 21))
    assert not np.allclose(frame_areas(plain), frame_areas(frames), rtol=1e-3)


def test_the_default_is_the_paths_own_area(tmp_path, capsys, run):
    said, *_ = _export(run, capsys, tmp_path / "a.npz", *CAST, "--area", "path")
    plain, _, meta, _ = _export(run, capsys, tmp_path / "b.npz", *CAST)
    assert said.tobytes() == plain.tobytes()
    assert "area" not in meta


@pytest.mark.parametrize("pacing", [(), ("--pacing", "visual")])
def test_auto_ramps_what_it_chose(tmp_path, capsys, run, pacing):
    frames, _, _, stdout = _export(run, capsys, tmp_path / "a.npz", "--start", "fig1c",
                                   "--end", "star:5", "--mode", "auto", "--frames", "12",
                                   "--area", "ramp", *pacing)
    chosen = json.loads(stdout.splitlines()[0][len("auto chose "):])
    a, b = core.match_pair(fio.load_shape("fig1c"), fio.load_shape("star:5"))
    mode = chosen.pop("mode")
    chosen.pop("area", None)  # asked here anyway: on the ramp once
    if pacing:
        chosen.pop("pacing", None)
    extra = {"pacing": "visual"} if pacing else {}
    np.testing.assert_array_equal(frames, core.interpolate(a, b, 12, mode, area="ramp",
                                                           **extra, **chosen))
    _on_ramp(frame_areas(frames), np.linspace(0, 1, 13))


def test_keys_ramp_each_segment(tmp_path, capsys, run):
    specs = ["circle", "star:5", "heart"]
    frames, *_ = _export(run, capsys, tmp_path / "k.npz",
                         *[x for s in specs for x in ("--key", s)], "--mode", "hfs",
                         "-Q", "10", "--area", "ramp")
    keys = [core.Shape.single(fio.load_shape(s)) for s in specs]
    opts = {"mode": "hfs", "law": "uniform", "ratio": 3.0, "translation": "law",
            "order": "high-first", "alpha": "complex"}
    want, _, offsets, holes = core.interpolate_keys(keys, [0, 10, 20], {**opts, "area": "ramp"})
    np.testing.assert_array_equal(frames, want)
    area = filled_areas(frames, offsets, holes)
    _on_ramp(area[:11], np.linspace(0, 1, 11))
    _on_ramp(area[10:], np.linspace(0, 1, 11))


def test_a_project_with_a_true_area_renders_and_lists_it(tmp_path, capsys, run):
    state = load_project(resource_path("examples") / "letters-S-U-N.fdstudio")
    kf = state.keyframes
    segs = tuple(dataclasses.replace(s, settings=s.settings.replace(area="ramp"))
                 for s in kf.segments)
    state = dataclasses.replace(state, keyframes=dataclasses.replace(kf, segments=segs))
    path = tmp_path / "sun.fdstudio"
    save_project(path, state)
    out = tmp_path / "sun.npz"
    code, _, err = run(capsys, "render", path, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out, allow_pickle=False) as z:
        np.testing.assert_array_equal(z["frames"], state.animation().frames().frames)
        meta = json.loads(str(z["meta"]))
    assert [s["area"] for s in meta["segments"]] == ["ramp", "ramp"]
    code, stdout, err = run(capsys, "info", path)
    assert (code, err) == (0, "")
    lines = [ln for ln in stdout.splitlines() if ln.strip().startswith("segment ")]
    assert len(lines) == 2 and all("area=ramp" in ln for ln in lines)


@pytest.mark.parametrize("value", ["true", "Ramp", ""])
def test_a_bad_area_is_refused(tmp_path, capsys, refuse, value):
    out = tmp_path / "x.npz"
    line = refuse(capsys, ["export", "--start", "circle", "--end", "star:5", "--mode", "hfs",
                           "-Q", "5", "--area", value, "-o", out], "--area")
    assert "invalid choice" in line and "'path', 'ramp'" in line
    assert not out.exists()
