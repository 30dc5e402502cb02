"""The spectrum pane: real drags on each plot, keyboard, inspector, filters."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.model import Document, SetShapeCommand


# -- real mouse gestures at data coordinates -----------------------------------------------
def to_viewport(view, vb, x: float, y: float) -> QPoint:
    """Viewport pixel of the data point (x, y) of ViewBox ``vb`` shown in GraphicsView ``view``."""
    return view.mapFromScene(vb.mapViewToScene(QPointF(x, y)))


def to_data(view, vb, p: QPoint) -> tuple[float, float]:
    """Data coordinates under viewport pixel ``p`` (what the drag really moved to)."""
    d = vb.mapSceneToView(view.mapToScene(p))
    return d.x(), d.y()


def others_unchanged(c_before: np.ndarray, c_after: np.ndarray, k: int, tol: float = 1e-12):
    mask = np.ones(c_before.size, dtype=bool)
    mask[k] = False
    return float(np.abs(c_after[mask] - c_before[mask]).max()) <= tol


@pytest.fixture
def drag(settle):
    """``drag(view, start, end, steps=6, before_release=None)``: press at ``start``, move in
    steps to ``end``, release (left button)."""
    def drag(view, start: QPoint, end: QPoint, steps: int = 6, before_release=None) -> None:
        vp = view.viewport()
        QTest.mouseMove(vp, start)
        settle()
        QTest.mousePress(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
        for i in range(1, steps + 1):
            t = i / steps
            p = QPoint(round(start.x() + t * (end.x() - start.x())),
                       round(start.y() + t * (end.y() - start.y())))
            QTest.mouseMove(vp, p)
            settle()
        if before_release is not None:
            before_release()
            settle()
        QTest.mouseRelease(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
        settle()
    return drag


@pytest.fixture
def click(settle):
    """``click(view, p)``: a left click at viewport pixel ``p``."""
    def click(view, p: QPoint) -> None:
        vp = view.viewport()
        QTest.mouseMove(vp, p)
        QTest.mouseClick(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, p)
        settle()
    return click


@pytest.fixture
def fig1e_doc(qapp):
    doc = Document(core.preset("fig1e"), core.preset("heart"))
    doc.set_selected_k(5)
    return doc


@pytest.fixture
def pane(qtbot, pg_fast_drags, fig1e_doc, settle):
    from fdstudio.ui.spectrum import SpectrumEditor

    w = SpectrumEditor(fig1e_doc)
    qtbot.addWidget(w)
    w.resize(700, 800)
    w.show()
    qtbot.waitExposed(w)
    settle()
    return w


def amp_pixel(pane, k):
    plots = pane.plots
    x, y = plots.tips.handle_position(k)
    return to_viewport(plots, plots.amp_vb, x, y)


def phase_pixel(pane, k):
    plots = pane.plots
    x, y = plots.phase_points.handle_position(k)
    return to_viewport(plots, plots.phase_vb, x, y)


# -- drawing ------------------------------------------------------------------------
def test_shows_the_active_spectrum_with_one_item_for_all_stems(pane, fig1e_doc):
    plots = pane.plots
    shown = plots.shown_keys()
    assert shown.tolist() == [k for k in range(-16, 17) if k != 0]
    x, y = plots.stems.getData()
    assert x.size == 2 * shown.size  # connect="pairs": two points per stem
    c = fig1e_doc.descriptors()
    assert np.allclose(y[1::2], np.abs(c[shown]))
    assert plots.tips.handle_position(5) == pytest.approx((5.0, abs(c[5])))
    # the selected k is highlighted in both plots
    assert plots.sel_line_amp.value() == 5 and plots.sel_line_phase.value() == 5
    assert plots.sel_tip.data["x"].tolist() == [5.0]
    assert plots.sel_phase.data["y"][0] == pytest.approx(-90.0)
    # phases of zero coefficients are rounding noise: only the real harmonics have points
    assert sorted(plots.phase_points.handle_keys().tolist()) == [-4, 1, 2, 3, 5, 11]
    assert "c(0)" in pane.c0_label.text()


def test_status_message_names_the_selected_k(pane, fig1e_doc, qtbot):
    with qtbot.waitSignal(pane.status_message) as blocker:
        fig1e_doc.set_selected_k(-13)
    assert blocker.args[0].startswith("c(−13) pulls the circle in at 14 points (vertices")
    assert "pushes it out between them at 14 points" in blocker.args[0]
    with qtbot.waitSignal(pane.status_message) as blocker:
        fig1e_doc.set_selected_k(5)
    assert blocker.args[0].startswith("c(5) pushes the circle out at 4 points (vertices")
    assert "pulls it in between them at 4 points" in blocker.args[0]


# -- drags ---------------------------------------------------------------------------
def test_drag_amplitude_tip_sets_only_that_amplitude(pane, fig1e_doc, drag):
    doc, plots = fig1e_doc, pane.plots
    z0 = np.array(doc.shape("start"))
    c0 = core.descriptors(z0)
    p0 = amp_pixel(pane, 3)
    p1 = p0 + QPoint(0, -40)
    y_range = plots.amp_vb.viewRange()[1]
    (_, ya), (_, yb) = to_data(plots, plots.amp_vb, p0), to_data(plots, plots.amp_vb, p1)
    px = plots.amp_vb.viewPixelSize()[1]
    drag(plots, p0, p1, before_release=lambda: (
        # the view does not rescale under the cursor during the drag
        np.testing.assert_allclose(plots.amp_vb.viewRange()[1], y_range)))
    assert doc.undo_stack.count() == 1
    assert doc.undo_stack.undoText() == "Drag c(3)"
    c1 = core.descriptors(doc.shape("start"))
    assert abs(c1[3]) == pytest.approx(abs(c0[3]) + (yb - ya), abs=1.01 * px)
    assert abs(c1[3]) > abs(c0[3])
    assert np.angle(c1[3]) == pytest.approx(np.angle(c0[3]), abs=1e-12)
    assert others_unchanged(c0, c1, 3)
    assert doc.selected_k == 3
    assert np.array_equal(doc.shape("end"), core.preset("heart"))
    doc.undo_stack.undo()
    assert np.array_equal(doc.shape("start"), z0)  # bit for bit
    doc.undo_stack.redo()
    assert np.allclose(core.descriptors(doc.shape("start")), c1, atol=1e-15)


def test_drag_up_a_zero_coefficient_grows_it_at_zero_phase(pane, fig1e_doc, drag):
    """c(7) of Fig. 1(e) is rounding noise: pulled up, it starts real and positive."""
    doc, plots = fig1e_doc, pane.plots
    c0 = core.descriptors(doc.shape("start"))
    assert abs(c0[7]) < 1e-14
    p0 = amp_pixel(pane, 7)
    p1 = p0 + QPoint(0, -60)
    (_, ya), (_, yb) = to_data(plots, plots.amp_vb, p0), to_data(plots, plots.amp_vb, p1)
    drag(plots, p0, p1)
    c1 = core.descriptors(doc.shape("start"))
    px = plots.amp_vb.viewPixelSize()[1]
    assert c1[7].real == pytest.approx(yb - ya, abs=1.01 * px)
    assert abs(c1[7].imag) < 1e-12
    assert others_unchanged(c0, c1, 7)
    # its phase point now exists and can be dragged
    assert 7 in pane.plots.phase_points.handle_keys().tolist()


def test_drag_phase_point_sets_only_that_phase(pane, fig1e_doc, drag):
    doc, plots = fig1e_doc, pane.plots
    z0 = np.array(doc.shape("start"))
    c0 = core.descriptors(z0)
    p0 = phase_pixel(pane, -4)
    p1 = p0 + QPoint(0, -25)
    (_, ya), (_, yb) = to_data(plots, plots.phase_vb, p0), to_data(plots, plots.phase_vb, p1)
    px = plots.phase_vb.viewPixelSize()[1]
    drag(plots, p0, p1)
    assert doc.undo_stack.count() == 1
    c1 = core.descriptors(doc.shape("start"))
    dtheta = np.degrees(np.angle(c1[-4] / c0[-4]))
    assert dtheta == pytest.approx(yb - ya, abs=1.01 * px)
    assert dtheta > 5
    assert abs(c1[-4]) == pytest.approx(abs(c0[-4]), abs=1e-12)
    assert others_unchanged(c0, c1, -4)
    doc.undo_stack.undo()
    assert np.array_equal(doc.shape("start"), z0)


def test_drag_complex_point_sets_both(pane, fig1e_doc, drag):
    doc, view = fig1e_doc, pane.complex_view
    vb = view.getPlotItem().getViewBox()
    z0 = np.array(doc.shape("start"))
    c0 = core.descriptors(z0)
    v = c0[5]
    p0 = to_viewport(view, vb, v.real, v.imag)
    p1 = p0 + QPoint(30, 20)
    (xa, ya), (xb, yb) = to_data(view, vb, p0), to_data(view, vb, p1)
    pw, ph = vb.viewPixelSize()
    drag(view, p0, p1)
    assert doc.undo_stack.count() == 1
    c1 = core.descriptors(doc.shape("start"))
    assert c1[5].real == pytest.approx(v.real + (xb - xa), abs=1.01 * pw)
    assert c1[5].imag == pytest.approx(v.imag + (yb - ya), abs=1.01 * ph)
    assert others_unchanged(c0, c1, 5)
    doc.undo_stack.undo()
    assert np.array_equal(doc.shape("start"), z0)


def test_drag_previews_live_and_pushes_once(pane, fig1e_doc, qtbot, drag):
    doc, plots = fig1e_doc, pane.plots
    seen = []
    doc.shape_changed.connect(lambda w: seen.append(np.array(doc.shape(w))))
    p0 = amp_pixel(pane, 2)
    drag(plots, p0, p0 + QPoint(0, -30), steps=5)
    assert len(seen) >= 4  # the curve editor follows every move
    assert doc.undo_stack.count() == 1


def test_drag_on_background_pans_and_edits_nothing(pane, fig1e_doc, drag):
    doc, plots = fig1e_doc, pane.plots
    z0 = np.array(doc.shape("start"))
    x_before = plots.amp_vb.viewRange()[0]
    p0 = to_viewport(plots, plots.amp_vb, -7.5, 0.25)
    drag(plots, p0, p0 + QPoint(60, 0))
    assert doc.undo_stack.count() == 0
    assert np.array_equal(doc.shape("start"), z0)
    assert plots.amp_vb.viewRange()[0][0] != pytest.approx(x_before[0])


def test_escape_cancels_a_drag(pane, fig1e_doc, drag):
    doc, plots = fig1e_doc, pane.plots
    z0 = np.array(doc.shape("start"))
    p0 = amp_pixel(pane, 2)
    states = []

    def press_escape():
        states.append(np.array(doc.shape("start")))
        QTest.keyClick(plots, Qt.Key.Key_Escape)

    drag(plots, p0, p0 + QPoint(0, -50), before_release=press_escape)
    assert not np.array_equal(states[0], z0)  # it was previewing
    assert doc.undo_stack.count() == 0
    assert np.array_equal(doc.shape("start"), z0)
    assert not pane.is_dragging()


def test_right_button_cancels_a_drag(pane, fig1e_doc, drag):
    doc, plots = fig1e_doc, pane.plots
    z0 = np.array(doc.shape("start"))
    p0 = amp_pixel(pane, 2)
    p1 = p0 + QPoint(0, -30)
    drag(plots, p0, p1, before_release=lambda: QTest.mousePress(
        plots.viewport(), Qt.MouseButton.RightButton, Qt.KeyboardModifier.NoModifier, p1))
    assert doc.undo_stack.count() == 0
    assert np.array_equal(doc.shape("start"), z0)


def test_drag_in_log_scale_scales_by_decades(pane, fig1e_doc, settle, drag):
    doc, plots = fig1e_doc, pane.plots
    doc.set_view(spectrum_log=True)
    settle()
    assert plots.log_scale
    c0 = core.descriptors(doc.shape("start"))
    p0 = amp_pixel(pane, 11)
    p1 = p0 + QPoint(0, -20)
    (_, ya), (_, yb) = to_data(plots, plots.amp_vb, p0), to_data(plots, plots.amp_vb, p1)
    px = plots.amp_vb.viewPixelSize()[1]
    drag(plots, p0, p1)
    c1 = core.descriptors(doc.shape("start"))
    assert np.log10(abs(c1[11])) == pytest.approx(np.log10(abs(c0[11])) + (yb - ya),
                                                   abs=1.01 * px)
    assert others_unchanged(c0, c1, 11)


def test_click_selects_k(pane, fig1e_doc, click):
    plots = pane.plots
    click(plots, to_viewport(plots, plots.amp_vb, -4, 0.05))
    assert fig1e_doc.selected_k == -4
    click(plots, to_viewport(plots, plots.phase_vb, 7.2, 0.0))
    assert fig1e_doc.selected_k == 7
    assert fig1e_doc.undo_stack.count() == 0


# -- keyboard ----------------------------------------------------------------------------
def test_keyboard_selects_and_nudges(pane, fig1e_doc):
    doc, plots = fig1e_doc, pane.plots
    plots.setFocus()
    QTest.keyClick(plots, Qt.Key.Key_Right)
    assert doc.selected_k == 6
    QTest.keyClick(plots, Qt.Key.Key_Left)
    QTest.keyClick(plots, Qt.Key.Key_Left)
    assert doc.selected_k == 4
    QTest.keyClick(plots, Qt.Key.Key_Right)
    z0 = np.array(doc.shape("start"))
    c0 = core.descriptors(z0)
    step = 0.02 * np.abs(c0[1:]).max()
    for _ in range(3):
        QTest.keyClick(plots, Qt.Key.Key_Up)
    QTest.keyClick(plots, Qt.Key.Key_Down)
    c1 = core.descriptors(doc.shape("start"))
    assert abs(c1[5]) == pytest.approx(abs(c0[5]) + 2 * step, rel=1e-12)
    assert np.angle(c1[5]) == pytest.approx(np.angle(c0[5]), abs=1e-12)
    assert others_unchanged(c0, c1, 5)
    assert doc.undo_stack.count() == 1  # the nudges on one k merge
    QTest.keyClick(plots, Qt.Key.Key_Up, Qt.KeyboardModifier.ShiftModifier)
    QTest.keyClick(plots, Qt.Key.Key_Up, Qt.KeyboardModifier.ShiftModifier)
    c2 = core.descriptors(doc.shape("start"))
    assert np.degrees(np.angle(c2[5] / c1[5])) == pytest.approx(10.0, abs=1e-9)
    assert abs(c2[5]) == pytest.approx(abs(c1[5]), rel=1e-12)
    assert doc.undo_stack.count() == 1
    QTest.keyClick(plots, Qt.Key.Key_Right)
    QTest.keyClick(plots, Qt.Key.Key_Up)
    assert doc.undo_stack.count() == 2  # another k: another undo step
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert np.array_equal(doc.shape("start"), z0)


# -- inspector ----------------------------------------------------------------------------
@pytest.fixture
def type_into(settle):
    """``type_into(edit, text)``: replace the field's text by typing, then Return."""
    def type_into(edit, text):
        edit.setFocus()
        edit.selectAll()
        QTest.keyClicks(edit, text)
        QTest.keyClick(edit, Qt.Key.Key_Return)
        settle()
    return type_into


