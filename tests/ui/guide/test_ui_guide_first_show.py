"""The guide's figures are drawn at the window's width on its first show (they were all
120 px wide until the window was resized), and the window fits a 1024×700 screen."""

from __future__ import annotations

from PySide6.QtGui import QImageReader

from fdstudio.resources import guide_path
from fdstudio.ui.guide import GuideWindow


def test_figures_are_full_width_on_first_show(qtbot):
    w = GuideWindow()
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    qtbot.wait(10)
    room = w.browser.viewport().width() - GuideWindow.MARGIN
    folder = guide_path().parent
    widths = w.image_widths()
    assert len(widths) >= 5
    for name, width in widths.items():
        natural = QImageReader(str(folder / name)).size().width()
        assert width == min(natural, room), (name, width, natural, room)
    assert max(widths.values()) > 400  # a screenshot, not a thumbnail
    assert w.browser.horizontalScrollBar().maximum() == 0


def test_the_guide_opens_within_the_screen(qtbot):
    w = GuideWindow()
    qtbot.addWidget(w)
    free = w.screen().availableGeometry().size()
    size = w.opening_size()
    assert size.width() <= max(free.width(), 400) and size.height() <= max(free.height(), 300)
    assert size.width() <= 900 and size.height() <= 800
    assert w.size() == size
