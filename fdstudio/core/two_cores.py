"""Array work split in two halves, the second on a worker thread, where there are two cores.

shapely releases Python's lock while GEOS runs (its vectorised functions), so two halves
of an array of geometries are measured side by side: the regions of a sequence's frames
and the areas of their symmetric differences (:func:`fdstudio.core.pacing.visual_steps`,
what ``auto`` scores evenness by) take about half the time on two free cores. Each item
is computed by the same call as before, so the results are the same bit for bit; one
core, or a short array, runs on the calling thread alone.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

__all__ = ["MIN_SPLIT", "halves"]

T = TypeVar("T")

#: Shorter arrays are not split (handing half to the thread costs ~0.1 ms).
MIN_SPLIT = 8

_pool: ThreadPoolExecutor | None = None
_lock = threading.Lock()


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not on Linux
        return os.cpu_count() or 1


def _worker() -> ThreadPoolExecutor | None:
    global _pool
    if _cores() < 2:
        return None
    with _lock:
        if _pool is None:
            _pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="fdstudio-geos")
        return _pool


def halves(fn: Callable[[int, int], T], n: int, least: int = MIN_SPLIT) -> list[T]:
    """``[fn(0, h), fn(h, n)]`` with the second half on the worker thread (h = n // 2),
    or ``[fn(0, n)]`` where ``n`` < ``least`` or there is one core. ``fn(a, b)`` must
    compute items a … b − 1 of something made item by item, and may run on either
    thread (a call from the worker thread runs whole, on it)."""
    pool = _worker() if n >= max(least, 2) else None
    if pool is None or threading.current_thread().name.startswith("fdstudio-geos"):
        return [fn(0, n)]
    h = n // 2
    try:
        second = pool.submit(fn, h, n)
    except RuntimeError:  # the interpreter is exiting (a worker still at work): one thread
        return [fn(0, n)]
    try:
        first = fn(0, h)
    finally:
        rest = second.result()
    return [first, rest]
