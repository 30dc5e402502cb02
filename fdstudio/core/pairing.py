"""Which contour pairs with which: form distances and the assignment (docs/math.md §14).

:func:`spectra` gives each contour's normalised shape (resampled by arc length, centred,
unit RMS radius) as a spectrum; :func:`form_distance` the shape distance of contour pairs
at their best start shift, and :func:`form_lower` a lower bound of it for every pair at
once (a product of magnitude spectra). :func:`assign` pairs two sets of contours at the
least total cost, leaving a contour unpaired at a cost ``U``, with some pairs infeasible,
computing the exact cost only of the pairs the solution may use.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import scipy.fft as sfft
from scipy.optimize import linear_sum_assignment

from .hfs import _BLAS_SERIAL_MNK

__all__ = ["FORM_SAMPLES", "UNPAIRED", "spectra", "form_lower", "form_distance", "form_matrix",
           "assign"]

#: Vertices of the arc-length resampling that compares contours' forms.
FORM_SAMPLES = 32

#: The cost of leaving one contour unpaired (docs/math.md §14: U = 1).
UNPAIRED = 1.0

#: Pairs whose exact cost is computed in one batch at most (memory: 32 complex each).
_BATCH = 1 << 14

#: Assignments solved with some costs still bounds before every cost is computed.
_ROUNDS = 6

#: Each row's and column's pairs of least bound whose costs are computed before the
#: first assignment (most rows take one of their few best).
_SEEDS = 16

#: Below this many pairs every cost is computed at once (no bounds, one assignment).
_SMALL = 4096


def spectra(u: np.ndarray, o: np.ndarray) -> np.ndarray:
    """Each contour's normalised form, (C, FORM_SAMPLES) complex: the FFT of the contour
    resampled to ``FORM_SAMPLES`` vertices by arc length, centred, at unit RMS radius.

    Every contour at once: the closed contours are laid end to end on one arc-length
    axis (a gap of one unit between two, never sampled — ``u`` is in box units, so the
    gap is scale-free) and resampled by one ``np.interp``.
    """
    m = FORM_SAMPLES
    c = o.size - 1
    nxt = np.arange(1, int(o[-1]) + 1)
    nxt[o[1:] - 1] = o[:-1]
    zn = u[nxt]
    seg = np.abs(zn - u)
    length = np.add.reduceat(seg, o[:-1])
    sizes = np.diff(o)
    cid = np.repeat(np.arange(c), sizes)
    # vertex i sits at start_j + (arc length before i); contour j closes at
    # start_j + L_j on a copy of its vertex 0
    start = np.concatenate(([0.0], np.cumsum(length + 1.0)[:-1]))
    before = np.cumsum(seg) - seg - np.repeat(np.cumsum(length) - length, sizes)
    xp = np.concatenate((start[cid] + before, start + length))
    fp = np.concatenate((u, u[o[:-1]]))
    srt = np.argsort(xp, kind="stable")
    xp, fp = xp[srt], fp[srt]
    t = (start[:, None] + np.arange(m)[None, :] * (length / m)[:, None]).ravel()
    r = (np.interp(t, xp, fp.real) + 1j * np.interp(t, xp, fp.imag)).reshape(-1, m)
    r -= r.mean(axis=1, keepdims=True)
    rms = np.sqrt(np.mean(r.real**2 + r.imag**2, axis=1, keepdims=True))
    r /= np.where(rms > 0, rms, 1.0)
    return sfft.fft(r, axis=-1)


def form_lower(fa: np.ndarray, fb: np.ndarray) -> np.ndarray:
    """A lower bound of :func:`form_distance` for every pair, (A, B).

    ``Re r(s) ≤ |r(s)| ≤ Σ_k |Fa(k)|·|Fb(k)| / M`` for every shift s, so the distance
    ``2 − 2·max_s Re r(s) / M`` is at least ``2 − 2·Σ_k |Fa(k)|·|Fb(k)| / M²``: one real
    matrix product.
    """
    m = fa.shape[1]
    ma, mb = np.abs(fa), np.ascontiguousarray(np.abs(fb).T)
    dot = np.empty((ma.shape[0], mb.shape[1]))
    # row blocks under OpenBLAS's one-thread size (hfs._BLAS_SERIAL_MNK): its worker
    # threads collapse when the cores are busy (30 ms for 500 x 500 x 32 instead of 0.5)
    rows = max(1, _BLAS_SERIAL_MNK // max(1, m * mb.shape[1]))
    for k in range(0, ma.shape[0], rows):
        np.matmul(ma[k : k + rows], mb, out=dot[k : k + rows])
    return np.clip(2.0 - 2.0 * dot / (m * m), 0.0, 2.0)


def form_distance(fa: np.ndarray, fb: np.ndarray, rows: np.ndarray, cols: np.ndarray
                  ) -> np.ndarray:
    """The normalised shape distance of pairs ``(rows[p], cols[p])``, in [0, 2].

    For unit-RMS centred contours ``Σ|a − b_{·+s}|² / M = 2 − 2 Re r(s) / M`` with r
    their circular cross-correlation (docs/math.md §3, §11): every shift s at once by
    one inverse FFT, the best taken.
    """
    m = fa.shape[1]
    out = np.empty(rows.size)
    for k in range(0, rows.size, _BATCH):
        r, c = rows[k : k + _BATCH], cols[k : k + _BATCH]
        corr = sfft.ifft(np.conj(fa[r]) * fb[c], axis=-1, overwrite_x=True)
        out[k : k + _BATCH] = 2.0 - 2.0 * corr.real.max(axis=-1) / m
    return np.clip(out, 0.0, 2.0)


def form_matrix(fa: np.ndarray, fb: np.ndarray) -> np.ndarray:
    """:func:`form_distance` of every pair, (A, B): the same arithmetic by blocks of rows
    (each row's products with every column at once, no gather of pairs)."""
    m = fa.shape[1]
    out = np.empty((fa.shape[0], fb.shape[0]))
    conj = np.conj(fa)
    rows = max(1, _BATCH // max(1, fb.shape[0]))
    for k in range(0, fa.shape[0], rows):
        corr = sfft.ifft(conj[k : k + rows, None, :] * fb[None, :, :], axis=-1,
                         overwrite_x=True)
        out[k : k + rows] = 2.0 - 2.0 * corr.real.max(axis=-1) / m
    return np.clip(out, 0.0, 2.0)


def assign(lower: np.ndarray, exact: Callable[[np.ndarray, np.ndarray], np.ndarray],
           allowed: np.ndarray | None = None, unpaired: float = UNPAIRED,
           known: np.ndarray | None = None,
           every: Callable[[], np.ndarray] | None = None) -> list[tuple[int, int]]:
    """The pairs of rows and columns of least total cost, each row and column paired at
    most once, one left unpaired costing ``unpaired`` (docs/math.md §14).

    The problem is the assignment of the (A + B) × (B + A) matrix ``[[C, U·I], [U·I,
    0]]`` (one "unpaired" slot per contour, other entries of the slot blocks and the
    pairs not ``allowed`` infeasible). It is solved as the equivalent A × B assignment of
    ``min(C − 2U, 0)`` (infeasible pairs: 0) by ``scipy.optimize.linear_sum_assignment``,
    keeping the pairs that gain (``C < 2U``): a pair costing ``C`` instead of two
    unpaired contours changes the total by ``C − 2U``, so any assignment of the large
    matrix is one of the small with the same total, and back. An infeasible pair is
    exactly as good as leaving both unpaired, so it cannot steer the others.

    Parameters
    ----------
    lower : (A, B) a lower bound of each pair's cost (the cost itself where ``known``).
    exact : ``exact(rows, cols)``, the costs of those pairs.
    allowed : (A, B) bools, the feasible pairs (all by default).
    unpaired : U.
    known : (A, B) bools, where ``lower`` is already the cost.
    every : ``every()``, all the costs at once (A, B), where that is faster than
        ``exact`` on every pair; used when every cost is needed.

    Returns
    -------
    ``[(row, col), …]`` sorted by row.

    The bounds are used thus: solved with the bounds where costs are not known, a
    solution whose gaining pairs all have known costs is optimal (every other assignment
    costs at least its value under the bounds); otherwise those pairs' costs are computed
    and it is solved again. After a few rounds, or a round that asks for more than a
    quarter as many costs as there are rows or columns (bounds too loose to settle
    soon), every cost still unknown is computed. Small problems compute every cost at
    once.
    """
    cost = np.array(lower, dtype=float)
    n, m = cost.shape
    if n == 0 or m == 0:
        return []
    split = 2.0 * unpaired
    ok = np.ones((n, m), dtype=bool) if allowed is None else np.asarray(allowed, dtype=bool)
    done = np.zeros((n, m), dtype=bool) if known is None else np.array(known, dtype=bool)
    done |= ~ok | (cost >= split)  # never taken: their exact cost does not matter

    def fill(r: np.ndarray, c: np.ndarray) -> None:
        if r.size:
            cost[r, c] = exact(r, c)
            done[r, c] = True

    def fill_all() -> None:
        if every is not None and np.count_nonzero(~done) > n * m // 4:
            cost[~done] = every()[~done]
            done[:] = True
        else:
            fill(*np.nonzero(~done))

    if n * m <= _SMALL:
        fill_all()
    else:  # each row's and column's few best by the bounds (np.partition: the k-th
        # value; argpartition is ten times slower)
        masked = np.where(done, np.inf, cost)
        row = np.partition(masked, min(_SEEDS, m) - 1, axis=1)[:, min(_SEEDS, m) - 1]
        col = np.partition(masked, min(_SEEDS, n) - 1, axis=0)[min(_SEEDS, n) - 1]
        seed = (masked <= row[:, None]) | (masked <= col[None, :])
        seed &= ~done
        fill(*np.nonzero(seed))
    rounds = 0
    while True:
        gain = np.where(ok, np.minimum(cost - split, 0.0), 0.0)
        rows, cols = linear_sum_assignment(gain)
        take = gain[rows, cols] < 0
        rows, cols = rows[take], cols[take]
        todo = ~done[rows, cols]
        if not todo.any():
            break
        rounds += 1
        if rounds > _ROUNDS or np.count_nonzero(todo) > max(n, m) // 4:
            fill_all()
        else:
            fill(rows[todo], cols[todo])
    return [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)]
