"""Help ▸ Guide opens the real guide, with its headings and images resolved."""

from __future__ import annotations

from fdstudio.resources import guide_path
from fdstudio.ui.guide import GuideWindow


def test_guide_window_shows_the_guide(qtbot):
    w = GuideWindow()
    qtbot.addWidget(w)
    text = w.browser.toPlainText()
    first_heading = next(
        line.lstrip("# ").strip()
        for line in guide_path().read_text(encoding="utf-8").splitlines()
        if line.startswith("# ")
    )
    assert first_heading in text
    assert "HFS" in text or "high-frequency substitution" in text.lower()
    assert len(text) > 5000


def test_help_menu_has_guide(qtbot):
    from fdstudio.ui.main_window import MainWindow

    win = MainWindow()
    qtbot.addWidget(win)
    help_menu = next(a.menu() for a in win.menuBar().actions() if "Help" in a.text())
    titles = [a.text().replace("&", "") for a in help_menu.actions()]
    assert "Guide" in titles
    guide = next(a for a in help_menu.actions() if a.text().replace("&", "") == "Guide")
    guide.trigger()
    assert win._guide.isVisible()
    assert len(win._guide.browser.toPlainText()) > 5000


# -- readable in the window ---------------------------------------------------------------
def test_formulas_are_unicode_in_the_window(qtbot):
    from fdstudio.ui.guide import readable_formulas

    assert (readable_formulas("c(k) = (1/N) · Σ_{i=0}^{N−1} z[i]")
            == "c(k) = (1/N) · Σ (i = 0 … N−1) z[i]")
    assert readable_formulas("e^{−2πi·ik/N}") == "e^(−2πi·ik/N)"
    assert readable_formulas("2^{10}, Q_{1}, Σ_{k≠0}") == "2¹⁰, Q₁, Σ (k≠0)"
    w = GuideWindow()
    qtbot.addWidget(w)
    text = w.browser.toPlainText()
    assert "^{" not in text and "_{" not in text and "Σ (i = 0 … N−1)" in text


def test_figures_fit_the_window_width(qtbot):
    w = GuideWindow()
    qtbot.addWidget(w)
    w.resize(700, 600)
    w.show()
    qtbot.waitExposed(w)
    widths = w.image_widths()
    assert len(widths) >= 5
    room = w.browser.viewport().width()
    assert max(widths.values()) <= room
    assert w.browser.horizontalScrollBar().maximum() == 0  # no sideways scrolling
    w.resize(1400, 900)
    qtbot.wait(10)
    wider = w.image_widths()
    assert max(wider.values()) > max(widths.values())  # they grow back to their own size


def test_the_doctests_are_in_an_appendix():
    text = guide_path().read_text(encoding="utf-8")
    appendix = text.index("## Appendix")
    api = text.index("## 17. The Python API")
    before = text[:api]
    assert "\n>>> " not in before  # a reader without Python goes straight through §1–16
    assert text.count(">>>", appendix) > 50


_NOT_CONTROLS = {
    # words the guide puts in bold for emphasis, not names of controls
    "Curve editor", "Spectrum", "Timeline", "from 0", "pushes", "pulls", "minima", "k ≥ 2",
    "k ≤ −1", "k − 1", "1 − k", "|k − 1|", "Where the points are.", "How θ rotates them.",
    "Loops.", "Several frequencies add up.", "Position.", "Q steps", "progress law",
    "r = δ(Q)/δ(1)", "highest first", "partial", "The order", "The budget", "A common N",
    "Direction", "Start vertex", "unwrapped phase", "ν ≥ 1", "semicircle whose diameter is "
    "[c_0(k), c_Q(k)]", "Set c(1) = 4.", "(a) c(2) = 1.", "(b) θ(2) = 60°.", "(c) c(5) = 1.",
    "(d) c(−13) = 1.", "(e) five frequencies.", "c(1) = 4", "every q and every law",
    "every intermediate shape lies on the sphere whose diameter joins the two shapes in "
    "descriptor space",
    # the law and option names as the API spells them (the combos say "ease in-out" …)
    "uniform", "linear", "ease", "ease-in", "ease-out", "curve", "alpha", "order",
}


