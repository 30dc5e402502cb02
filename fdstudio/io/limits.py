"""The size caps every importer enforces, and the budgets of every sequence and export,
in one place (docs/robustness.md lists them).

A file past a cap is refused with a one-line message naming the cap, before the work
that the cap protects is done: bytes are counted before parsing, image dimensions are
read from the header before any pixel is decoded, and SVG ``<use>`` expansion is counted
before svgelements walks the tree. The caps are generous for real icons, logos, scans
and letters, and small enough that a hostile file costs at most a second or two and a
few hundred megabytes.

The output budgets (issue 24) are refused from the numbers of a request — frames,
vertices, contours, keys, pixels — before anything is allocated, and were chosen by
measuring: every request they accept peaks under 2 GiB of memory (the figures are in
docs/robustness.md, "Output budgets"). The CLI, the Python export driver and the GUI's
widgets all import them from here.
"""

from __future__ import annotations

from fdstudio.core import MAX_POINTS, MAX_SAMPLES

__all__ = [
    "MAX_POINTS",
    "MAX_SAMPLES",
    "MAX_FRAMES",
    "MAX_KEYS",
    "MAX_EXPORT_FRAMES",
    "MAX_CONTOURS",
    "AUTO_MAX_SAMPLES",
    "TEXT_MAX_SAMPLES",
    "TEXT_FORMATS",
    "MAX_SIDE",
    "MAX_PAGE_PIXELS",
    "FRAME_PIXELS",
    "frame_budget_problem",
    "largest_frames",
    "request_problem",
    "output_problem",
    "output_limits",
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

# -- sequences and exports (issue 24) -----------------------------------------------
#: ``MAX_SAMPLES``: most samples (frames × vertices, Q + 1 times N) any sequence may
#: hold, defined once in the engine (``fdstudio.core.valid``, which refuses the same
#: requests) and imported here: 2**24, i.e. 256 MiB for each complex array of frames or
#: descriptors. Interpolating holds up to three such arrays at once and an ``.npz``
#: export writes frames and descriptors, so the largest sequence peaks at about 1.2 GB
#: (2**26, the budget before issue 24, took 4.3 GB). The CLI's ``MAX_SAMPLES`` is this
#: value; a project, an autosave or an example asking for more is refused when it is
#: read, before anything is allocated.
#: Most steps Q of one segment: the CLI's ``--frames`` (each count), the timeline's Q
#: spin box and a project's ``frames``.
MAX_FRAMES = 100_000
#: Most keys of one animation: the CLI's ``--key`` shapes and a project's keys.
MAX_KEYS = 1000
#: Most frames one export writes (any format: a sequence is that many files): Q + 1 of
#: the longest segment; a longer animation is exported with a step or a range.
MAX_EXPORT_FRAMES = MAX_FRAMES + 1
#: Most contours of one shape in an interpolation: matching costs (contours of A) ×
#: (contours of B) × 32 complex samples (2,000 against 2,000 took 1.3 GB).
MAX_CONTOURS = 1000
#: Most samples ``auto`` searches over: it interpolates and scores up to 60 candidates
#: (12 a contour pair, every one kept for compound shapes), so its budget is smaller
#: than :data:`MAX_SAMPLES`: 2**18 samples take at most about 25 s (1,000 contours).
AUTO_MAX_SAMPLES = 2**18
#: Most samples (frames written × vertices) of the formats that spell out every vertex:
#: those built whole in memory as one document (Lottie: about 230 bytes a sample for its
#: JSON tree; animated SVG; contact sheets as SVG or PDF), and the vertex data written as
#: text, streamed but slow (JSON: 112 s of CPU for 2**24 samples, 1.6 GB; CSV about a
#: third of that).
TEXT_MAX_SAMPLES = 2**22
#: The formats :data:`TEXT_MAX_SAMPLES` applies to.
TEXT_FORMATS = frozenset({"lottie", "anim-svg", "sheet-svg", "sheet-pdf", "json", "csv"})
#: Largest image width and height, in pixels (the ``width``, ``height`` and ``size``
#: options, the export dialog's spin boxes). PNG frames are encoded in bands of rows, so
#: a 16384² frame costs its QImage (1 GiB) and little more.
MAX_SIDE = 16384
#: Largest page of a contact sheet or a sprite sheet, in pixels (16384²: 1 GiB of RGBA).
MAX_PAGE_PIXELS = MAX_SIDE * MAX_SIDE
#: Largest frame (width × height) of the formats whose encoder holds several copies of a
#: frame: Pillow's GIF quantisation about 11 bytes a pixel besides the drawing (4096²:
#: 0.3 GB), ffmpeg's H.264 encoder (libx264, its lookahead) about 180 bytes a pixel
#: (2048²: 1.0 GB, 4096²: 3.3 GB).
FRAME_PIXELS: dict[str, int] = {"gif": 8192 * 8192, "mp4": 2048 * 2048}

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


def largest_frames(n: int, auto: bool = False) -> int:
    """The largest Q such that (Q + 1) frames of ``n`` vertices fit in :data:`MAX_SAMPLES`
    (``auto``: in :data:`AUTO_MAX_SAMPLES`)."""
    budget = AUTO_MAX_SAMPLES if auto else MAX_SAMPLES
    return max(budget // max(int(n), 1) - 1, 0)


def frame_budget_problem(frames: int, n: int, auto: bool = False) -> str | None:
    """None if Q = ``frames`` steps of ``n`` vertices fit in the budget (``auto``: auto's
    smaller one), else one line saying by how much and what would fit (for dialogs, the
    CLI and project errors)."""
    budget = AUTO_MAX_SAMPLES if auto else MAX_SAMPLES
    samples = (int(frames) + 1) * int(n)
    if samples <= budget:
        return None
    what = "auto's budget" if auto else "the budget"
    return (f"Q = {frames:,} frames of N = {n:,} vertices is {samples:,} samples, above "
            f"{what} of {budget:,} (frames × vertices); at N = {n:,} at most "
            f"Q = {largest_frames(n, auto):,} fits")


def _sides(pixels: int) -> str:
    side = int(pixels ** 0.5)
    return f"{pixels:,} pixels ({side} × {side})" if side * side == pixels \
        else f"{pixels:,} pixels"


def request_problem(frames: int, n: int | None = None, *, keys: int = 2,
                    contours: int = 1, auto: bool = False) -> str | None:
    """None if a sequence of Q = ``frames`` steps in all fits every budget, else one line.

    Checked from the numbers alone, before anything is loaded or allocated: ``n`` None
    (the vertex count not known yet) takes the fewest vertices a shape can have (3), so
    a request that cannot fit at any N is refused at once. ``keys`` and ``contours``
    (the most of any key) are checked against :data:`MAX_KEYS` and
    :data:`MAX_CONTOURS`; ``auto`` against :data:`AUTO_MAX_SAMPLES`.
    """
    if keys > MAX_KEYS:
        return f"{keys:,} keys; an animation holds at most {MAX_KEYS:,}"
    if contours > MAX_CONTOURS:
        return (f"a shape of {contours:,} contours; an interpolation takes at most "
                f"{MAX_CONTOURS:,} (matching compares every contour with every other)")
    if n is not None:
        return frame_budget_problem(frames, n, auto)
    budget = AUTO_MAX_SAMPLES if auto else MAX_SAMPLES
    if (int(frames) + 1) * 3 <= budget:
        return None
    what = "auto's budget" if auto else "the budget"
    return (f"Q = {frames:,} frames is more than any shape fits: at the fewest vertices "
            f"(N = 3) at most Q = {largest_frames(3, auto):,} fit {what} of {budget:,} "
            f"samples (frames × vertices)")


def output_problem(fmt: str, frames: int, n: int | None = None,
                   width: int | None = None, height: int | None = None) -> str | None:
    """None if writing ``frames`` frames of ``n`` vertices at ``width`` × ``height`` in
    format ``fmt`` (a key of :data:`fdstudio.io.formats.FORMATS`) fits its budget, else
    one line saying which limit and what fits. ``n`` or the size None: not checked."""
    if frames > MAX_EXPORT_FRAMES:
        return (f"this export writes {frames:,} frames; one export writes at most "
                f"{MAX_EXPORT_FRAMES:,} (export fewer: a larger step, or first/last)")
    for side, name in ((width, "width"), (height, "height")):
        if side is not None and not 1 <= side <= MAX_SIDE:
            return f"the image {name} must be from 1 to {MAX_SIDE:,} pixels, got {side:,}"
    cap = FRAME_PIXELS.get(fmt)
    if cap is not None and width is not None and height is not None and width * height > cap:
        return (f"{fmt.upper()} frames are at most {_sides(cap)} (the encoder's memory "
                f"grows with the frame), and {width:,} × {height:,} is {width * height:,}; "
                f"use a smaller size")
    if fmt in TEXT_FORMATS and n is not None and frames * n > TEXT_MAX_SAMPLES:
        return (f"{frames:,} frames of {n:,} vertices is {frames * n:,} samples, above the "
                f"{TEXT_MAX_SAMPLES:,} this format writes (every vertex as text); write "
                f"fewer frames (a step) or vertices (--points), or .npz")
    return None


def output_limits(fmt: str) -> str:
    """The budgets of format ``fmt`` in words, for ``--help`` and tooltips ("" if none)."""
    rows = []
    cap = FRAME_PIXELS.get(fmt)
    if cap is not None:
        rows.append(f"frames of at most {_sides(cap)}")
    if fmt in ("sheet-png", "sheet-pdf", "sheet-svg", "sprites"):
        rows.append(f"a page of at most {_sides(MAX_PAGE_PIXELS)}")
    if fmt in TEXT_FORMATS:
        rows.append(f"at most {TEXT_MAX_SAMPLES:,} samples (frames × vertices)")
    return "; ".join(rows)


def describe() -> list[tuple[str, str]]:
    """The caps as (name, human value) rows, for docs and the About box."""
    mib = 1024 * 1024
    return [
        ("vertices per shape", f"{MAX_POINTS:,}"),
        ("samples per sequence ((Q + 1) × N)", f"{MAX_SAMPLES:,}"),
        ("steps Q of one segment", f"{MAX_FRAMES:,}"),
        ("keys of one animation", f"{MAX_KEYS:,}"),
        ("frames one export writes", f"{MAX_EXPORT_FRAMES:,}"),
        ("contours of one shape (interpolated)", f"{MAX_CONTOURS:,}"),
        ("samples auto searches over", f"{AUTO_MAX_SAMPLES:,}"),
        ("samples of the formats spelling out every vertex (Lottie, animated SVG, SVG/PDF "
         "sheets, JSON, CSV)",
         f"{TEXT_MAX_SAMPLES:,}"),
        ("image width and height", f"{MAX_SIDE:,} pixels"),
        ("contact-sheet and sprite-sheet page", _sides(MAX_PAGE_PIXELS)),
        *((f"{key.upper()} frame", _sides(px)) for key, px in FRAME_PIXELS.items()),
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
