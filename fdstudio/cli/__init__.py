"""The headless command line: ``fdstudio export | pair | info | render`` over core + io.

``fdstudio export`` interpolates two shapes (compound ones contour by contour, with
``--pin`` correspondences) or an animation through ``--key`` shapes and writes the
frames; ``fdstudio pair`` writes the two shapes as matched for interpolation (one N, one
direction, aligned start vertices); ``fdstudio info`` describes one shape or a project;
``fdstudio render`` writes a project's animation (a ``.fdstudio`` file or a bundled
``example:NAME``) with its own settings. ``fdstudio install-desktop`` (and
``uninstall-desktop``) adds the menu entry and the ``.fdstudio`` file type on Linux
(:mod:`fdstudio.desktop`).

Every failure is one line on stderr, ``fdstudio: error: …``, and exit status 2 — no
traceback, no warning or encoder chatter before it, no half-written output (every file
goes through :mod:`fdstudio.io.atomic`), and an existing output is kept unless
``--force``. SIGTERM and SIGHUP stop an export as Ctrl-C does: temporary files are
removed (exit status 128 + the signal). A stdout that is closed or full does not turn a
written file into an error.

Output formats and their ``-O KEY=VALUE`` options come from the format table
(:data:`fdstudio.io.formats.FORMATS`: every value is checked against its option's type
and range before any work), modes from :data:`fdstudio.core.modes.MODE_TABLE`, shapes
from the loader registry (:func:`fdstudio.io.register_loader`), so new formats and modes
need no change here.

One module per subcommand (:mod:`~fdstudio.cli.export`, :mod:`~fdstudio.cli.pair`,
:mod:`~fdstudio.cli.info`, :mod:`~fdstudio.cli.render`, :mod:`~fdstudio.cli.desktop`),
each with ``add_parser`` and ``run``, over shared ones: :mod:`~fdstudio.cli.errors` (the
error line, stdout), :mod:`~fdstudio.cli.args` (argument types, shared options, help
text), :mod:`~fdstudio.cli.shapes`, :mod:`~fdstudio.cli.projects`,
:mod:`~fdstudio.cli.output` (checked and written output, the sample budget) and
:mod:`~fdstudio.cli.signals`; :mod:`~fdstudio.cli.parser` assembles the parser and
:mod:`~fdstudio.cli.entry` runs a command line. No submodule imports this package.
"""

from __future__ import annotations

from fdstudio.cli.entry import SUBCOMMANDS, main, run_cli, unknown_command
from fdstudio.cli.errors import CliError
from fdstudio.cli.export import CLI_LAWS
from fdstudio.cli.info import compound_info, shape_info
from fdstudio.cli.output import MAX_SAMPLES
from fdstudio.cli.parser import build_parser
from fdstudio.cli.projects import example_names, resolve_project
from fdstudio.cli.shapes import load_compound

__all__ = ["SUBCOMMANDS", "MAX_SAMPLES", "CLI_LAWS", "CliError", "build_parser", "run_cli",
           "main", "unknown_command", "load_compound", "compound_info", "shape_info",
           "example_names", "resolve_project"]
