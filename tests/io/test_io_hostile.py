"""The hostile corpus (tests/data/hostile, made by tests/data/make_corpus.py): every file
gets one clear, one-line error of its loader family's type, with the expected words;
no other exception, no traceback on the CLI (exit 2, one stderr line), and the open
document stays as it was."""

from __future__ import annotations

import io
import os
import re
import subprocess
import sys
import textwrap
import time
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import numpy as np
import pytest

from fdstudio.io import load_shape
from fdstudio.io.glyph import GlyphError
from fdstudio.io.points import InputError
from fdstudio.io.project import ProjectError, load_project
from fdstudio.io.raster import ImageError
from fdstudio.io.svg import SvgError

ROOT = Path(__file__).resolve().parents[2]
HOSTILE = ROOT / "tests" / "data" / "hostile"

DTD = "declares a DTD or entities"
BOMB = "refused before decoding"
FORMAT = "not an image in a supported format"

#: file → (the error type, words the message must contain)
EXPECTED: dict[str, tuple[type[Exception], str]] = {
    # SVG
    "svg_billion_laughs.svg": (SvgError, DTD),
    "svg_external_entity.svg": (SvgError, DTD),
    "svg_external_entity_utf16.svg": (SvgError, DTD),
    "svg_parameter_entity.svg": (SvgError, DTD),
    "svg_doctype_public.svg": (SvgError, DTD),
    "svg_use_bomb.svg": (SvgError, "too many elements once <use> references are expanded"),
    "svg_use_cycle.svg": (SvgError, "reference cycle"),
    "svg_deep_nesting.svg": (SvgError, "nested too deeply"),
    "svg_open_paths_only.svg": (SvgError, "3 path(s) are open"),
    "svg_empty.svg": (SvgError, "the file is empty"),
    "svg_truncated.svg": (SvgError, "not a well-formed XML file"),
    "svg_not_utf8.svg": (SvgError, "not a well-formed XML file"),
    "svg_wrong_root.svg": (SvgError, "not an SVG file (the root element is <html>)"),
    "svg_binary_garbage.svg": (SvgError, "not a well-formed XML file"),
    "svg_nan_coordinates.svg": (SvgError, "no closed outline found"),
    "svg_overflow_coordinates.svg": (SvgError, "not finite"),
    "svg_two_points.svg": (SvgError, "no closed outline found"),
    "svg_zero_area.svg": (SvgError, "no closed outline found"),
    "svg_external_image.svg": (SvgError, "no closed outline found"),
    "svg_no_shapes.svg": (SvgError, "no closed outline found"),
    "svg_bad_path_data.svg": (SvgError, "no closed outline found"),
    "svg_redos_points.svg": (SvgError, "not finite"),
    "svg_huge_coordinates.svg": (SvgError, "coordinates too large"),
    # raster
    "png_bomb_100000x100000.png": (ImageError, BOMB),
    "png_bomb_8000x8000.png": (ImageError, BOMB),
    "png_deflate_bomb_7000x7000.png": (ImageError, "single colour"),
    "png_empty.png": (ImageError, "the file is empty"),
    "png_truncated.png": (ImageError, "cannot decode the image"),
    "png_header_only.png": (ImageError, FORMAT),
    "png_zero_size.png": (ImageError, FORMAT),
    "png_garbage.png": (ImageError, FORMAT),
    "png_blank_white.png": (ImageError, "single colour"),
    "png_one_dark_pixel.png": (ImageError, "only 1 pixel(s)"),
    "gif_renamed.png": (ImageError, FORMAT),
    "eps_renamed.png": (ImageError, FORMAT),
    "jpg_truncated.jpg": (ImageError, "cannot decode the image"),
    "bmp_bomb_60000x60000.bmp": (ImageError, BOMB),
    "tif_garbage.tif": (ImageError, FORMAT),
    # points (the CLI's loaders)
    "csv_nan.csv": (InputError, "not finite"),
    "csv_inf.csv": (InputError, "not finite"),
    "csv_two_distinct.csv": (InputError, "at least 3 distinct vertices"),
    "csv_not_utf8.csv": (InputError, "not UTF-8"),
    "csv_empty.csv": (InputError, "no points"),
    "csv_words.csv": (InputError, "is not a number"),
    "npy_object_pickle.npy": (InputError, "Python objects, which are refused"),
    "npy_truncated.npy": (InputError, "not a valid .npy file"),
    "npy_wrong_shape.npy": (InputError, "got shape (4, 3)"),
    "npy_strings.npy": (InputError, "not numbers"),
    "npy_bad_header_tokenize.npy": (InputError, "not a valid .npy file"),
    "npy_bad_header_keys.npy": (InputError, "not a valid .npy file"),
    "npy_bad_header_syntax.npy": (InputError, "not a valid .npy file"),
    "csv_huge_coordinates.csv": (InputError, "too large"),
    "json_nan.json": (InputError, "not finite"),
    "json_wrong_type.json": (InputError, "list of [x, y] pairs"),
    "json_truncated.json": (InputError, "not valid JSON"),
    "json_deep_nesting.json": (InputError, "nested too deeply"),
    "json_not_utf8.json": (InputError, "not UTF-8"),
    "npz_zip_bomb.npz": (InputError, "unpacks to 300 MiB"),
    "npz_bad_offsets.npz": (InputError, "'offsets' must rise from 0 to N = 8"),
    "csv_bad_contour.csv": (InputError, "line 4: the contour number must be a whole number"),
    # projects
    "project_unknown_version.fdstudio": (ProjectError, "newer FD Studio (schema v99)"),
    "project_version_text.fdstudio": (ProjectError, "schema version must be a whole number"),
    "project_wrong_format.fdstudio": (ProjectError, "not an FD Studio project"),
    "project_empty.fdstudio": (ProjectError, "the file is empty"),
    "project_truncated.fdstudio": (ProjectError, "truncated"),
    "project_not_utf8.fdstudio": (ProjectError, "not UTF-8"),
    "project_not_json.fdstudio": (ProjectError, "damaged"),
    "project_list.fdstudio": (ProjectError, "not a JSON object"),
    "project_nan.fdstudio": (ProjectError, "NaN"),
    "project_infinity.fdstudio": (ProjectError, "not finite"),
    "project_two_points.fdstudio": (ProjectError, "at least 3 distinct vertices"),
    "project_shapes_text.fdstudio": (ProjectError, "list of [x, y] pairs"),
    "project_missing_end.fdstudio": (ProjectError, "end shape is missing"),
    "project_bad_settings.fdstudio": (ProjectError, "unknown mode 'warp'"),
    "project_unknown_field.fdstudio": (ProjectError, "unknown field(s)"),
    "project_deep_nesting.fdstudio": (ProjectError, "nested too deeply"),
    "project_binary.fdstudio": (ProjectError, "not UTF-8"),
    "project_huge_coordinates.fdstudio": (ProjectError, "too large"),
    "project_newline_in_key.fdstudio": (ProjectError, "unknown setting(s)"),
    # -- issue 11: superlinear SVG parsing, untrusted sizes, long integers ----------------
    "svg_nested_matrix_transform.svg": (SvgError, "a transform attribute is too long"),
    "svg_long_transform_chain.svg": (SvgError, "a transform attribute is too long"),
    "svg_long_gradient_transform.svg": (SvgError, "a gradientTransform attribute is too long"),
    "svg_style_300k.svg": (SvgError, "the <style> CSS is too large"),
    "svg_style_attribute_300k.svg": (SvgError, "a style attribute is too long"),
    "json_huge_integer.json": (InputError, "item[1] holds a whole number of 5,000 digits"),
    "json_frames_huge_integer.json": (InputError,
                                      "frames[0][2] holds a whole number of 5,000 digits"),
    "csv_long_line.csv": (InputError, "line 4 is 100,000 characters long"),
    "project_frames_budget.fdstudio": (
        ProjectError, "settings: frames and common_n: Q = 100,000 frames of N = 262,144"),
    "project_frames_budget_shapes.fdstudio": (ProjectError, "at most Q = 8,191 fits"),
    "project_common_n_huge.fdstudio": (ProjectError,
                                       "settings: common_n = 1,000,000,000 is out of range"),
    "project_nu_1e30.fdstudio": (ProjectError, "settings: nu = 1,000,000,000,000"),
    "project_ratio_1e308.fdstudio": (ProjectError, "settings: ratio = 1e+308 is out of range"),
    "project_fps_huge.fdstudio": (ProjectError, "the view state: fps = 1e+12 is out of range"),
    "project_curve_range_huge.fdstudio": (ProjectError,
                                          "the view state: curve_range[0][0] holds -1e+300"),
    "project_huge_integer.fdstudio": (ProjectError,
                                      "settings.frames: a whole number of 5,000 digits"),
    "project_huge_integer_vertex.fdstudio": (
        ProjectError, "shapes.start[1][0]: a whole number of 5,000 digits"),
}

