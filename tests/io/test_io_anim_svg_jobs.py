"""The animated SVG, Lottie and sprite-sheet writers behind the format table's export
driver (``write_job``): the same files as their direct ``write_x(path, frames, …,
options)`` calls.

Runs where the format table exists (``fdstudio.io.formats`` with ``Format`` and
``register_format``, and ``fdstudio.io.export.Job``); skipped, with that reason, before
it is merged.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdstudio import core

formats = pytest.importorskip("fdstudio.io.formats",
                              reason="the format table (fdstudio.io.formats) is not here yet")
if not hasattr(formats, "register_format"):  # pragma: no cover - another formats module
    pytest.skip("the format table has no register_format", allow_module_level=True)

from fdstudio.io import anim_svg, export, sprites  # noqa: E402
from fdstudio.io import lottie as lottie_writer  # noqa: E402

BASE = (*formats.STYLE, *formats.RANGE, formats.FPS)


def table_options(module):
    """A writer's own options as rows of the format table (the fields are the same)."""
    return tuple(formats.Option(o.name, o.type, o.lo, o.hi, o.default, o.help, o.choices)
                 for o in module.FORMAT_OPTIONS)


ROWS = {
    "anim-svg": formats.Format("anim-svg", "animated SVG", (".anim.svg",), "file",
                               "fdstudio.io.anim_svg:write_job",
                               (*BASE, *table_options(anim_svg))),
    "lottie": formats.Format("lottie", "Lottie", (".lottie.json",), "file",
                             "fdstudio.io.lottie:write_job",
                             (*BASE, *table_options(lottie_writer))),
    "sprites": formats.Format("sprites", "sprite sheet", (".sprites.png",), "file",
                              "fdstudio.io.sprites:write_job", (*BASE, *table_options(sprites))),
}


@pytest.fixture(autouse=True)
def rows():
    saved = dict(formats.FORMATS)
    for row in ROWS.values():
        formats.register_format(row)
    yield
    formats.FORMATS.clear()
    formats.FORMATS.update(saved)


def frames() -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, 12, "hfs")


OPTIONS = {"size": 96, "fill": "#4682b4", "fps": 8, "first": 1, "step": 2}


def test_anim_svg_through_the_driver(tmp_path):
    out = tmp_path / "m.anim.svg"
    opts = export.options_from(ROWS["anim-svg"], {**OPTIONS, "calc": "linear"})
    assert export.export_frames(frames(), out, "anim-svg", opts) == [out]
    assert out.read_text() == anim_svg.build_anim_svg(frames(), {**OPTIONS, "calc": "linear"})


def test_lottie_through_the_driver(tmp_path):
    out = tmp_path / "m.lottie.json"
    opts = export.options_from(ROWS["lottie"], {**OPTIONS, "precision": 2})
    export.export_frames(frames(), out, "lottie", opts)
    assert json.loads(out.read_text()) == lottie_writer.build_lottie(
        frames(), {**OPTIONS, "precision": 2})


def test_sprites_through_the_driver(tmp_path):
    out = tmp_path / "m.sprites.png"
    opts = export.options_from(ROWS["sprites"], {**OPTIONS, "columns": 2, "padding": 3})
    export.export_frames(frames(), out, "sprites", opts)
    direct = tmp_path / "direct"
    direct.mkdir()
    sprites.write_sprites(direct / "m.sprites.png", frames(), None,
                          {**OPTIONS, "columns": 2, "padding": 3})
    assert out.read_bytes() == (direct / "m.sprites.png").read_bytes()
    assert (json.loads((tmp_path / "m.sprites.json").read_text())
            == json.loads((direct / "m.sprites.json").read_text()))
