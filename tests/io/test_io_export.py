"""Frame exports: every format, the right number of frames at the right size, pixels where
the shape is and nowhere else, transparency, cancel and errors leaving no files, no
overwriting without being asked."""

from __future__ import annotations

import io
import json
import shutil
import subprocess
import threading
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from PySide6.QtGui import QImage

from fdstudio import core
from fdstudio.io import export as ex
from fdstudio.io import frame_render as render
from fdstudio.io import sheet_render as contact_sheet
from fdstudio.io.frame_render import Style
from fdstudio.io.points import read_frames

W, H = 200, 160
FILL = (255, 136, 0)
STROKE = (0, 0, 255)
BG = (255, 255, 255)


def circles(count: int = 5, n: int = 128) -> np.ndarray:
    """Circles of radius 1 centred at the origin: every frame the same disc."""
    return np.stack([core.circle(n) for _ in range(count)])


def style(**kw) -> Style:
    base = dict(width=W, height=H, margin=10, stroke_width=6, stroke="#0000ff", fill="#ff8800",
                background="#ffffff")
    base.update(kw)
    return Style(**base)


def opts(**kw) -> ex.ExportOptions:
    st = kw.pop("style", None) or style()
    return ex.ExportOptions(style=st, **kw)


def mapping(frames: np.ndarray, st: Style) -> render.Mapping:
    return render.Mapping.fit(render.fit_view(frames), 0, 0, st.width, st.height, st.margin)


def near(pixel, colour, tol=40) -> bool:
    return all(abs(int(a) - int(b)) <= tol for a, b in zip(pixel, colour, strict=False))


def check_disc(img: Image.Image, frames: np.ndarray, st: Style, transparent: bool = False):
    """Centre is fill, a corner is background, a point on the circle is stroke."""
    m = mapping(frames, st)
    rgba = img.convert("RGBA")
    cx, cy = m.points(np.array([0j]))[0]
    bx, by = m.points(np.array([1 + 0j]))[0]
    centre = rgba.getpixel((int(cx), int(cy)))
    corner = rgba.getpixel((1, 1))
    edge = rgba.getpixel((int(round(bx)) - 1, int(cy)))
    assert near(centre[:3], FILL), centre
    assert centre[3] == 255
    assert near(edge[:3], STROKE), edge
    if transparent:
        assert corner[3] == 0
    else:
        assert near(corner[:3], BG) and corner[3] == 255
    # outside the circle but inside the image: background (beyond the stroke)
    outside = rgba.getpixel((int(round(bx)) + 8, int(cy)))
    assert (outside[3] == 0) if transparent else near(outside[:3], BG)


def files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


# -- formats --------------------------------------------------------------------------
def test_png_sequence_count_size_and_pixels(tmp_path):
    z = circles(5)
    out = ex.export_frames(z, tmp_path / "frame.png", options=opts())
    assert [p.name for p in out] == [f"frame_{q:04d}.png" for q in range(5)]
    assert files(tmp_path) == [p.name for p in out]
    for p in out:
        img = Image.open(p)
        assert img.size == (W, H)
        check_disc(img, z, style())


def test_png_transparent_background(tmp_path):
    z = circles(2)
    st = style(background=None)
    out = ex.export_frames(z, tmp_path / "t.png", options=opts(style=st))
    img = Image.open(out[0])
    assert img.mode == "RGBA"
    for corner in ((0, 0), (W - 1, 0), (0, H - 1), (W - 1, H - 1)):
        assert img.getpixel(corner)[3] == 0
    check_disc(img, z, st, transparent=True)


def test_png_into_a_folder_and_frame_range(tmp_path):
    z = circles(12)
    out = ex.export_frames(z, tmp_path, "png", opts(first=2, last=10, step=4))
    assert [p.name for p in out] == ["frame_0002.png", "frame_0006.png", "frame_0010.png"]


