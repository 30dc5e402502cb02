"""A coefficient that is zero up to FFT rounding reads as zero, at a useful scale."""

from __future__ import annotations

import numpy as np

from fdstudio import core
from fdstudio.model import Document


def test_rounding_noise_coefficient_reads_zero(qtbot, qapp, settle):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("fig1e"), core.preset("heart"))
    c = core.descriptors(doc.shape("start"))
    assert 0 < abs(c[6]) < 1e-12  # c(6) of Fig. 1(e) is only rounding noise
    doc.set_selected_k(6)
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    w.resize(700, 800)
    w.show()
    qtbot.waitExposed(w)
    settle()
    fields = w.inspector.fields
    assert [float(fields[n].text()) for n in fields] == [0.0, 0.0, 0.0, 0.0]
    (x0, x1), (y0, y1) = w.complex_view.getPlotItem().getViewBox().viewRange()
    top = float(np.abs(c[1:]).max())
    assert x1 - x0 >= 0.2 * top - 1e-9 and y1 - y0 >= 0.2 * top - 1e-9
    # a real coefficient is still shown exactly
    doc.set_selected_k(5)
    settle()
    assert float(fields["amplitude"].text()) == float(f"{abs(c[5]):.10g}")
    assert float(fields["phase"].text()) == float(f"{np.degrees(np.angle(c[5])):.10g}")


def test_status_sentence_of_a_zero_coefficient(qtbot, qapp):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("fig1e"), core.preset("heart"))
    doc.set_selected_k(6)
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    text = w._sentence(6)
    assert "c(6) = 0" in text and "e-1" not in text
    assert "|c(5)| = 0.3" in w._sentence(5)
