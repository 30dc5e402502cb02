"""File ▸ Import… reads its source once (issue 22 §3): the outlines to pick from, every
contour with its holes, and the shape imported at the chosen N all come from one read
(the SVG parser, the image decoder and the points file's bytes counted)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from fdstudio.io import raster, svg
from fdstudio.io.shapes import load_compound, load_shape
from fdstudio.ui.import_dialog import run_import

DATA = Path(__file__).resolve().parents[2] / "data"


@pytest.fixture
def reads(monkeypatch):
    """How many times each file was parsed or decoded, by name."""
    seen: Counter[str] = Counter()
    parse, gray = svg._parse, raster.read_gray

    def counted_parse(data, where):
        seen[Path(where).name] += 1
        return parse(data, where)

    def counted_gray(source, name=None):
        seen[Path(source).name] += 1
        return gray(source, name)

    monkeypatch.setattr(svg, "_parse", counted_parse)
    monkeypatch.setattr(raster, "read_gray", counted_gray)
    from fdstudio.io import reading

    real_file = reading.read_file

    def counted_file(path, limit, **kw):
        if Path(path).suffix in (".csv", ".json", ".npz", ".npy", ".txt"):
            seen[Path(path).name] += 1
        return real_file(path, limit, **kw)

    monkeypatch.setattr(reading, "read_file", counted_file)
    return seen


@pytest.mark.parametrize("every", [True, False])
def test_an_svg_of_several_contours_is_parsed_once(document, answer, errors, reads, every):
    path = DATA / "compound" / "letter_b.svg"

    def choose(d):
        assert d.several_contours
        (d.every_contour if every else d.one_outline).setChecked(True)
        d.n_spin.setValue(200)
        d.n_spin.setValue(240)  # a second N: taken from the same read

    answer(choose)
    assert run_import(None, document, str(path)) is True
    assert errors == [] and reads == {"letter_b.svg": 1}
    key = document.key(document.key_index("start"))
    if every:
        np.testing.assert_array_equal(key.points, load_compound(str(path), 240).points)
    else:
        assert key.points.size == 240


def test_an_image_is_decoded_once_at_any_threshold(document, answer, errors, reads):
    path = DATA / "compound" / "two_blobs.png"

    def choose(d):
        assert d.several_contours and d.every_contour.isChecked()
        d.set_threshold(0.4)

    answer(choose)
    assert run_import(None, document, str(path)) is True
    assert errors == [] and reads == {"two_blobs.png": 1}


def test_a_points_file_is_read_once(document, answer, errors, reads, tmp_path):
    p = tmp_path / "two.json"
    p.write_text('{"contours": [[[0,0],[4,0],[4,4],[0,4]], [[6,0],[8,0],[8,2],[6,2]]]}')

    answer()
    assert run_import(None, document, str(p)) is True
    assert errors == [] and reads == {"two.json": 1}
    key = document.key(document.key_index("start"))
    assert len(key.holes) == 2
    with pytest.raises(ValueError):
        load_shape(str(p))  # (no single outline: the dialog offers the contours only)
