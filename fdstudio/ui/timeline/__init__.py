"""The timeline pane: interpolation settings, scrubber and player, plots along q, the
contact sheet and the compare view (issue 5). The main window finds ``TimelinePane``."""

from .frames import FrameStore, SequenceComputer, frame_store
from .pane import TimelinePane

__all__ = ["TimelinePane", "FrameStore", "SequenceComputer", "frame_store"]
