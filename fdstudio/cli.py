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
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import difflib
import json
import math
import os
import signal
import sys
import textwrap
import warnings
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from fdstudio import __version__
from fdstudio.core import (
    MAX_POINTS,
    CurveError,
    KeyChain,
    Shape,
    auto,
    descriptors,
    frequencies,
    interpolate,
    interpolate_descriptors,
    match_pair,
    orientation,
    perimeter,
    signed_area,
)
from fdstudio.core.modes import MODE_TABLE, MODES, PHASE_MODES
from fdstudio.io import (
    InputError,
    check_output,
    load_shape,
    loader_extensions,
    progress,
    scheme_names,
    spec_kind,
    terminal_progress,
)
from fdstudio.io.formats import FORMATS, Format, Option, detect_format

__all__ = ["SUBCOMMANDS", "MAX_SAMPLES", "CLI_LAWS", "CliError", "build_parser", "run_cli",
           "main", "unknown_command", "load_compound", "compound_info", "shape_info",
           "example_names", "resolve_project"]

#: The subcommands ``python -m fdstudio`` hands to :func:`run_cli`.
SUBCOMMANDS = ("export", "pair", "info", "render", "install-desktop", "uninstall-desktop")

#: Most samples (frames × vertices) one export may hold: 2**26, i.e. 1 GiB for each of
#: the frames and descriptors arrays; beyond it the export is refused before any work.
MAX_SAMPLES = 2**26

#: Progress laws the command line offers (a user-drawn curve needs the GUI).
CLI_LAWS = ("uniform", "linear", "ease", "ease-in", "ease-out")

_PROG = "fdstudio"


class CliError(Exception):
    """A problem to report as one ``fdstudio: error:`` line (exit status 2)."""


def _shown(text: str, limit: int = 40) -> str:
    """A value as quoted in a message: repr, cut to ``limit`` characters."""
    r = repr(text)
    return r if len(r) <= limit else r[: limit - 1] + "…"


def _one_line(text: object) -> str:
    # one line, and a readable one: a pasted 5,000-digit value is not echoed whole
    line = " ".join(str(text).split()) or "unknown error"
    return line if len(line) <= 400 else line[:399] + "…"


def _error(message: object) -> None:
    sys.stderr.write(f"{_PROG}: error: {_one_line(message)}\n")
    sys.stderr.flush()


def _say(text: str) -> None:
    """Print to stdout, replacing what its encoding cannot show instead of failing.

    A closed stdout (``>&-``), a full one (``>/dev/full``) or a closed pipe does not make
    a command that did its work fail: the report is dropped (see :func:`_quiet_stdout`).
    """
    out = sys.stdout
    if out is None:  # started with stdout closed
        return
    try:
        try:
            out.write(text + "\n")
        except UnicodeEncodeError:
            enc = getattr(out, "encoding", None) or "ascii"
            out.write(text.encode(enc, "replace").decode(enc) + "\n")
        out.flush()
    except (OSError, ValueError):
        _quiet_stdout()


def _quiet_stdout() -> None:
    """Point stdout at /dev/null, so what is still buffered cannot fail at exit."""
    try:
        fd = os.open(os.devnull, os.O_WRONLY)
        os.dup2(fd, 1)
        os.close(fd)
    except OSError:
        pass
    with contextlib.suppress(Exception):
        sys.stdout = open(os.devnull, "w")  # for the life of the process


class _Parser(argparse.ArgumentParser):
    """argparse with errors as one line: ``fdstudio: error: … (see '… --help')``."""

    def error(self, message: str) -> NoReturn:
        _error(f"{message} (see '{self.prog} --help')")
        self.exit(2)


# -- argument types -------------------------------------------------------------------


def _int_in(lo: int, hi: int | None, what: str) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            if len(text.strip()) > 19:  # beyond any count we take (and int()'s digit limit)
                raise ValueError
            v = int(text)
        except ValueError:
            top = f" from {lo} to {hi:,}" if hi is not None else f" of at least {lo}"
            raise argparse.ArgumentTypeError(
                f"{what} must be a whole number{top}, got {_shown(text)}"
            ) from None
        if v < lo or (hi is not None and v > hi):
            top = f" and at most {hi:,}" if hi is not None else ""
            raise argparse.ArgumentTypeError(f"{what} must be at least {lo}{top}, got {v}")
        return v

    return parse


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {_shown(text)}") from None
    if not math.isfinite(v) or v <= 0:
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {_shown(text)}")
    return v


