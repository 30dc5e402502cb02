"""Write the test corpus: small valid SVG/image files and the hostile files (issue 6).

Run from the repository root: ``python tests/data/make_corpus.py``. The output is
committed; the script is kept so every file can be explained and remade. Files that
would be large (a million points, an SVG past the size cap) are made at test time in a
temporary folder instead.
"""

from __future__ import annotations

import io
import json
import struct
import zipfile
import zlib
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

HERE = Path(__file__).resolve().parent
VALID = HERE / "valid"
HOSTILE = HERE / "hostile"

SVG_NS = 'xmlns="http://www.w3.org/2000/svg"'


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    crc = zlib.crc32(kind + data) & 0xFFFFFFFF
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)


def png_claiming(width: int, height: int, payload: bytes = b"\x00" * 64) -> bytes:
    """A PNG whose header claims ``width`` × ``height`` 8-bit gray pixels."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr)
            + _png_chunk(b"IDAT", zlib.compress(payload)) + _png_chunk(b"IEND", b""))


def png_deflate_bomb(side: int) -> bytes:
    """A real, complete gray PNG of side × side white pixels: tiny file, big image."""
    row = b"\x00" + b"\xff" * side
    comp = zlib.compressobj(9)
    body = b"".join(comp.compress(row) for _ in range(side)) + comp.flush()
    ihdr = struct.pack(">IIBBBBB", side, side, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + _png_chunk(b"IDAT", body)
            + _png_chunk(b"IEND", b""))


def bmp_claiming(width: int, height: int) -> bytes:
    """A 24-bit BMP header claiming width × height, with almost no pixel data."""
    header = struct.pack("<2sIHHI", b"BM", 54 + 16, 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, width, height, 1, 24, 0, 0, 2835, 2835, 0, 0)
    return header + info + b"\x00" * 16


def _image_bytes(img: Image.Image, fmt: str, **kw) -> bytes:
    b = io.BytesIO()
    img.save(b, fmt, **kw)
    return b.getvalue()


def silhouette(size=(160, 120), hole=True) -> Image.Image:
    """A dark, anti-aliased blob with a hole and a small second blob, on white."""
    big = Image.new("L", (size[0] * 4, size[1] * 4), 255)
    d = ImageDraw.Draw(big)
    d.ellipse((40, 40, 400, 420), fill=0)
    d.rectangle((300, 200, 560, 300), fill=0)
    if hole:
        d.ellipse((140, 160, 220, 240), fill=255)
    d.ellipse((560, 40, 620, 100), fill=0)  # a smaller, separate component
    return big.resize(size, Image.Resampling.LANCZOS)


def valid_files() -> dict[str, bytes]:
    svg_all = f"""<?xml version="1.0" encoding="UTF-8"?>
<svg {SVG_NS} xmlns:xlink="http://www.w3.org/1999/xlink" width="200mm" height="100mm"
     viewBox="0 0 200 100">
  <defs><path id="tri" d="M0 0 L10 0 L5 8 Z"/></defs>
  <g transform="translate(100 50) rotate(15)">
    <path id="big" d="M -60 -30 h 40 q 10 0 10 10 t 10 10 c 5 0 10 5 10 10 s 0 10 -10 10
                     a 15 10 30 0 1 -30 0 A 10 10 0 1 0 -60 10 v -20 z"/>
  </g>
  <rect x="5" y="5" width="20" height="10" rx="3" transform="skewX(10)"/>
  <circle cx="180" cy="20" r="8"/>
  <ellipse cx="180" cy="80" rx="12" ry="6"/>
  <polygon points="10,90 30,90 20,70"/>
  <polyline points="40,90 60,90 50,75 40,90"/>
  <polyline points="70,90 90,90 80,75" fill="none" stroke="black"/>
  <line x1="0" y1="0" x2="10" y2="10"/>
  <use xlink:href="#tri" transform="translate(150 60) scale(2)"/>
  <g style="display:none"><circle cx="50" cy="50" r="100"/></g>
</svg>
"""
    svg_ring = f"""<svg {SVG_NS} viewBox="0 0 100 100">
  <path fill-rule="evenodd" d="M50 5 A45 45 0 1 1 49.99 5 Z M50 30 A20 20 0 1 0 50.01 30 Z"/>
</svg>
"""
    svg_cw = f"""<svg {SVG_NS} viewBox="0 0 10 10"><path d="M0 0 L10 0 L10 10 L0 10 Z"/></svg>
"""
    svg_ccw = f"""<svg {SVG_NS} viewBox="0 0 10 10"><path d="M0 0 L0 10 L10 10 L10 0 Z"/></svg>
