"""``fdstudio pair``: write two shapes as matched for interpolation (one N, aligned)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from fdstudio import __version__
from fdstudio.cli.args import add_matching, add_output, add_shapes, formats_epilog
from fdstudio.cli.errors import CliError, say
from fdstudio.cli.output import prepare_output, write
from fdstudio.cli.shapes import layout_file, load_pair
from fdstudio.core import descriptors


def add_parser(sub: Any, shapes_help: str) -> None:
    """The ``pair`` subcommand of ``sub`` (the parser's subparsers)."""
    pr = sub.add_parser(
        "pair", help="write the two shapes as matched for interpolation",
        description="Write START and END as interpolation sees them: one N, one direction, "
                    "aligned start vertices. Frame 0 is START, frame 1 is END.",
        epilog=formats_epilog(pair=True),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_shapes(pr, shapes_help)
    add_matching(pr)
    add_output(pr)
    pr.set_defaults(func=run)


def run(ns: argparse.Namespace) -> int:
    """Run ``fdstudio pair``: write the matched pair; 0 when written."""
    for spec in (ns.start, ns.end):
        found = layout_file(spec)
        if found is not None:
            raise CliError(f"{spec} has {found[0].offsets.size - 1} contours; 'fdstudio pair' "
                           "writes two single outlines (export writes compound shapes)")
    target = prepare_output(ns, 2, pair=True)
    z0, zq = load_pair(ns)
    frames = np.stack((z0, zq))
    meta = {
        "fdstudio": __version__, "kind": "pair", "start": ns.start, "end": ns.end,
        "N": z0.size, "resample": ns.resample, "align": ns.align,
        "writer_options": target.values,
    }
    write(target, frames, descriptors(frames), meta)
    if not ns.quiet:
        say(f"wrote {target.path}: the matched pair, {z0.size} vertices each "
            "(frame 0 start, 1 end)")
    return 0