def test_inspector_fields_set_exact_values(pane, fig1e_doc, type_into):
    doc, insp = fig1e_doc, pane.inspector
    c0 = core.descriptors(doc.shape("start"))
    assert insp.title() == "c(5)"
    assert float(insp.fields["amplitude"].text()) == pytest.approx(0.3)
    type_into(insp.fields["amplitude"], "0.75")
    c1 = core.descriptors(doc.shape("start"))
    assert abs(c1[5]) == pytest.approx(0.75, abs=1e-14)
    assert np.angle(c1[5]) == pytest.approx(np.angle(c0[5]), abs=1e-12)
    assert others_unchanged(c0, c1, 5)
    type_into(insp.fields["phase"], "30")
    c2 = core.descriptors(doc.shape("start"))
    assert np.degrees(np.angle(c2[5])) == pytest.approx(30.0, abs=1e-10)
    assert abs(c2[5]) == pytest.approx(0.75, abs=1e-14)
    type_into(insp.fields["real"], "-0.2")
    type_into(insp.fields["imag"], "0.125")
    c3 = core.descriptors(doc.shape("start"))
    assert c3[5] == pytest.approx(-0.2 + 0.125j, abs=1e-14)
    assert others_unchanged(c0, c3, 5)
    assert doc.undo_stack.count() == 4
    assert float(insp.fields["real"].text()) == pytest.approx(-0.2)
    # radians
    doc.set_view(spectrum_degrees=False)
    type_into(insp.fields["phase"], "1")
    assert np.angle(core.descriptors(doc.shape("start"))[5]) == pytest.approx(1.0, abs=1e-12)


