"""The timeline's cut-off box beside ν (docs/math.md §8, soft casting): shown for casting
only, one undo step that changes the in-betweens to the engine's soft casting and whose
undo restores them bit for bit, a tooltip in words."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.model.frames import frame_store

CAST = MorphSettings(mode="cast", frames=20, law="uniform", nu=2)


@pytest.fixture
def pane(make_pane, document):
    document.apply_settings(CAST)
    document.undo_stack.clear()
    return make_pane(document)


def _frames(document) -> np.ndarray:
    store = frame_store(document)
    assert store.wait()
    return np.array(store.frames())


def test_the_box_sits_beside_nu_for_casting_only(pane, document):
    box = pane.controls.cutoff
    assert box.text() == "soft" and not box.isChecked()
    assert box.isVisibleTo(pane) and pane.controls.nu.isVisibleTo(pane)
    assert box.parentWidget() is pane.controls.nu.parentWidget()  # one field with ν
    tip = box.toolTip()
    for words in ("Sharp", "Soft (Gaussian)", "ripples", "width of ν", "smooth the key "
                  "shape continuously", "middle phase"):
        assert words in tip, words
    document.undo_stack.push(_set(document, mode="hfs"))
    assert not box.isVisibleTo(pane)


def _set(document, **changes):
    from fdstudio.model import SetSettingsCommand

    return SetSettingsCommand(document, document.settings.replace(**changes))


def test_soft_changes_the_frames_and_undo_restores_them(pane, document):
    before = _frames(document)
    pane.controls.cutoff.click()
    assert document.settings.cutoff == "soft"
    assert document.undo_stack.count() == 1
    assert document.undo_stack.undoText() == "Cut-off: Soft (Gaussian)"
    # the side phases' modes are not read under soft casting: only the middle one is set
    assert [box.isEnabled() for box in pane.controls.phase_modes] == [False, True, False]
    after = _frames(document)
    assert after[0].tobytes() == before[0].tobytes()
    assert after[-1].tobytes() == before[-1].tobytes()
    assert not np.allclose(after[1:-1], before[1:-1])
    a, b = document.matched_pair()
    s = document.settings
    want = core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())
    assert after.tobytes() == want.tobytes()
    assert s.interpolation_options()["cutoff"] == "soft"
    document.undo_stack.undo()
    assert document.settings.cutoff == "sharp"
    assert not pane.controls.cutoff.isChecked()
    assert all(box.isEnabled() for box in pane.controls.phase_modes)
    assert _frames(document).tobytes() == before.tobytes()
    document.undo_stack.redo()
    assert pane.controls.cutoff.isChecked()
    assert _frames(document).tobytes() == after.tobytes()
    pane.controls.cutoff.click()
    assert document.undo_stack.undoText() == "Cut-off: Sharp"
    assert _frames(document).tobytes() == before.tobytes()


def test_a_soft_candidate_becomes_settings_with_the_same_frames(document):
    """The Suggest dialog applies auto's candidates as settings: a soft casting candidate
    (:func:`fdstudio.core.soft_cast.soft_candidates`) keeps its cut-off and its frames, and
    a sharp casting candidate turns a soft segment back to sharp."""
    from fdstudio.core import soft_cast
    from fdstudio.ui.timeline import suggest as sg

    a, b = core.match_pair(core.preset("star"), core.preset("heart"))
    current = MorphSettings(mode="hfs", frames=20, law="uniform")
    for _, cand in soft_cast.soft_candidates(a.size, 20):
        s = sg.settings_of(current, cand)
        assert s.cutoff == "soft" and s.nu == cand["nu"]
        kw = dict(cand)
        want = core.interpolate(a, b, 20, kw.pop("mode"), law="uniform", **kw)
        got = core.interpolate(a, b, 20, s.mode, **s.interpolation_options())
        assert got.tobytes() == want.tobytes()
    soft = current.replace(mode="cast", cutoff="soft")
    sharp = sg.settings_of(soft, {"mode": "cast", "nu": 4, "phases": [5, 10, 5],
                                  "phase_modes": ["hfs", "linear", "hfs"]})
    assert sharp.cutoff == "sharp"
    assert sg.settings_of(soft, {"mode": "polar"}).cutoff == "soft"  # not read by polar
