"""Opening a document shows its own D at once (never the previous document's)."""

from __future__ import annotations

from fdstudio import core
from fdstudio.ui.main_window import MainWindow


def test_distance_is_current_right_after_load(qtbot):
    w = MainWindow()
    qtbot.addWidget(w)
    state = w.document.state()
    state = state.with_pair(start=core.preset("circle"), end=core.preset("circle") * 2)
    w.document.load_state(state)
    expected = f"D {w.document.distance_between_shapes():.4g}"
    assert w.status.distance_label.text() == expected  # no event loop turn needed
