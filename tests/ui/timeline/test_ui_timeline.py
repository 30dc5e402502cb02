"""The timeline pane: frames equal core.interpolate, settings as undoable commands, scrub,
play (loop, ping-pong), keyboard, plots, scrubber flags, menu actions."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, Qt

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.model import Document, SetSettingsCommand
from fdstudio.model.frames import SequenceComputer, frame_store
from fdstudio.ui.timeline import TimelinePane
from fdstudio.ui.timeline.player import next_frame


def expected(doc: Document) -> np.ndarray:
    a, b = doc.matched_pair()
    s = doc.settings
    return core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())


SETTINGS = [
    dict(mode="linear"),
    dict(mode="linear", law="ease", translation="uniform"),
    dict(mode="hfs"),
    dict(mode="hfs", law="uniform", order="low-first"),
    dict(mode="hfs", law="ease-in", alpha="real", frames=7),
    dict(mode="hfs", law="curve", law_points=((0.2, 0.5), (0.6, 0.7))),
    dict(mode="cast"),
    dict(mode="cast", nu=3, phases=(4, 5, 6), frames=15),
    dict(mode="cast", phase_modes=("linear", "polar", "hfs"), law="ease-out"),
    dict(mode="polar", frames=30),
    dict(mode="polar", law="linear", ratio=0.5),
]


@pytest.mark.parametrize("changes", SETTINGS)
def test_frames_equal_core_interpolate(pane, document, changes):
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(**changes)))
    got = pane.frames()
    np.testing.assert_allclose(got, expected(document), atol=1e-12)
    assert pane.scrubber.maximum() == document.settings.frames


@pytest.mark.parametrize("changes", [dict(mode="hfs"), dict(mode="cast"), dict(mode="polar")])
def test_large_sequences_are_computed_off_the_gui_thread(pane, document, qtbot, monkeypatch,
                                                         changes):
    store = frame_store(document)
    monkeypatch.setattr(SequenceComputer, "sync_samples", 0)
    monkeypatch.setattr(SequenceComputer, "sync_quality_samples", 0)
    with qtbot.waitSignal(store.quality_ready, timeout=20000):
        document.undo_stack.push(
            SetSettingsCommand(document, document.settings.replace(frames=40, **changes)))
        assert store.frames() is None and store.busy()  # not computed on the GUI thread
    np.testing.assert_allclose(pane.frames(), expected(document), atol=1e-12)
    assert not store.busy()
    # the Document got the frames too: sequence() does not compute again
    assert document.cached_sequence() is not None
    np.testing.assert_allclose(document.sequence(), pane.frames())


def test_stale_results_are_dropped(pane, document, qtbot, monkeypatch):
    store = frame_store(document)
    monkeypatch.setattr(SequenceComputer, "sync_samples", 0)
    seen = []
    store.frames_ready.connect(lambda: seen.append(store.frames().shape[0]))
    for q in (10, 20, 30, 40):
        document.undo_stack.push(
            SetSettingsCommand(document, document.settings.replace(frames=q), merge=False))
    assert store.wait(20)
    assert pane.frames().shape[0] == 41
    assert all(n == 41 for n in seen)  # no stale frames were ever shown
    np.testing.assert_allclose(pane.frames(), expected(document), atol=1e-12)


def test_frames_follow_shape_edits(pane, document):
    from fdstudio.model import SetShapeCommand

    document.undo_stack.push(SetShapeCommand(document, "end", core.preset("circle"), "Circle"))
    np.testing.assert_allclose(pane.frames(), expected(document), atol=1e-12)


# -- settings widgets ---------------------------------------------------------------------
def test_widgets_show_the_settings_and_undo(pane, document):
    c = pane.controls
    assert c.mode.currentData() == "hfs"
    c.mode.setCurrentIndex(c.mode.findData("cast"))
    c.mode.activated.emit(c.mode.currentIndex())
    assert document.settings.mode == "cast"
    assert document.undo_stack.undoText() == "Mode: casting"
    assert c._f_nu.isVisibleTo(pane) and c._f_phases.isVisibleTo(pane)
    document.undo_stack.undo()
    assert document.settings.mode == "hfs"
    assert c.mode.currentData() == "hfs"
    assert not c._f_nu.isVisibleTo(pane)
    document.undo_stack.redo()
    assert c.mode.currentData() == "cast"


def test_spin_stream_is_one_undo_step(pane, document):
    c = pane.controls
    start = document.undo_stack.count()
    for q in (20, 21, 22, 23):
        c.frames.setValue(q)
    assert document.settings.frames == 23
    assert document.undo_stack.count() == start + 1
    document.undo_stack.undo()
    assert document.settings.frames == 19 and c.frames.value() == 19


def test_only_relevant_parameters_are_shown(pane, document):
    c = pane.controls

    def visible(w):
        return w.isVisibleTo(pane)

    assert visible(c._f_ratio) and not visible(c._f_curve)  # linear law: r
    assert visible(c._f_order) and visible(c._f_alpha)  # HFS
    c.law.setCurrentIndex(c.law.findData("ease"))
    c.law.activated.emit(c.law.currentIndex())
    assert not visible(c._f_ratio)
    c.law.setCurrentIndex(c.law.findData("curve"))
    c.law.activated.emit(c.law.currentIndex())
    assert document.settings.law == "curve" and document.settings.law_points is not None
    assert visible(c._f_curve)
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(
        mode="linear")))
    assert not visible(c._f_order) and not visible(c._f_nu)
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(
        mode="cast", phase_modes=("linear", "linear", "polar"))))
    assert not visible(c._f_order)  # no HFS phase: no substitution order
    assert visible(c._f_phase_modes)


def test_phases_and_q(pane, document):
    c = pane.controls
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(mode="cast")))
    assert c.auto_phases.isChecked()
    assert (c.q1.value(), c.q2.value(), c.q3.value()) == document.settings.effective_phases()
    c.q1.setValue(5)
    assert document.settings.phases == (5, c.q2.value(), c.q3.value())
    assert document.settings.frames == sum(document.settings.phases)
    assert not c.auto_phases.isChecked()
    c.frames.setValue(document.settings.frames + 4)  # the middle phase takes the change
    q1, q2, q3 = document.settings.phases
    assert q1 == 5 and q1 + q2 + q3 == document.settings.frames
    c.auto_phases.setChecked(True)
    assert document.settings.phases is None


def test_invalid_value_is_refused_with_a_message(pane, document):
    c = pane.controls
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(mode="cast")))
    count = document.undo_stack.count()
    c.frames.setValue(2)  # casting needs Q >= 3
    assert document.settings.frames == 19
    assert c.frames.value() == 19
    assert "Q >= 3" in c.message.text()
    assert document.undo_stack.count() == count


def test_drawn_law_curve_drag_is_one_command(pane, document, qtbot):
    c = pane.controls
    c.law.setCurrentIndex(c.law.findData("curve"))
    c.law.activated.emit(c.law.currentIndex())
    ed = c.curve
    qtbot.waitExposed(ed)
    before = document.settings.law_points
    count = document.undo_stack.count()
    start = ed._to_px(*before[0]).toPoint()
    qtbot.mousePress(ed, Qt.MouseButton.LeftButton, pos=start)
    for dy in (-3, -6, -9, -12):
        qtbot.mouseMove(ed, QPoint(start.x(), start.y() + dy))
    qtbot.mouseRelease(ed, Qt.MouseButton.LeftButton, pos=QPoint(start.x(), start.y() - 12))
    after = document.settings.law_points
    assert after[0][1] > before[0][1]
    assert document.undo_stack.count() == count + 1
    np.testing.assert_allclose(pane.frames(), expected(document), atol=1e-12)
    # double-click adds a point, right-click removes it
    empty = ed._to_px(0.5, 0.05).toPoint()
    qtbot.mouseDClick(ed, Qt.MouseButton.LeftButton, pos=empty)
    assert len(document.settings.law_points) == 3
    qtbot.mouseClick(ed, Qt.MouseButton.RightButton,
                     pos=ed._to_px(*document.settings.law_points[1]).toPoint())
    assert len(document.settings.law_points) == 2
    document.undo_stack.undo()
    assert len(document.settings.law_points) == 3


# -- scrubbing and playing ----------------------------------------------------------------
def test_the_frame_label_fits_every_frame_at_one_size(pane, document):
    # a size that cannot change (minimum = maximum): a new frame's text asks nothing of
    # the transport row's layout, so a scrub step repaints the label, not the tab widget
    label = pane.frame_label
    for frames in (19, 240, 2000):
        document.undo_stack.push(
            SetSettingsCommand(document, document.settings.replace(frames=frames)))
        total = document.total_frames()
        assert label.minimumSize() == label.maximumSize() == label.size()
        assert label.width() >= 92
        room = label.contentsRect().width()
        widths = {label.fontMetrics().horizontalAdvance(f"frame {q}/{total}")
                  for q in range(total + 1)}
        assert max(widths) <= room
        document.set_frame(total)
        assert label.text() == f"frame {total}/{total}"
        assert label.size() == label.minimumSize()
    font = label.font()  # a bigger font: the label grows to fit it
    font.setPointSizeF(font.pointSizeF() * 2)
    label.setFont(font)
    assert label.minimumSize() == label.maximumSize()
    assert label.fontMetrics().horizontalAdvance(label.text()) <= label.contentsRect().width()


def test_scrubber_sets_the_frame_and_follows_it(pane, document):
    pane.scrubber.setValue(5)
    assert document.frame == 5
    assert pane.frame_label.text() == "frame 5/19"
    document.set_frame(11)
    assert pane.scrubber.value() == 11
    assert pane.frame_label.text() == "frame 11/19"


def test_keyboard(pane, document, qtbot):
    pane.scrubber.setFocus()
    qtbot.waitUntil(pane.scrubber.hasFocus)
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_Right)
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_Right)
    assert document.frame == 2
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_Left)
    assert document.frame == 1
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_End)
    assert document.frame == 19
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_Home)
    assert document.frame == 0
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_Space)
    assert pane.player.is_playing()
    qtbot.keyClick(pane.scrubber, Qt.Key.Key_Space)
    assert not pane.player.is_playing()


def test_play_advances_and_stops_at_the_end(pane, document, qtbot):
    document.set_view(loop=False, fps=120.0)
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(frames=6)))
    seen = []
    document.frame_changed.connect(seen.append)
    pane.play_action.trigger()
    assert pane.player.is_playing() and pane.play_action.text() == "Pause"
    qtbot.waitUntil(lambda: not pane.player.is_playing(), timeout=5000)
    assert seen == [1, 2, 3, 4, 5, 6]
    assert document.frame == 6 and pane.play_action.text() == "Play"


def test_play_loops(pane, document, qtbot):
    document.set_view(loop=True, fps=120.0)
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(frames=3)))
    seen = []
    document.frame_changed.connect(seen.append)
    pane.player.play()
    qtbot.waitUntil(lambda: len(seen) >= 9, timeout=5000)
    pane.player.pause()
    assert seen[:9] == [1, 2, 3, 0, 1, 2, 3, 0, 1]


def test_play_ping_pong(pane, document, qtbot):
    document.set_view(loop=True, pingpong=True, fps=120.0)
    assert pane.pingpong_action.isChecked() and pane.player.pingpong
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(frames=3)))
    seen = []
    document.frame_changed.connect(seen.append)
    pane.player.play()
    qtbot.waitUntil(lambda: len(seen) >= 10, timeout=5000)
    pane.player.pause()
    assert seen[:10] == [1, 2, 3, 2, 1, 0, 1, 2, 3, 2]


@pytest.mark.parametrize("loop, pingpong, walk, stops", [
    (False, False, [1, 2, 3], True),
    (True, False, [1, 2, 3, 0, 1, 2, 3, 0], False),
    (True, True, [1, 2, 3, 2, 1, 0, 1, 2, 3, 2], False),
    (False, True, [1, 2, 3, 2, 1, 0], True),
])
def test_next_frame_rule(loop, pingpong, walk, stops):
    q, d, keep, seen = 0, 1, True, []
    while keep and len(seen) < len(walk):
        q, d, keep = next_frame(q, 3, d, loop, pingpong)
        seen.append(q)
    assert seen == walk
    assert (not keep) == stops


def test_loop_and_fps_are_view_state(pane, document):
    pane.loop_action.setChecked(False)
    assert document.view.loop is False and not pane.player.loop
    pane.fps.setValue(24.0)
    assert document.view.fps == 24.0 and pane.player.fps == 24.0
    pane.onion.setValue(4)
    assert document.view.onion == 4
    assert document.undo_stack.count() == 0  # view choices are not edits


# -- plots, flags, menus ------------------------------------------------------------------
def test_plots_show_progress_and_the_current_frame(pane, document):
    q = frame_store(document).quality()
    x, y = pane.plots.from_start.getData()
    np.testing.assert_allclose(y, q.from_start / q.total)
    s = document.settings
    np.testing.assert_allclose(y, core.progress(s.frames, s.law, s.ratio), atol=1e-9)  # HFS
    document.set_frame(9)
    assert all(line.value() == 9 for line in pane.plots.lines)
    heights = pane.plots.cross_bars.opts["height"]
    np.testing.assert_array_equal(heights, np.maximum(q.crossings, 0))


def test_scrubber_flags_frames_that_cross_themselves(pane, document):
    t = np.linspace(0, 2 * np.pi, 64, endpoint=False) + 0.013
    eight = np.sin(t) + 1j * np.sin(t) * np.cos(t)  # crosses itself once
    document.undo_stack.push(SetShapeEnd(document, eight))
    q = frame_store(document).quality()
    flagged = [int(i) for i in np.nonzero(q.crossings > 0)[0]]
    assert flagged and flagged[-1] == document.settings.frames
    assert q.crossings[-1] == 1
    assert pane.scrubber.flags() == flagged
    x = pane.scrubber.flag_x(flagged[-1])
    assert x > pane.scrubber.flag_x(0)


def SetShapeEnd(document, z):
    from fdstudio.model import SetShapeCommand

    return SetShapeCommand(document, "end", z, "Set end")


def test_menu_actions(pane, document):
    acts = {a.text(): a for a in pane.menu_actions() if not a.isSeparator()}
    for name in ("Play", "First Frame", "Last Frame", "Loop", "Ping-pong", "Compare Modes",
                 "Export Contact Sheet…", "Export…"):
        assert name in acts
    acts["Last Frame"].trigger()
    assert document.frame == 19
    acts["First Frame"].trigger()
    assert document.frame == 0
    acts["Next Frame"].trigger()
    assert document.frame == 1
    acts["Compare Modes"].trigger()
    assert document.view.compare is True and pane.compare.isVisible()
    acts["Compare Modes"].trigger()
    assert not pane.compare.isVisible()


def test_settings_from_a_loaded_project(pane, document):
    state = document.state()
    state = state.with_pair(settings=MorphSettings(mode="polar", frames=8)).replace(frame=3)
    document.load_state(state)
    assert pane.controls.mode.currentData() == "polar"
    assert pane.scrubber.maximum() == 8 and pane.scrubber.value() == 3
    np.testing.assert_allclose(pane.frames(), expected(document), atol=1e-12)


def test_main_window_finds_the_pane(qtbot):
    from fdstudio.ui.main_window import MainWindow

    w = MainWindow()
    qtbot.addWidget(w)
    assert isinstance(w.timeline, TimelinePane)
