"""Graphics items shared by the panes and overlays (no pane imports another pane).

- :mod:`.scatter` — :class:`~.scatter.LeanScatter` and :class:`~.scatter.Spots`, cheap
  scatters for markers, stem tips and teaching points;
- :mod:`.handles` — :class:`~.handles.DragHandles`, draggable points following
  pyqtgraph's drag protocol;
- :mod:`.screen` — screen-space level of detail for large outlines (clip and thin);
- :mod:`.memo` — what is drawn of each frame, remembered per frame index.
"""
