"""The entry: run one command line, each failure one ``fdstudio: error:`` line and a status."""

from __future__ import annotations

import difflib
import signal
import sys
import warnings
from collections.abc import Sequence

import numpy as np

from fdstudio.cli.errors import PROG, CliError, error
from fdstudio.cli.parser import build_parser
from fdstudio.cli.signals import Terminated, signals_unwind
from fdstudio.core import CurveError
from fdstudio.io import InputError, terminal_progress

#: The subcommands ``python -m fdstudio`` hands to :func:`run_cli`.
SUBCOMMANDS = ("export", "pair", "info", "render", "install-desktop", "uninstall-desktop")


def run_cli(args: Sequence[str]) -> int:
    """Run one ``fdstudio`` command line; return the exit status (0 ok, 2 error).

    Parameters
    ----------
    args : the arguments after the program name, e.g. ``["info", "star:5"]`` (paths and
        numbers are turned into strings).

    Returns
    -------
    int
        0 on success (also for ``--help`` and ``--version``), 2 for bad arguments or
        files (one ``fdstudio: error:`` line on stderr), 130 when interrupted, 128 + the
        signal for SIGTERM (143) and SIGHUP (129).
    """
    parser = build_parser()
    try:
        ns = parser.parse_args([str(a) for a in args])
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    try:
        # one line means one: numpy's floating-point warnings are not the user's news
        # (a result that matters is refused with its own message)
        with (signals_unwind(), terminal_progress(sys.stderr), np.errstate(all="ignore"),
              warnings.catch_warnings()):
            warnings.simplefilter("ignore", RuntimeWarning)
            return int(ns.func(ns))
    except (CliError, InputError, CurveError, ValueError, OSError) as exc:
        error(exc)
        return 2
    except MemoryError:
        error("out of memory; use fewer --frames or --points")
        return 2
    except Terminated as exc:
        name = signal.Signals(exc.signum).name
        error(f"stopped by {name} after {exc.written} was written" if exc.written
              else f"stopped by {name}; nothing was written")
        return 128 + exc.signum
    except KeyboardInterrupt:
        error("interrupted")
        return 130


def unknown_command(word: str) -> str:
    """The message for a first argument that is neither a subcommand nor a file."""
    hint = difflib.get_close_matches(word.lower(), SUBCOMMANDS, n=1, cutoff=0.5)
    did = f"; did you mean {hint[0]}?" if hint else ""
    return (f"{word!r} is neither a command ({', '.join(SUBCOMMANDS)}) nor an existing "
            f"file{did} (see '{PROG} --help')")


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m fdstudio.cli``: :func:`run_cli` on ``sys.argv[1:]``."""
    return run_cli(sys.argv[1:] if argv is None else argv)
