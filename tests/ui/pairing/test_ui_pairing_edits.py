"""The pairing view's edits on the Document (no widgets): each is one SetSegmentCommand
whose redo, undo and refusals leave exactly the values expected (issue 12 §3,
docs/math.md §14, §16)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fdstudio.core.pins import snap
from fdstudio.io.project import load_project
from fdstudio.ui.pairing import edits
from fdstudio.ui.pairing.edits import PairingError

EXAMPLES = Path(__file__).resolve().parents[3] / "resources" / "examples"


def _open(document, name):
    document.load_state(load_project(EXAMPLES / name), str(EXAMPLES / name))
    return document


def test_a_pin_on_a_version_1_document_and_back(document):
    assert document.keyframes.as_drawn  # star → heart, under the paper's rules (File ▸ New)
    before = np.array(document.sequence())
    a, b = document.key(0).points, document.key(1).points
    pa, pb = snap(a, a[7] + 0.01), snap(b, b[30])
    cmd = edits.add_pin(document, pa, pb)
    assert cmd.text() == "Key 1 → Key 2: add pin a"
    document.undo_stack.push(cmd)
    assert document.segment(0).pins == (((pa.real, pa.imag), (pb.real, pb.imag)),)
    assert document.keyframes.as_drawn  # the rules are the document's data: a pin keeps them
    za, zb = document.matched_pair()
    assert abs(za[0] - pa) < 1e-12 and abs(zb[0] - pb) < 1e-12  # one pin: vertex 0 of both
    document.undo_stack.undo()
    assert document.keyframes.as_drawn
    np.testing.assert_array_equal(document.sequence(), before)


def test_a_pin_on_a_later_segment_lands_on_one_vertex(document):
    _open(document, "cycle-circle-star-heart.fdstudio")
    document.set_current_key(1)  # star → heart, its star fixed by the segment before
    lay = edits.layout(document)
    assert lay.name == "Key 2 → Key 3" and lay.editable
    before_pair = [np.array(z) for z in document.matched_pair()]
    star, heart = lay.start[0], lay.end[0]
    pa, pb = star[int(np.argmax(star.imag))], snap(heart, heart[40])
    document.undo_stack.push(edits.add_pin(document, pa, pb))
    za, zb = document.matched_pair()
    k = int(np.argmin(np.abs(za - pa)))  # the start key's vertex nearest the pin
    assert abs(za[k] - pa) < 1e-9
    assert abs(zb[k] - pb) < 1e-9  # the end key is resampled so the pin lands there too
    document.undo_stack.undo()
    for z, z0 in zip(document.matched_pair(), before_pair, strict=True):
        np.testing.assert_array_equal(z, z0)


def test_pins_belong_to_the_contour_they_were_put_on(document):
    _open(document, "compound-B-to-8.fdstudio")
    lay = edits.layout(document)
    hole = next(i for i, h in enumerate(lay.start_holes) if h)
    partner = lay.partner("start", hole)
    assert partner is not None and lay.end_holes[partner]
    pa, pb = lay.start[hole][0], lay.end[partner][0]
    document.undo_stack.push(edits.add_pin(document, pa, pb))
    pin = edits.layout(document).pins[0]
    assert pin.start_contour == hole and pin.letter == "a"


def test_refusals_change_nothing(document):
    _open(document, "compound-Hi-to-Oh.fdstudio")
    before = document.keyframes
    lay = edits.layout(document)
    i, j = next((i, j) for i, j in lay.pairs if i is not None and j is not None)
    with pytest.raises(PairingError, match="partners already"):
        edits.pair_contours(document, i, j)
    with pytest.raises(PairingError, match="automatically already"):
        edits.reset_pairs(document)
    with pytest.raises(PairingError, match="no pins"):
        edits.clear_pins(document)
    with pytest.raises(PairingError, match="no pin a"):
        edits.delete_pin(document, 0)
    dot = next(i for i, j in lay.pairs if j is None)  # the i's dot: no partner
    with pytest.raises(PairingError, match="no partner"):
        edits.add_pin(document, lay.start[dot][0], lay.end[0][0])
    with pytest.raises(PairingError, match="no such contour"):
        edits.pair_contours(document, 9, 0)
    assert document.keyframes == before and document.undo_stack.count() == 0


def test_move_and_delete_pins_values(document):
    _open(document, "compound-pins-untwist.fdstudio")
    pins = document.segment(0).pins
    start = edits.layout(document).start[0]
    to = snap(start, 0.6 + 0.5j)  # the tip a, moved up onto the head's edge
    document.undo_stack.push(edits.move_pin(document, 0, a=to))
    assert document.segment(0).pins[0] == ((to.real, to.imag), pins[0][1])
    assert document.segment(0).pins[1:] == pins[1:]
    with pytest.raises(PairingError, match="there already"):
        edits.move_pin(document, 0, a=to)
    document.undo_stack.push(edits.delete_pin(document, 1))
    assert document.segment(0).pins == (((to.real, to.imag), pins[0][1]), pins[2])
    assert [p.letter for p in edits.layout(document).pins] == ["a", "b"]
    document.undo_stack.undo()
    document.undo_stack.undo()
    assert document.segment(0).pins == pins
    document.undo_stack.redo()
    document.undo_stack.redo()
    assert len(document.segment(0).pins) == 2
    assert document.undo_stack.undoText() == "Key 1 → Key 2: delete pin b"


def test_the_pair_step_names_both_sides(document):
    """"pair contour 1 with 3" left the user to guess which side each number is on."""
    from pathlib import Path

    from fdstudio.io.project import load_project
    from fdstudio.ui.pairing import edits

    path = Path(__file__).resolve().parents[3] / "resources/examples/compound-Hi-to-Oh.fdstudio"
    document.load_state(load_project(path), str(path))
    cmd = edits.pair_contours(document, 0, 2)
    assert cmd.text() == "Key 1 → Key 2: pair start contour 1 with end contour 3"
