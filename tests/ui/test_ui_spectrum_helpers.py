"""Helpers for the spectrum pane tests: real mouse gestures at data coordinates (no tests here)."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication


def to_viewport(view, vb, x: float, y: float) -> QPoint:
    """Viewport pixel of the data point (x, y) of ViewBox ``vb`` shown in GraphicsView ``view``."""
    return view.mapFromScene(vb.mapViewToScene(QPointF(x, y)))


def to_data(view, vb, p: QPoint) -> tuple[float, float]:
    """Data coordinates under viewport pixel ``p`` (what the drag really moved to)."""
    d = vb.mapSceneToView(view.mapToScene(p))
    return d.x(), d.y()


def settle() -> None:
    for _ in range(3):
        QApplication.processEvents()


def drag(view, start: QPoint, end: QPoint, steps: int = 6, before_release=None) -> None:
    """Press at ``start``, move in steps to ``end``, release (left button)."""
    vp = view.viewport()
    QTest.mouseMove(vp, start)
    settle()
    QTest.mousePress(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for i in range(1, steps + 1):
        t = i / steps
        p = QPoint(round(start.x() + t * (end.x() - start.x())),
                   round(start.y() + t * (end.y() - start.y())))
        QTest.mouseMove(vp, p)
        settle()
    if before_release is not None:
        before_release()
        settle()
    QTest.mouseRelease(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
    settle()


def click(view, p: QPoint) -> None:
    vp = view.viewport()
    QTest.mouseMove(vp, p)
    QTest.mouseClick(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, p)
    settle()


def others_unchanged(c_before: np.ndarray, c_after: np.ndarray, k: int, tol: float = 1e-12):
    mask = np.ones(c_before.size, dtype=bool)
    mask[k] = False
    return float(np.abs(c_after[mask] - c_before[mask]).max()) <= tol