#: known gaps outside the importers, reported to their owners; strict, so a fix shows
#: up as XPASS and the entry is then removed from here
KNOWN_GAPS: dict[str, str] = {}


def _params(names):
    return [pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=KNOWN_GAPS[n]))
            if n in KNOWN_GAPS else n for n in sorted(names)]

GLYPHS: dict[str, str] = {
    "glyph:": "no text",
    "glyph:" + "W" * 200: "too long",
    'glyph:"No Such Font":A': "not installed",
    'glyph:"Unclosed:A': "write the font as",
    "glyph:\x07\x08": "control characters",
    "glyph:   ": "no text",
}


def _load(path: Path):
    if path.suffix == ".fdstudio":
        return load_project(path)
    return load_shape(str(path), 64)


def test_every_corpus_file_has_an_expectation():
    on_disk = {p.name for p in HOSTILE.iterdir()}
    assert on_disk == set(EXPECTED)


@pytest.mark.parametrize("name", _params(EXPECTED))
def test_hostile_file_gives_one_clear_error(name):
    kind, words = EXPECTED[name]
    path = HOSTILE / name
    t0 = time.perf_counter()
    with pytest.raises(ValueError) as info:
        _load(path)
    elapsed = time.perf_counter() - t0
    err = info.value
    assert type(err) is kind, f"{type(err).__name__}: {err}"
    msg = str(err)
    assert words in msg
    assert "\n" not in msg and len(msg) < 300
    if kind is not ProjectError:  # the project reader's messages do not name the file
        assert str(path) in msg
    assert elapsed < 5.0


