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
           "trace", "load_image"]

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
            img = Image.open(io.BytesIO(data), formats=FORMATS)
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
    from scipy.ndimage import binary_dilation, binary_fill_holes
    from skimage.measure import find_contours

    t, inv = _resolve(image, threshold, invert)
    mask = foreground(image, t, inv)
    comp, pixels = _largest_component(mask)
    if pixels == 0:
        raise ImageError(f"{image.name}: nothing is on the {'light' if inv else 'dark'} side "
                         f"of the threshold {t:.3f}")
    if pixels < 3:
        raise ImageError(f"{image.name}: the largest shape is only {pixels} pixel(s)")
    comp = binary_fill_holes(comp)
    # the level set of the grey values, restricted to this component: sub-pixel edges
    s = image.gray if inv else 1.0 - image.gray
    level = _edge_level(s, comp, t if inv else 1.0 - t)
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
