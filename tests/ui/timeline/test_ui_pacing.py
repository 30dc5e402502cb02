"""The timeline's Pacing combo (docs/math.md §20): Descriptor / Even, one undo step that
re-times the frames and whose undo restores them bit for bit; the step plot's largest
share; the Suggest dialog's "Even pacing"."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt

from fdstudio import core
from fdstudio.core import MorphSettings, pacing
from fdstudio.core import quality as qual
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


def test_the_combo_offers_both_clocks_with_the_words_of_the_docs(pane):
    box = pane.controls.pacing
    assert [(box.itemData(i), box.itemText(i)) for i in range(box.count())] == \
        [("descriptor", "Descriptor"), ("visual", "Even")]
    tip = box.toolTip()
    for words in ("descriptor distance", "filled area", "hold", "uniform law",
                  "stay the keys"):
        assert words in tip, words
    assert "symmetric difference" in box.itemData(1, Qt.ItemDataRole.ToolTipRole)
    assert box.isVisibleTo(pane) and box.currentData() == "descriptor"


def test_even_pacing_retimes_the_frames_and_undo_restores_them(pane, document):
    before = _frames(document)
    _choose(pane.controls.pacing, "visual")
    assert document.settings.pacing == "visual"
    assert document.undo_stack.count() == 1
    assert document.undo_stack.undoText() == "Pacing: Even"
    after = _frames(document)
    # the keys stay, the in-betweens move: even where the descriptor clock snapped
    assert after[0].tobytes() == before[0].tobytes()
    assert after[-1].tobytes() == before[-1].tobytes()
    assert not np.allclose(after[1:-1], before[1:-1])
    assert pacing.largest_step_share(after) <= 1.25 / 20 < pacing.largest_step_share(before)
    # what the timeline shows is the engine's paced frames
    a, b = document.matched_pair()
    s = document.settings
    want = core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())
    assert after.tobytes() == want.tobytes()
    document.undo_stack.undo()
    assert document.settings.pacing == "descriptor"
    assert pane.controls.pacing.currentData() == "descriptor"
    assert _frames(document).tobytes() == before.tobytes()
    document.undo_stack.redo()
    assert pane.controls.pacing.currentData() == "visual"
    assert _frames(document).tobytes() == after.tobytes()


def test_the_step_plot_reports_the_largest_step_share(pane, document):
    _frames(document)
    title = pane.plots.largest_shown()
    share = pacing.largest_step_share(_frames(document))
    assert f"largest {100 * share:.0f} %" in title
    _choose(pane.controls.pacing, "visual")
    _frames(document)
    share = pacing.largest_step_share(_frames(document))
    assert f"largest {100 * share:.0f} %" in pane.plots.largest_shown()
    assert round(100 * share) <= 6  # 1/Q is 5 %


def test_a_drag_leaves_the_visual_steps_out_until_it_ends(pane, document, qtbot):
    store = frame_store(document)
    store.wait()
    assert store.quality().visual_step is not None
    document.begin_preview("start")
    z = document.shape("start") * 1.01
    document.preview_shape("start", z)
    assert store.quality().visual_step is None  # not measured while dragging
    document.end_preview("start")
    qtbot.waitUntil(lambda: store.quality() is not None
                    and store.quality().visual_step is not None, timeout=5000)


def test_suggest_offers_its_candidates_with_even_pacing(make_pane, document, qtbot):
    document.apply_settings(MorphSettings(mode="hfs"))
    document.undo_stack.clear()
    pane = make_pane(document, size=None, show=False)
    with qtbot.waitSignal(pane.suggest.dialog_shown, timeout=30_000) as blocker:
        pane.suggest.button.click()
    dlg = blocker.args[0]
    qtbot.addWidget(dlg)
    res = dlg.result
    assert len(res.other_pacing) == len(res.candidates) == sg.SHOWN
    assert [c.label for c in res.other_pacing] == [c.label for c in res.candidates]
    assert all(c.settings.pacing == "visual" for c in res.other_pacing)
    assert not dlg.even.isChecked() and dlg.shown() == res.candidates
    dlg.even.setChecked(True)
    assert dlg.shown() == list(res.other_pacing)
    assert "even pacing" in dlg.buttons[0].text()
    first = res.other_pacing[0]
    # its frames are the paced ones and its scores theirs
    a, b = document.matched_pair()
    st = first.settings
    want = core.interpolate(a, b, st.frames, st.mode, **st.interpolation_options())
    assert first.frames.tobytes() == want.tobytes()
    assert st == res.candidates[0].settings.replace(pacing="visual")
    sc = qual.sequence_score(want, s=core.progress(st.frames, st.law, st.ratio))
    assert (first.crossing_frames, first.area_deviation) == (sc.crossing_frames,
                                                            sc.area_deviation)
    dlg.buttons[0].click()
    assert document.settings == first.settings and document.settings.pacing == "visual"
    assert document.undo_stack.count() == 1
    document.undo_stack.undo()
    assert document.settings == MorphSettings(mode="hfs")
