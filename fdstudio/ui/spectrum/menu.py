"""The "Frequency" menu of the spectrum pane: actions built once, kept in step with the view.

Checkable actions change ``document.view`` (as the pane's own check boxes do), so the menu,
the check boxes and the plots always agree; the other actions call the pane's edits.
The pane is met through :class:`MenuOwner`, a protocol the spectrum editor implements, so
this module does not import the editor (which imports it).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, cast

from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QInputDialog, QWidget

from fdstudio import core
from fdstudio.model.view_state import SPECTRUM_RANGES

if TYPE_CHECKING:  # pragma: no cover
    from fdstudio.model import Document

    from .filters import FilterPanel

__all__ = ["MenuOwner", "build_actions", "sync_actions", "update_texts"]


class MenuOwner(Protocol):
    """What the Frequency menu asks of the pane (a QWidget: the actions' parent and the
    input dialogs')."""

    document: Document
    filters: FilterPanel

    def spectrum_n(self) -> int: ...

    def zero_selected(self) -> None: ...

    def restore_selected(self) -> None: ...

    def copy_selected(self) -> None: ...

    def apply_lowpass(self, nu: int) -> None: ...

    def apply_keep_largest(self, count: int) -> None: ...

    def show_tab(self, name: str) -> None: ...


def _widget(editor: MenuOwner) -> QWidget:
    """The pane as the parent of a group or a dialog (the only MenuOwner, SpectrumEditor,
    is a QWidget; a protocol cannot say so)."""
    return cast(QWidget, editor)


def _action(editor, text: str, tip: str, what: str = "", checkable: bool = False) -> QAction:
    a = QAction(text, editor)
    a.setToolTip(tip)
    a.setStatusTip(tip)
    a.setWhatsThis(what or tip)
    a.setCheckable(checkable)
    return a


def _separator(editor) -> QAction:
    a = QAction(editor)
    a.setSeparator(True)
    return a


def build_actions(editor: MenuOwner) -> dict[str, QAction]:
    """Every Frequency-menu action by name, in menu order."""

    doc = editor.document
    acts: dict[str, QAction] = {}
    acts["log"] = _action(editor, "&Log amplitude scale",
                          "Show |c(k)| on a logarithmic axis.", checkable=True)
    acts["log"].toggled.connect(lambda on: doc.set_view(spectrum_log=on))
    acts["degrees"] = _action(editor, "Phase in &degrees",
                              "Show θ(k) in degrees (unchecked: radians).", checkable=True)
    acts["degrees"].toggled.connect(lambda on: doc.set_view(spectrum_degrees=on))
    acts["show_c0"] = _action(editor, "Show c(&0)",
                              "Show c(0), the position (centroid), apart from the plots.",
                              checkable=True)
    acts["show_c0"].toggled.connect(lambda on: doc.set_view(spectrum_show_c0=on))
    acts["ghost"] = _action(editor, "&Ghost the other shape's spectrum",
                            "Draw the other shape's |c(k)| and θ(k) faintly for comparison.",
                            checkable=True)
    acts["ghost"].toggled.connect(lambda on: doc.set_view(spectrum_ghost=on))
    acts["sep1"] = _separator(editor)
    group = QActionGroup(_widget(editor))
    group.setExclusive(True)
    for r in SPECTRUM_RANGES:
        label = "Range: all frequencies" if r == "all" else f"Range: k = ±{r}"
        a = _action(editor, label, f"Show {'every k' if r == 'all' else f'k from −{r} to {r}'} "
                    "in the spectrum plots.", checkable=True)
        a.setActionGroup(group)
        a.triggered.connect(lambda _=False, r=r: doc.set_view(spectrum_range=r))
        acts[f"range_{r}"] = a
    acts["sep2"] = _separator(editor)
    acts["zero"] = _action(editor, "&Zero c(k)", "Set the selected c(k) to 0 (one undo step).")
    acts["zero"].triggered.connect(editor.zero_selected)
    acts["restore"] = _action(editor, "&Restore c(k)",
                              "Set the selected c(k) back to its value when the shape was "
                              "loaded.")
    acts["restore"].triggered.connect(editor.restore_selected)
    acts["copy"] = _action(editor, "&Copy c(k) from the other shape",
                           "Take the selected c(k) from the other shape (its own c(k), "
                           "whatever its vertex count).")
    acts["copy"].triggered.connect(editor.copy_selected)
    acts["sep3"] = _separator(editor)
    acts["lowpass"] = _action(editor, "&Low-pass…",
                              "Keep |k| ≤ ν, zero the rest: the paper's cast replication "
                              "(section 3.3 of the paper), one undo step.")
    acts["lowpass"].triggered.connect(lambda: ask_lowpass(editor))
    acts["keep"] = _action(editor, "&Keep the n largest…",
                           "Keep the n largest |c(k)| (c(0) kept apart), one undo step.")
    acts["keep"].triggered.connect(lambda: ask_keep(editor))
    acts["sep4"] = _separator(editor)
    acts["epicycles"] = _action(editor, "&Epicycles",
                                "Show the shape as a chain of rotating phasors.")
    acts["epicycles"].triggered.connect(lambda: editor.show_tab("epicycles"))
    return acts


def sync_actions(acts: dict[str, QAction], view: dict) -> None:
    """Check states from the pane's view values (signals blocked by the caller)."""
    acts["log"].setChecked(bool(view["spectrum_log"]))
    acts["degrees"].setChecked(bool(view["spectrum_degrees"]))
    acts["show_c0"].setChecked(bool(view["spectrum_show_c0"]))
    acts["ghost"].setChecked(bool(view["spectrum_ghost"]))
    r = str(view["spectrum_range"])
    if f"range_{r}" in acts:
        acts[f"range_{r}"].setChecked(True)


def update_texts(acts: dict[str, QAction], k: str, other_name: str) -> None:
    """Name the selected k in the edit actions ("Zero c(5)")."""
    acts["zero"].setText(f"&Zero c({k})")
    acts["restore"].setText(f"&Restore c({k})")
    acts["copy"].setText(f"&Copy c({k}) from {other_name}")


def ask_lowpass(editor: MenuOwner) -> bool:
    """Ask ν, then apply the low-pass (True when applied)."""
    kmax = int(abs(core.frequencies(editor.spectrum_n())).max())
    nu, ok = QInputDialog.getInt(_widget(editor), "Low-pass", "Keep |k| ≤ ν, ν =",
                                 min(editor.filters.nu_spin.value(), kmax), 1, max(1, kmax))
    if ok:
        editor.apply_lowpass(nu)
    return bool(ok)


def ask_keep(editor: MenuOwner) -> bool:
    """Ask n, then keep the n largest (True when applied)."""
    n = editor.spectrum_n()
    count, ok = QInputDialog.getInt(_widget(editor), "Keep the n largest",
                                    "Keep the n largest |c(k)|, n =",
                                    min(editor.filters.keep_spin.value(), n - 1), 1,
                                    max(1, n - 1))
    if ok:
        editor.apply_keep_largest(count)
    return bool(ok)