def _window_names(win) -> tuple[set[str], dict[tuple[str, ...], object]]:
    from PySide6.QtGui import QAction
    from PySide6.QtWidgets import QComboBox, QTabWidget, QWidget

    names: set[str] = set()
    for a in win.findChildren(QAction):
        names.add(a.text().replace("&", ""))
    for w in win.findChildren(QWidget):
        t = getattr(w, "text", None)
        if callable(t):
            try:
                names.add(str(t()).replace("&", ""))
            except TypeError:
                pass
    for tabs in win.findChildren(QTabWidget):
        names.update(tabs.tabText(i).replace("&", "") for i in range(tabs.count()))
    for box in win.findChildren(QComboBox):
        names.update(box.itemText(i) for i in range(box.count()))
    return {n.strip() for n in names if n.strip()}, {}


def _menu_entry(win, path: list[str]) -> bool:
    """Whether ``File ▸ Examples ▸ Fig. 2`` leads somewhere (a step may be the start of an
    entry's text: "Fig. 2" names "Fig. 2: HFS, N = 64, …")."""
    actions = win.menuBar().actions()
    for i, step in enumerate(path):
        step = step.strip().rstrip(".")
        found = None
        for a in actions:
            text = a.text().replace("&", "")
            if text == step or text.startswith(step):
                found = a
                break
        if found is None:
            return False
        if i < len(path) - 1:
            if found.menu() is None:
                return False
            found.menu().aboutToShow.emit()
            actions = found.menu().actions()
    return True


def test_every_control_the_guide_names_exists_with_that_name(qtbot):
    import re

    from fdstudio.ui.main_window import MainWindow
    from fdstudio.ui.pairing import open_pairing_window

    win = MainWindow()
    qtbot.addWidget(win)
    open_pairing_window(win, win.document)  # its tools and buttons are named in §19
    names, _ = _window_names(win)
    text = guide_path().read_text(encoding="utf-8")
    text = text[:text.index("## Appendix")]
    text = re.sub(r"`[^`]*`", "", text)  # code is not bold text (`**options`)
    missing = []
    for term in re.findall(r"\*\*([^*]+)\*\*", text.replace("\n   ", " ").replace("\n", " ")):
        term = " ".join(term.split())
        if term.startswith("Fig. "):  # "… **Fig. 1(e)**": an entry of File ▸ Examples
            term = f"File ▸ Examples ▸ {term}"
        if "▸" in term:
            if not _menu_entry(win, term.split("▸")):
                missing.append(term)
        elif term not in names and term not in _NOT_CONTROLS and term != "▶":
            missing.append(term)
    assert missing == [], "; ".join(missing)
    assert "Play" in names  # the guide's ▶ is the Play button


# -- the maths reference beside it -----------------------------------------------------------
def test_the_guide_links_the_maths_reference_and_comes_back(qtbot):
    """The guide's link to docs/math.md opens it in the same window, formulas readable, and
    back goes to the guide."""
    from PySide6.QtCore import QUrl

    assert "(math.md)" in guide_path().read_text(encoding="utf-8")  # the link
    w = GuideWindow()
    qtbot.addWidget(w)
    guide = w.browser.toPlainText()
    w.browser.setSource(QUrl("math.md"))  # what a click on the link does
    text = w.browser.toPlainText()
    assert w.browser.source().fileName() == "math.md"
    assert "1. Curves" in text and "14. Compound shapes" in text
    assert "^{" not in text and "_{" not in text
    assert w.browser.isBackwardAvailable()
    w.browser.backward()
    assert w.browser.source().fileName() == "guide.md"
    assert w.browser.toPlainText() == guide
