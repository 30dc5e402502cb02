"""The animated SVG and the Lottie file played in a real browser, against the PNG export.

Headless Chromium (Debian's ``chromium``) screenshots

- the animated SVG, inline in a page that pauses its SMIL clock and sets it to a time
  (``svg.pauseAnimations(); svg.setCurrentTime(t)``), at several frames;
- the Lottie file played by lottie-web (the npm package, ``npm ci`` from
  tests/npm/package-lock.json into a cache folder on first use) and stopped at frame q
  (``anim.goToAndStop(q, true)``).

Each screenshot is compared with the PNG export's ``frames_q.png``. Chromium (Skia) and
Qt antialias edges differently, so pixels are not equal; the comparison is on *filled*
pixels (those nearer the drawing's colours than the background) and asks two things:

1. every pixel where the two disagree lies within 1 px of the PNG's outline — a
   rasteriser difference moves an edge by less than a pixel (coverage rounding at the
   50 % threshold), while a wrong frame, a wrong view or a wrong size moves whole strips
   of pixels several pixels from any edge;
2. IoU ≥ 0.97: a 256 px frame has about 800 outline pixels against 25 000 filled ones,
   so disagreeing on even a quarter of the outline pixels keeps IoU above 0.99; 0.97
   leaves room for stroke joins, and a neighbouring frame scores well below it (checked,
   so the test can tell frames apart). Measured (Chromium 156, lottie-web 5): IoU
   0.998-0.999 with no pixel off the outline for every frame checked, 0.82-0.93 against
   the next frame; mean absolute difference 0.1-0.4 of 255.

Skipped, with the reason, when Chromium is not installed (``.ci/run`` installs it) or
npm cannot fetch lottie-web.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from scipy import ndimage

from fdstudio import core
from fdstudio.io import anim_svg, sprites
from fdstudio.io import lottie as lottie_writer

SIZE = 256
FPS = 12
OPTIONS = {"size": SIZE, "fill": "#4682b4", "stroke": "#1b1b1b", "stroke_width": 2,
           "fps": FPS}
FRAMES_CHECKED = (0, 3, 6, 9, 12)
BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")

#: The options the PNG export shares with this format (the reference takes no others).
DRAWING = ("size", "width", "height", "margin", "fill", "stroke", "stroke_width", "background",
           "fill_rule", "first", "last", "step")


def png_reference(path, frames, options) -> None:
    """The PNG sequence export of the same frames and drawing options (``path_0000.png``…),
    through the writer registry, as ``fdstudio export -o path`` writes it."""
    try:  # before the format table, importing the exporters registers them
        from fdstudio.io import export_formats  # noqa: F401
    except ImportError:
        pass
    from fdstudio import io

    io.write_frames(path, frames, options={k: v for k, v in options.items() if k in DRAWING})


pytestmark = [
    pytest.mark.skipif(BROWSER is None, reason="Chromium is not installed (Debian package "
                       "chromium; .ci/run installs it)"),
    pytest.mark.slow,  # each over 5 s on the 2-core machine (make test-fast skips them)
]


@pytest.fixture(scope="module")
def frames() -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, 12, "hfs")


@pytest.fixture(scope="module")
def pngs(frames, tmp_path_factory) -> list[np.ndarray]:
    folder = tmp_path_factory.mktemp("png")
    png_reference(folder / "frames.png", frames, OPTIONS)
    return [np.asarray(Image.open(folder / f"frames_{q:04d}.png").convert("RGB"))
            for q in range(frames.shape[0])]


def screenshot(page: Path, out: Path, profile: Path) -> np.ndarray:
    """A headless Chromium screenshot of a local page, SIZE×SIZE CSS px at scale 1."""
    cmd = [BROWSER, "--headless", "--no-sandbox", "--disable-gpu",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--no-first-run", "--hide-scrollbars", "--force-device-scale-factor=1",
           "--allow-file-access-from-files", "--virtual-time-budget=3000",
           f"--user-data-dir={profile}", f"--screenshot={out}",
           f"--window-size={SIZE},{SIZE}", page.as_uri()]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120,
                          env={**os.environ, "HOME": str(profile)})
    assert out.is_file(), f"chromium wrote no screenshot: {proc.stderr[-2000:]}"
    img = np.asarray(Image.open(out).convert("RGB"))
    assert img.shape == (SIZE, SIZE, 3), img.shape
    return img


def filled(img: np.ndarray) -> np.ndarray:
    """Pixels nearer the drawing than the white background: more than half of the fill's
    smallest channel distance from white (steelblue's red: 255 − 70 = 185)."""
    return (255 - img.astype(int)).max(axis=2) > 185 // 2


def compare(shot: np.ndarray, png: np.ndarray) -> tuple[float, int]:
    """IoU of filled pixels, and how many disagreeing pixels lie more than 1 px from the
    PNG's outline."""
    a, b = filled(shot), filled(png)
    iou = (a & b).sum() / max((a | b).sum(), 1)
    outline = b ^ ndimage.binary_erosion(b)
    near = ndimage.binary_dilation(outline, structure=np.ones((3, 3), bool), iterations=1)
    far = int(((a ^ b) & ~near).sum())
    return float(iou), far


def check_against_pngs(shots: dict[int, np.ndarray], pngs: list[np.ndarray]) -> None:
    for q, shot in shots.items():
        iou, far = compare(shot, pngs[q])
        assert far == 0 and iou >= 0.97, f"frame {q}: IoU {iou:.4f}, {far} pixels off edges"
        other = q + 3 if q + 3 < len(pngs) else q - 3
        wrong_iou, wrong_far = compare(shot, pngs[other])
        assert wrong_iou < 0.97 and wrong_far > 0, f"frame {q} also matches frame {other}"


def svg_page(page: Path, svg: str, t: float) -> Path:
    """A page showing ``svg`` inline with its SMIL clock paused at ``t`` seconds."""
    body = svg.split("?>", 1)[1]  # inline: drop the XML declaration
    page.write_text(
        "<!doctype html><html><head><style>html,body{margin:0;padding:0;overflow:hidden}"
        "svg{display:block}</style></head><body>" + body +
        "<script>const s=document.querySelector('svg');s.pauseAnimations();"
        f"s.setCurrentTime({t});</script></body></html>", encoding="utf-8")
    return page


def lottie_page(page: Path, data: str, player: Path, q: int) -> Path:
    """A page playing the Lottie JSON ``data`` with lottie-web, stopped at frame ``q``."""
    page.write_text(
        "<!doctype html><html><head><style>html,body{margin:0;padding:0;overflow:hidden}"
        f"#a{{width:{SIZE}px;height:{SIZE}px}}</style>"
        f'<script src="{player.as_uri()}"></script></head><body><div id="a"></div>'
        f"<script>const anim=lottie.loadAnimation({{container:document.getElementById('a'),"
        f"renderer:'svg',loop:false,autoplay:false,animationData:{data}}});"
        f"anim.goToAndStop({q},true);</script></body></html>", encoding="utf-8")
    return page


def test_animated_svg_in_chromium(frames, pngs, tmp_path):
    svg = anim_svg.build_anim_svg(frames, OPTIONS)
    shots = {}
    for q in FRAMES_CHECKED:
        t = (q + 0.5) / FPS  # discrete: frame q is shown from q/fps to (q+1)/fps
        page = svg_page(tmp_path / f"svg{q}.html", svg, t)
        shots[q] = screenshot(page, tmp_path / f"svg{q}.png", tmp_path / "profile")
    check_against_pngs(shots, pngs)


def test_linear_animated_svg_passes_through_the_frames(frames, pngs, tmp_path):
    svg = anim_svg.build_anim_svg(frames, {**OPTIONS, "calc": "linear"})
    shots = {}
    for q in (2, 7):
        page = svg_page(tmp_path / f"lin{q}.html", svg, q / FPS)  # linear: frame q at q/fps
        shots[q] = screenshot(page, tmp_path / f"lin{q}.png", tmp_path / "profile")
    check_against_pngs(shots, pngs)


NPM = Path(__file__).resolve().parents[1] / "npm"


@pytest.fixture(scope="module")
def lottie_web() -> Path:
    """lottie-web's player script: ``npm ci`` from tests/npm/package-lock.json, once per
    version of that lock, into a cache folder named after the lock's hash."""
    npm = shutil.which("npm")
    if npm is None:
        pytest.skip("npm is not installed (Debian packages nodejs npm; .ci/run installs them)")
    lock = (NPM / "package-lock.json").read_bytes()
    root = Path(os.environ.get("FDSTUDIO_NPM_CACHE",
                               Path.home() / ".cache" / "fdstudio-tests" / "npm"))
    cache = root / hashlib.sha256(lock).hexdigest()[:16]
    script = cache / "node_modules" / "lottie-web" / "build" / "player" / "lottie.min.js"
    if not script.is_file():
        cache.mkdir(parents=True, exist_ok=True)
        for name in ("package.json", "package-lock.json"):
            shutil.copyfile(NPM / name, cache / name)
        proc = subprocess.run([npm, "ci", "--no-audit", "--no-fund", "--prefix", str(cache)],
                              capture_output=True, text=True, timeout=300)
        if proc.returncode != 0 or not script.is_file():
            pytest.skip(f"npm could not install lottie-web: {proc.stderr.strip()[-300:]}")
    return script


def test_lottie_in_lottie_web(frames, pngs, lottie_web, tmp_path):
    data = lottie_writer.lottie_text(frames, OPTIONS)
    assert json.loads(data)["op"] == 13
    shots = {}
    for q in FRAMES_CHECKED:
        page = lottie_page(tmp_path / f"lottie{q}.html", data, lottie_web, q)
        shots[q] = screenshot(page, tmp_path / f"lottie{q}.png", tmp_path / "profile")
    check_against_pngs(shots, pngs)


# -- a compound shape: holes ---------------------------------------------------------
def compound_frames() -> tuple[np.ndarray, dict]:
    """A ring (outer counter-clockwise, hole clockwise) beside a disc, the hole growing
    and the disc moving over 7 frames; the layout as the writers take it."""
    t = np.arange(7)[:, None] / 6
    outer = 2.0 * np.exp(2j * np.pi * np.arange(64) / 64)
    hole = (0.6 + 0.8 * t) * np.exp(-2j * np.pi * np.arange(48) / 48) + 0.3j * t
    disc = 4.0 + 2j * t + 0.8 * np.exp(2j * np.pi * np.arange(40) / 40)
    z = np.concatenate([np.broadcast_to(outer, (7, 64)), hole, disc], axis=1)
    return z, {"offsets": [0, 64, 112, 152], "holes": [False, True, False]}


@pytest.fixture(scope="module")
def compound_refs(tmp_path_factory) -> list[np.ndarray]:
    """The compound frames drawn by Qt (the sprite sheet's frames, non-zero rule)."""
    z, layout = compound_frames()
    folder = tmp_path_factory.mktemp("compound")
    sprites.write_sprites(folder / "c.sprites.png", z, None,
                          {**OPTIONS, **layout, "padding": 0, "columns": 1})
    sheet = np.asarray(Image.open(folder / "c.sprites.png").convert("RGB"))
    return [sheet[q * SIZE : (q + 1) * SIZE] for q in range(z.shape[0])]


def test_compound_holes_stay_empty(compound_refs):
    """The reference itself: the hole shows the background, the ring is filled."""
    ref = compound_refs[3]
    assert filled(ref).mean() > 0.1
    centre = SIZE // 2
    hole_centre = ref[centre - 5 : centre + 5]  # the hole (radius 1.0 at q = 3) is empty
    assert not filled(hole_centre[:, 70:80]).any()


def test_compound_animated_svg_in_chromium(compound_refs, tmp_path):
    z, layout = compound_frames()
    svg = anim_svg.build_anim_svg(z, {**OPTIONS, **layout})
    shots = {q: screenshot(svg_page(tmp_path / f"c{q}.html", svg, (q + 0.5) / FPS),
                           tmp_path / f"c{q}.png", tmp_path / "profile") for q in (0, 3, 6)}
    check_against_pngs(shots, compound_refs)


def test_compound_lottie_in_lottie_web(compound_refs, lottie_web, tmp_path):
    z, layout = compound_frames()
    data = lottie_writer.lottie_text(z, {**OPTIONS, **layout})
    shots = {q: screenshot(lottie_page(tmp_path / f"c{q}.html", data, lottie_web, q),
                           tmp_path / f"c{q}.png", tmp_path / "profile") for q in (0, 3, 6)}
    check_against_pngs(shots, compound_refs)
