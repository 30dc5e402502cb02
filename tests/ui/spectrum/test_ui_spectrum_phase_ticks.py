"""θ's axis labels never touch: a short phase plot (a 1024×700 screen) labels fewer
angles, each label at least a text line from the next."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtGui import QFontMetrics

from fdstudio import core
from fdstudio.model import Document


@pytest.mark.parametrize("height,degrees", [(230, True), (300, True), (700, True),
                                            (230, False), (700, False)])
def test_phase_tick_labels_are_a_line_apart(qtbot, qapp, height, degrees):
    from fdstudio.ui.spectrum.plots import SpectrumPlots

    doc = Document(core.preset("fig1e"), core.preset("heart"))
    plots = SpectrumPlots()
    qtbot.addWidget(plots)
    plots.set_degrees(degrees)
    plots.set_spectrum(core.descriptors(doc.shape("start")))
    plots.resize(500, height)
    plots.show()
    qtbot.waitExposed(plots)
    qapp.processEvents()
    values = plots.phase_tick_values()
    assert 0.0 in values
    vb = plots.phase_vb
    (_, _), (y0, y1) = vb.viewRange()
    px = np.array([vb.height() * (y1 - v) / (y1 - y0) for v in values])
    ax = plots.phase_plot.getAxis("left")
    line = QFontMetrics(ax.style.get("tickFont") or ax.font()).height()
    if len(values) > 1:
        assert np.diff(np.sort(px)).min() >= line
    if height >= 700:
        assert len(values) == 5  # room for every quarter turn
    # all labelled angles lie in the shown range
    assert all(y0 <= v <= y1 for v in values)
