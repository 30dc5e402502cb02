"""The window's project handling: save/open, bad files, save prompts, recent files,
autosave and recovery, and ``fdstudio FILE`` in a subprocess."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtWidgets import QFileDialog, QMessageBox

from fdstudio import core
from fdstudio.io.project import load_project, save_project, state_to_json
from fdstudio.model import SwapShapesCommand
from fdstudio.model.curve_commands import MoveVerticesCommand

ROOT = Path(__file__).resolve().parents[3]
EXAMPLE = ROOT / "resources" / "examples" / "fig3-casting.fdstudio"
Btn = QMessageBox.StandardButton


@pytest.fixture
def make_window(make_main_window, tmp_path):
    """``make_window(interval_ms=30_000)``: a window not shown, its autosave in ``app/``."""
    def make(interval_ms=30_000):
        return make_main_window(show=False, autosave_interval_ms=interval_ms,
                                autosave_path=tmp_path / "app" / "autosave.fdstudio")
    return make


@pytest.fixture
def window(make_window):
    """Here the window is not shown (main_window/conftest.py's is)."""
    return make_window()


def edit(window):
    doc = window.document
    doc.undo_stack.push(MoveVerticesCommand(doc, doc.active, [3], 0.25 + 0.5j))


def snapshot(doc):
    return (np.array(doc.shape("start")), np.array(doc.shape("end")), doc.settings, doc.path,
            doc.undo_stack.count(), doc.undo_stack.isClean(), doc.active, doc.frame)


def assert_untouched(doc, before):
    after = snapshot(doc)
    np.testing.assert_array_equal(after[0], before[0])
    np.testing.assert_array_equal(after[1], before[1])
    assert after[2:] == before[2:]


def patch_save_dialog(monkeypatch, path):
    monkeypatch.setattr(QFileDialog, "getSaveFileName",
                        staticmethod(lambda *a, **k: (str(path), "")))


def patch_open_dialog(monkeypatch, path):
    monkeypatch.setattr(QFileDialog, "getOpenFileName",
                        staticmethod(lambda *a, **k: (str(path), "")))


# -- save / open ------------------------------------------------------------------------------
def test_save_then_open_round_trip(window, make_window, tmp_path, monkeypatch):
    doc = window.document
    edit(window)
    doc.set_active("end")
    doc.set_frame(5)
    doc.set_view(grid=True)
    path = tmp_path / "work.fdstudio"
    patch_save_dialog(monkeypatch, path)
    assert window.files.save()  # untitled: Save goes through Save As
    assert doc.path == str(path) and doc.undo_stack.isClean()
    other = make_window()
    patch_open_dialog(monkeypatch, path)
    assert other.files.open()
    d2 = other.document
    for w in ("start", "end"):
        np.testing.assert_array_equal(d2.shape(w), doc.shape(w))
    assert (d2.settings, d2.active, d2.frame) == (doc.settings, "end", 5)
    assert d2.view.grid is True and d2.view.curve_range is not None
    assert other.windowTitle() == "work.fdstudio — FD Studio"


def test_saved_view_comes_back_in_every_pane(window, make_window, tmp_path, qtbot):
    """Onion skin, compare view, selected frequency and the spectrum's choices survive a
    save and an open, in the panes and not only in the document."""
    doc = window.document
    doc.set_selected_k(7)
    doc.set_view(onion=5, compare=True, compare_mode="polar", compare_frames=9,
                 spectrum_log=True, spectrum_range="4", loop=False)
    path = tmp_path / "view.fdstudio"
    assert window.files.save_as(path)
    saved = json.loads(path.read_text())["view"]
    assert (saved["onion"], saved["compare"], saved["compare_mode"]) == (5, True, "polar")
    other = make_window()
    other.show()
    qtbot.waitExposed(other)
    assert other.files.open_path(path, ask=False)
    d2, tl, sp = other.document, other.timeline, other.spectrum
    assert (d2.view.onion, d2.view.compare, d2.view.compare_mode) == (5, True, "polar")
    assert d2.selected_k == 7 and sp.selected_k() == 7
    assert tl.onion.value() == 5 and other.overlays["onion"].onion_count() == 5
    assert tl.compare_action.isChecked() and tl.compare.isVisible()
    assert tl.compare.mode.currentData() == "polar" and tl.compare.frames.value() == 9
    assert not tl.loop_action.isChecked() and not tl.player.loop
    assert sp.log_box.isChecked() and sp.range_box.currentData() == "4"
    assert sp.plots.shown_keys().tolist() == [-4, -3, -2, -1, 1, 2, 3, 4]


def test_save_writes_to_the_current_path(window, tmp_path):
    path = tmp_path / "a.fdstudio"
    window.files.save_as(path)
    edit(window)
    assert window.files.save()
    np.testing.assert_array_equal(load_project(path)["start"], window.document.shape("start"))


def test_save_failure_keeps_the_document_modified(window, tmp_path, dialogs):
    edit(window)
    assert not window.files.save_as(tmp_path / "missing" / "dir" / "a.fdstudio")
    assert len(dialogs.of("critical")) == 1
    assert window.files.is_modified()
    assert window.document.path == ""


def test_cancelled_dialogs_do_nothing(window, monkeypatch):
    before = snapshot(window.document)
    patch_open_dialog(monkeypatch, "")
    patch_save_dialog(monkeypatch, "")
    assert not window.files.open()
    assert not window.files.save_as()
    assert_untouched(window.document, before)


def _good_obj():
    return json.loads(state_to_json(__import__("fdstudio.model", fromlist=["Document"])
                                    .Document().state()))


def _bad_files():
    obj = _good_obj()
    text = json.dumps(obj)
    out = {}
    out["wrong format"] = json.dumps({**obj, "format": "svg"})
    out["newer version"] = json.dumps({**obj, "version": 99})
    out["truncated"] = text[: len(text) // 3]
    out["non-UTF-8"] = b"\x89PNG\r\n\x1a\n\xff\xff"
    nan = json.loads(text)
    nan["keys"][0]["contours"][0][4] = [0.5, "NaN"]
    out["NaN coordinates"] = json.dumps(nan).replace('"NaN"', "NaN")
    few = json.loads(text)
    few["keys"][1]["contours"][0] = [[0, 0], [1, 1]]
    out["fewer than 3 points"] = json.dumps(few)
    unknown = json.loads(text)
    unknown["segments"][0]["settings"]["warp_speed"] = 9
    out["unknown settings"] = json.dumps(unknown)
    types = json.loads(text)
    types["segments"][0]["settings"]["frames"] = "nineteen"
    out["wrong types"] = json.dumps(types)
    return out


BAD_FILES = _bad_files()


@pytest.mark.parametrize("kind", list(BAD_FILES))
def test_bad_project_refused_with_one_dialog_and_document_untouched(window, tmp_path, dialogs,
                                                                    kind):
    edit(window)  # unsaved work that must survive
    before = snapshot(window.document)
    path = tmp_path / "bad.fdstudio"
    data = BAD_FILES[kind]
    path.write_bytes(data if isinstance(data, bytes) else data.encode())
    assert not window.open_path(path)
    crit = dialogs.of("critical")
    assert len(crit) == 1
    assert "bad.fdstudio" in crit[0][2]
    assert not dialogs.of("question")  # no save prompt for a file that does not open
    assert_untouched(window.document, before)


def test_missing_file_refused_and_dropped_from_recent(window, tmp_path, dialogs):
    gone = tmp_path / "gone.fdstudio"
    window.files.recent.add(str(gone))
    assert not window.open_path(gone)
    assert str(gone) not in window.files.recent.paths()


# -- save prompts -----------------------------------------------------------------------------
def test_new_asks_to_save_and_cancel_keeps_everything(window, dialogs):
    edit(window)
    before = snapshot(window.document)
    dialogs.answer = Btn.Cancel
    assert not window.files.new()
    assert len(dialogs.of("question")) == 1
    assert_untouched(window.document, before)


def test_new_discard_resets(window, dialogs):
    edit(window)
    dialogs.answer = Btn.Discard
    assert window.files.new()
    assert window.document.undo_stack.count() == 0
    np.testing.assert_array_equal(window.document.shape(), core.preset("star:5"))
    assert window.windowTitle() == "Untitled — FD Studio"


def test_new_save_saves_first(window, dialogs, tmp_path, monkeypatch):
    edit(window)
    moved = np.array(window.document.shape())
    dialogs.answer = Btn.Save
    patch_save_dialog(monkeypatch, tmp_path / "kept.fdstudio")
    assert window.files.new()
    np.testing.assert_array_equal(load_project(tmp_path / "kept.fdstudio")["start"], moved)


def test_no_prompt_when_clean(window, dialogs):
    assert window.files.new()
    assert not dialogs.of("question")


def test_open_asks_to_save(window, dialogs):
    edit(window)
    before = snapshot(window.document)
    dialogs.answer = Btn.Cancel
    assert not window.open_path(EXAMPLE)
    assert_untouched(window.document, before)
    dialogs.answer = Btn.Discard
    assert window.open_path(EXAMPLE)
    assert window.document.path == ""  # an example opens as an untitled copy


def test_quit_asks_to_save(window, dialogs):
    window.show()
    edit(window)
    dialogs.answer = Btn.Cancel
    assert not window.close()
    assert window.isVisible()
    dialogs.answer = Btn.Discard
    assert window.close()


# -- recent files -------------------------------------------------------------------------------
def test_recent_files(window, tmp_path):
    paths = []
    for i in range(3):
        p = tmp_path / f"p{i}.fdstudio"
        save_project(p, window.document.state())
        assert window.open_path(p)
        paths.append(str(p))
    assert window.files.recent.paths() == paths[::-1]
    window._fill_recent()
    texts = [a.text() for a in window.recent_menu.actions() if not a.isSeparator()]
    assert texts[:3] == ["p2.fdstudio", "p1.fdstudio", "p0.fdstudio"]
    next(a for a in window.recent_menu.actions() if a.text() == "p0.fdstudio").trigger()
    assert window.document.path == paths[0]
    assert window.files.recent.paths()[0] == paths[0]


def test_recent_files_persist_in_settings(window, make_window, tmp_path):
    p = tmp_path / "r.fdstudio"
    window.files.save_as(p)
    assert make_window().files.recent.paths() == [str(p)]


# -- autosave and recovery ----------------------------------------------------------------------
def test_autosave_written_while_modified_and_recovered(make_window, dialogs, qtbot):
    w = make_window(interval_ms=30)
    auto = Path(w.files.autosaver.path)
    qtbot.wait(100)
    assert not auto.exists()  # clean: nothing to protect
    edit(w)
    qtbot.waitUntil(auto.exists, timeout=3000)
    edited = np.array(w.document.shape("start"))
    # a crash: the window goes away without a clean quit (file kept, lock gone)
    w.files.autosaver.abandon()
    w2 = make_window()
    assert w2.files.autosaver.path != str(auto)  # the orphan's name is not reused
    dialogs.answer = Btn.Yes
    assert w2.offer_recovery()
    np.testing.assert_array_equal(w2.document.shape("start"), edited)
    assert w2.files.is_modified()
    assert w2.windowTitle().endswith("• — FD Studio")
    # still protected until saved: by w2's own autosave, which took over
    assert not auto.exists()
    own = Path(w2.files.autosaver.path)
    assert own.exists()
    np.testing.assert_array_equal(load_project(own)["start"], edited)


def test_recovery_declined_removes_the_autosave(make_window, dialogs, qtbot):
    w = make_window()
    edit(w)
    assert w.files.autosaver.write_now()
    auto = Path(w.files.autosaver.path)
    w.files.autosaver.abandon()
    w2 = make_window()
    dialogs.answer = Btn.Discard
    before = snapshot(w2.document)
    assert not w2.offer_recovery()
    assert not auto.exists()
    assert not Path(w2.files.autosaver.path).exists()
    assert_untouched(w2.document, before)


def test_no_recovery_offered_without_autosave(window, dialogs):
    assert not window.offer_recovery()
    assert not dialogs.of("question")


def test_damaged_autosave_is_reported_and_removed(make_window, dialogs, tmp_path):
    auto = tmp_path / "app" / "autosave.fdstudio"  # left by a crashed session
    auto.parent.mkdir(parents=True, exist_ok=True)
    auto.write_text('{"format": "fdstudio", "vers')
    w = make_window()
    dialogs.answer = Btn.Yes
    assert not w.offer_recovery()
    assert len(dialogs.of("critical")) == 1
    assert not auto.exists()


def test_clean_quit_removes_the_autosave(window, dialogs):
    window.show()
    edit(window)
    assert window.files.autosaver.write_now()
    dialogs.answer = Btn.Discard
    assert window.close()
    assert not Path(window.files.autosaver.path).exists()


def test_saving_removes_the_autosave(window, tmp_path):
    edit(window)
    assert window.files.autosaver.write_now()
    window.files.save_as(tmp_path / "s.fdstudio")
    assert not Path(window.files.autosaver.path).exists()


def test_recovered_origin_becomes_the_path(make_window, dialogs, tmp_path):
    w = make_window()
    p = tmp_path / "orig.fdstudio"
    w.files.save_as(p)
    w.document.undo_stack.push(SwapShapesCommand(w.document))
    w.files.autosaver.write_now()
    w.files.autosaver.abandon()
    w2 = make_window()
    dialogs.answer = Btn.Yes
    assert w2.offer_recovery()
    assert w2.document.path == str(p)
    assert w2.windowTitle() == "orig.fdstudio • — FD Studio"


# -- import / export entry points -------------------------------------------------------------
def test_import_and_export_entry_points(window, monkeypatch):
    import fdstudio.ui.main_window as mw

    calls = []
    monkeypatch.setattr(mw, "run_import", lambda parent, doc, path=None:
                        calls.append(("import", parent, doc, path)) or True)
    monkeypatch.setattr(mw, "run_export", lambda parent, doc:
                        calls.append(("export", parent, doc, None)) or True)
    assert window.run_import() and window.run_export()
    doc = window.document
    assert calls == [("import", window, doc, None), ("export", window, doc, None)]


# -- the launcher, in a subprocess ----------------------------------------------------------------
LAUNCH = textwrap.dedent("""
    import sys
    from PySide6.QtCore import QStandardPaths, QTimer
    from PySide6.QtWidgets import QApplication
    QStandardPaths.setTestModeEnabled(True)
    app = QApplication(sys.argv[:1])

    def report():
        from fdstudio.ui.main_window import MainWindow
        w = next(t for t in app.topLevelWidgets() if isinstance(t, MainWindow))
        print("TITLE", w.windowTitle())
        print("N", w.document.n(), w.document.settings.mode)
        w.files.shutdown()
        app.exit(0)

    QTimer.singleShot(300, report)
    from fdstudio import launch
    sys.argv = ["fdstudio", *sys.argv[1:]]
    sys.exit(launch.main())
""")


def _env(**extra):
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    env.update(extra)
    return env


def test_main_opens_the_file_given(tmp_path):
    out = subprocess.run([sys.executable, "-c", LAUNCH, str(EXAMPLE)], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120, env=_env())
    assert out.returncode == 0, out.stderr
    assert "TITLE fig3-casting (example copy) — FD Studio" in out.stdout
    assert "N 64 cast" in out.stdout


def test_main_without_a_display_says_so_in_one_line(tmp_path):
    env = _env()
    for key in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"):
        env.pop(key, None)
    out = subprocess.run([sys.executable, "-m", "fdstudio.launch", str(EXAMPLE)], cwd=ROOT,
                         capture_output=True, text=True, timeout=60, env=env)
    if sys.platform != "linux":
        pytest.skip("the no-display message is for Linux")
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "no display" in lines[0]


def test_the_make_run_example_opens(window):
    assert window.open_path(EXAMPLE)
    s = window.document.settings
    assert (window.document.n(), s.mode, s.effective_phases(), s.nu) == (64, "cast", (8, 3, 8), 6)
    assert window.document.sequence().shape == (20, 64)


# -- two windows: autosaves of their own, lost updates ----------------------------------------
def test_two_windows_keep_their_own_autosaves(make_window, dialogs):
    a, b = make_window(), make_window()
    assert a.files.autosaver.path != b.files.autosaver.path
    edit(a)
    edit(b)
    assert a.files.autosaver.write_now() and b.files.autosaver.write_now()
    # a third window starting now is offered nothing: both owners are alive
    c = make_window()
    assert not c.offer_recovery()
    assert not dialogs.of("question")
    # a clean quit of one removes its own autosave only
    b.files.shutdown()
    assert not Path(b.files.autosaver.path).exists()
    assert Path(a.files.autosaver.path).exists()


def _two_windows_on(make_window, path):
    a, b = make_window(), make_window()
    save_project(path, a.document.state())
    assert a.open_path(path) and b.open_path(path)
    return a, b


@pytest.mark.parametrize("choice", ["overwrite", "save_as", "reload", "cancel"])
def test_lost_update_is_detected_and_asked(make_window, dialogs, tmp_path, monkeypatch, choice):
    path = tmp_path / "shared.fdstudio"
    a, b = _two_windows_on(make_window, path)
    edit(a)
    assert a.files.save()
    first = path.read_bytes()
    b.document.undo_stack.push(SwapShapesCommand(b.document))
    mine = np.array(b.document.shape("start"))
    asked = []
    monkeypatch.setattr(b.files, "ask_changed_on_disk", lambda: asked.append(1) or choice)
    elsewhere = tmp_path / "elsewhere.fdstudio"
    patch_save_dialog(monkeypatch, elsewhere)
    result = b.files.save()
    assert asked == [1]
    on_disk = load_project(path)
    if choice == "overwrite":
        assert result
        np.testing.assert_array_equal(on_disk["start"], mine)
    elif choice == "save_as":
        assert result and path.read_bytes() == first
        np.testing.assert_array_equal(load_project(elsewhere)["start"], mine)
        assert b.document.path == str(elsewhere)
    elif choice == "reload":
        assert result and path.read_bytes() == first
        np.testing.assert_array_equal(b.document.shape("start"), a.document.shape("start"))
        assert not b.files.is_modified()
    else:
        assert not result and path.read_bytes() == first
        assert b.files.is_modified()  # nothing lost on either side
    # after any save the next one is not questioned again
    if result and choice != "reload":
        b.document.undo_stack.push(SwapShapesCommand(b.document))
        assert b.files.save() and asked == [1]


@pytest.mark.parametrize("change", ["touch", "same bytes rewritten", "deleted"])
def test_no_question_when_nothing_would_be_lost(make_window, dialogs, tmp_path, monkeypatch,
                                                 change):
    path = tmp_path / "p.fdstudio"
    w = make_window()
    w.files.save_as(path)
    data = path.read_bytes()
    if change == "touch":
        os.utime(path, ns=(1, 1))
    elif change == "same bytes rewritten":
        path.unlink()
        path.write_bytes(data)
    else:
        path.unlink()
    edit(w)
    monkeypatch.setattr(w.files, "ask_changed_on_disk",
                        lambda: pytest.fail("asked though nothing would be lost"))
    assert w.files.save()
    assert load_project(path)["start"].size == w.document.n("start")


def test_change_of_one_byte_is_a_change(make_window, dialogs, tmp_path, monkeypatch):
    path = tmp_path / "p.fdstudio"
    w = make_window()
    w.files.save_as(path)
    st = path.stat()
    data = bytearray(path.read_bytes())
    data[data.index(b"1")] = ord("2")  # same size; the mtime put back as it was
    path.write_bytes(bytes(data))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 1))
    edit(w)
    asked = []
    monkeypatch.setattr(w.files, "ask_changed_on_disk", lambda: asked.append(1) or "cancel")
    assert not w.files.save()
    assert asked == [1]


