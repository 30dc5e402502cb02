"""Hypothesis fuzzing of every loader: random bytes and mutated valid files.

The only exceptions allowed are the documented ones (SvgError, ImageError, GlyphError,
InputError, ProjectError — all ValueErrors with a one-line message); a loader that
succeeds must give finite vertices at the N asked for. Runs are derandomised, so CI
sees the same inputs every time and the counts in docs/robustness.md are exact;
``FDSTUDIO_FUZZ_SCALE=10`` multiplies every budget for a long local run.
"""

from __future__ import annotations

import io
import json
import os
import struct
import tempfile
import zlib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fdstudio.io import load_shape
from fdstudio.io.glyph import GlyphError, load_glyph
from fdstudio.io.points import InputError
from fdstudio.io.project import ProjectError, state_from_json
from fdstudio.io.raster import ImageError, load_image
from fdstudio.io.svg import SvgError, read_svg_outlines

VALID = Path(__file__).resolve().parent.parent / "data" / "valid"
SCALE = max(1, int(os.environ.get("FDSTUDIO_FUZZ_SCALE", "1")))

#: examples per test; the sum is the "inputs tried" figure of docs/robustness.md
BUDGET = {
    "svg_random": 600, "svg_mutated": 800, "svg_tokens": 600,
    "image_random": 600, "image_mutated": 1000, "png_header": 600,
    "glyph_text": 400,
    "points_random": 600, "points_mutated": 800,
    "project_random": 600, "project_mutated": 800, "project_values": 600,
    "project_sizes": 600, "preset_specs": 600,
}


def budget(name: str):
    return settings(max_examples=BUDGET[name] * SCALE, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


def mutated(seed: bytes) -> st.SearchStrategy[bytes]:
    """``seed`` with 1-8 random edits: flips, inserts, deletions, truncation, repeats."""

    @st.composite
    def build(draw) -> bytes:
        data = bytearray(seed)
        for _ in range(draw(st.integers(1, 8))):
            op = draw(st.sampled_from(["flip", "insert", "delete", "truncate", "repeat",
                                       "byte"]))
            pos = draw(st.integers(0, max(len(data) - 1, 0)))
            if op == "flip" and data:
                data[pos] ^= 1 << draw(st.integers(0, 7))
            elif op == "byte" and data:
                data[pos] = draw(st.sampled_from([0, 0xFF, 0x7F, 0x80, ord("<"), ord(">"),
                                                  ord("&"), ord('"'), ord("-"), ord("e")]))
            elif op == "insert":
                data[pos:pos] = draw(st.binary(min_size=1, max_size=16))
            elif op == "delete":
                del data[pos:pos + draw(st.integers(1, 64))]
            elif op == "truncate":
                del data[pos:]
            elif op == "repeat":
                end = min(len(data), pos + draw(st.integers(1, 64)))
                data[pos:pos] = data[pos:end] * draw(st.integers(1, 4))
        return bytes(data)

    return build()


def _check(z, n=64):
    z = np.asarray(z)
    assert z.shape == (n,) and np.all(np.isfinite(z))


# -- SVG -------------------------------------------------------------------------------
SVG_SEEDS = [(VALID / f).read_bytes() for f in ("shapes.svg", "ring.svg", "square_cw.svg")]


def _svg(data: bytes) -> None:
    try:
        outlines = read_svg_outlines(data, name="fuzz.svg")
    except SvgError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("fuzz.svg: ")
        return
    for o in outlines:
        assert np.all(np.isfinite(o.points)) and o.points.size >= 3


@budget("svg_random")
@given(st.binary(max_size=2048))
def test_svg_random_bytes(data):
    _svg(data)


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
@budget("svg_mutated")
@given(st.sampled_from(range(len(SVG_SEEDS))).flatmap(lambda i: mutated(SVG_SEEDS[i])))
def test_svg_mutated(data):
    _svg(data)


_NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                     st.sampled_from(["nan", "inf", "-inf", "1e309", "1e-400", "", "-",
                                      "1e", ".", "0x10", "9" * 400, "1,2,3", "e5"]),
                     st.integers(-10**30, 10**30).map(str))
_TRANSFORMS = st.sampled_from(["", "scale(0)", "scale(1e300)", "rotate(nan)", "matrix(1 2 3)",
                               "skewX(90)", "translate(1e308 1e308)", "scale(-1 1)",
                               "matrix(0 0 0 0 0 0)", "rotate(45 1e308 0)"])


@budget("svg_tokens")
@given(st.lists(_NUMBERS, min_size=12, max_size=12), _TRANSFORMS,
       st.sampled_from(["path", "rect", "circle", "ellipse", "polygon", "polyline"]))
