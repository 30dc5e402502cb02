"""Core engine: HFS sequences, descriptors, alignment — each against a baseline in the same run.

Every number is the median of several runs timed with :func:`time.perf_counter`;
where two things are compared their runs are interleaved, so both see the same
machine state (allocator, caches, other load). Set ``BENCH_QUICK=1`` for a smoke run
with fewer repeats.
"""

from __future__ import annotations

import gc
import math
import os
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fdstudio import core

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _pages

TITLE = "Core engine"
NOTES = """
How to read these rows:

- *HFS* uses star:5 → heart at N vertices, matched, Q = 1000 steps (1001 frames), the
  paper's increasing linear law with r = δ(Q)/δ(1) = 3. The *per-frame loop* is docs/math.md §7
  read literally: for each frame, `core.hfs_frame` walks the substitution order one
  component at a time, then one inverse FFT. The *memory floor* is allocating and filling
  one (Q+1)×N complex128 array — the least any method that returns the frames can cost.
  The floor row is measured in this process, on whatever pages glibc's malloc hands out;
  the *fresh pages* and *reused pages* rows each in a process of its own with the page
  regime fixed (benchmarks/_pages.py: writing onto newly mapped pages costs about twice
  writing onto reused ones, and glibc moves between the two on its own).
- The batched path transforms only the distinct frame states (a few dozen B_m: between
  frames only the partial component moves, the paper's §3.4 observation; the partial
  component's own wave is a lookup in a table of roots of unity) and writes every frame
  once as small real matrix products, each small enough for OpenBLAS to run it on
  one thread (its spinning worker threads collapse when the cores are busy; splitting the
  calls over plain Python threads measured no faster on this 2-core machine).
- *incremental* is the paper's §3.4 update z_q = z_{q-1} + Σ changed terms, one frame at
  a time in Python. In that row the batched time is higher than in the rows above: each
  batched run follows an incremental one, whose allocations leave the next 16 MiB output
  on freshly mapped pages (page faults are costly in a VM). The floor rows interleave
  batched runs with the floor instead, so both see the same memory state.
- pyefd's error is measured at its own sample points t = linspace(0, 1, N) against the
  polygon at the same arc-length fraction; ours at the vertices. A polygon's elliptic
  Fourier series never ends, so truncating it at order N/2 leaves an error at the corners;
  the DFT of the N vertices is exact.
- The brute-force alignment is numpy, one sum of squares per shift (what flubber and
  GSAP's MorphSVG do in JavaScript); `core.align` gets every shift from one FFT
  cross-correlation.
- *growth* keeps Q = 1000 at every N (the N = 16384 run writes 250 MiB, well within
  memory). A slope near 1 means the cost is the output itself.
- Absolute times depend on the machine and on what else it is doing (the load average
  is in the header); the ratios are what to compare.
"""
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")


