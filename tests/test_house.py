"""The house rules of ``fdstudio/ui`` (issue 22, item 5; STYLE.md "Naming, size, comments").

- No module is over :data:`MAX_LINES` lines: one concept per module, split past ~500 (and
  no module of the whole package either: core, io, model, cli).
- No import cycle among the ``fdstudio.ui`` modules, nor among the ``fdstudio.io`` ones.
  Every import counts, as grimp reads them: at module level, inside functions (a lazy
  import that closes a circle is still one) and under ``TYPE_CHECKING``. A module that
  needs something of the one importing it takes a callback or a protocol, or the shared
  piece moves down into a module of its own.
"""

from __future__ import annotations

from pathlib import Path

import grimp
import pytest

import fdstudio

UI = Path(fdstudio.__file__).resolve().parent / "ui"
MAX_LINES = 600


def _module_name(path: Path) -> str:
    parts = path.relative_to(UI.parent.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def cycles(imports: dict[str, set[str]]) -> list[list[str]]:
    """The import cycles of a graph (module: the modules it imports): each strongly
    connected component of more than one module, or a module importing itself, sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(imports.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1 or v in imports.get(v, ()):
                found.append(sorted(component))

    for v in sorted(imports):
        if v not in index:
            visit(v)
    return sorted(found)


def test_cycles_finds_circles_direct_and_through_a_third_module():
    assert cycles({"a": {"b"}, "b": {"a"}, "c": {"a"}}) == [["a", "b"]]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": set()}) == [["a", "b", "c"]]
    assert cycles({"a": {"a"}}) == [["a"]]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []


def test_no_ui_module_is_over_600_lines():
    sizes = {str(p.relative_to(UI.parent.parent)): len(p.read_text(encoding="utf-8").splitlines())
             for p in sorted(UI.rglob("*.py"))}
    assert len(sizes) > 20  # the package was found
    too_long = {p: n for p, n in sizes.items() if n > MAX_LINES}
    assert not too_long, f"over {MAX_LINES} lines (split them by concept): {too_long}"


def test_no_fdstudio_module_is_over_600_lines():
    package = UI.parent
    sizes = {str(p.relative_to(package.parent)): len(p.read_text(encoding="utf-8").splitlines())
             for p in sorted(package.rglob("*.py"))}
    assert len(sizes) > 100  # the package was found
    too_long = {p: n for p, n in sizes.items() if n > MAX_LINES}
    assert not too_long, f"over {MAX_LINES} lines (split them by concept): {too_long}"


@pytest.mark.parametrize("package", ["ui", "io", "core", "model", "cli"])
def test_the_modules_of_a_package_import_one_another_without_a_cycle(package):
    """Every layer (between layers, .importlinter keeps imports going down). io's readers
    once formed one knot through two loader registries and the package's own
    ``__init__`` (points ↔ importers ↔ svg/raster/glyph ↔ outline ↔ shapes); the package
    module itself counts, so no io module imports ``fdstudio.io``."""
    graph = grimp.build_graph("fdstudio", cache_dir=None)
    root = f"fdstudio.{package}"
    inside = {m for m in graph.modules if m == root or m.startswith(root + ".")}
    # the graph is of this checkout's files, every one of them
    assert inside == {_module_name(p) for p in (UI.parent / package).rglob("*.py")}
    imports = {m: graph.find_modules_directly_imported_by(m) & inside for m in inside}
    found = cycles(imports)
    lines = []
    for component in found:
        for a in component:
            for b in sorted(imports[a] & set(component)):
                for d in graph.get_import_details(importer=a, imported=b):
                    lines.append(f"  {a}:{d['line_number']}: {d['line_contents']}")
    assert not found, f"import cycles among the {package} modules:\n" + "\n".join(lines)
