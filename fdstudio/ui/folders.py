"""Where Save, Save As and Export suggest writing: never into the install.

A bundled example lives in ``resources/examples`` — read-only in a packaged install, the
repository itself in a checkout — so the file dialogs start from, in order:

1. the last folder the user saved or exported into (remembered in QSettings), if it
   still exists and is not inside the install;
2. the folder of the document's own file, if it has one outside the install;
3. the user's documents folder (``QStandardPaths.DocumentsLocation``, else the home
   folder).

:func:`default_save_folder` is what the project files and the export dialog call;
:func:`remember_folder` records a folder after a successful save or export.
"""

from __future__ import annotations

import os
from pathlib import Path

from PySide6.QtCore import QSettings, QStandardPaths

from fdstudio.resources import data_roots

__all__ = ["LAST_FOLDER_KEY", "documents_folder", "install_folders", "is_in_install",
           "default_save_folder", "remember_folder"]

#: The QSettings key of the last folder used for saving or exporting.
LAST_FOLDER_KEY = "files/last_folder"


def _settings(settings: QSettings | None) -> QSettings:
    return settings if settings is not None else QSettings("fdstudio", "FD Studio")


def documents_folder() -> str:
    """The user's documents folder (the home folder when the platform names none)."""
    folder = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.DocumentsLocation)
    return folder or str(Path.home())


def install_folders() -> list[Path]:
    """The folders FD Studio is installed in: its package and every ``resources/``."""
    import fdstudio

    found = [Path(fdstudio.__file__).resolve().parent]
    found += [(root / "resources").resolve() for root in data_roots()]
    return found


def is_in_install(path: str | os.PathLike[str]) -> bool:
    """True when ``path`` is inside FD Studio's own files (examples, icons, package)."""
    if not os.fspath(path):
        return False
    p = Path(os.path.abspath(os.fspath(path)))
    try:
        p = p.resolve()
    except OSError:
        pass
    return any(p == top or top in p.parents for top in install_folders())


def default_save_folder(document_path: str = "", settings: QSettings | None = None) -> str:
    """The folder a Save As or Export dialog should open in (see the module docstring).

    Parameters
    ----------
    document_path : the document's file ("" when untitled).
    settings : where the last folder is remembered (default: the application's).
    """
    last = _settings(settings).value(LAST_FOLDER_KEY, "")
    if isinstance(last, str) and last and Path(last).is_dir() and not is_in_install(last):
        return last
    if document_path and not is_in_install(document_path):
        parent = Path(document_path).parent
        if parent.is_dir():
            return str(parent)
    return documents_folder()


def remember_folder(path: str | os.PathLike[str], settings: QSettings | None = None) -> None:
    """Record the folder of ``path`` (a file just saved or exported) as the last used."""
    folder = Path(os.path.abspath(os.fspath(path))).parent
    if not is_in_install(folder):
        _settings(settings).setValue(LAST_FOLDER_KEY, str(folder))
