"""Crossings of whole-shape frames put together from per-pair candidates, each part once.

Compound ``auto`` (:mod:`fdstudio.core.auto_pairs`) scores many assignments — a candidate
per contour pair — that differ in one pair at a time, while the frames and fine path of a
pair's candidate never change. A proper crossing is within one contour or between two
(:func:`fdstudio.core.quality.crossing_rows`), so the crossings of an assignment are put
together from its parts: each contour's own crossings (per pair and candidate) and each
two contours' crossings (per two pairs and their candidates), every part found as
:func:`~fdstudio.core.quality.crossing_rows` finds it — GEOS (shapely) clears the frames
where a ring is simple and two rings do not meet, the exact sweep counts the rest — and
kept, so a part shared by many assignments is computed once. The rows and counts are the
whole-shape sweep's exactly (``tests/core/test_auto_cross.py``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import shapely

from .quality import _counts, between_counts
from .two_cores import halves

#: Rows of a fine path checked at a time while a bound may stop the check.
_BLOCK = 16

__all__ = ["PartCrossings", "block_order"]

#: A part's frames: ``part(grid, j, i)`` is pair j's columns under its candidate i on
#: ``grid`` ("fine": the fine path; "frames": the frames shown).
Part = Callable[[str, int, int], np.ndarray]


class PartCrossings:
    """Crossings of assignments, part by part, each part computed once, block by block.

    Parameters
    ----------
    offsets : the layout (C + 1 ints), every contour at least three vertices.
    exempt : the contour pairs whose crossings :meth:`rows` leaves out (they meet in a
        key, :func:`fdstudio.core.auto_score.meeting_pairs`).
    part : ``part(grid, j, i)``, pair j's columns (F, N_j) under candidate i on ``grid``;
        the same array every call for one (grid, j, i).
    """

    def __init__(self, offsets, exempt: Sequence[tuple[int, int]], part: Part) -> None:
        self.o = np.asarray(offsets, dtype=np.int64)
        if self.o.size < 3 or np.diff(self.o).min() < 3:
            raise ValueError("PartCrossings needs two contours or more, of three vertices "
                             "or more each")
        self.exempt = frozenset((min(a, b), max(a, b)) for a, b in exempt)
        self.part = part
        # per (what, grid, rows' first, pair, candidate …), for one block of rows: the
        # part's rings, boxes, GEOS's flags, own crossings and crossings between two
        self._kept: dict[tuple, Any] = {}

    def _keep(self, key: tuple, make: Callable[[], Any]) -> Any:
        """What ``make()`` gives, made once per ``key``."""
        out = self._kept.get(key)
        if out is None:
            out = self._kept[key] = make()
        return out

    def _z(self, grid: str, a: int, j: int, i: int) -> np.ndarray:
        z = self.part(grid, j, i)
        return z if grid == "frames" else z[a:a + _BLOCK]

    def _ring(self, grid: str, a: int, j: int, i: int) -> np.ndarray:
        def make() -> np.ndarray:
            z = self._z(grid, a, j, i)
            return shapely.linearrings(np.stack((z.real, z.imag), axis=-1))
        return self._keep(("ring", grid, a, j, i), make)

    def _box(self, grid: str, a: int, j: int, i: int) -> np.ndarray:
        """Each row's bounding box of the part, (4, F): x0, x1, y0, y1."""
        def make() -> np.ndarray:
            z = self._z(grid, a, j, i)
            return np.stack((z.real.min(axis=1), z.real.max(axis=1),
                             z.imag.min(axis=1), z.imag.max(axis=1)))
        return self._keep(("box", grid, a, j, i), make)

    def _simple(self, grid: str, a: int, j: int, i: int) -> np.ndarray:
        """Per row of a block, whether GEOS finds the part's ring simple."""
        return self._keep(("simple", grid, a, j, i),
                          lambda: shapely.is_simple(self._ring(grid, a, j, i)))

    def _meet(self, grid: str, a: int, j: int, ij: int, k: int, ik: int) -> np.ndarray:
        """Per row of a block, whether GEOS finds two parts' rings meet (rings whose
        boxes do not meet do not meet: GEOS is not asked)."""
        def make() -> np.ndarray:
            bj, bk = self._box(grid, a, j, ij), self._box(grid, a, k, ik)
            out = (bj[0] <= bk[1]) & (bk[0] <= bj[1]) & (bj[2] <= bk[3]) & (bk[2] <= bj[3])
            if out.any():
                out[out] = shapely.intersects(self._ring(grid, a, j, ij)[out],
                                              self._ring(grid, a, k, ik)[out])
            return out
        return self._keep(("meet", grid, a, j, ij, k, ik), make)

    def own(self, grid: str, a: int, j: int, i: int) -> np.ndarray:
        """Contour j's crossings with itself under candidate i, per row of the block
        starting at row ``a``: swept where GEOS finds its ring not simple."""
        def make() -> np.ndarray:
            z = self._z(grid, a, j, i)
            out = np.zeros(z.shape[0], dtype=np.int64)
            rows = np.flatnonzero(~self._simple(grid, a, j, i))
            if rows.size:
                out[rows] = _counts(z[rows], None, False)
            return out
        return self._keep(("own", grid, a, j, i), make)

    def between(self, grid: str, a: int, j: int, ij: int, k: int, ik: int,
                need: np.ndarray | None = None) -> np.ndarray:
        """Crossings between contours j < k under candidates ij, ik, per row of a block,
        on the rows ``need`` (None: every row; the others may read 0): swept, when first
        needed, where GEOS finds their rings meet and neither crosses itself (elsewhere
        0: such a row crosses whatever they do, and :meth:`rows` asks no more)."""
        oj, ok = self.own(grid, a, j, ij), self.own(grid, a, k, ik)
        # the counts so far, and the rows still to sweep
        out, todo = self._keep(("between", grid, a, j, ij, k, ik), lambda: (
            np.zeros(oj.size, dtype=np.int64),
            self._meet(grid, a, j, ij, k, ik) & (oj == 0) & (ok == 0)))
        rows = np.flatnonzero(todo if need is None else todo & need)
        if rows.size:
            zj, zk = self._z(grid, a, j, ij), self._z(grid, a, k, ik)
            out[rows] = between_counts(np.concatenate((zj[rows], zk[rows]), axis=1),
                                       zj.shape[1])
            todo[rows] = False
        return out

    def rows(self, assign: Sequence[int], limit: int | None = None
             ) -> tuple[np.ndarray, bool]:
        """Whether each point of the fine path of ``assign`` crosses — within a contour,
        or between two contours not exempt — and whether at most ``limit`` in-between
        points do (None: no limit). Blocks of rows are checked from the middle out
        (:func:`fdstudio.core.auto_score.bounded_rows`' order), two at a time on two
        cores (:func:`fdstudio.core.two_cores.halves`), and the check stops past the
        limit (the rows not checked then read False)."""
        n = self.part("fine", 0, assign[0]).shape[0]
        for j, i in enumerate(assign):  # each part made once, before the threads ask
            self.part("fine", j, i)
        out = np.zeros(n, dtype=bool)
        c = len(assign)
        pairs = [(j, k) for j in range(c) for k in range(j + 1, c) if (j, k) not in self.exempt]
        order = block_order(n)
        for t in range(0, len(order), 2):
            two = order[t:t + 2]

            def blocks(a: int, b: int, two: list[int] = two) -> list[np.ndarray]:
                return [self._block(x, assign, pairs) for x in two[a:b]]

            done = halves(blocks, len(two), least=2)
            for x, block in zip(two, [blk for part in done for blk in part], strict=True):
                out[x:x + _BLOCK] = block
            if limit is not None and np.count_nonzero(out[1:-1]) > limit:
                return out, False
        return out, True

    def _block(self, a: int, assign: Sequence[int], pairs: list[tuple[int, int]]
               ) -> np.ndarray:
        """The crossing rows of the block of the fine path starting at row ``a``."""
        block = self.own("fine", a, 0, assign[0]) > 0
        for j, i in enumerate(assign[1:], start=1):
            block |= self.own("fine", a, j, i) > 0
        # the pairs met before first: a row already crossing needs no more sweeps
        known = [("between", "fine", a, j, assign[j], k, assign[k]) in self._kept
                 for j, k in pairs]
        for _, (j, k) in sorted(zip(known, pairs, strict=True), key=lambda t: not t[0]):
            block |= self.between("fine", a, j, assign[j], k, assign[k], ~block) > 0
        return block

    def counts(self, assign: Sequence[int], frames: np.ndarray) -> np.ndarray:
        """:func:`fdstudio.core.quality.crossing_counts` of ``frames``, the whole-shape
        frames of ``assign`` (within and between all contours), exactly: the frames where
        GEOS finds some part's ring not simple or some two parts' rings meet are swept
        whole, as ``crossing_counts`` sweeps them, the flags taken from the parts."""
        flag = ~self._simple("frames", 0, 0, assign[0])
        for j, i in enumerate(assign[1:], start=1):
            flag |= ~self._simple("frames", 0, j, i)
        c = len(assign)
        for j in range(c):
            for k in range(j + 1, c):
                flag |= self._meet("frames", 0, j, assign[j], k, assign[k])
        per = np.zeros(flag.size, dtype=np.int64)
        rows = np.flatnonzero(flag)
        if rows.size:
            per[rows] = _counts(np.asarray(frames)[rows], self.o, False)
        return per


def block_order(n: int) -> list[int]:
    """The first rows of the blocks of ``n`` rows, the middle first: where a path most
    often folds (and a bounded check can stop soonest)."""
    return sorted(range(0, n, _BLOCK), key=lambda a: (abs(2 * a + _BLOCK - n), a))
