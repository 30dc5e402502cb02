"""The timeline's Area combo (docs/math.md §22): Free area / True area, one undo step
that scales the in-betweens onto the area ramp and whose undo restores them bit for bit;
the Suggest dialog's "Keep area true"."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.core import quality as qual
from fdstudio.core.area_ramp import frame_areas
from fdstudio.model.frames import frame_store
from fdstudio.ui.timeline import suggest as sg

CAST = MorphSettings(mode="cast", frames=20, law="uniform", nu=4)


@pytest.fixture
def pane(make_pane, document):
    document.apply_settings(CAST)
    document.undo_stack.clear()
    return make_pane(document)


def _choose(combo, key: str) -> None:
    combo.setCurrentIndex(combo.findData(key))
    combo.activated.emit(combo.currentIndex())


def _frames(document) -> np.ndarray:
    store = frame_store(document)
    assert store.wait()
    return np.array(store.frames())


def test_the_combo_offers_both_in_words(pane):
    box = pane.controls.area
    assert [(box.itemData(i), box.itemText(i)) for i in range(box.count())] == \
        [("path", "Free area"), ("ramp", "True area")]
    tip = box.toolTip()
    for words in ("Area", "filled area", "sliver", "centre", "steadily",
                  "starts or stops folding", "stay the keys"):
        assert words in tip, words
    assert "straight line" in box.itemData(1, Qt.ItemDataRole.ToolTipRole)
    assert box.isVisibleTo(pane) and box.currentData() == "path"
    # level with the Pacing combo, in the column beside the settings
    pacing = pane.controls.pacing
    top = box.mapTo(pane, box.rect().topLeft()).y()
    assert abs(top - pacing.mapTo(pane, pacing.rect().topLeft()).y()) <= 4


def test_keep_true_scales_the_frames_and_undo_restores_them(pane, document):
    before = _frames(document)
    _choose(pane.controls.area, "ramp")
    assert document.settings.area == "ramp"
    assert document.undo_stack.count() == 1
    assert document.undo_stack.undoText() == "Area: True area"
    after = _frames(document)
    assert after[0].tobytes() == before[0].tobytes()
    assert after[-1].tobytes() == before[-1].tobytes()
    area = frame_areas(after)
    t = np.linspace(0, 1, 21)
    np.testing.assert_allclose(area, (1 - t) * area[0] + t * area[-1], rtol=1e-12)
    assert not np.allclose(frame_areas(before), area, rtol=1e-3)
    a, b = document.matched_pair()
    s = document.settings
    want = core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())
    assert after.tobytes() == want.tobytes()
    document.undo_stack.undo()
    assert document.settings == CAST
    assert pane.controls.area.currentData() == "path"
    assert _frames(document).tobytes() == before.tobytes()
    document.undo_stack.redo()
    assert pane.controls.area.currentData() == "ramp"
    assert _frames(document).tobytes() == after.tobytes()


def test_suggest_offers_its_candidates_with_a_true_area(make_pane, document, qtbot):
    document.apply_settings(MorphSettings(mode="hfs"))
    document.undo_stack.clear()
    pane = make_pane(document, size=None, show=False)
    with qtbot.waitSignal(pane.suggest.dialog_shown, timeout=30_000) as blocker:
        pane.suggest.button.click()
    dlg = blocker.args[0]
    qtbot.addWidget(dlg)
    res = dlg.result
    assert len(res.other_area) == len(res.other_both) == len(res.candidates) == sg.SHOWN
    assert all(c.settings.area == "ramp" for c in res.other_area + res.other_both)
    assert all(c.settings.pacing == "visual" for c in res.other_both)
    assert not dlg.area.isChecked() and dlg.shown() == res.candidates
    dlg.area.setChecked(True)
    assert dlg.shown() == list(res.other_area)
    assert "area kept true" in dlg.buttons[0].text()
    dlg.even.setChecked(True)
    assert dlg.shown() == list(res.other_both)
    dlg.even.setChecked(False)
    first = res.other_area[0]
    a, b = document.matched_pair()
    st = first.settings
    assert st == res.candidates[0].settings.replace(area="ramp")
    want = core.interpolate(a, b, st.frames, st.mode, **st.interpolation_options())
    assert first.frames.tobytes() == want.tobytes()
    sc = qual.sequence_score(want, s=core.progress(st.frames, st.law, st.ratio))
    assert (first.crossing_frames, first.area_deviation) == (sc.crossing_frames,
                                                            sc.area_deviation)
    # the paced and ramped one: its own frames too
    both = res.other_both[0].settings
    np.testing.assert_array_equal(
        res.other_both[0].frames,
        core.interpolate(a, b, both.frames, both.mode, **both.interpolation_options()))
    dlg.buttons[0].click()
    assert document.settings == first.settings
    assert document.undo_stack.count() == 1
    document.undo_stack.undo()
    assert document.settings == MorphSettings(mode="hfs")
