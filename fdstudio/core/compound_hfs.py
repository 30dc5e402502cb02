"""Batched HFS for many contour pairs (MATH.md §7, §9, §14): one plan for all of them.

Calling :func:`fdstudio.core.interpolate.interpolate` once per contour pair costs a fixed
~0.2 ms a call — for 50 contours four times writing the frames at all
(benchmarks/bench_compound.py). Here the plans of every pair are made at once on (pairs,
frames) arrays, with ``interpolate``'s arithmetic step for step, and the frames written by
row blocks.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import numpy as np
import scipy.fft as sfft

from .descriptors import hfs_order
from .interpolate import _BLAS_SERIAL_MNK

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
#: through every row of a large array (measured 3x slower on 50 contours).
_BLOCK_BYTES = 1 << 22


def hfs_frames(z0s: Sequence[np.ndarray], zqs: Sequence[np.ndarray], offsets: np.ndarray,
               s: np.ndarray, st: np.ndarray, order: str = "high-first",
               alpha: str = "complex") -> np.ndarray:
    """HFS frames of every contour pair (MATH.md §7, §9), the plans of all pairs at once.

    ``z0s[j]``, ``zqs[j]``: pair j's matched contours, laid out by ``offsets``; ``s`` the
    progress s(q) and ``st`` the translation's (``s`` itself, or uniform). Returns
    (F, N_total), frames 0 and Q not yet replaced by the exact ends.

    The plan is :func:`fdstudio.core.interpolate.interpolate`'s, step for step: ``m_q``
    components of the order substituted whole, the next partial with λ, so a frame of a
    pair is ``B_m + (1 − α)·(B_{m+1} − B_m) + c_q(0)`` with ``B_m`` the shape of its first m
    substitutions; only the distinct ``B_m`` are transformed, and the frames are written
    as small real matrix products on the output's (x, y) view. What ``interpolate`` does
    once per call — distances, budgets, λ, α, translation — is done here on (pairs,
    frames) arrays, so 50 pairs cost little more than writing their frames.
    """
    o = np.asarray(offsets, dtype=np.int64)
    ns = tuple(int(n) for n in np.diff(o))
    npairs, f, total_n = len(ns), s.size, int(o[-1])
    low = order == "low-first"
    # descriptors, one FFT per distinct N; a zero slot at the end for the padded orders
    c0 = np.zeros(total_n + 1, dtype=complex)
    cq = np.zeros(total_n + 1, dtype=complex)
    by_n: dict[int, list[int]] = {}
    for j, n in enumerate(ns):
        by_n.setdefault(n, []).append(j)
    for n, js in by_n.items():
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
    m = np.empty((npairs, f), dtype=np.int64)
    for j in range(npairs):
        m[j] = np.searchsorted(cum[j, : big[j]], budget_q[j], side="right")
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
    coef = np.empty((npairs, f, 5))
    coef[..., 0] = 1.0
    coef[..., 1] = gamma.real
    coef[..., 2] = gamma.imag
    coef[..., 3] = shift.real
    coef[..., 4] = shift.imag
    # s is non-decreasing, so m is: a pair's distinct states start its runs of frames.
    # Each run needs B_m and B_{m+1}; B_{m+1} is mostly the next run's own B_m, so only
    # the states not there are transformed as well (all pairs' bookkeeping at once)
    change = np.ones((npairs, f), dtype=bool)
    change[:, 1:] = m[:, 1:] != m[:, :-1]
    run_row, run_q = np.nonzero(change)
    um = m[run_row, run_q]
    nxt = np.minimum(um + 1, big[run_row])
    again = np.zeros(um.size, dtype=bool)
    again[:-1] = (run_row[1:] == run_row[:-1]) & (nxt[:-1] == um[1:])
    runs = np.bincount(run_row, minlength=npairs)
    rstart = np.concatenate(([0], np.cumsum(runs)))
    ecum = np.cumsum(~again)
    ebase = np.concatenate(([0], ecum))[rstart[:-1]]
    nxt_row = np.where(again, np.arange(um.size) - rstart[run_row] + 1,
                       runs[run_row] + ecum - 1 - ebase[run_row])
    # every pair's states in one array, pair by pair: its runs' B_m, then the B_{m+1} left
    extra = ~again
    st_pair = np.concatenate((run_row, run_row[extra]))
    st_all = np.concatenate((um, nxt[extra]))[np.argsort(st_pair, kind="stable")]
    st_start = np.concatenate(([0], np.cumsum(np.bincount(st_pair, minlength=npairs))))
    # N·c with c(0) = 0: the shapes B_m are centred, the translation is in the coefficients
    scale = np.repeat(np.array(ns, dtype=float), ns)
    a0_all, aq_all = c0[:total_n] * scale, cq[:total_n] * scale
    a0_all[o[:-1]] = 0.0
    aq_all[o[:-1]] = 0.0
    plans = []
    for j, n in enumerate(ns):
        r0, r1 = rstart[j], rstart[j + 1]
        states = st_all[st_start[j] : st_start[j + 1]]
        spec = np.where(_rank(n, low)[None, :] < states[:, None], aq_all[None, o[j] : o[j + 1]],
                        a0_all[None, o[j] : o[j + 1]])
        shapes = sfft.ifft(spec, axis=-1, overwrite_x=True)
        u = int(r1 - r0)
        basis = np.empty((u, 5, n), dtype=complex)
        basis[:, 0] = shapes[:u]
        np.subtract(shapes[nxt_row[r0:r1]], shapes[:u], out=basis[:, 1])
        np.multiply(basis[:, 1], 1j, out=basis[:, 2])
        basis[:, 3] = 1.0
        basis[:, 4] = 1j
        plans.append((basis.view(float), coef[j], np.append(run_q[r0:r1], f)))
    return _write_plans(plans, o, f)


def _write_plans(plans, o: np.ndarray, f: int) -> np.ndarray:
    """Frames (F, N_total) from each pair's ``coef[run] @ basis[run]``, by row blocks."""
    total_n = int(o[-1])
    ns = np.diff(o)
    npairs = len(plans)
    out = np.empty((f, total_n), dtype=complex)
    flat = out.view(float)
    block = max(1, _BLOCK_BYTES // (16 * total_n))
    # each product stays under OpenBLAS's one-thread size (interpolate._BLAS_SERIAL_MNK)
    block = min(block, max(1, _BLAS_SERIAL_MNK // (10 * int(ns.max()))))
    pos = [0] * npairs  # the run each pair is in
    for r0 in range(0, f, block):
        r1 = min(r0 + block, f)
        for j, (basis, cf, cuts) in enumerate(plans):
            cols = flat[:, 2 * o[j] : 2 * o[j + 1]]
            u = pos[j]
            a = r0
            while a < r1:
                while cuts[u + 1] <= a:
                    u += 1
                b = min(r1, int(cuts[u + 1]))
                np.matmul(cf[a:b], basis[u], out=cols[a:b])
                a = b
            pos[j] = u
    return out
