"""The timeline pane: interpolation settings, scrubber and player, plots along q, the
contact sheet and the compare view. The main window finds ``TimelinePane``."""

from .pane import TimelinePane

__all__ = ["TimelinePane"]
