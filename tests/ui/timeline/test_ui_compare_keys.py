"""The compare view over the whole animation (issue 13 §2): every segment in the other mode,
on the same matched keys, in sync with the playhead; its scrubber marks the keys."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, Qt

from fdstudio.core.compound import interpolate_matched
from fdstudio.io.project import segment_options
from fdstudio.model.frames import frame_store
from fdstudio.ui.timeline.compare import CompareView

#: the mode and Q of each segment of five_keys (conftest.py)
MODES = ("hfs", "linear", "polar", "cast")
QS = (10, 12, 14, 16)
PARTNERS = ("cast", "cast", "cast", "hfs")  # each segment's default partner


@pytest.fixture
def doc(five_keys):
    """The tests here call the five keys ``doc``."""
    return five_keys


@pytest.fixture
def view(qtbot, doc):
    v = CompareView(doc)
    qtbot.addWidget(v)
    v.resize(900, 520)
    v.show()
    qtbot.waitExposed(v)
    assert frame_store(doc).wait() and v.other.wait()
    return v


def curve_points(item) -> np.ndarray:
    x, y = item.getData()
    return np.asarray(x) + 1j * np.asarray(y)


def expected(doc, modes, qs) -> np.ndarray:
    """Each segment of the document's matched chain in ``modes[i]`` over ``qs[i]`` steps."""
    chain = doc.key_chain().chain
    parts = []
    for i, (mode, q) in enumerate(zip(modes, qs, strict=True)):
        s = doc.segment(i).settings
        s = s.replace(mode=mode, frames=q, phases=None if q != s.frames else s.phases)
        opts = segment_options(s)
        opts.pop("mode")
        z = interpolate_matched(chain.pair(i), q, mode, **opts).frames
        parts.append(z if i == 0 else z[1:])
    return np.concatenate(parts)


def test_every_segment_in_its_partner_mode(view, doc):
    right = view.other.frames()
    assert right.shape == (53, 64)
    np.testing.assert_array_equal(right, expected(doc, PARTNERS, QS))
    # the very same key polygons on both sides at the key frames
    left = frame_store(doc).frames()
    chain = doc.key_chain().chain
    for k, f in enumerate(doc.key_frames()):
        np.testing.assert_array_equal(right[f], chain.key_points(k))
        np.testing.assert_array_equal(right[f], left[f])
    # in between, the modes differ
    assert not np.allclose(right[5], left[5])


def test_follows_the_playhead_over_every_segment(view, doc):
    right = view.other.frames()
    for q, seg, mode in ((5, 0, "casting"), (15, 1, "casting"), (30, 2, "casting"),
                         (40, 3, "HFS")):
        doc.set_frame(q)
        assert view.frame_pair() == (q, q)
        np.testing.assert_array_equal(curve_points(view.right.curve)[:-1], right[q])
        np.testing.assert_array_equal(curve_points(view.left.curve)[:-1],
                                      frame_store(doc).frames()[q])
        local = q - doc.key_frames()[seg]
        title = view.right.plot.titleLabel.text.replace("&nbsp;", " ")
        assert title.lower().startswith(f"{mode.lower()} · {local}/{QS[seg]}"), title
        assert view.mode.currentData() == PARTNERS[seg]
        assert view.position.text() == f"frame {q}/52 · {doc.segment_name(seg)}"


def test_a_mode_chosen_applies_to_every_segment(view, doc):
    view.mode.setCurrentIndex(view.mode.findData("linear"))
    view.mode.activated.emit(view.mode.currentIndex())
    assert doc.view.compare_mode == "linear"
    assert view.other.wait()
    right = view.other.frames()
    np.testing.assert_array_equal(right, expected(doc, ("linear",) * 4, QS))
    # segment 2 is linear already: the same frames as the document's
    np.testing.assert_array_equal(right[10:23], frame_store(doc).frames()[10:23])


