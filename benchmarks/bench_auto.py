"""``auto``: time per pair at N = 256, Q = 20, and crossing-free pairs against fixed modes.

Run on its own (``python benchmarks/bench_auto.py``) or through ``benchmarks/run.py auto``;
``python benchmarks/bench_auto.py icons [PAIRS]`` times and judges auto on the quality
benchmark's icon pairs (issue 25: whole-path crossings, evenness, area, time against a
baseline in the same process), ``icons-compound [PAIRS]`` on its compound pairs.
Every time is the median of several runs timed with :func:`time.perf_counter`. Set
``BENCH_QUICK=1`` for a smoke run with fewer pairs and repeats.
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

if __name__ == "__main__":  # run from a checkout without installing
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fdstudio import core
from fdstudio.core import quality
from fdstudio.core.auto import choose
from fdstudio.core.compound import choose_matched, interpolate_matched, match_shapes
from fdstudio.core.quality import sequence_score

TITLE = "Auto mode"
NOTES = """
How to read these rows:

- Pairs: the presets (circle, polygons, stars, heart, the paper's Fig. 1 (a)–(b); (c)
  loops) and seeded random outlines (smooth, some deeply concave; those that cross
  themselves are skipped, as real outlines do not), every pair at N = 256, centred,
  scaled to unit RMS radius, matched by `core.match_pair` (direction and start vertex),
  Q = 20, the paper's increasing linear law (r = 3). Not the icon-set benchmark of the
  issue (flubber, npm icons): that is a separate piece of work.
- *time per pair* is `core.auto.choose` (every candidate interpolated and scored), the
  median over the pairs of each pair's median of several runs.
- *crossing-free* counts the pairs whose in-between frames never cross themselves; *mean
  crossing frames* is over all pairs. The fixed rows are auto's own candidates at the
  given correspondence; the *best fixed per pair* row is the oracle over those fixed mode
  settings (no start shift), which auto can only match or beat since its candidate space
  contains them.
