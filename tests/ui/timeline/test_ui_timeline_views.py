"""The views of the frames: onion skin over the curve editor, contact sheet, compare view."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
import pytest
from PySide6.QtCore import Qt

from fdstudio import core
from fdstudio.model import SetSettingsCommand
from fdstudio.model.frames import frame_store
from fdstudio.ui.overlays.onion import OnionSkinOverlay
from fdstudio.ui.theme import END_COLOR, START_COLOR, frame_color
from fdstudio.ui.timeline import TimelinePane
from fdstudio.ui.timeline.compare import CompareView, default_compare_mode, mapped_frame
from fdstudio.ui.timeline.contact_sheet import ContactSheet


def curve_points(item) -> np.ndarray:
    x, y = item.getData()
    return np.asarray(x) + 1j * np.asarray(y)


@pytest.fixture
def plot(qtbot):
    w = pg.PlotWidget()
    qtbot.addWidget(w)
    w.show()
    return w


# -- onion skin ---------------------------------------------------------------------------
def test_onion_draws_the_current_frame_and_its_neighbours(document, plot):
    overlay = OnionSkinOverlay(document, plot.getPlotItem())
    frames = document.sequence()
    document.set_frame(7)
    z = curve_points(overlay.current)
    np.testing.assert_allclose(z[:-1], frames[7])
    assert z[-1] == z[0]  # closed
    document.set_view(onion=3)
    shown = [g for g in overlay.ghosts if g.isVisible()]
    assert len(shown) == 6
    drawn = sorted(int(np.argmin([np.abs(curve_points(g)[:-1] - f).max() for f in frames]))
                   for g in shown)
    assert drawn == [4, 5, 6, 8, 9, 10]
    # nearer frames are more opaque
    alphas = {int(np.argmin([np.abs(curve_points(g)[:-1] - f).max() for f in frames])):
              g.opts["pen"].color().alpha() for g in shown}
    assert alphas[6] > alphas[5] > alphas[4]
    assert alphas[8] == alphas[6]


def test_onion_at_the_ends_and_hidden(document, plot):
    overlay = OnionSkinOverlay(document, plot.getPlotItem())
    document.set_frame(0)
    assert sum(g.isVisible() for g in overlay.ghosts) == 2  # only frames 1 and 2
    overlay.set_visible(False)
    assert not overlay.current.isVisible()
    assert not any(g.isVisible() for g in overlay.ghosts)
    overlay.set_visible(True)
    assert overlay.current.isVisible()
    document.set_view(onion=0)
    assert not any(g.isVisible() for g in overlay.ghosts)
    overlay.detach()
    assert overlay.current not in plot.getPlotItem().items


def test_onion_colours_run_from_the_start_hue_to_the_end_hue(document, plot):
    overlay = OnionSkinOverlay(document, plot.getPlotItem())
    document.set_frame(0)
    assert overlay.current.opts["pen"].color().name() == START_COLOR.name()
    document.set_frame(document.settings.frames)
    assert overlay.current.opts["pen"].color().name() == END_COLOR.name()
    mid = frame_color(0.5)
    assert mid.name() not in (START_COLOR.name(), END_COLOR.name())


def test_onion_follows_settings(document, plot):
    overlay = OnionSkinOverlay(document, plot.getPlotItem())
    document.set_frame(3)
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(mode="cast")))
    np.testing.assert_allclose(curve_points(overlay.current)[:-1], document.sequence()[3])


# -- contact sheet ------------------------------------------------------------------------
def test_contact_sheet_shows_every_frame_and_clicks_set_the_frame(document, qtbot):
    sheet = ContactSheet(document)
    qtbot.addWidget(sheet)
    sheet.resize(640, 400)
    sheet.show()
    qtbot.waitExposed(sheet)
    canvas = sheet.canvas
    assert canvas.count() == document.settings.frames + 1
    cols = canvas.columns()
    assert cols >= 2
    rect = canvas.cell_rect(4)
    qtbot.mouseClick(canvas, Qt.MouseButton.LeftButton, pos=rect.center())
    assert document.frame == 4
    assert canvas.cell_at(canvas.cell_rect(11).center()) == 11
    img = canvas.thumbnail(4)
    assert img.width() == canvas.cell
    # more frames: the sheet grows and scrolls to the current one
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(frames=80)))
    assert canvas.count() == 81
    assert canvas.minimumHeight() >= canvas.cell_rect(80).bottom()
    document.set_frame(80)
    assert sheet.verticalScrollBar().value() > 0


def test_contact_sheet_cell_size(document, qtbot):
    sheet = ContactSheet(document)
    qtbot.addWidget(sheet)
    sheet.set_cell_size(150)
    assert sheet.cell_size() == 150
    sheet.set_cell_size(5)
    assert sheet.cell_size() == 40


# -- compare ------------------------------------------------------------------------------
def test_mapped_frame():
    assert mapped_frame(7, 19, 19) == 7
    assert mapped_frame(19, 19, 38) == 38
    assert mapped_frame(10, 20, 5) == 2  # round(2.5) → 2 (banker's), still at half-way
    assert mapped_frame(0, 19, 7) == 0
    assert default_compare_mode("hfs") == "cast" and default_compare_mode("cast") == "hfs"


def test_compare_plays_the_other_mode_in_sync(document, qtbot):
    view = CompareView(document)
    qtbot.addWidget(view)
    view.show()
    qtbot.waitExposed(view)
    assert view.other_mode() == "cast"
    a, b = document.matched_pair()
    s = document.settings.replace(mode="cast")
    other = core.interpolate(a, b, s.frames, "cast", **s.interpolation_options())
    np.testing.assert_allclose(view.other.frames(), other, atol=1e-12)
    document.set_frame(9)
    np.testing.assert_allclose(curve_points(view.right.curve)[:-1], other[9])
    np.testing.assert_allclose(curve_points(view.left.curve)[:-1], document.sequence()[9])
    # another Q: the frame at the same progress
    document.set_view(compare_frames=38)
    assert view.other.frames().shape[0] == 39
    assert view.frame_pair() == (9, 18)
    np.testing.assert_allclose(curve_points(view.right.curve)[:-1], view.other.frames()[18])
    # another mode
    view.mode.setCurrentIndex(view.mode.findData("linear"))
    view.mode.activated.emit(view.mode.currentIndex())
    assert document.view.compare_mode == "linear"
    s2 = document.settings.replace(mode="linear", frames=38)
    np.testing.assert_allclose(view.other.frames(),
                               core.interpolate(a, b, 38, "linear",
                                                **s2.interpolation_options()), atol=1e-12)


def test_compare_refuses_impossible_settings(document, qtbot):
    view = CompareView(document)
    qtbot.addWidget(view)
    view.show()
    document.set_view(compare_frames=2)  # casting needs Q >= 3
    assert "Q >= 3" in view.note.text()
    assert view.other.frames() is None


def test_compare_hidden_computes_nothing(document, qtbot):
    view = CompareView(document)
    qtbot.addWidget(view)
    assert view.other.frames() is None
    view.show()
    assert view.other.frames() is not None


def test_pane_compare_toggle(document, qtbot):
    pane = TimelinePane(document)
    qtbot.addWidget(pane)
    pane.show()
    assert not pane.compare.isVisible()
    pane.compare_action.setChecked(True)
    assert pane.compare.isVisible() and document.view.compare is True
    document.set_frame(5)
    assert view_title(pane.compare.right).startswith("casting · 5/19")
    assert frame_store(document).frames() is not None


def view_title(side) -> str:
    return side.plot.titleLabel.text.replace("&nbsp;", " ")
