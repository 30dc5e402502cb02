"""Area-true in-betweens (docs/math.md §22, beyond the paper).

Under ``area="ramp"`` every in-between frame q (1 … Q − 1) of a segment is scaled about
its own area centroid so its filled area is on the linear ramp of the keys' areas:

    A*(q) = (1 − s(q))·A(0) + s(q)·A(Q),   z'_q = g_q + √(A*(q)/A(q))·(z_q − g_q),

with s the segment's law and g_q the frame's area centroid. A similarity of the whole
frame keeps every crossing status — within a contour and between contours — so no frame
starts or stops crossing; frames 0 and Q are not touched (bit for bit).

A(q) is the frame's filled area measured in numpy alone: the sum over its contours of
each contour's shoelace area taken in the way that contour runs in that frame (|a_j|: a
contour that does not cross itself fills that much whichever way it runs, and auto may
reverse the end shape), outers added and holes taken away. That is the filled area — the
quality code's :func:`fdstudio.core.compound_quality.filled_areas` — wherever no contour
crosses itself or another and no outer lies over another (the frames this option is for);
in a crossing frame it is the integral of the winding number over the lobes, not the
filled area. A frame whose A(q) or A*(q) is at most :data:`AREA_FLOOR` of the larger key
area — a sliver, a collapse, a contour turning inside out through a flat frame, or a
crossing frame whose lobes cancel — is left as it is.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import valid

__all__ = ["AREAS", "AREA_FLOOR", "check_area", "pop_area", "frame_areas", "ramp_areas"]

#: What an in-between's area follows: ``"path"`` (whatever the path gives, the default)
#: or ``"ramp"`` (the linear ramp of the keys' areas along the law).
AREAS = ("path", "ramp")
#: A frame whose area (or target area) is at most this share of the larger key area is
#: left unscaled: scaling it would blow a sliver, a collapse or a cancelled crossing up
#: by more than √(1/AREA_FLOOR) ≈ 4.5 times.
AREA_FLOOR = 0.05


def check_area(value: Any) -> str:
    """``value`` if it is one of :data:`AREAS`; ``ValueError`` naming it otherwise."""
    return valid.choice("area", value, AREAS)


def pop_area(options: dict[str, Any]) -> str:
    """Take ``area`` out of interpolate keywords (default ``"path"``), checked."""
    return check_area(options.pop("area", "path"))


def _layout(n: int, offsets, holes) -> tuple[np.ndarray, np.ndarray]:
    o = np.array([0, n], dtype=np.int64) if offsets is None else np.asarray(offsets, np.int64)
    if o.ndim != 1 or o.size < 2 or o[0] != 0 or o[-1] != n or np.any(np.diff(o) < 1):
        raise ValueError(f"offsets must rise from 0 to N = {n}, each contour at least one "
                         "vertex")
    h = np.zeros(o.size - 1, dtype=bool) if holes is None else np.asarray(holes, dtype=bool)
    if h.shape != (o.size - 1,):
        raise ValueError(f"holes takes one flag a contour ({o.size - 1}), got {h.size}")
    return o, h


def _moments(u: np.ndarray, o: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed area and first moment (complex, ∫ z dA) of every contour, (F, C) each."""
    nxt = np.arange(1, u.shape[1] + 1)
    nxt[o[1:] - 1] = o[:-1]
    w = u[:, nxt]
    cross = np.imag(np.conj(u) * w)  # x_i·y_{i+1} − x_{i+1}·y_i
    area = 0.5 * np.add.reduceat(cross, o[:-1], axis=1)
    moment = np.add.reduceat((u + w) * cross, o[:-1], axis=1) / 6.0
    return area, moment


def _box(z: np.ndarray) -> tuple[complex, float]:
    x0, x1 = float(z.real.min()), float(z.real.max())
    y0, y1 = float(z.imag.min()), float(z.imag.max())
    side = max(x1 - x0, y1 - y0)
    return complex(0.5 * (x0 + x1), 0.5 * (y0 + y1)), (side if side > 0 else 1.0)


def _filled(z: np.ndarray, o: np.ndarray, h: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray, complex, float]:
    """(A, first moment) of every frame in box units, and the box (centre, side)."""
    centre, side = _box(z)
    area, moment = _moments((z - centre) / side, o)
    # each contour in the frame's own orientation of it (|a|: a contour that does not
    # cross itself fills that much whichever way it runs), holes taken away
    weight = np.sign(area) * np.where(h, -1.0, 1.0)[None, :]
    return (area * weight).sum(axis=1), (moment * weight).sum(axis=1), centre, side


def frame_areas(frames, offsets=None, holes=None) -> np.ndarray:
    """The area A(q) of every frame, (F,), as :func:`ramp_areas` measures it (in the
    frames' own units): each contour's signed shoelace area in its own orientation,
    outers added, holes taken away."""
    z = np.asarray(frames, dtype=complex)
    o, h = _layout(z.shape[1], offsets, holes)
    a, _, _, side = _filled(z, o, h)
    return a * side * side


def ramp_areas(frames, s, offsets=None, holes=None) -> np.ndarray:
    """The frames with every in-between scaled onto the area ramp (docs/math.md §22).

    Parameters
    ----------
    frames : complex (Q + 1, N), a segment's frames (frame 0 and Q its keys).
    s : (Q + 1,) the segment's law, s(0) = 0, s(Q) = 1.
    offsets, holes : the frames' layout (None: one outer contour).

    Returns a new array: frame q (0 < q < Q) scaled about its area centroid by
    √(A*(q)/A(q)), where both A(q) and A*(q) are above :data:`AREA_FLOOR` of the larger
    key area (frames that are not are copied as they are); frames 0 and Q as given.
    """
    z = np.asarray(frames, dtype=complex)
    if z.ndim != 2 or z.shape[0] < 1:
        raise ValueError(f"frames must be (Q + 1, N) complex, got shape {z.shape}")
    law = np.asarray(s, dtype=float)
    if law.shape != (z.shape[0],):
        raise ValueError(f"the law has {law.size} values for {z.shape[0]} frames")
    out = np.array(z, dtype=complex)
    if z.shape[0] < 3 or not np.all(np.isfinite(z)):
        return out
    o, h = _layout(z.shape[1], offsets, holes)
    area, moment, centre, side = _filled(z, o, h)
    ref = max(area[0], area[-1])
    if not ref > 0:
        return out
    target = (1.0 - law) * area[0] + law * area[-1]
    floor = AREA_FLOOR * ref
    rows = np.flatnonzero((area > floor) & (target > floor))
    rows = rows[(rows > 0) & (rows < z.shape[0] - 1)]
    if rows.size == 0:
        return out
    k = np.sqrt(target[rows] / area[rows])
    g = centre + side * (moment[rows] / area[rows])  # the area centroid, frame units
    out[rows] = g[:, None] + k[:, None] * (z[rows] - g[:, None])
    return out
