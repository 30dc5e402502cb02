"""Small helpers for building the window's actions and its recent-files list."""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, QSettings, Signal
from PySide6.QtGui import QAction, QKeySequence

__all__ = ["readable", "make_action", "separator", "RecentFiles"]

Shortcut = str | QKeySequence | QKeySequence.StandardKey


def make_action(parent: QObject, text: str, slot: Callable[[], object] | None = None, *,
                shortcut: Shortcut | list[Shortcut] | None = None, tip: str = "",
                checkable: bool = False, checked: bool = False,
                enabled: bool = True) -> QAction:
    """A QAction with its tooltip doubling as status tip (UI.md: hover explains)."""
    a = QAction(text, parent)
    if shortcut is not None:
        keys = shortcut if isinstance(shortcut, list) else [shortcut]
        seqs: list[QKeySequence] = []
        for k in keys:
            if isinstance(k, QKeySequence.StandardKey):
                seqs.extend(QKeySequence.keyBindings(k))
            else:
                seqs.append(QKeySequence(k))
        unique: list[QKeySequence] = []
        for seq in seqs:
            if not seq.isEmpty() and seq not in unique:
                unique.append(seq)
        a.setShortcuts(unique)
    if tip:
        a.setToolTip(tip)
        a.setStatusTip(tip)
    a.setCheckable(checkable)
    if checkable:
        a.setChecked(checked)
    a.setEnabled(enabled)
    if slot is not None:
        a.triggered.connect(lambda _checked=False: slot())
    return a


def separator(parent: QObject) -> QAction:
    a = QAction(parent)
    a.setSeparator(True)
    return a


class RecentFiles(QObject):
    """The most recently opened or saved projects, kept in QSettings ("recent_files")."""

    changed = Signal()
    KEY = "recent_files"

    def __init__(self, settings: QSettings, limit: int = 8, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.settings = settings
        self.limit = limit

    def paths(self) -> list[str]:
        value: Any = self.settings.value(self.KEY, [])  # whatever was stored: a list, a str …
        if isinstance(value, str):  # QSettings returns a lone string for a 1-item list
            value = [value]
        return [str(p) for p in (value or []) if p]

    def _store(self, paths: list[str]) -> None:
        self.settings.setValue(self.KEY, paths[: self.limit])
        self.settings.sync()
        self.changed.emit()

    def add(self, path: str) -> None:
        path = os.path.abspath(path)
        self._store([path] + [p for p in self.paths() if p != path])

    def remove(self, path: str) -> None:
        path = os.path.abspath(path)
        self._store([p for p in self.paths() if p != path])

    def clear(self) -> None:
        self._store([])


def readable(text: str) -> str:
    """TeX-like notation from the core's labels made readable in a menu:
    ``e^{jπ/3}`` → ``e^(jπ/3)``, ``c_{q}`` → ``c_q``."""
    text = re.sub(r"\^\{([^{}]*)\}", r"^(\1)", text)
    return re.sub(r"_\{([^{}]*)\}", r"_\1", text)