def test_svg_sequence(tmp_path):
    z = circles(3, n=64)
    st = style()
    out = ex.export_frames(z, tmp_path / "f.svg", options=opts(style=st))
    assert [p.name for p in out] == ["f_0000.svg", "f_0001.svg", "f_0002.svg"]
    root = ET.parse(out[1]).getroot()
    assert root.get("width") == str(W) and root.get("height") == str(H)
    ns = {"s": "http://www.w3.org/2000/svg"}
    path = root.find("s:path", ns)
    assert path.get("fill") == "#ff8800" and path.get("stroke") == "#0000ff"
    nums = [float(v) for v in path.get("d").replace("M", " ").replace("L", " ").replace(
        "Z", " ").replace(",", " ").split()]
    pts = np.array(nums).reshape(-1, 2)
    assert pts.shape == (64, 2)
    expected = mapping(z, st).points(z[1])
    np.testing.assert_allclose(pts, expected, atol=0.01)
    assert root.find("s:rect", ns).get("fill") == "#ffffff"


def test_svg_transparent_has_no_background_rect(tmp_path):
    out = ex.export_frames(circles(1), tmp_path / "f.svg", options=opts(style=style(
        background=None)))
    root = ET.parse(out[0]).getroot()
    assert root.find("{http://www.w3.org/2000/svg}rect") is None


def growing(count: int = 4, n: int = 128) -> np.ndarray:
    """Circles growing from radius 0.7 to 1: every frame differs."""
    return np.stack([r * core.circle(n) for r in np.linspace(0.7, 1.0, count)])


def test_gif(tmp_path):
    z = growing(4)
    st = style()
    out = ex.export_frames(z, tmp_path / "a.gif", options=opts(fps=10))
    assert out == [tmp_path / "a.gif"]
    img = Image.open(out[0])
    assert img.n_frames == 4 and img.size == (W, H)
    assert img.info["loop"] == 0
    m = mapping(z, st)
    for i, r in enumerate(np.linspace(0.7, 1.0, 4)):
        img.seek(i)
        assert img.info["duration"] == 100
        rgb = img.convert("RGB")
        cx, cy = m.points(np.array([0j]))[0]
        bx, _ = m.points(np.array([r + 0j]))[0]
        assert near(rgb.getpixel((int(cx), int(cy))), FILL)
        assert near(rgb.getpixel((int(round(bx)) - 1, int(cy))), STROKE)
        assert near(rgb.getpixel((int(round(bx)) + 6, int(cy))), BG)
        assert near(rgb.getpixel((1, 1)), BG)


def test_gif_merges_identical_frames_keeping_the_timing(tmp_path):
    out = ex.export_frames(circles(3), tmp_path / "a.gif", options=opts(fps=10))
    img = Image.open(out[0])
    assert img.n_frames == 1 and img.info["duration"] == 300


def test_gif_transparent(tmp_path):
    z = growing(2)
    out = ex.export_frames(z, tmp_path / "a.gif", options=opts(style=style(background=None)))
    img = Image.open(out[0])
    img.seek(1)
    rgba = img.convert("RGBA")
    assert rgba.getpixel((0, 0))[3] == 0
    m = mapping(z, style())
    cx, cy = m.points(np.array([0j]))[0]
    assert rgba.getpixel((int(cx), int(cy)))[3] == 255


def test_mp4(tmp_path):
    if not ex.video_available():
        with pytest.raises(ex.ExportError, match="imageio-ffmpeg"):
            ex.export_frames(circles(3), tmp_path / "v.mp4", options=opts())
        assert files(tmp_path) == []
        return
    import imageio_ffmpeg

    z = growing(6)
    out = ex.export_frames(z, tmp_path / "v.mp4", options=opts(fps=12))
    assert files(tmp_path) == ["v.mp4"]
    assert imageio_ffmpeg.count_frames_and_secs(str(out[0]))[0] == 6
    reader = imageio_ffmpeg.read_frames(str(out[0]))
    meta = next(reader)
    assert tuple(meta["size"]) == (W, H)
    m = mapping(z, style())
    cx, cy = m.points(np.array([0j]))[0]
    for raw in reader:
        frame = np.frombuffer(raw, np.uint8).reshape(H, W, 3)
        assert near(frame[int(cy), int(cx)], FILL, tol=48)  # H.264 is lossy
        assert near(frame[2, 2], BG, tol=24)
    with pytest.raises(ex.ExportError, match="even"):
        ex.export_frames(z, tmp_path / "odd.mp4", options=opts(style=style(width=201)))