@pytest.mark.parametrize("name", _params(n for n in EXPECTED if not n.endswith(".fdstudio")))
def test_compound_import_keeps_every_cap_and_refusal(name):
    """load_compound (every contour) reads through the same capped readers: the same
    error type, the same words, one line naming the file."""
    from fdstudio.io.shapes import load_compound

    kind, words = EXPECTED[name]
    path = HOSTILE / name
    t0 = time.perf_counter()
    with pytest.raises(ValueError) as info:
        load_compound(str(path), 64)
    assert time.perf_counter() - t0 < 5.0
    assert type(info.value) is kind, f"{type(info.value).__name__}: {info.value}"
    msg = str(info.value)
    assert words in msg
    assert "\n" not in msg and len(msg) < 300 and str(path) in msg


@pytest.mark.parametrize("spec", sorted(GLYPHS))
def test_hostile_compound_glyph_spec(spec, qapp):
    from fdstudio.io.shapes import load_compound

    with pytest.raises(GlyphError, match=GLYPHS[spec].replace("(", r"\(")):
        load_compound(spec, 64)


@pytest.mark.parametrize("spec", sorted(GLYPHS))
def test_hostile_glyph_spec(spec, qapp):
    with pytest.raises(GlyphError, match=GLYPHS[spec].replace("(", r"\(")) as info:
        load_shape(spec, 64)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("name", _params(n for n in EXPECTED if not n.endswith(".fdstudio")))
def test_cli_reports_one_line_and_exit_2(name):
    from fdstudio.cli import run_cli

    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = run_cli(["info", str(HOSTILE / name)])
    assert code == 2
    lines = err.getvalue().strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("fdstudio: error:")
    assert EXPECTED[name][1] in lines[0]
    assert out.getvalue() == ""


