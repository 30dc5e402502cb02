"""Glyph outlines through Qt: letters, words, fonts, the spec syntax and its errors."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import glyph, limits
from fdstudio.io.glyph import GlyphError, glyph_outlines, load_glyph, parse_glyph_spec
from fdstudio.io.points import InputError

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(("spec", "parsed"), [
    ("glyph:A", (None, "A")),
    ('glyph:"DejaVu Sans":g', ("DejaVu Sans", "g")),
    ("glyph:Hi", (None, "Hi")),
    ("glyph::", (None, ":")),
    ('glyph:"', (None, '"')),
    ("GLYPH:x", (None, "x")),
])
def test_spec_syntax(spec, parsed):
    assert parse_glyph_spec(spec) == parsed


@pytest.mark.parametrize(("spec", "message"), [
    ('glyph:"DejaVu Sans"g', "write the font as"),
    ('glyph:"":g', "family is empty"),
    ("A", "glyph:TEXT"),
])
def test_bad_specs(spec, message):
    with pytest.raises(GlyphError, match=message):
        parse_glyph_spec(spec)


def test_letter_outline_largest_is_outer(family):
    outs = glyph_outlines("o", family)
    assert len(outs) == 2  # outer outline and the counter
    z = load_glyph("o", family, 128, normalize=False)
    outer = max(outs, key=lambda o: abs(o.area))
    assert abs(core.signed_area(z)) == pytest.approx(abs(outer.area), rel=0.01)
    assert z.size == 128


def test_letter_stands_upright(family):
    # "T": its bar is at the top, so the widest row of vertices has the largest y
    z = load_glyph("T", family, 256, normalize=False)
    top = z.imag > z.imag.max() - 1.0
    bottom = z.imag < z.imag.min() + 1.0
    assert np.ptp(z.real[top]) > 3 * np.ptp(z.real[bottom])


def test_word_gives_its_letters_and_index_picks(family):
    outs = glyph_outlines("Hi", family)
    assert len(outs) == 3  # H, the stem and the dot of i
    z_h = load_glyph("Hi", family, 64)
    z_dot = load_glyph("Hi", family, 64, index=2)
    assert not np.allclose(z_h, z_dot)
    with pytest.raises(GlyphError, match="no outline #3"):
        load_glyph("Hi", family, index=3)


def test_fonts_differ_and_unknown_font_is_refused(family, qapp):
    from PySide6.QtGui import QFontDatabase

    other = next((f for f in ("DejaVu Serif", "DejaVu Sans Mono")
                  if f in QFontDatabase.families()), None)
    if other is None:
        pytest.skip("a second font is needed")
    a = load_glyph("g", family, 64)
    b = load_glyph("g", other, 64)
    assert not np.allclose(a, b)
    with pytest.raises(GlyphError, match="not installed"):
        load_glyph("g", "No Such Font 123")


@pytest.mark.parametrize(("text", "message"), [
    ("", "no text"),
    ("   ", "no text"),
    ("x" * (limits.MAX_GLYPH_CHARS + 1), "too long"),
    ("a\x00b", "control characters"),
])
def test_bad_text(text, message, qapp):
    with pytest.raises(GlyphError, match=message) as info:
        load_glyph(text)
    assert "\n" not in str(info.value) and "\x00" not in str(info.value)


def test_errors_are_input_errors():
    assert issubclass(GlyphError, InputError)


def test_through_the_shape_registry(family):
    from fdstudio.io import load_shape

    z = load_shape('glyph:"DejaVu Sans":S', 96)
    assert z.size == 96 and core.orientation(z) != 0


def test_cli_without_display_or_app_creates_an_offscreen_app():
    # no QGuiApplication and a platform that cannot start: -platform offscreen wins
    env = {"QT_QPA_PLATFORM": "xcb", "DISPLAY": "", "PATH": "/usr/bin:/bin",
           "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-m", "fdstudio.cli", "info", "glyph:A", "--json"],
                         capture_output=True, text=True, env=env, cwd=ROOT, timeout=60)
    assert out.returncode == 0, out.stderr
    assert '"N": ' in out.stdout


def test_ensure_gui_app_reuses_the_running_app(qapp):
    assert glyph.ensure_gui_app() is qapp
