"""The fixed interpolation modes (docs/math.md §5-8, §13): linear, HFS, casting and polar,
for shapes (:func:`fixed_frames`) and for spectra (:func:`fixed_descriptors`), with the
parsing of their options. ``auto`` (:mod:`fdstudio.core.auto`) chooses among these, and
:func:`fdstudio.core.interpolate.interpolate` is the one entry point for all of them.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import scipy.fft as sfft

from . import valid
from .curves import Alignment, apply_alignment
from .descriptors import descriptors, fft_workers, frequencies, lowpass, synthesize
from .hfs import _hfs_incremental, _hfs_spectra, _hfs_vertices
from .laws import check_ratio, progress
from .modes import MODE_TABLE, MODES, PHASE_MODES, mode_spec
from .phase import (
    _ALPHAS,
    _ORDERS,
    _SYNTHESIS,
    _TRANSLATIONS,
    _check_choice,
    _Phase,
    _translation_progress,
    default_phases,
)
from .soft_cast import check_cutoff, side_spectra, soft_weights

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


def _phase_spectra(c0, cq, frames, ph: _Phase, scale=1.0, s=None) -> np.ndarray:
    if s is None:
        s = progress(frames, ph.law, ph.ratio, ph.points)
    return _PHASE_SPECTRA[ph.mode](c0, cq, s, ph, scale)


def check_window(window) -> tuple[float, float]:
    """A contour pair's time window ``(a, b)`` (docs/math.md §14, staggered contours):
    two finite numbers with 0 <= a < b <= 1, or ``ValueError``."""
    try:
        a, b = (float(v) for v in window)
    except (TypeError, ValueError):
        raise ValueError("window must be two numbers (a, b) with 0 <= a < b <= 1, got "
                         f"{valid.shown(window)}") from None
    if any(isinstance(v, bool) for v in window) or not (0.0 <= a < b <= 1.0):
        raise ValueError("window must be two numbers (a, b) with 0 <= a < b <= 1, got "
                         f"{valid.shown(window)}")
    return a, b


def _windowed(s: np.ndarray, options) -> np.ndarray:
    """The law's progress ``s`` through the pair's ``window`` (a, b): it holds its start
    until s = a, runs as ``(s − a)/(b − a)`` and holds its end from s = b (docs/math.md
    §14). No window: ``s`` itself."""
    window = options.get("window")
    if window is None:
        return s
    a, b = check_window(window)
    if a == 0.0 and b == 1.0:
        return s
    w = np.clip((s - a) / (b - a), 0.0, 1.0)
    w[0], w[-1] = 0.0, 1.0
    return w


def _tuple3(value, name, default):
    if value is None:
        return (default,) * 3
    if isinstance(value, str | int | float):
        return (value,) * 3
    try:
        value = tuple(value)
    except TypeError:
        raise ValueError(f"{name} takes three values, one per casting phase") from None
    if len(value) != 3:
        raise ValueError(f"{name} takes three values, one per casting phase")
    return value


_OPTIONS = {
    "law", "ratio", "points", "order", "alpha", "translation", "nu", "phases",
    "phase_modes", "phase_laws", "phase_ratios", "synthesis", "shift", "reverse", "frame_nu",
    "vary_nu", "reindex", "cutoff", "scoring", "window",
}
#: What ``mode="auto"`` takes: the law, how c(0) moves, whether it may go past its fixed
#: candidates (``vary_nu``) and whether it may re-index the end shape (``reindex``); it
#: chooses everything else.
AUTO_OPTIONS = frozenset({"law", "ratio", "points", "translation", "vary_nu", "reindex",
                          "scoring"})
#: The options only ``mode="auto"`` reads.
_AUTO_ONLY = ("vary_nu", "reindex", "scoring")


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
            raise ValueError(f"frame_nu[{q}] must be a number > 0 or null, got {valid.shown(v)}")
        if not np.isfinite(v) or v <= 0:
            raise ValueError(f"frame_nu[{q}] must be a finite number > 0, got {valid.shown(v)}")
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
        raise ValueError("shift must be a whole number (a start-vertex shift), got "
                         f"{valid.shown(shift)}")
    if not isinstance(rev, bool | np.bool_):
        raise ValueError(f"reverse must be true or false, got {valid.shown(rev)}")
    if shift == 0 and not rev:
        return None
    return Alignment(int(shift), bool(rev), 0.0)


def _check_n(n: int, what: str) -> None:
    if n < 3:
        raise ValueError(f"{what} need at least 3 vertices (N >= 3), got N = {n}")


def _check_frames(frames, n: int) -> None:
    """Q a whole number >= 1 whose Q + 1 frames of N vertices fit the sample budget."""
    q = valid.count("frames", frames)
    if q < 1:
        raise ValueError("Q (frames) must be at least 1")
    valid.frame_budget("frames", q, n)


def _parse(frames, mode, options):
    unknown = set(options) - _OPTIONS
    if unknown:
        raise TypeError(f"unknown option(s): {', '.join(sorted(unknown))}")
    _check_choice("mode", mode, MODES)
    if mode != "auto":
        for name in _AUTO_ONLY:
            if name in options:
                raise ValueError(f"{name} only applies to mode 'auto', not {valid.shown(mode)}")
    if "cutoff" in options and mode != "cast":
        raise ValueError(f"cutoff only applies to mode 'cast', not {valid.shown(mode)}")
    if options.get("window") is not None and mode != "auto":  # auto chooses windows
        check_window(options["window"])
        if mode == "cast":
            raise ValueError("window re-times one contour pair's progress: it applies to "
                             f"modes 'linear', 'hfs' and 'polar', not {valid.shown(mode)}")
        if options.get("translation", "law") != "law":
            raise ValueError("window re-times the law's progress, c(0) with it: it takes "
                             "translation 'law'")
    if mode == "auto":
        chosen = set(options) - AUTO_OPTIONS
        if chosen:
            raise ValueError(
                f"mode 'auto' chooses {', '.join(sorted(chosen))} itself; it takes only "
                f"{', '.join(sorted(AUTO_OPTIONS))}"
            )
    frames = valid.count("frames", frames)
    if frames < 1:
        raise ValueError("Q (frames) must be at least 1")
    base = _Phase(
        mode=mode,
        law=options.get("law", "uniform"),
        ratio=check_ratio(options.get("ratio", 3.0)),
        points=_law_points(options.get("points")),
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
            f"synthesis={valid.shown(synthesis)} only applies to mode "
            f"{' or '.join(map(repr, able))}, not {valid.shown(mode)}"
        )
    progress(frames, base.law, base.ratio, base.points)  # validate the law early
    return frames, base


def _law_points(points) -> tuple | None:
    """The ``points`` of a user-drawn law as a tuple of pairs (``progress`` checks them)."""
    if points is None:
        return None
    try:
        return tuple(map(tuple, points))
    except TypeError:
        raise ValueError("a user-drawn law's points must be a list of (t, s) pairs") from None


def _phases_option(phases, frames: int) -> tuple[int, ...]:
    if phases is None:
        return default_phases(frames)
    try:
        items = list(phases)
    except TypeError:
        raise ValueError("phases must be three whole numbers Q1, Q2, Q3") from None
    return tuple(valid.count(f"phases[{i}]", p) for i, p in enumerate(items))


def _morph_phase(a, b, ph: _Phase) -> Callable[[int, float], np.ndarray]:
    """The spectra of one phase from a to b in its mode: (Qn, scale) → (Qn + 1, N)."""
    return lambda qn, scale: _phase_spectra(a, b, qn, ph, scale)


def _cast_plan(c0, cq, frames, base: _Phase, options):
    """Casting's three phases (docs/math.md §8): their lengths, a function per phase
    giving its (Qn + 1, N) spectra times ``scale``, and the two cast replications.

    ``cutoff="sharp"`` (the paper's) truncates to |k| <= ν and runs each phase in its
    ``phase_modes`` entry; ``cutoff="soft"`` weights by the Gaussian g_ν and runs the
    side phases as the heat flow of the key shape, ``phase_modes[1]`` (polar when the
    modes are not given) in the middle (:mod:`fdstudio.core.soft_cast`)."""
    nu = valid.count("nu", options.get("nu", 6))
    if nu < 1:
        raise ValueError("the cut-off ν must be at least 1")
    cutoff = check_cutoff(options.get("cutoff", "sharp"))
    phases = _phases_option(options.get("phases"), frames)
    if len(phases) != 3 or min(phases) < 1:
        raise ValueError("casting needs three phase lengths Q1, Q2, Q3, each at least 1")
    if sum(phases) != frames:
        raise ValueError(f"Q1 + Q2 + Q3 = {sum(phases)} must equal Q = {frames}")
    modes = _tuple3(options.get("phase_modes"), "phase_modes", None)
    if modes == (None,) * 3:
        modes = ("hfs", "linear", "hfs") if cutoff == "sharp" else ("hfs", "polar", "hfs")
    laws = _tuple3(options.get("phase_laws"), "phase_laws", base.law)
    ratios = _tuple3(options.get("phase_ratios"), "phase_ratios", base.ratio)
    phs = []
    for md, lw, r in zip(modes, laws, ratios, strict=True):
        _check_choice("phase mode", md, PHASE_MODES)
        ph = _Phase(md, lw, check_ratio(r), base.points, base.translation, base.order, base.alpha)
        phs.append(ph)
    funcs: list[Callable[[int, float], np.ndarray]]
    if cutoff == "sharp":
        c0c, cqc = lowpass(c0, nu), lowpass(cq, nu)
        ends = [(c0, c0c), (c0c, cqc), (cqc, cq)]
        funcs = [_morph_phase(a, b, ph) for (a, b), ph in zip(ends, phs, strict=True)]
    else:
        w = soft_weights(c0.size, nu)
        c0c, cqc = w * c0, w * cq
        funcs = [
            lambda qn, scale: side_spectra(c0, nu, qn, phs[0], False, scale),
            _morph_phase(c0c, cqc, phs[1]),
            lambda qn, scale: side_spectra(cq, nu, qn, phs[2], True, scale),
        ]
    return phases, funcs, (c0c, cqc)


def _prepare_shapes(z0, zq, frames, mode, options):
    """Both shapes as complex arrays of one N ≥ 3, and the parsed Q and base phase.

    Every check of docs/math.md §1 first, before anything the size of the frames is
    allocated: finite coordinates within ``MAX_COORDINATE``, Q a whole number, and
    (Q + 1)·N within the sample budget. A shape of zero extent is accepted: it is the
    point an unpaired contour grows from (§14)."""
    z0, top0 = valid.coordinates_top("z0", z0)
    zq, topq = valid.coordinates_top("zq", zq)
    if z0.shape != zq.shape or z0.ndim != 1:
        raise ValueError(
            f"both shapes need the same number of vertices, got {z0.shape} and {zq.shape}"
        )
    _check_n(z0.size, "the shapes")
    _check_frames(frames, z0.size)
    frames, base = _parse(frames, mode, options)
    return z0, zq, frames, base, valid.exponent_of(max(top0, topq))


def _prepare_spectra(c0, cq, frames, mode, options):
    """Both spectra as complex arrays of one N ≥ 3, and the parsed Q and base phase (the
    checks of :func:`_prepare_shapes`, on descriptors)."""
    c0 = valid.spectrum("c0", c0)
    cq = valid.spectrum("cq", cq)
    if c0.shape != cq.shape or c0.ndim != 1:
        raise ValueError(f"both spectra need the same N, got {c0.shape} and {cq.shape}")
    _check_n(c0.size, "the spectra")
    _check_frames(frames, c0.size)
    frames, base = _parse(frames, mode, options)
    return c0, cq, frames, base


def fixed_descriptors(c0, cq, frames: int, mode: str = "linear", **options) -> np.ndarray:
    """:func:`fdstudio.core.interpolate.interpolate_descriptors` for every mode but
    ``auto`` (which chooses among these)."""
    if mode == "auto":
        raise ValueError("auto chooses among the fixed modes: use interpolate_descriptors")
    c0, cq, frames, base = _prepare_spectra(c0, cq, frames, mode, options)
    k = valid.tiny_exponent(c0, cq)
    if k:  # docs/math.md §1: a tiny shape's squares would underflow; work in its units
        out = fixed_descriptors(valid.scaled(c0, k), valid.scaled(cq, k), frames, mode,
                                **options)
        return valid.scaled(out, -k)
    align = _reindex(options)
    if align is not None:
        cq = descriptors(apply_alignment(synthesize(cq), align))
    if mode != "cast":
        out = _phase_spectra(c0, cq, frames, base, s=_windowed(
            progress(frames, base.law, base.ratio, base.points), options))
    else:
        phases, funcs, cast = _cast_plan(c0, cq, frames, base, options)
        parts = [
            fn(qn, 1.0)[(1 if i else 0):]
            for i, (qn, fn) in enumerate(zip(phases, funcs, strict=True))
        ]
        out = np.concatenate(parts)
        if options.get("cutoff") == "soft":  # the casts exactly, whatever the middle mode
            out[phases[0]] = cast[0]
            out[phases[0] + phases[1]] = cast[1]
    soft = _frame_nu(frames, options)
    if soft is not None:
        out[soft[0]] *= _frame_nu_weights(out.shape[1], soft[1])
    out[0] = c0
    out[-1] = cq
    return out


def fixed_frames(z0, zq, frames: int, mode: str = "linear", **options) -> np.ndarray:
    """:func:`fdstudio.core.interpolate.interpolate` for every mode but ``auto`` (which
    chooses among these, :mod:`fdstudio.core.auto`)."""
    if mode == "auto":
        raise ValueError("auto chooses among the fixed modes: use interpolate")
    z0, zq, frames, base, k = _prepare_shapes(z0, zq, frames, mode, options)
    if k:  # docs/math.md §1: a tiny shape's squares would underflow; work in its units
        out = fixed_frames(valid.scaled(z0, k), valid.scaled(zq, k), frames, mode, **options)
        return valid.scaled(out, -k)
    align = _reindex(options)
    if align is not None:
        zq = apply_alignment(zq, align)
    n = z0.size
    if mode == "linear" and base.translation == "law":
        s = _windowed(progress(frames, base.law, base.ratio, base.points), options)
        out = z0[None, :] + s[:, None] * (zq - z0)[None, :]  # eq. (4)
    elif mode == "hfs" and options.get("synthesis") == "incremental":
        s = _windowed(progress(frames, base.law, base.ratio, base.points), options)
        out = _hfs_incremental(descriptors(z0), descriptors(zq), z0, s, base)
    else:
        c0, cq = descriptors(z0), descriptors(zq)
        if mode == "hfs":
            s = _windowed(progress(frames, base.law, base.ratio, base.points), options)
            out = _hfs_vertices(c0, cq, s, base)
        elif mode != "cast":
            spec = _phase_spectra(c0, cq, frames, base, scale=n, s=_windowed(
                progress(frames, base.law, base.ratio, base.points), options))
            out = sfft.ifft(spec, axis=-1, overwrite_x=True, workers=fft_workers(spec.size))
        else:
            phases, funcs, cast = _cast_plan(c0, cq, frames, base, options)
            out = np.empty((frames + 1, n), dtype=complex)
            row = 0
            for i, (qn, fn) in enumerate(zip(phases, funcs, strict=True)):
                spec = fn(qn, n)
                part = sfft.ifft(spec, axis=-1, overwrite_x=True,
                                 workers=fft_workers(spec.size))
                start = 1 if i else 0
                out[row : row + qn + 1 - start] = part[start:]
                row += qn + 1 - start
            # frames Q1 and Q1+Q2 are exactly the cast replications (docs/math.md §8)
            q1 = phases[0]
            out[q1] = sfft.ifft(cast[0] * n)
            out[q1 + phases[1]] = sfft.ifft(cast[1] * n)
    soft = _frame_nu(frames, options)
    if soft is not None and soft[0].size:
        rows = soft[0]
        workers = fft_workers(rows.size * n)
        spec = sfft.fft(out[rows], axis=-1, workers=workers) * _frame_nu_weights(n, soft[1])
        out[rows] = sfft.ifft(spec, axis=-1, overwrite_x=True, workers=workers)
    out[0] = z0
    out[-1] = zq
    return out