SUBPROCESS = ["svg_billion_laughs.svg", "svg_external_entity.svg", "svg_use_bomb.svg",
              "svg_open_paths_only.svg", "png_bomb_100000x100000.png", "gif_renamed.png",
              "npy_object_pickle.npy", "csv_nan.csv", "json_deep_nesting.json"]


@pytest.mark.parametrize("name", SUBPROCESS)
def test_cli_subprocess_no_traceback(name):
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    out = subprocess.run([sys.executable, "-m", "fdstudio.cli", "info", str(HOSTILE / name)],
                         capture_output=True, text=True, cwd=ROOT, env=env, timeout=60)
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and EXPECTED[name][1] in lines[0]


def test_cli_glyph_error_subprocess():
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    out = subprocess.run([sys.executable, "-m", "fdstudio.cli", "info", 'glyph:"Nope":A'],
                         capture_output=True, text=True, cwd=ROOT, env=env, timeout=60)
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and "not installed" in out.stderr


# -- made at test time: too big to commit ------------------------------------------


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
def test_million_points_csv_is_refused(tmp_path):
    p = tmp_path / "million.csv"
    t = np.linspace(0, 2 * np.pi, 1_000_000, endpoint=False)
    np.savetxt(p, np.column_stack((np.cos(t), np.sin(t))), fmt="%.5f", delimiter=",")
    with pytest.raises(InputError, match="too many vertices|too many points|limit"):
        load_shape(str(p), 64)


def test_million_points_npy_is_refused(tmp_path):
    p = tmp_path / "million.npy"
    np.save(p, np.exp(2j * np.pi * np.arange(1_000_000) / 1_000_000))
    with pytest.raises(InputError, match="too many|limit"):
        load_shape(str(p), 64)


def test_million_points_project_is_refused(tmp_path):
    p = tmp_path / "million.fdstudio"
    pts = ",".join("[1.0, 2.0]" for _ in range(1_000_000))
    p.write_text('{"format": "fdstudio", "version": 1, "shapes": {"start": [' + pts
                 + '], "end": [[0, 0], [1, 0], [0, 1]]}}')
    with pytest.raises(ProjectError, match="holds 1,000,005 JSON arrays"):
        load_project(p)


@pytest.mark.parametrize("suffix", [".svg", ".png", ".csv", ".json", ".npy", ".fdstudio"])
def test_huge_sparse_files_refused_before_reading(tmp_path, suffix):
    p = tmp_path / f"huge{suffix}"
    with p.open("wb") as fh:
        fh.truncate(200 * 1024 * 1024)  # sparse: nothing is written to disk
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match="too large|MiB"):
        _load(p)
    assert time.perf_counter() - t0 < 1.0


@pytest.mark.parametrize("name", ["svg_billion_laughs.svg", "png_bomb_100000x100000.png",
                                  "project_unknown_version.fdstudio", "npy_object_pickle.npy"])
def test_the_open_document_stays_as_it_was(name, document):
    before = document.state()
    seen = []
    document.shape_changed.connect(seen.append)
    document.document_reset.connect(lambda: seen.append("reset"))
    try:
        state = _load(HOSTILE / name)
    except ValueError:
        pass
    else:  # pragma: no cover - the corpus is all bad
        document.load_state(state)
    after = document.state()
    assert seen == []
    for key in ("start", "end"):
        assert np.array_equal(before[key], after[key])
    assert before["settings"] == after["settings"]
    assert document.undo_stack.count() == 0


# -- issue 11 §2: nothing hangs -------------------------------------------------------------
SUFFIXES = [".csv", ".txt", ".json", ".npy", ".npz", ".svg", ".png", ".jpg", ".tif",
            ".fdstudio"]


def _special(kind: str, path: Path):
    """Make ``path`` a FIFO, a socket, a device (a link to /dev/zero or /dev/null) or a
    folder; return what must be closed afterwards."""
    import socket

    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "socket":
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        sock.bind(str(path))
        return sock
    elif kind == "device":
        path.symlink_to("/dev/zero")
    elif kind == "null device":
        path.symlink_to("/dev/null")
    elif kind == "link to a fifo":
        os.mkfifo(path.with_name("target"))
        path.symlink_to(path.with_name("target"))
    else:
        path.mkdir()
    return None


