"""``fdstudio info``: describe one shape (its contours and descriptors), or a project."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from fdstudio.cli.args import int_in
from fdstudio.cli.errors import CliError, say
from fdstudio.cli.projects import project_spec, read_animation
from fdstudio.cli.shapes import Sources, load_compound
from fdstudio.core import (
    MAX_POINTS,
    Shape,
    descriptors,
    frequencies,
    orientation,
    perimeter,
    signed_area,
)
from fdstudio.io.shapes import outline_of


def add_parser(sub: Any, shapes_help: str) -> None:
    """The ``info`` subcommand of ``sub`` (the parser's subparsers)."""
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
    inf.add_argument("--points", "-n", type=int_in(3, MAX_POINTS, "--points"), metavar="N",
                     help="resample to N vertices by arc length first")
    inf.add_argument("--top", type=int_in(1, MAX_POINTS, "--top"), default=10, metavar="K",
                     help="how many descriptors to list (default: 10)")
    inf.add_argument("--json", action="store_true", help="print the same as JSON")
    inf.add_argument("--keep-units", action="store_true",
                     help="measure an imported drawing in its own coordinates (default: "
                          "centred and scaled to radius 1)")
    inf.set_defaults(func=run)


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


_ORIENT = {1: "CCW", -1: "CW", 0: "degenerate"}


def compound_info(shape: Shape, read: list[np.ndarray] | None = None) -> dict[str, Any]:
    """The contour layout ``fdstudio info`` reports: counts, each contour, the filled area.

    Parameters
    ----------
    shape : the shape as FD Studio uses it (outers counter-clockwise, holes clockwise).
    read : its contours as the file has them (same order), when known: each entry then
        also says its direction as read.

    Returns
    -------
    dict with ``contours`` (C), ``holes`` (how many are holes), ``contour_list`` (per
    contour ``{"N", "signed_area", "hole"}`` as used — outers counter-clockwise, so
    positive, holes negative — and ``"read"``, the direction as read, "CCW" or "CW", when
    known) and ``filled_area`` (the outers' areas minus the holes').
    """
    areas = shape.areas
    rows: list[dict[str, Any]] = [{"N": int(z.size), "signed_area": float(a), "hole": bool(h)}
            for z, a, h in zip(shape.contours, areas, shape.holes, strict=True)]
    if read is not None and len(read) == len(rows):
        for row, z in zip(rows, read, strict=True):
            row["read"] = _ORIENT[orientation(z)]
    return {
        "contours": len(shape),
        "holes": int(sum(shape.holes)),
        "contour_list": rows,
        "filled_area": float(shape.filled_area),
    }


def _used(row: dict[str, Any]) -> str:
    """The direction a contour runs in as used (its signed area's sign)."""
    return "CCW" if row["signed_area"] > 0 else "CW" if row["signed_area"] < 0 else "degenerate"


def _reversed(row: dict[str, Any]) -> bool:
    """Whether a contour runs the other way as used than as read (both known)."""
    read, used = row.get("read"), _used(row)
    return read in ("CW", "CCW") and used in ("CW", "CCW") and read != used


def _read_contours(source, shape: Shape, outline: np.ndarray | None) -> list | None:
    """The contours of ``source`` as read (for their direction), or None when they are
    not the shape's one for one."""
    if outline is not None and len(shape) == 1:
        return [outline]
    if not source.compound:
        return None
    got = source.contours().contours
    return list(got) if len(got) == len(shape) else None


def run(ns: argparse.Namespace) -> int:
    """Run ``fdstudio info``: print a shape's (or a project's) description; 0."""
    if project_spec(ns.shape):
        return info_project(ns)
    source = Sources()(ns.shape)  # read once: the compound shape and the outline
    shape = load_compound(source, keep_units=ns.keep_units)
    if len(shape) > 1 and ns.points is not None:
        raise CliError(f"--points resamples one outline; {ns.shape} has {len(shape)} contours")
    # the descriptors and the single-outline measures are those of the first contour as
    # used, or of the outline as read (its direction kept: a morph of two outlines keeps
    # it), and each says which; the contour table is the shape as used, each contour's
    # direction as read said beside it where it was reversed
    as_read = not (len(shape) > 1 or ns.keep_units)
    z = outline_of(source, ns.points) if as_read else shape.contours[0]
    layout = compound_info(shape, _read_contours(source, shape, z if as_read else None))
    info = shape_info(z, ns.top)
    measured = "the outline as read" if as_read else "contour 0 as used"
    if ns.json:
        say(json.dumps({"shape": ns.shape, **info, "measured": measured, **layout}))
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
        turned = f" (read {row['read']}, reversed)" if _reversed(row) else ""
        lines.append(f"  contour {j:<3d} N {row['N']:<7d} signed area {row['signed_area']:+.6g}"
                     f"  {kind}{turned}")
    below = "contour 0 as used"
    if as_read:
        below = f"the outline as read ({info['orientation']}"
        if _reversed(layout["contour_list"][0]):
            below += ": a morph of two outlines keeps it; as a contour, above, it is reversed"
        below += ")"
    lines += [
        f"filled area  {layout['filled_area']:.6g} (outers minus holes)",
        f"measured     {below}",
        f"N            {info['N']}{first}",
        f"centroid     ({cx:.6g}, {cy:.6g}){first}",
        f"signed area  {info['signed_area']:+.6g}{first}",
        f"orientation  {info['orientation']}{first}",
        f"perimeter    {info['perimeter']:.6g}{first}",
        f"largest descriptors{first} (k != 0, c = fft(z)/N, vertices from 0):",
        f"  {'k':>7}  {'|c(k)|':>12}  {'theta (deg)':>11}",
    ]
    lines += [f"  {kk:>7d}  {mag:>12.6g}  {deg:>11.2f}" for kk, mag, deg in info["descriptors"]]
    say("\n".join(lines))
    return 0


def settings_text(settings) -> str:
    opts = settings.interpolation_options()
    if settings.holes != "page":  # the compound layer's option (docs/math.md §14)
        opts["holes"] = settings.holes
    parts = [f"{k}={','.join(map(str, v)) if isinstance(v, list | tuple) else v}"
             for k, v in opts.items()]
    return " ".join(parts)


def info_project(ns: argparse.Namespace) -> int:
    if ns.points is not None:
        raise CliError("--points resamples a shape; a project keeps its own vertices")
    anim = read_animation(ns.shape)
    keys = len(anim.keys)
    segs = len(anim.segments)
    if ns.json:
        say(json.dumps({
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
                     f"mode {st.mode}: {settings_text(st)}")
    say("\n".join(lines))
    return 0
