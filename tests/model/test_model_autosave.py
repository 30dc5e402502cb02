"""Autosave: written on a timer while modified, removed when clean, recovered intact."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio.model import SwapShapesCommand
from fdstudio.model.autosave import AUTOSAVE_NAME, Autosaver, default_autosave_path


@pytest.fixture
def autosaver(document, tmp_path):
    saver = Autosaver(document, tmp_path / "app" / AUTOSAVE_NAME, interval_ms=20)
    saver.start()
    yield saver
    saver.stop()


def test_default_path_is_in_app_data():
    path = default_autosave_path()
    assert path.endswith(AUTOSAVE_NAME)


def test_nothing_written_while_clean(autosaver, qtbot):
    qtbot.wait(100)
    assert not autosaver.exists()


def test_written_while_modified_and_recovered(autosaver, document, qtbot):
    document.undo_stack.push(SwapShapesCommand(document))
    with qtbot.waitSignal(autosaver.written, timeout=2000):
        pass
    assert autosaver.exists()
    state = autosaver.recover()
    np.testing.assert_array_equal(state["start"], document.shape("start"))
    np.testing.assert_array_equal(state["end"], document.shape("end"))
    assert state["settings"] == document.settings


def test_written_once_per_change(autosaver, document, qtbot):
    document.undo_stack.push(SwapShapesCommand(document))
    seen = []
    autosaver.written.connect(seen.append)
    qtbot.waitUntil(lambda: len(seen) == 1, timeout=2000)
    qtbot.wait(150)
    assert len(seen) == 1  # unchanged since: no rewrite
    document.undo_stack.push(SwapShapesCommand(document))
    qtbot.waitUntil(lambda: len(seen) == 2, timeout=2000)


def test_origin_is_kept(autosaver, document, qtbot):
    document.set_path("/somewhere/work.fdstudio")
    document.undo_stack.push(SwapShapesCommand(document))
    with qtbot.waitSignal(autosaver.written, timeout=2000):
        pass
    assert autosaver.recover()["origin"] == "/somewhere/work.fdstudio"


def test_removed_when_clean_again(autosaver, document, qtbot):
    document.undo_stack.push(SwapShapesCommand(document))
    with qtbot.waitSignal(autosaver.written, timeout=2000):
        pass
    document.undo_stack.undo()  # back to the saved state: nothing to recover
    assert not autosaver.exists()


def test_discard(autosaver, document):
    document.undo_stack.push(SwapShapesCommand(document))
    assert autosaver.write_now()
    autosaver.discard()
    assert not autosaver.exists()
    autosaver.discard()  # twice is fine


def test_failure_is_reported(document, tmp_path, qtbot):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    saver = Autosaver(document, blocker / "sub" / AUTOSAVE_NAME, interval_ms=10)
    with qtbot.waitSignal(saver.failed) as sig:
        assert not saver.write_now()
    assert "Autosave failed" in sig.args[0]