def test_zero_restore_copy(pane, fig1e_doc):
    doc, insp = fig1e_doc, pane.inspector
    z0 = np.array(doc.shape("start"))
    c0 = core.descriptors(z0)
    insp.zero_button.click()
    c1 = core.descriptors(doc.shape("start"))
    assert abs(c1[5]) < 1e-15 and others_unchanged(c0, c1, 5)
    assert doc.undo_stack.undoText() == "Zero c(5)"
    insp.restore_button.click()
    assert core.descriptors(doc.shape("start"))[5] == pytest.approx(c0[5], abs=1e-15)
    assert doc.undo_stack.undoText() == "Restore c(5)"
    assert insp.copy_button.text() == "Copy from end"
    insp.copy_button.click()  # same N (64): the end shape's own c(5)
    c2 = core.descriptors(doc.shape("start"))
    assert c2[5] == pytest.approx(doc.descriptors("end")[5], abs=1e-15)
    assert others_unchanged(c0, c2, 5)
    assert doc.undo_stack.undoText() == "Copy c(5) from end"
    for _ in range(3):
        doc.undo_stack.undo()
    assert np.array_equal(doc.shape("start"), z0)


def test_copy_with_different_n_takes_the_other_shapes_own_coefficient(qtbot, pg_fast_drags):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("fig1e"), core.preset("heart@100"))
    doc.set_selected_k(2)
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    c0 = doc.descriptors("start").copy()
    assert w.inspector.copy_button.isEnabled()
    w.copy_selected()
    c1 = doc.descriptors("start")
    assert c1[2] == pytest.approx(doc.descriptors("end")[2], abs=1e-15)
    assert others_unchanged(c0, c1, 2)
    assert doc.n("start") == 64
    # a k the other shape does not have: nothing to copy
    doc.set_active("end")
    doc.undo_stack.push(SetShapeCommand(doc, "start", core.preset("fig1e@32"), "Resample"))
    doc.set_selected_k(40)
    assert not w.inspector.copy_button.isEnabled()
    count = doc.undo_stack.count()
    w.copy_selected()
    assert doc.undo_stack.count() == count


