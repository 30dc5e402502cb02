"""Compound shapes and keyframes: matching, many-contour HFS, one-key edits (issues 12, 13).

Run on its own (``python benchmarks/bench_compound.py``) it prints a table of medians;
``benchmarks/run.py`` also finds it (``run()`` returns the rows). ``BENCH_QUICK=1`` runs
fewer repeats.
"""

from __future__ import annotations

import gc
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from fdstudio.core import compound_hfs, interpolate, preset, progress  # noqa: E402
from fdstudio.core.compound import (  # noqa: E402
    Shape,
    interpolate_matched,
    match_contours,
    match_shapes,
)
from fdstudio.core.keyframes import KeyChain  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _pages  # noqa: E402

TITLE = "Compound shapes and keyframes"
NOTES = """
How to read these rows:

- *Matching* pairs the contours of two 200-contour shapes (star-like blobs of 64 vertices
  on a jittered grid; the end shape a shuffled, moved and rescaled copy), from fresh
  `Shape` objects, so the per-contour features (matching places, areas, 32-vertex
  normalised spectra) are computed inside the timing, and with holes the nesting (which outer holds
  each hole) too; building the shapes (cleaning every contour) is not. The baseline is
  `scipy.optimize.linear_sum_assignment` alone on a random
  200 × 200 cost. *Matching 500 contours* is one segment of bench_scale's 500-contour
  project (keys 0 → 1: 500 star-like outers of 100 vertices each, different blobs in
  each key), timed interleaved with `linear_sum_assignment` alone on a random 500 × 500
  cost: the form term is computed only for the pairs the assignment may use
  (`core.pairing.assign`), the places need no search where the area centroid is
  already a pole (`core.places.region_places`).
- *HFS* is the sequence at Q = 200 for a 50-contour shape of 200 vertices a contour
  (10 000 in all; 201 × 10 000 complex128 = 31 MiB of output), linear law r = 3. The
  *memory floor* is `np.empty` + `fill` of that array, as in bench_core: the
  *tracemalloc peak* row compares the most memory either holds at once (the output
  itself, the plan's states and bases, the descriptors), the time rows how long each
  takes (interleaved). The time rows are measured twice, each in a process of its own
  with glibc's malloc fixed (benchmarks/_pages.py): *fresh pages* maps every large block
  anew, so each call writes onto pages the kernel zeroes as they are touched (a
  sequence computed for the first time); *reused pages* keeps freed memory, so each
  call writes onto the pages of the one before (a sequence recomputed). Left to itself
  glibc moves between the two, and the floor read 1.4 ms or 3.3–4 ms from one run to
  the next. The page faults of one call of each are in the note; *columns filled* is
  the output written as its 50 column strips with no arithmetic at all. *per pair*
  calls `core.interpolate` once per contour pair and copies each result into place: it
  pays about 0.2 ms of fixed cost per call.
- *Keyframes*: 10 keys (two contours each) × 100 frames a segment × 1024 vertices, HFS;
  editing one key (same contours) recomputes the two segments that touch it.
"""

QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")