def test_mp4_cancel_leaves_no_file(tmp_path):
    if not ex.video_available():
        pytest.skip("imageio-ffmpeg not installed")
    with pytest.raises(ex.ExportCancelled):
        ex.export_frames(growing(6), tmp_path / "v.mp4", options=opts(),
                         progress=lambda d, t: d < 3)
    assert files(tmp_path) == []


def _sheet_layout(count: int, st: Style, columns=None, labels=True):
    cols = columns or int(np.ceil(np.sqrt(count)))
    cell = (st.width - 8 * (cols + 1)) / cols
    return contact_sheet.sheet_layout(count, cell, cols, labels, 8)


def test_contact_sheet_png(tmp_path):
    z = circles(6)
    st = style(width=320, margin=4)
    out = ex.export_frames(z, tmp_path / "s.sheet.png", options=opts(style=st, columns=3))
    layout = _sheet_layout(6, st, 3)
    img = Image.open(out[0]).convert("RGB")
    assert img.size == (layout.width, layout.height)
    assert layout.width == 320  # the sheet is as wide as asked
    assert (layout.columns, layout.rows) == (3, 2)
    for x, y, w, h in layout.cells:
        cx, cy = x + w / 2, y + (h - layout.label_h) / 2
        assert near(img.getpixel((int(cx), int(cy))), FILL)
    assert near(img.getpixel((1, 1)), BG)


def test_contact_sheet_svg(tmp_path):
    z = circles(5)
    out = ex.export_frames(z, tmp_path / "s.sheet.svg", options=opts(style=style(width=400)))
    root = ET.parse(out[0]).getroot()
    groups = root.findall("{http://www.w3.org/2000/svg}g")
    assert [g.get("id") for g in groups] == [f"frame-{q}" for q in range(5)]
    texts = [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    assert texts == ["0", "1", "2", "3", "4"]


def test_contact_sheet_pdf(tmp_path):
    z = circles(4)
    st = style(width=300)
    out = ex.export_frames(z, tmp_path / "s.pdf", options=opts(style=st))
    data = out[0].read_bytes()
    assert data.startswith(b"%PDF")
    layout = _sheet_layout(4, st)
    if shutil.which("gs") is None:
        pytest.skip("ghostscript not installed: PDF not rasterised")
    png = tmp_path / "check.png"
    subprocess.run(["gs", "-q", "-dNOPAUSE", "-dBATCH", "-dSAFER", "-sDEVICE=png16m", "-r72",
                    f"-sOutputFile={png}", str(out[0])], check=True, timeout=60)
    img = Image.open(png).convert("RGB")
    assert img.size == (layout.width, layout.height)
    x, y, w, h = layout.cells[3]
    assert near(img.getpixel((int(x + w / 2), int(y + (h - layout.label_h) / 2))), FILL)
    assert near(img.getpixel((2, 2)), BG)
    png.unlink()


@pytest.mark.parametrize("ext", ["npz", "csv", "json"])
def test_vertex_data(tmp_path, ext):
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    z = core.interpolate(a, b, 9, "hfs")
    out = ex.export_frames(z, tmp_path / f"d.{ext}", options=opts(first=1, last=7, step=2))
    back = read_frames(out[0])
    np.testing.assert_allclose(back, z[[1, 3, 5, 7]], atol=1e-12)


@pytest.mark.parametrize("fmt", ["pair-npz", "pair-json"])
def test_matched_pair(tmp_path, fmt):
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart@80"))
    ending = ex.FORMATS[fmt].suffix
    out = ex.export_pair(a, b, tmp_path / f"p{ending}", meta={"settings": {"mode": "hfs"}})
    back = read_frames(out[0])
    np.testing.assert_allclose(back, np.stack((a, b)), atol=1e-12)
    if fmt == "pair-npz":
        with np.load(out[0]) as f:
            np.testing.assert_allclose(f["descriptors"][0], core.descriptors(a), atol=1e-12)
            assert json.loads(str(f["meta"]))["kind"] == "pair"
    else:
        doc = json.loads(out[0].read_text())
        assert doc["options"]["settings"]["mode"] == "hfs"


def test_fixed_view_keeps_sizes_comparable(tmp_path):
    z = np.stack([0.5 * core.circle(64), core.circle(64)])
    st = style(fill=None, stroke_width=2)
    fixed = ex.export_frames(z, tmp_path / "fx.png", options=opts(style=st))
    free = ex.export_frames(z, tmp_path / "fr.png", options=opts(style=st, fixed_view=False))

    def ink_width(p):
        a = np.asarray(Image.open(p).convert("L")) < 128
        cols = np.nonzero(a.any(axis=0))[0]
        return cols.max() - cols.min()

    assert ink_width(fixed[0]) < 0.6 * ink_width(fixed[1])
    assert abs(ink_width(free[0]) - ink_width(free[1])) <= 2


# -- safety ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["f.png", "f.svg", "a.gif", "s.sheet.png", "s.sheet.svg",
                                  "s.pdf"])
