"""The table of output formats (``fdstudio.io.formats.FORMATS``): one row per format,
read by the CLI, the dialog and ``export_frames``; options checked by type and range."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from fdstudio import core, io
from fdstudio.io import formats
from fdstudio.io.export import ExportError, export_frames, options_from
from fdstudio.io.formats import FORMATS, Format, Option, OptionError


def frames(q: int = 5) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, q, "hfs")


def test_every_row_is_complete_and_its_writer_imports():
    seen = set()
    for key, row in FORMATS.items():
        assert row.key == key and row.label and row.kind in ("sequence", "file", "data")
        assert row.suffixes and all(s.startswith(".") for s in row.suffixes)
        assert not seen & set(row.suffixes)  # one format per suffix
        seen |= set(row.suffixes)
        assert callable(formats.resolve(row.writer))
        if row.verify is not None:
            assert callable(formats.resolve(row.verify))
        names = [o.name for o in row.options]
        assert len(names) == len(set(names))
        for o in row.options:
            assert o.help and o.describe()
            if o.default is not None:  # the default itself passes the option's check
                assert o.parse(o.default) == o.default


@pytest.mark.parametrize("name, key", [
    ("a.png", "png"), ("a.sheet.png", "sheet-png"), ("A.SVG", "svg"), ("a.sheet.svg", "sheet-svg"),
    ("a.pdf", "sheet-pdf"), ("a.sheet.pdf", "sheet-pdf"), ("a.gif", "gif"), ("a.mp4", "mp4"),
    ("a.npz", "npz"), ("a.pair.npz", "pair-npz"), ("a.pair.json", "pair-json"),
    ("a.csv", "csv"), ("a.json", "json"),
])
def test_detect_by_longest_suffix(name, key):
    assert formats.detect_format(name).key == key


def test_detect_pair_rows_on_request_only():
    assert formats.detect_format("a.pair.npz", pair=False).key == "npz"
    with pytest.raises(io.InputError, match=r"cannot write \.bmp files \(known: "):
        formats.detect_format("x.bmp")
    with pytest.raises(io.InputError, match="without an extension"):
        formats.detect_format("noext")


INT = Option("n", "int", 1, 9, 3, "a count")
FLOAT = Option("x", "float", 0.1, 240, 12.0, "a rate")


@pytest.mark.parametrize("opt, value, want", [
    (INT, "4", 4), (INT, " 9 ", 9), (INT, 1, 1), (INT, 2.0, 2),
    (FLOAT, "0.1", 0.1), (FLOAT, "240", 240.0), (FLOAT, 24, 24.0), (FLOAT, "1e2", 100.0),
    (Option("b", "bool"), "true", True), (Option("b", "bool"), "OFF", False),
    (Option("b", "bool"), False, False),
    (Option("c", "colour"), "#ff0000", "#ff0000"), (Option("c", "colour"), "steelblue",
                                                    "steelblue"),
    (Option("c", "colour"), "none", None),
    (Option("r", "choice", choices=("nonzero", "evenodd")), "EvenOdd", "evenodd"),
])
def test_option_accepts(opt, value, want):
    assert opt.parse(value) == want


@pytest.mark.parametrize("opt, value", [
    # the wrong type, written as the CLI gets it or as Python values
    (INT, "abc"), (INT, "1.5"), (INT, "1e3"), (INT, "[1]"), (INT, "null"), (INT, "true"),
    (INT, ""), (INT, True), (INT, 1.5), (INT, None), (INT, [1]), (INT, "9" * 5000),
    (INT, "0x10"),
    # out of the range
    (INT, "0"), (INT, "10"), (INT, "-1"), (INT, 10**30),
    (FLOAT, "abc"), (FLOAT, "NaN"), (FLOAT, "nan"), (FLOAT, "inf"), (FLOAT, "-inf"),
    (FLOAT, "1e308"), (FLOAT, "0.001"), (FLOAT, "0"), (FLOAT, "-5"), (FLOAT, "null"),
    (FLOAT, "[1]"), (FLOAT, math.nan), (FLOAT, math.inf), (FLOAT, 10**400), (FLOAT, True),
    (FLOAT, "9" * 5000),
    (Option("b", "bool"), "maybe"), (Option("b", "bool"), 1), (Option("b", "bool"), None),
    (Option("c", "colour"), "123"), (Option("c", "colour"), 123), (Option("c", "colour"),
                                                                   "#12"),
    (Option("c", "colour"), "notacolour"),
    (Option("r", "choice", choices=("nonzero", "evenodd")), "odd"),
])
def test_option_refuses_with_its_range(opt, value):
    with pytest.raises(OptionError) as ei:
        opt.parse(value)
    message = str(ei.value)
    assert "\n" not in message and len(message) < 200
    assert message.startswith(f"option {opt.name} must be {opt.describe()}, got ")


@pytest.mark.parametrize("opt", [INT, FLOAT])
def test_an_int_beyond_the_digit_limit_is_refused_in_one_line(opt):
    with pytest.raises(OptionError, match=r"got a number of more than 4,300 digits$"):
        opt.parse(10**5000)


def test_unknown_option_lists_the_formats_options():
    with pytest.raises(OptionError, match=r"^columns is not an option of animated GIF "
                                          r"\(its options: width, height"):
        formats.parse_options(FORMATS["gif"], [("columns", "3")])
    with pytest.raises(OptionError, match="not an option of vertex data"):
        formats.parse_options(FORMATS["npz"], {"width": 3})


def test_options_from_reads_drawing_choices():
    o = options_from("gif", {"width": "320", "height": 200, "background": "none",
                             "fill": "#ff0000", "fps": "25", "first": 2}, overwrite=True)
    assert (o.style.width, o.style.height, o.style.background, o.style.fill) == (
        320, 200, None, "#ff0000")
    assert o.fps == 25 and o.first == 2 and o.overwrite is True
    assert o.style.margin == 6  # 3 % of the smaller side
    o = options_from("png", [("size", "64"), ("compress_level", "9")])
    assert (o.style.width, o.style.height, o.extra) == (64, 64, {"compress_level": 9})
    with pytest.raises(ExportError, match="margin"):
        options_from("png", {"size": 40, "margin": 20})  # values that do not go together


def test_write_frames_through_the_table(tmp_path):
    out = io.write_frames(tmp_path / "f.png", frames(5), options={"width": 64, "height": 48})
    assert [p.name for p in out] == [f"f_{q:04d}.png" for q in range(6)]
    assert sorted(p.name for p in tmp_path.iterdir()) == [p.name for p in out]
    assert Image.open(tmp_path / "f_0003.png").size == (64, 48)
    io.write_frames(tmp_path / "s.sheet.png", frames(5), options={"width": 300})
    assert Image.open(tmp_path / "s.sheet.png").size[0] == 300
    io.write_frames(tmp_path / "a.gif", frames(5), options={"fps": 5, "width": 80, "height": 80})
    img = Image.open(tmp_path / "a.gif")
    assert img.n_frames == 6 and img.info["duration"] == 200
    io.write_frames(tmp_path / "s.pdf", frames(5))
    assert (tmp_path / "s.pdf").read_bytes().startswith(b"%PDF")
    io.write_frames(tmp_path / "s.sheet.svg", frames(5))
    assert (tmp_path / "s.sheet.svg").read_text().count("<g id=") == 6
    io.write_frames(tmp_path / "d.npz", frames(5), meta={"mode": "hfs"})
    with np.load(tmp_path / "d.npz") as z:
        np.testing.assert_array_equal(z["frames"], frames(5))
    with pytest.raises(OptionError):
        io.write_frames(tmp_path / "b.gif", frames(5), options={"fps": "fast"})
    assert not (tmp_path / "b.gif").exists()


def test_numbered_files_kept_unless_overwrite(tmp_path):
    keep = tmp_path / "f_0002.png"
    keep.write_bytes(b"precious")
    with pytest.raises(io.OutputExists):
        io.write_frames(tmp_path / "f.png", frames(4))
    assert keep.read_bytes() == b"precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f_0002.png"]
    io.write_frames(tmp_path / "f.png", frames(4), overwrite=True)
    assert keep.read_bytes() != b"precious"


def test_adding_a_format_is_one_row(tmp_path, monkeypatch):
    written = []

    def write_txt(job):
        for q, p in zip(job.indices, job.paths, strict=True):
            p.write_text(f"{job.options.extra['digits']} {job.frames[q][0]:.3f}\n")
            job.tick(1)
        written.append(job.targets)

    row = Format("txt", "text frames", (".frames.txt",), "sequence", write_txt,
                 (Option("digits", "int", 1, 17, 3, "digits"), *formats.RANGE))
    monkeypatch.setitem(FORMATS, "txt", row)
    out = export_frames(frames(3), tmp_path / "t.frames.txt",
                        options=options_from("txt", {"digits": "5", "step": "2"}))
    assert [p.name for p in out] == ["t_0000.frames.txt", "t_0002.frames.txt"]
    assert out[1].read_text().startswith("5 ")
    assert written == [out]
    assert sorted(p.name for p in tmp_path.iterdir()) == [p.name for p in out]


def test_cli_refusals_exit_2(tmp_path, capsys):
    from fdstudio import cli

    out = tmp_path / "a.gif"
    args = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "4",
            "-o", str(out), "--quiet"]
    assert cli.run_cli(args) == 0
    assert Image.open(out).n_frames == 5
    before = out.read_bytes()
    assert cli.run_cli(args) == 2
    assert "exists" in capsys.readouterr().err
    assert out.read_bytes() == before
    assert cli.run_cli(args + ["--force"]) == 0
    seq = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "4",
           "-o", str(tmp_path / "f.png"), "--quiet"]
    assert cli.run_cli(seq) == 0
    assert cli.run_cli(seq) == 2  # numbered frames exist
    assert "already exist" in capsys.readouterr().err


# -- fuzzing: any -O text, any Python value, for every option of every format ------------

ALL_OPTIONS = sorted({(o.name, o) for f in FORMATS.values() for o in f.options},
                     key=lambda t: t[0])
VALUES = st.one_of(
    st.text(max_size=30), st.from_regex(r"[+-]?[0-9.eE]{1,12}", fullmatch=True),
    st.integers(), st.floats(allow_nan=True, allow_infinity=True), st.booleans(), st.none(),
    st.lists(st.integers(), max_size=3), st.sampled_from(["nan", "inf", "1e999", "0x1f",
                                                          "#fff", "none", "true", " 7 "]),
)


def _in_range(opt: Option, v) -> bool:
    if opt.type == "int":
        return type(v) is int and (opt.lo is None or v >= opt.lo) and (
            opt.hi is None or v <= opt.hi)
    if opt.type == "float":
        return type(v) is float and math.isfinite(v) and (opt.lo is None or v >= opt.lo) and (
            opt.hi is None or v <= opt.hi)
    if opt.type == "bool":
        return type(v) is bool
    if opt.type == "choice":
        return v in opt.choices
    return v is None or isinstance(v, str)


@settings(max_examples=400, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(pick=st.sampled_from(ALL_OPTIONS), value=VALUES)
def test_fuzz_option_parse_is_a_value_in_range_or_one_line(pick, value):
    _, opt = pick
    try:
        v = opt.parse(value)
    except OptionError as exc:
        assert "\n" not in str(exc) and str(exc).startswith(f"option {opt.name} must be ")
    else:
        assert _in_range(opt, v), (value, v)


@settings(max_examples=200, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(key=st.sampled_from([k for k, f in FORMATS.items() if not f.pair]),
       values=st.dictionaries(st.sampled_from([n for n, _ in ALL_OPTIONS] + ["bogus"]),
                              VALUES, max_size=5))
def test_fuzz_options_from_gives_options_or_one_error(key, values):
    try:
        o = options_from(key, values)
    except io.InputError as exc:  # OptionError or ExportError: one line for the user
        assert "\n" not in str(exc)
    else:
        assert 1 <= o.style.width <= 16384 and 0 <= o.style.margin
        assert 0.1 <= o.fps <= 240
