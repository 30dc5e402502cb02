"""What the curve editor's mixins read of the editor, for the type checker only.

:class:`~fdstudio.ui.curve.edits.CurveEdits` and
:class:`~fdstudio.ui.curve.actions.EditorActions` are mixed into
:class:`~fdstudio.ui.curve.editor.CurveEditor` and use its state and methods (and each
other's). For mypy their base is :class:`EditorHost`, a QWidget that declares those; at
run time their base is ``object``: they import this module under ``TYPE_CHECKING`` only,
and it defines nothing at run time (so it has no ``__all__``). The editor's own
definitions override these declarations, so mypy checks that the two agree.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the class exists for the type checker only
    import numpy as np
    import numpy.typing as npt
    from PySide6.QtCore import Signal
    from PySide6.QtWidgets import QWidget

    from fdstudio.model import Document

    from .gestures import EditorViewBox
    from .graphics import ShapeGraphics

    class EditorHost(QWidget):
        """The members of :class:`~fdstudio.ui.curve.editor.CurveEditor` its mixins use."""

        status_message = Signal(str)
        document: Document
        selection: np.ndarray
        tool: str
        view_box: EditorViewBox
        shapes: dict[str, ShapeGraphics]

        # -- the editor (editor.py) ----------------------------------------------------
        @property
        def which(self) -> str: ...

        @property
        def contour(self) -> int: ...

        def set_tool(self, name: str) -> None: ...

        def set_selection(self, indices: npt.ArrayLike) -> None: ...

        def select_all(self) -> None: ...

        def clear_selection(self) -> None: ...

        def layout(self, which: str | None = None) -> tuple[tuple[int, ...], tuple[bool, ...]]: ...  # type: ignore[override]  # CurveEditor.layout(which) hides QWidget.layout() by design (a public name, kept)

        def contour_count(self) -> int: ...

        def contour_range(self) -> tuple[int, int]: ...

        def contour_of(self, i: int) -> int: ...

        def set_contour(self, j: int) -> None: ...

        def contour_is_hole(self) -> bool: ...

        def _contour_name(self, j: int | None = None) -> str: ...

        def _emit_contour(self) -> None: ...

        def snap(self, p: complex) -> complex: ...

        def fit(self) -> None: ...

        # -- the actions (actions.py) --------------------------------------------------
        def _update_actions(self) -> None: ...

        # -- the edits (edits.py) ------------------------------------------------------
        def delete_selected(self) -> bool: ...

        def reverse_direction(self) -> bool: ...

        def set_start_vertex(self, index: int | None = None) -> bool: ...

        def resample(self, n: int | None = None, method: str | None = None) -> bool: ...

        def align_to_other(self) -> bool: ...

        def add_contour(self) -> bool: ...

        def delete_contour(self) -> bool: ...

        def reverse_contour(self) -> bool: ...

        def make_hole(self) -> bool: ...

        def make_outer(self) -> bool: ...

        def swap_shapes(self) -> None: ...

        def apply_preset(self, spec: str) -> bool: ...
