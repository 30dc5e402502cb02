"""Raster silhouettes (PNG, JPEG, BMP, TIFF): threshold, largest component, outer contour.

Pillow decodes (restricted to those four formats, so no other plugin — EPS with its
Ghostscript call among them — ever runs), scikit-image does the rest:

1. grayscale in [0, 1]; transparent pixels count as white paper;
2. a threshold, Otsu's by default (``skimage.filters.threshold_otsu``), adjustable;
   the foreground is the dark side (ink on paper) or, with ``invert``, the light side;
   ``invert=None`` decides from the image border: the class most border pixels
   belong to is the background;
3. the largest 8-connected foreground component (``skimage.measure.label``), its holes
   filled (holes are ignored);
4. its outer contour at sub-pixel accuracy: ``skimage.measure.find_contours`` at the
   threshold on the grayscale values of that component alone, padded by one pixel so
   a shape touching the border still closes — anti-aliased edges give sub-pixel
   positions, a pure black-and-white image gives the pixel-edge midpoints;
5. y flipped up, run counter-clockwise (an image has no direction of its own; this is
   the maths positive sense, as the presets run), resampled to N by arc length.

Compound import (:func:`trace_compound`, issue 12): every component above a minimum area
(default 0.1 % of the image) with the holes it encloses, each boundary traced as in step
4 within its own bounding box; the work is capped (``MAX_IMAGE_CONTOURS`` contours,
``MAX_IMAGE_TRACE_PIXELS`` pixels of boxes) so nested rings cannot make it slow.

Safety: bytes and pixel counts are capped (:mod:`fdstudio.io.limits`); Pillow's
decompression-bomb guard is set to ``MAX_IMAGE_PIXELS`` while a file is opened and its
warning is an error, so a header claiming 100000 × 100000 pixels is refused before any
pixel is decoded; images above ``WORK_IMAGE_PIXELS`` are reduced before tracing.
"""

from __future__ import annotations

import io
import os
import warnings
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from . import limits
from .outline import Outline, ShapeImportError, display_name, finish, one_line, read_capped

__all__ = ["ImageError", "GrayImage", "FORMATS", "read_gray", "otsu", "auto_invert", "foreground",
           "trace", "trace_compound", "min_area_pixels", "load_image"]

#: Pillow format names accepted (and no other decoder is tried).
FORMATS = ("PNG", "JPEG", "BMP", "TIFF")


class ImageError(ShapeImportError):
    """An image that cannot be imported; one line, naming the file."""


@dataclass(frozen=True)
class GrayImage:
    """A decoded image ready for thresholding.

    ``gray`` is float (H, W) in [0, 1], row 0 at the top; ``scale`` is how many source
    pixels one ``gray`` pixel spans (1 unless the image was reduced); ``size`` is the
    source (width, height); ``name`` names the file in messages.
    """

    gray: np.ndarray
    size: tuple[int, int]
    scale: float
    name: str
    format: str = ""


@contextmanager
def _bomb_guard():
    from PIL import Image

    old = Image.MAX_IMAGE_PIXELS
    Image.MAX_IMAGE_PIXELS = limits.MAX_IMAGE_PIXELS
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # e.g. "Corrupt EXIF data": not the user's concern
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            yield
    finally:
        Image.MAX_IMAGE_PIXELS = old


def _to_gray(img) -> np.ndarray:
    """Float grayscale in [0, 1] from any Pillow mode; transparency over white."""
    from PIL import Image

    if img.mode == "P":
        img = img.convert("RGBA" if "transparency" in img.info else "RGB")
    if img.mode in ("I", "I;16", "I;16B", "I;16L", "I;16N", "F"):
        a = np.asarray(img, dtype=np.float32)
        if not np.all(np.isfinite(a)):
            a = np.nan_to_num(a, nan=0.0, posinf=0.0, neginf=0.0)
        lo, hi = float(a.min()), float(a.max())
        return (a - lo) / (hi - lo) if hi > lo else np.zeros_like(a)
    if img.mode in ("RGBA", "LA", "RGBa", "La", "PA"):
        img = img.convert("RGBA")
        white = Image.new("RGBA", img.size, (255, 255, 255, 255))
        img = Image.alpha_composite(white, img)
    img = img.convert("L")
    return np.asarray(img, dtype=np.float32) / 255.0


