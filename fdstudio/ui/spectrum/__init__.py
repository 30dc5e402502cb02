"""The spectrum pane: grab a frequency and push or pull the circle.

``SpectrumEditor(document)`` is the pane (menu "Frequency"); ``EpicycleView(document)`` is
its epicycle widget, usable on its own (e.g. in a QDockWidget). The teaching overlay for
the curve editor lives in :mod:`fdstudio.ui.overlays.teaching`.
"""

from .editor import SpectrumEditor
from .epicycles import EpicycleView

__all__ = ["SpectrumEditor", "EpicycleView"]
