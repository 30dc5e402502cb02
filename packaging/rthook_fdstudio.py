"""PyInstaller runtime hook: runs in the frozen app before any of its imports."""

import os

# pyqtgraph picks a Qt binding by trying several; in the bundle only PySide6 is there.
os.environ.setdefault("PYQTGRAPH_QT_LIB", "PySide6")
