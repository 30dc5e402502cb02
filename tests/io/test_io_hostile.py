"""The hostile corpus (tests/data/hostile, made by tests/data/make_corpus.py): every file
gets one clear, one-line error of its loader family's type, with the expected words;
no other exception, no traceback on the CLI (exit 2, one stderr line), and the open
document stays as it was."""

from __future__ import annotations

import io
import os
import subprocess
import sys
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
    with pytest.raises(ProjectError, match="1,000,000 vertices"):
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
