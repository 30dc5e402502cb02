"""Holes riding with their outer on the quality benchmark's compound pairs (issue 25
item 3): how many pairs are crossing-free along the whole path (the judge's 8·Q grid,
within and between contours, benchmarks/quality_judge.py) with linear page vs linear
relative, and with ``choose_matched`` choosing on the page only (as before) vs trying
riding holes where the page-fixed choice crosses.

    PYTHONPATH=. python benchmarks/quality_holes.py [node_modules]

``node_modules`` defaults to :func:`bench_quality.install`'s (npm ci on first use).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import quality_judge
import quality_table
from quality_fd import fine_settings

from fdstudio import core
from fdstudio.core import matched as M
from fdstudio.core.compound import interpolate_matched, match_shapes
from fdstudio.core.relative_holes import riding

Q, K = 20, quality_judge.FINE


def fine_of(m, settings):
    """The 8·Q path of per-pair settings (riding holes placed where they say so)."""
    return M.settings_frames(m, K * Q, [fine_settings(s, K) for s in settings])


def main(argv: list[str]) -> None:
    if argv:
        modules = Path(argv[0])
    else:
        import bench_quality
        modules = bench_quality.install()
    _, pairs, _ = quality_table.load_pairs(modules, 0, 40, 2026)
    res: dict[str, list[bool]] = {k: [] for k in ("linear page", "linear relative",
                                                  "auto page only", "auto")}
    times: dict[str, list[float]] = {"auto page only": [], "auto": []}
    rides = 0
    for p in pairs:
        sa = core.Shape(list(p.a.contours), list(p.a.holes))
        sb = core.Shape(list(p.b.contours), list(p.b.holes))
        m = match_shapes(sa, sb)
        o = m.offsets
        rides += riding(m)
        for key, h in (("linear page", "page"), ("linear relative", "relative")):
            z = interpolate_matched(m, Q, "linear", holes=h).frames
            f = interpolate_matched(m, K * Q, "linear", holes=h).frames
            res[key].append(quality_judge.judge(z, f, o).path_free)
        t0 = time.perf_counter()
        z, st, _, _ = M.choose_pairs(m.z0, m.zq, o, Q, reindex=False)
        times["auto page only"].append(time.perf_counter() - t0)
        res["auto page only"].append(quality_judge.judge(z, fine_of(m, st), o).path_free)
        t0 = time.perf_counter()
        cf, st, _ = M.choose_matched(m, Q)
        times["auto"].append(time.perf_counter() - t0)
        free = quality_judge.judge(cf.frames, fine_of(m, st), o).path_free
        res["auto"].append(free)
        if any("holes" in s for s in st):
            print(f"  riding holes chosen: {p.name} (crossing-free along the path: {free}; "
                  f"page only: {res['auto page only'][-1]})")
    print(f"{len(pairs)} compound pairs, {rides} with a hole that can ride")
    for key, v in res.items():
        print(f"{key:16s} crossing-free along the whole path: {sum(v)}/{len(v)}")
    for key, v in times.items():
        print(f"{key:16s} median {np.median(v):.3f} s, max {max(v):.3f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
