"""Shape interpolation through Fourier descriptors (paper §3, docs/math.md §5-9).

Modes (the rows of :data:`fdstudio.core.modes.MODE_TABLE`): ``"linear"`` (eq. 3-4),
``"hfs"`` (high-frequency substitution, §3.2), ``"cast"`` (casting through low-passed
shapes, §3.3), ``"polar"`` (beyond the paper: amplitude and unwrapped phase of each c(k)
interpolated apart — the frequency-domain cousin of GSAP MorphSVG's "rotational" type)
and ``"auto"`` (:mod:`fdstudio.core.auto`: the best of a fixed set of settings).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import scipy.fft as sfft

from .curves import Alignment, apply_alignment
from .descriptors import descriptors, fft_workers, frequencies, hfs_order, lowpass, synthesize
from .laws import check_ratio, progress
from .modes import MODE_TABLE, MODES, PHASE_MODES, mode_spec

__all__ = [
    "MODES",
    "interpolate",
    "interpolate_descriptors",
    "default_phases",
    "hfs_frame",
]

_TRANSLATIONS = ("law", "uniform")
_ORDERS = ("high-first", "low-first")
_ALPHAS = ("complex", "real")
_SYNTHESIS = ("batched", "incremental")


@dataclass(frozen=True)
class _Phase:
    mode: str
    law: str
    ratio: float
    points: tuple | None
    translation: str
    order: str
    alpha: str


def default_phases(frames: int) -> tuple[int, int, int]:
    """Phase lengths Q1, Q2, Q3 in the paper's Fig. 3 proportion 8 : 3 : 8."""
    q = int(frames)
    if q < 3:
        raise ValueError("casting needs Q >= 3 (three phases of at least one step)")
    q2 = max(1, round(q * 3 / 19))
    q1 = max(1, (q - q2) // 2)
    q3 = q - q1 - q2
    if q3 < 1:
        q1, q2, q3 = 1, q - 2, 1
    return q1, q2, q3


def _check_choice(name: str, value, allowed) -> None:
    if value not in allowed:
        raise ValueError(f"unknown {name} {value!r}; choose one of {', '.join(allowed)}")


def _translation_progress(s: np.ndarray, translation: str) -> np.ndarray:
    if translation == "law":
        return s
    return np.linspace(0.0, 1.0, s.size)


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
    c = np.array(c0, dtype=complex)
    left = float(budget)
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


#: Polar mode: a component below POLAR_TAU·max_k≠0 |c(k)| at one end has no phase of its
#: own (docs/math.md §13); rounding noise there (1e-17 after translating by 1e-15) would
#: otherwise set the direction it spins in.
POLAR_TAU = 1e-9


def _negligible(a: np.ndarray) -> np.ndarray:
    top = float(a[1:].max()) if a.size > 1 else 0.0
    small = a <= POLAR_TAU * top
    small[0] = False  # c(0) is position, interpolated apart
    return small


def _polar_spectra(c0, cq, s, ph: _Phase, scale: float = 1.0) -> np.ndarray:
    a0, aq = np.abs(c0), np.abs(cq)
    small0, smallq = _negligible(a0), _negligible(aq)
    th0 = np.angle(c0)
    # phase turn per k, unwrapped about the shapes' overall rotation so that a rigid
    # rotation turns every component by the same angle (no half the spectrum going
    # the other way round at ±π)
    k = slice(1, None)
    weight = np.conj(c0[k]) * cq[k]
    phi = float(np.angle(weight.sum())) if weight.size else 0.0
    raw = np.angle(cq * np.conj(c0))
    turn = phi + np.angle(np.exp(1j * (raw - phi)))
    # where one end is negligible its phase is noise: take the other end's, and grow or
    # shrink the component without spinning
    th0 = np.where(small0, np.angle(cq), th0)
    turn = np.where(small0 | smallq, 0.0, turn)
    amp = (1 - s)[:, None] * a0[None, :] + s[:, None] * aq[None, :]
    out = (scale * amp) * np.exp(1j * (th0[None, :] + s[:, None] * turn[None, :]))
    st = _translation_progress(s, ph.translation)
    out[:, 0] = scale * (c0[0] + st * (cq[0] - c0[0]))
    return out


def _linear_spectra(c0, cq, s, ph: _Phase, scale: float = 1.0) -> np.ndarray:
    out = scale * ((1 - s)[:, None] * c0[None, :] + s[:, None] * cq[None, :])
    st = _translation_progress(s, ph.translation)
    out[:, 0] = scale * (c0[0] + st * (cq[0] - c0[0]))
    return out


#: The spectra function of every mode that may run a casting phase (``PHASE_MODES`` of
#: :mod:`fdstudio.core.modes`); a new such mode adds its function here and its row there.
_PHASE_SPECTRA = {
    "linear": _linear_spectra,
    "hfs": _hfs_spectra,
    "polar": _polar_spectra,
}


def _phase_spectra(c0, cq, frames, ph: _Phase, scale=1.0) -> np.ndarray:
    s = progress(frames, ph.law, ph.ratio, ph.points)
    return _PHASE_SPECTRA[ph.mode](c0, cq, s, ph, scale)


def _tuple3(value, name, default):
    if value is None:
        return (default,) * 3
    if isinstance(value, str | int | float):
        return (value,) * 3
    value = tuple(value)
    if len(value) != 3:
        raise ValueError(f"{name} takes three values, one per casting phase")
    return value


_OPTIONS = {
    "law", "ratio", "points", "order", "alpha", "translation", "nu", "phases",
    "phase_modes", "phase_laws", "phase_ratios", "synthesis", "shift", "reverse", "frame_nu",
    "vary_nu", "reindex",
}
#: What ``mode="auto"`` takes: the law, how c(0) moves, whether it may go past its fixed
#: candidates (``vary_nu``) and whether it may re-index the end shape (``reindex``); it
#: chooses everything else.
AUTO_OPTIONS = frozenset({"law", "ratio", "points", "translation", "vary_nu", "reindex"})
#: The options only ``mode="auto"`` reads.
_AUTO_ONLY = ("vary_nu", "reindex")


def _frame_nu(frames: int, options) -> tuple[np.ndarray, np.ndarray] | None:
    """(rows, ν of each row) of the ``frame_nu`` option, validated; None when absent."""
    value = options.get("frame_nu")
    if value is None:
        return None
    try:
        items = list(value)
    except TypeError:
        raise ValueError("frame_nu must be a list of Q + 1 cut-offs (null: untouched)") from None
    if len(items) != frames + 1:
        raise ValueError(f"frame_nu needs one entry a frame, Q + 1 = {frames + 1}, got "
                         f"{len(items)}")
    if items[0] is not None or items[-1] is not None:
        raise ValueError("frame_nu must leave the end frames untouched (null first and last)")
    rows, nus = [], []
    for q, v in enumerate(items):
        if v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
            raise ValueError(f"frame_nu[{q}] must be a number > 0 or null, got {v!r}")
        if not np.isfinite(v) or v <= 0:
            raise ValueError(f"frame_nu[{q}] must be a finite number > 0, got {v!r}")
        rows.append(q)
        nus.append(float(v))
    return np.array(rows, dtype=np.int64), np.array(nus)


def _frame_nu_weights(n: int, nus: np.ndarray) -> np.ndarray:
    """exp(−(k² − 1)/(2ν²)) for |k| ≥ 1, 1 at k = 0: c(0) and c(±1) are kept."""
    k2 = frequencies(n).astype(float) ** 2
    return np.exp(-np.maximum(k2 - 1.0, 0.0)[None, :] / (2.0 * nus[:, None] ** 2))


def _reindex(options) -> Alignment | None:
    """The end shape's re-indexing asked by ``shift`` / ``reverse`` (None: as given)."""
    shift = options.get("shift", 0)
    rev = options.get("reverse", False)
    if isinstance(shift, bool) or not isinstance(shift, int | np.integer):
        raise ValueError(f"shift must be a whole number (a start-vertex shift), got {shift!r}")
    if not isinstance(rev, bool | np.bool_):
        raise ValueError(f"reverse must be true or false, got {rev!r}")
    if shift == 0 and not rev:
        return None
    return Alignment(int(shift), bool(rev), 0.0)


def _check_n(n: int, what: str) -> None:
    if n < 3:
        raise ValueError(f"{what} need at least 3 vertices (N >= 3), got N = {n}")


def _parse(frames, mode, options):
    unknown = set(options) - _OPTIONS
    if unknown:
        raise TypeError(f"unknown option(s): {', '.join(sorted(unknown))}")
    _check_choice("mode", mode, MODES)
    if mode != "auto":
        for name in _AUTO_ONLY:
            if name in options:
                raise ValueError(f"{name} only applies to mode 'auto', not {mode!r}")
    if mode == "auto":
        chosen = set(options) - AUTO_OPTIONS
        if chosen:
            raise ValueError(
                f"mode 'auto' chooses {', '.join(sorted(chosen))} itself; it takes only "
                f"{', '.join(sorted(AUTO_OPTIONS))}"
            )
    frames = int(frames)
    if frames < 1:
        raise ValueError("Q (frames) must be at least 1")
    base = _Phase(
        mode=mode,
        law=options.get("law", "uniform"),
        ratio=check_ratio(options.get("ratio", 3.0)),
        points=tuple(map(tuple, options["points"])) if options.get("points") is not None else None,
        translation=options.get("translation", "law"),
        order=options.get("order", "high-first"),
        alpha=options.get("alpha", "complex"),
    )
    _check_choice("translation", base.translation, _TRANSLATIONS)
    _check_choice("substitution order", base.order, _ORDERS)
    _check_choice("alpha", base.alpha, _ALPHAS)
    synthesis = options.get("synthesis", "batched")
    _check_choice("synthesis", synthesis, _SYNTHESIS)
    if synthesis != "batched" and "synthesis" not in mode_spec(mode).params:
        able = [m.name for m in MODE_TABLE if "synthesis" in m.params]
        raise ValueError(
            f"synthesis={synthesis!r} only applies to mode {' or '.join(map(repr, able))}, "
            f"not {mode!r}"
        )
    progress(frames, base.law, base.ratio, base.points)  # validate the law early
    return frames, base


def _cast_plan(c0, cq, frames, base: _Phase, options):
    nu = int(options.get("nu", 6))
    if nu < 1:
        raise ValueError("the cut-off ν must be at least 1")
    phases = options.get("phases")
    phases = default_phases(frames) if phases is None else tuple(int(p) for p in phases)
    if len(phases) != 3 or min(phases) < 1:
        raise ValueError("casting needs three phase lengths Q1, Q2, Q3, each at least 1")
    if sum(phases) != frames:
        raise ValueError(f"Q1 + Q2 + Q3 = {sum(phases)} must equal Q = {frames}")
    modes = _tuple3(options.get("phase_modes"), "phase_modes", None)
    if modes == (None,) * 3:
        modes = ("hfs", "linear", "hfs")
    laws = _tuple3(options.get("phase_laws"), "phase_laws", base.law)
    ratios = _tuple3(options.get("phase_ratios"), "phase_ratios", base.ratio)
    phs = []
    for md, lw, r in zip(modes, laws, ratios, strict=True):
        _check_choice("phase mode", md, PHASE_MODES)
        ph = _Phase(md, lw, check_ratio(r), base.points, base.translation, base.order, base.alpha)
        phs.append(ph)
    c0c, cqc = lowpass(c0, nu), lowpass(cq, nu)
    ends = [(c0, c0c), (c0c, cqc), (cqc, cq)]
    return phases, phs, ends


def interpolate_descriptors(c0, cq, frames: int, mode: str = "linear", **options) -> np.ndarray:
    """Descriptor sequence ``c_q``, q = 0 … Q, shape (Q + 1, N); see :func:`interpolate`."""
    c0 = np.asarray(c0, dtype=complex)
    cq = np.asarray(cq, dtype=complex)
    if c0.shape != cq.shape or c0.ndim != 1:
        raise ValueError(f"both spectra need the same N, got {c0.shape} and {cq.shape}")
    _check_n(c0.size, "the spectra")
    frames, base = _parse(frames, mode, options)
    if mode == "auto":
        # auto scores polygons: choose on the synthesised shapes, then run its choice here
        from .auto import choose

        chosen = dict(choose(synthesize(c0), synthesize(cq), frames, **options)[1])
        return interpolate_descriptors(c0, cq, frames, **chosen)
    align = _reindex(options)
    if align is not None:
        cq = descriptors(apply_alignment(synthesize(cq), align))
    if mode != "cast":
        out = _phase_spectra(c0, cq, frames, base)
    else:
        phases, phs, ends = _cast_plan(c0, cq, frames, base, options)
        parts = [
            _phase_spectra(a, b, qn, ph)[(1 if i else 0):]
            for i, (qn, ph, (a, b)) in enumerate(zip(phases, phs, ends, strict=True))
        ]
        out = np.concatenate(parts)
    soft = _frame_nu(frames, options)
    if soft is not None:
        out[soft[0]] *= _frame_nu_weights(out.shape[1], soft[1])
    out[0] = c0
    out[-1] = cq
    return out


def interpolate(z0, zq, frames: int, mode: str = "linear", **options) -> np.ndarray:
    """Interpolate two closed polygons of the same N through their descriptors.

    Parameters
    ----------
    z0, zq : complex arrays (N,), the start and end shapes (matched: same N, direction
        and start vertex — see :func:`fdstudio.core.match_pair`).
    frames : Q, the number of steps; the result has Q + 1 frames.
    mode : ``"linear"`` (eq. 3-4), ``"hfs"`` (§3.2), ``"cast"`` (§3.3), ``"polar"``
        (docs/math.md §13) or ``"auto"`` (see below); :data:`MODES`.
    law, ratio, points : the progress law (docs/math.md §4; see :func:`progress`).
    order : HFS substitution order, ``"high-first"`` (the paper) or ``"low-first"``.
    alpha : HFS partial-component factor, ``"complex"`` (the paper's semicircle, the
        default, exact distance law) or ``"real"`` (straight line).
    translation : how c(0) moves: ``"law"`` (with s(q), docs/math.md §5) or ``"uniform"``.
    nu, phases, phase_modes, phase_laws, phase_ratios : casting's cut-off ν, its
        (Q1, Q2, Q3), and each phase's mode and law (default HFS, linear, HFS).
    synthesis : ``"batched"`` (one threaded inverse FFT of all frames, default — it
        measures faster, see benchmarks) or ``"incremental"`` (the paper's §3.4
        update, HFS only).
    frame_nu : optional list of Q + 1 soft cut-offs, ``None`` (JSON null) for a frame left
        as it is: frame q's components are multiplied by ``exp(−(k² − 1)/(2ν_q²))`` for
        ``|k| ≥ 1`` (c(0) and c(±1) kept), smoothing that frame's detail above about
        ν_q. The end frames must be ``None`` (they stay exact). A cut-off that varies
        along the sequence, beyond any fixed setting; ``auto`` with ``vary_nu`` uses it.
    shift, reverse : re-index the end shape first, ``zq' = apply_alignment(zq,
        Alignment(shift, reverse, 0))`` (``zq`` run backwards when ``reverse``, then its
        start vertex moved by ``shift``): the same polygon with another correspondence.
        Default 0 and False, the shapes as given. ``auto`` chooses among these.

    ``mode="auto"`` (:func:`fdstudio.core.auto.choose`) takes only ``law``, ``ratio``,
    ``points``, ``translation``, ``vary_nu`` and ``reindex``, tries a small fixed set of
    modes, parameters and start shifts (none with ``reindex=False``: the end shape kept as
    given, as compound shapes and keyframes do), and returns the best sequence; ``choose``
    also gives the settings it picked, which passed back here give the same frames exactly.

    Returns
    -------
    z : complex array (Q + 1, N); frame 0 is ``z0`` and frame Q is ``zq`` (re-indexed by
    ``shift`` / ``reverse`` when given) exactly.
    """
    z0 = np.asarray(z0, dtype=complex)
    zq = np.asarray(zq, dtype=complex)
    if z0.shape != zq.shape or z0.ndim != 1:
        raise ValueError(
            f"both shapes need the same number of vertices, got {z0.shape} and {zq.shape}"
        )
    _check_n(z0.size, "the shapes")
    frames, base = _parse(frames, mode, options)
    if mode == "auto":
        from .auto import choose  # auto calls back into this module

        return choose(z0, zq, frames, **options)[0]
    align = _reindex(options)
    if align is not None:
        zq = apply_alignment(zq, align)
    n = z0.size
    if mode == "linear" and base.translation == "law":
        s = progress(frames, base.law, base.ratio, base.points)
        out = z0[None, :] + s[:, None] * (zq - z0)[None, :]  # eq. (4)
    elif mode == "hfs" and options.get("synthesis") == "incremental":
        s = progress(frames, base.law, base.ratio, base.points)
        out = _hfs_incremental(descriptors(z0), descriptors(zq), z0, s, base)
    else:
        c0, cq = descriptors(z0), descriptors(zq)
        if mode == "hfs":
            s = progress(frames, base.law, base.ratio, base.points)
            out = _hfs_vertices(c0, cq, s, base)
        elif mode != "cast":
            spec = _phase_spectra(c0, cq, frames, base, scale=n)
            out = sfft.ifft(spec, axis=-1, overwrite_x=True, workers=fft_workers(spec.size))
        else:
            phases, phs, ends = _cast_plan(c0, cq, frames, base, options)
            out = np.empty((frames + 1, n), dtype=complex)
            row = 0
            for i, (qn, ph, (a, b)) in enumerate(zip(phases, phs, ends, strict=True)):
                spec = _phase_spectra(a, b, qn, ph, scale=n)
                part = sfft.ifft(spec, axis=-1, overwrite_x=True,
                                 workers=fft_workers(spec.size))
                start = 1 if i else 0
                out[row : row + qn + 1 - start] = part[start:]
                row += qn + 1 - start
            # frames Q1 and Q1+Q2 are exactly the cast replications (docs/math.md §8)
            q1 = phases[0]
            out[q1] = sfft.ifft(ends[1][0] * n)
            out[q1 + phases[1]] = sfft.ifft(ends[1][1] * n)
    soft = _frame_nu(frames, options)
    if soft is not None and soft[0].size:
        rows = soft[0]
        workers = fft_workers(rows.size * n)
        spec = sfft.fft(out[rows], axis=-1, workers=workers) * _frame_nu_weights(n, soft[1])
        out[rows] = sfft.ifft(spec, axis=-1, overwrite_x=True, workers=workers)
    out[0] = z0
    out[-1] = zq
    return out


def phase_bounds(frames: int, phases: Sequence[int] | None) -> tuple[int, int]:
    """Frame indices of z'0 and z'Q in a casting sequence."""
    p = default_phases(frames) if phases is None else tuple(phases)
    return p[0], p[0] + p[1]
