"""Raster import: formats, Otsu and manual thresholds, invert, largest component, holes,
sub-pixel contours, y up, reduction of large images, the bomb guard."""

from __future__ import annotations

import io
import warnings
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageDraw

from fdstudio import core
from fdstudio.io import limits, raster
from fdstudio.io.points import InputError
from fdstudio.io.raster import ImageError, load_image, read_gray, trace

VALID = Path(__file__).resolve().parent.parent / "data" / "valid"


def _png(img: Image.Image) -> bytes:
    b = io.BytesIO()
    img.save(b, "PNG")
    return b.getvalue()


def _disc(size=200, r=60.0, centre=(100.3, 80.7), ss=16, dark=True) -> bytes:
    """An anti-aliased disc: each pixel's grey is its exact coverage, sampled ss × ss.

    Coordinates are pixel centres (pixel (row, col) at x = col, y = row).
    """
    off = (np.arange(ss) + 0.5) / ss - 0.5
    cols = (np.arange(size)[:, None] + off[None, :]).ravel()
    inside = ((cols[None, :] - centre[0]) ** 2 + (cols[:, None] - centre[1]) ** 2) <= r * r
    cover = inside.reshape(size, ss, size, ss).mean(axis=(1, 3))
    gray = 1.0 - cover if dark else cover
    return _png(Image.fromarray(np.round(gray * 255).astype(np.uint8)))


@pytest.mark.parametrize("name", ["silhouette.png", "silhouette.jpg", "silhouette.bmp",
                                  "silhouette.tif", "silhouette_light_on_dark.png"])
def test_every_format_gives_the_same_outline(name):
    ref = trace(read_gray(VALID / "silhouette.png"))
    o = trace(read_gray(VALID / name))
    assert o.area == pytest.approx(ref.area, rel=0.01)
    assert o.orientation == 1  # counter-clockwise, like the presets


def test_subpixel_accuracy_on_an_antialiased_disc():
    o = trace(read_gray(_disc()))
    assert o.area == pytest.approx(np.pi * 60**2, rel=2e-3)
    # every contour point within a tenth of a pixel of the true circle
    r = np.abs(o.points - complex(100.3, -80.7))
    assert np.abs(r - 60.0).max() < 0.1


def test_y_is_up():
    img = Image.new("L", (100, 100), 255)
    ImageDraw.Draw(img).polygon([(10, 90), (90, 90), (50, 10)], fill=0)  # apex at the top
    z = load_image(_png(img), 64, normalize=False)
    assert z[np.argmax(z.imag)].real == pytest.approx(50, abs=1.0)


def test_largest_component_and_holes_ignored():
    o = trace(read_gray(VALID / "silhouette.png"))
    z = o.points
    # the small blob at the top right is not part of it
    assert z.real.max() < 145
    # the hole is ignored: one outer contour, area bigger than the ring's
    gray = read_gray(VALID / "silhouette.png")
    mask = raster.foreground(gray, raster.otsu(gray), False)
    assert o.area > mask.sum() * 0.9


def test_invert_auto_and_manual():
    light = read_gray(VALID / "silhouette_light_on_dark.png")
    t = raster.otsu(light)
    assert raster.auto_invert(light, t) is True
    auto = trace(light)
    assert trace(light, invert=True).area == pytest.approx(auto.area)
    # forcing "dark is the shape" on a light-on-dark image traces the background frame
    frame = trace(light, invert=False)
    assert frame.area > auto.area


def test_threshold_is_adjustable():
    # a grey ramp square inside a black square: the threshold decides which one
    img = Image.new("L", (100, 100), 255)
    d = ImageDraw.Draw(img)
    d.rectangle((10, 10, 89, 89), fill=128)
    d.rectangle((30, 30, 69, 69), fill=0)
    g = read_gray(_png(img))
    small = trace(g, threshold=0.25, invert=False)
    big = trace(g, threshold=0.75, invert=False)
    assert small.area == pytest.approx(40 * 40, rel=0.02)
    assert big.area == pytest.approx(80 * 80, rel=0.02)


def test_modes_alpha_1bit_16bit():
    tri = trace(read_gray(VALID / "triangle_alpha.png"))  # transparent = paper
    alpha = np.asarray(Image.open(VALID / "triangle_alpha.png"))[..., 3]
    assert tri.area == pytest.approx(np.count_nonzero(alpha), rel=0.03)
    sq = trace(read_gray(VALID / "square_1bit.png"))
    assert sq.area == pytest.approx(400, abs=1.0)
    disc = trace(read_gray(VALID / "disc_16bit.png"))
    assert disc.area == pytest.approx(np.pi * 20**2, rel=0.03)


def test_large_images_are_reduced_but_keep_their_scale(monkeypatch):
    monkeypatch.setattr(limits, "WORK_IMAGE_PIXELS", 10_000)
    g = read_gray(_disc())
    assert g.gray.size <= 10_000 and g.scale > 1
    o = trace(g)
    assert o.area == pytest.approx(np.pi * 60**2, rel=0.02)  # in source pixels


def test_load_image_to_n_normalised():
    z = load_image(VALID / "silhouette.png", 96)
    assert z.size == 96 and np.all(np.isfinite(z))
    assert np.abs(z).max() == pytest.approx(1.0)
    assert core.orientation(z) == 1


def test_errors_are_image_errors():
    assert issubclass(ImageError, InputError)
    with pytest.raises(ImageError, match="single colour"):
        load_image(_png(Image.new("L", (20, 20), 0)))
    light = _png(Image.eval(Image.open(io.BytesIO(_disc())), lambda v: 100 + v // 2))
    with pytest.raises(ImageError, match="nothing is on the dark side"):
        trace(read_gray(light), threshold=0.1, invert=False)


def test_bomb_guard_restores_pillow_state_and_raises_no_warning():
    before = Image.MAX_IMAGE_PIXELS
    big = Image.new("L", (10, 10))
    big.info = {}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ImageError, match="refused before decoding"):
            read_gray(_bomb(20_000, 20_000))
    assert Image.MAX_IMAGE_PIXELS == before


def test_pixel_cap_between_the_cap_and_twice_it(monkeypatch):
    monkeypatch.setattr(limits, "MAX_IMAGE_PIXELS", 5_000)
    with pytest.raises(ImageError, match="image too large"):
        read_gray(_png(Image.new("L", (80, 80), 255)))  # 6 400 px: a warning for Pillow


def test_size_cap_checked_before_reading(tmp_path):
    p = tmp_path / "huge.png"
    with p.open("wb") as fh:
        fh.truncate(limits.MAX_IMAGE_BYTES + 1)
    with pytest.raises(ImageError, match="file too large"):
        read_gray(p)


def _bomb(w: int, h: int) -> bytes:
    import struct
    import zlib

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0" * 10)) + chunk(b"IEND", b""))