# -- Save As: the suffix goes in before the overwrite check -----------------------------------
@pytest.mark.parametrize("answer, replaced", [(Btn.Cancel, False), (Btn.Yes, True)])
def test_save_as_without_suffix_asks_before_replacing(window, dialogs, tmp_path, monkeypatch,
                                                      answer, replaced):
    target = tmp_path / "proj.fdstudio"
    target.write_text("precious")
    patch_save_dialog(monkeypatch, tmp_path / "proj")  # typed without the suffix
    dialogs.answer = answer
    assert window.files.save_as() is replaced
    assert [c[1] for c in dialogs.of("question")] == ["Replace file?"]
    assert (target.read_text() != "precious") is replaced
    assert not (tmp_path / "proj").exists()


@pytest.mark.parametrize("typed", ["fresh", "fresh.fdstudio", "notes.txt"])
def test_save_as_new_names_need_no_question(window, dialogs, tmp_path, monkeypatch, typed):
    patch_save_dialog(monkeypatch, tmp_path / typed)
    assert window.files.save_as()
    expected = tmp_path / (typed if Path(typed).suffix else typed + ".fdstudio")
    assert window.document.path == str(expected) and expected.exists()
    assert not dialogs.of("question")


# -- examples open as untitled copies; dialogs never suggest the install -----------------------
@pytest.fixture
def documents(tmp_path, monkeypatch):
    docs = tmp_path / "Documents"
    docs.mkdir()
    monkeypatch.setattr("fdstudio.ui.folders.documents_folder", lambda: str(docs))
    return docs