@pytest.fixture
def alarm():
    """Fail instead of hanging: a blocking open() is interrupted after 5 s."""
    import signal

    def boom(*_):
        raise TimeoutError("the reader blocked")
    old = signal.signal(signal.SIGALRM, boom)
    signal.alarm(5)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs and sockets are POSIX")
@pytest.mark.parametrize("suffix", SUFFIXES)
@pytest.mark.parametrize("kind", ["fifo", "socket", "device", "null device", "link to a fifo",
                                  "folder"])
def test_special_files_are_refused_without_blocking(tmp_path, alarm, kind, suffix):
    path = tmp_path / f"p{suffix}"
    held = _special(kind, path)
    try:
        t0 = time.perf_counter()
        with pytest.raises(ValueError) as info:
            _load(path)
        assert time.perf_counter() - t0 < 2.0
    finally:
        if held is not None:
            held.close()
    msg = str(info.value)
    assert "\n" not in msg
    if kind == "folder":
        assert "folder" in msg
    else:
        assert "not a regular file" in msg and "could block" in msg, msg


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs are POSIX")
def test_a_file_swapped_for_a_fifo_after_the_check_is_refused(tmp_path, alarm, monkeypatch):
    """The race: stat says "regular file", then the path is a FIFO when it is opened. The
    open cannot block (O_NONBLOCK) and fstat on the open descriptor refuses it."""
    from fdstudio.io import reading

    regular = tmp_path / "regular.csv"
    regular.write_text("0,0\n1,0\n0,1\n")
    fifo = tmp_path / "swapped.csv"
    os.mkfifo(fifo)
    real_stat = os.stat
    monkeypatch.setattr(reading.os, "stat",
                        lambda p, *a, **k: real_stat(regular if str(p) == str(fifo) else p))
    with pytest.raises(reading.ReadError, match="FIFO") as info:
        reading.read_file(fifo, 1024)
    assert info.value.kind == "special"


def test_the_reader_refuses_a_file_that_grows(tmp_path, monkeypatch):
    from fdstudio.io import reading

    p = tmp_path / "grows.csv"
    p.write_bytes(b"0" * 100)
    real_fstat = os.fstat

    def shrunk(fd):  # fstat says 100 bytes; the file then has 5,000 when read
        st = real_fstat(fd)
        p.write_bytes(b"0" * 5000)
        return st
    monkeypatch.setattr(reading.os, "fstat", shrunk)
    with pytest.raises(reading.ReadError, match="too large"):
        reading.read_file(p, 1000)


# -- issue 11 §2: SVG costs refused before the expensive work -------------------------------
def _svg(body: str) -> str:
    return f'<svg xmlns="http://www.w3.org/2000/svg">{body}</svg>'


