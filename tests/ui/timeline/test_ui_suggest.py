"""The timeline's Suggest button (issue 16 §3): auto off the GUI thread, cancellable, the
best candidates shown in rank order, a click applying one as one undo step."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import MorphSettings, auto
from fdstudio.core import quality as qual
from fdstudio.core.laws import progress
from fdstudio.model.frames import frame_store
from fdstudio.model.keyframes import Key
from fdstudio.ui.timeline import suggest as sg


@pytest.fixture
def pane(make_pane, document):
    # the default document is star → heart; its default HFS crosses itself on 2 frames
    document.apply_settings(MorphSettings(mode="hfs"))
    document.undo_stack.clear()
    return make_pane(document, size=None, show=False)


def run(qtbot, pane) -> sg.SuggestDialog:
    ctl = pane.suggest
    with qtbot.waitSignal(ctl.dialog_shown, timeout=20_000) as blocker:
        pane.suggest.button.click()
    dlg = blocker.args[0]
    qtbot.addWidget(dlg)
    return dlg


def current_scores(doc) -> qual.SequenceScore:
    s = doc.settings
    a, b = doc.matched_pair()
    z = core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())
    return qual.sequence_score(z, s=progress(s.frames, s.law, s.ratio, s.law_points))


def test_the_search_runs_off_the_gui_thread(qtbot, pane):
    dlg = run(qtbot, pane)
    assert dlg.result.thread_id != threading.get_ident()
    assert threading.main_thread().ident == threading.get_ident()


def test_the_current_setting_is_scored_and_crosses_here(qtbot, pane, document):
    sc = current_scores(document)
    assert sc.crossing_frames > 0  # the pair the last test needs
    dlg = run(qtbot, pane)
    assert dlg.result.current.crossing_frames == sc.crossing_frames
    assert dlg.result.current.area_deviation == pytest.approx(float(sc.area_deviation))
    # its thumbnail marks the crossing frames red; a crossing-free candidate's has no red
    def red(img) -> int:
        return sum(1 for x in range(img.width()) for y in range(img.height())
                   if (c := img.pixelColor(x, y)).red() > 150 and c.green() < 90)

    assert red(dlg.current_thumb.pixmap().toImage()) > 0
    assert dlg.result.candidates[0].crossing_frames == 0
    assert red(sg.onion_image(dlg.result.candidates[0])) == 0


def test_candidates_are_auto_best_in_rank_order(qtbot, pane, document):
    dlg = run(qtbot, pane)
    shown = dlg.result.candidates
    assert len(shown) == sg.SHOWN == len(dlg.buttons)
    keys = [(c.crossing_frames, c.area_deviation) for c in shown]
    assert keys == sorted(keys)
    a, b = document.matched_pair()
    s = document.settings
    _, _, table = auto.choose(a, b, s.frames, law=s.law, ratio=s.ratio,
                              translation=s.translation, reindex=False, vary_nu=False,
                              scoring="frames")
    assert [c.label for c in shown] == [c.label for c in table[: sg.SHOWN]]
    # what is shown is what the settings give: re-score each candidate's own frames
    for c in shown:
        z = core.interpolate(a, b, s.frames, c.settings.mode,
                             **c.settings.interpolation_options())
        np.testing.assert_array_equal(z, c.frames)
        assert qual.sequence_score(z).crossing_frames == c.crossing_frames
        assert (c.settings.frames, c.settings.law, c.settings.ratio) == (s.frames, s.law,
                                                                          s.ratio)
    # the labels and scores are on the buttons
    assert shown[0].label in dlg.buttons[0].text()
    assert f"{shown[0].crossing_frames} crossing frames" in dlg.buttons[0].text()


def test_thumbnails_draw_the_sequence(qtbot, pane):
    dlg = run(qtbot, pane)
    img = sg.onion_image(dlg.result.candidates[0])
    px = np.array([[img.pixelColor(x, y).lightness() for x in range(0, img.width(), 2)]
                   for y in range(0, img.height(), 2)])
    # ink on the white: the outlines are drawn, and the middle is not all ink
    assert 0.01 < (px < 200).mean() < 0.5


def test_cancel_leaves_the_document_untouched(qtbot, pane, document, monkeypatch):
    release = threading.Event()
    real = sg.suggestions

    def slow(*args, **kw):
        release.wait(10)
        return real(*args, **kw)

    monkeypatch.setattr(sg, "suggestions", slow)
    before = document.settings
    shown = []
    pane.suggest.dialog_shown.connect(shown.append)
    messages = []
    pane.suggest.message.connect(messages.append)
    pane.suggest.button.click()
    assert pane.suggest.running() and not pane.suggest.button.isEnabled()
    pane.suggest.cancel()
    release.set()
    qtbot.wait(300)
    assert shown == [] and not pane.suggest.running() and pane.suggest.button.isEnabled()
    assert document.settings == before and document.undo_stack.count() == 0
    assert messages == ["Suggest cancelled"]


def test_click_applies_one_undo_step_and_undo_restores(qtbot, pane, document):
    before = document.settings
    crossing_before = current_scores(document).crossing_frames
    dlg = run(qtbot, pane)
    messages = []
    pane.status_message.connect(messages.append)
    best = dlg.result.candidates[0]
    assert best.settings != before
    dlg.buttons[0].click()
    assert document.undo_stack.count() == 1
    assert document.settings == best.settings
    assert document.settings.frames == before.frames and document.settings.law == before.law
    assert messages and best.label in messages[-1]
    # the applied setting crosses no more than the current one did (here: fewer)
    after = current_scores(document).crossing_frames
    assert after == best.crossing_frames
    assert after <= crossing_before and after < crossing_before
    document.undo_stack.undo()
    assert document.settings == before


def test_the_crossing_plot_marks_what_a_suggestion_fixed(qtbot, pane, document):
    """After a click the crossings of the replaced setting stay outlined in the plot,
    until the settings change again (issue 16 §3)."""
    before = pane.plots.fixed_crossings()
    assert before is None
    dlg = run(qtbot, pane)
    replaced = np.asarray(dlg.result.current.frame_crossings)
    assert replaced.sum() > 0  # the default HFS crosses itself here
    dlg.buttons[0].click()
    frame_store(document).wait()
    np.testing.assert_array_equal(pane.plots.fixed_crossings(), replaced)
    x, h = pane.plots.fixed_bars.opts["x"], pane.plots.fixed_bars.opts["height"]
    np.testing.assert_array_equal(np.asarray(h), np.maximum(replaced, 0))
    assert len(x) == replaced.size
    document.undo_stack.undo()  # another setting: the marks go
    frame_store(document).wait()
    assert pane.plots.fixed_crossings() is None


def test_settings_of_refuses_a_reindexed_candidate():
    with pytest.raises(ValueError, match="reindex"):
        sg.settings_of(MorphSettings(), {"mode": "linear", "shift": 3, "reverse": False})
    cast = sg.settings_of(MorphSettings(frames=19),
                          {"mode": "cast", "nu": 4, "phases": [8, 3, 8],
                           "phase_modes": ["hfs", "linear", "hfs"]})
    assert cast.phases is None and cast.effective_phases() == (8, 3, 8) and cast.nu == 4


def test_compound_keys_get_one_auto_candidate(qtbot, pane, document):
    t = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    u = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    ring = core.Shape([np.exp(1j * t), 0.45 * np.exp(-1j * u)], [False, True])
    document.apply_key(0, Key.from_shape(ring))
    document.undo_stack.clear()
    dlg = run(qtbot, pane)
    assert [c.label for c in dlg.result.candidates] == [sg.COMPOUND_LABEL]
    dlg.buttons[0].click()
    assert document.settings.mode == "auto" and document.undo_stack.count() == 1
    document.undo_stack.undo()
    assert document.settings.mode == "hfs"

