"""``fdstudio export``: interpolate two shapes, or an animation through ``--key`` shapes.

Two single outlines take the paper's path on one pair (files keep their vertices, presets
are generated at the other shape's N); compound shapes, ``--pin`` and ``--key`` go
through :class:`fdstudio.core.KeyChain`, contour by contour.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any

import numpy as np

from fdstudio import __version__
from fdstudio.cli.args import (
    add_matching,
    add_output,
    formats_epilog,
    frame_counts,
    int_in,
    limits_epilog,
    modes_epilog,
    phase_modes,
    phases,
    pin,
    positive_float,
    wants_descriptors,
    wrap,
)
from fdstudio.cli.errors import PROG, CliError, one_line, say
from fdstudio.cli.output import check_samples, prepare_output, write
from fdstudio.cli.shapes import Sources, load_compound, load_pair
from fdstudio.core import KeyChain, auto, descriptors, interpolate, interpolate_descriptors
from fdstudio.core.area_ramp import AREAS
from fdstudio.core.interpolate import settle_auto
from fdstudio.core.modes import MODE_TABLE, MODES
from fdstudio.core.pacing import PACINGS
from fdstudio.core.relative_holes import HOLES
from fdstudio.core.soft_cast import CUTOFFS
from fdstudio.io import limits, progress
from fdstudio.io.export import frame_indices

#: Progress laws the command line offers (a user-drawn curve needs the GUI).
CLI_LAWS = ("uniform", "linear", "ease", "ease-in", "ease-out")


def add_parser(sub: Any, shapes_help: str) -> None:
    """The ``export`` subcommand of ``sub`` (the parser's subparsers)."""
    ex = sub.add_parser(
        "export", help="interpolate two shapes (or --key shapes) and write the frames",
        description=wrap(
            "Interpolate START into END through their Fourier descriptors and write the "
            "Q + 1 frames, or an animation through two or more --key shapes (one segment "
            "between each two, the same settings for every segment). Compound shapes (several "
            "contours, holes) morph contour by contour; the .npz gains offsets, holes and "
            "keys (and settings with --mode auto, whose choice is printed unless --quiet).",
            0),
        epilog=modes_epilog() + "\n\n" + formats_epilog() + "\n\n" + limits_epilog(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ex.add_argument("--start", metavar="SHAPE", help="start shape: " + shapes_help + "; an "
                    ".npz written by 'fdstudio export' keeps its contours and holes "
                    "(FILE.npz#FRAME), and a compound shape morphs contour by contour")
    ex.add_argument("--end", metavar="SHAPE", help="end shape, the same kinds")
    ex.add_argument("--key", action="append", metavar="SHAPE", dest="key",
                    help="instead of --start/--end: a key of an animation through two or more "
                         "shapes, in order (repeat --key for each; the other options apply "
                         "to every segment)")
    ex.add_argument("--loop", action="store_true",
                    help="the last key runs back into the first (one more segment)")
    ex.add_argument("--mode", required=True, choices=MODES,
                    help="the interpolation mode: " + ", ".join(
                        f"{m.name} ({m.label})" if m.label != m.name else m.name
                        for m in MODE_TABLE) + " (see 'modes' below)")
    ex.add_argument("--frames", "-Q", required=True, type=frame_counts, metavar="Q",
                    help="number of steps of every segment (Q + 1 frames for two shapes), or "
                         f"Q1,Q2,… one per segment of a --key animation (each 1 to "
                         f"{limits.MAX_FRAMES:,}; see 'limits' below)")
    law = ex.add_argument_group("progress law")
    law.add_argument("--law", choices=CLI_LAWS, default="uniform",
                     help="how progress s(q) advances (default: uniform)")
    law.add_argument("--ratio", type=positive_float, default=3.0, metavar="R",
                     help="linear law: last step / first step, delta(Q)/delta(1) (default: 3)")
    law.add_argument("--translation", choices=("law", "uniform"), default="law",
                     help="how the centroid c(0) moves: with the law (default) or uniformly")
    law.add_argument("--pacing", choices=PACINGS, default="descriptor",
                     help="the clock the law runs on: descriptor (the paper's: the law "
                          "spends descriptor distance; default) or visual (even: the same "
                          "path re-timed so each step changes the filled area by its share "
                          "of the law; the end frames stay exact)")
    law.add_argument("--area", choices=AREAS, default="path",
                     help="what the in-betweens' filled area follows: path (whatever the "
                          "path gives; default) or ramp (each in-between scaled about its "
                          "centre onto the straight line from the start's area to the "
                          "end's, along the law; no frame starts or stops crossing; the "
                          "end frames stay exact)")
    law.add_argument("--holes", choices=HOLES, default="page",
                     help="compound shapes: page (every contour in the page's coordinates; "
                          "default) or relative (a paired hole rides with its outer, moved "
                          "and scaled with its outline's box, so it stays inside; the end "
                          "frames stay exact). --mode auto tries relative by itself where "
                          "the page-fixed path crosses")
    hfs = ex.add_argument_group("high-frequency substitution")
    hfs.add_argument("--order", choices=("high-first", "low-first"), default=None,
                     help="substitution order (default: high-first, as in the paper)")
    hfs.add_argument("--alpha", choices=("complex", "real"), default=None,
                     help="partial component on the semicircle (complex, default) or a line")
    hfs.add_argument("--synthesis", choices=("batched", "incremental"), default="batched",
                     help="how HFS frames are synthesised (same result; batched is faster)")
    cast = ex.add_argument_group("casting (--mode cast)")
    cast.add_argument("--nu", type=int_in(1, None, "--nu"), metavar="NU",
                      help="cut-off frequency nu of the cast shapes (default: 6); with "
                           "--cutoff soft the width of the Gaussian")
    cast.add_argument("--cutoff", choices=CUTOFFS, default=None,
                      help="sharp (the paper's: keep |k| <= nu, default) or soft (a Gaussian "
                           "cut-off; the first and last phases smooth the key shape "
                           "continuously, so thin shapes do not loop; --phase-modes then "
                           "picks the middle phase only, default polar)")
    cast.add_argument("--phases", type=phases, metavar="Q1,Q2,Q3",
                      help="frames of the three phases, adding up to Q (default: 8:3:8 "
                           "proportions)")
    cast.add_argument("--phase-modes", type=phase_modes, metavar="M1,M2,M3",
                      help="mode of each phase (default: hfs,linear,hfs; with --cutoff "
                           "soft only the middle one is used, default polar)")
    auto = ex.add_argument_group("auto (--mode auto)")
    auto.add_argument("--vary-nu", action="store_const", const=True, dest="vary_nu",
                      help="where every fixed setting still crosses, also try a cut-off nu "
                           "varying along the sequence, the end frames exact (the default)")
    auto.add_argument("--no-vary-nu", action="store_const", const=False, dest="vary_nu",
                      help="auto keeps to its fixed settings (no varying cut-off)")
    g = add_matching(ex)
    g.add_argument(
        "--keep-units", action="store_true",
        help="keep imported drawings (SVG, images, glyphs) in their own coordinates, so two "
             "drawings of one artboard keep their relative place and size (default: each is "
             "centred and scaled to radius 1 as a whole)")
    g.add_argument(
        "--pin", action="append", type=pin, default=[], metavar="X0,Y0:X1,Y1",
        help="a point of the start outline that must become a point of the end outline "
             "(repeatable; in each shape's own units, snapped to the nearest outline point "
             "of the contour pair that holds it; pins must keep one order along both; write "
             "--pin=-1,0:0,1 for a coordinate with a leading minus)")
    add_output(ex)
    ex.set_defaults(func=run)


def interp_options(ns: argparse.Namespace) -> dict[str, Any]:
    opts: dict[str, Any] = {"law": ns.law, "ratio": ns.ratio, "translation": ns.translation}
    if ns.pacing != "descriptor":  # the paper's clock is the engine's default
        opts["pacing"] = ns.pacing
    if ns.area != "path":  # the path's own area is the engine's default
        opts["area"] = ns.area
    if ns.holes != "page":  # holes fixed on the page: the engine's default
        opts["holes"] = ns.holes
    if ns.mode == "auto":
        # auto takes the law only and chooses the rest itself
        if ns.vary_nu is not None:  # on by default
            opts["vary_nu"] = ns.vary_nu
        return opts
    opts["order"] = "high-first" if ns.order is None else ns.order
    opts["alpha"] = "complex" if ns.alpha is None else ns.alpha
    if ns.mode == "cast":
        opts["nu"] = 6 if ns.nu is None else ns.nu
        if ns.cutoff is not None:
            opts["cutoff"] = ns.cutoff
        if ns.phases is not None:
            opts["phases"] = ns.phases
        if ns.phase_modes is not None:
            opts["phase_modes"] = ns.phase_modes
    return opts


def key_specs(ns: argparse.Namespace) -> list[str]:
    """The shapes of the export in order: --start/--end, or the --key list."""
    if ns.key:
        if ns.start is not None or ns.end is not None:
            raise CliError("give either --start and --end, or --key for every shape, not both")
        if len(ns.key) < 2:
            raise CliError("--key needs two or more shapes (repeat --key), got one")
        if len(ns.key) > limits.MAX_KEYS:  # before any of them is read
            raise CliError(f"--key: {len(ns.key):,} keys; an animation takes at most "
                           f"{limits.MAX_KEYS:,}")
        return list(ns.key)
    if ns.start is None or ns.end is None:
        missing = "--end" if ns.start is not None else "--start"
        raise CliError(f"{missing} is missing (give --start and --end, or two or more --key)")
    return [ns.start, ns.end]


def segment_frames(ns: argparse.Namespace, segments: int) -> list[int]:
    counts = list(ns.frames)
    if len(counts) == 1:
        return counts * segments
    if len(counts) != segments:
        raise CliError(f"--frames gives {len(counts)} counts, but there "
                       f"{'is' if segments == 1 else 'are'} {segments} segment"
                       f"{'' if segments == 1 else 's'} (give one Q, or one per segment)")
    return counts


def check_export_args(ns: argparse.Namespace, counts: Sequence[int]) -> None:
    if ns.mode == "auto":
        for flag, value in (("--order", ns.order), ("--alpha", ns.alpha)):
            if value is not None:
                raise CliError(f"{flag} does not apply to --mode auto (auto chooses it)")
    elif ns.vary_nu is not None:
        flag = "--vary-nu" if ns.vary_nu else "--no-vary-nu"
        raise CliError(f"{flag} only applies to --mode auto (the mode is {ns.mode})")
    if ns.mode != "cast":
        for flag, value in (("--nu", ns.nu), ("--phases", ns.phases),
                            ("--phase-modes", ns.phase_modes), ("--cutoff", ns.cutoff)):
            if value is not None:
                what = " (auto chooses it)" if ns.mode == "auto" else ""
                raise CliError(f"{flag} only applies to --mode cast (the mode is "
                               f"{ns.mode}){what}")
    else:
        if min(counts) < 3:
            raise CliError(f"--mode cast needs --frames of at least 3, got {min(counts)}")
        if ns.phases is not None and any(sum(ns.phases) != q for q in counts):
            q1, q2, q3 = ns.phases
            q = next(q for q in counts if q != sum(ns.phases))
            raise CliError(
                f"--phases {q1},{q2},{q3} adds up to {sum(ns.phases)}, but --frames is {q}"
            )
    if ns.synthesis != "batched" and ns.mode != "hfs":
        raise CliError(f"--synthesis only applies to --mode hfs (the mode is {ns.mode})")
    total = sum(counts)
    if ns.points is not None:
        check_samples(total, ns.points)
    # from the numbers alone, before a shape is read or a frame index made: at the
    # fewest vertices a shape can have when --points is not given
    problem = limits.request_problem(total, ns.points, auto=ns.mode == "auto")
    if problem:
        raise CliError(f"--frames: {problem}; use fewer --frames or --points")


def check_known(ns: argparse.Namespace, target: Any, total: int, n: int) -> None:
    """Once N is known, before the interpolation: the sample budget (auto's, for --mode
    auto) and the output format's own budget (frames written, pixels, document size)."""
    check_samples(total, n)
    if ns.mode == "auto":
        problem = limits.frame_budget_problem(total, n, auto=True)
        if problem:
            raise CliError(f"--mode auto: {problem}; use fewer --frames or --points")
    style = target.options.style
    written = len(frame_indices(total + 1, target.options))
    problem = limits.output_problem(target.format.key, written, n, style.width, style.height)
    if problem:
        raise CliError(f"{target.path.name}: {problem}")


def run(ns: argparse.Namespace) -> int:
    """Run ``fdstudio export``: check everything, interpolate, write; 0 when written."""
    specs = key_specs(ns)
    segments = len(specs) - 1 + bool(ns.loop)
    counts = segment_frames(ns, segments)
    if ns.pin and segments != 1:
        raise CliError(f"--pin applies to an export of two shapes (one segment); this one "
                       f"has {segments} segments")
    check_export_args(ns, counts)
    total = sum(counts)
    target = prepare_output(ns, total + 1)
    ns.output_format = target.format
    ns.output_target = target
    notes: list[str] = []
    sources = Sources()  # each spec read once: its compound shape and its one outline
    shapes = [load_compound(sources(s), keep_units=ns.keep_units, notes=notes) for s in specs]
    contours = max(len(s) for s in shapes)
    if contours > limits.MAX_CONTOURS:  # before matching compares every pair of contours
        which = next(sp for sp, s in zip(specs, shapes, strict=True) if len(s) == contours)
        raise CliError(f"{which}: {limits.request_problem(0, contours=contours)}")
    if not ns.quiet:
        for line in notes:
            sys.stderr.write(f"{PROG}: note: {one_line(line)}\n")
    simple = (segments == 1 and not ns.loop and not ns.pin and not ns.keep_units
              and all(len(s) == 1 for s in shapes))
    opts = interp_options(ns)
    chosen: Any = None
    with progress(2, "interpolating") as bar:
        if simple:
            # two outlines: exactly today's single-contour path (files keep their vertices,
            # presets are generated at the other shape's N)
            frames, descs, chosen = two_outlines(ns, specs, counts[0], opts, bar, sources)
            n = frames.shape[1]
            offsets, holes = np.array([0, n]), (False,)
            key_frames = np.array([0, counts[0]])
        else:
            frames, key_frames, offsets, holes, chosen = animation(ns, shapes, counts, opts,
                                                                   bar)
            n = frames.shape[1]
            descs = None
            if wants_descriptors(target.format):
                from fdstudio.io.vertex_data import layout_descriptors

                descs = layout_descriptors(frames, offsets)
        bar.update()
    meta: dict[str, Any] = {"fdstudio": __version__, "kind": "frames"}
    if ns.key:
        meta["keys_given"] = specs
    else:
        meta.update(start=ns.start, end=ns.end)
    meta.update({
        "mode": ns.mode, "Q": total, "N": n, "resample": ns.resample, "align": ns.align,
        **{k: list(v) if isinstance(v, tuple) else v for k, v in opts.items()
           if k != "holes"},  # "holes" is the layout's hole flags; the option is below
        "writer_options": target.values,
        "offsets": [int(x) for x in offsets], "holes": [bool(h) for h in holes],
        "keys": [int(x) for x in key_frames],
    })
    if segments > 1 or ns.loop:
        meta.update(segment_frames=counts, loop=bool(ns.loop))
    if "holes" in opts:
        meta["hole_frame"] = opts["holes"]
    if ns.pin:
        meta["pins"] = [[list(p), list(q)] for p, q in ns.pin]
    if chosen is not None:
        meta["settings"] = json.dumps(chosen, sort_keys=True)
    write(target, frames, descs, meta)
    if not ns.quiet:
        if chosen is not None:
            say(f"auto chose {json.dumps(chosen, sort_keys=True)}")
        contours = len(holes)
        layout = "" if contours == 1 else f" in {contours} contours"
        keys = f", {len(key_frames)} keys" if len(key_frames) > 2 or ns.loop else ""
        say(f"wrote {target.path}: {total + 1} frames of {n} vertices{layout} "
            f"({ns.mode}{keys})")
    return 0


def two_outlines(ns, specs, q, opts, bar, sources=None):
    """Frames, descriptors and auto's choice (or None) of two single outlines
    (``sources``: the specs as read already)."""
    z0, zq = load_pair(ns, specs, sources)
    check_known(ns, ns.output_target, q, z0.size)
    opts = {k: v for k, v in opts.items() if k != "holes"}  # a lone outline has none
    if ns.mode == "auto":
        # one search; the descriptors are those of the frames it chose
        law = {k: v for k, v in opts.items() if k not in ("pacing", "area")}
        frames, chosen, _ = auto.choose(z0, zq, q, **law)
        # a clock or an area asked on top of auto's own (docs/math.md §20-22)
        frames = settle_auto(z0, zq, q, frames, chosen, opts.get("pacing", "descriptor"),
                             opts.get("area", "path"), law)
        bar.update()
        wanted = wants_descriptors(ns.output_target.format)
        return frames, descriptors(frames) if wanted else None, chosen
    synth = {"synthesis": ns.synthesis} if ns.mode == "hfs" else {}
    frames = interpolate(z0, zq, q, ns.mode, **opts, **synth)
    bar.update()
    if not wants_descriptors(ns.output_target.format):
        return frames, None, None
    if "pacing" in opts or "area" in opts:  # paced or scaled frames: their own descriptors
        return frames, descriptors(frames), None
    descs = interpolate_descriptors(descriptors(z0), descriptors(zq), q, ns.mode, **opts)
    return frames, descs, None


def animation(ns, shapes, counts, opts, bar):
    """Compound shapes, pins or keys: the chain of :class:`fdstudio.core.KeyChain`.

    Returns frames, key frames, offsets, holes and what auto chose (per segment, per
    contour pair; None for a fixed mode).
    """
    settings = {"mode": ns.mode, **opts}
    if ns.mode == "hfs" and ns.synthesis != "batched":
        settings["synthesis"] = ns.synthesis
    key_frames = np.concatenate(([0], np.cumsum(counts)))
    pins = [list(ns.pin)] if ns.pin else None
    chain = KeyChain(shapes, key_frames, settings, total_points=ns.points, loop=ns.loop,
                     pins=pins, align=ns.align, method=ns.resample)
    from fdstudio.io.export import check_layout

    check_layout(ns.output_format, len(chain.holes))  # before the work
    n = int(chain.offsets[-1])
    check_known(ns, ns.output_target, int(key_frames[-1]), n)
    frames = chain.frames()
    bar.update()
    chosen = None
    if ns.mode == "auto":
        chosen = [list(c or ()) for c in chain.chosen_settings()]
    return frames, chain.key_frames.copy(), chain.offsets.copy(), chain.holes, chosen
