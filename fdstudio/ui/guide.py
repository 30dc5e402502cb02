"""Help ▸ Guide: the user guide (docs/guide.md) rendered in a window of its own."""

from __future__ import annotations

from PySide6.QtCore import QUrl
from PySide6.QtWidgets import QDialog, QTextBrowser, QVBoxLayout, QWidget

from fdstudio.resources import guide_path

__all__ = ["GuideWindow"]


class GuideWindow(QDialog):
    """A non-modal window showing the guide, with its screenshots and working links."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle("FD Studio Guide")
        self.resize(900, 800)
        self.browser = QTextBrowser(self)
        self.browser.setOpenExternalLinks(True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.browser)
        path = guide_path()
        if path.is_file():
            # relative image paths (screenshots/…) resolve against the guide's folder
            self.browser.setSearchPaths([str(path.parent)])
            self.browser.document().setBaseUrl(QUrl.fromLocalFile(str(path.parent) + "/"))
            self.browser.setMarkdown(path.read_text(encoding="utf-8"))
        else:
            self.browser.setPlainText(f"The guide was not found at {path}.")