def test_cancel_leaves_no_files(tmp_path, name):
    calls = []

    def progress(done, total):
        calls.append(done)
        return done < 2

    with pytest.raises(ex.ExportCancelled):
        ex.export_frames(circles(8), tmp_path / name, options=opts(), progress=progress)
    assert files(tmp_path) == []
    assert calls[0] == 0


def test_error_midway_leaves_no_files(tmp_path, monkeypatch):
    # the 4th frame's writer leaves half a file behind and fails, as on a full disk
    real = render.write_png
    calls = {"n": 0}
    lock = threading.Lock()

    def flaky(img, target, alpha=True, level=1):
        with lock:
            calls["n"] += 1
            n = calls["n"]
        if n == 4:
            Path(target).write_bytes(render.png_from_qimage(img, alpha, level)[:100])
            raise OSError("disk full")
        real(img, target, alpha, level)

    monkeypatch.setattr(render, "write_png", flaky)
    with pytest.raises(OSError, match="disk full"):
        ex.export_frames(circles(12), tmp_path / "f.png", options=opts())
    assert files(tmp_path) == []
    assert calls["n"] >= 4


def test_png_frames_are_encoded_in_parallel_and_in_order(tmp_path, monkeypatch):
    # two writes must be running at once to get past the barrier (else it times out)
    real = render.write_png
    barrier = threading.Barrier(2, timeout=10)
    threads = set()

    def writer(img, target, alpha=True, level=1):
        threads.add(threading.get_ident())
        if int(Path(target).stem[-4:]) < 2:
            barrier.wait()
        real(img, target, alpha, level)

    monkeypatch.setattr(render, "write_png", writer)
    ticks = []
    out = ex.export_frames(circles(10), tmp_path / "f.png", options=opts(),
                           progress=lambda done, total: ticks.append((done, total)))
    assert threading.get_ident() not in threads and len(threads) >= 2
    assert ticks == [(k, 10) for k in range(11)]
    assert files(tmp_path) == [p.name for p in out] == [f"f_{q:04d}.png" for q in range(10)]
    for p in out:
        check_disc(Image.open(p), circles(10), style())


def test_cancel_while_frames_are_encoding_leaves_no_files(tmp_path, monkeypatch):
    real = render.write_png
    started, finished = [], []

    def slow(img, target, alpha=True, level=1):
        started.append(target)
        time.sleep(0.05)  # still writing when the cancel comes
        real(img, target, alpha, level)
        finished.append(target)

    monkeypatch.setattr(render, "write_png", slow)
    with pytest.raises(ex.ExportCancelled):
        ex.export_frames(circles(40), tmp_path / "f.png", options=opts(),
                         progress=lambda done, total: done < 1)
    assert files(tmp_path) == []
    assert 1 < len(started) < 40  # frames were in flight, and the rest never started
    assert sorted(finished) == sorted(started)  # no thread still writing after the return


@pytest.mark.parametrize("name, existing", [("f.png", "f_0003.png"), ("a.gif", "a.gif"),
                                            ("s.pdf", "s.pdf"), ("d.npz", "d.npz")])
