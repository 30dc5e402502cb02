"""The main window: wires the three panes to one Document and does nothing else."""

from __future__ import annotations

import importlib

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QMainWindow, QSplitter, QWidget

from fdstudio.model import Document

__all__ = ["MainWindow"]


def _optional(module: str, name: str):
    """A pane class if its module exists yet (panes land in separate issues)."""
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError):
        return None


class _Placeholder(QLabel):
    def __init__(self, document: Document, title: str) -> None:
        super().__init__(title)
        self.document = document
        self.setAlignment(Qt.AlignmentFlag.AlignCenter)

    def menu_actions(self):
        return []


class MainWindow(QMainWindow):
    """Curve editor | spectrum editor over the timeline, sharing one Document."""

    def __init__(self, document: Document | None = None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document or Document(parent=self)
        doc = self.document
        curve_cls = _optional("fdstudio.ui.curve_editor", "CurveEditor")
        spectrum_cls = _optional("fdstudio.ui.spectrum", "SpectrumEditor")
        timeline_cls = _optional("fdstudio.ui.timeline", "TimelinePane")
        self.curve_editor = curve_cls(doc) if curve_cls else _Placeholder(doc, "Curve editor")
        self.spectrum = spectrum_cls(doc) if spectrum_cls else _Placeholder(doc, "Spectrum")
        self.timeline = timeline_cls(doc) if timeline_cls else _Placeholder(doc, "Timeline")

        top = QSplitter(Qt.Orientation.Horizontal)
        top.addWidget(self.curve_editor)
        top.addWidget(self.spectrum)
        top.setSizes([640, 520])
        outer = QSplitter(Qt.Orientation.Vertical)
        outer.addWidget(top)
        outer.addWidget(self.timeline)
        outer.setSizes([560, 300])
        self.setCentralWidget(outer)
        self.resize(1280, 900)
        self.setWindowTitle("FD Studio")
