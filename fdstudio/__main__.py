"""Entry point: ``fdstudio`` opens the GUI; ``fdstudio SUBCOMMAND …`` runs headless.

``fdstudio FILE.fdstudio`` and ``fdstudio example:NAME`` (a bundled example) open that
project in the window.

A first argument that is neither a subcommand, an option nor an existing file is a typo
(``fdstudio exprot …``): one error line with a "did you mean" hint and exit status 2,
never a window (nor an invisible one without a display).
"""

from __future__ import annotations

import os
import sys


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else list(argv)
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
