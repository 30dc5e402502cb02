"""Batched HFS for many contour pairs (docs/math.md §7, §9, §14): one plan for all of them.

Calling :func:`fdstudio.core.interpolate.interpolate` once per contour pair costs a fixed
~0.2 ms a call — for 50 contours four times writing the frames at all
(benchmarks/bench_compound.py). Here the plans of every pair are made at once on (pairs,
frames) arrays, with ``interpolate``'s arithmetic step for step, and the frames written by
row blocks. The frames equal ``interpolate``'s pair by pair to rounding, not bit for bit:
a run of frames cut at a block edge is two BLAS products instead of one, summed in
another order (measured: at most 1.6e-16 of the shape's box — 3.6e-15 on the 24-unit box
of bench_compound's 50-contour case, in the frames at block edges, 1-4% of them; with
neither the block size nor OpenBLAS's one-thread size cutting a run, bit for bit).
tests/core/test_compound_hfs.py asserts ≤ 1e-12, docs/math.md §14's bound.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from itertools import accumulate

import numpy as np
import scipy.fft as sfft

from .descriptors import hfs_order
from .hfs import _BLAS_SERIAL_MNK, _SNAP_ULPS, hfs_basis, hfs_coefficients

__all__ = ["hfs_frames"]


@lru_cache(maxsize=256)
def _rank(n: int, low_first: bool) -> np.ndarray:
    """Position of each FFT slot in the HFS order (c(0) after every other)."""
    rank = np.full(n, n + 1, dtype=np.int64)
    rank[hfs_order(n, low_first)] = np.arange(n - 1)
    rank.flags.writeable = False
    return rank


@lru_cache(maxsize=64)
def _orders(ns: tuple[int, ...], low_first: bool) -> np.ndarray:
    """Each pair's HFS order as indices into the concatenated spectra, one row a pair,
    padded with the index one past the end (a zero slot)."""
    o = np.concatenate(([0], np.cumsum(ns)))
    out = np.full((len(ns), max(ns) - 1), o[-1], dtype=np.int64)
    for j, n in enumerate(ns):
        out[j, : n - 1] = hfs_order(n, low_first) + o[j]
    out.flags.writeable = False
    return out


#: Frames written at once by the compound HFS: a block of the output this size stays in
#: cache while every pair writes its columns, instead of each pair streaming its columns
#: through every row of a large array (measured 3x slower on 50 contours). 8 MiB (51 rows
#: of 10 000 vertices) wrote the 50-contour frames of benchmarks/bench_compound.py in
#: 3.0 ms against 3.3 ms at 4 MiB (fewer runs cut at block edges) and 3.5 ms at 16 MiB.
_BLOCK_BYTES = 1 << 23


def hfs_frames(z0s: Sequence[np.ndarray], zqs: Sequence[np.ndarray], offsets: np.ndarray,
               s: np.ndarray, st: np.ndarray, order: str = "high-first",
               alpha: str = "complex") -> np.ndarray:
    """HFS frames of every contour pair (docs/math.md §7, §9), the plans of many pairs at once.

    ``z0s[j]``, ``zqs[j]``: pair j's matched contours, laid out by ``offsets``; ``s`` the
    progress s(q) and ``st`` the translation's (``s`` itself, or uniform). Returns
    (F, N_total), frames 0 and Q not yet replaced by the exact ends.

    The plans of every pair are made at once (:func:`_plan_runs`), then the frames are
    written by row blocks (:func:`_write_runs`).
    """
    o = np.asarray(offsets, dtype=np.int64)
    ns = np.diff(o)
    f, total_n = s.size, int(o[-1])
    plan = _plan_runs(z0s, zqs, o, s, st, order, alpha)
    block = max(1, _BLOCK_BYTES // (16 * total_n))
    # each product stays under OpenBLAS's one-thread size (hfs._BLAS_SERIAL_MNK)
    block = min(block, max(1, _BLAS_SERIAL_MNK // (10 * int(ns.max()))))
    out = np.empty((f, total_n), dtype=complex)
    _write_runs(out, o[:-1], block, *plan)
    return out


def _plan_runs(z0s: Sequence[np.ndarray], zqs: Sequence[np.ndarray], offsets: np.ndarray,
               s: np.ndarray, st: np.ndarray, order: str = "high-first",
               alpha: str = "complex"):
    """The runs of HFS frames of contour pairs (docs/math.md §7, §9), the plans of all at once.

    ``z0s[j]``, ``zqs[j]``: pair j's matched contours, laid out by ``offsets``; ``s`` the
    progress s(q) and ``st`` the translation's.

    Returns what :func:`_write_runs` needs.

    The plan is :func:`fdstudio.core.interpolate.interpolate`'s, step for step (budgets
    within rounding of a component boundary snapped onto it, as there): ``m_q``
    components of the order substituted whole, the next one k partial with λ, so a frame
    of a pair is ``B_m + γ_q·δ_k·e_k + c_q(0)`` with ``B_m`` the shape of its first m
    substitutions, ``δ_k = c_Q(k) − c_0(k)``, ``e_k`` that component's wave and
    ``γ_q = 1 − α_q``. Only the distinct ``B_m`` (one a run of frames) are transformed,
    ``e_k`` is looked up, and the frames are written as small real matrix products on
    the output's (x, y) view — the basis and coefficients of
    :func:`fdstudio.core.hfs.hfs_basis` and ``hfs_coefficients``, so the frames equal
    ``interpolate``'s where it takes that path to rounding (≤ 1e-12 of the box; they
    differ in the last bits where a run is split at a block edge). What ``interpolate``
    does once per call — distances, budgets, λ, α, translation — is done here on (pairs,
    frames) arrays.
    """
    o = np.asarray(offsets, dtype=np.int64)
    ns = tuple(int(n) for n in np.diff(o))
    npairs, f, total_n = len(ns), s.size, int(o[-1])
    low = order == "low-first"
    # descriptors, one FFT per distinct N; a zero slot at the end for the padded orders
    cc = np.zeros((2, total_n + 1), dtype=complex)  # c_0, c_Q
    c0, cq = cc[0], cc[1]
    by_n: dict[int, list[int]] = {}
    for j, n in enumerate(ns):
        by_n.setdefault(n, []).append(j)
    for n, js in by_n.items():
        if len(js) == 1:
            j = js[0]
            np.divide(sfft.fft(np.stack((z0s[j], zqs[j])), axis=-1), n,
                      out=cc[:, o[j] : o[j + 1]])
            continue
        c = sfft.fft(np.stack([z0s[j] for j in js] + [zqs[j] for j in js]),
                     axis=-1) / n
        for r, j in enumerate(js):
            c0[o[j] : o[j + 1]] = c[r]
            cq[o[j] : o[j + 1]] = c[len(js) + r]
    big = np.array(ns) - 1
    idx = _orders(ns, low)
    d = np.abs(c0[idx] - cq[idx]) ** 2  # (pairs, N − 1), zero-padded
    cum = np.cumsum(d, axis=1)
    rows = np.arange(npairs)[:, None]
    budget_q = s[None, :] * cum[rows[:, 0], big - 1][:, None]
    # interpolate's plan (_hfs_plan) exactly, its operations on (pairs, frames) arrays but
    # the two searches, one a pair: a budget within rounding of a component boundary
    # lands on it, so λ is 0 there instead of √ε
    bounds = np.concatenate((np.zeros((npairs, 1)), cum), axis=1)
    k = np.empty((npairs, f), dtype=np.int64)
    for j in range(npairs):
        k[j] = bounds[j, : big[j] + 1].searchsorted(budget_q[j])
    k = np.clip(k, 1, big[:, None])
    lo, hi = bounds[rows, k - 1], bounds[rows, k]
    near = np.where(budget_q - lo <= hi - budget_q, lo, hi)
    total = cum[rows, (big - 1)[:, None]]
    tol = _SNAP_ULPS * np.maximum(big, 1)[:, None] * np.finfo(float).eps * total
    budget_q = np.where(np.abs(budget_q - near) <= tol, near, budget_q)
    m = np.empty((npairs, f), dtype=np.int64)
    for j in range(npairs):
        m[j] = cum[j, : big[j]].searchsorted(budget_q[j], side="right")
    part = m < big[:, None]
    mm = np.minimum(m, (big - 1)[:, None])
    prev = np.where(m > 0, cum[rows, np.maximum(m - 1, 0)], 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = np.where(part, (budget_q - prev) / d[rows, mm], 0.0)
    lam = np.clip(np.nan_to_num(lam), 0.0, 1.0)
    if alpha == "complex":
        al = (1.0 - lam) + 1j * np.sqrt(lam * (1.0 - lam))
    else:
        al = (1.0 - lam).astype(complex)
    gamma = np.where(part, 1.0 - al, 0.0)
    start0, startq = c0[o[:-1]][:, None], cq[o[:-1]][:, None]
    shift = start0 + st[None, :] * (startq - start0)
    # each frame's [1, Re g, Im g, Re c_q(0), Im c_q(0)], g = γ·δ_k with k its partial
    # component (interpolate's arithmetic)
    coef = hfs_coefficients(c0, cq, idx[rows, mm], gamma, shift)
    # s is non-decreasing, so m is: a pair's distinct states start its runs of frames,
    # and each run needs its B_m and the wave e_k of its partial component
    change = np.ones((npairs, f), dtype=bool)
    change[:, 1:] = m[:, 1:] != m[:, :-1]
    run_row, run_q = np.nonzero(change)
    um = m[run_row, run_q]
    runs = np.bincount(run_row, minlength=npairs)
    rstart = np.concatenate(([0], np.cumsum(runs)))
    run_slot = idx[run_row, np.minimum(um, big[run_row] - 1)] - o[run_row]
    # N·c with c(0) = 0: the shapes B_m are centred, the translation is in the coefficients
    scale = np.repeat(np.array(ns, dtype=float), ns)
    a0_all, aq_all = c0[:total_n] * scale, cq[:total_n] * scale
    a0_all[o[:-1]] = 0.0
    aq_all[o[:-1]] = 0.0
    # B_m of every pair's runs, one inverse FFT per distinct N, in the reverse order of
    # the forward pass (pocketfft keeps the last 16 plans it built: with more distinct N
    # than that, a plan a call is rebuilt, 0.1-0.4 ms for a prime N)
    basis_of: list[np.ndarray] = [np.empty(0)] * npairs
    run_base = np.zeros(npairs, dtype=np.int64)  # first run of pair j in its group's basis
    # every group's basis in one buffer: one allocation instead of one a group
    sizes = {n: 5 * n * int(runs[js].sum()) for n, js in by_n.items()}
    buffer = np.empty(sum(sizes.values()), dtype=complex)
    at = 0
    for n in reversed(list(by_n)):
        js = by_n[n]
        rank = _rank(n, low)
        specs = [np.where(rank[None, :] < um[rstart[j] : rstart[j + 1], None],
                          aq_all[None, o[j] : o[j + 1]], a0_all[None, o[j] : o[j + 1]])
                 for j in js]
        shapes = sfft.ifft(specs[0] if len(js) == 1 else np.concatenate(specs), axis=-1,
                           overwrite_x=True)
        slots = (run_slot[rstart[js[0]] : rstart[js[0] + 1]] if len(js) == 1 else
                 np.concatenate([run_slot[rstart[j] : rstart[j + 1]] for j in js]))
        basis = hfs_basis(shapes, n, slots,
                          out=buffer[at : at + sizes[n]].reshape(shapes.shape[0], 5, n))
        at += sizes[n]
        for j, ub in zip(js, accumulate((int(runs[j]) for j in js), initial=0), strict=False):
            basis_of[j] = basis
            run_base[j] = ub
    return basis_of, run_base, coef, run_row, run_q, rstart


def _write_runs(out: np.ndarray, cols0: np.ndarray, block: int, basis_of, run_base, coef,
                run_row, run_q, rstart) -> None:
    """Write ``coef[rows] @ basis[run]`` of every run into ``out``'s (x, y) view, by row
    blocks (:func:`fdstudio.core.hfs.hfs_basis`, as ``interpolate`` writes them).

    Pair j's columns start at ``cols0[j]``. The output is written a block of rows at a
    time (a block stays in cache while every pair writes its columns, instead of each pair
    streaming its columns through the whole array: measured 3x slower on 50 contours),
    each run cut at the block edges; the cuts are computed at once and the products made
    in one flat loop (a product costs ~3 µs of call overhead, about its arithmetic here).
    The block size is also what OpenBLAS's rounding sees, so it is the same for every
    chunk of pairs: the frames do not depend on how the pairs were planned.
    """
    f = out.shape[0]
    flat = out.view(float)
    ns = np.array([b.shape[-1] // 2 for b in basis_of])
    ends = np.empty(run_q.size, dtype=np.int64)
    ends[:-1] = run_q[1:]
    ends[rstart[1:] - 1] = f  # the last run of each pair ends at the last frame
    # cut each run at the block edges: piece k of a run lies in block first + k
    first = run_q // block
    pieces = (ends - 1) // block - first + 1
    which = np.repeat(np.arange(run_q.size), pieces)
    blk = first[which] + np.arange(which.size) - np.repeat(np.cumsum(pieces) - pieces, pieces)
    rows_a = np.maximum(run_q[which], blk * block)
    rows_b = np.minimum(ends[which], (blk + 1) * block)
    pair = run_row[which]
    order = np.lexsort((rows_a, pair, blk))  # block by block, pair by pair
    run = which - rstart[pair] + run_base[pair]
    cols = [flat[:, 2 * int(c) : 2 * (int(c) + int(n))] for c, n in zip(cols0, ns, strict=True)]
    for j, u, a, b in zip(pair[order].tolist(), run[order].tolist(), rows_a[order].tolist(),
                          rows_b[order].tolist(), strict=True):
        np.matmul(coef[j, a:b], basis_of[j][u], out=cols[j][a:b])
