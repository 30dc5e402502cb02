"""Soft casting on the quality benchmark's single icon pairs (issue 25, item 3): which pairs
have a candidate that is crossing-free along the whole path (the fine grid, 8·Q steps)?

For each of the 60 single-outline pairs (N = 256, Q = 20) every candidate's fine path
(``pacing.fine_options(settings, Q)`` then ``fixed_frames`` at 8·Q) is computed and its
in-between fine frames that cross are counted (``quality.crossing_counts``). The table
gives, per family of candidates, the pairs with at least one crossing-free candidate:
today's ``auto`` candidates alone, soft casting variants alone (with every correspondence
auto tries, and with the end shape as given), and today's plus each soft family; beside
them the median area deviation (``quality.sequence_score`` at the Q frames, the end shape
as given) and the median time of one ``fixed_frames`` call at Q over sharp casting's
(ν = 6, the default phases), in the same process.

Run: ``PYTHONPATH=. python benchmarks/explore_soft_cast.py [pairs.npz]`` — the pairs as
saved by the benchmark scratch (keys ``s{i}_a``, ``s{i}_b``, already matched, N = 256;
default /tmp/proto/single.npz), or loaded from the icon sets when that file is absent
(``quality_table.load_pairs``, about a minute).
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT.parent))
sys.path.insert(0, str(ROOT))

from fdstudio import core  # noqa: E402
from fdstudio.core import auto, pacing, quality, soft_cast  # noqa: E402
from fdstudio.core.sequences import fixed_frames  # noqa: E402

Q = 20
PAIRS = 60


def load(path: Path) -> list[tuple[str, np.ndarray, np.ndarray]]:
    if path.exists():
        d = np.load(path, allow_pickle=False)
        names = [str(x) for x in d["names"]]
        return [(names[i], d[f"s{i}_a"], d[f"s{i}_b"]) for i in range(len(names))]
    import bench_quality
    import quality_table
    modules = bench_quality.install()
    single, _, _ = quality_table.load_pairs(modules, PAIRS, 40, bench_quality.SEED)
    out = []
    for p in single:
        a, b = core.match_pair(p.a.contours[0], p.b.contours[0], n=256)
        out.append((p.name, a, b))
    return out


def fine_crossings(a, b, settings) -> int:
    """In-between fine frames that cross, on the 8·Q grid."""
    opts = pacing.fine_options(settings, Q)
    mode = opts.pop("mode")
    fine = fixed_frames(a, b, pacing.FINE * Q, mode, **opts)
    return int((quality.crossing_counts(fine)[1:-1] > 0).sum())


def _call(a, b, settings):
    kw = dict(settings)
    return fixed_frames(a, b, Q, kw.pop("mode"), **kw)


def _area(a, b, settings) -> float:
    """Area deviation of the Q frames (auto's measure)."""
    return float(quality.sequence_score(_call(a, b, settings)).area_deviation)


def _timed(a, b, settings, repeat: int = 5) -> float:
    """The best of ``repeat`` times of one call at Q (seconds)."""
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        _call(a, b, settings)
        best = min(best, time.perf_counter() - t)
    return best


def _phases(weights):
    return soft_cast._proportion(Q, weights)


#: The soft families measured: (name, ν, phase weights, middle mode).
FAMILIES = [
    (f"soft ν={nu} {w[0]}:{w[1]}:{w[2]} {mid}", nu, w, mid)
    for nu in (1, 2, 3)
    for w in ((8, 3, 8), (1, 2, 1))
    for mid in ("polar", "linear")
]


def soft_settings(nu, weights, mid):
    return {"mode": "cast", "cutoff": "soft", "nu": nu, "phases": _phases(weights),
            "phase_modes": ["hfs", mid, "hfs"]}


def main() -> None:
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("/tmp/proto/single.npz")
    pairs = load(path)
    t0 = time.perf_counter()
    today_ok = np.zeros(len(pairs), bool)
    fam_ok = {f[0]: np.zeros(len(pairs), bool) for f in FAMILIES}
    fam_ok_given = {f[0]: np.zeros(len(pairs), bool) for f in FAMILIES}
    cand_ok = np.zeros(len(pairs), bool)  # soft_candidates(), every correspondence
    area = {f[0]: [] for f in FAMILIES}
    area_today: list[float] = []  # sharp casting ν = 6, default phases, as given
    ratio = {f[0]: [] for f in FAMILIES}
    for i, (_name, a, b) in enumerate(pairs):
        t_sharp = _timed(a, b, {"mode": "cast", "nu": 6})
        area_today.append(_area(a, b, {"mode": "cast", "nu": 6}))
        cands = auto.candidate_settings(a, b, Q)
        today_ok[i] = any(fine_crossings(a, b, s) == 0 for _, s in cands)
        # the correspondences auto tries: the shifts of its candidates (first of each)
        shifts = []
        for _, s in cands:
            key = (s.get("shift", 0), s.get("reverse", False))
            if key not in shifts:
                shifts.append(key)
        for name, nu, w, mid in FAMILIES:
            area[name].append(_area(a, b, soft_settings(nu, w, mid)))
            ratio[name].append(_timed(a, b, soft_settings(nu, w, mid)) / t_sharp)
            for k, (sh, rev) in enumerate(shifts):
                st = soft_settings(nu, w, mid)
                if sh or rev:
                    st.update(shift=sh, reverse=rev)
                if fine_crossings(a, b, st) == 0:
                    fam_ok[name][i] = True
                    if k == 0:
                        fam_ok_given[name][i] = True
                    break
        for _label, st in soft_cast.soft_candidates(a.size, Q):
            for sh, rev in shifts:
                s2 = dict(st)
                if sh or rev:
                    s2.update(shift=sh, reverse=rev)
                if fine_crossings(a, b, s2) == 0:
                    cand_ok[i] = True
                    break
            if cand_ok[i]:
                break
    n = len(pairs)
    print(f"{n} single pairs, Q = {Q}, fine grid {pacing.FINE}·Q; "
          f"{time.perf_counter() - t0:.0f} s")
    print("pairs with a whole-path crossing-free candidate:")
    print(f"  {'family':34s} {'alone':>6s} {'as given':>9s} {'+today':>7s} "
          f"{'area dev.':>9s} {'time':>5s}")
    print(f"  {'today (auto.candidate_settings)':34s} {today_ok.sum():>6d} {'':>9s} "
          f"{today_ok.sum():>7d}")
    print(f"  {'  (sharp casting ν=6, as given)':34s} {'':>6s} {'':>9s} {'':>7s} "
          f"{statistics.median(area_today):>9.3f} {1.0:>5.2f}")
    any_soft = np.zeros(n, bool)
    for name, *_ in FAMILIES:
        ok = fam_ok[name]
        any_soft |= ok
        print(f"  {name:34s} {ok.sum():>6d} {fam_ok_given[name].sum():>9d} "
              f"{(ok | today_ok).sum():>7d} {statistics.median(area[name]):>9.3f} "
              f"{statistics.median(ratio[name]):>5.2f}")
    print(f"  {'every soft family':34s} {any_soft.sum():>6d} {'':>9s} "
          f"{(any_soft | today_ok).sum():>7d}")
    print(f"  {'SOFT_CANDIDATES':34s} {cand_ok.sum():>6d} {'':>9s} "
          f"{(cand_ok | today_ok).sum():>7d}")
    lost = [pairs[i][0] for i in range(n) if not (today_ok[i] or any_soft[i])]
    print("pairs with none crossing-free:", "; ".join(lost) if lost else "none")


if __name__ == "__main__":
    main()