def test_another_q_maps_the_progress_through_each_segment(view, doc):
    doc.set_view(compare_frames=20)
    assert view.other.wait()
    right = view.other.frames()
    assert right.shape[0] == 4 * 20 + 1
    np.testing.assert_array_equal(right, expected(doc, PARTNERS, (20,) * 4))
    assert view.other_key_frames() == (0, 20, 40, 60, 80)
    doc.set_frame(22)  # key 3
    assert view.frame_pair() == (22, 40)
    np.testing.assert_array_equal(right[40], doc.key_chain().chain.key_points(2))
    doc.set_frame(29)  # step 7 of 14 in segment 3: half-way, step 10 of 20
    assert view.frame_pair() == (29, 50)
    np.testing.assert_array_equal(curve_points(view.right.curve)[:-1], right[50])


def test_the_scrubber_marks_the_keys_and_scrubs(qtbot, view, doc):
    s = view.scrubber
    assert s.maximum() == 52 and s.keys() == [0, 10, 22, 36, 52] and s.shows_keys()
    s.setValue(30)
    assert doc.frame == 30
    doc.set_frame(12)
    assert s.value() == 12
    # a click on a marker goes to its key; the title and the position line say which
    qtbot.mouseClick(s, Qt.MouseButton.LeftButton, pos=s.key_point(2))
    assert doc.frame == 22
    assert view.position.text() == f"frame 22/52 · {doc.segment_name(2)} · key 3"
    assert "key 3" in view.left.plot.titleLabel.text
    assert "key 3" in view.right.plot.titleLabel.text
    # a marker dragged here moves no key
    start = s.key_point(1)
    qtbot.mousePress(s, Qt.MouseButton.LeftButton, pos=start)
    qtbot.mouseMove(s, QPoint(s.flag_x(30), start.y()))
    qtbot.mouseRelease(s, Qt.MouseButton.LeftButton, pos=QPoint(s.flag_x(30), start.y()))
    assert doc.key_frames() == (0, 10, 22, 36, 52) and doc.undo_stack.count() == 0
    assert doc.frame == 10  # the release is a click on key 2


def test_keys_edited_show_at_once(view, doc):
    from fdstudio.model.key_commands import AddKeyCommand

    doc.undo_stack.push(AddKeyCommand(doc, at_frame=30))
    assert view.scrubber.keys() == [0, 10, 22, 30, 36, 52]
    assert view.other.wait()
    assert view.other.frames().shape[0] == 53
    np.testing.assert_array_equal(view.other.frames()[30], doc.key_chain().chain.key_points(3))


def test_settings_a_segment_cannot_take_are_named(view, doc):
    doc.set_view(compare_frames=2)  # casting needs Q >= 3
    assert "Key 1 → Key 2" in view.note.text() and "Q >= 3" in view.note.text()
    assert view.other.frames() is None
    doc.set_view(compare_frames=0)
    assert view.other.wait() and view.note.text() == ""


def test_a_crossing_frame_says_so_in_its_title(qtbot, document):
    """Second review: a view's title turned red at a self-crossing frame, unexplained."""
    from pathlib import Path

    from fdstudio.io.project import load_project

    path = Path(__file__).resolve().parents[3] / "resources/examples/compound-Hi-to-Oh.fdstudio"
    document.load_state(load_project(path), str(path))
    v = CompareView(document)
    qtbot.addWidget(v)
    v.resize(900, 520)
    v.show()
    qtbot.waitExposed(v)
    v.mode.setCurrentIndex(v.mode.findData("polar"))
    v.mode.activated.emit(v.mode.currentIndex())
    assert frame_store(document).wait() and v.other.wait()
    crossings = v.other.quality().crossings
    assert (crossings > 0).any() and (crossings == 0).any()  # both kinds of frame
    for q in range(document.total_frames() + 1):
        document.set_frame(q)
        title = v.right.plot.titleLabel.text
        assert ("crosses itself" in title) == bool(crossings[q] > 0), (q, title)
        assert "crosses itself" not in v.left.plot.titleLabel.text  # linear: no fold