def test_svg_wild_numbers(nums, transform, tag):
    a = nums
    body = {
        "path": f'<path d="M{a[0]} {a[1]} L{a[2]} {a[3]} A{a[4]} {a[5]} {a[6]} 1 0 {a[7]} '
                f'{a[8]} C {a[9]} {a[10]} {a[11]} 0 1 1 Z"/>',
        "rect": f'<rect x="{a[0]}" y="{a[1]}" width="{a[2]}" height="{a[3]}" rx="{a[4]}"/>',
        "circle": f'<circle cx="{a[0]}" cy="{a[1]}" r="{a[2]}"/>',
        "ellipse": f'<ellipse cx="{a[0]}" cy="{a[1]}" rx="{a[2]}" ry="{a[3]}"/>',
        "polygon": f'<polygon points="{" ".join(a)}"/>',
        "polyline": f'<polyline points="{" ".join(a + a[:2])}"/>',
    }[tag]
    doc = (f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{a[0]} {a[1]} {a[2]} {a[3]}">'
           f'<g transform="{transform}">{body}</g></svg>')
    _svg(doc.encode())


# -- raster ----------------------------------------------------------------------------
IMAGE_SEEDS = [(VALID / f).read_bytes() for f in (
    "silhouette.png", "silhouette.jpg", "silhouette.bmp", "silhouette.tif",
    "triangle_alpha.png", "square_1bit.png", "disc_16bit.png")]


def _image(data: bytes) -> None:
    try:
        z = load_image(data, 64, name="fuzz.png")
    except ImageError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("fuzz.png: ")
        return
    _check(z)


@budget("image_random")
@given(st.one_of(st.binary(max_size=2048),
                 st.sampled_from([b"\x89PNG\r\n\x1a\n", b"\xff\xd8\xff", b"BM", b"II*\x00",
                                  b"MM\x00*"]).flatmap(
                     lambda h: st.binary(max_size=1024).map(lambda b: h + b))))
def test_image_random_bytes(data):
    _image(data)


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
@budget("image_mutated")
@given(st.sampled_from(range(len(IMAGE_SEEDS))).flatmap(lambda i: mutated(IMAGE_SEEDS[i])))
def test_image_mutated(data):
    _image(data)


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


@budget("png_header")
@given(st.integers(0, 2**31 - 1), st.integers(0, 2**31 - 1),
       st.sampled_from([(1, 0), (8, 0), (16, 0), (8, 2), (8, 3), (8, 4), (8, 6), (16, 6),
                        (3, 0), (7, 2)]),
       st.integers(0, 2), st.binary(max_size=256))
def test_png_headers_with_valid_crcs(width, height, depth_type, interlace, payload):
    depth, ctype = depth_type
    ihdr = struct.pack(">IIBBBBB", width, height, depth, ctype, 0, 0, interlace)
    png = (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + _chunk(b"IDAT", zlib.compress(payload))
           + _chunk(b"IEND", b""))
    _image(png)


# -- glyphs ----------------------------------------------------------------------------
@budget("glyph_text")
@given(st.text(max_size=40))
def test_glyph_any_text(qapp, text):
    try:
        z = load_glyph(text, n=64)
    except GlyphError as exc:
        assert "\n" not in str(exc)
        return
    _check(z)


# -- points (the CLI's loaders, through io.shapes) -------------------------------------
_TMP = Path(tempfile.mkdtemp(prefix="fdstudio-fuzz-"))
POINT_SEEDS = {
    ".csv": b"x,y\n0,0\n1,0\n1,1\n0,1\n",
    ".json": json.dumps({"points": [[0, 0], [1, 0], [1, 1], [0, 1]]}).encode(),
    ".npy": (lambda b: (np.save(b, np.array([0, 1, 1 + 1j, 1j])), b.getvalue())[1])(io.BytesIO()),
}


def _points(suffix: str, data: bytes) -> None:
    path = _TMP / f"fuzz{suffix}"
    path.write_bytes(data)
    try:
        z = load_shape(str(path), 64)
    except InputError as exc:
        assert "\n" not in str(exc)
        return
    _check(z)


@budget("points_random")
@given(st.sampled_from(sorted(POINT_SEEDS)), st.binary(max_size=1024))
def test_points_random_bytes(suffix, data):
    _points(suffix, data)


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
@budget("points_mutated")
@given(st.sampled_from(sorted(POINT_SEEDS)).flatmap(
    lambda s: st.tuples(st.just(s), mutated(POINT_SEEDS[s]))))
def test_points_mutated(case):
    _points(*case)


