"""Opening a compound project shows its first outer contour in the spectrum and the
teaching overlay (the B's holes come first in its file; it opens on the B's outline)."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg

from fdstudio import core
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.resources import resource_path
from fdstudio.ui.overlays.teaching import TeachingOverlay
from fdstudio.ui.spectrum import SpectrumEditor


def test_opened_compound_project_shows_its_first_outer_contour(qtbot):
    doc = Document(core.preset("circle"), core.preset("heart"))
    sp = SpectrumEditor(doc)
    qtbot.addWidget(sp)
    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    ov = TeachingOverlay(doc, plot.getPlotItem())
    sp.contour_changed.connect(ov.set_contour)  # as the main window wires them
    doc.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    key = doc.key(doc.key_index())
    assert key.holes == (True, True, False)
    assert sp.contour == 2 and sp.contour_box.currentIndex() == 2
    assert "outer" in sp.contour_box.currentText()
    outer = key.contours()[2]
    np.testing.assert_array_equal(sp.spectrum(), core.descriptors(outer))
    np.testing.assert_array_equal(ov.descriptors(), core.descriptors(outer))
    # picking a hole still works, and a simple document goes back to contour 0
    sp.set_contour(1)
    assert sp.contour == 1 and ov.contour == 1
    doc.load_state(load_project(resource_path("examples") / "compound-Hi-to-Oh.fdstudio"))
    assert doc.key(doc.key_index()).holes[0] is False and sp.contour == 0 == ov.contour
