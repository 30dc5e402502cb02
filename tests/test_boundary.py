"""The numerical core stays free of Qt: importable headless, in scripts and notebooks."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import fdstudio

CORE = Path(fdstudio.__file__).resolve().parent / "core"
QT_TOP_LEVEL = {"PySide6", "PySide2", "PyQt5", "PyQt6", "pyqtgraph", "shiboken6", "shiboken2",
                "qtpy"}


def qt_imports(source: str) -> list[str]:
    """Qt modules a Python source imports: import statements and dynamic imports."""
    found = []
    for node in ast.walk(ast.parse(source)):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        elif isinstance(node, ast.Call):
            func = node.func
            fname = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            if fname in {"import_module", "__import__"} and node.args:
                arg = node.args[0]
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    names = [arg.value]
        found += [n for n in names if n.split(".")[0] in QT_TOP_LEVEL]
    return found


def test_importing_the_core_loads_no_qt_module():
    code = textwrap.dedent(
        """
        import json, sys
        import fdstudio.core
        from fdstudio.core import interpolate, preset
        interpolate(preset("heart"), preset("star:5"), 4, "cast")
        qt = {"PySide6", "PySide2", "PyQt5", "PyQt6", "pyqtgraph", "shiboken6", "shiboken2",
              "qtpy"}
        loaded = sorted(m for m in sys.modules if m.split(".")[0] in qt)
        print(json.dumps({"qt": loaded, "numpy": "numpy" in sys.modules,
                          "core": "fdstudio.core" in sys.modules}))
        """
    )
    proc = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=str(CORE.parent.parent),
    )
    assert proc.returncode == 0, proc.stderr
    report = json.loads(proc.stdout.strip().splitlines()[-1])
    assert report["core"] and report["numpy"]  # the probe really imported the core
    assert report["qt"] == []


def test_core_sources_contain_no_qt_imports():
    files = sorted(CORE.rglob("*.py"))
    assert CORE / "__init__.py" in files and len(files) >= 5
    offenders = {str(f.relative_to(CORE)): qt_imports(f.read_text("utf-8")) for f in files}
    assert {k: v for k, v in offenders.items() if v} == {}


@pytest.mark.parametrize(
    "source",
    [
        "import PySide6",
        "from PySide6.QtCore import QObject",
        "import pyqtgraph as pg",
        "def f():\n    import PyQt6.QtWidgets\n",
        "import importlib\nimportlib.import_module('PySide6.QtGui')",
        "__import__('pyqtgraph')",
    ],
)
def test_the_scanner_catches_qt_imports(source):
    assert qt_imports(source)


def test_the_scanner_ignores_non_qt_imports():
    assert qt_imports("import numpy\nfrom .curves import clean\nimport scipy.fft\n'PySide6'") == []
