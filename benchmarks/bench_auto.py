"""``auto``: time per pair at N = 256, Q = 20, and crossing-free pairs against fixed modes.

Run on its own (``python benchmarks/bench_auto.py``) or through ``benchmarks/run.py auto``.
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
    return rows


if __name__ == "__main__":
    result = run()
    cols = list(result[0])
    print(" | ".join(cols))
    for r in result:
        print(" | ".join(str(r[c]) for c in cols))
