"""Entry point: ``fdstudio`` opens the GUI; ``fdstudio SUBCOMMAND …`` runs headless."""

from __future__ import annotations

import sys


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else list(argv)
    from .cli import SUBCOMMANDS, run_cli

    if args and (args[0] in SUBCOMMANDS or args[0] in ("-h", "--help", "--version")):
        return run_cli(args)
    from .launch import launch_gui

    return launch_gui(args)


if __name__ == "__main__":
    sys.exit(main())