def _capture_save_dialog(monkeypatch, answer):
    seen = []

    def fake(parent, caption, suggested, *a, **k):
        seen.append(suggested)
        return (str(answer) if answer else "", "")
    monkeypatch.setattr(QFileDialog, "getSaveFileName", staticmethod(fake))
    return seen


def test_saving_an_example_asks_where_in_the_documents_folder(window, dialogs, documents,
                                                              monkeypatch):
    before = EXAMPLE.read_bytes()
    assert window.open_path(EXAMPLE)
    assert window.document.path == "" and "example copy" in window.windowTitle()
    assert str(EXAMPLE) not in window.files.recent.paths()
    edit(window)
    seen = _capture_save_dialog(monkeypatch, "")
    assert not window.files.save()  # Save asks where; cancelled
    assert seen == [str(documents / "fig3-casting.fdstudio")]
    target = documents / "mine.fdstudio"
    _capture_save_dialog(monkeypatch, target)
    assert window.files.save()
    assert window.document.path == str(target)
    assert EXAMPLE.read_bytes() == before


def test_an_example_is_never_written_even_when_chosen(window, dialogs, documents, monkeypatch):
    before = EXAMPLE.read_bytes()
    assert window.open_path(EXAMPLE)
    edit(window)
    _capture_save_dialog(monkeypatch, EXAMPLE)
    assert not window.files.save_as()
    assert len(dialogs.of("warning")) == 1
    assert EXAMPLE.read_bytes() == before and window.files.is_modified()