TRI = 'd="M0 0 L10 0 L0 10 Z"'
#: name → (SVG text made at test time, words of the refusal)
SVG_COSTS = {
    "nested matrix( 140 KB": (_svg(f'<path transform="{"matrix(" * 20_000}" {TRI}/>'),
                              "transform attribute is too long"),
    "nested matrix( in a group": (_svg(f'<g transform="{"matrix(1,0,0,1,0,0 " * 500}">'
                                       f"<path {TRI}/></g>"),
                                  "transform attribute is too long"),
    "pattern transform": (_svg(f'<pattern id="p" patternTransform="{"skewX(1)" * 400}"/>'
                               f"<path {TRI}/>"), "patternTransform attribute is too long"),
    "transform: in a style attribute": (
        _svg(f'<path style="fill:red;transform:{"matrix(" * 20_000}" {TRI}/>'),
        "a CSS transform in a style attribute is too long"),
    "transform: in a <style>": (
        _svg(f"<style>path {{transform: {'matrix(' * 5_000}}}</style><path {TRI}/>"),
        "a CSS transform in <style> is too long"),
    "2,000 elements of 2 KB transforms": (
        _svg("".join(f'<path transform="{"matrix(" * 290}" d="M{i} 0 l1 0 l0 1 z"/>'
                     for i in range(2000))), "too much transform text"),
    "7 MB <style>": (_svg("<style>" + "a{fill:red}" * 640_000 + f"</style><path {TRI}/>"),
                     "the <style> CSS is too large"),
    "many small <style>s": (_svg("".join("<style>b{fill:blue}</style>" for _ in range(25_000))
                                 + f"<path {TRI}/>"), "the <style> CSS is too large"),
    "a million path commands": (_svg('<path d="M0 0' + " L1 1" * 1_000_000 + ' Z"/>'),
                                "too many path segments"),
    "a million implicit line-tos": (_svg('<path d="M0 0 ' + "1 1 " * 1_000_000 + 'Z"/>'),
                                    "too many path segments"),
    "commands spread over paths": (_svg("".join(f'<path d="M0 0{" L1 1" * 1000}"/>'
                                                for _ in range(120))), "too many path segments"),
    "49,000 <use>d circles": (
        '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">'
        '<defs><circle id="c" r="1"/></defs>'
        + "".join(f'<use xlink:href="#c" x="{3 * i}"/>' for i in range(49_000)) + "</svg>",
        "too many shapes (more than 10,000, <use> references expanded)"),
    "20,000 circles": (_svg("".join(f'<circle cx="{3 * i}" r="1"/>' for i in range(20_000))),
                       "too many shapes"),
    "a million polygon points": (_svg('<polygon points="' + "1,2 " * 1_000_000 + '"/>'),
                                 "too many path segments"),
}


@pytest.mark.parametrize("name", list(SVG_COSTS))
def test_svg_costs_are_refused_fast(tmp_path, name):
    text, words = SVG_COSTS[name]
    path = tmp_path / "costly.svg"
    path.write_text(text)
    t0 = time.perf_counter()
    with pytest.raises(SvgError, match=re.escape(words)) as info:
        load_shape(str(path), 64)
    assert time.perf_counter() - t0 < 2.0, name  # a hang guard, not a benchmark
    assert "\n" not in str(info.value) and str(path) in str(info.value)


def test_svg_time_budget_refuses_what_the_caps_do_not_foresee(tmp_path, monkeypatch):
    from fdstudio.io import limits

    monkeypatch.setattr(limits, "SVG_TIME_BUDGET_S", 0.0)
    path = tmp_path / "two.svg"
    path.write_text(_svg(f"<path {TRI}/><path {TRI}/>"))
    with pytest.raises(SvgError, match="takes too long"):
        load_shape(str(path), 64)


def test_many_outlines_share_the_dense_samples(tmp_path):
    from fdstudio.io import limits
    from fdstudio.io.svg import read_svg_outlines

    path = tmp_path / "circles.svg"
    path.write_text(_svg("".join(f'<circle cx="{3 * i}" cy="1" r="1"/>' for i in range(600))))
    outlines = read_svg_outlines(path)
    assert len(outlines) == 600
    total = sum(o.points.size for o in outlines)
    assert total <= limits.SVG_DENSE_TOTAL + 600 * 16
    # each circle is still sampled finely enough to be a circle at N = 64
    z = load_shape(f"{path}#5", 64)
    r = np.abs(z - z.mean())
    assert r.max() / r.min() < 1.001


# -- issue 11 §3: presets checked against the caps before they are built --------------------
PRESET_SPECS = {
    "polygon:1e8": "the polygon's sides must be from 3 to 262,144",
    "polygon:262145": "the polygon's sides must be from 3 to 262,144",
    "polygon:5.5": "must be a whole number",
    "polygon:nan": "must be a whole number",
    "polygon:inf": "the polygon's sides must be a whole number",
    "polygon:2": "the polygon's sides must be from 3",
    "polygon:6:2": "polygon takes at most 1 parameter",
    "star:1e9": "the star's points must be from 2 to 131,072",
    "star:5:1e300": "the star's inner radius must be from",
    "star:5:0": "the star's inner radius must be from",
    "star:5:abc": "bad preset parameters",
    "circle:1e300": "the circle's radius must be from",
    "circle:-1": "the circle's radius must be from",
    "circle@1e9": "bad vertex count '1e9'",
    "circle@99999999999": "above the limit of 262,144",
    "heart:3": "heart takes at most 0 parameter",
    "fig1c:3": "the Fig. 1 shapes take no parameters",
}


