"""The Document as an animation: keys, segments, their commands, the chain's cache."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.model import Document
from fdstudio.model.commands import SetShapeCommand
from fdstudio.model.key_commands import (
    AddKeyCommand,
    CopySettingsToAllCommand,
    DeleteKeyCommand,
    DuplicateKeyCommand,
    KeyCommandError,
    MoveKeyCommand,
    ReorderKeysCommand,
    SetLoopCommand,
    SetSegmentCommand,
    SetSegmentSettingsCommand,
)
from fdstudio.model.keyframes import Key, Keyframes, Segment


def ring():
    outer = core.preset("circle@48")
    return core.Shape([outer, 0.4 * outer], [False, True])


def keyframes_state(kf, current_key=0):
    """A document state holding only keys and segments (no two-shape fields)."""
    return {**kf.state(), "current_key": current_key, "active": "start", "frame": 0,
            "selected_k": 2, "view": {}}


def animation(n_keys=4, q=6, n=64, modes=("linear", "hfs", "cast", "polar")):
    """A Document of ``n_keys`` keys, each segment of its own mode."""
    shapes = ["circle", "star:5", "heart", "polygon:4", "star:7", "fig1c"]
    doc = Document()
    keys = tuple(Key.single(core.preset(f"{shapes[i % len(shapes)]}@{n}"))
                 for i in range(n_keys))
    segs = tuple(Segment(MorphSettings(mode=modes[i % len(modes)], frames=q + i))
                 for i in range(n_keys - 1))
    doc.load_state(keyframes_state(Keyframes(keys, segs)))
    return doc


def snapshot(doc):
    return (doc.keyframes, doc.current_key, doc.active, np.array(doc.sequence()),
            doc.key_frames())


def assert_same(a, b):
    assert a[0] == b[0]
    assert a[1:3] == b[1:3]
    assert a[3].shape == b[3].shape
    np.testing.assert_array_equal(a[3], b[3])  # bit for bit
    assert a[4] == b[4]


def test_two_keys_is_the_two_shape_document(document):
    assert document.key_count() == 2 and document.segment_count() == 1
    # a pair of outlines: the chain under the paper's rules (no longer a second path)
    assert document.keyframes.as_drawn and document.key_chain().free_end
    assert document.key_frames() == (0, document.settings.frames)
    a, b = core.match_pair(document.shape("start"), document.shape("end"))
    s = document.settings
    np.testing.assert_array_equal(
        document.sequence(), core.interpolate(a, b, s.frames, s.mode,
                                              **s.interpolation_options()))


def test_load_state_of_keys_and_the_current_pair():
    doc = animation(4)
    assert doc.key_count() == 4 and doc.key_frames() == (0, 6, 13, 21)
    assert doc.total_frames() == 21 and doc.sequence().shape[0] == 22
    doc.set_current_key(2)
    np.testing.assert_array_equal(doc.shape("start"), core.preset("heart@64"))
    np.testing.assert_array_equal(doc.shape("end"), core.preset("polygon:4@64"))
    assert doc.settings.mode == "cast" and doc.segment_name(2) == "Key 3 → Key 4"
    doc.set_current_key(3)  # the last key of an open animation: the end of the last pair
    assert doc.current_segment == 2 and doc.active == "end" and doc.current_key == 3
    assert [doc.segment_at(q) for q in (0, 5, 6, 12, 13, 21)] == [0, 0, 1, 1, 2, 2]
    assert [doc.key_at(q) for q in (0, 5, 6, 20, 21)] == [0, 0, 1, 2, 3]


def test_every_segment_is_the_two_key_interpolation_of_its_matched_pair():
    doc = animation(5)
    frames = doc.sequence()
    chain = doc.key_chain()
    kf = doc.key_frames()
    for i in range(doc.segment_count()):
        s = doc.segment(i).settings
        want = core.interpolate_matched(chain.chain.pair(i), s.frames, s.mode,
                                        **s.interpolation_options()).frames
        np.testing.assert_array_equal(frames[kf[i]:kf[i + 1] + 1], want)
    for k in range(doc.key_count()):  # frame f_k is key k as matched, exactly
        np.testing.assert_array_equal(frames[kf[k]], chain.chain.key_points(k))


def test_editing_one_key_recomputes_only_its_two_segments():
    doc = animation(6)
    before = np.array(doc.sequence())
    chain = doc.key_chain()
    computed = chain.computed
    assert computed == 5
    doc.set_current_key(3)
    z = np.array(doc.shape("start"))
    z[5] += 0.05
    doc.undo_stack.push(SetShapeCommand(doc, "start", z, "Move vertex"))
    after = doc.sequence()
    assert doc.key_chain().computed - computed == 2  # segments 2 and 3, not 5
    kf = doc.key_frames()
    np.testing.assert_array_equal(after[: kf[2] + 1], before[: kf[2] + 1])
    np.testing.assert_array_equal(after[kf[4]:], before[kf[4]:])
    assert not np.array_equal(after[kf[3]], before[kf[3]])
    doc.undo_stack.undo()
    np.testing.assert_array_equal(doc.sequence(), before)  # the chain it had, bit for bit


def test_editing_a_segment_recomputes_only_it():
    doc = animation(5)
    doc.sequence()
    computed = doc.key_chain().computed
    doc.undo_stack.push(SetSegmentSettingsCommand(doc, 2, doc.segment(2).settings.replace(
        mode="linear", law="ease") if "ease" in core.LAWS else
        doc.segment(2).settings.replace(mode="linear")))
    doc.sequence()
    assert doc.key_chain().computed - computed == 1


COMMANDS = {
    "add new shape": lambda d: AddKeyCommand(d, core.preset("fig1c@64")),
    "add between": lambda d: AddKeyCommand(d, core.preset("fig1c@64"), after=1),
    "add compound": lambda d: AddKeyCommand(d, ring(), after=0),
    "add copy": lambda d: AddKeyCommand(d, d.key(0)),
    "make key from frame": lambda d: AddKeyCommand(d, at_frame=9),
    "delete first": lambda d: DeleteKeyCommand(d, 0),
    "delete middle": lambda d: DeleteKeyCommand(d, 2),
    "delete last": lambda d: DeleteKeyCommand(d, 3),
    "move": lambda d: MoveKeyCommand(d, 2, 10),
    "move last": lambda d: MoveKeyCommand(d, 3, 40),
    "reorder": lambda d: ReorderKeysCommand(d, [0, 2, 1, 3]),
    "duplicate": lambda d: DuplicateKeyCommand(d, 1),
    "duplicate last": lambda d: DuplicateKeyCommand(d, 3),
    "segment settings": lambda d: SetSegmentSettingsCommand(
        d, 1, d.segment(1).settings.replace(mode="linear", law="ease-in")
        if "ease-in" in core.LAWS else d.segment(1).settings.replace(mode="linear")),
    "matching settings": lambda d: SetSegmentSettingsCommand(
        d, 1, d.segment(1).settings.replace(common_n=80)),
    "segment pins": lambda d: SetSegmentCommand(
        d, 0, Segment(d.segment(0).settings, pins=(((1.0, 0.0), (0.0, 1.0)),))),
    "copy settings": lambda d: CopySettingsToAllCommand(d, 1),
    "loop": lambda d: SetLoopCommand(d, True),
}


@pytest.mark.parametrize("name", list(COMMANDS))
def test_command_do_undo_redo_bit_exact(name):
    doc = animation(4)
    doc.set_current_key(1)
    before = snapshot(doc)
    cmd = COMMANDS[name](doc)
    doc.undo_stack.push(cmd)
    after = snapshot(doc)
    assert after[0] != before[0]
    assert cmd.text() and doc.undo_stack.count() == 1  # one undo step, with a text
    doc.undo_stack.undo()
    assert_same(snapshot(doc), before)
    doc.undo_stack.redo()
    assert_same(snapshot(doc), after)
    doc.undo_stack.undo()
    assert_same(snapshot(doc), before)


def test_command_texts():
    doc = animation(4)
    assert AddKeyCommand(doc, at_frame=9).text() == "Make key from frame 9"
    assert DeleteKeyCommand(doc, 2).text() == "Delete key 3"
    assert MoveKeyCommand(doc, 2, 10).text() == "Move key 3 to frame 10"
    assert DuplicateKeyCommand(doc, 1).text() == "Duplicate key 2"
    assert (SetSegmentSettingsCommand(doc, 1, doc.segment(1).settings.replace(mode="cast"))
            .text() == "Key 2 → Key 3: Set mode to cast")
    assert CopySettingsToAllCommand(doc, 0).text() == (
        "Copy Key 1 → Key 2's settings to all segments")
    assert SetLoopCommand(doc, True).text() == "Loop the animation"


def test_add_after_the_last_key_and_between():
    doc = animation(3)  # frames 0, 6, 13
    doc.undo_stack.push(AddKeyCommand(doc, core.preset("fig1c@64")))
    assert doc.key_frames() == (0, 6, 13, 20) and doc.current_key == 3
    doc.undo_stack.push(AddKeyCommand(doc, core.preset("circle@30"), after=0))
    assert doc.key_frames() == (0, 3, 6, 13, 20)  # segment 0 split at its middle
    assert doc.segment(0).settings.mode == doc.segment(1).settings.mode == "linear"
    np.testing.assert_array_equal(doc.key(1).points, core.preset("circle@30"))


def test_make_key_from_frame_keeps_the_frames():
    doc = animation(4, modes=("hfs", "linear", "cast"))  # frames 0, 6, 13, 21
    doc.apply_segment_settings(1, doc.segment(1).settings.replace(law="uniform"))
    before = np.array(doc.sequence())
    kf = doc.key_frames()
    q = 9  # inside segment 1 (linear, 6 → 13)
    doc.undo_stack.push(AddKeyCommand(doc, at_frame=q))
    assert doc.key_frames() == (0, 6, 9, 13, 21) and doc.current_key == 2
    np.testing.assert_array_equal(doc.key(2).points, before[q])  # the in-between, exactly
    after = doc.sequence()
    assert after.shape == before.shape
    # every other segment is what it was, bit for bit
    np.testing.assert_array_equal(after[: kf[1] + 1], before[: kf[1] + 1])
    np.testing.assert_array_equal(after[kf[2]:], before[kf[2]:])
    np.testing.assert_array_equal(after[q], before[q])
    # a linear segment at a uniform pace split in two is the same path (to rounding)
    np.testing.assert_allclose(after, before, rtol=0, atol=1e-12)


def test_make_key_from_frame_of_a_compound_animation():
    doc = Document()
    keys = (Key.single(core.preset("circle@64")), Key.from_shape(ring()),
            Key.single(core.preset("heart@64")))
    segs = (Segment(MorphSettings(mode="linear", frames=8)),
            Segment(MorphSettings(mode="hfs", frames=8)))
    doc.load_state(keyframes_state(Keyframes(keys, segs)))
    before = np.array(doc.sequence())
    doc.undo_stack.push(AddKeyCommand(doc, at_frame=4))
    assert len(doc.key(1).holes) == 2 and doc.key(1).holes[1]  # the hole, growing
    after = doc.sequence()
    np.testing.assert_array_equal(after[4], before[4])
    np.testing.assert_array_equal(after[8:], before[8:])


def test_refusals_leave_the_document_untouched():
    doc = Document()
    before = snapshot(doc)
    with pytest.raises(KeyCommandError, match="at least two keys"):
        DeleteKeyCommand(doc, 1)
    doc4 = animation(4)  # frames 0, 6, 13, 21
    with pytest.raises(KeyCommandError, match="after frame 6 and before frame 21"):
        MoveKeyCommand(doc4, 2, 21)
    with pytest.raises(KeyCommandError, match="after frame 6"):
        MoveKeyCommand(doc4, 2, 6)
    with pytest.raises(KeyCommandError, match="cannot move"):
        MoveKeyCommand(doc4, 0, 3)
    with pytest.raises(KeyCommandError, match="already key 2"):
        AddKeyCommand(doc4, at_frame=6)
    with pytest.raises(KeyCommandError, match="inside the animation"):
        AddKeyCommand(doc4, at_frame=21)
    with pytest.raises(KeyCommandError, match="every key once"):
        ReorderKeysCommand(doc4, [0, 0, 1, 2])
    with pytest.raises(KeyCommandError, match="Q >= 3"):  # casting over 2 steps
        MoveKeyCommand(doc4, 3, 15)
    assert_same(snapshot(doc), before)
    assert doc.undo_stack.count() == doc4.undo_stack.count() == 0


def test_move_changes_both_neighbours_only():
    doc = animation(4)  # 0, 6, 13, 21
    doc.undo_stack.push(MoveKeyCommand(doc, 1, 4))
    assert doc.key_frames() == (0, 4, 13, 21)
    assert [doc.segment(i).settings.frames for i in range(3)] == [4, 9, 8]


def test_delete_merges_two_segments():
    doc = animation(4)  # 0, 6, 13, 21
    doc.undo_stack.push(DeleteKeyCommand(doc, 2))
    assert doc.key_frames() == (0, 6, 21)
    assert doc.segment(1).settings.mode == "hfs"  # the settings of the segment before


def test_loop_closes_on_key_0():
    doc = animation(3)
    doc.undo_stack.push(SetLoopCommand(doc, True))
    assert doc.loop and doc.segment_count() == 3 and doc.key_frames() == (0, 6, 13, 20)
    frames = doc.sequence()
    assert frames.shape[0] == 21
    np.testing.assert_array_equal(frames[20], frames[0])
    doc.set_current_key(2)
    assert doc.current_segment == 2 and doc.active == "start"  # the closing segment


def test_matching_settings_are_the_animations():
    doc = animation(4)
    doc.undo_stack.push(SetSegmentSettingsCommand(
        doc, 2, doc.segment(2).settings.replace(common_n=100, align=False)))
    assert {doc.segment(i).settings.common_n for i in range(3)} == {100}
    assert {doc.segment(i).settings.align for i in range(3)} == {False}
    assert doc.sequence().shape[1] == 100


def test_signals():
    doc = animation(4)
    log = []
    for name in ("keys_changed", "key_shape_changed", "segment_changed",
                 "current_key_changed", "shape_changed", "settings_changed"):
        getattr(doc, name).connect(lambda *a, _n=name: log.append((_n, a)))
    doc.set_current_key(2)
    assert ("current_key_changed", (2,)) in log and ("settings_changed", ()) in log
    log.clear()
    doc.undo_stack.push(SetSegmentSettingsCommand(doc, 0, doc.segment(0).settings.replace(
        mode="hfs")))
    assert log == [("segment_changed", (0,))]  # not the current pair's settings
    log.clear()
    doc.undo_stack.push(MoveKeyCommand(doc, 1, 3))
    assert ("keys_changed", ()) in log
    log.clear()
    z = np.array(doc.key(0).points) * 1.1
    doc.apply_key(0, Key.single(z))
    assert log == [("key_shape_changed", (0,))]  # outside the current pair


def test_state_round_trip_through_a_project_file(tmp_path):
    from fdstudio.io.project import load_project, read_animation, save_project

    doc = animation(4)
    doc.undo_stack.push(SetLoopCommand(doc, True))
    doc.undo_stack.push(AddKeyCommand(doc, ring(), after=1))
    doc.set_current_key(2)
    path = tmp_path / "anim.fdstudio"
    save_project(path, doc.state())
    other = Document()
    other.load_state(load_project(path), str(path))
    assert other.keyframes == doc.keyframes and other.current_key == 2
    np.testing.assert_array_equal(other.sequence(), doc.sequence())
    frames, keys, _, _ = read_animation(path).frames()  # the CLI's view of the same file
    np.testing.assert_array_equal(frames, doc.sequence())
    assert tuple(keys) == doc.key_frames()


def test_frame_store_computes_the_whole_animation_in_the_worker(qapp, monkeypatch):
    from fdstudio.model.frames import SequenceComputer, frame_store

    monkeypatch.setattr(SequenceComputer, "sync_samples", 0)
    doc = animation(5)
    store = frame_store(doc)
    assert store.wait()
    want = animation(5).sequence()
    np.testing.assert_array_equal(store.frames(), want)
    assert doc.cached_sequence() is not None  # handed back to the Document
    assert store.key_indices() == doc.key_frames() == (0, 6, 13, 21, 30)
    chain = doc.key_chain()
    assert chain.computed == 4  # the worker's segments are the chain's own
    doc.set_current_key(2)
    doc.apply_shape("start", np.array(doc.shape("start")) * 1.05)
    assert store.wait()
    assert doc.key_chain().computed - 4 == 2
    np.testing.assert_array_equal(store.frames(), doc.sequence())


def _random_key_edit(doc, rng):
    kind = rng.choice(["shape", "add", "frame-key", "delete", "move", "reorder", "duplicate",
                       "segment", "copy", "loop", "current"])
    count = doc.key_count()
    i = int(rng.integers(count))
    try:
        if kind == "shape":
            doc.set_current_key(i)
            z = np.array(doc.shape())
            z[int(rng.integers(z.size))] += complex(*rng.normal(0, 0.05, 2))
            return SetShapeCommand(doc, doc.active, z, "Move vertex")
        if kind == "add":
            shape = core.preset(str(rng.choice(["circle", "star:5", "heart", "fig1c"])),
                                int(rng.integers(40, 80)))
            return AddKeyCommand(doc, shape, after=i)
        if kind == "frame-key":
            return AddKeyCommand(doc, at_frame=int(rng.integers(1, doc.total_frames())))
        if kind == "delete":
            return DeleteKeyCommand(doc, i)
        if kind == "move":
            return MoveKeyCommand(doc, i, int(rng.integers(1, doc.total_frames() + 5)))
        if kind == "reorder":
            return ReorderKeysCommand(doc, [int(x) for x in rng.permutation(count)])
        if kind == "duplicate":
            return DuplicateKeyCommand(doc, i)
        if kind == "segment":
            s = int(rng.integers(doc.segment_count()))
            mode = str(rng.choice(["linear", "hfs", "polar", "cast"]))
            return SetSegmentSettingsCommand(doc, s, doc.segment(s).settings.replace(mode=mode))
        if kind == "copy":
            return CopySettingsToAllCommand(doc, int(rng.integers(doc.segment_count())))
        if kind == "loop":
            return SetLoopCommand(doc, not doc.loop)
        doc.set_current_key(i)
    except (KeyCommandError, core.SettingsError):
        return None
    return None


@pytest.mark.parametrize("seed", [0, 1])
def test_random_key_edits_undo_and_redo_bit_exactly(seed):
    rng = np.random.default_rng(seed)
    doc = animation(3, q=5)
    stack = doc.undo_stack
    at_index = {0: snapshot(doc)}
    pushes = 0
    for _ in range(150):
        r = rng.random()
        if (r < 0.25 or stack.count() >= 25) and stack.canUndo():
            stack.undo()
        elif r < 0.35 and stack.canRedo():
            stack.redo()
        else:
            cmd = _random_key_edit(doc, rng)
            if cmd is None:
                continue
            stack.push(cmd)
            pushes += 1
            at_index[stack.index()] = snapshot(doc)
            for k in [k for k in at_index if k > stack.index()]:
                del at_index[k]
            continue
        got = snapshot(doc)
        want = at_index[stack.index()]
        assert got[0] == want[0] and got[4] == want[4]
        np.testing.assert_array_equal(got[3], want[3])
    assert pushes > 30
    while stack.canUndo():
        stack.undo()
    assert_same(snapshot(doc), at_index[0])


def test_undo_changes_the_key_that_was_edited():
    from fdstudio.model.commands import SetSettingsCommand

    doc = animation(5)
    doc.set_current_key(1)
    k1 = np.array(doc.key(1).points)
    doc.undo_stack.push(SetShapeCommand(doc, "start", k1 * 1.2, "Scale"))
    doc.undo_stack.push(SetSettingsCommand(doc, doc.settings.replace(mode="linear")))
    doc.set_current_key(3)  # another pair is current when the user presses undo
    k3 = np.array(doc.key(3).points)
    doc.undo_stack.undo()
    assert doc.segment(1).settings.mode == "hfs" and doc.segment(3).settings.mode == "polar"
    assert doc.current_segment == 1  # the panes show the segment that changed
    doc.set_current_key(3)
    doc.undo_stack.undo()
    np.testing.assert_array_equal(doc.key(1).points, k1)
    np.testing.assert_array_equal(doc.key(3).points, k3)
    assert doc.current_key == 1


@pytest.mark.parametrize("mode", ["linear", "hfs", "cast", "polar"])
def test_a_third_key_keeps_the_first_segments_frames(mode, qtbot):
    """The paper's rules are the document's data (``as_drawn``, issue 22 §4), not a test
    of its kind: adding a key to a pair of outlines drawn clockwise leaves the pair's
    frames as they were (until 0.2 the chain then put them in normal form and they
    jumped)."""
    star = core.preset("star:5@48")[::-1].copy()  # clockwise
    settings = MorphSettings(mode=mode, frames=8, nu=6, phases=(3, 2, 3))
    doc = Document(star, core.preset("heart@40"), settings)
    assert doc.keyframes.as_drawn
    before = np.array(doc.sequence())
    a, b = core.match_pair(star, core.preset("heart@40"))
    np.testing.assert_array_equal(before, core.interpolate(
        a, b, 8, mode, **settings.interpolation_options()))  # the paper's two outlines
    doc.undo_stack.push(AddKeyCommand(doc, core.preset("circle@32")))
    assert doc.key_count() == 3 and doc.keyframes.as_drawn
    np.testing.assert_array_equal(doc.sequence()[:9], before)
    assert core.signed_area(doc.sequence()[4]) < 0  # still clockwise, as drawn
