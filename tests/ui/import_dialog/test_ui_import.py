"""File ▸ Import: one undoable command per import, one critical message per bad file,
the document untouched when anything goes wrong or the user cancels."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import (
    QDialogButtonBox,
    QFileDialog,
    QProgressDialog,
)

from fdstudio import core
from fdstudio.ui import import_dialog
from fdstudio.ui.import_dialog import importable, run_glyph_import, run_import

DATA = Path(__file__).resolve().parents[2] / "data"
VALID = DATA / "valid"
HOSTILE = DATA / "hostile"


def _snapshot(doc):
    return (doc.shape("start").tobytes(), doc.shape("end").tobytes(), doc.settings,
            doc.undo_stack.count())


def test_svg_import_is_one_undoable_command(document, answer, errors):
    shown = answer(lambda d: d.one_outline.setChecked(True))  # (default: every contour)
    before = _snapshot(document)
    assert run_import(None, document, str(VALID / "shapes.svg")) is True
    assert errors == [] and len(shown) == 1
    dialog = shown[0]
    assert dialog.list.count() == 7 and dialog.list.currentRow() == 0  # the largest
    stack = document.undo_stack
    assert stack.count() == 1 and stack.text(0) == "Import shapes.svg"
    assert document.n("start") == 64  # the target shape's N by default
    np.testing.assert_array_equal(document.reference_descriptors("start"),
                                  core.descriptors(document.shape("start")))
    stack.undo()
    assert _snapshot(document)[:3] == before[:3]


def test_picking_another_outline_the_end_shape_and_n(document, answer, errors):
    def choose(d):
        d.one_outline.setChecked(True)  # (default: every contour)
        d.list.setCurrentRow(2)  # the circle
        d.to_end.setChecked(True)
        d.n_spin.setValue(100)

    answer(choose)
    start = document.shape("start").tobytes()
    assert run_import(None, document, str(VALID / "shapes.svg"))
    assert document.shape("start").tobytes() == start
    z = document.shape("end")
    assert z.size == 100
    r = np.abs(z - z.mean())
    assert r.std() / r.mean() < 1e-3  # a circle
    assert document.active == "end"


def test_raster_threshold_preview_and_import(document, answer, errors, qtbot):
    def choose(d):
        d.one_outline.setChecked(True)  # (default: every component and hole)
        assert d.threshold_label.text().endswith("(Otsu)")
        assert d.invert.isChecked() is False
        assert d.source_label.pixmap() is not None and not d.source_label.pixmap().isNull()
        d.threshold.setValue(900)  # the slider is live: a timer re-traces
        qtbot.waitUntil(lambda: not d._timer.isActive(), timeout=2000)
        assert "(Otsu)" not in d.threshold_label.text()
        d.otsu_button.click()
        assert d.threshold_label.text().endswith("(Otsu)")

    shown = answer(choose)
    assert run_import(None, document, str(VALID / "silhouette.png"))
    assert document.undo_stack.text(0) == "Import silhouette.png"
    assert core.orientation(document.shape("start")) == 1
    assert shown[0].info.text().endswith("counter-clockwise")


def test_light_on_dark_image_starts_inverted(document, answer, errors):
    shown = answer(accept=False)
    assert run_import(None, document, str(VALID / "silhouette_light_on_dark.png")) is False
    assert shown[0].invert.isChecked() is True


def test_a_threshold_that_selects_nothing_disables_ok(document, answer, errors):
    def choose(d):
        d.invert.setChecked(True)
        d.set_threshold(1.0)
        d._retrace()
        assert not d.buttons.button(QDialogButtonBox.StandardButton.Ok).isEnabled()
        assert "nothing is on the light side" in d._error.text()

    answer(choose, accept=False)
    run_import(None, document, str(VALID / "silhouette.png"))
    assert document.undo_stack.count() == 0


def test_cancel_leaves_the_document_untouched(document, answer, errors):
    answer(accept=False)
    before = _snapshot(document)
    assert run_import(None, document, str(VALID / "ring.svg")) is False
    assert _snapshot(document) == before and errors == []


def test_file_dialog_cancelled_and_chosen(document, answer, errors, monkeypatch):
    answer()
    picks = iter([("", ""), (str(VALID / "square_ccw.svg"), "SVG (*.svg)")])
    monkeypatch.setattr(QFileDialog, "getOpenFileName",
                        staticmethod(lambda *a, **k: next(picks)))
    assert run_import(None, document) is False
    assert run_import(None, document) is True
    assert document.undo_stack.text(0) == "Import square_ccw.svg"


@pytest.mark.parametrize("name", [
    "svg_billion_laughs.svg", "svg_external_entity.svg", "svg_open_paths_only.svg",
    "svg_use_bomb.svg", "png_bomb_100000x100000.png", "png_truncated.png", "eps_renamed.png",
    "png_blank_white.png", "csv_nan.csv", "npy_object_pickle.npy", "json_deep_nesting.json",
    "svg_empty.svg",
])
def test_bad_file_one_critical_message_document_untouched(name, document, answer, errors):
    shown = answer()
    before = _snapshot(document)
    assert run_import(None, document, str(HOSTILE / name)) is False
    assert len(errors) == 1
    title, text = errors[0]
    assert title == "Import failed" and "\n" not in text and name in text
    assert _snapshot(document) == before
    assert shown == []  # refused before any dialog


def test_unknown_extension_and_missing_file(document, answer, errors, tmp_path):
    answer()
    p = tmp_path / "notes.docx"
    p.write_bytes(b"PK\x03\x04")
    assert run_import(None, document, str(p)) is False
    assert run_import(None, document, str(tmp_path / "gone.svg")) is False
    assert [t for _, t in errors][0].endswith("files (SVG, PNG, JPEG, BMP, TIFF, CSV, NPY, JSON)")
    assert "no such file" in errors[1][1]
    assert document.undo_stack.count() == 0


def test_glyph_import(document, answer, errors):
    shown = answer()
    assert run_glyph_import(None, document, "S") is True
    assert document.undo_stack.text(0) == "Import glyph:S"
    assert shown[0].list.count() == 0 or shown[0].list.count() == 1
    assert run_glyph_import(None, document, '"No Such Font":S') is False
    assert len(errors) == 1 and "not installed" in errors[0][1]


def test_points_file_import_keeps_coordinates(document, answer, errors):
    def choose(d):
        assert d.normalize.isChecked() is False

    answer(choose)
    assert run_import(None, document, str(VALID / "square.csv"))
    z = document.shape("start")
    assert z.real.min() == pytest.approx(0.0) and z.real.max() == pytest.approx(1.0)


def test_loader_bug_is_a_message_not_a_crash(document, answer, errors, monkeypatch):
    answer()

    def boom(path, cancel=None):
        raise RuntimeError("bug")

    monkeypatch.setattr(import_dialog, "_read", boom)
    assert run_import(None, document, str(VALID / "ring.svg")) is False
    assert len(errors) == 1 and "unexpected error" in errors[0][1]


def test_importable():
    assert importable("a.SVG") and importable("b.png") and importable("c.tiff")
    assert importable("d.csv") and importable("glyph:A")
    assert not importable("e.fdstudio") and not importable("f.docx")


# -- issue 11: reading off the GUI thread, with Cancel; special files never hang -------------
def test_a_slow_read_keeps_the_gui_live_and_cancel_stops_it(document, answer, errors,
                                                            monkeypatch, qtbot):
    import threading
    import time

    from fdstudio.io import svg

    shown = answer()
    started = threading.Event()
    seen_cancel = []

    def slow(path, name=None, cancel=None):  # a costly SVG: ends only when cancelled
        started.set()
        while not cancel.wait(0.01):
            if threading.current_thread() is threading.main_thread():
                raise AssertionError("read on the GUI thread")
        seen_cancel.append(True)
        raise svg.ImportCancelled(f"{path}: the import was cancelled")

    monkeypatch.setattr(svg, "_read_outlines", slow)  # what every SVG read goes through
    ticks = []
    ticker = QTimer()
    ticker.timeout.connect(lambda: ticks.append(time.perf_counter()))
    ticker.start(10)
    boxes = []

    def progress(parent, name):
        box = QProgressDialog(f"Reading {name}", "Cancel", 0, 0, parent)
        boxes.append(box)
        QTimer.singleShot(300, box.cancel)  # the user presses Cancel
        return box

    monkeypatch.setattr(import_dialog, "_progress_dialog", progress)
    before = _snapshot(document)
    t0 = time.perf_counter()
    assert run_import(None, document, str(VALID / "shapes.svg")) is False
    ticker.stop()
    assert time.perf_counter() - t0 < 5.0
    assert started.is_set() and boxes
    assert len(ticks) >= 10  # the event loop ran all along: the window did not freeze
    qtbot.waitUntil(lambda: seen_cancel == [True], timeout=3000)  # the worker stopped
    assert _snapshot(document) == before
    assert errors == [] and shown == []


def test_svg_read_happens_in_a_worker_thread(document, answer, errors, monkeypatch):
    import threading

    from fdstudio.io import svg

    answer()
    threads = []
    real = svg._read_outlines  # what every SVG read goes through

    def spy(path, name=None, cancel=None):
        threads.append(threading.current_thread())
        return real(path, name, cancel)

    monkeypatch.setattr(svg, "_read_outlines", spy)
    assert run_import(None, document, str(VALID / "shapes.svg")) is True
    assert threads and threads[0] is not threading.main_thread()


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs are POSIX")
@pytest.mark.parametrize("suffix", [".svg", ".png", ".csv", ".json", ".npy", ".tif"])
def test_a_fifo_is_refused_without_hanging(document, answer, errors, tmp_path, suffix):
    import os
    import time

    path = tmp_path / f"pipe{suffix}"
    os.mkfifo(path)
    before = _snapshot(document)
    t0 = time.perf_counter()
    assert run_import(None, document, str(path)) is False
    assert time.perf_counter() - t0 < 10.0  # a hang guard (a FIFO blocked forever)
    assert len(errors) == 1 and "not a regular file" in errors[0][1]
    assert _snapshot(document) == before


def test_an_import_that_would_exceed_the_frame_budget_is_refused(document, answer, errors):
    from fdstudio.io import limits

    document.apply_settings(document.settings.replace(frames=100_000))

    def big_n(dialog):
        dialog.n_spin.setValue(4096)  # 100,001 frames × 4,096 vertices: past 2**26

    answer(big_n)
    before = _snapshot(document)
    assert run_import(None, document, str(VALID / "shapes.svg")) is False
    assert len(errors) == 1 and f"budget of {limits.MAX_SAMPLES:,}" in errors[0][1]
    assert _snapshot(document) == before
