"""The output of a command: checked before any work, written atomically, within budget.

The output is every file the export writes (:func:`fdstudio.io.export.planned_outputs`:
the main file or a sequence's frames, and their companions such as a sprite sheet's
atlas) and, for a sequence, the earlier frames of its name: without ``--force`` any of
them that exists is refused with the main file's one line, ``X already exists (use
--force to overwrite)``, before any work.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from fdstudio.cli.errors import CliError
from fdstudio.cli.signals import Terminated, checkpoint, signals_deferred
from fdstudio.io import check_output, progress
from fdstudio.io.formats import Format, detect_format
from fdstudio.io.limits import MAX_SAMPLES  # the one budget (2**24: 256 MiB an array)
from fdstudio.io.reporting import write_problem


def check_samples(frames: int, n: int) -> None:
    """Refuse ``frames + 1`` frames of ``n`` vertices if they exceed :data:`MAX_SAMPLES`."""
    if (frames + 1) * n > MAX_SAMPLES:
        too_many(frames, n)


def too_many(frames: int, n: int) -> NoReturn:
    raise CliError(
        f"{frames + 1:,} frames of {n:,} vertices is {(frames + 1) * n:,} samples, above "
        f"the limit of {MAX_SAMPLES:,}; use fewer --frames or --points"
    )


@dataclasses.dataclass
class Output:
    path: Path
    format: Format
    options: Any  # fdstudio.io.export.ExportOptions
    values: dict[str, Any]  # the -O settings as checked
    files: list[Path] = dataclasses.field(default_factory=list)  # every file written


def prepare_output(ns: argparse.Namespace, count: int | None, pair: bool = False) -> Output:
    """The output checked before any work: its format, its -O options, the frame range.

    ``count`` is the number of frames that will be written (None: not known yet).
    """
    from fdstudio.io.export import check_request, check_targets, options_from
    from fdstudio.io.formats import parse_options

    out = Path(ns.output)
    row = detect_format(out, pair=pair)
    if row.pair and not pair:
        raise CliError(f"{out.name}: a matched-pair file is written by 'fdstudio pair'")
    if row.kind != "sequence":
        check_output(out, ns.force)
    values = parse_options(row, ns.writer_options)
    options = options_from(row, values, overwrite=bool(ns.force))
    files = [out]
    if count is not None:
        indices = check_request(row, count, options)
        # numbered files, companions and a sequence's earlier frames: the main file's rule
        files = check_targets(out, row.key, indices, options.overwrite, options,
                              hint="use --force to overwrite")
    return Output(out, row, options, values, files)


def write(target: Output, frames, descs, meta: dict[str, Any]) -> None:
    from fdstudio.io.export import export_frames

    options = dataclasses.replace(target.options, meta=meta)
    label = f"writing {target.path.name}"
    with progress(int(np.shape(frames)[0]), label) as bar:
        def tick(done: int, total: int) -> bool:
            checkpoint()  # a signal noted while the last frame was drawn
            bar.update(done - bar.done)
            return True

        placed = False
        try:
            with signals_deferred():
                export_frames(frames, target.path, target.format.key, options, tick,
                              descriptors=descs, before_commit=checkpoint)
                placed = True
        except Terminated as exc:
            if placed:  # the signal came while the files were put in place: they are
                exc.written = str(target.path)
            raise
        except FileExistsError:
            raise
        except OSError as exc:
            # in words, naming the file concerned: a companion (the atlas) may be the one
            # that failed (fdstudio.io.reporting.write_problem)
            raise CliError(write_problem(exc, target.path)) from None