def test_existing_file_not_overwritten_without_force(tmp_path, name, existing):
    keep = tmp_path / existing
    keep.write_bytes(b"precious")
    with pytest.raises(ex.OutputExists):
        ex.export_frames(circles(6), tmp_path / name, options=opts())
    assert keep.read_bytes() == b"precious"
    assert files(tmp_path) == [existing]
    ex.export_frames(circles(6), tmp_path / name, options=opts(overwrite=True))
    assert keep.read_bytes() != b"precious"


def test_existing_pair_not_overwritten(tmp_path):
    a, b = core.match_pair(core.preset("circle"), core.preset("heart"))
    keep = tmp_path / "p.pair.npz"
    keep.write_bytes(b"x")
    with pytest.raises(ex.OutputExists):
        ex.export_pair(a, b, keep)
    assert keep.read_bytes() == b"x"
    ex.export_pair(a, b, keep, overwrite=True)
    assert read_frames(keep).shape == (2, a.size)


def test_missing_folder_is_an_error(tmp_path):
    with pytest.raises(ex.ExportError, match="does not exist"):
        ex.export_frames(circles(2), tmp_path / "nope" / "f.png", options=opts())


def test_bad_range_and_format():
    with pytest.raises(ex.ExportError, match="outside"):
        ex.frame_indices(5, opts(first=3, last=9))
    with pytest.raises(ex.ExportError, match="empty"):
        ex.frame_indices(5, opts(first=3, last=1))
    with pytest.raises(ex.ExportError, match="format"):
        ex.detect_format("x.bmp")


@pytest.mark.parametrize("name, fmt", [
    ("a.png", "png"), ("a.sheet.png", "sheet-png"), ("a.SVG", "svg"), ("a.sheet.svg", "sheet-svg"),
    ("a.pdf", "sheet-pdf"), ("a.gif", "gif"), ("a.mp4", "mp4"), ("a.npz", "npz"),
    ("a.pair.npz", "pair-npz"), ("a.pair.json", "pair-json"), ("a.csv", "csv"),
])
def test_detect_format(name, fmt):
    assert ex.detect_format(name) == fmt


# -- the pieces -----------------------------------------------------------------------
@pytest.mark.parametrize("channels", [3, 4])
def test_png_from_qimage_round_trips(channels):
    rng = np.random.default_rng(channels)
    pixels = rng.integers(0, 256, (37, 53, channels), dtype=np.uint8)  # rows padded in Qt
    pixels[10:20] = 7  # flat rows, as in drawings
    fmt = QImage.Format.Format_RGBA8888 if channels == 4 else QImage.Format.Format_RGB888
    img = QImage(pixels.tobytes(), 53, 37, 53 * channels, fmt).copy()
    back = Image.open(io.BytesIO(render.png_from_qimage(img, alpha=channels == 4)))
    assert back.mode == ("RGBA" if channels == 4 else "RGB")
    np.testing.assert_array_equal(np.asarray(back), pixels)


@pytest.mark.parametrize("background", ["#ffffff", None])
def test_png_sequence_is_lossless(tmp_path, background):
    # the files the export path writes hold exactly the pixels the renderer drew
    z = np.stack([core.preset("star:5@256"), core.preset("heart@256")])
    st = style(background=background, fill="#ff880080" if background is None else "#ff8800")
    out = ex.export_frames(z, tmp_path / "f.png", options=opts(style=st))
    renderer = render.FrameRenderer(st, render.fit_view(z))
    for q, p in enumerate(out):
        back = Image.open(p)
        assert back.mode == ("RGBA" if background is None else "RGB")
        np.testing.assert_array_equal(np.asarray(back), renderer.render_array(z[q]))


def test_png_level_sets_the_size():
    # level 1 is small for a drawing; level 0 is stored (uncompressed); 9 smallest
    z = core.preset("heart@1024")
    img = render.FrameRenderer(style(width=1024, height=1024, margin=24, stroke_width=2),
                               render.fit_view(z)).render(z)
    sizes = {level: len(render.png_from_qimage(img, alpha=False, level=level))
             for level in (0, 1, 9)}
    assert sizes[0] > 3 * 1024 * 1024
    assert sizes[9] <= sizes[1] < 150_000
    with pytest.raises(ValueError):
        render.png_quality(10)