- *vary_nu* goes past the fixed settings: where the best candidates still cross, a soft
  cut-off per frame (interpolate's `frame_nu`) smooths just the crossing frames and
  their neighbours, the end frames untouched.
- *compound* rows: real compound shapes — the bundled compound examples with several
  contours (their own Q and law) and glyph pairs (`glyph:B` → `glyph:8`, `Hi` → `Oh`,
  `%` → `&`, `ab` → `cd` …; every contour, the default budget, Q = 24, law ease),
  matched by `core.match_shapes`. Crossing frames are counted on the whole shape, within
  and between contours. *each pair alone* is auto as it was: every contour pair its own
  best, crossings between contours unseen; *whole shape* is `core.choose_matched` today
  (the per-pair choice, every candidate for every pair, a bounded repair; the best on the
  whole shape). Its time is the median per shape, with the median ratio to *each pair
  alone* timed in the same process, alternating.
"""
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
N = 256
Q = 20
LAW = {"law": "linear", "ratio": 3.0}

_PRESETS = ["circle", "polygon:3", "polygon:4", "polygon:6", "star:5", "star:7:0.3",
            "star:4:0.6", "heart", "fig1a", "fig1b", "fig1c"]


def _blob(seed: int) -> np.ndarray:
    """A smooth random outline: a few decaying harmonics on a circle (concave at times)."""
    rng = np.random.default_rng(seed)
    c = np.zeros(N, dtype=complex)
    c[1] = 1.0
    for k in range(2, 9):
        for kk in (k, -k):
            c[kk] = rng.uniform(0, 0.9) / k * np.exp(2j * np.pi * rng.random())
    z = core.synthesize(c)
    return core.resample(z, N)


def _normalise(z: np.ndarray) -> np.ndarray:
    z = z - z.mean()
    rms = float(np.sqrt(np.mean(np.abs(z) ** 2)))
    return z / rms


def shapes() -> list[tuple[str, np.ndarray]]:
    """Simple outlines only (real outlines do not cross themselves): crossing ones dropped."""
    out = [(p, core.preset(p, N)) for p in _PRESETS]
    seed = 0
    while len(out) < len(_PRESETS) + (10 if QUICK else 24):
        out.append((f"blob{seed}", _blob(seed)))
        seed += 1
        if quality.self_intersections(out[-1][1]):
            out.pop()
    return [(name, _normalise(z)) for name, z in out if not quality.self_intersections(z)]


def pairs() -> list[tuple[str, np.ndarray, np.ndarray]]:
    sh = shapes()
    rng = np.random.default_rng(2026)
    count = 12 if QUICK else 60
    out = []
    seen = set()
    while len(out) < count:
        i, j = (int(v) for v in rng.choice(len(sh), 2, replace=False))
        if (i, j) in seen:
            continue
        seen.add((i, j))
        a, b = core.match_pair(sh[i][1], sh[j][1], n=N)
        out.append((f"{sh[i][0]} → {sh[j][0]}", a, b))
    return out


_FIXED = [
    ("linear", {"mode": "linear"}),
    ("HFS high-first", {"mode": "hfs", "order": "high-first"}),
    ("HFS low-first", {"mode": "hfs", "order": "low-first"}),
    ("casting ν=2", {"mode": "cast", "nu": 2}),
    ("casting ν=4", {"mode": "cast", "nu": 4}),
    ("casting ν=6", {"mode": "cast", "nu": 6}),
    ("casting ν=10", {"mode": "cast", "nu": 10}),
    ("polar", {"mode": "polar"}),
]


def run() -> list[dict]:
    reps = 3 if QUICK else 5
    prs = pairs()
    s = core.progress(Q, **LAW)
    times = []
    auto_frames = []
    vary_times = []
    vary_frames = []
    kept_times = []
    kept_frames = []
    fixed = {name: [] for name, _ in _FIXED}
    ncand = []
    for _, a, b in prs:
        runs = []
        for _ in range(reps):
            t0 = time.perf_counter()
            out, _chosen, table = choose(a, b, Q, **LAW)
            runs.append(time.perf_counter() - t0)
        times.append(statistics.median(runs))
        ncand.append(len(table))
        auto_frames.append(sequence_score(out, s=s).crossing_frames)
        runs = []
        for _ in range(reps):
            t0 = time.perf_counter()
            out, _chosen, table = choose(a, b, Q, vary_nu=True, **LAW)
            runs.append(time.perf_counter() - t0)
        vary_times.append(statistics.median(runs))
        vary_frames.append(sequence_score(out, s=s).crossing_frames)
        runs = []
        for _ in range(reps):
            t0 = time.perf_counter()
            out, _chosen, table = choose(a, b, Q, reindex=False, **LAW)
            runs.append(time.perf_counter() - t0)
        kept_times.append(statistics.median(runs))
        kept_frames.append(sequence_score(out, s=s).crossing_frames)
        for name, kw in _FIXED:
            kw = dict(kw)
            z = core.interpolate(a, b, Q, kw.pop("mode"), **kw, **LAW)
            fixed[name].append(sequence_score(z, s=s).crossing_frames)
    rows = []

    def row(name, frames_list, t=None):
        arr = np.asarray(frames_list)
        rows.append({
            "setting": name,
            "pairs": len(arr),
            "crossing-free": f"{np.mean(arr == 0):.0%}",
            "mean crossing frames": round(float(arr.mean()), 2),
            "time per pair (ms)": "" if t is None else round(t * 1e3, 1),
        })

    for name, _ in _FIXED:
        row(name, fixed[name])
    oracle = np.min(np.array([fixed[name] for name, _ in _FIXED]), axis=0)
    row("best fixed per pair", oracle)
    row(f"auto ({min(ncand)}–{max(ncand)} candidates)", auto_frames, statistics.median(times))
    rows[-1]["time per pair (ms)"] = (
        f"{statistics.median(times) * 1e3:.1f} (max {max(times) * 1e3:.1f})"
    )
    row("auto, vary_nu=True", vary_frames)
    rows[-1]["time per pair (ms)"] = (
        f"{statistics.median(vary_times) * 1e3:.1f} (max {max(vary_times) * 1e3:.1f})"
    )
    # what compound shapes and keyframes run per contour pair: the matching's start vertex
    row("auto, end shape as matched (reindex=False: per contour pair, per key)", kept_frames)
    rows[-1]["time per pair (ms)"] = (
        f"{statistics.median(kept_times) * 1e3:.1f} (max {max(kept_times) * 1e3:.1f})"
    )
    # the score alone, on one 21-frame sequence of 256 vertices (issue: about 1 ms)
    _, a, b = prs[0]
    z = core.interpolate(a, b, Q, "hfs", **LAW)
    runs = []
    for _ in range(10 if QUICK else 50):
        t0 = time.perf_counter()
        sequence_score(z, s=s)
        runs.append(time.perf_counter() - t0)
    rows.append({"setting": "sequence_score alone (21 frames × 256)", "pairs": 1,
                 "crossing-free": "", "mean crossing frames": "",
                 "time per pair (ms)": round(statistics.median(runs) * 1e3, 2)})
    rows.extend(compound_rows())
    return rows


ROOT = Path(__file__).resolve().parent.parent
_EXAMPLES = ["compound-B-to-8", "compound-Hi-to-Oh", "compound-ring-to-disc",
             "compound-two-blobs-to-one"]
_GLYPH_PAIRS = [("B", "8"), ("Hi", "Oh"), ("%", "&"), ("ab", "cd"), ("ox", "yz"),
                ("Q", "R"), ("ij", "kl"), ("AB", "CD"), ("g", "e"), ("@", "#"), ("fi", "ol"),
                ("$", "S"), ("abc", "xyz"), ("mn", "uv"), ("08", "96"), ("ß", "B")]


def compound_shapes() -> list[tuple[str, core.MatchedPair, int, str]]:
    """(name, matched pair, Q, law) of the compound benchmark shapes."""
    from fdstudio.io.project import read_animation
    from fdstudio.io.shapes import load_compound

    out = []
    for name in _EXAMPLES:
        an = read_animation(ROOT / "resources" / "examples" / f"{name}.fdstudio")
        seg = an.segments[0]
        out.append((name, match_shapes(an.keys[0], an.keys[1], seg.common_n), seg.frames,
                    seg.law))
    for a, b in _GLYPH_PAIRS[: 6 if QUICK else None]:
        m = match_shapes(load_compound(f"glyph:{a}"), load_compound(f"glyph:{b}"))
        out.append((f"glyph {a} → {b}", m, 24, "ease"))
    return out


def _each_pair_alone(m, q: int, law: str) -> np.ndarray:
    """Auto as it was on compound shapes: every contour pair its own best."""
    out = np.empty((q + 1, int(m.offsets[-1])), dtype=complex)
    for j, (z0, zq) in enumerate(zip(m.z0, m.zq, strict=True)):
        out[:, m.offsets[j] : m.offsets[j + 1]] = choose(z0, zq, q, law=law, reindex=False)[0]
    return out


def _whole_frames(z: np.ndarray, offsets) -> int:
    return int(np.count_nonzero(core.compound_quality(z, offsets).crossings[1:-1]))


def compound_rows() -> list[dict]:
    """Whole-shape crossing frames of each fixed mode and of auto before/after, and times."""
    reps = 3 if QUICK else 5
    fixed: dict[str, list[int]] = {m: [] for m in ("linear", "hfs", "polar", "cast")}
    alone, whole, t_alone, t_whole, ratio = [], [], [], [], []
    for _, m, q, law in compound_shapes():
        o = m.offsets
        for mode in fixed:
            fixed[mode].append(_whole_frames(interpolate_matched(m, q, mode, law=law).frames, o))
        ta, tw = [], []
        for _ in range(reps):
            t0 = time.perf_counter()
            before = _each_pair_alone(m, q, law)
            ta.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            after = choose_matched(m, q, law=law)[0].frames
            tw.append(time.perf_counter() - t0)
        alone.append(_whole_frames(before, o))
        whole.append(_whole_frames(after, o))
        t_alone.append(statistics.median(ta))
        t_whole.append(statistics.median(tw))
        ratio.append(t_whole[-1] / t_alone[-1])
    rows = []

    def row(name, frames_list, t=""):
        arr = np.asarray(frames_list)
        rows.append({"setting": name, "pairs": len(arr),
                     "crossing-free": f"{np.mean(arr == 0):.0%}",
                     "mean crossing frames": round(float(arr.mean()), 2),
                     "time per pair (ms)": t})

    for mode, vals in fixed.items():
        row(f"compound: {mode} (every contour pair)", vals)
    row("compound: best fixed per shape", np.min(np.array(list(fixed.values())), axis=0))
    row("compound: auto, each pair alone (before)", alone,
        f"{statistics.median(t_alone) * 1e3:.1f} (max {max(t_alone) * 1e3:.1f})")
    row("compound: auto, whole shape", whole,
        f"{statistics.median(t_whole) * 1e3:.1f} (max {max(t_whole) * 1e3:.1f}); "
        f"×{statistics.median(ratio):.2f} (max ×{max(ratio):.2f}) each pair alone")
    best = np.min(np.array(list(fixed.values())), axis=0)
    rows[-1]["setting"] += (" — never worse than the best fixed"
                            if np.all(np.asarray(whole) <= best) else
                            " — WORSE than the best fixed on some shape")
    return rows


def _icon_pairs(singles: int, compounds: int):
    """The quality benchmark's icon pairs (benchmarks/bench_quality.py: npm icon sets,
    its seed): ``singles`` single-outline pairs matched by ``core.match_pair`` (N = 256)
    and ``compounds`` compound pairs (Icon tuples)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import bench_quality
    import quality_table

    single, compound, _ = quality_table.load_pairs(bench_quality.install(), singles,
                                                   compounds, bench_quality.SEED,
                                                   log=lambda *a: None)
    matched = [core.match_pair(p.a.contours[0], p.b.contours[0], n=256) for p in single]
    return matched, compound


