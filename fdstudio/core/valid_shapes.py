"""Valid input for the functions that take shapes (docs/math.md §1): the checks
:mod:`.keyframes` and :mod:`.compound` make first, before anything is matched or
allocated — the keys are :class:`Shape` (each validated when it was made), the total
vertex budget a whole number within the vertex limit, pins finite, and the frames asked
for within the sample budget at the fewest vertices they can have.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from . import valid
from .shape import Shape

__all__ = ["check_keys", "check_total_points", "least_vertices", "check_request",
           "check_pair_request", "check_key_frames", "segment_list"]


def check_keys(keys) -> list[Shape]:
    """Two or more :class:`Shape` (each validated when it was made, docs/math.md §1)."""
    try:
        keys = list(keys)
    except TypeError:
        raise ValueError("keys must be a list of Shape") from None
    if len(keys) < 2:
        raise ValueError("an animation needs at least two keys")
    for i, shape in enumerate(keys):
        if not isinstance(shape, Shape):
            raise ValueError(f"key {i} is not a Shape (use Shape.single(z) for one contour)")
    return keys


def check_total_points(total_points) -> int | None:
    """The total vertex budget: None, or a whole number from 3 to ``MAX_POINTS`` (what
    the CLI's ``--points`` takes)."""
    if total_points is None:
        return None
    return valid.count("total_points", total_points, 3, valid.MAX_POINTS)


def least_vertices(keys: Sequence[Shape], total_points: int | None) -> int:
    """A lower bound of the vertices of every frame of the keys' chain, known before
    matching: the total budget when given (it is split exactly), else the most vertices
    of any key (each track takes the largest vertex count of its contours)."""
    if total_points is not None:
        return int(total_points)
    return max(sum(z.size for z in key.contours) for key in keys)


def check_request(keys: Sequence[Shape], frames: int, total_points=None, name: str = "frames"
                  ) -> int:
    """Q frames of the keys' chain, refused from the numbers before anything is matched or
    allocated (docs/math.md §1): Q a whole number >= 1 within the sample budget at the
    fewest vertices the frames can have."""
    q = valid.count(name, frames)
    if q < 1:
        raise ValueError("Q (frames) must be at least 1")
    valid.frame_budget(name, q, least_vertices(keys, check_total_points(total_points)))
    return q


def check_pair_request(a, b, frames=None, total_points=None, pins=None) -> None:
    """Two shapes to match (and Q frames to make of them), checked before anything is
    matched or allocated (docs/math.md §1): ``a`` and ``b`` each a :class:`Shape`, the
    total budget a whole number within the vertex limit, pins finite within
    ``MAX_COORDINATE``, and Q a whole number whose frames fit the sample budget at the
    fewest vertices they can have."""
    valid.instance("a", a, Shape, "a Shape (use Shape.single(z) for one contour)")
    valid.instance("b", b, Shape, "a Shape (use Shape.single(z) for one contour)")
    check_total_points(total_points)
    valid.pin_points("pins", pins)
    if frames is not None:
        check_request([a, b], frames, total_points)


def check_key_frames(keys: Sequence[Shape], key_frames, total_points=None) -> list[int]:
    """Key frames as ints, before any matching: each a whole number (12.5 and True are
    not), and the frames up to the last within the sample budget at the fewest vertices
    they can have (the estimate the window and the project reader make; the exact count
    is checked before the frames are allocated, :meth:`KeyChain.frames`)."""
    f = valid.key_frames("key_frames", key_frames)
    if f:
        check_request(keys, max(max(f), 1), total_points, "key_frames")
    return f


def segment_list(segment_settings, segments: int) -> list:
    """One settings dict per segment: one dict given is every segment's."""
    if isinstance(segment_settings, Mapping):
        return [segment_settings] * segments
    try:
        out = list(segment_settings)
    except TypeError:
        raise ValueError("segment_settings must be a dict of interpolate options, or one "
                         "per segment") from None
    if len(out) != segments:
        raise ValueError(f"{segments} segments need {segments} settings, got {len(out)}")
    return out
