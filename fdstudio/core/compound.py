"""Compound shapes: several closed contours with holes, matched and interpolated
(docs/math.md §14, §16) — the functions that take two shapes and give their frames.

Interpolating two shapes is done pair by pair: contours are matched
(:func:`match_contours`), the vertex budget is split by perimeter (:func:`budget`), each
pair is brought to one N with one direction and a matched start vertex (or resampled so
that its pins coincide, §16), and every mode of :func:`fdstudio.core.interpolate.interpolate`
runs per pair. A contour without a partner grows from, or shrinks to, a point. A pair of
shapes is the two-key chain of :mod:`.keyframes` (§15).

Frames of a compound shape are one complex array (F, N_total); contour j of every frame is
``frames[:, offsets[j]:offsets[j + 1]]`` and ``holes[j]`` says whether it is a hole.

The pieces, each its own module (re-exported here, so ``fdstudio.core.compound`` keeps its
names): :mod:`.shape` (:class:`Shape`, nesting, the normal form), :mod:`.matching`
(which contour becomes which, the budget, :class:`MatchedPair`), :mod:`.matched` (the
frames of a matched pair, ``auto``'s choice), :mod:`.pins` (§16), :mod:`.compound_hfs`
(HFS for many pairs at once), :mod:`.compound_quality` (filled area, crossings),
:mod:`.crossing` (crossing frames of a path, exactly in ``s`` for a linear one) and
:mod:`.crossing_check` (the crossing check of matching, §14).
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from .auto import Candidate
from .compound_quality import (
    CompoundQuality,
    compound_perimeters,
    compound_quality,
    contour_areas,
    crossing_counts,
    crossings,
    filled_areas,
)
from .crossing_check import path_crossing_frames
from .keyframes import match_chain
from .matched import choose_matched, interpolate_matched
from .matching import (
    CompoundFrames,
    MatchedPair,
    budget,
    match_contours,
    pair_weights,
)
from .pins import pin_resample
from .shape import MIN_CONTOUR_POINTS, Shape
from .shape import _winding as _winding  # tests reach it here, as before the split
from .valid_shapes import check_pair_request

__all__ = [
    "MIN_CONTOUR_POINTS",
    "Shape",
    "MatchedPair",
    "CompoundFrames",
    "CompoundQuality",
    "match_contours",
    "pair_weights",
    "budget",
    "pin_resample",
    "match_shapes",
    "interpolate_matched",
    "interpolate_shapes",
    "choose_matched",
    "choose_shapes",
    "contour_areas",
    "filled_areas",
    "compound_perimeters",
    "crossings",
    "crossing_counts",
    "path_crossing_frames",
    "compound_quality",
]

def match_shapes(
    a: Shape,
    b: Shape,
    total_points: int | None = None,
    pins=None,
    pairs: Sequence[tuple[int | None, int | None]] | None = None,
    align: bool = True,
    method: str = "arclength",
    frames: int | None = None,
) -> MatchedPair:
    """Match two compound shapes for interpolation (docs/math.md §10, §11, §14, §16).

    Parameters
    ----------
    a, b : the start and end shapes.
    total_points : the total vertex budget, split by perimeter (:func:`budget`); by
        default each pair takes the larger vertex count of its two contours (§10).
    pins : ``[((x0, y0), (x1, y1)), …]``, each given to the pair whose start contour
        passes nearest its first point, or ``{pair index: [pins]}``; a pinned pair is
        resampled by :func:`pin_resample` and its start vertex is not moved by alignment.
    pairs : contour pairs fixed by the user (see :func:`match_contours`).
    align : shift each end contour's start vertex to best match its start contour (§11).
    method : ``"arclength"`` or ``"pseudo"`` (§10).
    frames : the frame count Q the pair is interpolated with: the crossing check of the
        automatic pairing runs on a grid 8·Q steps (Q = 24 when not given; §14,
        :mod:`fdstudio.core.crossing_check`).
    """
    check_pair_request(a, b, total_points=total_points, pins=pins)  # docs/math.md §1
    chain = match_chain([a, b], total_points, pairs=[pairs], pins=[pins], align=align,
                        method=method, frames=None if frames is None else [frames])
    return chain.pair(0)


def interpolate_shapes(
    a: Shape,
    b: Shape,
    frames: int,
    mode: str = "linear",
    total_points: int | None = None,
    pins=None,
    pairs=None,
    align: bool = True,
    method: str = "arclength",
    **options,
) -> CompoundFrames:
    """Interpolate two compound shapes: :func:`match_shapes`, then :func:`interpolate_matched`.

    ``options`` are those of :func:`fdstudio.core.interpolate` (law, ratio, nu, phases …).
    ``mode="auto"`` chooses per contour pair (see :func:`choose_shapes` for the scores).

    Returns
    -------
    :class:`CompoundFrames`: frames (Q + 1, N_total), offsets (C + 1), holes (C), and with
    ``mode="auto"`` the settings each contour pair chose.
    """
    check_pair_request(a, b, frames, total_points, pins)  # docs/math.md §1, before matching
    matched = match_shapes(a, b, total_points, pins=pins, pairs=pairs, align=align,
                           method=method, frames=frames)
    return interpolate_matched(matched, frames, mode, **options)




def choose_shapes(
    a: Shape,
    b: Shape,
    frames: int,
    total_points: int | None = None,
    pins=None,
    pairs=None,
    align: bool = True,
    method: str = "arclength",
    **options,
) -> tuple[CompoundFrames, tuple[dict[str, Any], ...], tuple[list[Candidate], ...]]:
    """``auto`` on two compound shapes: :func:`match_shapes`, then :func:`choose_matched`.

    ``options``: ``law``, ``ratio``, ``points``, ``translation``, ``vary_nu``. Returns the
    frames (with ``settings``), the settings each contour pair chose, and each pair's
    table of candidates (best first).
    """
    check_pair_request(a, b, frames, total_points, pins)  # docs/math.md §1, before matching
    matched = match_shapes(a, b, total_points, pins=pins, pairs=pairs, align=align,
                           method=method, frames=frames)
    return choose_matched(matched, frames, **options)
