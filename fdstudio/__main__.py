"""Entry point: ``fdstudio`` opens the GUI; ``fdstudio SUBCOMMAND …`` runs headless.

``fdstudio FILE.fdstudio`` and ``fdstudio example:NAME`` (a bundled example) open that
project in the window.

A first argument that is neither a subcommand, an option nor an existing file is a typo
(``fdstudio exprot …``): one error line with a "did you mean" hint and exit status 2,
never a window (nor an invisible one without a display).

The window's own arguments (none, options such as ``--play``, a project file) go straight
to :mod:`fdstudio.launch`, without importing the CLI: it imports numpy and scipy (0.4 s),
and the window is to be painted before they are (issue 15 §5).
"""

from __future__ import annotations

import os
import sys


def _window_args(args: list[str]) -> list[str] | None:
    """``args`` for the window if they are the window's, told without importing the CLI:
    none, an option that is not the CLI's, an existing file with a suffix (no subcommand
    has a dot) or a bundled example that exists; None for the CLI to decide."""
    if not args:
        return args
    first = args[0]
    if first.startswith("-"):
        return None if first in ("-h", "--help", "--version") else args
    if os.path.splitext(first)[1] and os.path.exists(first):
        return args
    if first.lower().startswith("example:"):
        from .resources import resource_path

        name = first[len("example:"):].strip()
        path = resource_path("examples", name + ".fdstudio")
        if name and "/" not in name and os.sep not in name and path.is_file():
            return [str(path), *args[1:]]
    return None


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else list(argv)
    window_args = _window_args(args)
    if window_args is not None:
        from .launch import launch_gui

        return launch_gui(window_args)
    from .cli import SUBCOMMANDS, run_cli

    if args and (args[0] in SUBCOMMANDS or args[0] in ("-h", "--help", "--version")):
        return run_cli(args)
    if args and args[0].lower().startswith("example:"):
        # a bundled example opens in the window like any project file
        from .cli import CliError, resolve_project

        try:
            args = [str(resolve_project(args[0])), *args[1:]]
        except CliError as exc:
            sys.stderr.write(f"fdstudio: error: {exc}\n")
            return 2
    if args and not args[0].startswith("-") and not os.path.exists(args[0]):
        from .cli import unknown_command

        sys.stderr.write(f"fdstudio: error: {unknown_command(args[0])}\n")
        return 2
    from .launch import launch_gui

    return launch_gui(args)


if __name__ == "__main__":
    sys.exit(main())
