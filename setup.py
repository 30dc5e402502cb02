"""Build hook: the app's data files travel in the wheel as package data.

The source of the examples, icons, guide, screenshots and desktop files stays where people
edit them — the top-level ``resources/``, ``docs/`` and ``packaging/`` — and ``build_py``
copies them into the built package as ``fdstudio/_data/resources/…``,
``fdstudio/_data/docs/…`` and ``fdstudio/_data/packaging/…``, where
:mod:`fdstudio.resources` looks first. Nothing is copied for an editable install (the
checkout's own folders are found there) and nothing is written into the source tree.
Everything else is declared in pyproject.toml.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent

#: (folder, glob patterns) of what the installed app needs; no build scripts.
DATA = (
    ("resources/examples", ("*.fdstudio", "sources/*.svg", "sources/*.png")),
    ("resources/icons", ("*.png", "*.svg")),
    ("docs", ("*.md",)),
    ("docs/screenshots", ("*.png",)),
    ("docs/notebooks", ("*.ipynb",)),
    # what `fdstudio install-desktop` installs (fdstudio.desktop); no spec, no scripts
    ("packaging", ("*.desktop", "*.metainfo.xml", "*.mime.xml")),
)


def data_files() -> list[Path]:
    """The data files (relative to the checkout) that go into ``fdstudio/_data``."""
    found: list[Path] = []
    for folder, patterns in DATA:
        for pattern in patterns:
            found += sorted(p.relative_to(ROOT) for p in (ROOT / folder).glob(pattern)
                            if p.is_file())
    return found


class BuildPyWithData(build_py):
    """``build_py`` that also copies :data:`DATA` into ``<build>/fdstudio/_data``."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return
        for rel in data_files():
            dest = Path(self.build_lib, "fdstudio", "_data", rel)
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(ROOT / rel, dest)

    def get_outputs(self, include_bytecode: bool = True) -> list[str]:
        outputs = super().get_outputs(include_bytecode)
        if not getattr(self, "editable_mode", False):
            outputs += [str(Path(self.build_lib, "fdstudio", "_data", rel))
                        for rel in data_files()]
        return outputs


if __name__ == "__main__":  # the build backend runs it so; tests import the data list
    setup(cmdclass={"build_py": BuildPyWithData})