def _phases(text: str) -> tuple[int, int, int]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(
            f"expected three frame counts Q1,Q2,Q3 (e.g. 8,3,8), got {text!r}"
        )
    try:
        if any(len(p) > 19 for p in parts):
            raise ValueError
        values = tuple(int(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected three whole numbers Q1,Q2,Q3, got {_shown(text)}"
        ) from None
    if min(values) < 1:
        raise argparse.ArgumentTypeError(f"each phase needs at least 1 frame, got {text!r}")
    return values  # type: ignore[return-value]


def _phase_modes(text: str) -> tuple[str, str, str]:
    parts = tuple(p.strip().lower() for p in text.split(","))
    allowed = PHASE_MODES
    if len(parts) != 3 or any(p not in allowed for p in parts):
        raise argparse.ArgumentTypeError(
            f"expected three of {', '.join(allowed)} (e.g. hfs,linear,hfs), got {text!r}"
        )
    return parts  # type: ignore[return-value]


def _frame_counts(text: str) -> tuple[int, ...]:
    parts = [p.strip() for p in text.split(",")]
    parse = _int_in(1, None, "--frames")
    return tuple(parse(p) for p in parts)


def _pin(text: str) -> tuple[tuple[float, float], tuple[float, float]]:
    bad = argparse.ArgumentTypeError(
        f"a pin is X0,Y0:X1,Y1 (a point on the start shape, one on the end shape), got "
        f"{_shown(text)}")
    halves = text.split(":")
    if len(halves) != 2:
        raise bad
    points = []
    for half in halves:
        xy = half.split(",")
        if len(xy) != 2:
            raise bad
        try:
            x, y = (float(v) for v in xy)
        except ValueError:
            raise bad from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise bad
        points.append((x, y))
    return points[0], points[1]


def _key_value(text: str) -> tuple[str, str]:
    # the value stays text: the format table's option says how to read it (and refuses
    # what does not fit its type and range, naming the option)
    key, sep, value = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    return key, value


# -- the parser -----------------------------------------------------------------------


def _wrap(text: str, indent: int) -> str:
    return textwrap.fill(text, 92, initial_indent=" " * indent, subsequent_indent=" " * indent)


def _formats_epilog(pair: bool = False) -> str:
    rows = ["output formats (by the ending of OUT) and their -O options:"]
    options: dict[str, Option] = {}
    for f in FORMATS.values():
        if f.pair and not pair:
            continue
        ends = " ".join(f.suffixes)
        what = f.label + (f" — {f.help}" if f.help else "")
        rows.append(f"  {ends:<18} {what}")
        if f.options:
            rows.append(_wrap("-O " + ", ".join(o.name for o in f.options), 21))
        options.update({o.name: o for o in f.options})
    rows.append(_wrap("compound shapes (several contours, holes) are written by every "
                      "format, the holes left empty (the matched-pair files hold two single "
                      "outlines)", 2))
    rows.append("options (-O KEY=VALUE):")
    for o in options.values():
        rows.append(f"  {o.name:<15} {o.help}")
        default = str(o.default).lower() if isinstance(o.default, bool) else o.default
        rows.append(_wrap(o.describe() + (f"; default {default}" if o.default is not None
                                          else ""), 18))
    return "\n".join(rows)


def _modes_epilog() -> str:
    rows = ["modes (--mode):"]
    for m in MODE_TABLE:
        rows.append(f"  {m.name:<8} {m.tooltip}")
    return "\n".join(textwrap.fill(r, 92, subsequent_indent=" " * 11) for r in rows)


def _add_shapes(p: argparse.ArgumentParser, shapes_help: str) -> None:
    p.add_argument("--start", required=True, metavar="SHAPE", help="start shape: " + shapes_help)
    p.add_argument("--end", required=True, metavar="SHAPE", help="end shape, the same kinds")


def _add_matching(p: argparse.ArgumentParser) -> Any:
    g = p.add_argument_group("matching the two shapes")
    g.add_argument(
        "--points", "-n", type=_int_in(3, MAX_POINTS, "--points"), metavar="N",
        help="bring both shapes to N vertices (default: the larger vertex count; presets "
             "are then generated at that N); for compound shapes the total budget, split "
             "over the contours by perimeter (at least 16 each)",
    )
    g.add_argument(
        "--resample", choices=("arclength", "pseudo"), default="arclength",
        help="how a shape changes its vertex count: resample by arc length (default), or "
             "insert pseudo-vertices on the longest edges, keeping every original vertex",
    )
    g.add_argument(
        "--align", action=argparse.BooleanOptionalAction, default=True,
        help="run the end shape the same way as the start shape and shift its start vertex "
             "to the best match (default: on)",
    )
    return g


def _add_output(p: argparse.ArgumentParser) -> None:
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="the file to write; its extension picks the format")
    p.add_argument("--force", "-f", action="store_true", help="overwrite OUT if it exists")
    p.add_argument("--quiet", "-q", action="store_true", help="print nothing on success")
    p.add_argument("-O", "--writer-option", type=_key_value, action="append", default=[],
                   metavar="KEY=VALUE", dest="writer_options",
                   help="a setting of the output format (repeatable, e.g. -O fps=24 "
                        "-O size=512); each format's options, types and ranges are listed "
                        "below")


