"""``--pacing`` on the command line (docs/math.md §20): the paced frames written, the
setting stored, a project's pacing rendered and listed, a bad value refused."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio import io as fio
from fdstudio.core import pacing
from fdstudio.io.project import load_project, save_project
from fdstudio.resources import resource_path


def _export(run, capsys, out, *args):
    code, stdout, err = run(capsys, "export", *args, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out, allow_pickle=False) as z:
        return z["frames"], z["descriptors"], json.loads(str(z["meta"])), stdout


def test_two_outlines_are_paced(tmp_path, capsys, run):
    flags = ("--start", "circle", "--end", "star:5", "--mode", "cast", "--nu", "4",
             "--frames", "20")
    frames, descs, meta, _ = _export(run, capsys, tmp_path / "v.npz", *flags,
                                     "--pacing", "visual")
    plain, *_ = _export(run, capsys, tmp_path / "d.npz", *flags)
    a, b = core.match_pair(fio.load_shape("circle"), fio.load_shape("star:5"))
    want = core.interpolate(a, b, 20, "cast", law="uniform", ratio=3.0, translation="law",
                            order="high-first", alpha="complex", nu=4, pacing="visual")
    np.testing.assert_array_equal(frames, want)
    assert meta["pacing"] == "visual"
    np.testing.assert_allclose(descs, core.descriptors(frames), atol=1e-12)
    # the ends are the shapes, the in-betweens re-timed: even where the default snaps
    assert frames[0].tobytes() == plain[0].tobytes()
    assert frames[-1].tobytes() == plain[-1].tobytes()
    assert pacing.largest_step_share(frames) <= 1.25 / 20 < pacing.largest_step_share(plain)


def test_the_default_is_the_papers_clock(tmp_path, capsys, run):
    flags = ("--start", "fig1c", "--end", "star:5", "--mode", "hfs", "--frames", "9")
    said, *_ = _export(run, capsys, tmp_path / "a.npz", *flags, "--pacing", "descriptor")
    plain, _, meta, _ = _export(run, capsys, tmp_path / "b.npz", *flags)
    assert said.tobytes() == plain.tobytes()
    assert "pacing" not in meta


def test_auto_paces_what_it_chose(tmp_path, capsys, run):
    frames, _, _, stdout = _export(run, capsys, tmp_path / "a.npz", "--start", "fig1c",
                                   "--end", "star:5", "--mode", "auto", "--frames", "12",
                                   "--pacing", "visual")
    chosen = json.loads(stdout.splitlines()[0][len("auto chose "):])
    a, b = core.match_pair(fio.load_shape("fig1c"), fio.load_shape("star:5"))
    mode = chosen.pop("mode")
    chosen["pacing"] = "visual"  # auto's own clock may be it already: paced once
    np.testing.assert_array_equal(frames, core.interpolate(a, b, 12, mode, **chosen))


def test_keys_and_compound_shapes_are_paced_on_the_chain(tmp_path, capsys, run):
    specs = ["circle", "star:5", "heart"]
    frames, *_ = _export(run, capsys, tmp_path / "k.npz",
                         *[x for s in specs for x in ("--key", s)], "--mode", "cast",
                         "-Q", "10", "--pacing", "visual")
    keys = [core.Shape.single(fio.load_shape(s)) for s in specs]
    opts = {"mode": "cast", "law": "uniform", "ratio": 3.0, "translation": "law",
            "order": "high-first", "alpha": "complex", "nu": 6}
    want, *_ = core.interpolate_keys(keys, [0, 10, 20], {**opts, "pacing": "visual"})
    plain, *_ = core.interpolate_keys(keys, [0, 10, 20], opts)
    np.testing.assert_array_equal(frames, want)
    assert frames.tobytes() != plain.tobytes()
    for f in (0, 10, 20):
        assert frames[f].tobytes() == plain[f].tobytes()


def test_a_project_with_visual_pacing_renders_and_lists_it(tmp_path, capsys, run):
    state = load_project(resource_path("examples") / "letters-S-U-N.fdstudio")
    kf = state.keyframes
    segs = tuple(dataclasses.replace(s, settings=s.settings.replace(pacing="visual"))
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
    assert [s["pacing"] for s in meta["segments"]] == ["visual", "visual"]
    code, stdout, err = run(capsys, "info", path)
    assert (code, err) == (0, "")
    segment_lines = [ln for ln in stdout.splitlines() if ln.strip().startswith("segment ")]
    assert len(segment_lines) == 2 and all("pacing=visual" in ln for ln in segment_lines)
    code, stdout, _ = run(capsys, "info", path, "--json")
    assert [s["settings"]["pacing"] for s in json.loads(stdout)["segments"]] == \
        ["visual", "visual"]


@pytest.mark.parametrize("value", ["even", "Visual", ""])
def test_a_bad_pacing_is_refused(tmp_path, capsys, refuse, value):
    out = tmp_path / "x.npz"
    line = refuse(capsys, ["export", "--start", "circle", "--end", "star:5", "--mode", "hfs",
                           "-Q", "5", "--pacing", value, "-o", out], "--pacing")
    assert "invalid choice" in line and "'descriptor', 'visual'" in line
    assert not out.exists()
