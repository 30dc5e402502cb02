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
