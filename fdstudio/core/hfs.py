"""High-frequency substitution, the paper's §3.2 (docs/math.md §7, §9): the plan of each
frame (which components are substituted whole, λ of the partial one), one frame's
spectrum, and the batched and incremental syntheses of a whole sequence.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import scipy.fft as sfft

from . import valid
from .descriptors import fft_workers, hfs_order
from .phase import _ALPHAS, _ORDERS, _check_choice, _Phase, _translation_progress

#: A budget B within rounding of a component boundary lands on it (docs/math.md §7): λ's
#: √(λ(1 − λ)) would turn an error of ε into √ε (6e-8 relative) on a component that should
#: be exactly c_Q(k). "Within rounding" is the error bound of a running sum of the N − 1
#: D_k (one ulp of D a term), times this margin.
_SNAP_ULPS = 4.0


def _snap_tolerance(total: float, terms: int) -> float:
    return _SNAP_ULPS * max(int(terms), 1) * np.finfo(float).eps * float(total)


def _hfs_plan(c0: np.ndarray, cq: np.ndarray, s: np.ndarray, order: str):
    """For each frame: how many components of the order are substituted whole, and λ.

    Returns ``order_idx``, ``m`` (Q+1,) and ``lam`` (Q+1,), with ``lam`` meaningful
    where ``m < len(order_idx)``. A budget within rounding of a boundary is snapped onto
    it, so λ is then exactly 0 (the next component untouched, the previous ones exactly
    ``c_Q(k)``).
    """
    n = c0.size
    order_idx = hfs_order(n, low_first=(order == "low-first"))
    d_ord = np.abs(c0[order_idx] - cq[order_idx]) ** 2
    cum = np.cumsum(d_ord)
    total = cum[-1] if cum.size else 0.0
    budget = s * total
    bounds = np.concatenate(([0.0], cum))
    j = np.clip(np.searchsorted(bounds, budget), 1, bounds.size - 1)
    near = np.where(budget - bounds[j - 1] <= bounds[j] - budget, bounds[j - 1], bounds[j])
    budget = np.where(np.abs(budget - near) <= _snap_tolerance(total, cum.size), near, budget)
    m = np.searchsorted(cum, budget, side="right")
    mm = np.minimum(m, order_idx.size - 1)
    prev = np.where(m > 0, cum[np.maximum(m - 1, 0)], 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = np.where(m < order_idx.size, (budget - prev) / d_ord[mm], 0.0)
    lam = np.clip(np.nan_to_num(lam), 0.0, 1.0)
    return order_idx, m, lam


def _alpha(lam: np.ndarray, kind: str) -> np.ndarray:
    if kind == "complex":
        # moves c(k) on the semicircle with diameter [c0(k), cQ(k)] (docs/math.md §7)
        return (1.0 - lam) + 1j * np.sqrt(lam * (1.0 - lam))
    return (1.0 - lam).astype(complex)


def hfs_frame(
    c0: np.ndarray, cq: np.ndarray, budget: float, order: str = "high-first", alpha: str = "complex"
) -> np.ndarray:
    """One HFS spectrum for a cumulative budget B (docs/math.md §7), c(0) kept from ``c0``.

    Written as the paper states it, one component at a time; the sequence functions
    use a vectorised equivalent and tests check the two agree. A budget within rounding
    (N ulps of D) of a component boundary lands on it: that component is exactly
    ``c_Q(k)`` and the next exactly ``c_0(k)``.
    """
    c0 = valid.spectrum("c0", c0)
    cq = valid.spectrum("cq", cq)
    if c0.shape != cq.shape or c0.ndim != 1:
        raise ValueError(f"both spectra need the same N, got {c0.shape} and {cq.shape}")
    left = valid.number("budget", budget)
    _check_choice("substitution order", order, _ORDERS)
    _check_choice("alpha", alpha, _ALPHAS)
    c = c0.copy()
    order_idx = hfs_order(c.size, low_first=(order == "low-first"))
    d = np.abs(c0[order_idx] - cq[order_idx]) ** 2
    tol = _snap_tolerance(d.sum(), d.size)
    for k, dk in zip(order_idx, d, strict=True):
        if dk <= left + tol:
            c[k] = cq[k]
            left -= dk
        else:
            lam = left / dk if left > tol else 0.0
            a = _alpha(np.array([lam]), alpha)[0]
            c[k] = a * c0[k] + (1 - a) * cq[k]
            break
    return c


def _hfs_spectra(c0, cq, s, ph: _Phase, scale: float = 1.0) -> np.ndarray:
    """Batched HFS spectra (Q+1, N), multiplied by ``scale``."""
    n = c0.size
    order_idx, m, lam = _hfs_plan(c0, cq, s, ph.order)
    a0 = c0 * scale
    aq = cq * scale
    rank = np.full(n, n + 1, dtype=np.int64)
    rank[order_idx] = np.arange(order_idx.size)
    out = np.where(rank[None, :] < m[:, None], aq[None, :], a0[None, :])
    rows = np.nonzero(m < order_idx.size)[0]
    if rows.size:
        kk = order_idx[m[rows]]
        al = _alpha(lam[rows], ph.alpha)
        out[rows, kk] = al * a0[kk] + (1 - al) * aq[kk]
    st = _translation_progress(s, ph.translation)
    out[:, 0] = a0[0] + st * (aq[0] - a0[0])
    return out


#: OpenBLAS runs a product of m·n·k at most 4·65536 on one thread. Keeping every call
#: under it avoids BLAS's own spinning worker threads, which collapse when the cores are
#: busy (a GUI, a test run); on the 2-core machine of benchmarks/RESULTS.md, plain threads
#: over these calls measured no faster than one, so the frames are written serially.
_BLAS_SERIAL_MNK = 4 * 65536


@lru_cache(maxsize=512)
def _roots(n: int) -> np.ndarray:
    """``e^{2πi·j/N}`` for j = 0 … N−1 (read-only): the rows of the inverse DFT by lookup."""
    w = np.exp(2j * np.pi * np.arange(n) / n)
    w.flags.writeable = False
    return w


def _wave_rows(n: int, slots: np.ndarray, out: np.ndarray) -> None:
    """Write ``e^{2πi·k n'/N}`` (n' = 0 … N−1) for each FFT slot k of ``slots`` into the
    rows of ``out``: the shape that one component of amplitude 1 adds (docs/math.md §9)."""
    # k·n' mod N in place, in int32 where N² fits (about twice as fast as the int64
    # expression with its temporaries, measured on 535 rows of 200)
    kind = np.int32 if n < 46341 else np.int64
    idx = np.multiply.outer(np.asarray(slots, dtype=kind), np.arange(n, dtype=kind))
    np.remainder(idx, kind(n), out=idx)
    np.take(_roots(n), idx, out=out)


def hfs_basis(shapes: np.ndarray, n: int, slots: np.ndarray,
              out: np.ndarray | None = None) -> np.ndarray:
    """The basis ``[B_m, e_k, i·e_k, 1, i]`` of U runs of HFS frames, as the (U, 5, 2N)
    real (x, y) view.

    ``shapes``: each run's B_m; ``slots``: the FFT slot k of the component partial in it.
    A frame of the run is ``coef @ basis`` on the output's (x, y) view, with the
    coefficients of :func:`hfs_coefficients` (see :func:`_hfs_vertices`);
    :mod:`fdstudio.core.compound_hfs` builds the same rows, into ``out`` (U, 5, N) complex.
    """
    basis = np.empty((shapes.shape[0], 5, n), dtype=complex) if out is None else out
    basis[:, 0] = shapes
    _wave_rows(n, slots, basis[:, 1])
    np.multiply(basis[:, 1], 1j, out=basis[:, 2])
    basis[:, 3] = 1.0
    basis[:, 4] = 1j
    return basis.view(float)


def hfs_coefficients(c0, cq, slot, gamma, shift) -> np.ndarray:
    """Each frame's ``[1, Re g, Im g, Re c_q(0), Im c_q(0)]`` (last axis) with
    ``g = γ_q·(c_Q(k_q) − c_0(k_q))``, for :func:`hfs_basis`: the same arithmetic wherever
    the frames are written."""
    g = gamma * (cq[slot] - c0[slot])
    coef = np.empty((*np.shape(gamma), 5))
    coef[..., 0] = 1.0
    coef[..., 1] = g.real
    coef[..., 2] = g.imag
    coef[..., 3] = np.real(shift)
    coef[..., 4] = np.imag(shift)
    return coef


def _hfs_vertices(c0, cq, s, ph: _Phase) -> np.ndarray:
    """Batched HFS vertices (Q+1, N), one inverse FFT per *distinct* frame state.

    Between two frames only the partial component moves (docs/math.md §9), so a frame is
    ``z_q = B_m + γ_q·δ_k·e_k + c_q(0)``, where ``m = m_q`` components of the order are
    substituted whole, ``B_m`` is that shape with c(0) = 0, k the next component of the
    order (the partial one), ``δ_k = c_Q(k) − c_0(k)``, ``e_k(n) = e^{2πi·kn/N}`` and
    ``γ_q = 1 − α_q``. Only the few distinct ``B_m`` are transformed; ``e_k`` is a lookup
    in a table of roots of unity. The frames are then written once, as small real matrix
    products on the (x, y) view of the output,
    ``[1, Re g, Im g, Re c_q(0), Im c_q(0)] @ [B_m, e_k, i·e_k, 1, i]`` with
    ``g = γ_q·δ_k`` — close to the cost of writing the frames at all. When most frames
    have their own ``m``, a spectrum a frame and one batched FFT is cheaper.
    """
    n = c0.size
    frames = s.size
    order_idx, m, lam = _hfs_plan(c0, cq, s, ph.order)
    big = order_idx.size
    um, ui = np.unique(m, return_inverse=True)
    ui = ui.reshape(-1)
    if 2 * um.size > frames:
        spec = _hfs_spectra(c0, cq, s, ph, scale=n)
        return sfft.ifft(spec, axis=-1, overwrite_x=True, workers=fft_workers(spec.size))
    rank = np.full(n, n + 1, dtype=np.int64)
    rank[order_idx] = np.arange(big)
    spec = np.where(rank[None, :] < um[:, None], (cq * n)[None, :], (c0 * n)[None, :])
    spec[:, 0] = 0.0
    # B_m of each run: a few rows, not worth waking FFT threads for
    workers = -1 if spec.size >= 1 << 18 else 1
    shapes = sfft.ifft(spec, axis=-1, overwrite_x=True, workers=workers)
    basis = hfs_basis(shapes, n, order_idx[np.minimum(um, big - 1)])
    gamma = np.where(m < big, 1.0 - _alpha(lam, ph.alpha), 0.0)
    st = _translation_progress(s, ph.translation)
    shift = c0[0] + st * (cq[0] - c0[0])
    coef = hfs_coefficients(c0, cq, order_idx[np.minimum(m, big - 1)], gamma, shift)
    out = np.empty((frames, n), dtype=complex)
    flat = out.view(float)
    run_end = np.concatenate((np.flatnonzero(np.diff(ui)) + 1, [frames]))[ui]
    rows = max(1, _BLAS_SERIAL_MNK // (5 * 2 * n))

    a = 0
    while a < frames:
        b = min(a + rows, int(run_end[a]))
        np.matmul(coef[a:b], basis[ui[a]], out=flat[a:b])
        a = b
    return out


def _hfs_incremental(c0, cq, z0, s, ph: _Phase) -> np.ndarray:
    """HFS vertices by the paper's incremental update (§3.4, docs/math.md §9).

    ``z_q = z_{q−1} + Σ_changed (c_q(k) − c_{q−1}(k)) e^{2πi·kn/N}``: O(N·changed) a frame.
    """
    n = c0.size
    order_idx, m, lam = _hfs_plan(c0, cq, s, ph.order)
    al = _alpha(lam, ph.alpha)
    st = _translation_progress(s, ph.translation)
    nvec = np.arange(n)
    w = _roots(n)
    out = np.empty((s.size, n), dtype=complex)
    out[0] = z0
    cur = c0.copy()
    big = order_idx.size
    for q in range(1, s.size):
        z = out[q - 1].copy()
        lo = max(int(m[q - 1]), 0)
        hi = min(int(m[q]) + 1, big)
        ks = order_idx[lo:hi]
        new = cq[ks].copy()
        if m[q] < big:
            new[-1] = al[q] * c0[ks[-1]] + (1 - al[q]) * cq[ks[-1]]
        delta = new - cur[ks]
        nz = delta != 0
        if nz.any():
            ks, delta = ks[nz], delta[nz]
            z += delta @ w[(ks[:, None] * nvec[None, :]) % n]
            cur[ks] = new[nz]
        c00 = c0[0] + st[q] * (cq[0] - c0[0])
        z += c00 - cur[0]
        cur[0] = c00
        out[q] = z
    return out
