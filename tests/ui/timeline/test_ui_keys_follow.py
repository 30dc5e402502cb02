"""The segment under the playhead becomes current once the playhead rests (issue 13 §2,
coalesced so that scrubbing across segments repaints only the frame): the controls then
show that segment's settings; playback switches as it crosses a boundary."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QEvent, QPoint, Qt

from fdstudio.ui.timeline.keys import REST_MS

#: one mode and Q per segment of five_keys (conftest.py), so the controls tell them apart
MODES = ("hfs", "linear", "polar", "cast")
QS = (10, 12, 14, 16)


@pytest.fixture
def pane(make_pane, five_keys):
    return make_pane(five_keys)


def shows_segment(pane, doc, j: int) -> bool:
    c = pane.controls
    return (doc.current_segment == j and c.segment.text() == doc.segment_name(j)
            and c.mode.currentData() == MODES[j] and c.frames.value() == QS[j])


def test_scrubbing_across_segments_switches_once_the_playhead_rests(qtbot, qapp, pane,
                                                                   five_keys):
    doc = five_keys
    # what earlier tests left to delete is deleted first: in a whole run that took 150 ms
    # of the 50 ms wait below (the spectrum tests' plots), and the rest timer fired in it
    qapp.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    qapp.processEvents()
    assert shows_segment(pane, doc, 0)
    switches = []
    doc.current_key_changed.connect(switches.append)
    # a scrub through every segment, faster than REST_MS a frame: nothing switches yet
    for q in (3, 15, 30, 45, 50, 40, 25, 11, 27):
        doc.set_frame(q)
    assert switches == [] and pane.keys.follower.pending()
    assert shows_segment(pane, doc, 0)  # what was shown stays shown while scrubbing
    # the playhead rests on frame 27, in segment 2 (frames 22 … 36)
    qtbot.wait(REST_MS // 3)
    assert switches == []
    qtbot.waitUntil(lambda: not pane.keys.follower.pending(), timeout=3 * REST_MS + 1000)
    assert shows_segment(pane, doc, 2)
    assert switches == [2]  # one switch for the whole scrub
    assert doc.settings == doc.segment(2).settings


def test_every_segment_once_rested(qtbot, pane, five_keys):
    doc = five_keys
    for j, q in ((3, 40), (1, 12), (0, 0), (3, 52), (2, 22), (1, 21)):
        doc.set_frame(q)
        qtbot.waitUntil(lambda: not pane.keys.follower.pending(), timeout=2000)
        assert shows_segment(pane, doc, j), (j, q)


def test_back_in_the_segment_shown_cancels_the_switch(qtbot, pane, five_keys):
    doc = five_keys
    doc.set_frame(30)
    assert pane.keys.follower.pending()
    doc.set_frame(4)  # back in segment 0 before the playhead rested
    assert not pane.keys.follower.pending()
    qtbot.wait(REST_MS + 50)
    assert shows_segment(pane, doc, 0)


def test_releasing_the_scrubber_switches_at_once(qtbot, pane, five_keys):
    s = pane.scrubber
    y = s.height() // 2
    qtbot.mousePress(s, Qt.MouseButton.LeftButton, pos=s.rect().center())  # handle under it
    x = s.flag_x(42)
    qtbot.mouseMove(s, pos=QPoint(x, y))
    assert five_keys.frame == 42 and five_keys.current_segment == 0
    qtbot.mouseRelease(s, Qt.MouseButton.LeftButton, pos=QPoint(x, y))
    assert not pane.keys.follower.pending()
    assert shows_segment(pane, five_keys, 3)


def test_playback_shows_the_segment_played(qapp, pane, five_keys):
    doc = five_keys
    doc.set_view(loop=False, pingpong=False)
    pane.player.play()
    seen = []
    while pane.player.is_playing():
        pane.player.step()
        # the switch is made once the frame crossing the boundary is painted, before the
        # next tick; crossings within REST_MS of the last switch wait for REST_MS
        assert doc.current_segment == doc.segment_at(doc.frame) or pane.keys.follower.pending()
        qapp.processEvents()
        if not seen or seen[-1] != doc.current_segment:
            seen.append(doc.current_segment)
    assert doc.frame == 52
    # the pause at the end shows the last segment
    assert shows_segment(pane, doc, 3)
    assert seen[0] == 0 and seen[-1] == 3 and 1 in seen


def test_a_key_chosen_by_hand_is_kept(qtbot, pane, five_keys):
    doc = five_keys
    doc.set_frame(30)
    qtbot.mouseClick(pane.scrubber, Qt.MouseButton.LeftButton,
                     pos=pane.scrubber.key_point(4))  # the last key: segment 3's end
    assert doc.frame == 52 and doc.current_key == 4 and doc.active == "end"
    qtbot.wait(REST_MS + 50)
    assert doc.current_key == 4 and shows_segment(pane, doc, 3)


def test_no_switch_under_a_shape_drag(qtbot, pane, five_keys):
    doc = five_keys
    doc.set_frame(30)
    doc.begin_preview("start")
    qtbot.wait(2 * REST_MS + 50)
    assert doc.current_segment == 0 and pane.keys.follower.pending()
    doc.end_preview("start")
    qtbot.waitUntil(lambda: not pane.keys.follower.pending(), timeout=2000)
    assert shows_segment(pane, doc, 2)