# -- vertex edits, undo both ways -------------------------------------------------------
def test_vertex_edits_update_the_spectrum_live(pane, fig1e_doc):
    doc, plots = fig1e_doc, pane.plots
    z = np.array(doc.shape("start"))
    z[7] += 0.5 + 0.25j
    doc.undo_stack.push(SetShapeCommand(doc, "start", z, "Move vertex"))
    c = core.descriptors(z)
    x, y = plots.stems.getData()
    assert np.allclose(y[1::2], np.abs(c[plots.shown_keys()]))
    assert float(pane.inspector.fields["amplitude"].text()) == pytest.approx(abs(c[5]))
    doc.undo_stack.undo()
    c0 = doc.descriptors("start")
    assert np.allclose(plots.stems.getData()[1][1::2], np.abs(c0[plots.shown_keys()]))


def test_follows_active_shape_and_reset(pane, fig1e_doc):
    doc, plots = fig1e_doc, pane.plots
    doc.set_active("end")
    c = doc.descriptors("end")
    assert np.allclose(plots.stems.getData()[1][1::2], np.abs(c[plots.shown_keys()]))
    assert pane.inspector.copy_button.text() == "Copy from start"
    state = doc.state()
    state = state.with_pair(start=core.preset("fig1d")).replace(active="start", current_key=0,
                                                                selected_k=-13)
    doc.load_state(state)
    assert pane.inspector.title() == "c(−13)"
    assert np.allclose(plots.stems.getData()[1][1::2],
                       np.abs(doc.descriptors()[plots.shown_keys()]))


