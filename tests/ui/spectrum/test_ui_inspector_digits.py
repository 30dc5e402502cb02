"""The coefficient inspector's fields never cut a number's exponent off: as many
significant digits as fit the field (10 down to 3)."""

from __future__ import annotations

import pytest

from fdstudio.ui.spectrum.inspector import CoefficientInspector, fitted_text


def test_fitted_text_drops_digits_not_the_exponent():
    width = len  # one "pixel" a character
    assert fitted_text(6.757558711e-05, 40, width) == "6.757558711e-05"
    assert fitted_text(6.757558711e-05, 12, width) == "6.757559e-05"
    assert fitted_text(6.757558711e-05, 9, width) == "6.758e-05"
    assert fitted_text(0.5, 3, width) == "0.5"


@pytest.mark.parametrize("width", [150, 600])
def test_a_narrow_field_keeps_the_exponent(qtbot, width):
    ins = CoefficientInspector()
    qtbot.addWidget(ins)
    ins.resize(width, 120)
    ins.show()
    qtbot.waitExposed(ins)
    ins.set_values(5, 6.757558711e-05, 163.6971888, -6.757558711e-05, 1.5e-7, "end", True)
    for name, v in (("amplitude", 6.757558711e-05), ("real", -6.757558711e-05),
                    ("imag", 1.5e-7)):
        edit = ins.fields[name]
        text = edit.text()
        assert "e-0" in text and float(text) == pytest.approx(v, rel=1e-2)
        room = edit.contentsRect().width() - 8
        # it fits the field, or it is down to the fewest digits shown (3)
        fits = edit.fontMetrics().horizontalAdvance(text) <= room
        assert fits or text == f"{v:.3g}"
        if width == 600:
            assert fits and text == f"{v:.10g}"  # room for every digit
