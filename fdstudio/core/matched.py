"""Frames of a matched compound pair (docs/math.md §14): every mode of
:func:`fdstudio.core.interpolate.interpolate` run per contour pair (linear and HFS in one
batch), and ``auto``'s choice per pair or for the whole shape.
"""

from __future__ import annotations

import inspect
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import valid
from .area_ramp import pop_area, ramp_areas
from .auto import Candidate, _sig, choose, choose_pairs
from .compound_hfs import hfs_frames
from .interpolate import interpolate
from .laws import progress
from .matching import CompoundFrames, MatchedPair
from .pacing import pace, pop_pacing
from .quality import sequence_score
from .relative_holes import local_pairs, outers, place, pop_holes, riding, split_holes
from .sequences import AUTO_OPTIONS, _parse

#: Whether :func:`fdstudio.core.auto.choose_pairs` scores whole-shape frames through a
#: ``place`` callable (then auto's two hole choices are compared on its own ranking).
_CHOOSE_PLACES = "place" in inspect.signature(choose_pairs).parameters

#: Options the batched compound paths read; any other option sends every pair through
#: :func:`interpolate` one by one.
_BATCHED_OPTIONS = {"law", "ratio", "points", "order", "alpha", "translation"}


def _auto_options(options) -> dict[str, Any]:
    """The options of compound ``auto``: auto's own, without re-indexing the end shape."""
    extra = set(options) - AUTO_OPTIONS
    if extra:
        raise ValueError(f"mode 'auto' chooses {', '.join(sorted(extra))} itself; it takes "
                         f"only {', '.join(sorted(AUTO_OPTIONS))}")
    if options.get("reindex", False):
        raise ValueError("compound shapes and keyframes keep the matched correspondence "
                         "(alignment, pins, the keys of a chain): auto cannot re-index "
                         "their end contours (reindex must be false)")
    return dict(options, reindex=False)


def check_matched(matched: MatchedPair, frames) -> int:
    """Q of a matched pair's frames, checked (docs/math.md §1) before anything is
    allocated: a whole number >= 1 whose Q + 1 frames of every pair's vertices fit the
    sample budget, and every contour finite and within ``MAX_COORDINATE`` (a contour
    without a partner is its degenerate point: accepted)."""
    if not isinstance(matched, MatchedPair):
        raise ValueError("matched must be a MatchedPair (from match_shapes, or a segment "
                         "of a chain)")
    q = valid.count("frames", frames)
    if q < 1:
        raise ValueError("Q (frames) must be at least 1")
    n = int(np.asarray(matched.offsets)[-1])
    valid.frame_budget("frames", q, n)
    for side, contours in (("matched.z0", matched.z0), ("matched.zq", matched.zq)):
        valid.coordinates(side, np.concatenate(contours) if len(contours) else [])
    return q


def _tiny(matched: MatchedPair) -> tuple[int, MatchedPair]:
    """(k, the pair scaled by 2**k) for a tiny pair (docs/math.md §1: its squares would
    underflow, so the frames are made in its own units and scaled back); (0, the pair)
    for any other."""
    k = valid.tiny_exponent(matched.start, matched.end)
    if not k:
        return 0, matched
    return k, matched._replace(z0=tuple(valid.scaled(z, k) for z in matched.z0),
                               zq=tuple(valid.scaled(z, k) for z in matched.zq))


