"""The ``fdstudio`` argument parser: the top level, then one subparser per command module."""

from __future__ import annotations

import argparse

from fdstudio import __version__
from fdstudio.cli import desktop, export, info, pair, render
from fdstudio.cli.args import Parser
from fdstudio.cli.errors import PROG
from fdstudio.io import loader_extensions, scheme_names

#: The command modules, in the order ``fdstudio --help`` lists them; each has
#: ``add_parser(sub, shapes_help)``, which sets ``func`` (its ``run``) as the default.
COMMANDS = (export, pair, info, render, desktop)


def build_parser() -> argparse.ArgumentParser:
    """The ``fdstudio`` argument parser (every subcommand of :data:`COMMANDS`)."""
    parser = Parser(
        prog=PROG,
        description="FD Studio: Fourier-descriptor shape interpolation (Bertrand, Queval & "
                    "Maitre 1981). Without a subcommand, opens the window; 'fdstudio "
                    "FILE.fdstudio' or 'fdstudio example:NAME' opens that project in it.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    schemes = "".join(f", or {name}:..." for name in scheme_names())
    shapes_help = ("a preset (circle, polygon:6, star:5, star:5:0.4, heart, fig1a-fig1e, "
                   f"optionally @N), a file ({' '.join(loader_extensions())}; FILE#PART picks "
                   f"a frame or an outline){schemes}")
    for command in COMMANDS:
        command.add_parser(sub, shapes_help)
    return parser
