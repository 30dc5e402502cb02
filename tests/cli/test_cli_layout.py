"""The layout of :mod:`fdstudio.cli`: one module per subcommand, small, no import circle.

The direction inside the package is the ``cli-layers`` contract of ``.importlinter``; what
that contract does not see (the package ``__init__`` is its container) is checked here.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import fdstudio.cli

PACKAGE = Path(fdstudio.cli.__file__).parent


def test_every_module_is_small():
    sizes = {p.name: len(p.read_text("utf-8").splitlines()) for p in PACKAGE.glob("*.py")}
    assert {"export.py", "pair.py", "info.py", "render.py", "desktop.py"} <= set(sizes)
    assert {name: n for name, n in sizes.items() if n > 600} == {}


def test_no_submodule_imports_the_package_and_no_circle():
    grimp = pytest.importorskip("grimp")
    graph = grimp.build_graph("fdstudio")
    modules = sorted(m for m in graph.modules if m.startswith("fdstudio.cli."))
    assert "fdstudio.cli.entry" in modules
    for m in modules:
        assert "fdstudio.cli" not in graph.find_modules_directly_imported_by(m), m
        for other in graph.find_modules_that_directly_import(m):
            if other.startswith("fdstudio.cli."):
                assert not graph.chain_exists(importer=m, imported=other), (m, other)


def test_the_names_importers_use_are_the_packages():
    from fdstudio.cli import entry, output, parser

    assert set(fdstudio.cli.__all__) <= set(dir(fdstudio.cli))
    assert fdstudio.cli.run_cli is entry.run_cli and fdstudio.cli.main is entry.main
    assert fdstudio.cli.MAX_SAMPLES == output.MAX_SAMPLES
    assert fdstudio.cli.build_parser is parser.build_parser
    # every subcommand the window's entry hands over is one the parser knows
    choices = next(a for a in parser.build_parser()._actions if a.dest == "command").choices
    assert tuple(choices) == fdstudio.cli.SUBCOMMANDS


def test_importing_the_cli_imports_no_widgets():
    code = ("import sys, fdstudio.cli; "
            "sys.exit(any(m.startswith(('PySide6.QtWidgets', 'pyqtgraph', 'fdstudio.ui')) "
            "for m in sys.modules))")
    assert subprocess.run([sys.executable, "-c", code], cwd=PACKAGE.parent.parent).returncode == 0
