"""The pins example (issue 12 §5): an arrow turning a quarter turn, which start-vertex
alignment alone twists (the tip slides round to a side and in-betweens cross themselves)
and three pins keep whole (every vertex turns the same quarter turn, no frame crosses)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from fdstudio import core
from fdstudio.core.quality import crossing_counts
from fdstudio.io.project import read_animation

EXAMPLE = (Path(__file__).resolve().parent.parent / "resources" / "examples"
           / "compound-pins-untwist.fdstudio")


def _twist(animation):
    """Frames crossing themselves, and the spread (degrees) of how far each vertex turns
    about the centroid from the first key to the second."""
    frames, _kf, offsets, _holes = animation.frames()
    z0, z1 = frames[0], frames[-1]
    turn = np.degrees(np.angle((z1 - z1.mean()) / (z0 - z0.mean())))
    return crossing_counts(frames, offsets), turn


def test_the_example_has_three_pins_on_a_quarter_turn():
    anim = read_animation(EXAMPLE)
    assert len(anim.keys) == 2 and [len(k) for k in anim.keys] == [1, 1]
    a, b = anim.keys[0].contours[0], anim.keys[1].contours[0]
    np.testing.assert_allclose(b, 1j * a, atol=1e-12)  # the end key is the start turned 90°
    assert len(anim.pins[0]) == 3
    for (x0, y0), (x1, y1) in anim.pins[0]:  # each pin joins a point to itself turned 90°
        assert abs(complex(x1, y1) - 1j * complex(x0, y0)) < 1e-12
    assert anim.segments[0].mode == "linear"


def test_pins_fix_the_twist_alignment_leaves():
    pinned = read_animation(EXAMPLE)
    crossings, turn = _twist(pinned)
    assert crossings.sum() == 0  # no frame crosses itself
    np.testing.assert_allclose(turn, 90.0, atol=1e-6)  # every vertex turns a quarter turn

    aligned = replace(pinned, pins=((),))  # the same keys, alignment alone
    crossings, turn = _twist(aligned)
    assert np.count_nonzero(crossings) >= 4  # a run of in-betweens cross themselves
    assert crossings[0] == crossings[-1] == 0  # (the keys themselves are simple)
    assert np.ptp(turn) > 60.0  # vertices turn by very different angles: a twist
    # alignment chose its best start vertex, and it is not the quarter turn
    a, b = (k.contours[0] for k in pinned.keys)
    z0, z1 = core.match_pair(np.asarray(a), np.asarray(b))
    assert not np.allclose(z1, 1j * z0, atol=1e-3)
