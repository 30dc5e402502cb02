"""A long status message is drawn elided left of the labels, never cut under them."""

from __future__ import annotations

import numpy as np
from PySide6.QtGui import QColor, QImage

from fdstudio import core
from fdstudio.model import Document
from fdstudio.ui.status_bar import StatusBar


def _bar(qtbot, width=700):
    doc = Document(core.preset("circle"), core.preset("heart"))
    bar = StatusBar(doc)
    qtbot.addWidget(bar)
    bar.show_keys("curve editor")
    bar.show_cursor(0.8037, 0.4979)
    bar.resize(width, 24)
    bar.show()
    qtbot.waitExposed(bar)
    return bar


def _ink_columns(bar) -> np.ndarray:
    """Columns (x) where the message's text colour is drawn."""
    img = bar.grab().toImage().convertToFormat(QImage.Format.Format_RGB32)
    ptr = img.constBits()
    a = np.frombuffer(ptr, np.uint8).reshape(img.height(), img.bytesPerLine() // 4, 4)
    bg = QColor(bar.palette().window().color())
    diff = np.abs(a[..., :3].astype(int) - [bg.blue(), bg.green(), bg.red()]).sum(axis=2)
    scale = img.width() / bar.width()
    return np.nonzero((diff > 120).any(axis=0))[0] / scale


def test_long_message_is_elided_before_the_labels(qtbot):
    bar = _bar(qtbot)
    text = ("Contour 2 of 3 (a hole, 107 vertices): the vertex tools act on it — Tab for "
            "the next")
    bar.show_hover(text)
    qtbot.wait(20)
    assert bar.currentMessage() == text  # the sentence itself is whole
    shown = bar.shown_message()
    assert shown.endswith("…") and text.startswith(shown[:-1])
    room = bar.message_rect()
    first_label = min(w.x() for w in (bar.keys_label, bar.shape_label, bar.cursor_label))
    assert room.right() < first_label
    assert bar.fontMetrics().horizontalAdvance(shown) <= room.width()
    # on screen: nothing of the message is painted between its room and the first label
    ink = _ink_columns(bar)
    gap = ink[(ink > room.right() + 1) & (ink < first_label - 3)]
    assert gap.size == 0


def test_short_message_is_drawn_whole(qtbot):
    bar = _bar(qtbot, width=1400)
    bar.show_hover("Ctrl+0 fits the view")
    assert bar.shown_message() == "Ctrl+0 fits the view"
    bar.show_hover("")
    assert bar.shown_message() == ""
