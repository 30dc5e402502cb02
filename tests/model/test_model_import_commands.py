"""The one import command (:class:`fdstudio.model.import_commands.ImportCommand`): a shape
of one contour or of many becomes the key ``which`` is, in one step "Import <name>", with
the imported spectrum as the key's reference; undo puts back the keys, the segments and
the reference bit for bit. ``ImportShapeCommand`` and ``ImportKeyCommand`` are the same
command."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io import limits
from fdstudio.model.import_commands import (
    ImportCommand,
    ImportKeyCommand,
    ImportShapeCommand,
)
from fdstudio.model.key_commands import KeyCommandError
from fdstudio.model.keyframes import Key


def ring(n_out: int = 40, n_in: int = 24) -> core.Shape:
    t = np.linspace(0, 2 * np.pi, n_out, endpoint=False)
    u = np.linspace(0, 2 * np.pi, n_in, endpoint=False)
    return core.Shape([np.exp(1j * t), 0.45 * np.exp(-1j * u)], [False, True])


def state(doc) -> tuple:
    """Everything an import can change, as bytes (bit-exact comparison)."""
    kf = doc.keyframes
    return (tuple((k.points.tobytes(), k.offsets, k.holes) for k in kf.keys), kf.segments,
            tuple(np.asarray(doc.reference_descriptors(w)).tobytes() for w in ("start", "end")))


def clockwise_star(n: int = 50) -> np.ndarray:
    return core.preset("star:5", n)[::-1].copy()


# one contour or many: the same command, the same text, the same reference handling
SHAPES = {
    "one outline (Key.single)": lambda: Key.single(core.preset("circle", 80)),
    "one outline (facade)": lambda: core.preset("circle", 80),
    "every contour (core.Shape)": ring,
    "every contour (Key.from_shape)": lambda: Key.from_shape(ring()),
    "every contour (facade)": lambda: Key.from_shape(ring()),
}


def _command(doc, which, label, shape, name):
    if label == "one outline (facade)":
        return ImportShapeCommand(doc, which, shape, name)
    if label == "every contour (facade)":
        return ImportKeyCommand(doc, which, shape, name)
    return ImportCommand(doc, which, shape, name)


@pytest.mark.parametrize("which", ["start", "end"])
@pytest.mark.parametrize("label", list(SHAPES))
def test_an_import_is_one_step_with_its_reference_undone_bit_for_bit(document, label, which):
    doc = document
    from fdstudio.model.commands import SetCoefficientCommand

    doc.undo_stack.push(SetCoefficientCommand(doc, which, 3, 0.5))  # edited: not reference
    before = state(doc)
    shape = SHAPES[label]()
    doc.undo_stack.push(_command(doc, which, label, shape, "thing.svg"))
    stack = doc.undo_stack
    assert stack.count() == 2 and stack.text(1) == "Import thing.svg"
    i = doc.key_index(which)
    key = doc.key(i)
    expected = shape if isinstance(shape, Key) else (
        Key.from_shape(shape) if isinstance(shape, core.Shape) else Key.single(shape))
    assert key.same(expected)
    np.testing.assert_array_equal(doc.reference_descriptors(which),
                                  core.descriptors(key.points))
    stack.undo()
    assert state(doc) == before
    stack.redo()
    assert doc.key(i).same(expected)
    np.testing.assert_array_equal(doc.reference_descriptors(which),
                                  core.descriptors(key.points))


def test_one_outline_is_kept_as_drawn(document):
    z = clockwise_star()
    document.undo_stack.push(ImportCommand(document, "start", Key.single(z), "star.svg"))
    key = document.key(0)
    assert key.holes == (False,) and key.offsets == (0, z.size)
    np.testing.assert_array_equal(key.points, z)  # clockwise still: its direction is free
    assert core.orientation(key.points) == -1


def test_the_facade_gives_what_the_one_command_gives(document):
    z = clockwise_star()
    document.undo_stack.push(ImportShapeCommand(document, "start", z, "a.svg"))
    via_facade, text = state(document), document.undo_stack.text(0)
    document.undo_stack.undo()
    document.undo_stack.push(ImportCommand(document, "start", Key.single(z), "a.svg"))
    assert state(document) == via_facade
    assert document.undo_stack.text(0) == text == "Import a.svg"


@pytest.mark.parametrize("n", [64, 100])  # 64: as many vertices as the ring has
def test_one_outline_over_every_contour_and_back(document, n):
    doc = document
    doc.undo_stack.push(ImportCommand(doc, "start", ring(), "ring.svg"))
    with_ring = state(doc)
    z = core.preset("circle", n)
    doc.undo_stack.push(ImportCommand(doc, "start", Key.single(z), "disc.png"))
    key = doc.key(0)
    assert key.holes == (False,) and key.offsets == (0, n)  # one contour, whatever its N
    np.testing.assert_array_equal(key.points, z)
    doc.undo_stack.undo()
    assert state(doc) == with_ring  # the ring and its hole back, bit for bit
    assert doc.key(0).holes == (False, True)


def test_an_import_that_changes_the_roles_drops_the_segments_pairs(document):
    doc = document
    doc.undo_stack.push(ImportCommand(doc, "start", ring(), "ring.svg"))
    kf = doc.keyframes
    doc.apply_keyframes(kf.replace_segment(0, replace(kf.segments[0], pairs=((0, 0),))))
    doc.undo_stack.clear()
    moved = ring(40, 24)
    other = core.Shape([c * 1.1 for c in moved.contours], moved.holes)
    doc.undo_stack.push(ImportCommand(doc, "start", other, "ring2.svg"))
    assert doc.segment(0).pairs == ((0, 0),)  # the same roles: pairs kept
    doc.undo_stack.undo()
    doc.undo_stack.push(ImportCommand(doc, "start", Key.single(core.preset("circle", 40)),
                                      "disc.png"))
    assert doc.segment(0).pairs == ()  # the hole is gone: the pairs named it
    doc.undo_stack.undo()
    assert doc.segment(0).pairs == ((0, 0),)


def test_refusals_leave_the_document(document):
    doc = document
    before = state(doc)
    with pytest.raises(KeyCommandError, match="key 1: .*at least 3 distinct vertices"):
        ImportCommand(doc, "start", Key.single(np.array([0, 0, 0], dtype=complex)), "dot")
    assert state(doc) == before and doc.undo_stack.count() == 0
    doc.apply_settings(doc.settings.replace(frames=100_000))
    before = state(doc)
    with pytest.raises(KeyCommandError, match=f"budget of {limits.MAX_SAMPLES:,}"):
        ImportCommand(doc, "start", Key.single(core.preset("circle", 4096)), "big.svg")
    assert state(doc) == before and doc.undo_stack.count() == 0