def _reps(n: int) -> int:
    return max(3, n // 5) if QUICK else n


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms"


def timed(*fns, repeats: int) -> list[float]:
    """Median seconds of each function, the runs interleaved (a, b, a, b, …)."""
    samples: list[list[float]] = [[] for _ in fns]
    for fn in fns:
        fn()
    gc.collect()
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            result = fn()
            samples[i].append(time.perf_counter() - t0)
            del result
    return [statistics.median(s) for s in samples]


def row(name, ours, baseline, ratio, target="", met="", note="") -> dict[str, str]:
    return {"benchmark": name, "ours": ours, "baseline": baseline, "ratio": ratio,
            "target": target, "met": met, "note": note}


def blobs(count: int, n: int, seed: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(count)))
    out = []
    for k in range(count):
        c = (k % side) * 3.0 + 1j * (k // side) * 3.0 + 0.3 * (rng.random() + 1j * rng.random())
        z = preset(f"star:{3 + k % 5}:{0.4 + 0.4 * rng.random():.3f}", n)
        out.append(c + (0.6 + 0.5 * rng.random()) * z * np.exp(1j * rng.random() * 6))
    return out


def bench_matching(count: int = 200, holes: bool = False) -> list[dict[str, str]]:
    if holes:  # half the contours are holes, one in each blob
        outers = blobs(count // 2, 64, 1)
        centre = [complex(z.mean()) for z in outers]
        a_contours = outers + [c + 0.2 * preset("circle", 32)[::-1] for c in centre]
        flags = [False] * (count // 2) + [True] * (count // 2)
    else:
        a_contours = blobs(count, 64, 1)
        flags = [False] * count
    perm = np.random.default_rng(2).permutation(count)
    b_contours = [1.7 * a_contours[p] + (5 - 2j) for p in perm]
    b_flags = [flags[p] for p in perm]
    samples = []
    pairs = None
    for _ in range(_reps(21)):
        a, b = Shape(a_contours, flags), Shape(b_contours, b_flags)  # not timed
        gc.collect()
        t0 = time.perf_counter()
        pairs = match_contours(a, b)
        samples.append(time.perf_counter() - t0)
    t_match = statistics.median(samples)
    inv = np.argsort(perm)
    right = sum(1 for i, j in pairs if j == inv[i])
    from scipy.optimize import linear_sum_assignment

    cost = np.random.default_rng(3).random((count, count))
    (t_lsa,) = timed(lambda: linear_sum_assignment(cost), repeats=_reps(21))
    what = f"{count // 2} outers + {count // 2} holes" if holes else f"{count} contours"
    return [row(f"matching {what} (features + nesting + cost + assignment) vs "
                "linear_sum_assignment alone", ms(t_match), ms(t_lsa),
                f"{t_match / t_lsa:.1f}x", "<= 50 ms", "yes" if t_match <= 0.05 else "no",
                f"{right}/{count} paired back to the shuffled copy")]


def bench_matching_scale(count: int = 500, n: int = 100) -> list[dict[str, str]]:
    """Keys 0 → 1 of bench_scale's 500-contour project: one segment's pairing."""
    from bench_scale import blobs as scale_blobs
    from scipy.optimize import linear_sum_assignment

    a_contours, b_contours = scale_blobs(count, n, 1), scale_blobs(count, n, 2)
    flags = [False] * count
    cost = np.random.default_rng(3).random((count, count))
    samples: list[list[float]] = [[], []]
    for _ in range(_reps(11)):  # interleaved with the baseline
        a, b = Shape(a_contours, flags), Shape(b_contours, flags)  # not timed
        gc.collect()
        t0 = time.perf_counter()
        match_contours(a, b)
        samples[0].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        linear_sum_assignment(cost)
        samples[1].append(time.perf_counter() - t0)
    t_match, t_lsa = (statistics.median(x) for x in samples)
    return [row(f"matching {count} contours x {n} vertices (bench_scale's keys 0 -> 1: "
                "features + places + cost + assignment) vs linear_sum_assignment alone",
                ms(t_match), ms(t_lsa), f"{t_match / t_lsa:.1f}x", "<= 100 ms",
                "yes" if t_match <= 0.1 else "no",
                "a chain's 3 segments within the open <= 1 s row of bench_scale")]


def peak_bytes(fn) -> int:
    """tracemalloc's peak of one call of ``fn`` (after a warm-up call), in bytes: what
    numpy allocates is traced, so the figure is the same on every run (OpenBLAS's and
    pocketfft's own buffers are not, and are small and fixed)."""
    import tracemalloc

    fn()
    gc.collect()
    tracemalloc.start()
    try:
        result = fn()
        del result
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def hfs_memory(count: int = 50, n: int = 200, frames: int = 200) -> tuple[int, int]:
    """(peak bytes of the compound HFS sequence, of the memory floor), ``count`` contours
    × ``n`` vertices at Q = ``frames``, linear law r = 3 (tests/core check the ratio)."""
    a = Shape(blobs(count, n, 4), [False] * count)
    b = Shape(blobs(count, n, 5), [False] * count)
    m = match_shapes(a, b, count * n)
    total = int(m.offsets[-1])

    def floor():
        x = np.empty((frames + 1, total), dtype=complex)
        x.fill(1.0)
        return x

    ours = peak_bytes(lambda: interpolate_matched(m, frames, "hfs", law="linear",
                                                  ratio=3.0).frames)
    return ours, peak_bytes(floor)


def _hfs_case(count: int, n: int, frames: int):
    """The 50-contour HFS case: the matched pair and the functions timed on it."""
    a = Shape(blobs(count, n, 4), [False] * count)
    b = Shape(blobs(count, n, 5), [False] * count)
    m = match_shapes(a, b, count * n)
    total = int(m.offsets[-1])
    law = {"law": "linear", "ratio": 3.0}

    def ours():
        return interpolate_matched(m, frames, "hfs", **law).frames

    def per_pair():
        out = np.empty((frames + 1, total), dtype=complex)
        o = m.offsets
        for j, (z0, zq) in enumerate(zip(m.z0, m.zq, strict=True)):
            out[:, o[j] : o[j + 1]] = interpolate(z0, zq, frames, "hfs", **law)
        return out

    def floor():
        x = np.empty((frames + 1, total), dtype=complex)
        x.fill(1.0)
        return x

    def planning():  # the plans, states' inverse FFTs and bases, without the frames
        s = progress(frames, "linear", 3.0)
        return compound_hfs._plan_runs(m.z0, m.zq, m.offsets, s, s)

    return m, ours, per_pair, floor, planning


def hfs_regime(count: int = 50, n: int = 200, frames: int = 200) -> dict:
    """Medians of the compound HFS, the floor, the planning and the bare column writes,
    with the page faults of a call of ours and of the floor; run by :func:`bench_hfs` in
    a process of its own, in a fixed page regime (benchmarks/_pages.py)."""
    m, ours, _, floor, planning = _hfs_case(count, n, frames)
    o = m.offsets
    first = np.concatenate(m.z0)

    def columns():  # each contour's columns written at all: one broadcast copy a contour
        x = np.empty((frames + 1, int(o[-1])), dtype=complex)
        for j in range(len(o) - 1):
            x[:, o[j] : o[j + 1]] = first[o[j] : o[j + 1]]
        return x

    t_ours, t_floor, t_plan, t_cols = timed(ours, floor, planning, columns,
                                            repeats=_reps(31))
    return {"ours": t_ours, "floor": t_floor, "plan": t_plan, "columns": t_cols,
            "faults_ours": _pages.faults_of(ours), "faults_floor": _pages.faults_of(floor)}


def bench_hfs(count: int = 50, n: int = 200, frames: int = 200) -> list[dict[str, str]]:
    m, ours, per_pair, floor, planning = _hfs_case(count, n, frames)
    err = float(np.abs(ours() - per_pair()).max())
    t_ours2, t_pair = timed(ours, per_pair, repeats=_reps(15))
    label = f"HFS {count} contours x {n} vertices, Q={frames}"
    mib = (frames + 1) * int(m.offsets[-1]) * 16 / 2**20
    mem_ours, mem_floor = hfs_memory(count, n, frames)
    rows = [
        row(f"{label}: compound vs memory floor, tracemalloc peak", f"{mem_ours / 2**20:.1f} MiB",
            f"{mem_floor / 2**20:.1f} MiB", f"{mem_ours / mem_floor:.2f}x the floor", "<= 3x",
            "yes" if mem_ours <= 3 * mem_floor else "no",
            "peak bytes allocated during one call (deterministic)"),
    ]
    for regime in _pages.REGIMES:
        got = _pages.measure(__file__, "hfs", regime)
        if got is None:
            continue
        ratio = got["ours"] / got["floor"]
        rows.append(row(
            f"{label}: compound vs memory floor (np.empty + fill), {regime} pages",
            ms(got["ours"]), ms(got["floor"]), f"{ratio:.2f}x the floor", "<= 3x",
            "yes" if ratio <= 3 else "no",
            f"{mib:.0f} MiB of output; page faults a call: ours {got['faults_ours']}, "
            f"floor {got['faults_floor']}"))
        rows.append(row(
            f"{label}: of which planning (states' inverse FFTs, bases), {regime} pages",
            ms(got["plan"]), ms(got["floor"]), f"{got['plan'] / got['floor']:.2f}x the floor",
            "report", "", f"{len(set(np.diff(m.offsets).tolist()))} distinct N; writing the "
            "frames is the rest"))
        rows.append(row(
            f"{label}: each contour's columns filled, one copy a contour, {regime} pages",
            ms(got["columns"]), ms(got["floor"]),
            f"{got['columns'] / got['floor']:.2f}x the floor", "report", "",
            "the output written as 50 column strips, no arithmetic: what numpy costs "
            "before any planning"))
    rows.append(row(f"{label}: compound vs core.interpolate per pair + copy", ms(t_ours2),
                    ms(t_pair), f"{t_pair / t_ours2:.1f}x faster", "report", "",
                    f"same frames to {err:.1e}"))
    return rows


def bench_keys(keys: int = 10, frames: int = 100, n: int = 1024) -> list[dict[str, str]]:
    rng = np.random.default_rng(6)
    specs = ["star:5", "heart", "circle", "polygon:6", "star:7"]

    def key(k):
        z = preset(specs[k % len(specs)], 512) * (1 + 0.2 * rng.random())
        return Shape([z, 3 + 0.5 * preset(specs[(k + 2) % len(specs)], 256)], [False, False])

    ks = [key(k) for k in range(keys)]
    kf = [frames * k for k in range(keys)]
    settings = {"mode": "hfs", "law": "linear", "ratio": 3.0}
    edited = key(keys)

    def full():
        kc = KeyChain(ks, kf, settings, total_points=n)
        return kc.frames(), kc.computed

    chain = KeyChain(ks, kf, settings, total_points=n)
    chain.frames()

    def edit():
        before = chain.computed
        chain.replace_key(keys // 2, edited)
        out = chain.frames()
        return out, chain.computed - before

    _, full_count = full()
    _, edit_count = edit()
    t_full, t_edit = timed(full, edit, repeats=_reps(9))
    return [row(f"keyframes {keys} keys x {frames} frames x {n} vertices: edit one key vs "
                "full recompute", ms(t_edit), ms(t_full), f"{t_full / t_edit:.1f}x faster",
                "2 segments, not all", "yes" if edit_count == 2 else "no",
                f"segments computed: edit {edit_count}, full {full_count}; both times include "
                "assembling every frame")]


def run() -> list[dict[str, str]]:
    return (bench_matching() + bench_matching(holes=True) + bench_matching_scale()
            + bench_hfs() + bench_keys())


if __name__ == "__main__":
    if _pages.serve(lambda case: hfs_regime()):  # one page regime, for bench_hfs
        raise SystemExit(0)
    rows = run()
    cols = list(rows[0])
    print(" | ".join(cols))
    for r in rows:
        print(" | ".join(str(r[c]) for c in cols))
