"""What a pane draws of each frame, remembered while a scrub revisits frames.

The frames of an animation never change under a scrub; only which one is shown does. A
pane that turns a frame into something to draw (a thinned, closed polyline; a painter
path) can keep what it made per frame index in a :class:`FrameMemo`, cleared when the
frames (or whatever else it depends on, such as the view transform) change, and bounded
so a long sequence (thousands of frames) keeps only the latest few.
:class:`MemoPathCurve` is a ``PlotCurveItem`` whose painter path comes from such a memo:
a ghost of an onion skin revisited by a scrub is not turned into a ``QPainterPath``
again (``pyqtgraph.functions.arrayToQPath``, ~0.4 ms for a 500-contour ghost).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any, Generic, TypeVar

import pyqtgraph as pg

__all__ = ["FrameMemo", "MemoPathCurve"]

T = TypeVar("T")


class FrameMemo(Generic[T]):
    """At most ``most`` values by key, the least recently used forgotten first, all of
    them forgotten when :meth:`depends_on` is given something else than before.

    Parameters
    ----------
    most : how many values are kept.
    """

    def __init__(self, most: int) -> None:
        self.most = int(most)
        self._values: OrderedDict[Hashable, T] = OrderedDict()
        self._on: tuple[Any, ...] | None = None

    def depends_on(self, *what: Any) -> None:
        """Forget every value unless ``what`` is what it was (compared by identity for
        arrays and objects, by value for numbers and tuples of them)."""
        if not self.depends(*what):
            self._values.clear()
            self._on = what

    def clear(self) -> None:
        self._values.clear()
        self._on = None

    def get(self, key: Hashable, make: Callable[[], T]) -> T:
        """The value for ``key``, made by ``make()`` (and kept) when not known."""
        try:
            value = self._values[key]
        except KeyError:
            value = self._values[key] = make()
            while len(self._values) > self.most:
                self._values.popitem(last=False)
            return value
        self._values.move_to_end(key)
        return value

    def __len__(self) -> int:
        return len(self._values)

    def __contains__(self, key: Hashable) -> bool:
        return key in self._values

    def depends(self, *what: Any) -> bool:
        """Whether the values kept are for ``what`` (what :meth:`depends_on` was last
        given), without forgetting anything."""
        return self._on is not None and len(self._on) == len(what) and all(
            _same(a, b) for a, b in zip(self._on, what, strict=True))


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, (int, float, str, tuple)) and isinstance(b, type(a)):
        return bool(a == b)
    return a is b


class MemoPathCurve(pg.PlotCurveItem):
    """A ``PlotCurveItem`` whose painter path is taken from a :class:`FrameMemo`.

    Call :meth:`set_memo_key` with the memo and the key of the data before each
    ``setData`` (None: no memo, the path is made as pyqtgraph makes it); the data given
    for one key must always be the same.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._memo: FrameMemo | None = None
        self._memo_key: Hashable | None = None

    def set_memo_key(self, memo: FrameMemo | None, key: Hashable | None) -> None:
        self._memo, self._memo_key = memo, key

    def remember(self, memo: FrameMemo, key: Hashable, x, y) -> None:
        """Make and keep in ``memo`` the path of data (x, y) under ``key`` as this item's
        :meth:`generatePath` would (its options: connect, step mode), unless known."""
        memo.get(key, lambda: super(MemoPathCurve, self).generatePath(x, y))

    def generatePath(self, x, y):
        memo, key = self._memo, self._memo_key
        if memo is None or key is None:
            return super().generatePath(x, y)
        return memo.get(key, lambda: super(MemoPathCurve, self).generatePath(x, y))