def choose_matched(
    matched: MatchedPair, frames: int, **options
) -> tuple[CompoundFrames, tuple[dict[str, Any], ...], tuple[list[Candidate], ...]]:
    """``auto`` on a matched compound pair: a setting per contour pair, chosen for the
    whole shape (:func:`fdstudio.core.auto.choose_pairs`).

    Every contour pair ranks the candidates of :func:`fdstudio.core.auto.choose` on its
    two polygons with ``reindex=False``: the matching owns the correspondence (its
    alignment, pins, and a key shared by two segments of a chain), so auto picks among
    modes and parameters only, and each pair's end frames are its matched contours
    exactly. The per-pair choices put together, and each mode candidate used for every
    pair, are then scored on the whole shape — crossings within and between contours
    first — and the best wins; a pair taking part in a crossing may then be re-chosen.
    So auto is never worse on the whole shape than any one of its candidates for every
    pair (docs/quality.md). Under the path score, pairs still taking part in a crossing
    then try time windows (staggered contours, docs/math.md §14), and the winner is tried
    on the whole shape's visual clock and area ramp (§20, §22), which its settings then
    name (:func:`split_clock`).

    Parameters
    ----------
    matched : from :func:`match_shapes` (or a segment of a chain).
    frames : Q.
    law, ratio, points, translation, vary_nu : as :func:`fdstudio.core.auto.choose`.
    holes : ``"page"`` (the default: auto decides) or ``"relative"`` (paired holes ride
        with their outer, docs/math.md §14: auto chooses on the local pairs only).

    Holes riding with their outer (:mod:`fdstudio.core.relative_holes`): where the
    shape has a hole that can ride and the page-fixed choice still has crossing frames,
    auto also chooses on the local pairs, every whole-shape frame placed in the outers'
    frames, and keeps the better whole-shape result (ties: the page). A choice with
    riding holes says so in every pair's settings (``"holes": "relative"``);
    :func:`settings_frames` reproduces the frames from them.

    Returns
    -------
    frames : :class:`CompoundFrames` with ``settings`` (one dict a pair).
    settings : per pair, the ``interpolate`` keywords it uses (the same dicts), with
        ``holes`` where the holes ride.
    tables : per pair, every candidate it tried, best first on its own contour; the
        setting a pair uses is one of its rows (the first, unless the whole shape chose
        another).
    """
    check_matched(matched, frames)
    k, matched = _tiny(matched)
    if k:
        result, chosen_, tables_ = choose_matched(matched, frames, **options)
        return result._replace(frames=valid.scaled(result.frames, -k)), chosen_, tables_
    options = dict(options)
    holes = pop_holes(options)
    opts = _auto_options(options)
    page = None
    if holes == "page":
        page = choose_pairs(matched.z0, matched.zq, matched.offsets, frames,
                            holes=matched.holes, **opts)
        top = page[3][0]  # crossing along the whole path under the path score (§21)
        if (top.path_crossings if top.scoring == "path" else top.crossing_frames) == 0:
            return _auto_result(matched, page[0], page[1], page[2])
    ride = outers(matched)  # the nesting, only where a hole may ride
    if not riding(matched, ride):
        if page is None:
            page = choose_pairs(matched.z0, matched.zq, matched.offsets, frames,
                                holes=matched.holes, **opts)
        return _auto_result(matched, page[0], page[1], page[2])
    rel = _choose_relative(matched, frames, opts, ride)
    if page is not None and not _better(rel, page, matched, frames, opts):
        return _auto_result(matched, page[0], page[1], page[2])
    chosen = tuple(dict(c, holes="relative") for c in rel[1])
    return _auto_result(matched, rel[0], chosen, rel[2])


_Auto = tuple[CompoundFrames, tuple[dict[str, Any], ...], tuple[list[Candidate], ...]]


def _auto_result(matched: MatchedPair, out: np.ndarray, chosen, tables) -> _Auto:
    result = CompoundFrames(out, matched.offsets, matched.holes, tuple(chosen))
    return result, result.settings or (), tuple(tables)


