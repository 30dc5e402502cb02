"""Help ▸ Guide: the user guide (docs/guide.md) rendered in a window of its own.

The Markdown source writes formulas in a plain TeX-like notation (``Σ_{i=0}^{N−1}``,
``e^{−2πi·ik/N}``) that reads well in a text editor; the window shows them in Unicode
(:func:`readable_formulas`: ``Σ (i = 0 … N−1)``, ``e^(−2πi·ik/N)``, ``Q₁``), and scales
every figure down to the width of the window so nothing needs scrolling sideways.

The guide links to the maths reference beside it (docs/math.md): a link to another
Markdown file of the docs opens it in the same window, its formulas made readable the
same way, and Alt+← goes back to the guide.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import cast

from PySide6.QtCore import QEvent, QObject, QSize, QTimer, QUrl
from PySide6.QtGui import (
    QImageReader,
    QTextCursor,
    QTextDocument,
    QTextFormat,
    QTextImageFormat,
)
from PySide6.QtWidgets import QApplication, QDialog, QTextBrowser, QVBoxLayout, QWidget

from fdstudio.resources import guide_path

__all__ = ["GuideWindow", "readable_formulas"]

_SUPER = str.maketrans("0123456789+−-=()ni", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁻⁼⁽⁾ⁿⁱ")
_SUB = str.maketrans("0123456789+−-=()aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉₊₋₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ")
_SUPER_OK = set("0123456789+−-=()ni")
_SUB_OK = set("0123456789+−-=()aehijklmnoprstuvx")


def _script(body: str, ok: set[str], table: dict[int, int], mark: str) -> str:
    if body and set(body) <= ok:
        return body.translate(table)
    return f"{mark}({body})"


def readable_formulas(text: str) -> str:
    """The guide's TeX-like notation in Unicode.

    ``Σ_{a}^{b}`` → ``Σ (a … b)`` (a range) and ``Σ_{a}`` → ``Σ (a)``; ``x^{…}`` and
    ``x_{…}`` become superscript or subscript characters where Unicode has all of them
    (``2^{10}`` → ``2¹⁰``, ``Q_{1}`` → ``Q₁``), else ``x^(…)`` and ``x_(…)``.

    Parameters
    ----------
    text : Markdown of the guide.

    Returns
    -------
    str : the same text with no ``^{`` or ``_{`` left.
    """
    def sum_range(m: re.Match[str]) -> str:
        lo, hi = m.group(1), m.group(2)
        if "=" in lo:
            var, start = lo.split("=", 1)
            return f"Σ ({var.strip()} = {start.strip()} … {hi})"
        return f"Σ ({lo} … {hi})"

    text = re.sub(r"Σ_\{([^{}]*)\}\^\{([^{}]*)\}", sum_range, text)
    text = re.sub(r"Σ_\{([^{}]*)\}", lambda m: f"Σ ({m.group(1)})", text)
    text = re.sub(r"\^\{([^{}]*)\}", lambda m: _script(m.group(1), _SUPER_OK, _SUPER, "^"),
                  text)
    return re.sub(r"_\{([^{}]*)\}", lambda m: _script(m.group(1), _SUB_OK, _SUB, "_"), text)


class _DocsBrowser(QTextBrowser):
    """A text browser that shows every Markdown file it opens through
    :func:`readable_formulas`, so a followed link reads like the guide."""

    # Qt's virtual, called for every resource
    def loadResource(self, kind, name: QUrl):  # type: ignore[override]  # Qt passes a QUrl; stubs: QUrl | str
        markdown = QTextDocument.ResourceType.MarkdownResource.value
        if getattr(kind, "value", kind) == markdown and name.isLocalFile() \
                and name.path().endswith(".md"):
            try:
                with open(name.toLocalFile(), encoding="utf-8") as f:
                    return readable_formulas(f.read())
            except OSError:
                pass  # Qt's own loader then says what it can
        return super().loadResource(kind, name)


class GuideWindow(QDialog):
    """A non-modal window showing the guide, with its screenshots and working links."""

    #: pixels left beside a figure (the browser's margins and scroll bar)
    MARGIN = 40

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle("FD Studio Guide")
        self.resize(self.opening_size())
        self.browser = _DocsBrowser(self)
        self.browser.setOpenExternalLinks(True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.browser)
        self._natural: dict[str, int] = {}
        path = guide_path()
        if path.is_file():
            # relative image paths (screenshots/…) and links (math.md) resolve against the
            # guide's folder; opened as a source, so a followed link can come back
            self.browser.setSearchPaths([str(path.parent)])
            self.browser.setSource(QUrl.fromLocalFile(str(path)))
            self._folder: Path | None = path.parent
        else:
            self.browser.setPlainText(f"The guide was not found at {path}.")
            self._folder = None
        # the figures follow the viewport's own width: the dialog's resize comes before its
        # layout has sized the browser (on first show every figure was drawn 120 px wide)
        self._refit = QTimer(self)
        self._refit.setSingleShot(True)
        self._refit.setInterval(0)  # after the resize, not inside it
        self._refit.timeout.connect(self.fit_images)
        self.browser.viewport().installEventFilter(self)
        self.fit_images()

    #: the guide's size on a large screen
    DEFAULT_SIZE = QSize(900, 800)

    def opening_size(self) -> QSize:
        """900 × 800, or less so that it fits the screen's free area (a 1024 × 700 laptop)."""
        parent = self.parent()  # a QWidget when set: __init__ takes a QWidget | None
        screen = (self.screen() if parent is None else cast(QWidget, parent).screen()) \
            or QApplication.primaryScreen()
        if screen is None:
            return self.DEFAULT_SIZE
        free = screen.availableGeometry().size()
        return self.DEFAULT_SIZE.boundedTo(QSize(max(free.width() - 40, 400),
                                                 max(free.height() - 40, 300)))

    def eventFilter(self, obj: QObject, event: QEvent) -> bool:
        if event.type() == QEvent.Type.Resize and obj is self.browser.viewport():
            self._refit.start()
        return False

    def _natural_width(self, name: str) -> int:
        if name not in self._natural:
            size = QImageReader(str(self._folder / name)).size() if self._folder else None
            self._natural[name] = size.width() if size is not None and size.isValid() else 0
        return self._natural[name]

    def image_widths(self) -> dict[str, float]:
        """The width each figure is drawn at (its name → pixels)."""
        out: dict[str, float] = {}
        block = self.browser.document().begin()
        while block.isValid():
            it = block.begin()
            while not it.atEnd():
                fmt = it.fragment().charFormat()
                if fmt.isImageFormat():
                    img = fmt.toImageFormat()
                    out[img.name()] = img.width() or float(self._natural_width(img.name()))
                it += 1
            block = block.next()
        return out

    def fit_images(self) -> None:
        """Draw every figure at its own width, or the window's when that is narrower."""
        if self._folder is None:
            return
        for _ in range(3):  # a scroll bar that comes or goes with the new sizes: once more
            room = self.browser.viewport().width()
            self._fit_to(max(room - self.MARGIN, 120))
            if self.browser.viewport().width() == room:
                break

    def _fit_to(self, room: int) -> None:
        doc = self.browser.document()
        block = doc.begin()
        while block.isValid():
            it = block.begin()
            while not it.atEnd():
                frag = it.fragment()
                fmt = frag.charFormat()
                if fmt.isImageFormat():
                    img = QTextImageFormat(fmt.toImageFormat())
                    natural = self._natural_width(img.name())
                    want = float(min(natural, room)) if natural else 0.0
                    if natural and abs(img.width() - want) > 0.5:
                        img.setWidth(want)
                        img.clearProperty(QTextFormat.Property.ImageHeight)  # keep aspect
                        cursor = QTextCursor(doc)
                        cursor.setPosition(frag.position())
                        cursor.setPosition(frag.position() + frag.length(),
                                           QTextCursor.MoveMode.KeepAnchor)
                        cursor.setCharFormat(img)
                it += 1
            block = block.next()

