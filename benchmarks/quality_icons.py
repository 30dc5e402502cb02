"""The icon pairs of the quality benchmark's judged table (benchmarks/bench_quality.py).

Two filled icon sets from npm (pinned in benchmarks/npm/package.json): Material Design
Icons (``@mdi/svg``) and Font Awesome Free solid (``@fortawesome/fontawesome-free``,
``svgs/solid``). Each icon is read by FD Studio's reader
(``fdstudio.io.registry.read_source(path).contours()``: every filled contour with its
holes, y up), placed in its artboard (the ``viewBox``: its height becomes 1, centred
at x = 0.5, bottom at y = 0, so "box units" are fractions of the artboard's height),
and every contour is resampled to N = 256 vertices by arc length.

An icon of one contour is a *single* outline; of 2 to :data:`MAX_CONTOURS` contours,
*compound*. Icons whose prepared contours cross themselves or each other are skipped
(real drawings do not; resampling a hairline feature can), as are icons of more
contours. Pairs: the icons of one set in a seeded random order, consecutive icons of
one kind paired (so both icons of a pair come from one set and one artboard).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

from fdstudio import core
from fdstudio.core.quality import crossing_counts

__all__ = ["ICON_SETS", "MAX_CONTOURS", "Icon", "Pair", "icon_files", "prepare_icon",
           "read_icon", "choose_pairs"]

#: The sets: name -> (npm package, folder of its SVG files under node_modules).
ICON_SETS: dict[str, tuple[str, str]] = {
    "mdi": ("@mdi/svg", "@mdi/svg/svg"),
    "fa-solid": ("@fortawesome/fontawesome-free", "@fortawesome/fontawesome-free/svgs/solid"),
}
#: The most contours a compound icon may have (more: skipped, to bound the run's time).
MAX_CONTOURS = 6
N = 256

_VIEWBOX = re.compile(rb'viewBox\s*=\s*["\']\s*([-\d.eE+]+)[\s,]+([-\d.eE+]+)[\s,]+'
                      rb'([-\d.eE+]+)[\s,]+([-\d.eE+]+)\s*["\']')


class Icon(NamedTuple):
    """A prepared icon: contours (N vertices each, box units, y up) and which are holes."""

    name: str
    contours: tuple[np.ndarray, ...]
    holes: tuple[bool, ...]

    @property
    def compound(self) -> bool:
        return len(self.contours) > 1


class Pair(NamedTuple):
    set: str
    a: Icon
    b: Icon

    @property
    def name(self) -> str:
        return f"{self.set}: {self.a.name} → {self.b.name}"

    @property
    def compound(self) -> bool:
        return self.a.compound


def icon_files(modules: Path, name: str) -> list[Path]:
    """Every SVG of icon set ``name``, sorted (so a seed picks the same icons anywhere)."""
    return sorted((modules / ICON_SETS[name][1]).glob("*.svg"))


def _box(path: Path) -> tuple[float, float, float, float]:
    m = _VIEWBOX.search(path.read_bytes()[:4096])
    if m is None:
        raise ValueError(f"{path.name}: no viewBox")
    x, y, w, h = (float(v) for v in m.groups())
    if w <= 0 or h <= 0:
        raise ValueError(f"{path.name}: empty viewBox")
    return x, y, w, h


def prepare_icon(name: str, contours: Sequence, holes: Sequence[bool],
                 box: tuple[float, float, float, float], n: int = N) -> Icon | None:
    """Contours (y up, the file's units) placed in the artboard ``box`` (viewBox x, y,
    width, height) and resampled to ``n`` vertices each; None if they cross."""
    x, y, w, h = box
    # the reader negates y: file y in [y, y + h] is -y - h … -y here
    centre = complex(x + w / 2, -(y + h))
    out = []
    for z in contours:
        z = (np.asarray(z, dtype=complex) - centre) / h + 0.5
        out.append(core.resample(core.clean(z), n))
    pts = np.concatenate(out)
    offsets = np.concatenate(([0], np.cumsum([z.size for z in out])))
    if crossing_counts(pts[None, :], offsets)[0]:
        return None
    return Icon(name, tuple(out), tuple(bool(v) for v in holes))


def read_icon(path: Path, n: int = N, max_contours: int | None = None) -> Icon | str:
    """One icon file read by FD Studio's reader and prepared, or why it is skipped
    ("crosses", "too many contours").

    Raises ValueError (the reader's :class:`~fdstudio.io.outline.ShapeImportError` is
    one) when the file cannot be read."""
    from fdstudio.io.registry import read_source

    got = read_source(str(path)).contours()
    if max_contours is not None and len(got.contours) > max_contours:
        return "too many contours"
    holes = got.holes if got.holes is not None else core.Shape(got.contours).holes
    icon = prepare_icon(path.stem, got.contours, holes, _box(path), n)
    return "crosses" if icon is None else icon


def choose_pairs(files: Sequence[Path], set_name: str, singles: int, compounds: int,
                 seed: int, n: int = N) -> tuple[list[Pair], list[Pair], dict[str, int]]:
    """``singles`` single and ``compounds`` compound pairs of one set, and why icons were
    skipped. The files are visited in a seeded random order; each kind's icons are paired
    in the order they come."""
    order = np.random.default_rng(seed).permutation(len(files))
    found: dict[bool, list[Icon]] = {False: [], True: []}
    want = {False: 2 * singles, True: 2 * compounds}
    skipped = {"unreadable": 0, "crosses": 0, "too many contours": 0}
    for i in order:
        if all(len(found[k]) >= want[k] for k in want):
            break
        path = files[int(i)]
        try:
            icon = read_icon(path, n, MAX_CONTOURS)
        except (ValueError, OSError):
            skipped["unreadable"] += 1
            continue
        if isinstance(icon, str):
            skipped[icon] += 1
            continue
        if len(found[icon.compound]) < want[icon.compound]:
            found[icon.compound].append(icon)
    for kind, count in want.items():
        if len(found[kind]) < count:
            raise RuntimeError(f"{set_name}: only {len(found[kind])} usable "
                               f"{'compound' if kind else 'single'} icons, {count} wanted")

    def pairs(icons: list[Icon]) -> list[Pair]:
        return [Pair(set_name, icons[k], icons[k + 1]) for k in range(0, len(icons) - 1, 2)]

    return pairs(found[False]), pairs(found[True]), skipped
