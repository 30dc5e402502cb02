"""The sprite-sheet writer: the PNG export's pixels in a grid, a TexturePacker atlas."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from fdstudio import core
from fdstudio.io import sprites
from fdstudio.io.export import ExportError


def star_heart(q: int = 12) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, q, "hfs")


#: The options the PNG export shares with this format (the reference takes no others).
DRAWING = ("size", "width", "height", "margin", "fill", "stroke", "stroke_width", "background",
           "fill_rule", "first", "last", "step")


def png_reference(path, frames, options) -> None:
    """The PNG sequence export of the same frames and drawing options (``path_0000.png``…),
    through the writer registry, as ``fdstudio export -o path`` writes it."""
    try:  # before the format table, importing the exporters registers them
        from fdstudio.io import export_formats  # noqa: F401
    except ImportError:
        pass
    from fdstudio import io

    io.write_frames(path, frames, options={k: v for k, v in options.items() if k in DRAWING})


@pytest.mark.parametrize("options", [
    {"size": 96, "fill": "#4682b4"},
    {"width": 80, "height": 60, "background": "none", "stroke": "#c00", "stroke_width": 3,
     "fill": "#00ff0080", "columns": 4, "padding": 5},
])
def test_frames_are_the_png_exports_pixels(tmp_path, options):
    z = star_heart(12)
    sprites.write_sprites(tmp_path / "m.sprites.png", z, None, options)
    (tmp_path / "png").mkdir()
    png_reference(tmp_path / "png" / "f.png", z, options)
    atlas = json.loads((tmp_path / "m.sprites.json").read_text())
    sheet = np.asarray(Image.open(tmp_path / "m.sprites.png").convert("RGBA"))
    assert list(atlas["frames"]) == [f"m_{q:04d}" for q in range(13)]
    for q, (name, entry) in enumerate(atlas["frames"].items()):
        f = entry["frame"]
        got = sheet[f["y"] : f["y"] + f["h"], f["x"] : f["x"] + f["w"]]
        want = np.asarray(Image.open(tmp_path / "png" / f"f_{q:04d}.png").convert("RGBA"))
        assert got.shape == want.shape, name
        assert np.array_equal(got, want), name


def test_atlas_layout_texturepacker_hash(tmp_path):
    z = star_heart(6)  # 7 frames
    sprites.write_sprites(tmp_path / "a.sprites.png", z, None,
                          {"size": 50, "columns": 3, "padding": 4, "fps": 8})
    atlas = json.loads((tmp_path / "a.sprites.json").read_text())
    meta = atlas["meta"]
    assert meta["image"] == "a.sprites.png"
    assert meta["size"] == {"w": 4 + 3 * 54, "h": 4 + 3 * 54}
    assert meta["format"] == "RGBA8888" and meta["scale"] == "1" and meta["fps"] == 8
    assert Image.open(tmp_path / "a.sprites.png").size == (166, 166)
    entries = list(atlas["frames"].values())
    assert [(e["frame"]["x"], e["frame"]["y"]) for e in entries] == [
        (4, 4), (58, 4), (112, 4), (4, 58), (58, 58), (112, 58), (4, 112)]
    for e in entries:
        assert e["rotated"] is False and e["trimmed"] is False
        assert e["spriteSourceSize"] == {"x": 0, "y": 0, "w": 50, "h": 50}
        assert e["sourceSize"] == {"w": 50, "h": 50}
        assert e["duration"] == 125
    assert atlas["animations"]["a"] == list(atlas["frames"])
    # padding is transparent
    sheet = np.asarray(Image.open(tmp_path / "a.sprites.png"))
    assert (sheet[:4, :, 3] == 0).all() and (sheet[:, 54:58, 3] == 0).all()


def test_default_grid_and_frame_range(tmp_path):
    sprites.write_sprites(tmp_path / "b.sprites.png", star_heart(12), None,
                          {"size": 20, "first": 1, "step": 3})
    atlas = json.loads((tmp_path / "b.sprites.json").read_text())
    assert list(atlas["frames"]) == ["b_0001", "b_0004", "b_0007", "b_0010"]
    assert atlas["meta"]["frameIndices"] == [1, 4, 7, 10]
    assert atlas["meta"]["size"] == {"w": 2 + 2 * 22, "h": 2 + 2 * 22}  # 2 × 2


def test_compound_frames_have_holes(tmp_path):
    outer = np.exp(2j * np.pi * np.arange(64) / 64) * 2
    hole = np.exp(-2j * np.pi * np.arange(32) / 32) * 1  # clockwise
    frame = np.concatenate([outer, hole])
    z = np.stack([frame, frame * 0.9])
    sprites.write_sprites(tmp_path / "c.sprites.png", z, None,
                          {"size": 100, "margin": 10, "fill": "black", "stroke": "none",
                           "padding": 0, "offsets": [0, 64, 96], "holes": [False, True]})
    sheet = np.asarray(Image.open(tmp_path / "c.sprites.png").convert("RGBA"))
    first = sheet[:, :100]
    assert tuple(first[50, 50]) == (255, 255, 255, 255)  # the hole shows the background
    # 20 px a unit: the ring (radius 1-2) spans x = 10-30, the hole 30-70
    assert tuple(first[50, 20]) == (0, 0, 0, 255)
    assert tuple(first[50, 5]) == (255, 255, 255, 255)


@pytest.mark.parametrize("options, message", [
    ({"padding": -1}, "padding"),
    ({"columns": 0}, "column"),
    ({"size": 8000}, "above 16384"),
])
def test_bad_options(tmp_path, options, message):
    with pytest.raises(ExportError, match=message):
        sprites.write_sprites(tmp_path / "x.sprites.png", star_heart(12), None, options)
    assert list(tmp_path.iterdir()) == []


def test_options_table():
    names = {o.name for o in sprites.OPTIONS}
    assert {"columns", "padding", "size", "fps", "fill"} <= names
