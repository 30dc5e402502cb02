"""Where FD Studio's bundled files are: icons, examples, the user guide and the desktop files.

The same call works from an installed wheel (the build copies ``resources/``, ``docs/``
and the desktop files of ``packaging/`` into the package as ``fdstudio/_data/``, see
``setup.py``), from a source checkout or editable install (those folders beside the
package) and from a PyInstaller bundle, where they are unpacked under ``sys._MEIPASS``
(see ``packaging/fdstudio.spec``, which puts them at the same relative places).
``FDSTUDIO_DATA`` names another root holding ``resources/``, ``docs/`` and ``packaging/``,
for installs that keep data elsewhere.

Qt is imported only by :func:`app_icon`, so the path helpers are safe in the CLI.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

__all__ = [
    "APP_ID",
    "ICON_NAME",
    "ICON_SIZES",
    "data_roots",
    "resource_path",
    "docs_path",
    "packaging_path",
    "guide_path",
    "icon_paths",
    "app_icon",
]

#: The reverse-DNS application id: the .desktop file's and the AppStream metainfo's name.
APP_ID = "io.github.fdstudio.FDStudio"
#: Base name of the icon files in resources/icons (``fdstudio.svg``, ``fdstudio-64.png``).
ICON_NAME = "fdstudio"
#: The PNG sizes rendered by resources/icons/make_icons.py.
ICON_SIZES = (16, 32, 48, 64, 128, 256, 512)


def data_roots() -> list[Path]:
    """Folders that may hold ``resources/`` and ``docs/``, most specific first."""
    roots: list[Path] = []
    env = os.environ.get("FDSTUDIO_DATA")
    if env:
        roots.append(Path(env))
    bundle = getattr(sys, "_MEIPASS", None)
    if bundle:
        roots.append(Path(bundle))
    package = Path(__file__).resolve().parent
    if (package / "_data").is_dir():
        roots.append(package / "_data")  # an installed wheel (package data)
    else:
        # a source checkout or editable install; never site-packages of a wheel, where
        # another distribution's top-level docs/ could be taken for ours
        roots.append(package.parent)
    return roots


def _find(top: str, parts: tuple[str, ...]) -> Path:
    candidates = [root.joinpath(top, *parts) for root in data_roots()]
    for path in candidates:
        if path.exists():
            return path
    return candidates[0]


def resource_path(*parts: str) -> Path:
    """The path of ``resources/<parts…>``, e.g. ``resource_path("icons", "fdstudio.svg")``.

    Returns the first existing match among :func:`data_roots`; when none exists, the
    path under the first root (so the caller's "file not found" names a real place).
    """
    return _find("resources", parts)


def docs_path(*parts: str) -> Path:
    """The path of ``docs/<parts…>`` (the guide and its screenshots), like :func:`resource_path`."""
    return _find("docs", parts)


def packaging_path(*parts: str) -> Path:
    """The path of ``packaging/<parts…>`` (the .desktop entry, metainfo and MIME type
    that :mod:`fdstudio.desktop` installs), like :func:`resource_path`."""
    return _find("packaging", parts)


def guide_path() -> Path:
    """The user guide, ``docs/guide.md`` (Help ▸ Guide)."""
    return docs_path("guide.md")


def icon_paths() -> dict[int, Path]:
    """The app icon's PNG for each size in :data:`ICON_SIZES` that exists."""
    found = {}
    for size in ICON_SIZES:
        path = resource_path("icons", f"{ICON_NAME}-{size}.png")
        if path.is_file():
            found[size] = path
    return found


def app_icon(largest: int | None = None):
    """The application and window icon as a ``QIcon`` holding every PNG size (up to
    ``largest`` pixels, if given).

    PNGs rather than the SVG, so no SVG icon-engine plugin is needed at run time. A
    missing icon gives a null ``QIcon`` (Qt then shows its default), never an error.
    Needs a ``QGuiApplication`` (or ``QApplication``) to exist. The launcher sets the
    sizes up to 64 px before the window is first shown and all of them once it is built:
    on X11 every size is sent to the server when the window is shown, 512 px too
    (about 10 ms).
    """
    from PySide6.QtCore import QSize
    from PySide6.QtGui import QIcon

    icon = QIcon()
    for size, path in icon_paths().items():
        if largest is None or size <= largest:
            icon.addFile(str(path), QSize(size, size))
    return icon