# -- display choices -------------------------------------------------------------------------
def test_ranges_log_units_c0_ghost_through_the_view(pane, fig1e_doc, settle):
    doc, plots = fig1e_doc, pane.plots
    pane.range_box.setCurrentIndex(pane.range_box.findData("4"))
    settle()
    assert doc.view.spectrum_range == "4"
    assert plots.shown_keys().tolist() == [-4, -3, -2, -1, 1, 2, 3, 4]
    pane.action("range_all").trigger()
    settle()
    assert plots.shown_keys().size == 63
    assert pane.range_box.currentData() == "all"
    checked = [n for n in ("4", "16", "64", "all") if pane.action(f"range_{n}").isChecked()]
    assert checked == ["all"]
    pane.range_box.setCurrentIndex(pane.range_box.findData("64"))
    checked = [n for n in ("4", "16", "64", "all") if pane.action(f"range_{n}").isChecked()]
    assert checked == ["64"]
    pane.log_box.setChecked(True)
    assert doc.view.spectrum_log and pane.action("log").isChecked()
    pane.unit_box.setCurrentIndex(1)
    assert plots.sel_phase.data["y"][0] == pytest.approx(-np.pi / 2)
    pane.action("show_c0").trigger()
    assert not doc.view.spectrum_show_c0 and not pane.c0_label.isVisible()
    assert not plots.ghost_stems.isVisible()
    pane.ghost_box.setChecked(True)
    assert plots.ghost_stems.isVisible()
    assert plots.ghost_stems.getData()[0].size > 0
    assert pane.complex_view.other.data.size == 1


