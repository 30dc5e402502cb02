"""Area-true in-betweens on the quality benchmark's single icon pairs (docs/math.md §22).

Run on its own (not a ``bench_*`` module: ``make bench`` does not run it)::

    python benchmarks/area_ramp_table.py [--npz PAIRS.npz] [--pairs 60] [--vary-nu]

For each single-outline pair of benchmarks/bench_quality.py (the same icons, seed and
matching: :func:`fdstudio.core.match_pair`, N = 256), Q = 20: ``auto.choose``'s chosen
settings, their frames as they are (``area="path"``) and with ``area="ramp"``
(``interpolate`` with the chosen settings plus ``area="ramp"``), both judged by the
benchmark's judge (benchmarks/quality_judge.py): the area deviation from the linear ramp
(p95 and median over pairs), the evenness (largest step over the mean step, that is
Q × the largest step's share) and the crossing frames. ``--npz`` reads pairs already
matched (keys ``s{i}_a``, ``s{i}_b``); without it the icons are installed and read as
bench_quality.py does (npm, about a minute).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for _p in (ROOT, HERE):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

import quality_judge as judge  # noqa: E402

from fdstudio import core  # noqa: E402
from fdstudio.core.auto import choose  # noqa: E402

Q = 20


def pairs(npz: str | None, count: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """(name, a, b) of the first ``count`` single pairs, matched at N = 256."""
    if npz is not None:
        with np.load(npz) as d:
            names = [str(n) for n in d["names"]]
            return [(names[i], d[f"s{i}_a"], d[f"s{i}_b"]) for i in range(min(count,
                                                                              len(names)))]
    import bench_quality
    import quality_table

    single, _, _ = quality_table.load_pairs(bench_quality.install(), count, 0,
                                            bench_quality.SEED)
    out = []
    for p in single:
        a, b = core.match_pair(p.a.contours[0], p.b.contours[0], n=256)
        out.append((p.name, a, b))
    return out


def judged(z: np.ndarray) -> tuple[float, float, int]:
    """(area deviation, evenness, crossing frames) of frames ``z`` by the benchmark's judge."""
    r = judge.regions(z)
    within, between, _ = judge.crossings(z)
    return (judge.area_deviation(r), judge.evenness(judge.steps(r)),
            int(np.count_nonzero((within + between)[1:-1])))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--npz", help="pairs already matched (s{i}_a, s{i}_b, names)")
    ap.add_argument("--pairs", type=int, default=60)
    ap.add_argument("--vary-nu", action="store_true", help="auto with vary_nu on")
    ns = ap.parse_args(argv)
    rows = []
    for name, a, b in pairs(ns.npz, ns.pairs):
        z, chosen, _ = choose(a, b, Q, vary_nu=ns.vary_nu)
        kw = dict(chosen)
        mode = kw.pop("mode")
        ramp = core.interpolate(a, b, Q, mode, area="ramp", **kw)
        before, after = judged(z), judged(ramp)
        rows.append(before + after)
        print(f"{name:55s} {mode:6s} area dev {before[0]:6.3f} -> {after[0]:6.3f}  "
              f"evenness {before[1]:5.2f} -> {after[1]:5.2f}  crossing frames "
              f"{before[2]} -> {after[2]}", flush=True)
    r = np.array(rows)
    for label, c in (("area path", 0), ("area ramp", 3)):
        print(f"{label}: area deviation p95 {np.percentile(r[:, c], 95):.1%}, median "
              f"{np.median(r[:, c]):.1%}; evenness median {np.median(r[:, c + 1]):.2f}, "
              f"<= 2 in {np.count_nonzero(r[:, c + 1] <= 2)}/{len(r)}; crossing frames "
              f"{int(r[:, c + 2].sum())} in {np.count_nonzero(r[:, c + 2])} pairs")
    d = r[:, 4] - r[:, 1]
    print(f"evenness change per pair (ramp - path): median {np.median(d):+.3f}, "
          f"min {d.min():+.3f}, max {d.max():+.3f}")
    same = bool(np.array_equal(r[:, 2], r[:, 5]))
    print(f"crossing frames per pair identical: {same}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
