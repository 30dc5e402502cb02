"""A frame whose size is rounding noise (issue 24 §5) is drawn as the point it is, in
every format: a circle half way to itself turned 180° is 1e-16 across, and was drawn
full-size — magnified noise — with ``fixed_view=false`` (and as a tangle of sub-pixel
mitres with the fixed view).

Each format is checked the same way: the export of the noisy frame equals, pixel for
pixel (or byte for byte), the export where that frame is its centre point repeated
exactly — and a point draws nothing.
"""

from __future__ import annotations

import re
import subprocess

import numpy as np
import pytest
from PIL import Image, ImageSequence

from fdstudio.io import write_frames
from fdstudio.io.ffmpeg import find_ffmpeg
from fdstudio.io.frame_style import (
    ROUNDING,
    FrameGeometry,
    Mapping,
    Style,
    View,
    export_view,
    fit_view,
)

CENTRE = 0.3 + 0.7j
N = 100


def circle(r: float = 1.3, c: complex = CENTRE) -> np.ndarray:
    return c + r * np.exp(2j * np.pi * np.arange(N) / N)


def noise(scale: float, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return scale * (rng.normal(size=N) + 1j * rng.normal(size=N))


def centre_point(z: np.ndarray) -> np.ndarray:
    """The frame as the exact point at the centre of its bounding box."""
    c = complex((z.real.min() + z.real.max()) / 2, (z.imag.min() + z.imag.max()) / 2)
    return np.full(z.size, c)


def collapsed(scale: float = 3e-16) -> tuple[np.ndarray, np.ndarray]:
    """Three frames (a circle, its collapse to noise, the circle turned 180°) and the same
    with the middle frame an exact point."""
    mid = CENTRE + noise(scale)
    z = np.stack([circle(), mid, 2 * CENTRE - circle()])
    ref = z.copy()
    ref[1] = centre_point(mid)
    return z, ref


def png(path) -> np.ndarray:
    with Image.open(path) as im:
        return np.asarray(im.convert("RGBA"))


def pdf_streams(path) -> list[bytes]:
    """The PDF's streams but its XMP metadata (which holds the time and a random id)."""
    found = re.findall(rb"stream\r?\n(.*?)endstream", path.read_bytes(), re.S)
    return [s for s in found if b"<x:xmpmeta" not in s]


OPTS = {"size": 64}


@pytest.mark.parametrize("fixed", [False, True])
def test_png_sequence_draws_the_collapsed_frame_as_nothing(tmp_path, qapp, fixed):
    z, ref = collapsed()
    got = write_frames(tmp_path / "a.png", z, options={**OPTS, "fixed_view": fixed})
    want = write_frames(tmp_path / "b.png", ref, options={**OPTS, "fixed_view": fixed})
    for g, w in zip(got, want, strict=True):
        assert np.array_equal(png(g), png(w))
    mid = png(got[1])
    assert (mid == 255).all()  # a white image: the point draws nothing
    assert (png(got[0])[..., 0] < 255).sum() > 300  # the circles are drawn


@pytest.mark.parametrize("fixed", [False, True])
@pytest.mark.parametrize("scale", [3e-16, 1e-13, 1e-11])
def test_every_noise_level_under_rounding_is_a_point(tmp_path, qapp, fixed, scale):
    z, ref = collapsed(scale)
    got = write_frames(tmp_path / "a.png", z, options={**OPTS, "fixed_view": fixed,
                                                       "first": 1, "last": 1})
    assert (png(got[0]) == 255).all()


def test_a_small_frame_above_rounding_still_fills_its_own_view(tmp_path, qapp):
    # 1e-6 of the animation's size is a real shape, not noise: fitted on its own it fills
    # the image as the large frames do
    z = np.stack([circle(), circle(1.3e-6), circle()])
    got = write_frames(tmp_path / "a.png", z, options={**OPTS, "fixed_view": False})
    assert np.array_equal(png(got[1]), png(got[0]))


def test_the_only_frame_exported_is_a_point_in_the_animations_scale(tmp_path, qapp):
    # the range is the collapsed frame alone: its box is still measured against the
    # animation's (all frames), so it is not magnified to fill the image
    z, _ = collapsed()
    for fixed in (True, False):
        (got,) = write_frames(tmp_path / f"{fixed}.png", z,
                              options={**OPTS, "fixed_view": fixed, "first": 1, "last": 1})
        assert (png(got) == 255).all()


def test_gif_frames(tmp_path, qapp):
    z, ref = collapsed()
    for fixed in (False, True):
        o = {**OPTS, "fixed_view": fixed}
        (a,) = write_frames(tmp_path / f"a{fixed}.gif", z, options=o)
        (b,) = write_frames(tmp_path / f"b{fixed}.gif", ref, options=o)
        assert a.read_bytes() == b.read_bytes()
        with Image.open(a) as im:
            frames = [np.asarray(f.convert("L")) for f in ImageSequence.Iterator(im)]
        assert len(frames) == 3 and (frames[1] == 255).all() and (frames[0] < 255).any()


@pytest.mark.parametrize("suffix", [".sheet.png", ".sprites.png"])
def test_sheets_and_sprites(tmp_path, qapp, suffix):
    z, ref = collapsed()
    o = {**OPTS, "fixed_view": False}
    (a, *_) = write_frames(tmp_path / f"a{suffix}", z, options=o)
    (b, *_) = write_frames(tmp_path / f"b{suffix}", ref, options=o)
    assert np.array_equal(png(a), png(b))


def test_sheet_cell_of_the_point_is_empty(tmp_path, qapp):
    z, _ = collapsed()
    (a,) = write_frames(tmp_path / "a.sheet.png", z,
                        options={"width": 300, "fixed_view": False, "columns": 3,
                                 "labels": False, "background": "none"})
    img = png(a)
    cols = np.flatnonzero(img[..., 3].any(axis=0))
    third = img.shape[1] / 3
    # ink in the first and last cells only, none in the middle one
    assert cols.min() < third and cols.max() > 2 * third
    assert not ((cols > third + 2) & (cols < 2 * third - 2)).any()


@pytest.mark.parametrize("suffix", [".svg", ".sheet.svg", ".anim.svg", ".lottie.json"])
@pytest.mark.parametrize("fixed", [False, True])
def test_vector_formats(tmp_path, suffix, fixed):
    z, ref = collapsed()
    o = {**OPTS, "fixed_view": fixed}
    got = write_frames(tmp_path / f"a{suffix}", z, options=o)
    want = write_frames(tmp_path / f"b{suffix}", ref, options=o)
    for g, w in zip(got, want, strict=True):
        assert g.read_text() == w.read_text()


def test_svg_path_of_the_point(tmp_path):
    z, _ = collapsed()
    got = write_frames(tmp_path / "a.svg", z, options={**OPTS, "fixed_view": False})
    text = got[1].read_text()
    assert f'd="M32,32 L{" ".join(["32,32"] * (N - 1))} Z"' in text


def test_pdf_sheet(tmp_path, qapp):
    z, ref = collapsed()
    o = {**OPTS, "fixed_view": False}
    (a,) = write_frames(tmp_path / "a.pdf", z, options=o)
    (b,) = write_frames(tmp_path / "b.pdf", ref, options=o)
    # the drawing streams alike (the metadata's date and document id differ by run)
    assert pdf_streams(a) == pdf_streams(b)
    assert len(pdf_streams(a)) >= 1


@pytest.mark.skipif(find_ffmpeg() is None, reason="no ffmpeg")
def test_mp4(tmp_path, qapp):
    z, ref = collapsed()
    o = {**OPTS, "fixed_view": False}
    decoded = []
    for name, frames in (("a", z), ("b", ref)):
        (path,) = write_frames(tmp_path / f"{name}.mp4", frames, options=o)
        out = subprocess.run([find_ffmpeg(), "-loglevel", "error", "-i", str(path), "-f",
                              "rawvideo", "-pix_fmt", "gray", "-"], capture_output=True,
                             check=True).stdout
        decoded.append(np.frombuffer(out, np.uint8).reshape(-1, 64, 64))
    assert decoded[0].shape[0] == 3
    assert np.array_equal(decoded[0], decoded[1])
    assert (decoded[0][1] >= 250).all()  # white but for the codec's rounding


def test_compound_frame_collapsed_as_a_whole(tmp_path, qapp):
    # two contours collapsing into one point together: the frame is a point
    z, ref = collapsed()
    inner = CENTRE + 0.5 * (z - CENTRE)  # a smaller circle inside, collapsing alike
    zz = np.concatenate([z, inner], axis=1)
    rr = zz.copy()
    rr[1] = centre_point(zz[1])
    o = {**OPTS, "fixed_view": False}
    meta = {"offsets": [0, N, 2 * N], "holes": [False, False]}
    got = write_frames(tmp_path / "a.png", zz, options=o, meta=meta)
    want = write_frames(tmp_path / "b.png", rr, options=o, meta=meta)
    assert [np.array_equal(png(g), png(w)) for g, w in zip(got, want, strict=True)] == [
        True, True, True]
    assert (png(got[1]) == 255).all()


# -- the rule itself (frame_style, no Qt) ------------------------------------------------


def test_view_floor_is_rounding_of_extent_or_magnitude():
    assert View(-1, -2, 3, 2).floor == 4 * ROUNDING
    assert View(1000, 1000, 1001, 1002).floor == 1002 * ROUNDING
    assert View(0, 0, 0, 0).floor == 0.0


def test_fit_view_of_a_collapsed_frame_within_the_animation():
    whole = fit_view(np.stack(collapsed()[0]))
    z = collapsed()[0][1]
    alone = fit_view(z)  # its own magnitude (|z| ~ 0.76) already says it is noise
    inside = fit_view(z, within=whole)
    for v in (alone, inside):
        assert v.x1 - v.x0 >= v.floor and v.y1 - v.y0 >= v.floor
    assert inside.floor == whole.floor
    # at the origin its own magnitude is noise too: only the animation's box tells
    z0 = noise(3e-16)
    assert fit_view(z0).x1 - fit_view(z0).x0 < 1e-14
    v = fit_view(z0, within=View(-1, -1, 1, 1))
    assert v.floor == 2 * ROUNDING and v.x1 - v.x0 >= 2 * ROUNDING


def test_mapping_sends_a_collapsed_frame_to_its_centre():
    m = Mapping(10.0, 5.0, 7.0, floor=1e-9)
    z = 2 + 1j + noise(1e-12)
    pts = m.points(z)
    c = centre_point(z)[0]
    assert np.array_equal(pts, np.tile([5.0 + 10 * c.real, 7.0 - 10 * c.imag], (N, 1)))
    # one side above the floor (a line): mapped as it is
    line = np.linspace(0, 1, N) + 1j * noise(1e-12).imag
    assert np.array_equal(m.points(line)[:, 0], 5.0 + 10 * line.real)


def test_export_view_marks_each_frame_fitted_on_its_own():
    z, _ = collapsed()
    each = export_view(z, z, fixed=False)
    fixed = export_view(z, z[1:2], fixed=True)
    assert each.each and not fixed.each
    assert each.floor == fixed.floor == fit_view(z).floor
    g = FrameGeometry(Style(width=64, height=64, margin=2), each)
    assert np.array_equal(g.mapping(z[1]).points(z[1]), np.full((N, 2), 32.0))
    big = g.mapping(z[0]).points(z[0])
    assert big.min() == pytest.approx(2.0) and big.max() == pytest.approx(62.0)
