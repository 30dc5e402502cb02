"""Fourier descriptors of closed polygons (paper eq. 1-2, docs/math.md §2-3).

Conventions: vertices are counted from 0, ``c = fft(z) / N`` is kept in FFT order, so
``c[k]`` is c(k) for negative k too (Python indexing).
"""

from __future__ import annotations

import numpy as np
import scipy.fft as sfft

from . import valid

__all__ = [
    "descriptors",
    "synthesize",
    "frequencies",
    "lowpass",
    "distance",
    "keep_largest",
    "hfs_order",
    "fft_workers",
]


#: Below this many samples a batched FFT runs on one thread: waking scipy's workers costs
#: more than the transform (measured 0.17 ms for 21 × 256 on a busy 2-core machine).
_THREADED_SAMPLES = 1 << 16


def fft_workers(size: int | None = None) -> int:
    """Threads for a batched FFT of ``size`` samples: all cores (scipy.fft releases the
    GIL), or one for a small batch (``size`` below 65 536)."""
    if size is not None and size < _THREADED_SAMPLES:
        return 1
    return -1


def descriptors(z: np.ndarray) -> np.ndarray:
    """Fourier descriptors of a closed polygon (paper eq. 1).

    Parameters
    ----------
    z : complex array, shape (N,) or (..., N)
        Vertices ``x + iy``, counted from 0.

    Returns
    -------
    c : complex array, same shape
        ``c(k) = (1/N) Σ_i z[i] e^{-2πi·ik/N}`` in FFT order.
    """
    z = valid.coordinates("z", z)
    n = z.shape[-1]
    return sfft.fft(z, axis=-1, workers=fft_workers(z.size)) / n


def synthesize(c: np.ndarray) -> np.ndarray:
    """Vertices from descriptors (paper eq. 2): ``z = N · ifft(c)``.

    Works on one spectrum (N,) or a batch (..., N).
    """
    c = valid.spectrum("c", c)
    n = c.shape[-1]
    return sfft.ifft(c, axis=-1, workers=fft_workers(c.size)) * n


def frequencies(n: int) -> np.ndarray:
    """The signed frequency k of each FFT-order slot for N vertices.

    Even N: ``-N/2+1 … N/2``; odd N: ``-(N-1)/2 … (N-1)/2`` (docs/math.md §2). Returned in
    FFT order, so ``frequencies(n)[j]`` is the k stored at ``c[j]``.
    """
    n = valid.count("N", n, 1, valid.MAX_SAMPLES)
    k = np.arange(n)
    k[k > n // 2] -= n
    return k


def lowpass(c: np.ndarray, nu: int) -> np.ndarray:
    """The cast replication (§3.3): keep ``|k| <= nu``, zero beyond.

    Parameters
    ----------
    c : complex array (..., N)
    nu : int, cut-off frequency, ``nu >= 0``.
    """
    c = valid.spectrum("c", c)
    nu = valid.count("nu", nu)
    if nu < 0:
        raise ValueError("the cut-off ν (nu) must be >= 0")
    k = frequencies(c.shape[-1])
    return np.where(np.abs(k) <= nu, c, 0)


def keep_largest(c: np.ndarray, count: int, keep_position: bool = True) -> np.ndarray:
    """Keep the ``count`` components of largest |c(k)| (c(0) kept apart when asked)."""
    c = valid.spectrum("c", c)
    count = max(0, valid.count("count", count))
    out = np.zeros_like(c)
    mag = np.abs(c).copy()
    if keep_position:
        out[0] = c[0]
        mag[0] = -1.0
    if count:
        idx = np.argsort(-mag, kind="stable")[:count]
        idx = idx[mag[idx] >= 0]
        out[idx] = c[idx]
    return out


def distance(a: np.ndarray, b: np.ndarray, include_position: bool = False) -> float | np.ndarray:
    """The shape distance ``d(c, c') = Σ_{k≠0} |c(k) − c'(k)|²`` of two spectra (docs/math.md §3).

    c(0), the position, is left out, as every interpolation budget (D, δ) is; pass
    ``include_position=True`` for the full sum ``Σ_k``. Parseval holds for the full sum,
    ``Σ_i |z[i] − z'[i]|² = N · Σ_k |c(k) − c'(k)|²``, so ``N · d(c, c')`` equals
    ``Σ_i |z[i] − z'[i]|²`` only when the two centroids coincide (in general it is that
    sum minus ``N·|c(0) − c'(0)|²``).
    """
    diff = np.abs(valid.spectrum("a", a) - valid.spectrum("b", b)) ** 2
    if not include_position:
        diff = diff[..., 1:]
    return diff.sum(axis=-1)


def hfs_order(n: int, low_first: bool = False) -> np.ndarray:
    """FFT-order indices of the substitution order for HFS, c(0) excluded (docs/math.md §7).

    Descending |k| and, at equal |k|, the negative one first:
    ``N/2, −(N/2−1), N/2−1, …, −1, 1`` (odd N starts ``−(N−1)/2, (N−1)/2``).
    ``low_first`` reverses it (an option beyond the paper).
    """
    k = frequencies(valid.count("N", n, 1, valid.MAX_SAMPLES))
    idx = np.arange(1, n)
    kk = k[idx]
    # sort by -|k|, then negative before positive
    order = idx[np.lexsort((kk > 0, -np.abs(kk)))]
    if low_first:
        order = order[::-1].copy()
    return order
