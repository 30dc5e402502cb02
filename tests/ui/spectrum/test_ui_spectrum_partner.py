"""The spectrum's "ghost other" and the other shape's value show the selected contour's
partner in the matching (docs/math.md §14), not the contour at the same place in the list: a B
is hole, hole, outer and an 8 hole, outer, hole."""

from __future__ import annotations

import numpy as np

from fdstudio import core
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.resources import resource_path
from fdstudio.ui.spectrum import SpectrumEditor

EXAMPLES = resource_path("examples")


def _editor(qtbot, name):
    doc = Document(core.preset("circle"), core.preset("heart"))
    sp = SpectrumEditor(doc)
    qtbot.addWidget(sp)
    doc.load_state(load_project(EXAMPLES / name))
    doc.set_view(spectrum_ghost=True)
    return doc, sp


def _partner(doc, j):
    """Contour j of the edited key's partner on the other key, from the chain's tracks."""
    chain = doc.key_chain().chain
    ka, kb = doc.key_index(doc.active), doc.key_index("end" if doc.active == "start"
                                                      else "start")
    for m in chain.members:
        if m[ka] == j:
            return m[kb]
    raise AssertionError(f"contour {j} is on no track")


def test_ghost_is_the_partner_contour(qtbot):
    doc, sp = _editor(qtbot, "compound-B-to-8.fdstudio")
    start, end = doc.key(0), doc.key(1)
    assert start.holes == (True, True, False) and end.holes == (True, False, True)
    for j in range(3):
        sp.set_contour(j)
        p = _partner(doc, j)
        assert start.holes[j] == end.holes[p]  # outer with outer, hole with hole
        want = core.descriptors(end.contours()[p])
        np.testing.assert_array_equal(sp.spectrum("end"), want)
        np.testing.assert_array_equal(sp.plots._ghost_c, want)  # what the ghost draws
    # the outer's ghost is the 8's outer (index 1), not the 8's second hole (index 2)
    sp.set_contour(2)
    assert _partner(doc, 2) == 1
    k = 1
    assert sp._other_value(k) == complex(core.descriptors(end.contours()[1])[k])


def test_a_contour_without_partner_has_no_ghost(qtbot):
    doc, sp = _editor(qtbot, "compound-ring-to-disc.fdstudio")
    start = doc.key(0)
    hole = start.holes.index(True)
    sp.set_contour(hole)
    assert _partner(doc, hole) is None  # the ring's hole shrinks to a point
    assert sp.spectrum("end").size == 0
    assert sp.plots._ghost_c is None
    assert sp._other_value(1) is None
    # its outer has the disc as partner
    outer = start.holes.index(False)
    sp.set_contour(outer)
    np.testing.assert_array_equal(sp.spectrum("end"), core.descriptors(doc.key(1).contours()[0]))


def test_the_contour_picker_follows_a_resample_and_a_role_change(qtbot):
    from fdstudio.model.curve_commands import contour_resampled, with_role
    from fdstudio.model.key_commands import SetKeyCommand

    doc, sp = _editor(qtbot, "compound-B-to-8.fdstudio")
    i = doc.key_index()
    outer = doc.key(i).holes.index(False)
    doc.undo_stack.push(SetKeyCommand(doc, i, contour_resampled(doc.key(i), outer, 40),
                                      "Resample"))
    assert sp.contour_box.itemText(outer) == f"{outer + 1}: outer, N 40"
    key = doc.key(i)
    hole = key.holes.index(True)
    doc.undo_stack.push(SetKeyCommand(doc, i, with_role(key, hole, False), "Make outer"))
    texts = [sp.contour_box.itemText(j) for j in range(sp.contour_box.count())]
    assert texts == [f"{j + 1}: {'hole' if h else 'outer'}, N "
                     f"{doc.key(i).offsets[j + 1] - doc.key(i).offsets[j]}"
                     for j, h in enumerate(doc.key(i).holes)]
    assert sum(t.count("outer") for t in texts) == 2
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert sp.contour_box.itemText(outer).startswith(f"{outer + 1}: outer, N ")
    assert not sp.contour_box.itemText(outer).endswith("N 40")
