"""Would other vertex counts bring the 50-contour HFS within 3× the floor? (issue 12)

An experiment, not a benchmark of the product (not run by ``make bench``): the case of
bench_compound's HFS rows, with each contour's N as docs/math.md §14 splits it (``split``, 45
distinct N, many with large prime factors), rounded to the nearest 5-smooth size
(``smooth``, 16 distinct N: a change of §14 this project has not made), or every
contour at 200 (``equal``, one N, one FFT group), each timed against the memory floor
in both page regimes of benchmarks/_pages.py::

    python benchmarks/explore_hfs_sizes.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

import _pages  # noqa: E402
import bench_compound as bc  # noqa: E402

from fdstudio.core import compound, keyframes  # noqa: E402

SIZES = ("split", "smooth", "equal")


def _smooth(n: int) -> bool:
    for p in (2, 3, 5):
        while n % p == 0:
            n //= p
    return n == 1


def case(sizes: str) -> dict:
    """Time the compound HFS and the floor with contour sizes ``sizes``."""
    if sizes == "smooth":
        table = np.array([n for n in range(16, 5000) if _smooth(n)])
        split = compound.budget

        def rounded(weights, total, minimum=compound.MIN_CONTOUR_POINTS):
            ns = split(weights, total, minimum)
            return table[np.abs(table[None, :] - ns[:, None]).argmin(axis=1)]

        keyframes.budget = rounded  # match_chain's own name for it
    a = compound.Shape(bc.blobs(50, 200, 4), [False] * 50)
    b = compound.Shape(bc.blobs(50, 200, 5), [False] * 50)
    m = compound.match_shapes(a, b, None if sizes == "equal" else 10_000)
    total = int(m.offsets[-1])

    def ours():
        return compound.interpolate_matched(m, 200, "hfs", law="linear", ratio=3.0).frames

    def floor():
        x = np.empty((201, total), dtype=complex)
        x.fill(1.0)
        return x

    t_ours, t_floor = bc.timed(ours, floor, repeats=bc._reps(31))
    return {"ours": t_ours, "floor": t_floor, "distinct": len(set(np.diff(m.offsets).tolist())),
            "total": total}


if __name__ == "__main__":
    if not _pages.serve(case):
        print("sizes | distinct N | pages | ours | floor | ratio")
        for sizes in SIZES:
            for regime in _pages.REGIMES:
                got = _pages.measure(__file__, sizes, regime)
                if got is None:
                    raise SystemExit("needs glibc's malloc to fix the page regime")
                print(f"{sizes} | {got['distinct']} | {regime} | {got['ours'] * 1e3:.2f} ms | "
                      f"{got['floor'] * 1e3:.2f} ms | {got['ours'] / got['floor']:.2f}x")
