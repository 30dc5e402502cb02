"""Fixtures of the readers' and writers' tests."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def family(qapp):
    """The font the glyph tests draw with, DejaVu Sans (skipped when it is not installed)."""
    from PySide6.QtGui import QFontDatabase

    if "DejaVu Sans" not in QFontDatabase.families():
        pytest.skip("DejaVu Sans is not installed (apt-get install fonts-dejavu-core)")
    return "DejaVu Sans"