def test_png_write_error_is_an_oserror(tmp_path):
    img = render.FrameRenderer(style()).render(core.circle(64))
    with pytest.raises(OSError, match="No such file"):
        render.write_png(img, tmp_path / "no" / "such" / "folder.png")


def test_parse_colour():
    assert render.parse_colour("#f80") == (255, 136, 0, 255)
    assert render.parse_colour("#ff880080") == (255, 136, 0, 128)
    assert render.parse_colour("steelblue") == (70, 130, 180, 255)
    assert render.parse_colour("none") is None
    assert render.parse_colour((1, 2, 3)) == (1, 2, 3, 255)
    with pytest.raises(ValueError):
        render.parse_colour("#12")
    with pytest.raises(ValueError):
        render.parse_colour("notacolour")


def test_style_validation():
    with pytest.raises(ValueError):
        Style(width=0)
    with pytest.raises(ValueError):
        Style(width=100, height=100, margin=60)
    with pytest.raises(ValueError):
        Style(fill_rule="odd")


def test_evenodd_leaves_the_middle_of_a_double_loop_empty(tmp_path):
    # a circle run twice: nonzero fills the middle, even-odd does not
    z = np.concatenate([core.circle(64)] * 2)[None, :]
    for rule, filled in (("nonzero", True), ("evenodd", False)):
        st = style(fill_rule=rule, stroke_width=0)
        img = render.FrameRenderer(st, render.fit_view(z)).render_array(z[0])
        m = mapping(z, st)
        cx, cy = m.points(np.array([0j]))[0]
        assert near(img[int(cy), int(cx)], FILL if filled else BG)


def _deviation(original: np.ndarray, thinned: np.ndarray) -> float:
    """Largest distance from an original vertex to the thinned closed polyline."""
    a, b = thinned, np.roll(thinned, -1, axis=0)
    d = b - a
    rel = original[:, None, :] - a[None]
    t = np.clip((rel * d[None]).sum(-1) / np.maximum((d * d).sum(-1), 1e-12)[None], 0, 1)
    gap = rel - t[..., None] * d[None]
    return float(np.hypot(gap[..., 0], gap[..., 1]).min(axis=1).max())


@pytest.mark.parametrize("spec", ["circle@4096", "heart@4096", "star:5@2048", "polygon:4@1000"])
def test_thinning_is_invisible(spec):
    z = core.preset(spec)
    pts = render.Mapping.fit(render.fit_view(z), 0, 0, 1024, 1024, 20).points(z)
    thin = render.thin_points(pts)
    assert len(thin) < len(pts) / 3  # most vertices of a smooth outline go
    assert _deviation(pts, thin) <= 4 * 0.04 + 1e-9
    if spec.startswith("polygon"):  # the square's corners stay
        corners = render.Mapping.fit(render.fit_view(z), 0, 0, 1024, 1024, 20).points(
            core.polygon(4, 4))
        for c in corners:
            assert np.hypot(*(thin - c).T).min() < 1e-6


def test_thinning_keeps_small_loops():
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    z = np.exp(1j * t) + 0.02 * np.exp(-20j * t)  # twenty tiny wiggles
    pts = render.Mapping.fit(render.fit_view(z), 0, 0, 800, 800, 10).points(z)
    assert _deviation(pts, render.thin_points(pts)) <= 0.16 + 1e-9


@pytest.mark.parametrize("background, fill", [("#ffffff", "#ff8800"), (None, "#ff880080"),
                                              ("#00000000", None), ("#123456", "#abcdef")])
