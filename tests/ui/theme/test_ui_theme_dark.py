"""Dark palettes: the marks drawn in neutral colours keep 3 : 1 against the background."""

from __future__ import annotations

import pytest
from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication

from fdstudio import core
from fdstudio.model import Document
from fdstudio.ui import theme


@pytest.fixture(params=[("#ffffff", "#efefef"), ("#2d2d2d", "#323232"), ("#1e1e1e", "#202020")])
def palette(request, qapp):
    before = QApplication.palette()
    pal = QPalette(before)
    base, window = request.param
    pal.setColor(QPalette.ColorRole.Base, QColor(base))
    pal.setColor(QPalette.ColorRole.Window, QColor(window))
    QApplication.setPalette(pal)
    yield QColor(base)
    QApplication.setPalette(before)


def test_current_frame_line_stands_out(qtbot, palette):
    from fdstudio.ui.timeline.plots import TimelinePlots

    assert theme.contrast(theme.current_color(), palette) >= 3.0
    plots = TimelinePlots(Document(core.preset("circle"), core.preset("heart")))
    qtbot.addWidget(plots)
    for line in plots.lines:
        assert theme.contrast(line.pen.color(), palette) >= 3.0


def test_the_old_grey_was_too_dim_on_dark():
    assert theme.contrast(theme.CURRENT_COLOR, QColor("#2d2d2d")) < 3.0


def test_contact_sheet_current_outline_stands_out(qtbot, palette):
    from fdstudio.ui.timeline.contact_sheet import ContactSheet

    sheet = ContactSheet(Document(core.preset("circle"), core.preset("heart")))
    qtbot.addWidget(sheet)
    pal = QPalette(sheet.canvas.palette())
    pal.setColor(QPalette.ColorRole.Highlight, QColor("#15539e"))  # Adwaita dark's
    sheet.canvas.setPalette(pal)
    assert theme.contrast(sheet.canvas.current_frame_color(), palette) >= 3.0
    assert theme.contrast(theme.readable(QColor("#15539e"), palette), palette) >= 3.0
