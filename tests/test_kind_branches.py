"""No branch on the kind of shape (issue 22 §5): a single outline is one contour of a
compound shape, so code written for contours handles it, and nothing asks "is this key
compound?" to choose a second path.

Every module of a package listed in :data:`PACKAGES` is parsed with :mod:`ast`; a test
(``if`` / ``elif``, ``while``, a conditional expression, a comprehension's ``if``, an
``assert``, a ``match`` guard) or an operand of ``and`` / ``or`` / ``not`` that names
:data:`KIND` — as a name, an attribute or a call — fails, with where. Docstrings, other
strings and comments are free to say "compound"; so is code outside a condition.

A package that still branches is listed as pending: marked ``xfail(strict=True)``, so the
day its branches are gone the test fails and the mark is dropped (one line).
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: What names the kind of shape in a condition.
KIND = re.compile(r"compound|two_shapes", re.IGNORECASE)

#: Left out of the "ui" case: the import dialog is another engineer's part of issue 22
#: (each is its own case below).
_UI_OWNED_ELSEWHERE = ("fdstudio/ui/importing", "fdstudio/ui/import_dialog.py")

#: The packages held to it. Adding one is one line; a pending one carries its mark.
PACKAGES = [
    pytest.param("fdstudio/ui", _UI_OWNED_ELSEWHERE, id="ui"),
    pytest.param("fdstudio/ui/importing", (), id="ui-importing"),
    pytest.param("fdstudio/ui/import_dialog.py", (), id="ui-import-dialog"),
    pytest.param("fdstudio/model", (), id="model"),
]


def _names(node: ast.AST) -> list[str]:
    """Every identifier a condition reads: names, attributes, and what calls call."""
    out = []
    for sub in ast.walk(node):
        if isinstance(sub, ast.Name):
            out.append(sub.id)
        elif isinstance(sub, ast.Attribute):
            out.append(sub.attr)
        elif isinstance(sub, ast.keyword) and sub.arg:
            out.append(sub.arg)
    return out


def _conditions(tree: ast.AST):
    """(line, condition) for every test of the kinds named in the module docstring."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.If, ast.While, ast.IfExp)):
            yield node.lineno, node.test
        elif isinstance(node, ast.Assert):
            yield node.lineno, node.test
        elif isinstance(node, ast.comprehension):
            for cond in node.ifs:
                yield cond.lineno, cond
        elif isinstance(node, ast.BoolOp):
            for value in node.values:
                yield value.lineno, value
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            yield node.lineno, node.operand
        elif isinstance(node, ast.match_case) and node.guard is not None:
            yield node.guard.lineno, node.guard


def kind_branches(source: str, name: str = "<string>") -> list[str]:
    """``"name:line: names"`` for every condition that names the kind of shape."""
    tree = ast.parse(source, name)
    found = set()
    for line, cond in _conditions(tree):
        hits = sorted({n for n in _names(cond) if KIND.search(n)})
        if hits:
            found.add((line, ", ".join(hits)))
    return [f"{name}:{line}: {hits}" for line, hits in sorted(found)]


def _modules(where: str, left_out: tuple[str, ...]) -> list[Path]:
    path = ROOT / where
    files = [path] if path.is_file() else sorted(path.rglob("*.py"))
    skip = [ROOT / s for s in left_out]
    return [f for f in files if not any(f == s or s in f.parents for s in skip)]


@pytest.mark.parametrize(("where", "left_out"), PACKAGES)
def test_no_branch_on_the_kind_of_shape(where, left_out):
    modules = _modules(where, left_out)
    assert modules, f"nothing to check under {where}"
    found = []
    for path in modules:
        found += kind_branches(path.read_text(encoding="utf-8"),
                               str(path.relative_to(ROOT)))
    assert not found, ("a branch on the kind of shape (a single outline is contour 0 of "
                       "1: decide on the contour count, the holes or the range acted on):\n"
                       + "\n".join(found))


@pytest.mark.parametrize("source", [
    "if key.compound:\n    pass",
    "x = a if self.compound() else b",
    "while is_compound(o):\n    break",
    "y = [k for k in keys if k.compound]",
    "ok = ready and kf.two_shapes()",
    "ok = not key.compound",
    "if any(k.compound for k in keys):\n    pass",
    "if f(compound=True):\n    pass",
    "assert g.compound",
])
def test_the_check_finds_a_branch(source):
    assert kind_branches(source)


@pytest.mark.parametrize("source", [
    '"""A compound key is filled."""',
    "# if key.compound:\nx = 1",
    'label = "Compound: B into 8"',
    "if len(key.holes) > 1:\n    pass",
    "path = compound_path(z, offsets)",
    "from fdstudio.core.compound_quality import CompoundQuality",
    'if mode == "compound":\n    pass',
])
def test_the_check_leaves_words_and_code_outside_conditions(source):
    assert not kind_branches(source)