@pytest.mark.parametrize("n", [256, 4096])
def test_png_encoder_gives_the_same_pixels_as_qts(background, fill, n, deflate):
    # the fast encoder (Up filter + zlib RLE) against Qt's libpng writer: identical images
    z = core.interpolate(*core.match_pair(core.preset(f"star:5@{n}"), core.preset("heart")),
                         4, "hfs")
    st = style(width=300, height=220, background=background, fill=fill)
    renderer = render.FrameRenderer(st, render.fit_view(z))
    for q in range(z.shape[0]):
        img = renderer.render(z[q])
        ours = Image.open(io.BytesIO(render.png_from_qimage(img, renderer.transparent)))
        qts = Image.open(io.BytesIO(render.png_from_qimage_qt(img, renderer.transparent)))
        assert ours.mode == qts.mode == ("RGBA" if renderer.transparent else "RGB")
        np.testing.assert_array_equal(np.asarray(ours), np.asarray(qts))


@pytest.fixture(params=["zlib", "zlib_ng"])
def deflate(request, monkeypatch):
    """Both deflaters png_encode may use: the standard zlib and, if installed, zlib-ng."""
    import zlib

    if request.param == "zlib_ng":
        mod = pytest.importorskip("zlib_ng.zlib_ng")
    else:
        mod = zlib
    monkeypatch.setattr(render, "_deflate", mod)
    return mod


@pytest.mark.parametrize("shape", [(1, 1, 3), (1, 7, 4), (5, 1, 3), (64, 33, 4)])
@pytest.mark.parametrize("level", [0, 1, 9])
def test_png_encode_round_trips(shape, level, deflate):
    rng = np.random.default_rng(sum(shape) + level)
    pixels = rng.integers(0, 256, shape, dtype=np.uint8)
    back = np.asarray(Image.open(io.BytesIO(render.png_encode(pixels, level))))
    np.testing.assert_array_equal(back.reshape(shape), pixels)


@pytest.mark.parametrize("bad", [np.zeros((4, 4), np.uint8), np.zeros((4, 4, 2), np.uint8),
                                 np.zeros((4, 4, 3), np.float32), np.zeros((0, 4, 3), np.uint8)])
def test_png_encode_refuses_other_arrays(bad):
    with pytest.raises(ValueError):
        render.png_encode(bad)


def _ring_frames():
    t = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    row = np.concatenate((np.exp(1j * t), 0.5 * np.exp(-1j * t)))  # outer CCW, hole CW
    return np.stack((row, 1.5 * row)), {"offsets": [0, 24, 48], "holes": [False, True]}


def test_compound_layout_in_every_format(tmp_path):
    """A compound layout is held by every format but the matched-pair files."""
    from fdstudio.io.export import LAYOUT_FORMATS, ExportError, check_layout
    from fdstudio.io.export import export_frames as write
    from fdstudio.io.formats import FORMATS

    frames, meta = _ring_frames()
    assert LAYOUT_FORMATS == {k for k, f in FORMATS.items() if not f.pair}
    with pytest.raises(ExportError, match="draws one outline a frame, and this shape has 2"):
        check_layout("pair-npz", 2)
    check_layout("gif", 2)
    write(frames, tmp_path / "r.npz", options=ex.ExportOptions(meta=meta))
    with np.load(tmp_path / "r.npz") as z:
        np.testing.assert_array_equal(z["offsets"], [0, 24, 48])
        np.testing.assert_array_equal(z["holes"], [False, True])
        np.testing.assert_allclose(z["descriptors"][:, 24:], np.fft.fft(frames[:, 24:]) / 24,
                                   atol=1e-15)
    write(frames, tmp_path / "r.anim.svg", options=ex.ExportOptions(meta=meta))
    d = (tmp_path / "r.anim.svg").read_text().split('<path d="', 1)[1].split('"', 1)[0]
    assert d.count("M") == 2  # the hole is a subpath of its outer's path