def build_parser() -> argparse.ArgumentParser:
    """The ``fdstudio`` argument parser (subcommands export, pair, info)."""
    parser = _Parser(
        prog=_PROG,
        description="FD Studio: Fourier-descriptor shape interpolation (Bertrand, Queval & "
                    "Maitre 1981). Without a subcommand, opens the window; 'fdstudio "
                    "FILE.fdstudio' or 'fdstudio example:NAME' opens that project in it.",
    )
    parser.add_argument("--version", action="version", version=f"{_PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    schemes = "".join(f", or {name}:..." for name in scheme_names())
    shapes_help = ("a preset (circle, polygon:6, star:5, star:5:0.4, heart, fig1a-fig1e, "
                   f"optionally @N), a file ({' '.join(loader_extensions())}; FILE#PART picks "
                   f"a frame or an outline){schemes}")

    ex = sub.add_parser(
        "export", help="interpolate two shapes (or --key shapes) and write the frames",
        description=_wrap(
            "Interpolate START into END through their Fourier descriptors and write the "
            "Q + 1 frames, or an animation through two or more --key shapes (one segment "
            "between each two, the same settings for every segment). Compound shapes (several "
            "contours, holes) morph contour by contour; the .npz gains offsets, holes and "
            "keys (and settings with --mode auto, whose choice is printed unless --quiet).",
            0),
        epilog=_modes_epilog() + "\n\n" + _formats_epilog(),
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
    ex.add_argument("--frames", "-Q", required=True, type=_frame_counts, metavar="Q",
                    help="number of steps of every segment (Q + 1 frames for two shapes), or "
                         "Q1,Q2,… one per segment of a --key animation")
    law = ex.add_argument_group("progress law")
    law.add_argument("--law", choices=CLI_LAWS, default="uniform",
                     help="how progress s(q) advances (default: uniform)")
    law.add_argument("--ratio", type=_positive_float, default=3.0, metavar="R",
                     help="linear law: last step / first step, delta(Q)/delta(1) (default: 3)")
    law.add_argument("--translation", choices=("law", "uniform"), default="law",
                     help="how the centroid c(0) moves: with the law (default) or uniformly")
    hfs = ex.add_argument_group("high-frequency substitution")
    hfs.add_argument("--order", choices=("high-first", "low-first"), default=None,
                     help="substitution order (default: high-first, as in the paper)")
    hfs.add_argument("--alpha", choices=("complex", "real"), default=None,
                     help="partial component on the semicircle (complex, default) or a line")
    hfs.add_argument("--synthesis", choices=("batched", "incremental"), default="batched",
                     help="how HFS frames are synthesised (same result; batched is faster)")
    cast = ex.add_argument_group("casting (--mode cast)")
    cast.add_argument("--nu", type=_int_in(1, None, "--nu"), metavar="NU",
                      help="cut-off frequency nu of the cast shapes (default: 6)")
    cast.add_argument("--phases", type=_phases, metavar="Q1,Q2,Q3",
                      help="frames of the three phases, adding up to Q (default: 8:3:8 "
                           "proportions)")
    cast.add_argument("--phase-modes", type=_phase_modes, metavar="M1,M2,M3",
                      help="mode of each phase (default: hfs,linear,hfs)")
    auto = ex.add_argument_group("auto (--mode auto)")
    auto.add_argument("--vary-nu", action="store_true", dest="vary_nu",
                      help="where every fixed setting still crosses, also try a cut-off nu "
                           "varying along the sequence (the end frames stay exact)")
    g = _add_matching(ex)
    g.add_argument(
        "--keep-units", action="store_true",
        help="keep imported drawings (SVG, images, glyphs) in their own coordinates, so two "
             "drawings of one artboard keep their relative place and size (default: each is "
             "centred and scaled to radius 1 as a whole)")
    g.add_argument(
        "--pin", action="append", type=_pin, default=[], metavar="X0,Y0:X1,Y1",
        help="a point of the start outline that must become a point of the end outline "
             "(repeatable; in each shape's own units, snapped to the nearest outline point "
             "of the contour pair that holds it; pins must keep one order along both; write "
             "--pin=-1,0:0,1 for a coordinate with a leading minus)")
    _add_output(ex)
    ex.set_defaults(func=_cmd_export)

    pr = sub.add_parser(
        "pair", help="write the two shapes as matched for interpolation",
        description="Write START and END as interpolation sees them: one N, one direction, "
                    "aligned start vertices. Frame 0 is START, frame 1 is END.",
        epilog=_formats_epilog(pair=True),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _add_shapes(pr, shapes_help)
    _add_matching(pr)
    _add_output(pr)
    pr.set_defaults(func=_cmd_pair)

    inf = sub.add_parser(
        "info", help="describe one shape, or a project's animation",
        description="Print a shape's contours (N, signed area, hole or outer) and filled "
                    "area, then N, centroid, signed area, orientation, perimeter and the ten "
                    "largest Fourier descriptors (k != 0) of its outline (of its first "
                    "contour for a compound shape). For a project (FILE.fdstudio or "
                    "example:NAME), list its keys and each segment's settings.",
    )
    inf.add_argument("shape", metavar="SHAPE", help=shapes_help + "; or a project, "
                     "FILE.fdstudio or example:NAME")
    inf.add_argument("--points", "-n", type=_int_in(3, MAX_POINTS, "--points"), metavar="N",
                     help="resample to N vertices by arc length first")
    inf.add_argument("--top", type=_int_in(1, MAX_POINTS, "--top"), default=10, metavar="K",
                     help="how many descriptors to list (default: 10)")
    inf.add_argument("--json", action="store_true", help="print the same as JSON")
    inf.add_argument("--keep-units", action="store_true",
                     help="measure an imported drawing in its own coordinates (default: "
                          "centred and scaled to radius 1)")
    inf.set_defaults(func=_cmd_info)

    ren = sub.add_parser(
        "render", help="write a project's animation with its own settings",
        description=_wrap(
            "Write the animation of a project (FILE.fdstudio, or example:NAME for a bundled "
            "example, e.g. example:fig3-casting) with the settings saved in it: every key "
            "and segment, in any output format.", 0),
        epilog=_examples_epilog() + "\n\n" + _formats_epilog(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ren.add_argument("project", metavar="PROJECT", help="a .fdstudio file or example:NAME")
    _add_output(ren)
    ren.set_defaults(func=_cmd_render)
    _add_desktop(sub)
    return parser


def _add_desktop(sub: Any) -> None:
    """``install-desktop`` and ``uninstall-desktop`` (the work is :mod:`fdstudio.desktop`)."""
    prefix = dict(metavar="DIR", help="write under DIR/share, e.g. /usr/local (default: "
                  "$XDG_DATA_HOME, else ~/.local/share)")
    ins = sub.add_parser(
        "install-desktop", help="add FD Studio to the desktop menu and open .fdstudio "
        "files with it (Linux)",
        description="Install the menu entry (Exec= the fdstudio-gui of this install, by its "
                    "absolute path), the AppStream metainfo, the icons (hicolor theme) and "
                    "the .fdstudio file type, then refresh the desktop, MIME and icon caches "
                    "where their tools are installed. Running it again changes nothing.")
    ins.add_argument("--prefix", **prefix)
    ins.add_argument("--exec", dest="program", metavar="PROGRAM",
                     help="the program the menu entry starts (default: the fdstudio-gui "
                          "beside this Python, else the one on PATH)")
    ins.set_defaults(func=_cmd_desktop)
    uni = sub.add_parser(
        "uninstall-desktop", help="remove what install-desktop installed",
        description="Remove the files install-desktop writes (folders stay) and refresh the "
                    "caches.")
    uni.add_argument("--prefix", **prefix)
    uni.set_defaults(func=_cmd_desktop)


def _examples_epilog() -> str:
    names = example_names()
    return _wrap("bundled examples (example:NAME): " + (", ".join(names) or "none found"), 0)


# -- shared steps ---------------------------------------------------------------------


def _load_pair(ns: argparse.Namespace, specs: Sequence[str] | None = None
               ) -> tuple[np.ndarray, np.ndarray]:
    """Both shapes, matched (one N, one direction, aligned start) as ``match_pair`` does."""
    specs = tuple(specs) if specs is not None else (ns.start, ns.end)
    if ns.points is not None:
        z = [load_shape(s, ns.points, ns.resample) for s in specs]
    else:
        # files keep their vertices; a preset is generated at the other shape's N, which
        # is kinder than resampling a 64-gon
        native = {s: load_shape(s) for s in specs if spec_kind(s) != "preset" or "@" in s}
        n = max((a.size for a in native.values()), default=None)
        z = [native[s] if s in native else load_shape(s, n) for s in specs]
    return match_pair(
        z[0], z[1], n=ns.points, method=ns.resample,
        align_start=ns.align, match_orientation=ns.align,
    )


def _layout_file(spec: str) -> tuple[Any, int] | None:
    """An ``.npz`` frames file of several contours named by ``spec`` (``FILE#INDEX``):
    its :class:`~fdstudio.io.vertex_data.Layout` and the frame index; None otherwise."""
    from fdstudio.io.vertex_data import read_layout

    path, sep, part = spec.strip().rpartition("#")
    if not sep:
        path, part = spec.strip(), ""
    if not path.lower().endswith(".npz") or not os.path.isfile(path):
        return None
    try:
        layout = read_layout(path)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    if layout is None or layout.offsets.size <= 2:
        return None  # one contour: the plain loader reads it as today
    count = layout.frames.shape[0]
    try:
        q = int(part) if part.strip() else 0
    except ValueError:
        raise InputError(f"{spec}: #{part} is not a frame number") from None
    if not -count <= q < count:
        raise InputError(f"{spec}: frame {q} is outside 0–{count - 1}")
    return layout, q % count


def load_compound(spec: str, n: int | None = None, method: str = "arclength",
                  keep_units: bool = False, notes: list[str] | None = None) -> Shape:
    """The :class:`~fdstudio.core.Shape` a spec names, every contour kept.

    :func:`fdstudio.io.shapes.load_compound`: every filled element of an SVG, every
    component of an image with its holes, every contour of a glyph, every contour of a
    compound points file (an ``.npz``/``.csv``/``.json`` as ``fdstudio export`` writes it;
    contours shrunk to a point in that frame are left out); a preset is one outline.
    ``n`` is the total vertex budget (None: the reader's default).
    """
    from fdstudio.io.shapes import load_compound as read

    return read(spec, n, method, keep_units=keep_units, notes=notes)


@dataclasses.dataclass
class _Output:
    path: Path
    format: Format
    options: Any  # fdstudio.io.export.ExportOptions
    values: dict[str, Any]  # the -O settings as checked


def _prepare_output(ns: argparse.Namespace, count: int | None, pair: bool = False) -> _Output:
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
    if count is not None:
        indices = check_request(row, count, options)
        check_targets(out, row.key, indices, options.overwrite)  # numbered files too
    return _Output(out, row, options, values)


def _write(target: _Output, frames, descs, meta: dict[str, Any]) -> None:
    from fdstudio.io.export import export_frames

    options = dataclasses.replace(target.options, meta=meta)
    label = f"writing {target.path.name}"
    with progress(int(np.shape(frames)[0]), label) as bar:
        def tick(done: int, total: int) -> bool:
            _checkpoint()  # a signal noted while the last frame was drawn
            bar.update(done - bar.done)
            return True

        try:
            with _signals_deferred():
                export_frames(frames, target.path, target.format.key, options, tick,
                              descriptors=descs)
        except FileExistsError:
            raise
        except OSError as exc:
            raise CliError(f"cannot write {target.path}: {exc.strerror or exc}") from None


def _interp_options(ns: argparse.Namespace) -> dict[str, Any]:
    opts: dict[str, Any] = {"law": ns.law, "ratio": ns.ratio, "translation": ns.translation}
    if ns.mode == "auto":
        # auto takes the law only and chooses the rest itself
        if ns.vary_nu:
            opts["vary_nu"] = True
        return opts
    opts["order"] = "high-first" if ns.order is None else ns.order
    opts["alpha"] = "complex" if ns.alpha is None else ns.alpha
    if ns.mode == "cast":
        opts["nu"] = 6 if ns.nu is None else ns.nu
        if ns.phases is not None:
            opts["phases"] = ns.phases
        if ns.phase_modes is not None:
            opts["phase_modes"] = ns.phase_modes
    return opts


def _key_specs(ns: argparse.Namespace) -> list[str]:
    """The shapes of the export in order: --start/--end, or the --key list."""
    if ns.key:
        if ns.start is not None or ns.end is not None:
            raise CliError("give either --start and --end, or --key for every shape, not both")
        if len(ns.key) < 2:
            raise CliError("--key needs two or more shapes (repeat --key), got one")
        return list(ns.key)
    if ns.start is None or ns.end is None:
        missing = "--end" if ns.start is not None else "--start"
        raise CliError(f"{missing} is missing (give --start and --end, or two or more --key)")
    return [ns.start, ns.end]


def _segment_frames(ns: argparse.Namespace, segments: int) -> list[int]:
    counts = list(ns.frames)
    if len(counts) == 1:
        return counts * segments
    if len(counts) != segments:
        raise CliError(f"--frames gives {len(counts)} counts, but there "
                       f"{'is' if segments == 1 else 'are'} {segments} segment"
                       f"{'' if segments == 1 else 's'} (give one Q, or one per segment)")
    return counts


def _check_export_args(ns: argparse.Namespace, counts: Sequence[int]) -> None:
    if ns.mode == "auto":
        for flag, value in (("--order", ns.order), ("--alpha", ns.alpha)):
            if value is not None:
                raise CliError(f"{flag} does not apply to --mode auto (auto chooses it)")
    elif ns.vary_nu:
        raise CliError(f"--vary-nu only applies to --mode auto (the mode is {ns.mode})")
    if ns.mode != "cast":
        for flag, value in (("--nu", ns.nu), ("--phases", ns.phases),
                            ("--phase-modes", ns.phase_modes)):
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
    if ns.points is not None and (total + 1) * ns.points > MAX_SAMPLES:
        _too_many(total, ns.points)


def _too_many(frames: int, n: int) -> NoReturn:
    raise CliError(
        f"{frames + 1:,} frames of {n:,} vertices is {(frames + 1) * n:,} samples, above "
        f"the limit of {MAX_SAMPLES:,}; use fewer --frames or --points"
    )


# -- commands -------------------------------------------------------------------------


def _cmd_export(ns: argparse.Namespace) -> int:
    specs = _key_specs(ns)
    segments = len(specs) - 1 + bool(ns.loop)
    counts = _segment_frames(ns, segments)
    if ns.pin and segments != 1:
        raise CliError(f"--pin applies to an export of two shapes (one segment); this one "
                       f"has {segments} segments")
    _check_export_args(ns, counts)
    total = sum(counts)
    target = _prepare_output(ns, total + 1)
    ns.output_format = target.format
    notes: list[str] = []
    shapes = [load_compound(s, keep_units=ns.keep_units, notes=notes) for s in specs]
    if not ns.quiet:
        for line in notes:
            sys.stderr.write(f"{_PROG}: note: {_one_line(line)}\n")
    simple = (segments == 1 and not ns.loop and not ns.pin and not ns.keep_units
              and all(len(s) == 1 for s in shapes))
    opts = _interp_options(ns)
    chosen: Any = None
    with progress(2, "interpolating") as bar:
        if simple:
            # two outlines: exactly today's single-contour path (files keep their vertices,
            # presets are generated at the other shape's N)
            frames, descs, chosen = _two_outlines(ns, specs, counts[0], opts, bar)
            n = frames.shape[1]
            offsets, holes = np.array([0, n]), (False,)
            key_frames = np.array([0, counts[0]])
        else:
            frames, key_frames, offsets, holes, chosen = _animation(ns, shapes, counts, opts,
                                                                    bar)
            n = frames.shape[1]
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
        **{k: list(v) if isinstance(v, tuple) else v for k, v in opts.items()},
        "writer_options": target.values,
        "offsets": [int(x) for x in offsets], "holes": [bool(h) for h in holes],
        "keys": [int(x) for x in key_frames],
    })
    if segments > 1 or ns.loop:
        meta.update(segment_frames=counts, loop=bool(ns.loop))
    if ns.pin:
        meta["pins"] = [[list(p), list(q)] for p, q in ns.pin]
    if chosen is not None:
        meta["settings"] = json.dumps(chosen, sort_keys=True)
    _write(target, frames, descs, meta)
    if not ns.quiet:
        if chosen is not None:
            _say(f"auto chose {json.dumps(chosen, sort_keys=True)}")
        contours = len(holes)
        layout = "" if contours == 1 else f" in {contours} contours"
        keys = f", {len(key_frames)} keys" if len(key_frames) > 2 or ns.loop else ""
        _say(f"wrote {target.path}: {total + 1} frames of {n} vertices{layout} "
             f"({ns.mode}{keys})")
    return 0


def _two_outlines(ns, specs, q, opts, bar):
    """Frames, descriptors and auto's choice (or None) of two single outlines."""
    z0, zq = _load_pair(ns, specs)
    if (q + 1) * z0.size > MAX_SAMPLES:
        _too_many(q, z0.size)
    if ns.mode == "auto":
        # one search; the descriptors are those of the frames it chose
        frames, chosen, _ = auto.choose(z0, zq, q, **opts)
        bar.update()
        return frames, descriptors(frames), chosen
    synth = {"synthesis": ns.synthesis} if ns.mode == "hfs" else {}
    frames = interpolate(z0, zq, q, ns.mode, **opts, **synth)
    bar.update()
    descs = interpolate_descriptors(descriptors(z0), descriptors(zq), q, ns.mode, **opts)
    return frames, descs, None


def _animation(ns, shapes, counts, opts, bar):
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
    if (int(key_frames[-1]) + 1) * n > MAX_SAMPLES:
        _too_many(int(key_frames[-1]), n)
    frames = chain.frames()
    bar.update()
    chosen = None
    if ns.mode == "auto":
        chosen = [list(c or ()) for c in chain.chosen_settings()]
    return frames, chain.key_frames.copy(), chain.offsets.copy(), chain.holes, chosen


def _cmd_pair(ns: argparse.Namespace) -> int:
    for spec in (ns.start, ns.end):
        found = _layout_file(spec)
        if found is not None:
            raise CliError(f"{spec} has {found[0].offsets.size - 1} contours; 'fdstudio pair' "
                           "writes two single outlines (export writes compound shapes)")
    target = _prepare_output(ns, 2, pair=True)
    z0, zq = _load_pair(ns)
    frames = np.stack((z0, zq))
    meta = {
        "fdstudio": __version__, "kind": "pair", "start": ns.start, "end": ns.end,
        "N": z0.size, "resample": ns.resample, "align": ns.align,
        "writer_options": target.values,
    }
    _write(target, frames, descriptors(frames), meta)
    if not ns.quiet:
        _say(f"wrote {target.path}: the matched pair, {z0.size} vertices each "
             "(frame 0 start, 1 end)")
    return 0


def shape_info(z: np.ndarray, top: int = 10) -> dict[str, Any]:
    """What ``fdstudio info`` reports about a polygon, as plain numbers.

    Parameters
    ----------
    z : complex (N,), a cleaned closed polygon.
    top : how many of the largest descriptors (k != 0) to list.

    Returns
    -------
    dict with ``N``, ``centroid`` [x, y] (the vertex mean, c(0)), ``signed_area``
    (shoelace, positive counter-clockwise), ``orientation`` ("CCW", "CW" or
    "degenerate"), ``perimeter`` and ``descriptors``: ``top`` rows ``[k, |c(k)|, θ°]``
    by decreasing |c(k)| (ties: the lower |k| first, then the negative k).
    """
    c = descriptors(z)
    k = frequencies(z.size)
    idx = np.arange(1, z.size)
    mag = np.abs(c[idx])
    order = idx[np.lexsort((k[idx] > 0, np.abs(k[idx]), -mag))][:top]
    rows = [[int(k[j]), float(abs(c[j])), float(np.degrees(np.angle(c[j])))] for j in order]
    orient = {1: "CCW", -1: "CW", 0: "degenerate"}[orientation(z)]
    return {
        "N": int(z.size),
        "centroid": [float(c[0].real), float(c[0].imag)],
        "signed_area": float(signed_area(z)),
        "orientation": orient,
        "perimeter": float(perimeter(z)),
        "descriptors": rows,
    }


def compound_info(shape: Shape) -> dict[str, Any]:
    """The contour layout ``fdstudio info`` reports: counts, each contour, the filled area.

    Returns
    -------
    dict with ``contours`` (C), ``holes`` (how many are holes), ``contour_list`` (per
    contour ``{"N", "signed_area", "hole"}``; outers counter-clockwise, so positive, holes
    negative) and ``filled_area`` (the outers' areas minus the holes').
    """
    areas = shape.areas
    return {
        "contours": len(shape),
        "holes": int(sum(shape.holes)),
        "contour_list": [{"N": int(z.size), "signed_area": float(a), "hole": bool(h)}
                         for z, a, h in zip(shape.contours, areas, shape.holes, strict=True)],
        "filled_area": float(shape.filled_area),
    }


def _cmd_info(ns: argparse.Namespace) -> int:
    if _project_spec(ns.shape):
        return _info_project(ns)
    shape = load_compound(ns.shape, keep_units=ns.keep_units)
    if len(shape) > 1 and ns.points is not None:
        raise CliError(f"--points resamples one outline; {ns.shape} has {len(shape)} contours")
    layout = compound_info(shape)
    # the descriptors and the single-outline measures are those of the first contour, the
    # whole shape for a single outline (as loaded, its direction kept)
    z = (shape.contours[0] if len(shape) > 1 or ns.keep_units
         else load_shape(ns.shape, ns.points))
    info = shape_info(z, ns.top)
    if ns.json:
        _say(json.dumps({"shape": ns.shape, **info, **layout}))
        return 0
    cx, cy = info["centroid"]
    first = " (contour 0)" if len(shape) > 1 else ""
    lines = [
        f"shape        {ns.shape}",
        f"contours     {layout['contours']}",
        f"holes        {layout['holes']}",
    ]
    for j, row in enumerate(layout["contour_list"]):
        kind = "hole" if row["hole"] else "outer"
        lines.append(f"  contour {j:<3d} N {row['N']:<7d} signed area {row['signed_area']:+.6g}"
                     f"  {kind}")
    lines += [
        f"filled area  {layout['filled_area']:.6g} (outers minus holes)",
        f"N            {info['N']}{first}",
        f"centroid     ({cx:.6g}, {cy:.6g}){first}",
        f"signed area  {info['signed_area']:+.6g}{first}",
        f"orientation  {info['orientation']}{first}",
        f"perimeter    {info['perimeter']:.6g}{first}",
        f"largest descriptors{first} (k != 0, c = fft(z)/N, vertices from 0):",
        f"  {'k':>7}  {'|c(k)|':>12}  {'theta (deg)':>11}",
    ]
    lines += [f"  {kk:>7d}  {mag:>12.6g}  {deg:>11.2f}" for kk, mag, deg in info["descriptors"]]
    _say("\n".join(lines))
    return 0


def _project_spec(spec: str) -> bool:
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
    CliError : an unknown example (with a "did you mean" hint) or a missing file.
    """
    if spec.lower().startswith("example:"):
        from fdstudio.resources import resource_path

        name = spec[len("example:"):].strip()
        names = example_names()
        if name not in names:
            hint = difflib.get_close_matches(name, names, n=1, cutoff=0.4)
            did = f"; did you mean example:{hint[0]}?" if hint else ""
            raise CliError(f"no bundled example {_shown(name)}{did} (examples: "
                           f"{', '.join(names) or 'none found'})")
        return resource_path("examples", name + ".fdstudio")
    path = Path(spec)
    if not path.is_file():
        raise CliError(f"{spec}: no such project file")
    return path


def _read_animation(spec: str):
    from fdstudio.io.project import read_animation

    return read_animation(resolve_project(spec))


def _settings_text(settings) -> str:
    opts = settings.interpolation_options()
    parts = [f"{k}={','.join(map(str, v)) if isinstance(v, list | tuple) else v}"
             for k, v in opts.items()]
    return " ".join(parts)


def _info_project(ns: argparse.Namespace) -> int:
    if ns.points is not None:
        raise CliError("--points resamples a shape; a project keeps its own vertices")
    anim = _read_animation(ns.shape)
    keys = len(anim.keys)
    segs = len(anim.segments)
    if ns.json:
        _say(json.dumps({
            "project": ns.shape, "loop": anim.loop,
            "keys": [{"frame": int(f), **compound_info(k)}
                     for k, f in zip(anim.keys, anim.key_frames, strict=False)],
            "segments": [{"from": i, "to": (i + 1) % keys, "frames": s.frames,
                          "settings": s.to_dict()} for i, s in enumerate(anim.segments)],
        }))
        return 0
    looped = " (a loop: the last key runs back into the first)" if anim.loop else ""
    lines = [
        f"project      {ns.shape}",
        f"keys         {keys}",
        f"segments     {segs}{looped}",
        f"frames       {anim.key_frames[-1] + 1}",
    ]
    for i, k in enumerate(anim.keys):
        holes = sum(k.holes)
        lines.append(f"  key {i:<3d} at frame {anim.key_frames[i]:<5d} {len(k)} contour"
                     f"{'' if len(k) == 1 else 's'}, {holes} hole{'' if holes == 1 else 's'}, "
                     f"N {int(k.offsets[-1])}, filled area {k.filled_area:.6g}")
    for i, st in enumerate(anim.segments):
        lines.append(f"  segment {i:<3d} key {i} -> key {(i + 1) % keys}, {st.frames} frames, "
                     f"mode {st.mode}: {_settings_text(st)}")
    _say("\n".join(lines))
    return 0


def _cmd_render(ns: argparse.Namespace) -> int:
    from fdstudio.io.export import check_layout
    from fdstudio.io.vertex_data import layout_descriptors

    anim = _read_animation(ns.project)
    count = int(anim.key_frames[-1]) + 1
    target = _prepare_output(ns, count)
    if any(len(k) > 1 for k in anim.keys):
        check_layout(target.format, 2)  # compound: refused before the work where not drawable
    with progress(1, "interpolating") as bar:
        frames, key_frames, offsets, holes = anim.frames()
        bar.update()
    n = frames.shape[1]
    if frames.shape[0] * n > MAX_SAMPLES:
        _too_many(frames.shape[0] - 1, n)
    meta = {
        "fdstudio": __version__, "kind": "frames", "project": ns.project,
        "Q": count - 1, "N": n, "loop": anim.loop,
        "segments": [st.to_dict() for st in anim.segments],
        "writer_options": target.values,
        "offsets": [int(x) for x in offsets], "holes": [bool(h) for h in holes],
        "keys": [int(x) for x in key_frames],
    }
    _write(target, frames, layout_descriptors(frames, offsets), meta)
    if not ns.quiet:
        contours = "" if len(holes) == 1 else f" in {len(holes)} contours"
        _say(f"wrote {target.path}: {count} frames of {n} vertices{contours} from "
             f"{ns.project} ({len(anim.keys)} keys)")
    return 0


def _cmd_desktop(ns: argparse.Namespace) -> int:
    from fdstudio import desktop

    try:
        if ns.command == "install-desktop":
            done = desktop.install(ns.prefix, ns.program)
        else:
            done = desktop.uninstall(ns.prefix)
    except desktop.DesktopError as exc:
        raise CliError(str(exc)) from None
    for line in done.warnings:
        sys.stderr.write(f"{_PROG}: warning: {_one_line(line)}\n")

    def files(paths: list[Path]) -> str:
        return f"{len(paths)} file{'s' * (len(paths) != 1)}"

    if ns.command == "install-desktop":
        _say(f"installed {desktop.APP_ID} under {done.data_dir}: {files(done.written)} "
             f"written, {len(done.unchanged)} already up to date (Exec={done.program})")
    elif done.removed:
        _say(f"removed {files(done.removed)} of {desktop.APP_ID} from {done.data_dir}")
    else:
        _say(f"nothing to remove: {desktop.APP_ID} is not installed under {done.data_dir}")
    return 0


# -- entry ----------------------------------------------------------------------------


class _Terminated(BaseException):
    """SIGTERM or SIGHUP arrived: unwind like Ctrl-C, so temporary files are removed."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


# While frames are drawn and encoded, a signal is only noted and acted on at the next
# frame (_checkpoint, from the progress callback): an exception raised in the middle of
# a Qt call leaves Qt's objects half-used (a QImage freed while painted crashes the
# process; PySide reports a SystemError). Elsewhere (loading, interpolating) it raises
# at once.
_deferring = False
_pending: list[int] = []


def _raise_for(signum: int) -> NoReturn:
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    raise _Terminated(signum)


def _on_signal(signum: int, frame: object) -> None:
    if _deferring:
        _pending.append(signum)
        return
    _raise_for(signum)


def _checkpoint() -> None:
    """Act on a signal noted while drawing (called between frames)."""
    if _pending:
        signum = _pending[0]
        _pending.clear()
        _raise_for(signum)


@contextlib.contextmanager
def _signals_deferred() -> Iterator[None]:
    global _deferring
    _deferring = True
    try:
        yield
    finally:
        _deferring = False
    _checkpoint()


@contextlib.contextmanager
def _signals_unwind() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP unwind the main thread while inside (then restored)."""
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    saved = {}
    for name in ("SIGINT", "SIGTERM", "SIGHUP"):
        sig = getattr(signal, name, None)
        if sig is None:
            continue
        try:
            saved[sig] = signal.signal(sig, _on_signal)
        except (OSError, ValueError):
            pass
    _pending.clear()
    try:
        yield
    finally:
        for sig, old in saved.items():
            with contextlib.suppress(OSError, ValueError, TypeError):
                signal.signal(sig, old)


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
        with (_signals_unwind(), terminal_progress(sys.stderr), np.errstate(all="ignore"),
              warnings.catch_warnings()):
            warnings.simplefilter("ignore", RuntimeWarning)
            return int(ns.func(ns))
    except (CliError, InputError, CurveError, ValueError, OSError) as exc:
        _error(exc)
        return 2
    except MemoryError:
        _error("out of memory; use fewer --frames or --points")
        return 2
    except _Terminated as exc:
        name = signal.Signals(exc.signum).name
        _error(f"stopped by {name}; nothing was written")
        return 128 + exc.signum
    except KeyboardInterrupt:
        _error("interrupted")
        return 130


def unknown_command(word: str) -> str:
    """The message for a first argument that is neither a subcommand nor a file."""
    hint = difflib.get_close_matches(word.lower(), SUBCOMMANDS, n=1, cutoff=0.5)
    did = f"; did you mean {hint[0]}?" if hint else ""
    return (f"{word!r} is neither a command ({', '.join(SUBCOMMANDS)}) nor an existing "
            f"file{did} (see '{_PROG} --help')")


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m fdstudio.cli``: :func:`run_cli` on ``sys.argv[1:]``."""
    return run_cli(sys.argv[1:] if argv is None else argv)


if __name__ == "__main__":
    sys.exit(main())
