"""Points files with several contours (issue 12 §2): the layout the exporters write.

``.npz``: ``frames`` (F, N) with ``offsets`` (C + 1 ints: contour j is
``frames[:, offsets[j]:offsets[j+1]]``) and ``holes`` (C bools); ``.csv``: a ``contour``
column (``frame,contour,vertex,x,y`` as exported); ``.json``: ``offsets``/``holes`` in a
frames file, or a list per contour.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import points_layout, vertex_data
from fdstudio.io.points import InputError, read_compound_points, read_frames
from fdstudio.io.shapes import load_compound, load_shape


def _square(c: complex, r: float, n: int = 8, ccw: bool = True) -> np.ndarray:
    t = np.arange(n) / n
    z = c + r * np.exp(2j * np.pi * t) * np.exp(1j * np.pi / 4)
    return z if ccw else z[::-1]


@pytest.fixture
def ring_square():
    """A frame sequence of two frames: an outer square and a hole, then a second outer."""
    outer = _square(0, 10, 16)
    hole = _square(0, 4, 8, ccw=False)
    blob = _square(30, 3, 8)
    row0 = np.concatenate([outer, hole, blob])
    row1 = np.concatenate([outer * 1.5, hole * 1.5, np.full(8, 30 + 0j)])  # blob shrunk
    return np.stack([row0, row1]), np.array([0, 16, 24, 32]), np.array([False, True, False])


def _csv(path, frames, offsets):
    lines = ["frame,contour,vertex,x,y"]
    for q, row in enumerate(frames):
        for j in range(offsets.size - 1):
            for v, z in enumerate(row[offsets[j]:offsets[j + 1]]):
                lines.append(f"{q},{j},{v},{float(z.real)!r},{float(z.imag)!r}")
    path.write_text("\n".join(lines) + "\n")


def test_npz_layout_gives_every_contour_and_its_holes(tmp_path, ring_square):
    frames, offsets, holes = ring_square
    p = tmp_path / "run.npz"
    np.savez(p, frames=frames, offsets=offsets, holes=holes)
    s = load_compound(str(p))
    assert s.holes == (False, True, False)
    np.testing.assert_allclose(s.points, frames[0])  # vertices and units kept
    assert s.filled_area == pytest.approx(core.signed_area(frames[0, :16])
                                          + core.signed_area(frames[0, 16:24])
                                          + core.signed_area(frames[0, 24:]))
    notes: list[str] = []
    last = load_compound(f"{p}#1", notes=notes)
    assert last.holes == (False, True)  # the blob shrunk to a point is left out
    assert any("contour 2 is a single point in this frame; left out" in n for n in notes)
    # the single-outline reader gives the largest contour
    np.testing.assert_allclose(load_shape(str(p)), frames[0, :16])


def test_csv_contour_column(tmp_path, ring_square):
    frames, offsets, _ = ring_square
    p = tmp_path / "run.csv"
    _csv(p, frames, offsets)
    s = load_compound(str(p))
    assert s.holes == (False, True, False)  # holes by nesting
    np.testing.assert_allclose(s.points, frames[0])
    assert load_compound(f"{p}#1").holes == (False, True)
    np.testing.assert_allclose(load_shape(str(p)), frames[0, :16])
    np.testing.assert_allclose(read_frames(p), frames)  # frames back with the layout


def test_csv_contours_without_frames_in_any_row_order(tmp_path):
    outer, hole = _square(0, 10, 12), _square(1, 3, 6, ccw=False)
    rows = [(0, v, z) for v, z in enumerate(outer)] + [(1, v, z) for v, z in enumerate(hole)]
    rng = np.random.default_rng(1)
    rng.shuffle(rows)
    p = tmp_path / "shape.csv"
    p.write_text("x,y,contour,vertex\n" + "".join(
        f"{float(z.real)!r},{float(z.imag)!r},{c},{v}\n" for c, v, z in rows))
    s = load_compound(str(p))
    np.testing.assert_allclose(s.contours[0], outer)
    np.testing.assert_allclose(s.contours[1], hole)
    assert s.holes == (False, True)


def test_json_frames_and_lists_per_contour(tmp_path, ring_square):
    frames, offsets, holes = ring_square
    pairs = [[[z.real, z.imag] for z in row] for row in frames]
    p = tmp_path / "run.json"
    p.write_text(json.dumps({"frames": pairs, "offsets": offsets.tolist(),
                             "holes": holes.tolist()}))
    s = load_compound(str(p))
    assert s.holes == (False, True, False)
    np.testing.assert_allclose(s.points, frames[0])
    np.testing.assert_allclose(load_shape(str(p)), frames[0, :16])
    contours = [[[z.real, z.imag] for z in frames[0, a:b]] for a, b in
                zip(offsets, offsets[1:], strict=False)]
    q = tmp_path / "list.json"
    q.write_text(json.dumps(contours))
    assert load_compound(str(q)).holes == (False, True, False)  # by nesting
    r = tmp_path / "obj.json"
    # holes given explicitly win over nesting (a contour drawn over another)
    r.write_text(json.dumps({"contours": contours, "holes": [False, False, False]}))
    assert load_compound(str(r)).holes == (False, False, False)


def test_plain_points_files_stay_one_contour(tmp_path):
    p = tmp_path / "tri.csv"
    p.write_text("x,y\n0,0\n1,0\n0,1\n")
    s = load_compound(str(p))
    assert len(s) == 1
    np.testing.assert_allclose(s.contours[0], load_shape(str(p)))
    got = read_compound_points(p)
    assert got.holes == [False] and got.imported is False


@pytest.mark.parametrize(("arrays", "words"), [
    ({"offsets": np.array([0, 16, 20])}, "'offsets' must rise from 0 to N = 32"),
    ({"offsets": np.array([0.5, 32])}, "'offsets' must be C + 1 whole numbers"),
    ({"offsets": np.array([0, 16, 32]), "holes": np.array([True])},
     "'holes' must be 2 true/false values"),
    ({"offsets": np.array([0, 16, 32]), "holes": np.array([True, True])},
     "no outer contour"),
])
def test_bad_layouts_are_refused_in_one_line(tmp_path, arrays, words):
    p = tmp_path / "bad.npz"
    np.savez(p, frames=np.exp(2j * np.pi * np.arange(32) / 16)[None, :], **arrays)
    with pytest.raises(InputError, match=re.escape(words)) as info:
        load_compound(str(p))
    assert str(p) in str(info.value) and "\n" not in str(info.value)


def test_contour_cap(tmp_path, monkeypatch):
    # the cap is read where it is defined (points re-exports it for reading)
    monkeypatch.setattr(points_layout, "MAX_CONTOURS", 3)
    p = tmp_path / "many.json"
    p.write_text(json.dumps([[[0, 0], [1, 0], [0, 1]]] * 4))
    with pytest.raises(InputError, match="too many contours: 4 "):
        load_compound(str(p))
    q = tmp_path / "many.csv"
    q.write_text("contour,x,y\n" + "".join(f"{c},{x},{y}\n" for c in range(4)
                                           for x, y in ((0, 0), (1, 0), (0, 1))))
    with pytest.raises(InputError, match="too many contours"):
        load_compound(str(q))


_LAYOUT_WRITERS = hasattr(vertex_data, "layout_from")  # the exporters' contour layout


@pytest.mark.skipif(not _LAYOUT_WRITERS, reason="the writers do not store the contour "
                    "layout yet (branch cli2)")
@pytest.mark.parametrize("ext", [".npz", ".csv", ".json"])
def test_round_trip_with_the_exporters(tmp_path, ring_square, ext):
    frames, offsets, holes = ring_square
    p = tmp_path / f"run{ext}"
    writer = {".npz": vertex_data.write_frames_npz, ".csv": vertex_data.write_frames_csv,
              ".json": vertex_data.write_frames_json}[ext]
    writer(p, frames, options={"offsets": offsets.tolist(), "holes": holes.tolist()})
    s = load_compound(str(p))
    np.testing.assert_array_equal(s.points, frames[0])  # shortest round-trip floats
    assert s.holes == (False, True, False)
    assert load_compound(f"{p}#1").holes == (False, True)