def _choose_relative(matched: MatchedPair, frames: int, opts: dict[str, Any],
                     ride: Sequence[int | None]):
    """:func:`fdstudio.core.auto.choose_pairs` on the local pairs, its frames placed
    (the riding holes' columns remade from their settings, so they are placed once
    whether or not ``choose_pairs`` placed its result)."""
    z0l, zql = local_pairs(matched, ride)

    def put(z: np.ndarray) -> np.ndarray:
        return place(z, matched, ride)

    extra: dict[str, Any] = {"place": put} if _CHOOSE_PLACES else {}
    _, chosen, tables, table = choose_pairs(z0l, zql, matched.offsets, frames,
                                            holes=matched.holes, **opts, **extra)
    # the frames of the settings, riding holes placed once (and the whole shape's clock
    # and area ramp, where auto chose them, applied to the placed path)
    out = settings_frames(matched, frames, [dict(c, holes="relative") for c in chosen])
    return out, chosen, tables, table


def _better(rel, page, matched: MatchedPair, frames: int, opts: dict[str, Any]) -> bool:
    """Whether auto's choice with riding holes scores strictly better on the whole
    shape than its page-fixed one: by ``choose_pairs``' own ranking where it scores
    placed frames, else both finished results by
    :func:`fdstudio.core.quality.sequence_score` with the layout."""
    if _CHOOSE_PLACES:
        return rel[3][0].key() < page[3][0].key()
    s = progress(frames, opts.get("law", "uniform"), opts.get("ratio", 3.0), opts.get("points"))

    def key(z: np.ndarray) -> tuple[int, float, float]:
        sc = sequence_score(z, matched.offsets, s=s)
        return (sc.crossing_frames, _sig(sc.area_deviation), _sig(sc.smoothness))

    return key(rel[0]) < key(page[0])


def settings_frames(matched: MatchedPair, frames: int,
                    settings: Sequence[dict[str, Any]]) -> np.ndarray:
    """The frames of per-pair settings (what ``auto`` chose, :func:`choose_matched`):
    pair j's columns ``interpolate(z0[j], zq[j], Q, **settings[j])``, and where the
    settings say ``"holes": "relative"`` the riding holes on their local pairs, placed
    (:mod:`fdstudio.core.relative_holes`). Reproduces auto's frames exactly."""
    if len(settings) != len(matched.z0):
        raise ValueError(f"one setting a contour pair ({len(matched.z0)}), got {len(settings)}")
    split = [split_holes(dict(c)) for c in settings]
    rel = any(h == "relative" for h, _ in split)
    ride = outers(matched) if rel else (None,) * len(matched.z0)
    z0s, zqs = local_pairs(matched, ride) if rel else (matched.z0, matched.zq)
    o = matched.offsets
    # several pairs: a clock and an area in their settings are the whole shape's
    # (docs/math.md §20, §22, auto.choose_pairs); a lone pair's interpolate applies its own
    whole = {"pacing": "descriptor", "area": "path"}
    per = [kw for _, kw in split]
    if len(split) > 1:
        per, whole = split_clock(per)
    out = np.empty((int(frames) + 1, int(o[-1])), dtype=complex)
    for j, kw in enumerate(per):
        # interpolate: a lone pair's choice may hold a clock and an area (docs/math.md §21)
        out[:, o[j]:o[j + 1]] = interpolate(z0s[j], zqs[j], frames, kw.get("mode", "linear"),
                                            **{k: v for k, v in kw.items() if k != "mode"})
    if rel:
        out = place(out, matched, ride)

    def put(z: np.ndarray) -> np.ndarray:
        return place(z, matched, ride)

    if whole["pacing"] == "visual":
        out = pace(z0s, zqs, o, matched.holes, frames, per, out, law=per[0],
                   place=put if rel else None).frames
    if whole["area"] == "ramp":
        s = progress(int(frames), per[0].get("law", "uniform"), per[0].get("ratio", 3.0),
                     per[0].get("points"))
        out = ramp_areas(out, s, o, matched.holes)
    return out