@pytest.mark.parametrize("spec", list(PRESET_SPECS))
def test_preset_parameters_checked_before_building(spec):
    t0 = time.perf_counter()
    with pytest.raises(InputError) as info:
        load_shape(spec, 64)
    assert time.perf_counter() - t0 < 1.0
    assert PRESET_SPECS[spec] in str(info.value), str(info.value)


@pytest.mark.parametrize("spec", ["polygon:262144", "star:131072:0.5", "circle:1e15",
                                  "star:5:0.999", "polygon:3@262144"])
def test_presets_at_the_caps_still_build(spec):
    z = load_shape(spec, None if "@" in spec else 64)
    assert np.all(np.isfinite(z)) and z.size >= 3


# -- issue 11 §3: memory stays bounded (peak RSS of a child process) ------------------------
# the peak of this process's own memory: VmHWM (ru_maxrss is inherited through fork, so
# under pytest it reports the parent's size)
PEAK = textwrap.dedent("""
    import resource, sys
    from fdstudio.io import load_shape
    try:
        load_shape(sys.argv[1], 64)
        print("loaded")
    except ValueError as exc:
        print("refused", exc)
    try:
        with open("/proc/self/status") as fh:
            peak = next(int(line.split()[1]) for line in fh if line.startswith("VmHWM:"))
    except OSError:
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print("peak_kib", peak)
""")


def _peak(path: Path) -> tuple[str, int]:
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    out = subprocess.run([sys.executable, "-c", PEAK, str(path)], capture_output=True,
                         text=True, cwd=ROOT, env=env, timeout=300)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    return lines[0], int(lines[-1].split()[1])


@pytest.mark.slow
@pytest.mark.parametrize("case", ["9,000 circles", "63 MB line of commas",
                                  "64 MB of short lines", "a million path commands"])
def test_peak_memory_is_bounded(tmp_path, case):
    if case == "9,000 circles":
        path = tmp_path / "circles.svg"
        path.write_text(_svg("".join(f'<circle cx="{i}" cy="1" r="5"/>' for i in range(9000))))
    elif case == "63 MB line of commas":
        path = tmp_path / "commas.csv"
        path.write_bytes(b"x,y\n0,0\n1,0\n" + b"," * 63_000_000 + b"\n0,1\n")
    elif case == "64 MB of short lines":
        path = tmp_path / "lines.csv"
        path.write_bytes(b"0,0\n1,0\n0,1\n" + b"#\n" * 32_000_000)
    else:
        path = tmp_path / "commands.svg"
        path.write_text(_svg('<path d="M0 0' + " L1 1" * 1_000_000 + ' Z"/>'))
    outcome, peak_kib = _peak(path)
    assert peak_kib < 400 * 1024, f"{case}: {outcome}; peak {peak_kib / 1024:.0f} MiB"


@pytest.mark.parametrize("filler", [b"\n", b"#\n", b"   \t\n", b"# a comment\n"])
def test_64_mb_of_empty_lines_read_quickly(tmp_path, filler):
    """Blank and comment-only lines are skipped in C (line by line they took 20 s)."""
    path = tmp_path / "padded.csv"
    count = (60 * 1024 * 1024) // len(filler)
    path.write_bytes(b"0,0\n1,0\n" + filler * count + b"0,1\nbad,1\n")
    t0 = time.process_time()
    with pytest.raises(InputError, match=f"line {count + 4}: 'bad' is not a number"):
        load_shape(str(path), 64)
    assert time.process_time() - t0 < 8.0  # a hang guard (CPU time: the machine is shared)


def _pairs(n: int, pair: str = "[0,1]") -> str:
    return "[" + ",".join([pair] * n) + "]"


