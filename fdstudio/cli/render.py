"""``fdstudio render``: write a project's animation with the settings saved in it."""

from __future__ import annotations

import argparse
from typing import Any

from fdstudio import __version__
from fdstudio.cli.args import add_output, formats_epilog, limits_epilog, wants_descriptors, wrap
from fdstudio.cli.errors import CliError, say
from fdstudio.cli.output import check_samples, prepare_output, write
from fdstudio.cli.projects import example_names, read_animation
from fdstudio.io import limits, progress


def add_parser(sub: Any, shapes_help: str) -> None:
    """The ``render`` subcommand of ``sub`` (the parser's subparsers)."""
    ren = sub.add_parser(
        "render", help="write a project's animation with its own settings",
        description=wrap(
            "Write the animation of a project (FILE.fdstudio, or example:NAME for a bundled "
            "example, e.g. example:fig3-casting) with the settings saved in it: every key "
            "and segment, in any output format.", 0),
        epilog=examples_epilog() + "\n\n" + formats_epilog() + "\n\n" + limits_epilog(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ren.add_argument("project", metavar="PROJECT", help="a .fdstudio file or example:NAME")
    add_output(ren)
    ren.set_defaults(func=run)


def examples_epilog() -> str:
    names = example_names()
    return wrap("bundled examples (example:NAME): " + (", ".join(names) or "none found"), 0)


def check_budgets(ns: argparse.Namespace, anim: Any, target: Any) -> None:
    """The project's request against every budget, before any frame is computed: its
    contours, its frames at the vertex count its reader estimates (auto's smaller budget
    when a segment is auto) and the output format's own budget."""
    from fdstudio.io.export import frame_indices

    total = int(anim.key_frames[-1])
    contours = max(len(k) for k in anim.keys)
    n = anim.segments[0].common_n or max(sum(z.size for z in k.contours) for k in anim.keys)
    auto = any(s.mode == "auto" for s in anim.segments)
    problem = limits.request_problem(total, n, keys=len(anim.keys), contours=contours,
                                     auto=auto)
    if problem:
        raise CliError(f"{ns.project}: {problem}")
    style = target.options.style
    written = len(frame_indices(total + 1, target.options))
    problem = limits.output_problem(target.format.key, written, n, style.width, style.height)
    if problem:
        raise CliError(f"{target.path.name}: {problem}")


def run(ns: argparse.Namespace) -> int:
    """Run ``fdstudio render``: write the project's frames; 0 when written."""
    from fdstudio.io.export import check_layout
    from fdstudio.io.vertex_data import layout_descriptors

    anim = read_animation(ns.project)
    count = int(anim.key_frames[-1]) + 1
    target = prepare_output(ns, count)
    if any(len(k) > 1 for k in anim.keys):
        check_layout(target.format, 2)  # compound: refused before the work where not drawable
    check_budgets(ns, anim, target)
    with progress(1, "interpolating") as bar:
        frames, key_frames, offsets, holes = anim.frames()
        bar.update()
    n = frames.shape[1]
    check_samples(frames.shape[0] - 1, n)
    descs = layout_descriptors(frames, offsets) if wants_descriptors(target.format) else None
    meta = {
        "fdstudio": __version__, "kind": "frames", "project": ns.project,
        "Q": count - 1, "N": n, "loop": anim.loop,
        "segments": [st.to_dict() for st in anim.segments],
        "writer_options": target.values,
        "offsets": [int(x) for x in offsets], "holes": [bool(h) for h in holes],
        "keys": [int(x) for x in key_frames],
    }
    write(target, frames, descs, meta)
    if not ns.quiet:
        contours = "" if len(holes) == 1 else f" in {len(holes)} contours"
        say(f"wrote {target.path}: {count} frames of {n} vertices{contours} from "
            f"{ns.project} ({len(anim.keys)} keys)")
    return 0
