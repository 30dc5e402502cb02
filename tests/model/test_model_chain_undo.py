"""Undo and redo of key edits are bit-exact at any depth (model.keyframes.ChainCache keeps
every state's matching; only the cached frames of old states are dropped, and they are
recomputed from the kept matching)."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.model import Document
from fdstudio.model.commands import SetShapeCommand
from fdstudio.model.key_commands import AddKeyCommand, DeleteKeyCommand, ReorderKeysCommand
from fdstudio.model.keyframes import ChainCache

EDITS = 45  # more than the 32 states whose frames are kept


def _state(keys: int = 5, frames: int = 6, n: int = 48, loop: bool = True) -> dict:
    specs = ("star:5", "heart", "circle", "polygon:6", "star:7", "fig1c")
    return {
        "keys": [{"contours": [core.preset(specs[k % len(specs)], n)], "holes": (False,),
                  "frame": frames * k} for k in range(keys)],
        "segments": [{"settings": MorphSettings(mode="hfs", frames=frames), "pairs": [],
                      "pins": []}] * (keys - 1 + int(loop)),
        "loop": loop, "current_key": 0, "active": "start", "frame": 0,
    }


def _edit(doc: Document, step: int, rng: np.random.Generator, structure: bool = True) -> None:
    """Edit key ``3·step % count`` (keys in turn, so a key's alignment follows edits of
    its neighbours: the matching is path dependent); with ``structure``, every few steps
    a key added, deleted or the keys reordered instead (the chain is matched again)."""
    if structure and step % 7 == 3:
        frames = doc.key_frames()
        free = [q for q in range(1, doc.total_frames()) if q not in frames]
        doc.undo_stack.push(AddKeyCommand(doc, at_frame=int(rng.choice(free))))
        return
    if structure and step % 7 == 5 and doc.key_count() > 3:
        doc.undo_stack.push(DeleteKeyCommand(doc, int(rng.integers(0, doc.key_count()))))
        return
    if structure and step % 11 == 6:
        order = list(range(doc.key_count()))
        order[1], order[2] = order[2], order[1]
        doc.undo_stack.push(ReorderKeysCommand(doc, order))
        return
    i = (3 * step) % doc.key_count()
    doc.set_current_key(i)
    z = np.array(doc.shape("start"))
    # a rotation of the start vertex and a nudge: the alignment of its neighbours moves
    z = np.roll(z, int(rng.integers(1, z.size))) + 0.05 * (rng.random(z.size) - 0.5)
    doc.undo_stack.push(SetShapeCommand(doc, "start", z, f"edit {step}"))


@pytest.mark.parametrize("loop", [True, False])
def test_undo_and_redo_are_bit_exact_at_any_depth(qapp, loop):
    doc = Document()
    doc.load_state(_state(loop=loop))
    rng = np.random.default_rng(42)
    seen = [doc.sequence().tobytes()]
    for step in range(EDITS):
        _edit(doc, step, rng)
        seen.append(doc.sequence().tobytes())
    assert len(set(seen)) == EDITS + 1  # every state its own frames
    for back in range(EDITS, 0, -1):  # undo all the way back
        doc.undo_stack.undo()
        assert doc.sequence().tobytes() == seen[back - 1], f"undo to state {back - 1}"
    for fwd in range(1, EDITS + 1):  # and redo all the way forward
        doc.undo_stack.redo()
        assert doc.sequence().tobytes() == seen[fwd], f"redo to state {fwd}"
    # jumps through the history (the undo view: several steps, one chain asked for)
    for index in (0, EDITS, 17, 3, 40, 1, 29, EDITS // 2, 0, EDITS):
        doc.undo_stack.setIndex(index)
        assert doc.sequence().tobytes() == seen[index], f"jump to state {index}"


def test_undo_all_the_way_back_in_one_jump(qapp):
    doc = Document()
    doc.load_state(_state())
    rng = np.random.default_rng(3)
    seen = [doc.sequence().tobytes()]
    for step in range(EDITS):
        _edit(doc, step, rng)
        seen.append(doc.sequence().tobytes())
    doc.undo_stack.setIndex(0)
    assert doc.sequence().tobytes() == seen[0]
    doc.undo_stack.setIndex(EDITS)
    assert doc.sequence().tobytes() == seen[EDITS]


def test_a_fresh_match_can_differ_which_is_why_matchings_are_kept(qapp):
    """The reason for keeping them: the state reached by undo, matched afresh, is not
    always the state first seen (a key replaced keeps its neighbours' alignment)."""
    doc = Document()
    doc.load_state(_state())
    rng = np.random.default_rng(42)
    first = doc.sequence().tobytes()
    for step in range(EDITS):
        _edit(doc, step, rng, structure=False)
        doc.sequence()  # as the timeline does after every edit: one key derived at a time
    edited, last = doc.keyframes, doc.sequence().tobytes()
    # the edited state, matched from scratch, differs from the one reached by editing
    assert ChainCache().chain(edited).frames().tobytes() != last
    for _ in range(EDITS):
        doc.undo_stack.undo()
    assert doc.sequence().tobytes() == first
    doc.undo_stack.setIndex(EDITS)  # back in one jump: the state as first seen
    assert doc.sequence().tobytes() == last


def test_frames_are_bounded_matchings_shared(qapp):
    doc = Document()
    doc.load_state(_state(keys=5, n=48))
    rng = np.random.default_rng(7)
    doc.sequence()
    for step in range(EDITS):
        _edit(doc, step, rng, structure=False)
        doc.sequence()
    cache = doc._chains
    stats = cache.stats()
    assert stats["states"] == EDITS + 1  # every state's matching, no limit
    assert stats["with_frames"] <= cache.size  # frames of the last `size` states only
    # the realised polygons are shared: each edit adds one key's (one track) polygon
    assert stats["polygons"] <= 5 + EDITS
    for _ in range(EDITS):
        doc.undo_stack.undo()
    assert cache.stats()["with_frames"] <= cache.size


def test_an_undo_to_a_state_whose_frames_were_dropped_recomputes_two_segments(qapp):
    doc = Document()
    doc.load_state(_state(keys=6))
    rng = np.random.default_rng(11)
    seen = [doc.sequence().tobytes()]
    for step in range(EDITS):
        _edit(doc, step, rng, structure=False)
        seen.append(doc.sequence().tobytes())
    counts = []
    for back in range(EDITS, 0, -1):
        doc.undo_stack.undo()
        chain = doc.key_chain()
        before = chain.computed
        assert doc.sequence().tobytes() == seen[back - 1]
        counts.append(chain.computed - before)
    # the frames of the oldest states were dropped: each undo recomputed at most the two
    # segments it changed (the others are the very same segments as the state after it)
    assert max(counts) <= 2 and sum(counts) > 0