#: auto's settings compared on the icon pairs: today's default and v0.2's.
ICON_SETTINGS = [("auto (path score, vary_nu)", {}),
                 ("auto, v0.2 score", {"scoring": "frames", "vary_nu": False})]


def _icon_judged(a, b, settings: dict) -> tuple[bool, float, float]:
    """(crossing-free along the whole path, E, D) of ``settings``' frames by the
    benchmark's judge (benchmarks/quality_judge.py)."""
    import quality_judge

    from fdstudio.core.auto_score import fine_settings
    kw = dict(settings)
    z = core.interpolate(a, b, Q, kw.pop("mode"), **kw)
    fs = fine_settings(settings, Q)
    fine = core.interpolate(a, b, quality_judge.FINE * Q, fs.pop("mode"), **fs)
    j = quality_judge.judge(z, fine)
    return j.path_free, j.evenness, j.area_deviation


def icon_rows(pairs: int = 60, reps: int = 3) -> list[dict]:
    """On the icon pairs: each setting's whole-path crossing-free pairs, pairs with E ≤ 2,
    area deviation p95 (the judge's), and the median time per pair against a baseline
    timed in the same process, alternating (linear interpolate + one crossing_counts)."""
    matched, _ = _icon_pairs(pairs, 0)
    rows = []
    base_t: list[float] = []
    out: dict[str, dict[str, list]] = {name: {"free": [], "E": [], "D": [], "t": [], "r": []}
                                       for name, _ in ICON_SETTINGS}
    for a, b in matched:
        tb = []
        for _ in range(reps):
            t0 = time.perf_counter()
            quality.crossing_counts(core.interpolate(a, b, Q, "linear"))
            tb.append(time.perf_counter() - t0)
        base_t.append(statistics.median(tb))
        for name, opts in ICON_SETTINGS:
            ts = []
            for _ in range(reps):
                t0 = time.perf_counter()
                _, settings, _ = choose(a, b, Q, **opts)
                ts.append(time.perf_counter() - t0)
            free, e, d = _icon_judged(a, b, settings)
            rec = out[name]
            rec["free"].append(free)
            rec["E"].append(e)
            rec["D"].append(d)
            rec["t"].append(statistics.median(ts))
            rec["r"].append(rec["t"][-1] / base_t[-1])
    for name, rec in out.items():
        rows.append({"setting": name, "pairs": pairs,
                     "whole-path crossing-free": int(np.sum(rec["free"])),
                     "E <= 2": int(np.sum(np.asarray(rec["E"]) <= 2.0)),
                     "area deviation p95": f"{np.percentile(rec['D'], 95):.1%}",
                     "time per pair (ms, median)": round(statistics.median(rec["t"]) * 1e3, 1),
                     "max (ms)": round(max(rec["t"]) * 1e3, 1),
                     "× baseline (median)": round(statistics.median(rec["r"]), 1)})
    rows.append({"setting": "baseline: linear interpolate + crossing_counts", "pairs": pairs,
                 "time per pair (ms, median)": round(statistics.median(base_t) * 1e3, 2)})
    return rows