def _reduction(w: int, h: int) -> int:
    """The smallest whole factor bringing w × h to at most WORK_IMAGE_PIXELS."""
    f = max(1, int(np.ceil(np.sqrt(w * h / limits.WORK_IMAGE_PIXELS))))
    while (w // f) * (h // f) > limits.WORK_IMAGE_PIXELS:
        f += 1
    return f


def _block_mean(gray: np.ndarray, f: int) -> np.ndarray:
    """Area-average ``f`` × ``f`` blocks (the ragged last row/column is dropped)."""
    h, w = (gray.shape[0] // f) * f, (gray.shape[1] // f) * f
    return gray[:h, :w].reshape(h // f, f, w // f, f).mean(axis=(1, 3))


def read_gray(source: str | os.PathLike | bytes, name: str | None = None) -> GrayImage:
    """Decode an image file to grayscale (reduced when above ``WORK_IMAGE_PIXELS``).

    Raises
    ------
    ImageError with one line naming the file.
    """
    from PIL import Image

    where = display_name(source, name)
    if isinstance(source, bytes | bytearray | memoryview):
        data = bytes(source)
        if not data:
            raise ImageError(f"{where}: the file is empty")
        if len(data) > limits.MAX_IMAGE_BYTES:
            raise ImageError(f"{where}: file too large ({len(data):,} bytes; the limit for "
                             f"images is {limits.MAX_IMAGE_BYTES:,})")
    else:
        data = read_capped(source, limits.MAX_IMAGE_BYTES, ImageError, "image")
    try:
        with _bomb_guard():
            img: Image.Image = Image.open(io.BytesIO(data), formats=FORMATS)
            w, h = img.size
            if w <= 0 or h <= 0:
                raise ImageError(f"{where}: the image has no pixels ({w} × {h})")
            if w * h > limits.MAX_IMAGE_PIXELS:
                raise ImageError(f"{where}: image too large ({w:,} × {h:,} pixels; the limit "
                                 f"is {limits.MAX_IMAGE_PIXELS:,} pixels)")
            fmt = img.format or ""
            factor = _reduction(w, h)
            if factor > 1 and fmt == "JPEG":
                img.draft("L", (max(w // factor, 1), max(h // factor, 1)))
            img.load()
            factor = _reduction(*img.size)
            if factor > 1 and img.mode in ("L", "RGB", "RGBA", "LA", "I", "F"):
                img = img.reduce(factor)  # in C, before the float copy
            gray = _to_gray(img)
            factor = _reduction(gray.shape[1], gray.shape[0])
            if factor > 1:
                gray = _block_mean(gray, factor)
            gray = np.asarray(gray, dtype=np.float64)
    except ImageError:
        raise
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise ImageError(f"{where}: image too large, refused before decoding (a possible "
                         f"decompression bomb; the limit is {limits.MAX_IMAGE_PIXELS:,} pixels)"
                         ) from None
    except Image.UnidentifiedImageError:
        raise ImageError(f"{where}: not an image in a supported format "
                         f"({', '.join(FORMATS)})") from None
    except MemoryError:
        raise ImageError(f"{where}: not enough memory to decode the image") from None
    except Exception as exc:  # truncated/corrupt data: OSError, SyntaxError, struct.error …
        raise ImageError(f"{where}: cannot decode the image ({type(exc).__name__}: "
                         f"{one_line(exc)[:160]})") from None
    if gray.ndim != 2 or gray.size == 0:
        raise ImageError(f"{where}: the image has no pixels")
    return GrayImage(gray, (int(w), int(h)), w / max(gray.shape[1], 1), where, fmt)


def otsu(image: GrayImage) -> float:
    """Otsu's threshold of the image (``skimage.filters.threshold_otsu``).

    Raises
    ------
    ImageError when the image has a single colour.
    """
    from skimage.filters import threshold_otsu

    g = image.gray
    lo, hi = float(g.min()), float(g.max())
    if hi - lo < 1e-6:
        raise ImageError(f"{image.name}: the image is a single colour; there is no shape "
                         "to trace")
    return float(threshold_otsu(g))


def auto_invert(image: GrayImage, threshold: float) -> bool:
    g = image.gray
    border = np.concatenate((g[0], g[-1], g[:, 0], g[:, -1]))
    dark_border = np.count_nonzero(border <= threshold)
    return bool(dark_border > border.size / 2)  # dark background: the light side is the shape


def foreground(image: GrayImage, threshold: float, invert: bool) -> np.ndarray:
    """The boolean foreground mask: dark pixels (gray <= t), or light ones with invert."""
    return image.gray > threshold if invert else image.gray <= threshold


def _largest_component(mask: np.ndarray) -> tuple[np.ndarray, int]:
    from skimage.measure import label

    labels, count = label(mask, connectivity=2, return_num=True)
    if count == 0:
        return np.zeros_like(mask), 0
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    best = int(np.argmax(sizes))
    return labels == best, int(sizes[best])


_SQUARE = np.ones((3, 3), bool)


def _edge_level(s: np.ndarray, comp: np.ndarray, fallback: float) -> float:
    """The grey level where the edge lies: a pixel half covered by the shape, i.e.
    midway between the shape's grey and the background's grey near it.

    Both are medians taken a little away from the edge (anti-aliased pixels span about
    one pixel): inside, the component eroded twice; outside, the band two to four
    pixels beyond it. A multi-level image (a dark shape on a grey card on white) thus
    gets the edge against its own local background.
    """
    from scipy.ndimage import binary_dilation, binary_erosion

    inner = binary_erosion(comp, structure=_SQUARE, iterations=2)
    if not inner.any():
        inner = comp
    near = binary_dilation(comp, structure=_SQUARE, iterations=1)
    band = binary_dilation(comp, structure=_SQUARE, iterations=4) & ~near
    if not band.any():
        band = ~comp
    if not band.any() or not inner.any():
        return fallback
    return 0.5 * (float(np.median(s[inner])) + float(np.median(s[band])))


def _resolve(image: GrayImage, threshold: float | None, invert: bool | None
             ) -> tuple[float, bool]:
    t = otsu(image) if threshold is None else float(threshold)
    if not np.isfinite(t):
        raise ImageError(f"{image.name}: the threshold must be a finite number")
    inv = auto_invert(image, t) if invert is None else bool(invert)
    return t, inv


def _outer_contour(s: np.ndarray, comp: np.ndarray, fallback: float) -> np.ndarray | None:
    """The outer boundary of the region ``comp`` (no holes) at sub-pixel accuracy, as
    x right, y up pixel coordinates of ``s`` (None when nothing closed is found).

    ``s`` is the grey field with the shape's side high.
    """
    from scipy.ndimage import binary_dilation
    from skimage.measure import find_contours

    # the level set of the grey values, restricted to this component: sub-pixel edges
    level = _edge_level(s, comp, fallback)
    # clamping keeps exactly the component's pixels above the level, so the contour is
    # this component's whatever the level, and anti-aliased edges keep their sub-pixel
    # information
    eps = 1e-6
    field = np.where(comp, np.maximum(s, level + eps), np.minimum(s, level - eps))
    ring = binary_dilation(comp, structure=_SQUARE)
    field = np.where(ring, field, level - 1.0)
    field = np.pad(field, 1, constant_values=level - 1.0)
    contours = find_contours(field, level, fully_connected="high")
    best = None
    best_area = 0.0
    for c in contours:
        if len(c) < 4:
            continue
        z = (c[:, 1] - 1.0) - 1j * (c[:, 0] - 1.0)  # (row, col) -> x right, y up
        a = abs(float(0.5 * np.imag(np.conj(z) * np.roll(z, -1)).sum()))
        if a > best_area:
            best, best_area = z, a
    if best is None or best_area <= 0:
        return None
    return best


def trace(image: GrayImage, threshold: float | None = None, invert: bool | None = None
          ) -> Outline:
    """The outer contour of the largest foreground component, sub-pixel, y up, CCW.

    Parameters
    ----------
    image : from :func:`read_gray`.
    threshold : in [0, 1]; None: Otsu's.
    invert : False: dark is the shape; True: light is the shape; None: decided from the
        border (see the module docstring).

    Returns
    -------
    Outline in source-pixel units (x right, y up, origin at the top-left corner).
    """
    from scipy.ndimage import binary_fill_holes

    t, inv = _resolve(image, threshold, invert)
    mask = foreground(image, t, inv)
    comp, pixels = _largest_component(mask)
    if pixels == 0:
        raise ImageError(f"{image.name}: nothing is on the {'light' if inv else 'dark'} side "
                         f"of the threshold {t:.3f}")
    if pixels < 3:
        raise ImageError(f"{image.name}: the largest shape is only {pixels} pixel(s)")
    comp = binary_fill_holes(comp)
    s = image.gray if inv else 1.0 - image.gray
    best = _outer_contour(s, comp, t if inv else 1.0 - t)
    if best is None:
        raise ImageError(f"{image.name}: no closed outline could be traced")
    z = best
    if z.size > 1 and z[-1] == z[0]:
        z = z[:-1]
    z = z * image.scale
    o = Outline(z, f"component of {pixels:,} px")
    if o.orientation < 0:
        from fdstudio.core import reverse

        o = Outline(reverse(z), o.label)
    return o


def min_area_pixels(image: GrayImage, min_area: tuple[str, float] | None) -> float:
    """The minimum area of a component or hole in the traced image's pixels.

    ``min_area``: None (the default, ``limits.IMAGE_MIN_AREA_FRACTION`` of the image),
    ``("fraction", f)`` of the image's area, or ``("px", n)`` source pixels. Never below
    3 pixels (a smaller speck has no outline).
    """
    h, w = image.gray.shape
    if min_area is None:
        px = limits.IMAGE_MIN_AREA_FRACTION * h * w
    else:
        kind, value = min_area
        if kind == "fraction":
            px = float(value) * h * w
        elif kind == "px":
            px = float(value) / (image.scale ** 2)  # source pixels -> traced pixels
        else:
            raise ValueError(f"unknown minimum-area kind {kind!r}")
    return max(px, 3.0)


def _crop(sl: tuple[slice, slice], shape: tuple[int, ...], margin: int
          ) -> tuple[slice, slice]:
    return tuple(slice(max(a.start - margin, 0), min(a.stop + margin, n))
                 for a, n in zip(sl, shape, strict=True))  # type: ignore[return-value]


def trace_compound(image: GrayImage, threshold: float | None = None,
                   invert: bool | None = None, min_area: tuple[str, float] | None = None,
                   notes: list[str] | None = None) -> list[Outline]:
    """Every foreground component above the minimum area, with its holes (issue 12).

    Components are 8-connected foreground regions (``skimage.measure.label``), holes the
    4-connected background regions each encloses. Each boundary is traced at sub-pixel
    accuracy as :func:`trace` traces its one outline (the grey level set at the edge's
    own half level, on the region alone). Components and holes smaller than the minimum
    area (:func:`min_area_pixels`; default 0.1 % of the image) are left out — with a
    note counting them — so scanning noise and JPEG specks do not become contours.

    Returns
    -------
    Outlines in source-pixel units (x right, y up, origin at the top-left corner), in
    the order of the components' first pixels (raster order), each component's holes
    after it; ``hole`` says which are holes; outers counter-clockwise, holes clockwise.

    Raises
    ------
    ImageError : nothing on the shape's side, nothing above the minimum area, or more
        than ``limits.MAX_IMAGE_CONTOURS`` contours.
    """
    from scipy.ndimage import binary_fill_holes, find_objects
    from skimage.measure import label

    from fdstudio.core import reverse

    t, inv = _resolve(image, threshold, invert)
    mask = foreground(image, t, inv)
    labels, count = label(mask, connectivity=2, return_num=True)
    if count == 0:
        raise ImageError(f"{image.name}: nothing is on the {'light' if inv else 'dark'} side "
                         f"of the threshold {t:.3f}")
    least = min_area_pixels(image, min_area)
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    kept = np.flatnonzero(sizes >= least)
    if sizes.max() < 3:  # as the single-outline trace says it
        raise ImageError(f"{image.name}: the largest shape is only {int(sizes.max())} pixel(s)")
    if kept.size == 0:
        biggest = int(sizes.max()) * image.scale ** 2
        raise ImageError(f"{image.name}: no shape reaches the minimum area ({least:,.0f} px; "
                         f"the largest is {biggest:,.0f} px)")
    cap = limits.MAX_IMAGE_CONTOURS
    if kept.size > cap:
        raise ImageError(f"{image.name}: {kept.size:,} shapes reach the minimum area, more "
                         f"than the {cap:,} traced; raise the minimum area (e.g. #min=1%)")
    small = int(count - kept.size)
    s = image.gray if inv else 1.0 - image.gray
    fallback = t if inv else 1.0 - t
    slices = find_objects(labels)
    margin = 6  # the edge level looks up to 4 pixels beyond a region, plus the ring
    crops = [_crop(slices[k - 1], labels.shape, margin) for k in kept]
    # each region is traced in its bounding box: nested shapes (rings in rings) make the
    # boxes overlap, and the work grows with their total area, so it is capped first
    work_cap = limits.MAX_IMAGE_TRACE_PIXELS
    work = sum((a.stop - a.start) * (b.stop - b.start) for a, b in crops)
    out: list[Outline] = []
    small_holes = 0
    for k, sl in zip(kept, crops, strict=True):
        if work > work_cap:
            raise ImageError(f"{image.name}: the shapes are nested too deeply to trace (their "
                             f"boxes cover more than {work_cap:,} px); raise the minimum area "
                             "or use #largest")
        comp = labels[sl] == k
        filled = binary_fill_holes(comp)
        z = _outer_contour(s[sl], filled, fallback)
        if z is None:
            continue
        found = [(z, False, sl)]
        gaps, n_gaps = label(filled & ~comp, connectivity=1, return_num=True)
        if n_gaps:
            gap_sizes = np.bincount(gaps.ravel())
            gap_slices = find_objects(gaps)
            for g in range(1, n_gaps + 1):
                if gap_sizes[g] < least:
                    small_holes += 1
                    continue
                gs = _crop(gap_slices[g - 1], gaps.shape, margin)
                work += (gs[0].stop - gs[0].start) * (gs[1].stop - gs[1].start)
                hz = _outer_contour(1.0 - s[sl][gs], gaps[gs] == g, 1.0 - fallback)
                if hz is not None:
                    hsl = (slice(sl[0].start + gs[0].start, 0), slice(sl[1].start + gs[1].start, 0))
                    found.append((hz, True, hsl))
        for zz, hole, at in found:
            if zz.size > 1 and zz[-1] == zz[0]:
                zz = zz[:-1]
            zz = (zz + complex(at[1].start, -at[0].start)) * image.scale
            text = f"hole in a component of {int(sizes[k]):,} px" if hole else \
                f"component of {int(sizes[k]):,} px"
            o = Outline(zz, text, hole=hole)
            if (o.orientation < 0) != hole:
                o = Outline(reverse(zz), o.label, hole=hole)
            out.append(o)
            if len(out) > cap:
                raise ImageError(f"{image.name}: more than {cap:,} contours (holes "
                                 "included); raise the minimum area (e.g. #min=1%)")
    if not out:
        raise ImageError(f"{image.name}: no closed outline could be traced")
    if notes is not None and (small or small_holes):
        notes.append(f"{image.name}: {small:,} shape(s) and {small_holes:,} hole(s) below the "
                     f"minimum area ({least * image.scale ** 2:,.0f} px) left out")
    return out


def load_image(source: str | os.PathLike | bytes, n: int | None = None,
               threshold: float | None = None, invert: bool | None = None,
               normalize: bool = True, name: str | None = None) -> np.ndarray:
    """The silhouette of an image as N vertices equally spaced by arc length.

    Parameters
    ----------
    source : a path or the file's bytes.
    n : the vertex count (default ``limits.DEFAULT_IMPORT_N``).
    threshold, invert : see :func:`trace`.
    normalize : centre and scale to unit size (see :mod:`fdstudio.io.outline`).
    name : how to name the file in messages.

    Raises
    ------
    ImageError with one line naming the file.
    """
    where = display_name(source, name)
    image = read_gray(source, name)
    outline = trace(image, threshold, invert)
    return finish(outline.points, n, where, ImageError, normalize)