def test_save_as_starts_in_the_last_folder_used(window, make_window, dialogs, documents,
                                                tmp_path, monkeypatch):
    from fdstudio.ui.folders import default_save_folder

    assert default_save_folder("", window.settings) == str(documents)
    assert default_save_folder(str(EXAMPLE), window.settings) == str(documents)
    work = tmp_path / "work"
    work.mkdir()
    window.files.save_as(work / "a.fdstudio")
    other = make_window()  # a new window, same settings
    assert other.open_path(EXAMPLE)
    seen = _capture_save_dialog(monkeypatch, "")
    other.files.save_as()
    assert seen == [str(work / "fig3-casting.fdstudio")]
    assert default_save_folder("", other.settings) == str(work)


def test_recovered_example_stays_untitled(make_window, dialogs, documents):
    w = make_window()
    assert w.open_path(EXAMPLE)
    edit(w)
    w.document.set_path(str(EXAMPLE))  # an autosave from 0.1 named the example as origin
    assert w.files.autosaver.write_now()
    w.files.autosaver.abandon()
    w2 = make_window()
    dialogs.answer = Btn.Yes
    assert w2.offer_recovery()
    assert w2.document.path == ""


# -- nothing hangs: a FIFO opened, dropped or offered as an autosave -----------------------------
@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs are POSIX")
@pytest.mark.parametrize("how", ["open", "drop project", "drop svg", "drop png"])
def test_a_fifo_never_hangs_the_window(window, dialogs, tmp_path, how):
    import time

    suffix = {"drop svg": ".svg", "drop png": ".png"}.get(how, ".fdstudio")
    fifo = tmp_path / f"pipe{suffix}"
    os.mkfifo(fifo)
    before = snapshot(window.document)
    t0 = time.perf_counter()
    if how == "open":
        assert not window.open_path(fifo)
    else:
        assert not window.open_dropped(str(fifo))
    assert time.perf_counter() - t0 < 10.0  # a hang guard (a FIFO blocked forever)
    assert len(dialogs.of("critical")) == 1
    assert "not a regular file" in dialogs.of("critical")[0][2]
    assert_untouched(window.document, before)


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs are POSIX")
def test_a_fifo_in_the_autosave_folder_is_not_offered_as_work(make_window, dialogs, tmp_path):
    folder = tmp_path / "app"
    folder.mkdir()
    os.mkfifo(folder / "autosave.fdstudio")
    w = make_window()
    assert not w.offer_recovery()
    assert not dialogs.of("question")