def test_large_n_draws_no_more_than_the_pixels(qtbot, pg_fast_drags, settle):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("star:7@65536"), core.preset("heart@64"))
    doc.set_view(spectrum_range="all")
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    w.resize(600, 700)
    w.show()
    qtbot.waitExposed(w)
    settle()
    shown = w.plots.shown_keys()
    assert 0 < shown.size <= 2 * max(64, w.plots.amp_vb.width()) + 2
    c = doc.descriptors()
    # peak downsampling: each drawn stem is the largest of its pixel column
    amp = np.abs(c)
    assert 1 in shown.tolist()
    y = w.plots.stems.getData()[1][1::2]
    assert y.max() == pytest.approx(amp[1:].max())
    assert np.all(np.diff(shown) > 0)
    # the draw is in bins of equal width: every k in the view is covered
    per = int(np.ceil((c.size - 1) / max(64, int(w.plots.amp_vb.width()))))
    assert np.diff(shown).max() < 2 * per + 2


# -- filters ------------------------------------------------------------------------------
def test_lowpass_apply_equals_core_lowpass(pane, fig1e_doc):
    doc = fig1e_doc
    c = doc.descriptors("start").copy()
    pane.show_tab("filters")
    pane.filters.nu_spin.setValue(4)
    assert doc.filter_preview == ("nu", 4)
    assert pane.plots.nu_lines[0].isVisible()
    pane.filters.nu_apply.click()
    assert doc.undo_stack.undoText() == "Low-pass ν = 4"
    np.testing.assert_array_equal(doc.shape("start"), core.synthesize(core.lowpass(c, 4)))
    pane.filters.keep_spin.setValue(3)
    assert doc.filter_preview == ("keep", 3)
    pane.filters.keep_apply.click()
    c4 = core.lowpass(c, 4)
    np.testing.assert_array_equal(
        doc.shape("start"), core.synthesize(core.keep_largest(core.descriptors(
            core.synthesize(c4)), 3)))
    assert doc.undo_stack.count() == 2
    pane.show_tab("coefficient")
    assert doc.filter_preview is None


def test_menu_actions_have_help_and_work(pane, fig1e_doc, monkeypatch):
    from PySide6.QtWidgets import QInputDialog

    acts = pane.menu_actions()
    real = [a for a in acts if not a.isSeparator()]
    names = [a.text().replace("&", "") for a in real]
    for expected in ("Log amplitude scale", "Show c(0)", "Ghost the other shape's spectrum",
                     "Range: k = ±4", "Range: k = ±16", "Range: k = ±64",
                     "Range: all frequencies", "Zero c(5)", "Restore c(5)",
                     "Copy c(5) from end", "Low-pass…", "Keep the n largest…", "Epicycles"):
        assert expected in names
    for a in real:
        assert a.toolTip() and a.whatsThis()
    assert "push" in pane.plots.whatsThis() and "pull" in pane.plots.whatsThis()
    c = fig1e_doc.descriptors().copy()
    monkeypatch.setattr(QInputDialog, "getInt", staticmethod(lambda *a, **k: (3, True)))
    pane.action("lowpass").trigger()
    np.testing.assert_array_equal(fig1e_doc.shape(), core.synthesize(core.lowpass(c, 3)))
    pane.action("epicycles").trigger()
    assert pane.current_tab() == "epicycles"


def test_every_control_has_a_tooltip_and_whats_this(pane):
    from PySide6.QtWidgets import (
        QAbstractButton,
        QAbstractSpinBox,
        QComboBox,
        QLineEdit,
        QSlider,
        QTabWidget,
        QWidget,
    )

    kinds = (QAbstractButton, QAbstractSpinBox, QComboBox, QLineEdit, QSlider, QTabWidget)
    missing = [w for w in pane.findChildren(QWidget) if isinstance(w, kinds)
               and not (w.toolTip() and w.whatsThis())
               and w.objectName() != "qt_spinbox_lineedit"
               and w.parent().__class__.__name__ != "QTabBar"]
    assert not missing, [type(w).__name__ + ":" + getattr(w, "text", lambda: "")()
                         for w in missing]