def icon_compound_rows(pairs: int = 40, reps: int = 1) -> list[dict]:
    """choose_matched on the compound icon pairs: crossing-free along the whole path
    (within and between contours, the judge's count on the settings' own fine path,
    ``settings_frames``: riding holes and the whole shape's clock included), and the
    median time per pair (the match included, as the quality benchmark times it) against
    a baseline timed in the same process, alternating: the match, linear frames and one
    crossing count of them."""
    _, icons = _icon_pairs(0, pairs)
    import quality_judge
    from quality_fd import _shape

    from fdstudio.core.auto_score import fine_settings
    from fdstudio.core.matched import settings_frames
    rows = []
    out: dict[str, dict[str, list]] = {name: {"free": [], "t": [], "r": []}
                                       for name, _ in ICON_SETTINGS}
    base_t: list[float] = []
    for p in icons:
        a, b = _shape(p.a), _shape(p.b)
        t0 = time.perf_counter()
        m = match_shapes(a, b)
        quality.crossing_counts(interpolate_matched(m, Q, "linear").frames, m.offsets)
        base_t.append(time.perf_counter() - t0)
        o = np.asarray(m.offsets)
        for name, opts in ICON_SETTINGS:
            tt = []
            for _ in range(reps):
                t0 = time.perf_counter()
                m = match_shapes(a, b)
                cf, settings, _ = choose_matched(m, Q, **opts)
                tt.append(time.perf_counter() - t0)
            rec = out[name]
            rec["t"].append(statistics.median(tt))
            rec["r"].append(rec["t"][-1] / base_t[-1])
            fine = settings_frames(m, quality_judge.FINE * Q,
                                   [fine_settings(s, Q) for s in settings])
            rec["free"].append(quality_judge.judge(cf.frames, fine, o).path_free)
    for name, rec in out.items():
        rows.append({"setting": "compound " + name, "pairs": len(icons),
                     "whole-path crossing-free": int(np.sum(rec["free"])),
                     "time per pair (ms, median)": round(statistics.median(rec["t"]) * 1e3, 1),
                     "max (ms)": round(max(rec["t"]) * 1e3, 1),
                     "× baseline (median)": round(statistics.median(rec["r"]), 1)})
    rows.append({"setting": "baseline: match_shapes, linear frames + crossing_counts",
                 "pairs": len(icons),
                 "time per pair (ms, median)": round(statistics.median(base_t) * 1e3, 2)})
    return rows


def _print(result: list[dict]) -> None:
    cols = list(dict.fromkeys(c for r in result for c in r))
    print(" | ".join(cols))
    for r in result:
        print(" | ".join(str(r.get(c, "")) for c in cols))


if __name__ == "__main__" and sys.argv[1:2] == ["icons"]:
    _print(icon_rows(int(sys.argv[2]) if len(sys.argv) > 2 else 60))
elif __name__ == "__main__" and sys.argv[1:2] == ["icons-compound"]:
    _print(icon_compound_rows(int(sys.argv[2]) if len(sys.argv) > 2 else 40))
elif __name__ == "__main__" and sys.argv[1:] == ["compound"]:
    result = compound_rows()
    cols = list(result[0])
    print(" | ".join(cols))
    for r in result:
        print(" | ".join(str(r[c]) for c in cols))
elif __name__ == "__main__":
    result = run()
    cols = list(result[0])
    print(" | ".join(cols))
    for r in result:
        print(" | ".join(str(r[c]) for c in cols))
