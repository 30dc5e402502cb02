"""Desktop integration on Linux and other freedesktop systems, from any install.

``fdstudio install-desktop`` writes, for one user (under ``$XDG_DATA_HOME``, else
``~/.local/share``) or under ``PREFIX/share``:

- the menu entry ``applications/<APP_ID>.desktop``, whose ``Exec=`` is the absolute path
  of the installed ``fdstudio-gui`` (the one beside the running Python, as in a venv, a
  pipx venv or the PyInstaller folder; else the one on ``PATH``);
- the AppStream metainfo ``metainfo/<APP_ID>.metainfo.xml``;
- the MIME type of ``.fdstudio`` projects, ``mime/packages/<APP_ID>.xml``;
- the icon in the hicolor theme: ``scalable`` (SVG) and every PNG size of
  :data:`fdstudio.resources.ICON_SIZES`, named by the app id;

then refreshes the caches with ``update-desktop-database``, ``update-mime-database`` and
``gtk-update-icon-cache`` where they are installed (silently skipped where they are
not). ``fdstudio uninstall-desktop`` removes the same files, read from the same table
(:data:`TARGETS`), and refreshes the caches again; folders are left in place.

The sources are the files of ``packaging/`` and ``resources/icons/``, found through
:mod:`fdstudio.resources`: in a checkout, in the wheel's package data
(``fdstudio/_data/``, see ``setup.py``) or in the PyInstaller bundle. Every file is
written with :func:`fdstudio.io.atomic.atomic_write` (never half-written); one that
already holds the same bytes is left untouched, so installing twice changes nothing.
No Qt is imported.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

from fdstudio.io.atomic import atomic_write
from fdstudio.resources import APP_ID, ICON_NAME, ICON_SIZES, packaging_path, resource_path

__all__ = [
    "DesktopError",
    "Report",
    "TARGETS",
    "GUI_PROGRAM",
    "data_dir",
    "gui_program",
    "desktop_entry",
    "install",
    "uninstall",
]

#: The program a menu entry starts: the window, with no console (the wheel's gui-script).
GUI_PROGRAM = "fdstudio-gui"

#: ``sys.platform`` prefixes of the systems that follow the freedesktop specifications.
_FREEDESKTOP = ("linux", "freebsd", "openbsd", "netbsd", "dragonfly")

#: Every file installed: (its place under the data folder, where its source is — the
#: data folder and the path inside it, for :mod:`fdstudio.resources`). Uninstalling
#: removes exactly these.
TARGETS: tuple[tuple[str, tuple[str, ...]], ...] = (
    (f"applications/{APP_ID}.desktop", ("packaging", f"{APP_ID}.desktop")),
    (f"metainfo/{APP_ID}.metainfo.xml", ("packaging", f"{APP_ID}.metainfo.xml")),
    (f"mime/packages/{APP_ID}.xml", ("packaging", f"{APP_ID}.mime.xml")),
    (f"icons/hicolor/scalable/apps/{APP_ID}.svg", ("resources", "icons", f"{ICON_NAME}.svg")),
    *((f"icons/hicolor/{s}x{s}/apps/{APP_ID}.png", ("resources", "icons", f"{ICON_NAME}-{s}.png"))
      for s in ICON_SIZES),
)

#: The cache refreshers: (program, its arguments before the folder, the folder it updates).
_TOOLS = (
    ("update-desktop-database", ("-q",), "applications"),
    ("update-mime-database", (), "mime"),
    ("gtk-update-icon-cache", ("-q", "-t"), "icons/hicolor"),
)

# Exec= arguments holding one of these must be quoted (Desktop Entry Specification 1.5,
# "The Exec key"); inside the quotes ", `, $ and \ take a backslash.
_RESERVED = frozenset(" \t\n\"'\\><~|&;$*?#()`")


class DesktopError(Exception):
    """Desktop integration cannot be done: the message is one line for the user."""


@dataclass
class Report:
    """What :func:`install` or :func:`uninstall` did."""

    data_dir: Path
    program: Path | None = None
    written: list[Path] = field(default_factory=list)
    unchanged: list[Path] = field(default_factory=list)
    removed: list[Path] = field(default_factory=list)
    #: the cache refreshers that ran
    refreshed: list[str] = field(default_factory=list)
    #: one line for each refresher that failed (the files are in place all the same)
    warnings: list[str] = field(default_factory=list)


def _check_platform() -> None:
    if not sys.platform.startswith(_FREEDESKTOP):
        raise DesktopError(
            f"desktop integration is a freedesktop menu entry (Linux, BSD), which "
            f"{sys.platform} does not use; start the window with {GUI_PROGRAM} "
            f"[FILE.fdstudio]")


def data_dir(prefix: str | os.PathLike[str] | None = None) -> Path:
    """The folder the files go under (the XDG "data home" or ``PREFIX/share``).

    Parameters
    ----------
    prefix : a prefix such as ``/usr/local`` or a staging folder: ``PREFIX/share``. When
        None, ``$XDG_DATA_HOME`` if it is an absolute path (the XDG Base Directory
        Specification ignores a relative one), else ``~/.local/share``.
    """
    if prefix is not None:
        return Path(os.path.abspath(os.fspath(prefix))) / "share"
    env = os.environ.get("XDG_DATA_HOME", "")
    if env and os.path.isabs(env):
        return Path(env)
    try:
        return Path.home() / ".local" / "share"
    except (RuntimeError, KeyError):
        raise DesktopError("cannot tell the home folder (HOME is not set); give "
                           "--prefix DIR or set XDG_DATA_HOME") from None


def gui_program(given: str | None = None) -> Path:
    """The absolute path of the program the menu entry starts.

    Parameters
    ----------
    given : a program name or path (``--exec``); None for the installed
        ``fdstudio-gui``: the one beside ``sys.executable`` (a venv's or pipx's
        ``bin/``, the PyInstaller folder), else the one on ``PATH``.

    Raises
    ------
    DesktopError
        No such executable program.
    """
    if given is not None:
        found = shutil.which(given)
        if found is None:
            raise DesktopError(f"--exec {given!r}: no executable program of that name or path")
    else:
        beside = Path(sys.executable).parent / GUI_PROGRAM if sys.executable else None
        if beside is not None and beside.is_file() and os.access(beside, os.X_OK):
            found = str(beside)
        else:
            found = shutil.which(GUI_PROGRAM)
        if found is None:
            raise DesktopError(
                f"cannot find the {GUI_PROGRAM} program beside {sys.executable or 'Python'} "
                f"nor on PATH; name the program to start with --exec PATH")
    path = os.path.abspath(found)
    if any(ord(c) < 32 for c in path):
        raise DesktopError(f"the program path {path!r} holds a control character, which a "
                           f"menu entry cannot hold")
    return Path(path)


def _exec_arg(path: str) -> str:
    """``path`` as the first word of an Exec= value, escaped for the .desktop file."""
    arg = path
    if any(c in _RESERVED for c in path):
        arg = '"' + re.sub(r'(["`$\\])', r"\\\1", path) + '"'
    # a literal % is %%, and the value is a string, whose backslashes are doubled
    return arg.replace("%", "%%").replace("\\", "\\\\")


def desktop_entry(template: str, program: str | os.PathLike[str]) -> str:
    """The .desktop entry ``template`` with ``Exec=`` and ``TryExec=`` starting ``program``.

    The arguments of the template's ``Exec=`` (``%f``, the file opened) are kept, and
    ``StartupWMClass=`` becomes the program's file name, so that a dock on X11 matches
    the window to the entry (Qt names the window's ``WM_CLASS`` instance after it).

    Raises
    ------
    DesktopError
        The template has no ``Exec=`` line.
    """
    program = os.fspath(program)
    lines = template.splitlines()
    found = False
    for i, line in enumerate(lines):
        if line.startswith("Exec="):
            args = line[len("Exec="):].split(" ", 1)[1:]
            lines[i] = " ".join(["Exec=" + _exec_arg(program), *args])
            found = True
        elif line.startswith("TryExec="):
            lines[i] = "TryExec=" + program.replace("\\", "\\\\")
        elif line.startswith("StartupWMClass="):
            # Qt on X11 names the window's WM_CLASS instance after argv[0]'s file name
            lines[i] = "StartupWMClass=" + os.path.basename(program).replace("\\", "\\\\")
    if not found:
        raise DesktopError("the bundled .desktop template has no Exec= line (a broken install?)")
    return "\n".join(lines) + "\n"


def _source(where: tuple[str, ...]) -> bytes:
    top, *parts = where
    path = packaging_path(*parts) if top == "packaging" else resource_path(*parts)
    try:
        return path.read_bytes()
    except OSError as exc:
        raise DesktopError(f"cannot read the bundled file {path}: {exc.strerror or exc} "
                           f"(a broken install? reinstall fdstudio)") from None


def _refresh(share: Path, report: Report) -> None:
    for tool, args, sub in _TOOLS:
        exe = shutil.which(tool)
        folder = share / sub
        if exe is None or not folder.is_dir():
            continue
        try:
            proc = subprocess.run([exe, *args, str(folder)], stdin=subprocess.DEVNULL,
                                  capture_output=True, text=True, errors="replace",
                                  timeout=120)
        except (OSError, subprocess.TimeoutExpired) as exc:
            report.warnings.append(f"{tool} {folder} did not run: {exc}")
            continue
        if proc.returncode != 0:
            last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
            report.warnings.append(f"{tool} {folder} failed with exit status "
                                   f"{proc.returncode}: {last}")
        else:
            report.refreshed.append(tool)


def install(prefix: str | os.PathLike[str] | None = None, program: str | None = None,
            ) -> Report:
    """Install the menu entry, metainfo, MIME type and icons; refresh the caches.

    Parameters
    ----------
    prefix : see :func:`data_dir`.
    program : see :func:`gui_program` (None: the installed ``fdstudio-gui``).

    Returns
    -------
    Report
        The files written and those already up to date, the program of ``Exec=``.

    Raises
    ------
    DesktopError
        Not a freedesktop system, no program to start, a bundled file missing, or a file
        that cannot be written (nothing half-written is left).
    """
    _check_platform()
    share = data_dir(prefix)
    exe = gui_program(program)
    report = Report(share, exe)
    contents = []
    for name, where in TARGETS:
        data = _source(where)
        if name.endswith(".desktop"):
            data = desktop_entry(data.decode("utf-8"), exe).encode("utf-8")
        contents.append((share / name, data))
    for dest, data in contents:
        try:
            if dest.is_file() and not dest.is_symlink() and dest.read_bytes() == data:
                report.unchanged.append(dest)
                continue
            dest.parent.mkdir(parents=True, exist_ok=True)
            atomic_write(dest, data)
        except OSError as exc:
            raise DesktopError(f"cannot write {dest}: {exc.strerror or exc}") from None
        report.written.append(dest)
    _refresh(share, report)
    return report


def uninstall(prefix: str | os.PathLike[str] | None = None) -> Report:
    """Remove the files :func:`install` writes (:data:`TARGETS`); refresh the caches.

    Files that are not there are skipped, so uninstalling twice is not an error.

    Raises
    ------
    DesktopError
        Not a freedesktop system, or a file that cannot be removed.
    """
    _check_platform()
    share = data_dir(prefix)
    report = Report(share)
    for name, _ in TARGETS:
        dest = share / name
        if not (dest.exists() or dest.is_symlink()):
            continue
        try:
            dest.unlink()
        except OSError as exc:
            raise DesktopError(f"cannot remove {dest}: {exc.strerror or exc}") from None
        report.removed.append(dest)
    if report.removed:
        _refresh(share, report)
    return report
