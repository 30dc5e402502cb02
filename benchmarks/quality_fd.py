"""FD Studio's sequences for the quality benchmark's judged table, at the frames and on
the fine grid (benchmarks/bench_quality.py, issue 25 item 5).

Single outlines: :func:`fdstudio.core.match_pair`, then ``interpolate(…, "linear")`` or
:func:`fdstudio.core.auto.choose` (default settings: the path score of docs/math.md §21,
``vary_nu`` on; then v0.2's score, ``scoring="frames"``, ``vary_nu`` off). Compound shapes:
:func:`fdstudio.core.match_shapes` (pairing, budget, alignment), then
:func:`fdstudio.core.interpolate_matched` (linear) or
:func:`fdstudio.core.compound.choose_matched` (``auto``: the whole-shape choice of
:func:`fdstudio.core.auto.choose_pairs`). The time of a row is the match plus the frames.

The whole path: the settings each sequence used (auto's own report) recomputed at
FINE·Q steps — :func:`fine_settings` scales what counts frames (casting's ``phases``;
``frame_nu``, the strength 1/ν² of each frame's soft cut-off, interpolated linearly
between the frames), so frame FINE·q of the fine grid is frame q (checked: the largest
difference is reported); an evenly paced sequence (``pacing="visual"``) has the same
path, its frames between fine points (checked against the nearest chord).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
from quality_icons import Icon  # a sibling module (bench_quality puts benchmarks/ on the path)
from quality_judge import FINE

from fdstudio import core
from fdstudio.core.auto import choose
from fdstudio.core.auto_score import fine_settings as auto_fine_settings
from fdstudio.core.compound import choose_matched, interpolate_matched, match_shapes
from fdstudio.core.matched import settings_frames

__all__ = ["ROWS", "Sequence", "fine_settings", "single_sequences", "compound_sequences"]

#: The FD Studio rows of the table: label -> auto's options (None: linear).
ROWS: list[tuple[str, dict[str, Any] | None]] = [
    ("FD linear", None),
    ("FD auto", {}),
    ("FD auto, v0.2 score", {"scoring": "frames", "vary_nu": False}),
]


#: Keywords that do not depend on Q (passed through unchanged).
_AS_IS = {"mode", "order", "alpha", "nu", "phase_modes", "shift", "reverse", "law", "ratio",
          "points", "translation", "synthesis", "phase_laws", "phase_ratios", "cutoff",
          "holes", "window"}


class Sequence(NamedTuple):
    """One tool's morph of one pair: frames (Q + 1, N), fine grid (FINE·Q + 1, N), the
    layout, seconds per pair, what it chose, and |fine[FINE·q] − frames[q]| at most."""

    frames: np.ndarray
    fine: np.ndarray
    offsets: np.ndarray
    seconds: float
    label: str
    mismatch: float


def fine_settings(settings: dict[str, Any], k: int = FINE) -> dict[str, Any]:
    """``interpolate`` keywords for k·Q steps giving, at every k-th frame, the frames of
    ``settings`` at Q steps, and in between the same path: the engine's own
    :func:`fdstudio.core.auto_score.fine_settings` (what ``auto`` scores), the clock left
    out (even pacing re-times the path, it does not change it), and so is the area ramp
    (a similarity of each frame, docs/math.md §22: the same crossings)."""
    unknown = set(settings) - _AS_IS - {"phases", "frame_nu", "pacing", "area"}
    if unknown:
        raise ValueError(f"no fine-grid rule for {', '.join(sorted(unknown))}")
    q = len(settings["frame_nu"]) - 1 if settings.get("frame_nu") is not None else None
    if q is None:
        q = sum(settings["phases"]) if "phases" in settings else 1
    return auto_fine_settings(settings, q, k)


def _call(z0, zq, frames: int, settings: dict[str, Any]) -> np.ndarray:
    kw = dict(settings)
    return core.interpolate(z0, zq, frames, kw.pop("mode"), **kw)


def _timed(fn: Callable[[], Any], repeats: int) -> tuple[Any, float]:
    runs, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        runs.append(time.perf_counter() - t0)
    return out, statistics.median(runs)


def _mismatch(frames: np.ndarray, fine: np.ndarray, k: int, paced: bool = False) -> float:
    """How far the frames are from the fine path: frame q against fine point k·q on the
    paper's clock; on the visual clock (``paced``: the frames sit between fine points,
    docs/math.md §20) each frame against the nearest chord of two neighbouring fine
    points, the largest vertex distance."""
    if not paced:
        return float(np.abs(fine[::k] - frames).max())
    a, d = fine[:-1], np.diff(fine, axis=0)
    worst = 0.0
    for z in frames:
        x = z[None, :] - a
        dd = np.maximum(np.sum(np.abs(d) ** 2, axis=1), 1e-300)
        f = np.clip(np.sum((np.conj(d) * x).real, axis=1) / dd, 0.0, 1.0)
        worst = max(worst, float(np.abs(x - f[:, None] * d).max(axis=1).min()))
    return worst


def _describe(settings: dict[str, Any]) -> str:
    text = settings["mode"]
    if "nu" in settings:
        text += f" ν={settings['nu']}"
    if "phases" in settings:
        text += " " + ":".join(map(str, settings["phases"]))
    if settings.get("frame_nu") is not None:
        text += ", varying ν"
    if settings.get("pacing") == "visual":
        text += ", even pacing"
    if settings.get("area") == "ramp":
        text += ", true area"
    if settings.get("cutoff") == "soft":
        text += ", soft"
    if settings.get("window") is not None:
        text += f", moving in {settings['window'][0]:g}–{settings['window'][1]:g}"
    if settings.get("shift") or settings.get("reverse"):
        text += (", reversed" if settings.get("reverse") else "") + \
            f", start {settings.get('shift', 0):+d}"
    return text


def single_sequences(a: np.ndarray, b: np.ndarray, frames: int, repeats: int = 3,
                     k: int = FINE, rows=ROWS) -> dict[str, Sequence]:
    """FD Studio's ``rows`` for one single-outline pair (prepared rings of one N)."""
    (am, bm), t_match = _timed(lambda: core.match_pair(a, b, n=a.size), repeats)
    off = np.array([0, a.size], dtype=np.int64)
    out = {}
    for label, opts in rows:
        if opts is None:
            settings = {"mode": "linear"}
            z, t = _timed(lambda s=settings: _call(am, bm, frames, s), repeats)
        else:
            (z, settings, _), t = _timed(lambda opts=opts: choose(am, bm, frames, **opts), 1)
        fine = _call(am, bm, k * frames, fine_settings(settings, k))
        # the path's own frames (the area ramp rescales each about its centre: the
        # fine path is the unscaled path, whose points cross where the frames do)
        own = z if "area" not in settings else _call(
            am, bm, frames, {key: v for key, v in settings.items() if key != "area"})
        out[label] = Sequence(z, fine, off, t + t_match, _describe(settings),
                              _mismatch(own, fine, k, settings.get("pacing") == "visual"))
    return out


