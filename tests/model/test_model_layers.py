"""Below the ui no module builds widgets (the part of the layering import-linter cannot
name: it forbids whole packages such as PySide6, not PySide6.QtWidgets; .importlinter)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import fdstudio

ROOT = Path(fdstudio.__file__).resolve().parent
WIDGETS = "PySide6.QtWidgets"


def widget_imports(path: Path) -> list[tuple[int, str, bool]]:
    """(line, names, inside a function) of every import from PySide6.QtWidgets."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []

    def walk(node: ast.AST, in_function: bool) -> None:
        for child in ast.iter_child_nodes(node):
            inner = in_function or isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef)
            if isinstance(child, ast.ImportFrom) and child.module == WIDGETS:
                found.append((child.lineno, ",".join(a.name for a in child.names), inner))
            elif isinstance(child, ast.Import):
                for alias in child.names:
                    if alias.name == WIDGETS or alias.name.startswith(WIDGETS + "."):
                        found.append((child.lineno, alias.name, inner))
            walk(child, inner)

    walk(tree, False)
    return found


@pytest.mark.parametrize("layer", ["core", "model", "io"])
def test_no_widgets_below_the_ui(layer):
    """The model and core never touch QtWidgets. In io the one use allowed is the offscreen
    bootstrap: ``from PySide6.QtWidgets import QApplication`` inside a function, made only
    when no Qt application exists (Qt's fonts need one to render text; a QGuiApplication
    made first would forbid the GUI's QApplication later in the same process)."""
    bad = []
    for path in sorted((ROOT / layer).rglob("*.py")):
        for line, names, in_function in widget_imports(path):
            allowed = layer == "io" and in_function and names == "QApplication"
            if not allowed:
                bad.append(f"{path.relative_to(ROOT.parent)}:{line} imports {names}")
    assert bad == []


def test_the_scan_sees_widget_imports(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text("from PySide6.QtWidgets import QLabel\n"
                     "def f():\n    from PySide6.QtWidgets import QApplication\n"
                     "import PySide6.QtWidgets\n")
    assert widget_imports(probe) == [(1, "QLabel", False), (3, "QApplication", True),
                                     (4, WIDGETS, False)]
