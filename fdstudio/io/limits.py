"""The size caps every importer enforces, in one place (docs/robustness.md lists them).

A file past a cap is refused with a one-line message naming the cap, before the work
that the cap protects is done: bytes are counted before parsing, image dimensions are
read from the header before any pixel is decoded, and SVG ``<use>`` expansion is counted
before svgelements walks the tree. The caps are generous for real icons, logos, scans
and letters, and small enough that a hostile file costs at most a second or two and a
few hundred megabytes.
"""

from __future__ import annotations

from fdstudio.core import MAX_POINTS, MAX_SAMPLES

__all__ = [
    "MAX_POINTS",
    "MAX_SAMPLES",
    "frame_budget_problem",
    "largest_frames",
    "DEFAULT_IMPORT_N",
    "MAX_SVG_BYTES",
    "MAX_SVG_ELEMENTS",
    "MAX_SVG_DEPTH",
    "MAX_SVG_SEGMENTS",
    "MAX_SVG_OUTLINES",
    "SVG_DENSE_SAMPLES",
    "SVG_DENSE_TOTAL",
    "SVG_MIN_DENSE_SAMPLES",
    "MAX_SVG_TRANSFORM_CHARS",
    "MAX_SVG_TRANSFORM_TOTAL",
    "MAX_SVG_CSS_CHARS",
    "SVG_TIME_BUDGET_S",
    "MAX_COORDINATE",
    "MAX_IMAGE_BYTES",
    "MAX_IMAGE_PIXELS",
    "WORK_IMAGE_PIXELS",
    "IMAGE_MIN_AREA_FRACTION",
    "MAX_IMAGE_CONTOURS",
    "MAX_IMAGE_TRACE_PIXELS",
    "MAX_GLYPH_CHARS",
    "GLYPH_PIXEL_SIZE",
    "describe",
]

#: ``MAX_SAMPLES``: most samples (frames × vertices, Q + 1 times N) any sequence may
#: hold, defined once in the engine (``fdstudio.core.valid``, which refuses the same
#: requests) and imported here: the CLI's ``MAX_SAMPLES`` is this value; a project, an
#: autosave or an example asking for more is refused when it is read, before anything is
#: allocated.

#: The vertex count an imported outline gets when the caller names none (the CLI's
#: ``load_shape`` then brings it to the N asked for).
DEFAULT_IMPORT_N = 256

# -- SVG ---------------------------------------------------------------------------
#: Largest SVG file read (bytes). Real icons and logos are kilobytes.
MAX_SVG_BYTES = 16 * 1024 * 1024
#: Largest element count after every ``<use>`` is expanded: a "use bomb" (each group
#: using the previous one ten times) has no DTD but grows exponentially, so the
#: expanded size is counted on the raw tree before svgelements inlines anything.
MAX_SVG_ELEMENTS = 100_000
#: Deepest element nesting, ``<use>`` chains included (svgelements walks the tree
#: with nested generators; Python's recursion limit is about 1000).
MAX_SVG_DEPTH = 200
#: Most path segments over the whole file, counted on the raw ``d`` text before
#: svgelements parses it (its parse costs about 25 µs a segment: 100,000 take 2.5 s).
MAX_SVG_SEGMENTS = 100_000
#: Most closed outlines offered for picking.
MAX_SVG_OUTLINES = 10_000
#: Largest coordinate magnitude accepted (after transforms). Real drawings stay far
#: below; beyond it, squares in areas and spectra would overflow double precision.
MAX_COORDINATE = 1e15
#: Dense samples per outline on curved segments (lines keep their exact corners),
#: before the outline is resampled to N by arc length.
SVG_DENSE_SAMPLES = 8192
#: Dense samples over the whole file: with many outlines each gets a share of this
#: (never fewer than SVG_MIN_DENSE_SAMPLES), so 9,000 circles cost tens of megabytes,
#: not 9,000 × 8,192 complex samples (1.2 GB).
SVG_DENSE_TOTAL = 2_097_152
SVG_MIN_DENSE_SAMPLES = 256
#: Longest ``transform`` (and gradient/pattern transform) attribute: svgelements parses
#: nested ``matrix(matrix(…`` superlinearly (140 KB took 18 s); real ones are short.
MAX_SVG_TRANSFORM_CHARS = 2048
#: Most transform text over the whole file (attributes and CSS ``transform:`` values):
#: 2,000 elements of 2 KB nested ``matrix(`` each took 5 s of parsing.
MAX_SVG_TRANSFORM_TOTAL = 1024 * 1024
#: Most CSS text (all ``<style>`` elements, and each ``style`` attribute): svgelements'
#: CSS parsing is superlinear (a 7 MB ``<style>`` took more than 90 s).
MAX_SVG_CSS_CHARS = 256 * 1024
#: CPU-time budget of one SVG import (``time.thread_time``, so a busy machine or an
#: import in a worker thread is not penalised): the caps above keep svgelements' parse
#: short; this bounds whatever they do not foresee, in seconds.
SVG_TIME_BUDGET_S = 10.0

