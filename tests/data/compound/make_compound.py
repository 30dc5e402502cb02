"""Write the raster files of tests/data/compound (the SVGs are hand-written).

Run: python tests/data/compound/make_compound.py
"""

from pathlib import Path

from PIL import Image, ImageDraw

HERE = Path(__file__).resolve().parent


def two_blobs() -> Image.Image:
    """A ring (a disc with a hole), a rectangle with a square hole, a small disc inside
    the ring's hole, and one speck of noise below the minimum area."""
    im = Image.new("L", (240, 160), 255)
    d = ImageDraw.Draw(im)
    d.ellipse((10, 10, 110, 110), fill=0)
    d.ellipse((30, 30, 90, 90), fill=255)
    d.ellipse((52, 52, 68, 68), fill=0)
    d.rectangle((140, 30, 220, 140), fill=0)
    d.rectangle((160, 60, 200, 100), fill=255)
    d.point((5, 150), fill=0)
    return im


def main() -> None:
    two_blobs().save(HERE / "two_blobs.png")


if __name__ == "__main__":
    main()