# -- projects --------------------------------------------------------------------------
PROJECT_SEED = (Path(__file__).resolve().parents[2] / "resources" / "examples"
                / "fig2-hfs.fdstudio")


def _project(data: bytes | str) -> None:
    try:
        state = state_from_json(data)
    except ProjectError as exc:
        assert "\n" not in str(exc)
        return
    assert np.all(np.isfinite(state["start"])) and np.all(np.isfinite(state["end"]))


@budget("project_random")
@given(st.one_of(st.binary(max_size=1024), st.text(max_size=512)))
def test_project_random(data):
    _project(data)


@pytest.fixture(scope="module")
def project_seed() -> bytes:
    if not PROJECT_SEED.exists():
        pytest.skip("the example projects are not generated")
    return PROJECT_SEED.read_bytes()


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
@budget("project_mutated")
@given(data=st.data())
def test_project_mutated(project_seed, data):
    _project(data.draw(mutated(project_seed[:3000] + project_seed[-400:])))


_JSON = st.recursive(
    st.none() | st.booleans() | st.integers(-10**20, 10**20) | st.floats() | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner,
                                                                 max_size=4),
    max_leaves=12)


@budget("project_values")
@given(st.sampled_from(["version", "active", "frame", "selected_k", "settings", "view",
                        "shapes", "format", "origin"]), _JSON)
def test_project_field_of_any_type(field, value):
    doc = {"format": "fdstudio", "version": 1, "active": "start", "frame": 0, "selected_k": 1,
           "settings": {"mode": "hfs", "frames": 4}, "view": {},
           "shapes": {"start": [[0, 0], [1, 0], [0, 1]], "end": [[0, 0], [2, 0], [0, 2]]}}
    doc[field] = value
    _project(json.dumps(doc, allow_nan=True))


# -- issue 11: no size is trusted ------------------------------------------------------------
_HUGE = (st.integers(-10**40, 10**40) | st.floats(allow_nan=False, allow_infinity=False)
         | st.sampled_from([2**31, 2**63, 10**30, 1e308, -1e308, 5e-324, 262_145, 100_001])
         | st.integers(1, 300_000))


@budget("project_sizes")
@given(st.dictionaries(st.sampled_from(["frames", "nu", "ratio", "common_n", "phases"]),
                       _HUGE | st.lists(_HUGE, min_size=3, max_size=3), max_size=4),
       st.dictionaries(st.sampled_from(["fps", "onion", "compare_frames", "filter_preview_nu",
                                        "curve_range"]),
                       _HUGE | st.lists(st.lists(_HUGE, max_size=2), max_size=2), max_size=3))
def test_project_sizes_within_the_widgets_and_the_budget(setting, view):
    """Whatever numbers a project holds, what is accepted fits the widgets and the frame
    budget; everything else is one ProjectError."""
    from fdstudio.io import limits
    from fdstudio.io.project import SETTING_BOUNDS, VIEW_BOUNDS

    doc = {"format": "fdstudio", "version": 1, "active": "start", "frame": 0,
           "selected_k": 1, "settings": {"mode": "cast", **setting}, "view": view,
           "shapes": {"start": [[0, 0], [1, 0], [0, 1]], "end": [[0, 0], [2, 0], [0, 2]]}}
    try:
        state = state_from_json(json.dumps(doc))
    except ProjectError as exc:
        assert "\n" not in str(exc)
        return
    s = state["settings"]
    for name in ("frames", "nu", "ratio"):
        lo, hi = SETTING_BOUNDS[name]
        assert lo <= getattr(s, name) <= hi
    n = s.common_n or 3
    assert (s.frames + 1) * n <= limits.MAX_SAMPLES
    for name, (lo, hi) in VIEW_BOUNDS.items():
        v = state["view"].get(name)
        if isinstance(v, int | float) and not isinstance(v, bool):
            assert lo <= v <= hi


@budget("preset_specs")
@given(st.sampled_from(["circle", "polygon", "star", "heart", "fig1c"]),
       st.lists(st.one_of(st.floats().map(repr), st.integers(-10**12, 10**12).map(str),
                          st.text("0123456789.e+-naif", max_size=8)), max_size=3),
       st.one_of(st.none(), st.integers(-10, 10**7).map(str), st.text(max_size=5)))
def test_preset_specs_never_build_past_the_caps(name, args, count):
    import time

    spec = ":".join([name, *args]) + (f"@{count}" if count is not None else "")
    t0 = time.perf_counter()
    try:
        z = load_shape(spec, 64)
    except InputError as exc:
        assert "\n" not in str(exc)
    else:
        assert z.size == 64 and np.all(np.isfinite(z))
    assert time.perf_counter() - t0 < 2.0, spec