# -- the settings controls share the one frame budget ------------------------------------------
def test_frames_past_the_budget_are_refused_by_the_controls(window, qtbot):
    from fdstudio.core import preset
    from fdstudio.io import limits
    from fdstudio.model import SetShapeCommand

    doc = window.document
    doc.undo_stack.push(SetShapeCommand(doc, "start", preset("circle", 4096), "big"))
    controls = window.timeline.controls
    before = doc.settings
    controls.frames.setValue(20_000)  # 20,001 × 4,096 > 2**26
    assert doc.settings == before
    text = controls.message.text()
    assert f"budget of {limits.MAX_SAMPLES:,}" in text
    assert f"at most Q = {limits.largest_frames(4096):,} fits" in text
    assert controls.frames.value() == before.frames  # the spin box shows the real Q again
    controls.frames.setValue(100)
    assert doc.settings.frames == 100
    assert limits.frame_budget_problem(limits.largest_frames(4096), 4096) is None
    # let the timeline's worker finish before the window goes
    qtbot.waitUntil(lambda: doc.cached_sequence() is not None, timeout=20_000)


@pytest.mark.parametrize("changed_since", [False, True])
def test_recovered_work_asks_before_overwriting_a_newer_origin(make_window, dialogs, tmp_path,
                                                               monkeypatch, changed_since):
    p = tmp_path / "orig.fdstudio"
    w = make_window()
    w.files.save_as(p)
    edit(w)
    assert w.files.autosaver.write_now()
    auto = Path(w.files.autosaver.path)
    os.utime(auto, ns=(3 * 10**18, 3 * 10**18))  # the autosave time, after the save
    w.files.autosaver.abandon()  # the crash
    if changed_since:  # someone saved the origin after the last autosave
        save_project(p, w.document.state())
        os.utime(p, ns=(4 * 10**18, 4 * 10**18))
    w2 = make_window()
    dialogs.answer = Btn.Yes
    assert w2.offer_recovery()
    asked = []
    monkeypatch.setattr(w2.files, "ask_changed_on_disk", lambda: asked.append(1) or "cancel")
    assert w2.files.save() is (not changed_since)
    assert asked == ([1] if changed_since else [])
