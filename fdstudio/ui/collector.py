"""Python's cycle collector, run from the event loop instead of inside a Qt call.

CPython collects cycles whenever enough objects were allocated — at any allocation,
including one PySide makes while Qt holds a signal-slot lock (``QObject::disconnect``
looks up a Python override). If that collection destroys a QObject whose lock is the
same one (Qt shares a pool of mutexes between objects), ``~QObject`` waits forever on a
lock its own thread holds: the window freezes. This was seen here: a ``pytest tests/ui``
run hung in ``TeachingOverlay.__init__`` → ``PlotItem.addItem`` → ``disconnect`` →
``gc_collect_main`` → ``~QObject`` → ``QBasicMutex::lockInternal``.

So the studio switches automatic collection off and collects from a timer of the event
loop (:class:`GarbageCollector`), where no Qt lock is held, with the interpreter's own
thresholds — the recipe calibre and other PyQt/PySide applications use. The test suite
does the same between tests (``tests/conftest.py``).
"""

from __future__ import annotations

import gc

from PySide6.QtCore import QObject, QTimer

__all__ = ["GarbageCollector", "collect_if_due"]

#: how often the event loop checks whether a collection is due
INTERVAL_MS = 500


def collect_if_due(threshold: tuple[int, ...]) -> int:
    """Collect the generations whose allocation counts passed ``threshold`` (as
    :func:`gc.get_threshold` gives them), youngest first, as CPython would have; returns
    the number of objects found unreachable."""
    found = 0
    counts = gc.get_count()
    if counts[0] > threshold[0]:
        generation = 0
        if counts[1] > threshold[1]:
            generation = 2 if counts[2] > threshold[2] else 1
        found = gc.collect(generation)
    return found


class GarbageCollector(QObject):
    """Automatic collection off; the event loop collects when it is due."""

    def __init__(self, parent: QObject | None = None, interval_ms: int = INTERVAL_MS) -> None:
        super().__init__(parent)
        self.threshold = gc.get_threshold()
        gc.disable()
        self._timer = QTimer(self)
        self._timer.timeout.connect(self.check)
        self._timer.start(interval_ms)

    def check(self) -> int:
        """Collect now if it is due (the timer calls this)."""
        return collect_if_due(self.threshold)

    def stop(self) -> None:
        """Automatic collection on again, as the interpreter has it (the timer stopped)."""
        self._timer.stop()
        gc.enable()