def split_clock(settings: Sequence[dict[str, Any]]
                ) -> tuple[list[dict[str, Any]], dict[str, str]]:
    """(every pair's settings without the whole shape's keywords, those keywords):
    ``pacing`` and ``area`` in the per-pair settings of a compound ``auto`` choice are
    the whole shape's clock and area (docs/math.md §21, :func:`settings_frames`), one for
    every pair. The rest is each pair's paper-clock path: pair j's columns of
    ``settings_frames(matched, Q, per)`` are ``interpolate(z0[j], zq[j], Q, **per[j])``."""
    pacing = {str(c.get("pacing", "descriptor")) for c in settings}
    area = {str(c.get("area", "path")) for c in settings}
    if len(pacing) > 1 or len(area) > 1:
        raise ValueError("a compound shape's pairs run on one clock and one area: their "
                         "settings' pacing and area must agree")
    per = [{k: v for k, v in c.items() if k not in ("pacing", "area")} for c in settings]
    return per, {"pacing": pacing.pop() if pacing else "descriptor",
                 "area": area.pop() if area else "path"}


def interpolate_matched(matched: MatchedPair, frames: int, mode: str = "linear", *,
                        reindex_end: bool = False, **options) -> CompoundFrames:
    """Interpolate a matched compound pair, pair by pair (docs/math.md §14).

    Every mode and law applies per pair with the same settings; casting low-passes each
    contour (it is per pair). With one contour pair the frames are exactly those of
    :func:`fdstudio.core.interpolate` on it. With several, linear (translation by the
    law) is eq. (4) on every vertex at once — the same arithmetic as ``interpolate``, so
    the same frames bit for bit — and HFS writes each pair's frames straight into the
    output from the few distinct states of its plan
    (:func:`fdstudio.core.compound_hfs.hfs_frames`: ``interpolate``'s plan and arithmetic,
    so equal to it to rounding — ≤ 1e-12 of the box, measured ≤ 1.6e-16 of it where a
    run of frames is split at a block edge), since calling ``interpolate`` 50 times
    costs a fixed ~0.2 ms a call
    (benchmarks/bench_compound.py). Every other mode and option runs ``interpolate`` per
    pair.

    ``mode="auto"`` chooses per contour pair (:func:`choose_matched`, the end contours
    kept as matched); the settings each pair chose are in the result's ``settings``.
    With ``reindex_end`` (an end shape no later segment shares), each pair instead
    chooses alone with :func:`fdstudio.core.auto.choose`, which may re-index its end
    contour — for one pair, ``interpolate(z0, zq, Q, "auto")`` exactly.

    ``pacing="visual"`` re-times the frames on the visual clock of the whole shape — its
    filled region, every contour together (docs/math.md §20,
    :func:`fdstudio.core.pacing.pace`): the same code for one contour pair or many.
    ``area="ramp"`` then scales each in-between of the whole shape onto the area ramp
    (docs/math.md §22, :func:`fdstudio.core.area_ramp.ramp_areas`).

    ``holes="relative"`` (default ``"page"``: the frames above, bit for bit) lets every
    paired hole whose outer is paired ride with its outer (docs/math.md §14,
    :mod:`fdstudio.core.relative_holes`): the hole's local pair is interpolated with the
    same mode and settings, then each frame is placed in its outer's frame — under
    visual pacing the fine path too, before it is paced. The keys stay exact. With
    ``mode="auto"`` auto decides (it tries riding holes where the page-fixed path
    crosses, :func:`choose_matched`), and ``"relative"`` makes it choose on riding
    holes only; ``reindex_end``'s pairs choose alone, in the page's frame.
    """
    check_matched(matched, frames)
    k, matched = _tiny(matched)
    if k:
        result = interpolate_matched(matched, frames, mode, reindex_end=reindex_end, **options)
        return result._replace(frames=valid.scaled(result.frames, -k))
    holes = pop_holes(options)
    pacing, area = pop_pacing(options), pop_area(options)
    ride: Sequence[int | None] = (None,) * len(matched.z0)
    if mode == "auto":
        if not reindex_end:
            options["holes"] = holes  # auto decides, and says so in its settings
        out = _descriptor_paced(matched, frames, mode, reindex_end, options)
        options.pop("holes", None)
        if any(c.get("holes") == "relative" for c in out.settings or ()):
            ride = outers(matched)
    elif holes == "relative" and riding(matched, ride := outers(matched)):
        local = matched._replace(zq=local_pairs(matched, ride)[1])
        out = _descriptor_paced(local, frames, mode, reindex_end, options)
        out = out._replace(frames=place(out.frames, matched, ride))
    else:
        ride = (None,) * len(matched.z0)
        out = _descriptor_paced(matched, frames, mode, reindex_end, options)
    if pacing == "visual":
        per: dict[str, Any] | list[dict[str, Any]] = (
            {"mode": mode, **options} if out.settings is None
            else [split_holes(c)[1] for c in out.settings])  # pace runs the plain modes
        z0s, zqs = matched.z0, matched.zq
        put = None
        if riding(matched, ride):
            z0s, zqs = local_pairs(matched, ride)

            def put(z: np.ndarray) -> np.ndarray:
                return place(z, matched, ride)

        paced = pace(z0s, zqs, matched.offsets, matched.holes, frames, per, out.frames,
                     law=options, place=put)
        out = CompoundFrames(paced.frames, matched.offsets, matched.holes, out.settings)
    # auto's choice holds its own clock and area (docs/math.md §21): a ramp it chose is
    # kept where the frames were re-timed above, and never applied twice
    ramped = mode == "auto" and any(c.get("area") == "ramp" for c in out.settings or ())
    if ramped:
        area = "ramp" if pacing == "visual" else "path"
    if area == "ramp":  # docs/math.md §22: the whole shape scaled onto the area ramp
        s = progress(int(frames), options.get("law", "uniform"), options.get("ratio", 3.0),
                     options.get("points"))
        out = out._replace(frames=ramp_areas(out.frames, s, matched.offsets, matched.holes))
    return out


