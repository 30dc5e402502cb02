"""Projects on the command line: a ``.fdstudio`` file or a bundled ``example:NAME``."""

from __future__ import annotations

import difflib
import stat
from pathlib import Path

from fdstudio.cli.errors import CliError, shown
from fdstudio.io.reading import file_kind
from fdstudio.io.reporting import os_problem, shown_path


def project_spec(spec: str) -> bool:
    return spec.lower().startswith("example:") or spec.lower().endswith(".fdstudio")


def example_names() -> list[str]:
    """The bundled examples' names (``example:NAME``), sorted."""
    from fdstudio.resources import resource_path

    folder = resource_path("examples")
    if not folder.is_dir():
        return []
    return sorted(p.stem for p in folder.glob("*.fdstudio") if p.is_file())


def resolve_project(spec: str) -> Path:
    """The project file ``spec`` names: a path, or ``example:NAME`` (a bundled example).

    Raises
    ------
    CliError : an unknown example (with a "did you mean" hint), a missing file, or one
        that is not a regular file (a FIFO, a folder, a device: said so).
    """
    if spec.lower().startswith("example:"):
        from fdstudio.resources import resource_path

        name = spec[len("example:"):].strip()
        names = example_names()
        if name not in names:
            hint = difflib.get_close_matches(name, names, n=1, cutoff=0.4)
            did = f"; did you mean example:{hint[0]}?" if hint else ""
            raise CliError(f"no bundled example {shown(name)}{did} (examples: "
                           f"{', '.join(names) or 'none found'})")
        return resource_path("examples", name + ".fdstudio")
    path = Path(spec)
    try:
        mode = path.stat().st_mode
    except (FileNotFoundError, NotADirectoryError):
        raise CliError(f"{shown_path(spec)}: no such project file") from None
    except (OSError, ValueError) as exc:  # a name too long, a link loop, a NUL …
        why = os_problem(exc) if isinstance(exc, OSError) else "the file name is not valid"
        raise CliError(f"{shown_path(spec)}: {why}") from None
    if not stat.S_ISREG(mode):
        raise CliError(f"{shown_path(spec)}: is {file_kind(mode)}, not a regular file (a "
                       f"project is a file)")
    return path


def read_animation(spec: str):
    from fdstudio.io.project import read_animation as read

    return read(resolve_project(spec))

