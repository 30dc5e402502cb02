# -*- mode: python -*-
"""PyInstaller spec for FD Studio: a one-folder build in dist/fdstudio/.

Build with ``make package`` (or ``bash packaging/build.sh``); never by hand-editing
dist/. Two executables share the folder and its libraries, as the wheel's two entry
points do: ``dist/fdstudio/fdstudio`` serves both faces of the app — with no argument it
opens the window, ``fdstudio export …`` runs headless (console=True, so the CLI can print
and be piped) — and ``dist/fdstudio/fdstudio-gui`` is the window alone with no console
(console=False: no terminal window on Windows), the wheel's ``fdstudio-gui``
gui-scripts entry point (``fdstudio.launch:main``). On macOS an ``FD Studio.app`` bundle
is made too, declaring the ``.fdstudio`` document type (the Finder then sends opened
files as ``QFileOpenEvent``, see ``fdstudio/ui/file_open.py``).

Data files land at the same relative places as in the source tree (resources/…,
docs/…), which is what ``fdstudio.resources.resource_path`` looks for under
``sys._MEIPASS``.
"""

import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_submodules

ROOT = Path(SPECPATH).resolve().parent  # noqa: F821 (SPECPATH is given by PyInstaller)


def tree(folder, patterns):
    """(source, destination-folder) pairs for files under ROOT/folder matching patterns."""
    pairs = []
    for pattern in patterns:
        for path in sorted((ROOT / folder).rglob(pattern)):
            if path.is_file() and "__pycache__" not in path.parts:
                pairs.append((str(path), str(path.parent.relative_to(ROOT))))
    return pairs


datas = (
    tree("resources/icons", ["*.png", "*.svg"])
    + tree("resources/examples", ["*"])
    + tree("docs", ["guide.md", "math.md"])
    + tree("docs/screenshots", ["*.png"])
    + tree("packaging", ["*.desktop", "*.metainfo.xml", "*.mime.xml"])
)

# The main window finds its panes by importlib (a missing pane is a placeholder), and the
# CLI loads its readers and writers lazily, so PyInstaller cannot see those imports: take
# the whole package.
hiddenimports = collect_submodules("fdstudio")

# Only PySide6 is used; keep other bindings and dev-only tools out of the bundle.
excludes = [
    "PyQt5", "PyQt6", "PySide2", "tkinter", "IPython", "jupyter_client",
    "matplotlib", "pyefd", "pytest", "hypothesis", "pytest_qt", "ruff",
]



def analysis(entry):
    return Analysis(  # noqa: F821
        [str(ROOT / "packaging" / entry)],
        pathex=[str(ROOT)],
        binaries=[],
        datas=datas,
        hiddenimports=hiddenimports,
        hookspath=[],
        hooksconfig={},
        runtime_hooks=[str(ROOT / "packaging" / "rthook_fdstudio.py")],
        excludes=excludes,
        noarchive=False,
        optimize=0,
    )


a = analysis("fdstudio_entry.py")  # the console program: CLI, and the window with no args
g = analysis("fdstudio_gui_entry.py")  # the windowed program (fdstudio.launch:main)
pyz = PYZ(a.pure)  # noqa: F821
gui_pyz = PYZ(g.pure)  # noqa: F821

icon = None
if sys.platform == "win32":
    icon = str(ROOT / "resources" / "icons" / "fdstudio-256.png")  # converted with Pillow
elif sys.platform == "darwin":
    icon = str(ROOT / "resources" / "icons" / "fdstudio-512.png")

exe = EXE(  # noqa: F821
    pyz,
    a.scripts,
    [],
    exclude_binaries=True,
    name="fdstudio",
    debug=False,
    bootloader_ignore_signals=False,
    strip=False,
    upx=False,
    console=True,
    icon=icon,
)
gui_exe = EXE(  # noqa: F821
    gui_pyz,
    g.scripts,
    [],
    exclude_binaries=True,
    name="fdstudio-gui",
    debug=False,
    bootloader_ignore_signals=False,
    strip=False,
    upx=False,
    console=False,
    icon=icon,
)
coll = COLLECT(  # noqa: F821
    exe,
    a.binaries,
    a.datas,
    gui_exe,
    g.binaries,
    g.datas,
    strip=False,
    upx=False,
    name="fdstudio",
)

if sys.platform == "darwin":
    app = BUNDLE(  # noqa: F821
        coll,
        name="FD Studio.app",
        icon=icon,
        bundle_identifier="io.github.fdstudio.FDStudio",
        info_plist={
            "CFBundleDocumentTypes": [{
                "CFBundleTypeName": "FD Studio project",
                "CFBundleTypeRole": "Editor",
                "LSHandlerRank": "Owner",
                "LSItemContentTypes": ["io.github.fdstudio.project"],
                "CFBundleTypeExtensions": ["fdstudio"],
            }],
            "UTExportedTypeDeclarations": [{
                "UTTypeIdentifier": "io.github.fdstudio.project",
                "UTTypeDescription": "FD Studio project",
                "UTTypeConformsTo": ["public.json"],
                "UTTypeTagSpecification": {"public.filename-extension": ["fdstudio"]},
            }],
            "NSHighResolutionCapable": True,
        },
    )