@pytest.mark.parametrize("name", ["r.png", "r.gif", "r.sheet.png"])
def test_compound_frames_are_drawn_with_their_holes(tmp_path, name):
    """The ring's hole stays background; the ring itself is filled (pixels)."""
    frames, meta = _ring_frames()
    style = Style(width=120, height=120, margin=10, fill="#ff0000", stroke=None,
                  background="#ffffff")
    opts = ex.ExportOptions(style=style, meta=meta, fixed_view=True)
    ex.export_frames(frames, tmp_path / name, options=opts)
    if name == "r.png":
        img = np.asarray(Image.open(tmp_path / "r_0001.png").convert("RGB"))
    elif name == "r.gif":
        gif = Image.open(tmp_path / name)
        gif.seek(1)
        img = np.asarray(gif.convert("RGB"))
    else:
        img = np.asarray(Image.open(tmp_path / name).convert("RGB"))
        # the second cell of the sheet: find the red pixels' box right of the first one
        red = (img[..., 0] > 200) & (img[..., 1] < 80)
        cols = np.flatnonzero(red.any(axis=0))
        split = cols[np.argmax(np.diff(cols))] + 1
        img = img[:, split:]
    red = (img[..., 0] > 200) & (img[..., 1] < 80)
    ys, xs = np.nonzero(red)
    cy, cx = int(round(ys.mean())), int(round(xs.mean()))
    r_out = (xs.max() - xs.min()) / 2
    assert not red[cy, cx]  # the centre is inside the hole: background
    assert red[cy, int(round(cx + 0.75 * r_out))]  # between hole and outer: filled
    white = img.min(axis=2) > 240
    assert white[cy, cx]


def test_compound_svg_frame_has_a_subpath_per_contour(tmp_path):
    frames, meta = _ring_frames()
    ex.export_frames(frames, tmp_path / "r.svg", options=ex.ExportOptions(meta=meta))
    text = (tmp_path / "r_0000.svg").read_text()
    d = text.split('<path d="', 1)[1].split('"', 1)[0]
    assert d.count("M") == 2 and 'fill-rule="nonzero"' in text


def test_grouped_layout_puts_each_hole_after_its_outer():
    from fdstudio.io.export import grouped_layout

    t = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    ring = np.exp(1j * t)
    a, b = 3 * ring, 3 * ring + 10  # two outers
    ha, hb = ring[::-1], ring[::-1] + 10  # a hole in each
    row = np.concatenate((hb, ha, a, b))
    frames = np.stack((row, row * 1.1))
    assert grouped_layout(frames, [0, 16, 32, 48, 64], [True, True, False, False]) == [2, 1, 3, 0]
    assert grouped_layout(frames, [0, 16, 32, 48, 64], [False] * 4) is None
    row = np.concatenate((a, ha, b, hb))
    assert grouped_layout(np.stack((row, row)), [0, 16, 32, 48, 64],
                          [False, True, False, True]) is None  # already grouped


def test_json_precision_rounds_and_default_is_exact(tmp_path):
    """Vertex data is exact by default; ``precision`` makes it compact (issue 14 §1)."""
    import json

    from fdstudio.io.export import ExportOptions, export_frames

    z = core.interpolate(*core.match_pair(core.preset("star:5"), core.preset("heart")), 6,
                         "hfs")
    exact, short = tmp_path / "e.json", tmp_path / "s.json"
    export_frames(z, exact, options=ExportOptions())
    export_frames(z, short, options=ExportOptions(extra={"precision": 3}))
    back = np.array(json.loads(exact.read_text())["frames"])
    assert np.array_equal(back[..., 0] + 1j * back[..., 1], z)
    rounded = np.array(json.loads(short.read_text())["frames"])
    assert np.abs(rounded[..., 0] + 1j * rounded[..., 1] - z).max() <= 0.5e-3 * np.sqrt(2)
    assert np.array_equal(rounded, np.round(rounded, 3))
    assert short.stat().st_size < exact.stat().st_size / 2


@pytest.mark.parametrize("precision", [0, 1, 3])
def test_svg_sequence_precision(tmp_path, precision):
    import re

    from fdstudio.io.export import ExportOptions, export_frames

    z = core.interpolate(*core.match_pair(core.preset("star:5"), core.preset("heart")), 2,
                         "linear")
    export_frames(z, tmp_path / "f.svg", options=ExportOptions(extra={"precision": precision}))
    d = re.search(r'<path d="([^"]*)"', (tmp_path / "f_0001.svg").read_text()).group(1)
    decimals = [len(t.split(".")[1]) for t in re.findall(r"-?\d+\.\d+", d)]
    assert decimals and max(decimals) <= precision if precision else not decimals