"""
    files = {
        "shapes.svg": svg_all.encode(),
        "ring.svg": svg_ring.encode(),
        "square_cw.svg": svg_cw.encode(),
        "square_ccw.svg": svg_ccw.encode(),
    }
    sil = silhouette()
    files["silhouette.png"] = _image_bytes(sil, "PNG")
    files["silhouette.jpg"] = _image_bytes(sil.convert("RGB"), "JPEG", quality=90)
    files["silhouette.bmp"] = _image_bytes(sil.convert("RGB"), "BMP")
    files["silhouette.tif"] = _image_bytes(sil, "TIFF")
    inv = Image.eval(sil, lambda v: 255 - v)
    files["silhouette_light_on_dark.png"] = _image_bytes(inv, "PNG")
    rgba = Image.new("RGBA", (80, 60), (0, 0, 0, 0))
    ImageDraw.Draw(rgba).polygon([(10, 50), (70, 50), (40, 5)], fill=(200, 30, 30, 255))
    files["triangle_alpha.png"] = _image_bytes(rgba, "PNG")
    square = Image.new("1", (40, 40), 1)
    ImageDraw.Draw(square).rectangle((10, 10, 29, 29), fill=0)
    files["square_1bit.png"] = _image_bytes(square, "PNG")
    g16 = Image.fromarray((np.fromfunction(
        lambda r, c: ((r - 30) ** 2 + (c - 30) ** 2 > 400) * 60000, (60, 60))).astype(np.uint16))
    files["disc_16bit.png"] = _image_bytes(g16, "PNG")
    files["square.csv"] = b"x,y\n0,0\n1,0\n1,1\n0,1\n"
    return files


def hostile_files() -> dict[str, bytes]:
    laughs = ['<!ENTITY lol "lol">'] + [
        f'<!ENTITY lol{i} "{("&lol" + (str(i - 1) if i > 1 else "") + ";") * 10}">'
        for i in range(1, 10)
    ]
    billion = ('<?xml version="1.0"?>\n<!DOCTYPE svg [\n' + "\n".join(laughs)
               + f'\n]>\n<svg {SVG_NS}><text>&lol9;</text></svg>\n')
    xxe = (f'<?xml version="1.0"?>\n<!DOCTYPE svg [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>'
           f'\n<svg {SVG_NS}><text>&xxe;</text><path d="M0 0 L1 0 L0 1 Z"/></svg>\n')
    xxe16 = ('<?xml version="1.0" encoding="UTF-16"?>\n<!DOCTYPE svg [<!ENTITY x SYSTEM '
             f'"file:///etc/passwd">]>\n<svg {SVG_NS}><text>&x;</text></svg>\n').encode("utf-16")
    param = (f'<?xml version="1.0"?>\n<!DOCTYPE svg [<!ENTITY % remote SYSTEM '
             f'"http://127.0.0.1:9/evil.dtd"> %remote;]>\n<svg {SVG_NS}/>\n')
    doctype_only = ('<?xml version="1.0"?>\n<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" '
                    '"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">\n'
                    f'<svg {SVG_NS}><path d="M0 0 L1 0 L0 1 Z"/></svg>\n')
    use_bomb = [f'<svg {SVG_NS} xmlns:xlink="http://www.w3.org/1999/xlink"><defs>',
                '<path id="u0" d="M0 0 L1 0 L0 1 Z"/>']
    for i in range(1, 12):
        uses = "".join(f'<use xlink:href="#u{i - 1}"/>' for _ in range(10))
        use_bomb.append(f'<g id="u{i}">{uses}</g>')
    use_bomb.append('</defs><use xlink:href="#u11"/></svg>')
    cycle = (f'<svg {SVG_NS}><g id="a"><path d="M0 0 L1 0 L0 1 Z"/><use href="#b"/></g>'
             '<g id="b"><use href="#a"/></g></svg>')
    deep = f"<svg {SVG_NS}>" + "<g>" * 1000 + '<path d="M0 0 L1 0 L0 1 Z"/>' + "</g>" * 1000 \
        + "</svg>"
    files: dict[str, bytes] = {
        "svg_billion_laughs.svg": billion.encode(),
        "svg_external_entity.svg": xxe.encode(),
        "svg_external_entity_utf16.svg": xxe16,
        "svg_parameter_entity.svg": param.encode(),
        "svg_doctype_public.svg": doctype_only.encode(),
        "svg_use_bomb.svg": "".join(use_bomb).encode(),
        "svg_use_cycle.svg": cycle.encode(),
        "svg_deep_nesting.svg": deep.encode(),
        # strokes without fill: open, so nothing to import (a filled open path would be
        # closed implicitly, as SVG fills it)
        "svg_open_paths_only.svg": (f'<svg {SVG_NS}><g fill="none" stroke="black">'
                                    '<path d="M0 0 L10 0 L10 10"/>'
                                    '<polyline points="0,0 5,5 9,0"/><line x2="4" y2="4"/>'
                                    '</g></svg>').encode(),
        "svg_empty.svg": b"",
        "svg_truncated.svg": valid_files()["shapes.svg"][:300],
        "svg_not_utf8.svg": f'<svg {SVG_NS}><title>caf\xe9</title></svg>'.encode("latin-1"),
        "svg_wrong_root.svg": b"<html><body><svg/></body></html>",
        "svg_binary_garbage.svg": bytes(range(256)) * 4,
        "svg_nan_coordinates.svg": (f'<svg {SVG_NS}><path d="M nan nan L 1 0 L 0 1 Z"/>'
                                    '</svg>').encode(),
        "svg_overflow_coordinates.svg": (f'<svg {SVG_NS}><path transform="scale(1e300)" '
                                         'd="M0 0 L 1e300 0 L 0 1e300 Z"/></svg>').encode(),
        "svg_two_points.svg": f'<svg {SVG_NS}><path d="M0 0 L5 5 Z"/></svg>'.encode(),
        "svg_zero_area.svg": f'<svg {SVG_NS}><path d="M0 0 L5 0 L10 0 Z"/></svg>'.encode(),
        "svg_external_image.svg": (f'<svg {SVG_NS} xmlns:xlink="http://www.w3.org/1999/xlink">'
                                   '<image xlink:href="file:///etc/passwd" width="9" '
                                   'height="9"/></svg>').encode(),
        "svg_no_shapes.svg": f'<svg {SVG_NS}><text x="1" y="1">hello</text></svg>'.encode(),
        "svg_redos_points.svg": (f'<svg {SVG_NS}><polygon points="0 0 {"9" * 5000} x 5 5"/>'
                                 '</svg>').encode(),
        "svg_huge_coordinates.svg": (f'<svg {SVG_NS}><path d="M0 0 L1e200 0 L0 1e200 Z"/>'
                                     '</svg>').encode(),
        "svg_bad_path_data.svg": f'<svg {SVG_NS}><path d="M 0 0 L Q Z z 9e9999"/></svg>'.encode(),
        # raster
        "png_bomb_100000x100000.png": png_claiming(100_000, 100_000),
        "png_bomb_8000x8000.png": png_claiming(8_000, 8_000),
        "png_deflate_bomb_7000x7000.png": png_deflate_bomb(7_000),
        "png_empty.png": b"",
        "png_truncated.png": valid_files()["silhouette.png"][:200],
        "png_header_only.png": b"\x89PNG\r\n\x1a\n",
        "png_zero_size.png": png_claiming(0, 0),
        "png_garbage.png": b"this is not an image at all\n" * 10,
        "png_blank_white.png": _image_bytes(Image.new("L", (50, 50), 255), "PNG"),
        "png_one_dark_pixel.png": _image_bytes(_one_pixel(), "PNG"),
        "gif_renamed.png": _image_bytes(silhouette(), "GIF"),
        "eps_renamed.png": b"%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 0 0 10 10\nshowpage\n",
        "jpg_truncated.jpg": valid_files()["silhouette.jpg"][:400],
        "bmp_bomb_60000x60000.bmp": bmp_claiming(60_000, 60_000),
        "tif_garbage.tif": b"II*\x00" + b"\xff" * 60,
        # points (the CLI's loaders, through io.shapes)
        "csv_nan.csv": b"x,y\n0,0\n1,nan\n1,1\n",
        "csv_inf.csv": b"0 0\n1 0\ninf 1\n",
        "csv_two_distinct.csv": b"0,0\n1,1\n0,0\n1,1\n",
        "csv_not_utf8.csv": "x,y\n0,0\n1,0\n\xe9,1\n".encode("latin-1"),
        "csv_empty.csv": b"",
        "csv_words.csv": b"hello world\nthis is not numbers\n",
        "npy_object_pickle.npy": _npy_object(),
        "npy_truncated.npy": _npy_bytes(np.arange(20.0).reshape(10, 2))[:90],
        "npy_wrong_shape.npy": _npy_bytes(np.zeros((4, 3))),
        "npy_strings.npy": _npy_bytes(np.array(["a", "b", "c"])),
        "npy_bad_header_tokenize.npy": _npy_bad_header(b"{'descr': '<f8', 'fortran_order': "
                                                       b"False, 'shape': (3, 2), "),
        "npy_bad_header_keys.npy": _npy_bad_header(b"{B'descr': '<f8', 'fortran_order': "
                                                   b"False, 'shape': (3, 2), }"),
        "npy_bad_header_syntax.npy": _npy_bad_header(b"{'descr': ',f8', 'fortran_order': "
                                                     b"False, 'shape': (3, 2), }"),
        "csv_huge_coordinates.csv": b"0,0\n1e200,0\n0,1e200\n",
        "json_nan.json": b"[[0, 0], [1, NaN], [1, 1]]",
        "json_wrong_type.json": b'{"points": "abc"}',
        "json_truncated.json": b'{"points": [[0, 0], [1, 0], [1,',
        "json_deep_nesting.json": b"[" * 100_000 + b"]" * 100_000,
        "json_not_utf8.json": b'[[0, 0], [1, 0], [1, 1]] "\xff\xfe"',
        "npz_zip_bomb.npz": _npz_bomb(),
        # compound layouts (issue 12): offsets that do not rise, a negative contour number
        "npz_bad_offsets.npz": _npz_bytes(frames=np.zeros((1, 8), complex) + np.arange(8),
                                          offsets=np.array([0, 5, 3, 8]),
                                          holes=np.zeros(3, bool)),
        "csv_bad_contour.csv": b"contour,x,y\n0,0,0\n0,1,0\n-1,0,1\n",
    }
    files.update(project_files())
    files.update(second_round_files())
    return files


def second_round_files() -> dict[str, bytes]:
    """Issue 11: superlinear SVG parsing, untrusted sizes, long integers (small enough to
    commit; the multi-megabyte cases are made at test time by tests/io/test_io_hostile.py)."""
    tri = 'd="M0 0 L10 0 L0 10 Z"'
    nine = "9" * 5000
    square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]

    def svg(body: str) -> bytes:
        return f"<svg {SVG_NS}>{body}</svg>\n".encode()

    def dump(doc) -> bytes:
        return json.dumps(doc).encode()

    return {
        "svg_nested_matrix_transform.svg": svg(f'<path transform="{"matrix(" * 20_000}" '
                                               f"{tri}/>"),
        "svg_long_transform_chain.svg": svg(f'<path transform="{"rotate(1) " * 1000}" {tri}/>'),
        "svg_long_gradient_transform.svg": svg(
            f'<linearGradient id="g" gradientTransform="{"scale(1) " * 500}"/>'
            f'<path fill="url(#g)" {tri}/>'),
        "svg_style_300k.svg": svg("<style>" + "a{fill:red}" * 28_000 + f"</style><path {tri}/>"),
        "svg_style_attribute_300k.svg": svg(f'<path style="{"fill:red;" * 33_000}" {tri}/>'),
        "json_huge_integer.json": f"[[0, 0], [{nine}, 0], [0, 1]]".encode(),
        "json_frames_huge_integer.json": f'{{"frames": [[[0, 0], [1, 0], [0, {nine}]]]}}'
        .encode(),
        "csv_long_line.csv": b"x,y\n0,0\n1,0\n" + b"," * 100_000 + b"\n0,1\n",
        "project_frames_budget.fdstudio": dump(_project(
            settings={"mode": "hfs", "frames": 100_000, "common_n": 262_144})),
        "project_frames_budget_shapes.fdstudio": dump(_project(
            settings={"mode": "linear", "frames": 100_000, "common_n": 2048})),
        "project_common_n_huge.fdstudio": dump(_project(
            settings={"mode": "hfs", "frames": 4, "common_n": 10**9})),
        "project_nu_1e30.fdstudio": dump(_project(settings={"mode": "cast", "frames": 4,
                                                            "nu": 10**30})),
        "project_ratio_1e308.fdstudio": dump(_project(settings={"mode": "hfs", "frames": 4,
                                                                "ratio": 1e308})),
        "project_fps_huge.fdstudio": dump(_project(view={"fps": 1e12})),
        "project_curve_range_huge.fdstudio": dump(_project(view={"curve_range": [[-1e300, 1],
                                                                                 [0, 1]]})),
        "project_huge_integer.fdstudio": dump(_project()).replace(
            b'"frames": 4', b'"frames": ' + nine.encode()),
        "project_huge_integer_vertex.fdstudio": dump(_project(shapes={
            "start": square, "end": square})).replace(b"[1.0, 0.0]", f"[{nine}, 0]".encode(),
                                                      1),
    }


def _project(**changes) -> dict:
    """A valid project document (as JSON data) with ``changes`` applied."""
    square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    doc = {"format": "fdstudio", "version": 1, "active": "start", "frame": 0,
           "selected_k": 1, "settings": {"mode": "hfs", "frames": 4}, "view": {},
           "shapes": {"start": square, "end": square[::-1]}}
    doc.update(changes)
    return doc


def project_files() -> dict[str, bytes]:
    def dump(doc) -> bytes:
        return json.dumps(doc).encode()

    good = dump(_project())
    square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    return {
        "project_unknown_version.fdstudio": dump(_project(version=99)),
        "project_version_text.fdstudio": dump(_project(version="one")),
        "project_wrong_format.fdstudio": dump(_project(format="something-else")),
        "project_empty.fdstudio": b"",
        "project_truncated.fdstudio": good[: len(good) // 2],
        "project_not_utf8.fdstudio": good.replace(b'"view": {}', b'"view": {"caf\xe9": 1}'),
        "project_not_json.fdstudio": b"format = fdstudio\nversion = 1\n",
        "project_list.fdstudio": b"[1, 2, 3]",
        "project_nan.fdstudio": good.replace(b"[1.0, 1.0]", b"[NaN, 1.0]", 1),
        "project_infinity.fdstudio": good.replace(b"[1.0, 1.0]", b"[1e999, 1.0]", 1),
        "project_two_points.fdstudio": dump(_project(shapes={"start": square[:2] * 3,
                                                             "end": square})),
        "project_shapes_text.fdstudio": dump(_project(shapes={"start": "abc", "end": square})),
        "project_missing_end.fdstudio": dump(_project(shapes={"start": square})),
        "project_bad_settings.fdstudio": dump(_project(settings={"mode": "warp"})),
        "project_unknown_field.fdstudio": dump(_project(exec="import os")),
        "project_deep_nesting.fdstudio": b'{"format": "fdstudio", "view": ' + b"[" * 100_000
        + b"]" * 100_000 + b"}",
        "project_binary.fdstudio": bytes(range(256)) * 8,
        "project_newline_in_key.fdstudio": dump(_project(settings={"mode\nQ": 1})),
        "project_huge_coordinates.fdstudio": dump(_project(shapes={
            "start": [[0, 0], [1e200, 0], [0, 1e200]], "end": square})),
    }


def _one_pixel() -> Image.Image:
    img = Image.new("L", (30, 30), 255)
    img.putpixel((15, 15), 0)
    return img


def _npy_bytes(a: np.ndarray, allow_pickle: bool = False) -> bytes:
    b = io.BytesIO()
    np.save(b, a, allow_pickle=allow_pickle)
    return b.getvalue()


def _npy_bad_header(header: bytes) -> bytes:
    """A version-1 .npy whose header dict is damaged (numpy's parser then raises
    tokenize.TokenError, TypeError or SyntaxError rather than ValueError)."""
    header = header + b" " * (118 - len(header)) + b"\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header + b"\x00" * 48


def _npy_object() -> bytes:
    """An object array: loading it with allow_pickle=True would unpickle (run code)."""
    a = np.empty(3, dtype=object)
    a[:] = [1, "two", (3,)]
    return _npy_bytes(a, allow_pickle=True)


def _npz_bytes(**arrays) -> bytes:
    b = io.BytesIO()
    np.savez(b, **arrays)
    return b.getvalue()


def _npz_bomb() -> bytes:
    """An .npz whose one array unpacks to 300 MiB of zeros (a few hundred KiB zipped)."""
    b = io.BytesIO()
    header = b"\x93NUMPY\x01\x00" + _npy_header((64 * 1024 * 1024,))
    with zipfile.ZipFile(b, "w", zipfile.ZIP_DEFLATED) as zf:
        with zf.open("frames.npy", "w", force_zip64=True) as fh:
            fh.write(header)
            block = b"\x00" * (1 << 20)
            for _ in range(300):
                fh.write(block)
    return b.getvalue()


def _npy_header(shape) -> bytes:
    d = repr({"descr": "<f8", "fortran_order": False, "shape": shape}).encode()
    pad = 64 - (10 + len(d) + 1) % 64
    d = d + b" " * pad + b"\n"
    return struct.pack("<H", len(d)) + d


def main() -> None:
    VALID.mkdir(parents=True, exist_ok=True)
    HOSTILE.mkdir(parents=True, exist_ok=True)
    for folder, files in ((VALID, valid_files()), (HOSTILE, hostile_files())):
        for name, data in files.items():
            (folder / name).write_bytes(data)
    print(json.dumps({"valid": len(valid_files()), "hostile": len(hostile_files())}))


if __name__ == "__main__":
    main()
