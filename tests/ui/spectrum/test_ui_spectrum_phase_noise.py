"""A real coefficient whose imaginary part is FFT rounding reads θ = 0 (not 1.3e-14°)."""

from __future__ import annotations

import numpy as np

from fdstudio import core
from fdstudio.model import Document, SetCoefficientCommand


def test_phase_of_a_real_coefficient_reads_zero(qtbot, qapp, settle):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("fig1e@64"), core.preset("heart"))
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    w.resize(700, 800)
    w.show()
    qtbot.waitExposed(w)
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", 11, 0.15 + 0j))
    doc.set_selected_k(11)
    settle()
    c11 = core.descriptors(doc.shape("start"))[11]
    assert c11.imag != 0 and abs(c11.imag) < 1e-14  # the vertices carry rounding noise
    fields = w.inspector.fields
    assert float(fields["phase"].text()) == 0.0 and float(fields["imag"].text()) == 0.0
    assert float(fields["amplitude"].text()) == float(f"{abs(c11):.10g}")
    # a true phase is still shown exactly, in either unit
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", 11, 0.15 * np.exp(0.5j)))
    settle()
    assert abs(float(fields["phase"].text()) - np.degrees(0.5)) < 1e-8


def test_sentence_phase_reads_zero_too(qtbot, qapp):
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document(core.preset("fig1e@64"), core.preset("heart"))
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", 11, 0.15 + 0j))
    assert core.descriptors(doc.shape("start"))[11].imag != 0
    text = w._sentence(11)
    assert "|c(11)| = 0.15, θ = 0°" in text and "e-1" not in text


def test_status_sentence_follows_the_key_being_edited(qtbot, qapp):
    """Going to another key says that key's c(k): the circle's c(2) = 0 is not left
    standing over the star's."""
    from fdstudio.io.project import load_project
    from fdstudio.resources import resource_path
    from fdstudio.ui.spectrum import SpectrumEditor

    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "cycle-circle-star-heart.fdstudio"))
    w = SpectrumEditor(doc)
    qtbot.addWidget(w)
    said: list[str] = []
    w.status_message.connect(said.append)
    doc.set_selected_k(6)
    assert "c(6) = 0" in said[-1]  # the circle has no c(6)
    doc.set_current_key(1)  # the star
    c4 = core.descriptors(doc.shape(doc.active))[6]
    assert abs(c4) > 1e-3
    assert f"|c(6)| = {abs(c4):.4g}" in said[-1]
