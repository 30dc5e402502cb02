"""The filter preview reads on the outline it lies on: dashed in the palette's text colour,
far from the shape's hue, on a light and on a dark palette."""

from __future__ import annotations

import pyqtgraph as pg
import pytest
from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication

from fdstudio import core
from fdstudio.model import Document
from fdstudio.ui.theme import ACCENT_COLOR, shape_color


def _distance(a: QColor, b: QColor) -> float:
    return sum(abs(x - y) for x, y in zip(a.getRgb()[:3], b.getRgb()[:3], strict=True))


@pytest.fixture(params=["light", "dark"])
def palette(request, qapp):
    before = QApplication.palette()
    pal = QPalette(before)
    if request.param == "dark":
        for role, colour in ((QPalette.ColorRole.Window, "#323232"),
                             (QPalette.ColorRole.Base, "#2b2b2b"),
                             (QPalette.ColorRole.Text, "#eeeeee"),
                             (QPalette.ColorRole.WindowText, "#eeeeee")):
            pal.setColor(role, QColor(colour))
    QApplication.setPalette(pal)
    yield request.param
    QApplication.setPalette(before)


def test_preview_is_dashed_in_the_text_colour(qtbot, palette):
    from fdstudio.ui.overlays.teaching import TeachingOverlay

    doc = Document(core.preset("fig1e@128"), core.preset("heart"))
    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    ov = TeachingOverlay(doc, plot.getPlotItem())
    doc.set_filter_preview(("nu", 3))
    assert ov.preview.isVisible()
    pen = ov.preview.opts["pen"]
    colour = pen.color()
    text = QApplication.palette().color(QPalette.ColorRole.Text)
    assert colour.rgb() == text.rgb()
    for hue in (shape_color("start"), shape_color("end"), ACCENT_COLOR):
        assert _distance(colour, hue) > 200  # far from both shapes' hues and the accent
    base = QApplication.palette().color(QPalette.ColorRole.Base)
    assert _distance(colour, base) > 400  # and from the background
    assert pen.style() == pg.QtCore.Qt.PenStyle.DashLine