def _descriptor_paced(matched: MatchedPair, frames: int, mode: str, reindex_end: bool,
                      options: dict[str, Any]) -> CompoundFrames:
    """:func:`interpolate_matched` on the paper's clock (pacing ``"descriptor"``)."""
    if mode == "auto" and reindex_end:
        parts = [choose(a, b, frames, **options) for a, b in zip(matched.z0, matched.zq,
                                                                strict=True)]
        out = np.concatenate([p[0] for p in parts], axis=1)
        return CompoundFrames(out, matched.offsets, matched.holes,
                              tuple(dict(p[1]) for p in parts))
    if mode == "auto":
        return choose_matched(matched, frames, **options)[0]
    if len(matched.z0) == 1:
        out = interpolate(matched.z0[0], matched.zq[0], frames, mode, **options)
        return CompoundFrames(out, matched.offsets, matched.holes)
    o = matched.offsets
    batched = mode in ("linear", "hfs") and set(options) <= _BATCHED_OPTIONS
    if batched:
        frames_, base = _parse(frames, mode, options)  # validates as interpolate does
        s = progress(frames_, base.law, base.ratio, base.points)
        if mode == "linear" and base.translation == "law":
            z0, zq = matched.start, matched.end
            out = z0[None, :] + s[:, None] * (zq - z0)[None, :]  # eq. (4)
        elif mode == "hfs":
            st = s if base.translation == "law" else np.linspace(0.0, 1.0, s.size)
            out = hfs_frames(matched.z0, matched.zq, o, s, st, base.order, base.alpha)
        else:
            batched = False
        if batched:
            out[0] = matched.start
            out[-1] = matched.end
            return CompoundFrames(out, matched.offsets, matched.holes)
    first = interpolate(matched.z0[0], matched.zq[0], frames, mode, **options)
    out = np.empty((first.shape[0], int(o[-1])), dtype=complex)
    out[:, o[0] : o[1]] = first
    for j in range(1, len(matched.z0)):
        out[:, o[j] : o[j + 1]] = interpolate(matched.z0[j], matched.zq[j], frames, mode,
                                              **options)
    return CompoundFrames(out, matched.offsets, matched.holes)


