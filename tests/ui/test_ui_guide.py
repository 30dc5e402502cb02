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
