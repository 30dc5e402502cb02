"""The tests' own layout (issue 22 §5): tests/ui mirrors fdstudio/ui, and no file under tests/
imports another one — what tests share are fixtures of a conftest.py."""

from __future__ import annotations

import ast
from pathlib import Path

import fdstudio

TESTS = Path(__file__).resolve().parent
UI = Path(fdstudio.__file__).resolve().parent / "ui"


def imported(source: str) -> list[tuple[int, str]]:
    """(line, module) of every import of a Python source: statements (relative ones as
    dots), and import_module/__import__ calls with a literal name."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            found.append((node.lineno, "." * node.level + (node.module or "")))
        elif isinstance(node, ast.Call):
            func = node.func
            fname = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            if fname in {"import_module", "__import__"} and node.args:
                arg = node.args[0]
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    found.append((node.lineno, arg.value))
    return found


def test_no_file_under_tests_imports_a_tests_module():
    files = sorted(TESTS.rglob("*.py"))
    # pytest puts each test folder on sys.path, so a tests module is importable by its
    # file name (``from cli_helpers import run``) as well as through the tests package
    local = {p.stem for p in files} | {"tests", "conftest"}
    bad = [f"{p.relative_to(TESTS.parent)}:{line}: {name}"
           for p in files for line, name in imported(p.read_text(encoding="utf-8"))
           if name.startswith(".") or name.split(".")[0] in local]
    assert bad == [], "share fixtures through a conftest.py instead:\n" + "\n".join(bad)


def test_imports_are_found_in_every_form():
    source = ("import tests.ui\nfrom cli_helpers import run\nfrom . import x\n"
              "import numpy as np\ndef f():\n    from test_x import y\n"
              "importlib.import_module('conftest')\n")
    assert imported(source) == [(1, "tests.ui"), (2, "cli_helpers"), (3, "."), (4, "numpy"),
                                (6, "test_x"), (7, "conftest")]


def _ui_part(folder: Path) -> bool:
    """Whether tests/ui/``folder`` names a subpackage or module of fdstudio/ui."""
    target = UI.joinpath(*folder.parts)
    return (target / "__init__.py").is_file() or target.with_suffix(".py").is_file()


def test_every_ui_test_file_is_in_the_folder_of_what_it_tests():
    tests_ui = TESTS / "ui"
    files = sorted(tests_ui.rglob("test_*.py"))
    assert len(files) > 40  # the walk found them
    bad = [str(p.relative_to(TESTS.parent)) for p in files
           if p.parent == tests_ui or not _ui_part(p.parent.relative_to(tests_ui))]
    assert bad == [], ("each tests/ui test file goes in the folder named after the "
                       "fdstudio/ui subpackage or module it tests:\n" + "\n".join(bad))
