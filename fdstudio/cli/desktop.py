"""``fdstudio install-desktop`` and ``uninstall-desktop``: the Linux menu entry, file type."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from fdstudio.cli.errors import PROG, CliError, one_line, say


def add_parser(sub: Any, shapes_help: str) -> None:
    """``install-desktop`` and ``uninstall-desktop`` of ``sub`` (``shapes_help`` unused)."""
    prefix = dict(metavar="DIR", help="write under DIR/share, e.g. /usr/local (default: "
                  "$XDG_DATA_HOME, else ~/.local/share)")
    ins = sub.add_parser(
        "install-desktop", help="add FD Studio to the desktop menu and open .fdstudio "
        "files with it (Linux)",
        description="Install the menu entry (Exec= the fdstudio-gui of this install, by its "
                    "absolute path), the AppStream metainfo, the icons (hicolor theme) and "
                    "the .fdstudio file type, then refresh the desktop, MIME and icon caches "
                    "where their tools are installed. Running it again changes nothing.")
    ins.add_argument("--prefix", **prefix)
    ins.add_argument("--exec", dest="program", metavar="PROGRAM",
                     help="the program the menu entry starts (default: the fdstudio-gui "
                          "beside this Python, else the one on PATH)")
    ins.set_defaults(func=run)
    uni = sub.add_parser(
        "uninstall-desktop", help="remove what install-desktop installed",
        description="Remove the files install-desktop writes (folders stay) and refresh the "
                    "caches.")
    uni.add_argument("--prefix", **prefix)
    uni.set_defaults(func=run)


def run(ns: argparse.Namespace) -> int:
    """Run ``install-desktop`` or ``uninstall-desktop`` (``ns.command``); 0 when done."""
    from fdstudio import desktop

    try:
        if ns.command == "install-desktop":
            done = desktop.install(ns.prefix, ns.program)
        else:
            done = desktop.uninstall(ns.prefix)
    except desktop.DesktopError as exc:
        raise CliError(str(exc)) from None
    for line in done.warnings:
        sys.stderr.write(f"{PROG}: warning: {one_line(line)}\n")

    def files(paths: list[Path]) -> str:
        return f"{len(paths)} file{'s' * (len(paths) != 1)}"

    if ns.command == "install-desktop":
        say(f"installed {desktop.APP_ID} under {done.data_dir}: {files(done.written)} "
            f"written, {len(done.unchanged)} already up to date (Exec={done.program})")
    elif done.removed:
        say(f"removed {files(done.removed)} of {desktop.APP_ID} from {done.data_dir}")
    else:
        say(f"nothing to remove: {desktop.APP_ID} is not installed under {done.data_dir}")
    return 0