def _reps(n: int) -> int:
    return max(1, n // 5) if QUICK else n


def timed(*fns: Callable[[], object], repeats: int) -> list[float]:
    """Median seconds of each function, the runs interleaved (a, b, a, b, …)."""
    samples: list[list[float]] = [[] for _ in fns]
    for fn in fns:  # warm-up: imports, FFT plans, first-touch of the allocator
        fn()
    gc.collect()
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            result = fn()
            samples[i].append(time.perf_counter() - t0)
            del result
    return [statistics.median(s) for s in samples]


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms" if seconds < 10 else f"{seconds:.3g} s"


def row(name, ours, baseline, ratio, target="", met="", note="") -> dict[str, str]:
    return {
        "benchmark": name,
        "ours": ours,
        "baseline": baseline,
        "ratio": ratio,
        "target": target,
        "met": met,
        "note": note,
    }


def _pair(n: int) -> tuple[np.ndarray, np.ndarray]:
    return core.match_pair(core.preset("star:5", n), core.preset("heart", n))


# -- a. HFS sequence ---------------------------------------------------------------


def hfs_loop(z0: np.ndarray, zq: np.ndarray, frames: int, law: str, ratio: float) -> np.ndarray:
    """The plain reading of docs/math.md §7: walk the order for every frame, then one inverse
    FFT."""
    c0, cq = core.descriptors(z0), core.descriptors(zq)
    s = core.progress(frames, law, ratio)
    total = core.distance(c0, cq)
    out = np.empty((frames + 1, z0.size), dtype=complex)
    for q in range(frames + 1):
        c = core.hfs_frame(c0, cq, s[q] * total)
        c[0] = c0[0] + s[q] * (cq[0] - c0[0])
        out[q] = core.synthesize(c)
    out[0], out[-1] = z0, zq
    return out


def floor(frames: int, n: int) -> Callable[[], np.ndarray]:
    """Writing one (Q+1)×N complex128 array at all: a fresh np.empty, then fill."""

    def write() -> np.ndarray:
        a = np.empty((frames + 1, n), dtype=complex)
        a.fill(1.0)
        return a

    return write


def bench_hfs(n: int = 1024, frames: int = 1000) -> list[dict[str, str]]:
    z0, zq = _pair(n)
    law = {"law": "linear", "ratio": 3.0}

    def batched():
        return core.interpolate(z0, zq, frames, "hfs", **law)

    def incremental():
        return core.interpolate(z0, zq, frames, "hfs", synthesis="incremental", **law)

    ref = batched()
    loop_out = hfs_loop(z0, zq, frames, "linear", 3.0)
    err = float(np.abs(loop_out - ref).max())
    assert err < 1e-9, f"batched HFS and the per-frame loop disagree by {err}"
    inc_err = float(np.abs(incremental() - ref).max())
    assert inc_err < 1e-9, f"incremental and batched HFS disagree by {inc_err}"

    t_fast, t_floor = timed(batched, floor(frames, n), repeats=_reps(31))
    regimes = {r: _pages.measure(__file__, f"hfs:{n}:{frames}", r) for r in _pages.REGIMES}
    (t_loop,) = timed(lambda: hfs_loop(z0, zq, frames, "linear", 3.0), repeats=_reps(5))
    t_b2, t_inc = timed(batched, incremental, repeats=_reps(11))
    label = f"HFS, linear law r=3, N={n}, Q={frames}"
    speed = t_loop / t_fast
    over = t_fast / t_floor
    faster = "batched" if t_b2 <= t_inc else "incremental"
    return [
        row(f"{label}: batched vs per-frame loop (hfs_frame + ifft)", ms(t_fast), ms(t_loop),
            f"{speed:.0f}x faster", ">= 10x", "yes" if speed >= 10 else "no",
            f"same frames to {err:.1e}"),
        row(f"{label}: batched vs memory floor (np.empty + fill)", ms(t_fast), ms(t_floor),
            f"{over:.2f}x the floor", "<= 3x", "yes" if over <= 3 else "no",
            f"{(frames + 1) * n * 16 / 2**20:.0f} MiB of output; pages as glibc leaves them"),
        *[row(f"{label}: batched vs memory floor, {r} pages", ms(got["ours"]),
              ms(got["floor"]), f"{got['ours'] / got['floor']:.2f}x the floor", "<= 3x",
              "yes" if got["ours"] <= 3 * got["floor"] else "no",
              f"page faults a call: ours {got['faults_ours']}, floor {got['faults_floor']}")
          for r, got in regimes.items() if got is not None],
        row(f"{label}: incremental (paper §3.4) vs batched", ms(t_inc), ms(t_b2),
            f"{t_inc / t_b2:.2f}x", "report", f"{faster} faster",
            f"same frames to {inc_err:.1e}"),
    ]


def hfs_pages(case: str) -> dict:
    """``hfs:N:Q`` timed against the floor in this process's page regime (for
    :func:`bench_hfs`, run in a process of its own: benchmarks/_pages.py)."""
    _, n, frames = case.split(":")
    n, frames = int(n), int(frames)
    z0, zq = _pair(n)

    def batched():
        return core.interpolate(z0, zq, frames, "hfs", law="linear", ratio=3.0)

    t_fast, t_floor = timed(batched, floor(frames, n), repeats=_reps(31))
    return {"ours": t_fast, "floor": t_floor, "faults_ours": _pages.faults_of(batched),
            "faults_floor": _pages.faults_of(floor(frames, n))}


# -- b. descriptors + reconstruction vs pyefd ----------------------------------------


def _on_polygon(z: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of the closed polygon at arc-length fractions t in [0, 1]."""
    closed = np.append(z, z[0])
    cum = np.concatenate(([0.0], np.cumsum(np.abs(np.diff(closed)))))
    u = t * cum[-1]
    return np.interp(u, cum, closed.real) + 1j * np.interp(u, cum, closed.imag)


def bench_pyefd(n: int = 4096) -> list[dict[str, str]]:
    try:
        import pyefd
    except ImportError:
        return [row(f"descriptors + reconstruction, N={n}: vs pyefd", "", "", "", "", "skipped",
                    "pyefd is not installed (pip install -e '.[bench]')")]
    z = core.preset("star:5", n)  # corners: every harmonic matters
    contour = np.column_stack((z.real, z.imag))
    closed = np.vstack((contour, contour[:1]))  # pyefd wants the closing point

    def ours() -> np.ndarray:
        return core.synthesize(core.descriptors(z))

    def theirs() -> np.ndarray:
        coeffs = pyefd.elliptic_fourier_descriptors(closed, order=n // 2, normalize=False)
        locus = pyefd.calculate_dc_coefficients(closed)
        return pyefd.reconstruct_contour(coeffs, locus=locus, num_points=n)

    err_ours = float(np.abs(ours() - z).max())
    rec = theirs()
    # reconstruct_contour samples t = linspace(0, 1, N); compare with the polygon there
    truth = _on_polygon(z, np.linspace(0.0, 1.0, n))
    err_theirs = float(np.abs(rec[:, 0] + 1j * rec[:, 1] - truth).max())
    t_ours, t_theirs = timed(ours, theirs, repeats=_reps(7))
    size = float(np.abs(z).max())
    return [
        row(f"descriptors + reconstruction, N={n}, full order: vs pyefd (order N/2)",
            ms(t_ours), ms(t_theirs), f"{t_theirs / t_ours:.0f}x faster", "report",
            "",
            f"max vertex error: ours {err_ours:.1e}, pyefd {err_theirs:.1e} "
            f"(shape radius {size:.0f})"),
    ]


# -- c. alignment --------------------------------------------------------------------


def brute_shift(a: np.ndarray, b: np.ndarray) -> int:
    """Every start shift tried in turn, a sum of squares each (what flubber and GSAP do)."""
    a = a - a.mean()
    b = b - b.mean()
    best, best_cost = 0, math.inf
    for s in range(a.size):
        d = a - np.roll(b, -s)
        cost = float(np.vdot(d, d).real)
        if cost < best_cost:
            best, best_cost = s, cost
    return best


def bench_align(n: int = 4096) -> list[dict[str, str]]:
    rng = np.random.default_rng(7)
    a = core.preset("heart", n)
    b = 1.3 * np.roll(core.preset("star:5", n), 1234) + 0.01 * (
        rng.normal(size=n) + 1j * rng.normal(size=n)
    )
    fast = core.align(a, b).shift
    slow = brute_shift(a, b)
    assert fast == slow, f"align found shift {fast}, brute force {slow}"
    t_fast, t_slow = timed(lambda: core.align(a, b), lambda: brute_shift(a, b),
                           repeats=_reps(7))
    return [
        row(f"best start shift, N={n}: core.align (FFT) vs brute force over all shifts",
            ms(t_fast), ms(t_slow), f"{t_slow / t_fast:.0f}x faster", "report", "",
            f"both find shift {fast}"),
    ]


# -- d. growth -----------------------------------------------------------------------


def bench_growth(sizes=(256, 1024, 4096, 16384), frames: int = 1000) -> list[dict[str, str]]:
    rows = []
    times = []
    for n in sizes:
        z0, zq = _pair(n)

        def batched(z0=z0, zq=zq):
            return core.interpolate(z0, zq, frames, "hfs", law="linear", ratio=3.0)

        reps = _reps(15 if n <= 4096 else 7)
        t, t_floor = timed(batched, floor(frames, n), repeats=reps)
        times.append(t)
        rows.append(row(f"growth: HFS N={n}, Q={frames}", ms(t), ms(t_floor),
                        f"{t / t_floor:.2f}x the floor", "", "",
                        f"{(frames + 1) * n * 16 / 2**20:.0f} MiB of output"))
    slope = float(np.polyfit(np.log(sizes), np.log(times), 1)[0])
    rows.append(row(f"growth: log-log slope of time vs N ({sizes[0]}-{sizes[-1]}, Q={frames})",
                    f"{slope:.2f}", "", "", "report", "",
                    "1.0 would be time proportional to N, like writing the output"))
    return rows


def run() -> list[dict[str, str]]:
    """All core benchmarks as table rows."""
    return bench_hfs() + bench_pyefd() + bench_align() + bench_growth()


if __name__ == "__main__":
    if _pages.serve(hfs_pages):  # one page regime, for bench_hfs
        raise SystemExit(0)
    for r in run():
        print(" | ".join(r.values()))
