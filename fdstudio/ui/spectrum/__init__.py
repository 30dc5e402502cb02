"""The spectrum pane: grab a frequency and push or pull the circle (issue 4).

``SpectrumEditor(document)`` is the pane (menu "Frequency"); ``EpicycleView(document)`` is
its epicycle widget, usable on its own (e.g. in a QDockWidget). The teaching overlay for
the curve editor lives in :mod:`fdstudio.ui.overlays.teaching`.
"""

from .colors import ACCENT, SHAPE_COLORS
from .editor import SpectrumEditor
from .epicycles import EpicycleView

__all__ = ["SpectrumEditor", "EpicycleView", "ACCENT", "SHAPE_COLORS"]
