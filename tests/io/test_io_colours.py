"""Colour names are read without Qt (fdstudio.io.colours) and mean what QColor says."""

from __future__ import annotations

import pytest

from fdstudio.io.colours import NAMED_COLOURS, named_colour
from fdstudio.io.frame_style import parse_colour

QtGui = pytest.importorskip("PySide6.QtGui")


def qt_colour(text: str):
    c = QtGui.QColor(text)
    return c.getRgb() if c.isValid() else None


def test_the_table_is_qts_table():
    assert set(NAMED_COLOURS) == set(QtGui.QColor.colorNames()) - {"transparent"}
    for name in QtGui.QColor.colorNames():
        if name != "transparent":
            assert named_colour(name) == qt_colour(name), name


@pytest.mark.parametrize("text", [
    "steelblue", "SteelBlue", "steel blue", "stee lblue", "steel\tblue", "r e d",
    "steelblue\0junk", "grey", "darkgrey", "lightgoldenrodyellow",
    "rebeccapurple", "steelblu", "steel-blue", "steel\nblue", "steel\u00a0blue", "r\u00e9d",
    "", " ", "\0red", "red" + " " * 300, "a" * 300, "rgb(1,2,3)", "\u0130ndigo",
])
def test_a_name_is_matched_as_qcolor_matches_it(text):
    assert named_colour(text) == qt_colour(text)


def test_parse_colour_reads_names_as_before():
    assert parse_colour("  Steel Blue ") == (70, 130, 180, 255)
    assert parse_colour("transparent") is None
    with pytest.raises(ValueError, match="unknown colour 'rebeccapurple'"):
        parse_colour("rebeccapurple")
