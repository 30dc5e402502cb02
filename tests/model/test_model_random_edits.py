"""1000 random edits and undos through the Document's undo stack: undoing everything
returns bit-exactly to the start, and redoing replays every state bit-exactly.

Edits: SetShapeCommand (vertex moves, mergeable nudge streams, resampling to another
N), SetCoefficientCommand (single and merged streams), SetSettingsCommand (merged
spin-box streams), SwapShapesCommand and ImportShapeCommand (which also changes the
reference spectrum)."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import LAWS, MODES, SettingsError
from fdstudio.model import (
    SetCoefficientCommand,
    SetSettingsCommand,
    SetShapeCommand,
    SwapShapesCommand,
)
from fdstudio.model.import_commands import ImportShapeCommand

STEPS = 1000


def snapshot(doc) -> tuple:
    """Everything an edit can change, as bytes (bit-exact comparison)."""
    return (
        doc.shape("start").tobytes(), doc.shape("end").tobytes(),
        doc.reference_descriptors("start").tobytes(), doc.reference_descriptors("end").tobytes(),
        doc.settings,
    )


def _random_settings(doc, rng):
    s = doc.settings
    field = rng.choice(["frames", "mode", "law", "ratio", "nu", "common_n", "order", "align",
                        "resample_method", "translation"])
    value = {
        "frames": int(rng.integers(3, 40)),
        "mode": str(rng.choice(MODES)),
        "law": str(rng.choice([lw for lw in LAWS if lw != "curve"])),
        "ratio": float(rng.uniform(0.2, 5.0)),
        "nu": int(rng.integers(1, 12)),
        "common_n": None if rng.random() < 0.5 else int(rng.integers(8, 96)),
        "order": str(rng.choice(["high-first", "low-first"])),
        "align": bool(rng.random() < 0.5),
        "resample_method": str(rng.choice(["arclength", "pseudo"])),
        "translation": str(rng.choice(["law", "uniform"])),
    }[field]
    try:
        return s.replace(**{field: value})
    except SettingsError:
        return None


def _edit(doc, rng):
    which = str(rng.choice(["start", "end"]))
    z = np.array(doc.shape(which))
    kind = rng.choice(["move", "nudge", "resample", "coeff", "coeff-stream", "settings",
                       "swap", "import"], p=[.2, .15, .05, .15, .1, .2, .05, .1])
    if kind in ("move", "nudge"):
        i = int(rng.integers(z.size))
        z[i] += complex(*rng.normal(0, 0.05, 2))
        key = f"nudge:{i}" if kind == "nudge" else ""
        return SetShapeCommand(doc, which, z, "Move vertex", merge_key=key)
    if kind == "resample":
        return SetShapeCommand(doc, which, core.resample(z, int(rng.integers(16, 80))),
                               "Resample")
    if kind in ("coeff", "coeff-stream"):
        n = z.size
        k = int(rng.integers(-(n // 2) + 1, n // 2))
        value = complex(*rng.normal(0, 0.3, 2))
        return SetCoefficientCommand(doc, which, k, value, merge=kind == "coeff-stream")
    if kind == "settings":
        new = _random_settings(doc, rng)
        return SetSettingsCommand(doc, new, merge=bool(rng.random() < 0.5)) if new else None
    if kind == "swap":
        return SwapShapesCommand(doc)
    shape = core.preset(str(rng.choice(["circle", "star:5", "heart", "polygon:7", "fig1c"])),
                        int(rng.integers(27, 90)))
    return ImportShapeCommand(doc, which, shape * rng.uniform(0.5, 2.0), "random.svg")


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_thousand_random_edits_undo_to_start_and_redo_bit_exactly(document, seed):
    rng = np.random.default_rng(seed)
    doc = document
    stack = doc.undo_stack
    start = snapshot(doc)
    at_index = {0: start}
    pushes = undos = redos = 0
    for _ in range(STEPS):
        r = rng.random()
        if r < 0.2 and stack.canUndo():
            stack.undo()
            undos += 1
            assert snapshot(doc) == at_index[stack.index()]
            continue
        if r < 0.27 and stack.canRedo():
            stack.redo()
            redos += 1
            assert snapshot(doc) == at_index[stack.index()]
            continue
        cmd = _edit(doc, rng)
        if cmd is None:
            continue
        stack.push(cmd)
        pushes += 1
        at_index = {i: s for i, s in at_index.items() if i < stack.index()}
        at_index[stack.index()] = snapshot(doc)
    assert pushes > 500 and undos > 100
    # undo everything: bit-exactly the start
    while stack.canUndo():
        stack.undo()
        assert snapshot(doc) == at_index[stack.index()]
    assert stack.index() == 0
    assert snapshot(doc) == start
    # redo everything: every state again, bit for bit
    while stack.canRedo():
        stack.redo()
        assert snapshot(doc) == at_index[stack.index()]
    assert stack.index() == stack.count() == max(at_index)


def test_import_command_restores_the_previous_reference(document):
    doc = document
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", 3, 0.5))  # edited, not reference
    ref_before = np.array(doc.reference_descriptors("start"))
    shape_before = np.array(doc.shape("start"))
    new = core.preset("circle", 64)
    doc.undo_stack.push(ImportShapeCommand(doc, "start", new, "disc.png"))
    assert doc.undo_stack.text(doc.undo_stack.index() - 1) == "Import disc.png"
    np.testing.assert_array_equal(doc.reference_descriptors("start"), core.descriptors(new))
    doc.undo_stack.undo()
    assert doc.reference_descriptors("start").tobytes() == ref_before.tobytes()
    assert doc.shape("start").tobytes() == shape_before.tobytes()
    doc.undo_stack.redo()
    np.testing.assert_array_equal(doc.shape("start"), new)
