"""``--holes`` on the command line (docs/math.md §14): holes riding with their outer
written as the engine makes them, the choice stored, a bad value refused."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io.project import load_project, save_project
from fdstudio.io.vertex_data import write_frames_npz
from fdstudio.resources import resource_path


def square(centre: complex, side: float, n: int = 32) -> np.ndarray:
    u = 4.0 * np.arange(n) / n
    k = np.floor(u).astype(int)
    corners = np.array([-1 - 1j, 1 - 1j, 1 + 1j, -1 + 1j]) * side / 2
    return centre + corners[k] + (corners[(k + 1) % 4] - corners[k]) * (u - k)


def shapes() -> tuple[core.Shape, core.Shape]:
    """A square with a square hole near its left side, moving and shrinking tenfold; the
    hole near the right side at the end."""
    a = core.Shape([square(0j, 10.0), square(-3.5 + 0j, 2.0)[::-1]])
    b = core.Shape([square(20 + 3j, 1.0), square(20.35 + 3j, 0.2)[::-1]])
    return a, b


@pytest.fixture
def files(tmp_path):
    out = []
    for name, s in zip(("a", "b"), shapes(), strict=True):
        p = tmp_path / f"{name}.npz"
        write_frames_npz(p, s.points[None], options={"offsets": s.offsets.tolist(),
                                                      "holes": list(s.holes)})
        out.append(p)
    return out


def _export(run, capsys, out, *args):
    code, stdout, err = run(capsys, "export", *args, "-o", out)
    assert (code, err) == (0, ""), err
    with np.load(out, allow_pickle=False) as z:
        return z["frames"], json.loads(str(z["meta"])), z["holes"]


@pytest.mark.parametrize("mode", ["linear", "hfs"])
def test_relative_holes_are_the_engines(tmp_path, capsys, files, run, mode):
    flags = ("--start", files[0], "--end", files[1], "--mode", mode, "-Q", 8,
             "--law", "linear", "--ratio", "0.1", "--translation", "uniform")
    rel, meta, holes = _export(run, capsys, tmp_path / "r.npz", *flags, "--holes", "relative")
    page, meta_page, _ = _export(run, capsys, tmp_path / "p.npz", *flags)
    a, b = shapes()
    extra = {"order": "high-first", "alpha": "complex"}
    want = core.interpolate_shapes(a, b, 8, mode, law="linear", ratio=0.1,
                                   translation="uniform", holes="relative", **extra)
    np.testing.assert_array_equal(rel, want.frames)
    np.testing.assert_array_equal(holes, [False, True])  # the layout's flags stay
    assert meta["hole_frame"] == "relative" and "hole_frame" not in meta_page
    assert rel[0].tobytes() == page[0].tobytes() and rel[-1].tobytes() == page[-1].tobytes()
    assert np.abs(rel[4] - page[4]).max() > 0.1


def test_lone_outlines_take_it_and_are_unchanged(tmp_path, capsys, run):
    flags = ("--start", "circle", "--end", "star:5", "--mode", "hfs", "-Q", 6)
    rel, *_ = _export(run, capsys, tmp_path / "r.npz", *flags, "--holes", "relative")
    page, *_ = _export(run, capsys, tmp_path / "p.npz", *flags)
    assert rel.tobytes() == page.tobytes()


def test_a_bad_value_is_refused(capsys, refuse):
    refuse(capsys, ["export", "--start", "circle", "--end", "star:5", "--mode", "linear",
                    "-Q", "4", "--holes", "sideways", "-o", "x.npz"], "--holes")


def test_info_lists_riding_holes(tmp_path, capsys, run):
    state = load_project(resource_path("examples") / "letters-S-U-N.fdstudio")
    kf = state.keyframes
    segs = [dataclasses.replace(s, settings=s.settings.replace(holes="relative"))
            for s in kf.segments]
    segs[1] = kf.segments[1]  # one segment keeps its holes on the page
    state = dataclasses.replace(state, keyframes=dataclasses.replace(kf, segments=tuple(segs)))
    path = tmp_path / "sun.fdstudio"
    save_project(path, state)
    code, stdout, err = run(capsys, "info", path)
    assert (code, err) == (0, "")
    lines = [ln for ln in stdout.splitlines() if ln.strip().startswith("segment ")]
    assert ["holes=relative" in ln for ln in lines] == [True, False]
