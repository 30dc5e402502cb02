"""Shape interpolation through Fourier descriptors (paper §3, docs/math.md §5-9).

Modes (the rows of :data:`fdstudio.core.modes.MODE_TABLE`): ``"linear"`` (eq. 3-4),
``"hfs"`` (high-frequency substitution, §3.2), ``"cast"`` (casting through low-passed
shapes, §3.3), ``"polar"`` (beyond the paper: amplitude and unwrapped phase of each c(k)
interpolated apart — the frequency-domain cousin of GSAP MorphSVG's "rotational" type)
and ``"auto"`` (:mod:`fdstudio.core.auto`: the best of a fixed set of settings).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .area_ramp import pop_area, ramp_areas
from .auto import choose
from .descriptors import descriptors, synthesize
from .hfs import hfs_frame
from .laws import progress
from .modes import MODES
from .pacing import pace, pop_pacing
from .phase import default_phases
from .sequences import (
    _prepare_shapes,
    _prepare_spectra,
    fixed_descriptors,
    fixed_frames,
)

__all__ = [
    "MODES",
    "interpolate",
    "interpolate_descriptors",
    "default_phases",
    "hfs_frame",
]


def interpolate_descriptors(c0, cq, frames: int, mode: str = "linear", **options) -> np.ndarray:
    """Descriptor sequence ``c_q``, q = 0 … Q, shape (Q + 1, N); see :func:`interpolate`."""
    pacing, area = pop_pacing(options), pop_area(options)
    if pacing == "visual" or area == "ramp":
        # the visual clock and the area ramp work on polygons: the descriptors of those
        # frames, the ends kept exactly (the end as given unless a shift or auto
        # re-indexed it)
        c0, cq, frames, _ = _prepare_spectra(c0, cq, frames, mode, options)
        zq = synthesize(cq)
        z = interpolate(synthesize(c0), zq, frames, mode, pacing=pacing, area=area,
                        **options)
        out = descriptors(z)
        out[0] = c0
        if z[-1].tobytes() == zq.tobytes():
            out[-1] = cq
        return out
    if mode == "auto":
        # auto scores polygons: choose on the synthesised shapes, then run its choice here
        c0, cq, frames, _ = _prepare_spectra(c0, cq, frames, mode, options)
        chosen = dict(choose(synthesize(c0), synthesize(cq), frames, **options)[1])
        return interpolate_descriptors(c0, cq, frames, **chosen)  # its clock too
    return fixed_descriptors(c0, cq, frames, mode, **options)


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
    cutoff : casting's cut-off (mode ``"cast"`` only): ``"sharp"`` (the paper's, keep
        ``|k| <= ν``, default) or ``"soft"`` — a Gaussian of width ν whose side phases are
        the heat flow of the keys and whose middle phase is ``phase_modes[1]`` (default
        polar), docs/math.md §8 (:mod:`fdstudio.core.soft_cast`).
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

    pacing : the clock the law runs on (docs/math.md §20): ``"descriptor"`` (the paper's,
        default) or ``"visual"`` — the same path re-timed so each step changes the filled
        area by ``s(q) − s(q−1)`` of the whole (:func:`fdstudio.core.pacing.pace`); the
        end frames stay exact. Any mode, ``auto`` too (its choice is then paced).
    area : what the in-betweens' filled area follows (docs/math.md §22): ``"path"`` (the
        path's own, default) or ``"ramp"`` — each in-between, after pacing, scaled about
        its area centroid onto the linear ramp ``(1 − s(q))·A(0) + s(q)·A(Q)``
        (:func:`fdstudio.core.area_ramp.ramp_areas`): a similarity, so no frame starts or
        stops crossing; the end frames stay exact. Any mode, ``auto`` too.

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
    pacing, area = pop_pacing(options), pop_area(options)
    if mode == "auto":
        z0, zq, frames, _, _ = _prepare_shapes(z0, zq, frames, mode, options)
        out, chosen, _ = choose(z0, zq, frames, **options)
        return settle_auto(z0, zq, int(frames), out, chosen, pacing, area, options)
    out = fixed_frames(z0, zq, frames, mode, **options)
    return _retimed(z0, zq, int(frames), out, {"mode": mode, **options}, pacing, area, options)


def _retimed(z0, zq, frames: int, out: np.ndarray, settings, pacing: str, area: str,
             law) -> np.ndarray:
    """``out`` (the frames of ``settings``) on the clock ``pacing``, then on the area
    ``area`` (docs/math.md §20, §22), the law read from ``law``."""
    if pacing == "visual":
        z0, zq = np.asarray(z0, dtype=complex), np.asarray(zq, dtype=complex)
        out = pace([z0], [zq], (0, z0.size), (False,), frames, settings, out,
                   law=law).frames
    if area == "ramp":
        s = progress(frames, law.get("law", "uniform"), law.get("ratio", 3.0),
                     law.get("points"))
        out = ramp_areas(out, s)
    return out


def settle_auto(z0, zq, frames: int, out: np.ndarray, chosen, pacing: str = "descriptor",
                area: str = "path", law=None) -> np.ndarray:
    """Auto's frames ``out`` (of its ``chosen`` settings) with a clock and an area asked
    on top (what ``interpolate(…, "auto", pacing=…, area=…)`` returns; the CLI too).

    Auto's choice holds its own clock and area (docs/math.md §21): nothing is applied
    twice. A visual clock asked where auto chose the paper's re-times its path (and
    auto's area ramp, if it chose one, is applied again after); a ramp asked where auto
    chose none scales its frames."""
    law = {} if law is None else law
    ramped = chosen.get("area", "path") == "ramp"
    if pacing == "visual" and chosen.get("pacing", "descriptor") == "visual":
        pacing = "descriptor"
    if ramped:
        area = "ramp" if pacing == "visual" else "path"
    return _retimed(z0, zq, frames, out, chosen, pacing, area, law)


def phase_bounds(frames: int, phases: Sequence[int] | None) -> tuple[int, int]:
    """Frame indices of z'0 and z'Q in a casting sequence."""
    p = default_phases(frames) if phases is None else tuple(phases)
    return p[0], p[0] + p[1]
