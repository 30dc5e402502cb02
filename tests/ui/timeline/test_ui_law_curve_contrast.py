"""The drawn-law editor's curve stands out on a dark desktop too (Adwaita dark's highlight
#15539e on #2d2d2d was 2.2 : 1)."""

from __future__ import annotations

import pytest
from PySide6.QtGui import QColor, QImage, QPalette

from fdstudio.ui.theme import contrast
from fdstudio.ui.timeline.law_curve import LawCurveEditor


@pytest.mark.parametrize("base,highlight", [("#2d2d2d", "#15539e"), ("#ffffff", "#308cc6"),
                                            ("#ffffff", "#ffff66")])
def test_curve_is_three_to_one_against_the_background(qtbot, base, highlight):
    w = LawCurveEditor()
    qtbot.addWidget(w)
    pal = QPalette(w.palette())
    pal.setColor(QPalette.ColorRole.Base, QColor(base))
    pal.setColor(QPalette.ColorRole.Highlight, QColor(highlight))
    w.setPalette(pal)
    c = w.curve_color()
    assert contrast(c, QColor(base)) >= 3.0
    # and that colour is what is painted
    w.resize(104, 80)
    img = w.grab().toImage().convertToFormat(QImage.Format.Format_RGB32)
    seen = {img.pixelColor(x, y).rgb() for x in range(img.width()) for y in range(img.height())}
    assert c.rgb() in seen


def test_contrast_ratio_values():
    assert contrast(QColor("#000000"), QColor("#ffffff")) == pytest.approx(21.0)
    assert contrast(QColor("#15539e"), QColor("#2d2d2d")) < 3.0  # the case that was dim
