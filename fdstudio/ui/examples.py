"""File ▸ Examples: the bundled example projects (resources/examples/*.fdstudio).

The main window builds the menu with :func:`add_examples_menu` (or reads
:func:`examples` / :func:`example_paths` and builds its own) and opens a chosen file
the way File ▸ Open does; the examples are ordinary projects, remade by
``resources/examples/make_examples.py``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from fdstudio.resources import resource_path

__all__ = ["TITLES", "examples_folder", "example_paths", "examples", "add_examples_menu"]

#: Menu titles, in menu order; files not listed come after, titled by their name.
TITLES = {
    "fig1a": "Fig. 1(a): c(2) = 1",
    "fig1b": "Fig. 1(b): c(2) = e^(jπ/3)",
    "fig1c": "Fig. 1(c): c(5) = 1",
    "fig1d": "Fig. 1(d): c(−13) = 1",
    "fig1e": "Fig. 1(e): c(2), c(3), c(−4), c(5), c(11)",
    "fig2-hfs": "Fig. 2: HFS, N = 64, Q = 19, increasing linear law",
    "fig3-casting": "Fig. 3: casting, Q1 = Q3 = 8, Q2 = 3, ν = 6",
    "fig4-hfs": "Fig. 4: HFS on the shapes of Fig. 3",
    "letters-C-to-S": "Letters: C into S (font glyphs)",
    "fish-to-cat": "Fish icon (SVG) into a cat silhouette (PNG)",
    "cycle-circle-star-heart": "Keys: circle → star → heart → circle (a loop, three modes)",
    "letters-S-U-N": "Keys: the letters S → U → N",
    "compound-B-to-8": "Compound: B into 8 (two holes each)",
    "compound-ring-to-disc": "Compound: a ring into a disc (the hole vanishes)",
    "compound-Hi-to-Oh": "Compound: Hi into Oh (contours appear and pair)",
    "compound-two-blobs-to-one": "Compound: two blobs into one",
    "compound-pins-untwist": "Compound: pins keep an arrow's quarter turn whole",
}

_SEPARATE_AFTER = ("fig1e", "fig4-hfs", "fish-to-cat", "letters-S-U-N")


def examples_folder() -> Path:
    """resources/examples (source checkout or bundle; see :mod:`fdstudio.resources`)."""
    return resource_path("examples")


def example_paths() -> list[Path]:
    """Every bundled example project, in menu order."""
    folder = examples_folder()
    if not folder.is_dir():
        return []
    found = {p.stem: p for p in folder.glob("*.fdstudio") if p.is_file()}
    ordered = [found.pop(stem) for stem in TITLES if stem in found]
    return ordered + [found[s] for s in sorted(found)]


def examples() -> list[tuple[str, Path]]:
    """(menu title, path) for every example, in menu order."""
    return [(TITLES.get(p.stem, p.stem.replace("-", " ")), p) for p in example_paths()]


def add_examples_menu(menu, open_path: Callable[[str], object]) -> list:
    """Fill ``menu`` (a QMenu) with one action per example calling ``open_path(path)``.

    Returns the actions (an empty menu gets one disabled "No examples found").
    """
    from PySide6.QtGui import QAction

    actions = []
    entries = examples()
    if not entries:
        action = QAction("No examples found", menu)
        action.setEnabled(False)
        menu.addAction(action)
        return [action]
    for title, path in entries:
        action = QAction(title, menu)
        action.setToolTip(str(path))
        # said in the status bar while the item is under the pointer
        action.setStatusTip(f"Open the example {path.name} as a copy: Save asks where to put "
                            "your version, the example itself stays as it is")
        action.triggered.connect(lambda _checked=False, p=str(path): open_path(p))
        menu.addAction(action)
        actions.append(action)
        if path.stem in _SEPARATE_AFTER:
            menu.addSeparator()
    return actions
