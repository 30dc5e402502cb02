"""The studio's cycle collector runs from the event loop (fdstudio/ui/collector.py)."""

from __future__ import annotations

import gc

from fdstudio.ui.collector import GarbageCollector, collect_if_due


class _Cycle:
    def __init__(self) -> None:
        self.me = self


def test_automatic_collection_is_off_and_the_event_loop_collects(qtbot):
    was = gc.isenabled()
    try:
        gc.enable()
        collector = GarbageCollector(interval_ms=10)
        assert not gc.isenabled()  # no collection inside a Qt call from now on
        gc.collect()
        for _ in range(collector.threshold[0] + 10):  # a generation-0 collection is due
            _Cycle()
        assert gc.get_count()[0] > collector.threshold[0]
        qtbot.waitUntil(lambda: gc.get_count()[0] < collector.threshold[0], timeout=2000)
    finally:
        if was:
            gc.enable()


def test_collect_if_due_follows_the_thresholds():
    gc.collect()
    assert collect_if_due((10**9, 10, 10)) == 0  # not due: nothing collected
    for _ in range(50):
        _Cycle()
    assert collect_if_due((10, 10, 10)) >= 50  # due: the 50 cycles are found