def _shape(icon: Icon) -> core.Shape:
    return core.Shape(list(icon.contours), list(icon.holes))


def compound_sequences(a: Icon, b: Icon, frames: int, repeats: int = 3,
                       k: int = FINE, rows=ROWS) -> dict[str, Sequence]:
    """FD Studio's ``rows`` for one compound pair."""
    sa, sb = _shape(a), _shape(b)
    matched, t_match = _timed(lambda: match_shapes(sa, sb), repeats)
    o = np.asarray(matched.offsets, dtype=np.int64)
    out = {}
    for label, opts in rows:
        if opts is None:
            cf, t = _timed(lambda: interpolate_matched(matched, frames, "linear"), repeats)
            z = cf.frames
            fine = interpolate_matched(matched, k * frames, "linear").frames
            text = "linear"
        else:
            (cf, settings, _), t = _timed(
                lambda opts=opts: choose_matched(matched, frames, **opts), 1)
            z = cf.frames
            # every pair's settings on the fine grid; holes riding with their outer where
            # auto chose that (settings_frames places them, docs/math.md §14)
            fine = settings_frames(matched, k * frames, [fine_settings(s, k) for s in settings])
            text = "; ".join(_describe(s) for s in settings)
        paced = opts is not None and any(s.get("pacing") == "visual" for s in settings)
        # the path's own frames: the area ramp scales each whole frame about its centre
        own = z if opts is None or not any("area" in s for s in settings) else \
            settings_frames(matched, frames, [{key: v for key, v in s.items() if key != "area"}
                                              for s in settings])
        out[label] = Sequence(z, fine, o, t + t_match, text, _mismatch(own, fine, k, paced))
    return out
