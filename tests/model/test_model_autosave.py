"""Autosave: written on a timer while modified, removed when clean, recovered intact."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QLockFile

from fdstudio.model import Document, SwapShapesCommand
from fdstudio.model.autosave import (
    AUTOSAVE_NAME,
    LOCK_SUFFIX,
    Autosaver,
    default_autosave_path,
    find_orphans,
)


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


# -- one autosave per document per running instance ---------------------------------------
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def make_doc(qapp):
    """Documents that outlive the test's locals: a saver and its document freed together
    as plain locals crash PySide at the end of a test, so the documents go last."""
    made = []

    def make():
        made.append(Document())
        return made[-1]

    yield make

#: another running instance: writes its autosave under a lock, reports, then waits
INSTANCE = textwrap.dedent("""
    import sys, time
    from PySide6.QtCore import QCoreApplication
    app = QCoreApplication(["fdstudio"])
    from fdstudio.model import Document, SwapShapesCommand
    from fdstudio.model.autosave import Autosaver
    doc = Document()
    saver = Autosaver(doc, sys.argv[1])
    doc.undo_stack.push(SwapShapesCommand(doc))
    assert saver.write_now()
    print(saver.path, flush=True)
    if sys.argv[2] == "quit":
        saver.shutdown()
        print("quit", flush=True)
    time.sleep(120)
""")


def _instance(path, mode="stay"):
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    proc = subprocess.Popen([sys.executable, "-c", INSTANCE, str(path), mode], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    own = proc.stdout.readline().strip()
    assert own, proc.stderr.read()
    return proc, Path(own)


def _kill(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)


def test_two_autosavers_on_one_path_get_their_own_files(make_doc, tmp_path):
    wanted = tmp_path / "app" / AUTOSAVE_NAME
    a_doc, b_doc = make_doc(), make_doc()
    a = Autosaver(a_doc, wanted)
    b = Autosaver(b_doc, wanted)
    assert a.path == str(wanted) and b.path != a.path
    assert a.holds_lock() and b.holds_lock()
    a_doc.undo_stack.push(SwapShapesCommand(a_doc))
    b_doc.undo_stack.push(SwapShapesCommand(b_doc))
    assert a.write_now() and b.write_now()
    # a live owner's file is never offered to the other ...
    assert b.orphans() == [] and a.orphans() == []
    # ... and a clean quit of one removes its own file only
    b.shutdown()
    assert not Path(b.path).exists() and Path(a.path).exists()
    assert not Path(b.path + LOCK_SUFFIX).exists()
    a.shutdown()
    assert not Path(a.path).exists()


def test_a_new_autosaver_never_takes_over_an_existing_file(make_doc, tmp_path):
    wanted = tmp_path / AUTOSAVE_NAME
    wanted.write_text("left by a crash")
    doc = make_doc()
    saver = Autosaver(doc, wanted)
    assert saver.path != str(wanted)
    saver.discard()
    saver.shutdown()
    assert wanted.read_text() == "left by a crash"


@pytest.mark.parametrize("owner", ["live process", "live in this process", "dead process",
                                   "no lock", "clean quit"])
def test_recovery_offered_only_when_the_owner_is_gone(make_doc, tmp_path, owner):
    """An autosave is offered (and may be deleted) only when its owner is gone."""
    wanted = tmp_path / AUTOSAVE_NAME
    proc = None
    if owner == "live in this process":
        doc = make_doc()
        other = Autosaver(doc, wanted)
        doc.undo_stack.push(SwapShapesCommand(doc))
        assert other.write_now()
        theirs = Path(other.path)
    elif owner == "no lock":  # an autosave of FD Studio 0.1, or a lock removed by hand
        theirs = wanted
        from fdstudio.io.project import save_project
        save_project(theirs, make_doc().state())
    else:
        proc, theirs = _instance(wanted, "quit" if owner == "clean quit" else "stay")
        if owner == "clean quit":
            assert proc.stdout.readline().strip() == "quit"
        if owner == "dead process":
            _kill(proc)  # SIGKILL: the lock file stays, naming a dead PID
            assert Path(str(theirs) + LOCK_SUFFIX).exists()
    try:
        mine_doc = make_doc()
        mine = Autosaver(mine_doc, wanted)
        if owner != "clean quit":  # a name still in use is never reused
            assert mine.path != str(theirs)
        found = mine.orphans()
        if owner in ("dead process", "no lock"):
            assert [o.path for o in found] == [str(theirs)]
            state = found[0].load()
            assert state["start"].size >= 3
            found[0].discard()  # declined: removed, with its lock
            assert not theirs.exists()
            assert not Path(str(theirs) + LOCK_SUFFIX).exists()
        elif owner == "clean quit":
            assert found == [] and not theirs.exists()
        else:
            assert found == []
            assert theirs.exists()  # untouched
        mine.shutdown()
    finally:
        if proc is not None:
            _kill(proc)


def test_an_orphan_is_locked_while_offered(make_doc, tmp_path):
    """Two instances starting together never both offer the same autosave."""
    wanted = tmp_path / AUTOSAVE_NAME
    proc, theirs = _instance(wanted)
    _kill(proc)
    first = find_orphans(tmp_path)
    assert [o.path for o in first] == [str(theirs)]
    assert find_orphans(tmp_path) == []  # held by the first while it asks
    first[0].release()  # "not now": kept for a later start
    again = find_orphans(tmp_path)
    assert [o.path for o in again] == [str(theirs)]
    again[0].release()


def test_user_projects_beside_autosaves_are_not_orphans(make_doc, tmp_path):
    from fdstudio.io.project import save_project

    for name in ("autosave-notes.fdstudio", "a.fdstudio", "autosave.fdstudio.bak"):
        save_project(tmp_path / name, make_doc().state())
    assert find_orphans(tmp_path) == []
    assert len(list(tmp_path.iterdir())) == 3


def test_stale_lock_without_a_file_is_cleaned(make_doc, tmp_path):
    wanted = tmp_path / AUTOSAVE_NAME
    proc, theirs = _instance(wanted, "quit")
    assert proc.stdout.readline().strip() == "quit"
    _kill(proc)
    lock = QLockFile(str(wanted) + LOCK_SUFFIX)
    assert not Path(lock.fileName()).exists()
    assert find_orphans(tmp_path) == []


def test_the_default_location_also_offers_a_0_1_autosave(make_doc):
    from fdstudio.io.project import save_project

    legacy = Path(default_autosave_path()).parent.parent / AUTOSAVE_NAME
    legacy.parent.mkdir(parents=True, exist_ok=True)
    save_project(legacy, make_doc().state())
    try:
        saver = Autosaver(make_doc())
        assert Path(saver.path).parent.name == "autosave"
        found = saver.orphans()
        assert str(legacy) in [o.path for o in found]
        for o in found:
            o.release()
        saver.shutdown()
    finally:
        legacy.unlink(missing_ok=True)
