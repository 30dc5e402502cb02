"""Keys on the timeline (issue 13 §2): markers on the scrubber (click goes, drag moves one
undo step, refusals say why), the key menu, the segment under the playhead's settings."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QPoint, Qt

from fdstudio import core
from fdstudio.model.key_commands import AddKeyCommand
from fdstudio.ui.timeline import TimelinePane


@pytest.fixture
def three_keys(document):
    """star (0) → heart (Q=20) → circle (Q=20 more): three keys at 0, 20, 40."""
    document.apply_settings(document.settings.replace(frames=20))
    document.undo_stack.push(AddKeyCommand(document, core.preset("circle"), frames=20))
    document.undo_stack.clear()
    assert document.key_frames() == (0, 20, 40)
    return document


@pytest.fixture
def pane(make_pane, three_keys):
    return make_pane(three_keys)


def test_scrubber_runs_over_the_whole_animation(pane, three_keys):
    s = pane.scrubber
    assert s.maximum() == 40
    assert s.keys() == [0, 20, 40] and s.shows_keys()
    pane.last_action.trigger()
    assert three_keys.frame == 40
    assert pane.frame_label.text() == "frame 40/40"


def test_click_on_a_marker_goes_to_its_key(qtbot, pane, three_keys):
    three_keys.set_frame(3)
    qtbot.mouseClick(pane.scrubber, Qt.MouseButton.LeftButton, pos=pane.scrubber.key_point(1))
    assert three_keys.frame == 20
    assert three_keys.current_key == 1


def test_a_click_beside_a_marker_centre_does_not_move_the_key(qtbot, pane, three_keys):
    """A click a few pixels off the marker's centre goes to the key; it moves nothing (the
    pointer must travel the drag distance before a key moves)."""
    from PySide6.QtWidgets import QApplication

    s = pane.scrubber
    pane.resize(640, 360)  # a few pixels a frame, as on a small screen
    qtbot.wait(10)
    off = QApplication.startDragDistance() - 1
    pos = s.key_point(1) + QPoint(off, 0)
    assert s.frame_at(pos.x()) != 20  # that pixel belongs to another frame
    three_keys.set_frame(3)
    qtbot.mousePress(s, Qt.MouseButton.LeftButton, pos=s.key_point(1))
    qtbot.mouseMove(s, pos)
    qtbot.mouseRelease(s, Qt.MouseButton.LeftButton, pos=pos)
    assert three_keys.key_frames() == (0, 20, 40)
    assert three_keys.undo_stack.count() == 0
    assert three_keys.frame == 20 and three_keys.current_key == 1


def test_drag_a_marker_moves_the_key_in_one_undo_step(qtbot, pane, three_keys):
    s = pane.scrubber
    start, end = s.key_point(1), QPoint(s.flag_x(30), s.key_point(1).y())
    qtbot.mousePress(s, Qt.MouseButton.LeftButton, pos=start)
    for x in range(start.x(), end.x(), 7):
        qtbot.mouseMove(s, QPoint(x, start.y()))
    qtbot.mouseMove(s, end)
    assert three_keys.key_frames() == (0, 20, 40)  # nothing moves during the drag
    assert s.dragging_key() == (1, 30)
    qtbot.mouseRelease(s, Qt.MouseButton.LeftButton, pos=end)
    assert three_keys.key_frames() == (0, 30, 40)
    assert three_keys.undo_stack.count() == 1
    assert s.keys() == [0, 30, 40]
    three_keys.undo_stack.undo()
    assert three_keys.key_frames() == (0, 20, 40) and s.keys() == [0, 20, 40]


def test_a_refused_move_says_why_and_changes_nothing(qtbot, pane, three_keys):
    s = pane.scrubber
    said = []
    pane.status_message.connect(said.append)
    start = s.key_point(1)
    end = QPoint(s.flag_x(40), start.y())  # onto key 3: keys keep their order
    qtbot.mousePress(s, Qt.MouseButton.LeftButton, pos=start)
    qtbot.mouseMove(s, end)
    qtbot.mouseRelease(s, Qt.MouseButton.LeftButton, pos=end)
    assert three_keys.key_frames() == (0, 20, 40)
    assert three_keys.undo_stack.count() == 0
    assert said and "keys keep their order" in said[-1]
    assert "keys keep their order" in pane.controls.message.text()


def rest(qtbot, pane) -> None:
    """Let the playhead rest: the segment under it becomes current (keys.REST_MS)."""
    qtbot.waitUntil(lambda: not pane.keys.follower.pending(), timeout=2000)


def test_settings_follow_the_segment_under_the_playhead(qtbot, pane, three_keys):
    c = pane.controls
    three_keys.set_frame(5)
    rest(qtbot, pane)
    assert c.segment.text() == "Key 1 → Key 2" and c.segment.isVisible()
    three_keys.set_frame(25)
    rest(qtbot, pane)
    assert three_keys.current_segment == 1
    assert c.segment.text() == "Key 2 → Key 3"
    # an edit goes to that segment only
    before = three_keys.segment(0).settings
    assert before.mode != "linear"
    c.mode.setCurrentIndex(c.mode.findData("linear"))
    c.mode.activated.emit(c.mode.currentIndex())
    assert three_keys.segment(1).settings.mode == "linear"
    assert three_keys.segment(0).settings == before
    three_keys.set_frame(5)
    rest(qtbot, pane)
    assert c.mode.currentData() == three_keys.segment(0).settings.mode


def test_two_keys_show_no_markers_or_segment_name(qtbot, document):
    p = TimelinePane(document)
    qtbot.addWidget(p)
    p.show()
    assert not p.scrubber.shows_keys() and p.scrubber.key_near(QPoint(0, 1000)) == -1
    assert not p.controls.segment.isVisible()
    document.set_frame(document.settings.frames)
    assert document.current_segment == 0 and document.active == "start"


def test_key_menu_commands(qtbot, pane, three_keys):
    keys = pane.keys
    m = keys.menu(10)
    assert m.add_key.isEnabled() and m.delete.isEnabled()
    m.add_key.trigger()  # make key from frame 10
    assert three_keys.key_frames() == (0, 10, 20, 40)
    assert three_keys.key_count() == 4
    assert keys.menu(20, key=2).add_key.isEnabled() is False  # already a key
    keys.menu(25).duplicate.trigger()  # key 3 (at 20) duplicated: a hold
    assert three_keys.key_count() == 5
    assert three_keys.key(3).same(three_keys.key(2))
    keys.menu(0, key=1).delete.trigger()
    assert three_keys.key_count() == 4
    m = keys.menu(5)
    assert m.loop.isCheckable() and not m.loop.isChecked()
    m.loop.trigger()
    assert three_keys.loop
    assert pane.scrubber.maximum() == three_keys.total_frames() > 40
    assert keys.menu(5).loop.isChecked()
    # copy segment 1's settings to all
    three_keys.set_frame(1)
    rest(qtbot, pane)
    pane.controls.mode.setCurrentIndex(pane.controls.mode.findData("polar"))
    pane.controls.mode.activated.emit(pane.controls.mode.currentIndex())
    keys.menu(1).copy.trigger()
    assert {three_keys.segment(i).settings.mode
            for i in range(three_keys.segment_count())} == {"polar"}
    for _ in range(6):
        three_keys.undo_stack.undo()
    assert three_keys.key_frames() == (0, 20, 40) and not three_keys.loop


def test_delete_disabled_at_two_keys(pane, three_keys):
    pane.keys.menu(0, key=2).delete.trigger()
    assert three_keys.key_count() == 2
    assert not pane.keys.menu(0).delete.isEnabled()


def test_play_runs_over_every_segment(qapp, pane, three_keys):
    three_keys.set_view(loop=False, pingpong=False)
    three_keys.set_frame(0)
    pane.player.play()
    seen = set()
    for _ in range(60):
        pane.player.step()
        qapp.processEvents()  # the player's ticks run in the event loop
        seen.add(three_keys.current_segment)
    assert three_keys.frame == 40 and not pane.player.is_playing()
    assert seen == {0, 1}


def test_plots_run_over_the_animation_and_mark_the_keys(qtbot, pane, three_keys):
    store = pane.store
    assert store.wait()
    pane.plots._on_data()
    x, _ = pane.plots.area.getData()
    assert x is not None and len(x) == 41  # frames 0 … 40, both segments
    assert pane.plots.key_frames_marked() == [20.0]
    lx, ly = pane.plots.law.getData()
    assert lx[0] == 0 and lx[-1] == 40
    three_keys.undo_stack.push(AddKeyCommand(three_keys, at_frame=10))
    assert store.wait()
    pane.plots._on_data()
    assert pane.plots.key_frames_marked() == [10.0, 20.0]


def test_compare_view_runs_over_the_whole_animation(qtbot, pane, three_keys):
    three_keys.set_view(compare=True)
    view = pane.compare
    qtbot.waitExposed(pane.compare_window)
    three_keys.set_frame(25)  # step 5 of segment 2 (frames 20 … 40)
    rest(qtbot, pane)
    assert view.local_frame() == 5
    assert view.frame_pair() == (25, 25)  # the whole animation on both sides
    assert view.other.wait()
    assert view.other.frames().shape[0] == 41
    view._redraw()
    x, _ = view.right.curve.getData()
    assert x is not None and len(x) > 0
    three_keys.set_view(compare=False)


def test_timeline_keys_submenu_acts_at_the_playhead(pane, three_keys):
    """Timeline ▸ Keys (issue 15 §6): the key menu at the playhead, refilled each time it
    opens; on a key's frame its items act on that key."""
    menu = pane.keys.keys_menu()
    assert menu.title() == "&Keys"
    three_keys.set_frame(27)
    menu.aboutToShow.emit()
    texts = [a.text() for a in menu.actions() if not a.isSeparator()]
    assert texts[:3] == ["Add Key Here (frame 27)", "Duplicate Key 2", "Delete Key 2"]
    menu.add_key.trigger()
    assert three_keys.key_frames() == (0, 20, 27, 40)
    assert three_keys.undo_stack.count() == 1
    three_keys.set_frame(27)  # now on key 3's marker
    menu.aboutToShow.emit()
    assert not menu.add_key.isEnabled() and menu.delete.text() == "Delete Key 3"
    menu.delete.trigger()
    assert three_keys.key_frames() == (0, 20, 40)
    three_keys.undo_stack.undo()
    assert three_keys.key_frames() == (0, 20, 27, 40)


def test_a_duplicated_key_is_shown_under_the_playhead(pane, three_keys):
    """Second review: Duplicate Key 2 made the copy the key edited (the settings row said
    Key 3 → Key 4) while the playhead stayed on frame 0, in Key 1 → Key 2."""
    three_keys.set_frame(0)
    menu = pane.keys.menu(20, 1)  # right click on key 2's marker
    menu.duplicate.trigger()
    doc = three_keys
    assert doc.key_count() == 4 and doc.undo_stack.count() == 1
    assert doc.segment_at(doc.frame) == doc.current_segment
    assert doc.frame == doc.key_frames()[doc.current_key]
    # Loop (no key changes): the playhead stays where it is
    doc.set_frame(5)
    pane.keys.follower.flush()
    menu = pane.keys.menu(5)
    menu.loop.trigger()
    assert doc.loop and doc.frame == 5
