"""With a desktop's 10 pt font (GNOME's "Sans 10", where the review ran dark), an animation
of several keys in casting mode still fits a 1024×700 screen: the segment label, the mode
parameters and the law curve's column once made the window 1033 px wide."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QSize
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QApplication

from fdstudio.io.project import load_project
from fdstudio.model import SetSettingsCommand
from fdstudio.resources import resource_path

SMALL = QSize(1024, 700)


@pytest.fixture
def desktop_font(qapp):
    before = QApplication.font()
    QApplication.setFont(QFont("Sans", 10))
    yield
    QApplication.setFont(before)


@pytest.mark.parametrize("example", ["letters-S-U-N", "cycle-circle-star-heart",
                                     "compound-B-to-8"])
def test_several_keys_in_casting_fit_1024_with_a_10pt_font(desktop_font, qtbot, make_main_window,
                                                           example, fits_small_screen, overlaps,
                                                           readable_at_minimum):
    w = make_main_window(show=False)
    w.document.load_state(load_project(resource_path("examples") / f"{example}.fdstudio"))
    doc = w.document
    if not any(doc.segment(i).settings.mode == "cast" for i in range(doc.segment_count())):
        doc.undo_stack.push(SetSettingsCommand(doc, doc.settings.replace(mode="cast")))
    doc.set_current_key(next(i for i in range(doc.segment_count())
                             if doc.segment(i).settings.mode == "cast"))
    w.show()
    qtbot.waitExposed(w)
    c = w.timeline.controls
    if doc.key_count() > 2 or doc.loop:
        assert c.segment.isVisible() and c.segment.text().startswith("Key ")
    assert c.q1.isVisible() and c.phase_laws[0].isVisible()  # casting's three rows
    hint = w.minimumSizeHint()
    assert fits_small_screen(hint), hint  # the window and its frame: 1008×660 at most
    w.resize(SMALL)
    qtbot.wait(20)
    assert w.size() == SMALL
    assert overlaps(w) == []
    readable_at_minimum(w, qtbot)
