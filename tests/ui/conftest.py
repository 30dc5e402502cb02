"""Fixtures shared by the widget tests (tests/ui/*/): the event loop let run."""

from __future__ import annotations

import pytest


@pytest.fixture
def settle(qapp):
    """``settle()`` lets the queued events run (three rounds of ``processEvents``), so that
    what a pane draws in reply to a signal or a gesture is on screen."""
    def settle() -> None:
        for _ in range(3):
            qapp.processEvents()
    return settle


@pytest.fixture(autouse=True)
def _no_mouse_button_left_down(qapp):
    """After each test, every mouse button QTest still holds is released.

    QTest keeps the buttons it pressed across tests: ``test_right_button_cancels_a_drag``
    presses the right button to cancel a left drag and never releases it, so every later
    drag carried it (``test_releasing_the_scrubber_switches_at_once`` then failed in a
    whole run, never alone). The release goes to a widget never shown, so no pane sees
    it; a button that is not down is released as a no-op."""
    yield
    from PySide6.QtCore import Qt
    from PySide6.QtTest import QTest
    from PySide6.QtWidgets import QWidget

    sink = QWidget()
    for button in (Qt.MouseButton.LeftButton, Qt.MouseButton.RightButton,
                   Qt.MouseButton.MiddleButton):
        QTest.mouseRelease(sink, button)
    sink.deleteLater()