# -- raster images -----------------------------------------------------------------
#: Largest image file read (bytes).
MAX_IMAGE_BYTES = 64 * 1024 * 1024
#: Largest image (width × height) decoded. Pillow's own decompression-bomb guard is set
#: to this value while we open a file and its warning is turned into an error, so a
#: header claiming 100000 × 100000 is refused before a pixel is decoded.
MAX_IMAGE_PIXELS = 50_000_000
#: Images larger than this are reduced (area-averaging, aspect kept) before
#: thresholding and tracing: a silhouette's outline needs no more, and the contour
#: stays sub-pixel accurate at the reduced size.
WORK_IMAGE_PIXELS = 4_194_304

#: The smallest component or hole a compound image import keeps, as a fraction of the
#: image's area (0.1 %): specks of scanning noise stay out; ``#min=`` changes it.
IMAGE_MIN_AREA_FRACTION = 0.001
#: Most contours (components and holes) a compound image import traces: each costs a
#: contour trace, and a drawing of more is noise (raise the minimum area).
MAX_IMAGE_CONTOURS = 2_000
#: Most pixels a compound image import traces, over the bounding boxes of all its
#: components and holes (each is traced in its own box): nested shapes, rings within
#: rings, make the boxes overlap; 83 concentric contours of a 1000 × 1000 image took
#: 5.8 s before boxes were capped. 16 Mpx is a few seconds.
MAX_IMAGE_TRACE_PIXELS = 4 * WORK_IMAGE_PIXELS

# -- glyphs ------------------------------------------------------------------------
#: Longest text turned into an outline ("a letter or short word").
MAX_GLYPH_CHARS = 32
#: Pixel size the glyph is drawn at: large, so Qt's flattening of the font's Bézier
#: curves is fine-grained before resampling to N.
GLYPH_PIXEL_SIZE = 400


def largest_frames(n: int) -> int:
    """The largest Q such that (Q + 1) frames of ``n`` vertices fit in :data:`MAX_SAMPLES`."""
    return max(MAX_SAMPLES // max(int(n), 1) - 1, 0)


def frame_budget_problem(frames: int, n: int) -> str | None:
    """None if Q = ``frames`` steps of ``n`` vertices fit in the budget, else one line
    saying by how much and what would fit (for dialogs, the CLI and project errors)."""
    samples = (int(frames) + 1) * int(n)
    if samples <= MAX_SAMPLES:
        return None
    return (f"Q = {frames:,} frames of N = {n:,} vertices is {samples:,} samples, above the "
            f"budget of {MAX_SAMPLES:,} (frames × vertices); at N = {n:,} at most "
            f"Q = {largest_frames(n):,} fits")


def describe() -> list[tuple[str, str]]:
    """The caps as (name, human value) rows, for docs and the About box."""
    mib = 1024 * 1024
    return [
        ("vertices per shape", f"{MAX_POINTS:,}"),
        ("samples per sequence ((Q + 1) × N)", f"{MAX_SAMPLES:,}"),
        ("SVG file size", f"{MAX_SVG_BYTES // mib} MiB"),
        ("SVG elements after <use> expansion", f"{MAX_SVG_ELEMENTS:,}"),
        ("SVG nesting depth", f"{MAX_SVG_DEPTH}"),
        ("SVG path segments", f"{MAX_SVG_SEGMENTS:,}"),
        ("SVG closed outlines", f"{MAX_SVG_OUTLINES:,}"),
        ("SVG transform attribute", f"{MAX_SVG_TRANSFORM_CHARS:,} characters"),
        ("SVG transforms, whole file", f"{MAX_SVG_TRANSFORM_TOTAL // 1024} KiB"),
        ("SVG CSS (<style> and style=)", f"{MAX_SVG_CSS_CHARS // 1024} KiB"),
        ("SVG dense samples, whole file", f"{SVG_DENSE_TOTAL:,}"),
        ("SVG import time", f"{SVG_TIME_BUDGET_S:g} s"),
        ("SVG coordinate magnitude (after transforms)", f"{MAX_COORDINATE:.0e}"),
        ("image file size", f"{MAX_IMAGE_BYTES // mib} MiB"),
        ("image pixels (width × height)", f"{MAX_IMAGE_PIXELS:,}"),
        ("image pixels traced (larger are reduced)", f"{WORK_IMAGE_PIXELS:,}"),
        ("image contours traced (components and holes)", f"{MAX_IMAGE_CONTOURS:,}"),
        ("image pixels traced for contours (their boxes)", f"{MAX_IMAGE_TRACE_PIXELS:,}"),
        ("glyph text length", f"{MAX_GLYPH_CHARS} characters"),
    ]
