"""At 1024 × 700 the c(k) tab shows all four fields of the inspector without scrolling
(one a row, only |c| was in view)."""

from __future__ import annotations

from PySide6.QtCore import QPoint, QRect


def test_all_four_fields_in_view_at_1024_by_700(qtbot, main_window):
    w = main_window
    w.resize(1024, 700)
    qtbot.wait(30)
    sp = w.spectrum
    sp.show_tab("coefficient")
    qtbot.wait(10)
    area = sp.tabs.currentWidget()
    view = area.viewport()
    room = QRect(QPoint(0, 0), view.size())
    for name, field in sp.inspector.fields.items():
        r = QRect(field.mapTo(view, QPoint(0, 0)), field.size())
        assert room.contains(r), (name, r, room)
    assert sp.plots.amp_vb.sceneBoundingRect().height() >= 120  # and the stems stay tall
