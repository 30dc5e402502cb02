"""Fixtures of the main window's tests: the window, and what "fits a 1024×700 screen" means."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QRect, QSize
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractSpinBox,
    QComboBox,
    QGraphicsView,
    QLabel,
    QLineEdit,
    QWidget,
)

from fdstudio.ui.main_window import FRAME_MARGIN

SMALL = QSize(1024, 700)


@pytest.fixture
def window(main_window):
    """The shown main window of tests/conftest.py; a module here may build its own instead."""
    return main_window


def _fits_small_screen(hint: QSize) -> bool:
    """Whether a window of minimum size ``hint``, with the window manager's title bar and
    borders around it, fits a 1024×700 screen (at most 1008×660 inside the frame)."""
    framed = hint + FRAME_MARGIN
    return framed.width() <= SMALL.width() and framed.height() <= SMALL.height()


def _readable_at_minimum(window, qtbot) -> None:
    """At its minimum size the window shows every plot at least 120 px tall, and no two
    widgets overlap."""
    window.resize(window.minimumSizeHint())
    qtbot.wait(20)
    assert window.size() == window.minimumSizeHint()
    assert window.spectrum.plots.amp_vb.sceneBoundingRect().height() >= 120
    assert window.timeline.plots.view.height() >= 120
    assert window.curve_editor.height() >= 120
    assert _overlaps(window) == []


def _visible_rect(w: QWidget, top: QWidget) -> QRect:
    """``w``'s rectangle in ``top``'s coordinates, clipped by every ancestor (a widget
    scrolled out of a scroll area's viewport is not seen)."""
    rect = QRect(w.mapTo(top, w.rect().topLeft()), w.size())
    p = w.parentWidget()
    while p is not None and p is not top:
        rect = rect.intersected(QRect(p.mapTo(top, p.rect().topLeft()), p.size()))
        p = p.parentWidget()
    return rect


_LEAVES = (QAbstractButton, QComboBox, QAbstractSpinBox, QLabel, QLineEdit, QGraphicsView)


def _overlaps(window) -> list[tuple[str, str]]:
    leaves = [w for w in window.findChildren(QWidget)
              if isinstance(w, _LEAVES) and w.isVisible() and w.window() is window]
    rects = []
    for w in leaves:
        r = _visible_rect(w, window)
        if r.width() > 0 and r.height() > 0:
            rects.append((w, r))
    bad = []
    for i, (a, ra) in enumerate(rects):
        for b, rb in rects[i + 1:]:
            if a.isAncestorOf(b) or b.isAncestorOf(a):
                continue  # a spin box and its line edit
            inter = ra.intersected(rb)
            if inter.width() > 1 and inter.height() > 1:
                bad.append((_name(a), _name(b)))
    return bad


def _name(w: QWidget) -> str:
    text = getattr(w, "text", lambda: "")()
    return f"{type(w).__name__}({text!r})" if text else type(w).__name__


@pytest.fixture
def fits_small_screen():
    """``fits_small_screen(hint)``: whether a window of minimum size ``hint`` and its frame
    fit a 1024×700 screen."""
    return _fits_small_screen


@pytest.fixture
def overlaps():
    """``overlaps(window)``: the pairs of visible widgets of ``window`` that overlap."""
    return _overlaps


@pytest.fixture
def readable_at_minimum():
    """``readable_at_minimum(window, qtbot)``: asserts that at its minimum size the window
    shows every plot at least 120 px tall and no two widgets overlap."""
    return _readable_at_minimum