#: name → (file name, text maker, words): 64 MB of tiny JSON arrays
JSON_FLOODS = {
    "points file of tiny pairs": ("pairs.json", lambda: _pairs(11_000_000), "JSON arrays"),
    "points file of float pairs": ("floats.json", lambda: _pairs(6_500_000, "[0.5,1.5]"),
                                   "JSON arrays"),
    "frames file": ("frames.json", lambda: '{"frames": [' + ",".join(
        [_pairs(1000)] * 6000) + "]}", "JSON arrays"),
    "nested empty arrays": ("nest.json", lambda: "[" + "[]," * 20_000_000 + "[]]",
                            "JSON arrays"),
    "project shapes": ("p.fdstudio", lambda: '{"format": "fdstudio", "version": 1, '
                       '"shapes": {"start": ' + _pairs(11_000_000) + ', "end": []}}',
                       "JSON arrays; a project holds at most two shapes"),
    "project view": ("v.fdstudio", lambda: '{"format": "fdstudio", "version": 1, '
                     '"view": {"x": ' + _pairs(5_000_000, "[]") + "}}", "JSON arrays"),
}


@pytest.mark.parametrize("name", list(JSON_FLOODS))
def test_json_floods_refused_before_parsing(tmp_path, name):
    file_name, make, words = JSON_FLOODS[name]
    path = tmp_path / file_name
    path.write_text(make())
    t0 = time.process_time()
    with pytest.raises(ValueError, match=words):
        _load(path)
    assert time.process_time() - t0 < 2.0


def test_an_npz_of_many_members_is_refused_before_unzipping(tmp_path):
    import zipfile

    path = tmp_path / "members.npz"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as zf:
        for i in range(100_000):
            zf.writestr(f"{i}.npy", b"")
    t0 = time.process_time()
    with pytest.raises(InputError, match="an archive of 100,000 members"):
        load_shape(str(path), 64)
    assert time.process_time() - t0 < 1.0


# -- issue 24: a symlink at a companion file is the main file's case -------------------


@pytest.mark.skipif(sys.platform == "win32", reason="symlinks need privileges there")
@pytest.mark.parametrize("pointing_at", ["a file outside", "/dev/null", "a fifo", "nothing"])
@pytest.mark.parametrize("which", ["sheet", "atlas"])
def test_a_symlink_at_sheet_or_atlas_is_never_followed(tmp_path, pointing_at, which):
    from fdstudio import core
    from fdstudio.io import export as ex

    outside = tmp_path / "outside"
    outside.mkdir()
    target = {"a file outside": outside / "precious", "/dev/null": Path("/dev/null"),
              "a fifo": outside / "fifo", "nothing": outside / "missing"}[pointing_at]
    if pointing_at == "a file outside":
        target.write_bytes(b"precious")
    elif pointing_at == "a fifo":
        os.mkfifo(target)
    folder = tmp_path / "out"
    folder.mkdir()
    sheet, atlas = folder / "h.sprites.png", folder / "h.sprites.json"
    link = sheet if which == "sheet" else atlas
    link.symlink_to(target)
    a, b = core.match_pair(core.preset("star:5", 64), core.preset("heart", 64))
    z = core.interpolate(a, b, 4, "hfs")
    opts = ex.ExportOptions(style=ex.Style(width=32, height=32, margin=2))
    with pytest.raises(ex.OutputExists, match="already exists"):
        ex.export_frames(z, sheet, "sprites", opts)
    assert link.is_symlink() and sorted(p.name for p in folder.iterdir()) == [link.name]
    ex.export_frames(z, sheet, "sprites", ex.with_overwrite(opts))
    assert not link.is_symlink() and link.is_file()  # the link itself was replaced
    assert sorted(p.name for p in folder.iterdir()) == ["h.sprites.json", "h.sprites.png"]
    if pointing_at == "a file outside":
        assert target.read_bytes() == b"precious"
    elif pointing_at == "a fifo":
        assert stat_is_fifo(target)
    elif pointing_at == "nothing":
        assert not target.exists()


def stat_is_fifo(path: Path) -> bool:
    import stat

    return stat.S_ISFIFO(os.stat(path).st_mode)
