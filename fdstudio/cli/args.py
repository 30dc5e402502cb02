"""Option parsing shared by the subcommands: the parser class, argument types, help text.

Every refusal here is an :class:`argparse.ArgumentTypeError`, which argparse turns into
one ``fdstudio: error:`` line naming the option (:class:`Parser`).
"""

from __future__ import annotations

import argparse
import math
import textwrap
from collections.abc import Callable
from typing import Any, NoReturn

from fdstudio.cli.errors import error, shown
from fdstudio.core import MAX_POINTS
from fdstudio.core.modes import MODE_TABLE, PHASE_MODES
from fdstudio.io import limits
from fdstudio.io.formats import FORMATS, Option


class Parser(argparse.ArgumentParser):
    """argparse with errors as one line: ``fdstudio: error: … (see '… --help')``."""

    def error(self, message: str) -> NoReturn:
        error(f"{message} (see '{self.prog} --help')")
        self.exit(2)


# -- argument types -------------------------------------------------------------------


def int_in(lo: int, hi: int | None, what: str) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            if len(text.strip()) > 19:  # beyond any count we take (and int()'s digit limit)
                raise ValueError
            v = int(text)
        except ValueError:
            top = f" from {lo} to {hi:,}" if hi is not None else f" of at least {lo}"
            raise argparse.ArgumentTypeError(
                f"{what} must be a whole number{top}, got {shown(text)}"
            ) from None
        if v < lo or (hi is not None and v > hi):
            top = f" and at most {hi:,}" if hi is not None else ""
            raise argparse.ArgumentTypeError(f"{what} must be at least {lo}{top}, got {v}")
        return v

    return parse


def positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {shown(text)}") from None
    if not math.isfinite(v) or v <= 0:
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {shown(text)}")
    return v


def phases(text: str) -> tuple[int, int, int]:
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
            f"expected three whole numbers Q1,Q2,Q3, got {shown(text)}"
        ) from None
    if min(values) < 1:
        raise argparse.ArgumentTypeError(f"each phase needs at least 1 frame, got {text!r}")
    return values  # type: ignore[return-value]


def phase_modes(text: str) -> tuple[str, str, str]:
    parts = tuple(p.strip().lower() for p in text.split(","))
    allowed = PHASE_MODES
    if len(parts) != 3 or any(p not in allowed for p in parts):
        raise argparse.ArgumentTypeError(
            f"expected three of {', '.join(allowed)} (e.g. hfs,linear,hfs), got {text!r}"
        )
    return parts


def frame_counts(text: str) -> tuple[int, ...]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) > limits.MAX_KEYS:  # one count a segment: before a list of them is made
        raise argparse.ArgumentTypeError(
            f"--frames gives {len(parts):,} counts; an animation has at most "
            f"{limits.MAX_KEYS:,} segments")
    parse = int_in(1, limits.MAX_FRAMES, "--frames")
    return tuple(parse(p) for p in parts)


def pin(text: str) -> tuple[tuple[float, float], tuple[float, float]]:
    bad = argparse.ArgumentTypeError(
        f"a pin is X0,Y0:X1,Y1 (a point on the start shape, one on the end shape), got "
        f"{shown(text)}")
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


def key_value(text: str) -> tuple[str, str]:
    # the value stays text: the format table's option says how to read it (and refuses
    # what does not fit its type and range, naming the option)
    key, sep, value = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    return key, value


# -- what two subcommands share -------------------------------------------------------


def wants_descriptors(fmt: Any) -> bool:
    """Whether an export in format ``fmt`` (a row of the format table) is given the
    descriptors: vertex data stores them, and so may any writer that is not one of FD
    Studio's own drawing formats (a row added later gets them, as the table promises).
    The built-in image and animation writers draw the frames only, so at the sample
    budget they are spared an array of 256 MiB."""
    own = isinstance(fmt.writer, str) and fmt.writer.startswith("fdstudio.io.")
    return fmt.kind == "data" or not own


# -- help text and the options two subcommands share ---------------------------------


def wrap(text: str, indent: int) -> str:
    return textwrap.fill(text, 92, initial_indent=" " * indent, subsequent_indent=" " * indent)


def formats_epilog(pair: bool = False) -> str:
    rows = ["output formats (by the ending of OUT) and their -O options:"]
    options: dict[str, Option] = {}
    for f in FORMATS.values():
        if f.pair and not pair:
            continue
        ends = " ".join(f.suffixes)
        what = f.label + (f" — {f.help}" if f.help else "")
        rows.append(f"  {ends:<18} {what}")
        caps = limits.output_limits(f.key)
        if caps:
            rows.append(wrap(caps, 21))
        if f.options:
            rows.append(wrap("-O " + ", ".join(o.name for o in f.options), 21))
        options.update({o.name: o for o in f.options})
    rows.append(wrap("compound shapes (several contours, holes) are written by every "
                     "format, the holes left empty (the matched-pair files hold two single "
                     "outlines)", 2))
    rows.append("options (-O KEY=VALUE):")
    for o in options.values():
        rows.append(f"  {o.name:<15} {o.help}")
        default = str(o.default).lower() if isinstance(o.default, bool) else o.default
        rows.append(wrap(o.describe() + (f"; default {default}" if o.default is not None
                                         else ""), 18))
    return "\n".join(rows)


def limits_epilog() -> str:
    """The budgets every export is checked against before any work (io.limits)."""
    rows = ["limits (checked before any work; each keeps the export under 2 GiB of memory):"]
    for text in (
        f"--frames: each Q from 1 to {limits.MAX_FRAMES:,}; --key: at most "
        f"{limits.MAX_KEYS:,} shapes; --points: 3 to {MAX_POINTS:,}",
        f"frames × vertices ((Q + 1) × N): at most {limits.MAX_SAMPLES:,} "
        f"({limits.AUTO_MAX_SAMPLES:,} for --mode auto, which tries many settings)",
        f"contours of a shape: at most {limits.MAX_CONTOURS:,}; frames one export writes: "
        f"at most {limits.MAX_EXPORT_FRAMES:,} (use -O step or first/last)",
        f"images: width and height 1 to {limits.MAX_SIDE:,} pixels; the formats' own "
        "limits are listed with them above",
    ):
        rows.append(wrap(text, 2))
    return "\n".join(rows)


def modes_epilog() -> str:
    rows = ["modes (--mode):"]
    for m in MODE_TABLE:
        rows.append(f"  {m.name:<8} {m.tooltip}")
    return "\n".join(textwrap.fill(r, 92, subsequent_indent=" " * 11) for r in rows)


def add_shapes(p: argparse.ArgumentParser, shapes_help: str) -> None:
    p.add_argument("--start", required=True, metavar="SHAPE", help="start shape: " + shapes_help)
    p.add_argument("--end", required=True, metavar="SHAPE", help="end shape, the same kinds")


def add_matching(p: argparse.ArgumentParser) -> Any:
    g = p.add_argument_group("matching the two shapes")
    g.add_argument(
        "--points", "-n", type=int_in(3, MAX_POINTS, "--points"), metavar="N",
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


def add_output(p: argparse.ArgumentParser) -> None:
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="the file to write; its extension picks the format")
    p.add_argument("--force", "-f", action="store_true", help="overwrite OUT if it exists")
    p.add_argument("--quiet", "-q", action="store_true", help="print nothing on success")
    p.add_argument("-O", "--writer-option", type=key_value, action="append", default=[],
                   metavar="KEY=VALUE", dest="writer_options",
                   help="a setting of the output format (repeatable, e.g. -O fps=24 "
                        "-O size=512); each format's options, types and ranges are listed "
                        "below")

