"""``-O KEY=VALUE``: every value is checked against its option's declared type and range
(the format table), refused with one stderr line naming the option and its range, exit 2,
before any work and with no file written; ``--mode`` comes from the mode table."""

from __future__ import annotations

import pytest

from fdstudio.core.modes import MODE_TABLE
from fdstudio.io.formats import FORMATS

EXPORT = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "4"]


# the cases of the issue, then more of the same class: each (suffix, -O text, option)
REFUSED = [
    (".gif", "fps=abc", "fps"), (".sheet.png", "columns=abc", "columns"),
    (".png", "first=1.5", "first"), (".png", "fill=123", "fill"), (".png", "size=[1]", "size"),
    (".png", "margin=null", "margin"), (".svg", "stroke_width=abc", "stroke_width"),
    (".gif", "fps=0.001", "fps"), (".png", "margin=NaN", "margin"),
    (".png", "stroke_width=1e308", "stroke_width"),
    (".gif", "fps=" + "9" * 5000, "fps"),  # a 5,000-digit number
    (".gif", "fps=inf", "fps"), (".gif", "fps=-12", "fps"), (".gif", "fps=", "fps"),
    (".mp4", "fps=1e400", "fps"), (".gif", "loop=maybe", "loop"),
    (".png", "width=0", "width"), (".png", "width=16385", "width"),
    (".png", "height=1e3", "height"), (".png", "size=true", "size"),
    (".png", "size=" + "1" * 5000, "size"), (".png", "margin=-1", "margin"),
    (".png", "margin=Infinity", "margin"), (".png", "stroke_width=-0.5", "stroke_width"),
    (".png", "stroke=#12", "stroke"), (".png", "background=notacolour", "background"),
    (".png", "fill_rule=odd", "fill_rule"), (".png", "antialias=2", "antialias"),
    (".png", "fixed_view=null", "fixed_view"), (".png", "step=0", "step"),
    (".png", "step=1.0", "step"), (".png", "last=-1", "last"), (".png", "first=abc", "first"),
    (".png", "compress_level=10", "compress_level"),
    (".sheet.svg", "columns=0", "columns"), (".sheet.svg", "columns=2.5", "columns"),
    (".pdf", "labels=yes please", "labels"), (".npz", "step=x", "step"),
]


@pytest.mark.parametrize("suffix, text, name", REFUSED)
def test_bad_option_value_is_one_line_naming_its_range(tmp_path, capsys, suffix, text, name, run):
    row = next(f for f in FORMATS.values() if suffix in f.suffixes)
    opt = row.option(name)
    code, out, err = run(capsys, *EXPORT, "-o", tmp_path / f"x{suffix}", "-O", text)
    assert code == 2 and out == ""
    assert err.count("\n") == 1, err
    assert err.startswith(f"fdstudio: error: option {name} must be {opt.describe()}, got ")
    assert len(err) < 300
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix, text", [
    (".npz", "width=100"), (".gif", "columns=3"), (".png", "fps=10"), (".csv", "title=x"),
    (".png", "Width=100"),
])
def test_option_of_another_format_is_refused(tmp_path, capsys, suffix, text, run):
    code, _, err = run(capsys, *EXPORT, "-o", tmp_path / f"x{suffix}", "-O", text)
    assert code == 2 and err.count("\n") == 1
    assert "is not an option of" in err and "its options:" in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, needle", [
    (["-O", "size=40", "-O", "margin=20"], "margin"),  # values that do not go together
    (["-O", "first=9"], "outside 0–4"),  # a range beyond the frames, known before the work
    (["-O", "first=3", "-O", "last=1"], "empty"),
])
def test_options_that_clash_are_refused_before_the_work(tmp_path, capsys, args, needle, run):
    code, _, err = run(capsys, *EXPORT, "-o", tmp_path / "x.png", *args)
    assert code == 2 and err.count("\n") == 1 and needle in err
    assert list(tmp_path.iterdir()) == []


def test_good_values_are_used(tmp_path, capsys, run):
    from PIL import Image

    code, *_ = run(capsys, *EXPORT, "-o", tmp_path / "a.gif", "-O", "size=64", "-O",
                   "fps=4", "-O", "loop=false", "-O", "first=1", "-O", "background=none")
    assert code == 0
    img = Image.open(tmp_path / "a.gif")
    assert img.size == (64, 64) and img.n_frames == 4 and img.info["duration"] == 250
    assert "loop" not in img.info
    assert img.convert("RGBA").getpixel((0, 0))[3] == 0


def test_mode_choices_and_help_come_from_the_mode_table(capsys, run):
    code, out, _ = run(capsys, "export", "--help")
    assert code == 0
    flat = " ".join(out.split())
    for m in MODE_TABLE:
        assert m.name in flat
        assert " ".join(m.tooltip.split())[:40] in flat
    for row in FORMATS.values():
        if not row.pair:
            assert row.label in flat
    code, _, err = run(capsys, *EXPORT[:-4], "--mode", "bogus", "--frames", "4", "-o", "x.npz")
    assert code == 2 and err.count("\n") == 1
    assert all(m.name in err for m in MODE_TABLE)


@pytest.mark.parametrize("args", [
    ["--frames", "9" * 5000], ["--frames", "4", "--points", "9" * 5000],
    ["--frames", "4", "--ratio", "9" * 5000], ["--mode", "x" * 5000],
    ["--frames", "4", "-O", "fps=" + "9" * 5000],
])
def test_a_huge_value_is_not_echoed_whole(tmp_path, capsys, args, run):
    base = ["export", "--start", "star:5", "--end", "heart", "-o", str(tmp_path / "a.gif")]
    if "--mode" not in args:
        base += ["--mode", "hfs"]
    code, _, err = run(capsys, *base, *args)
    assert code == 2 and err.count("\n") == 1 and len(err) <= 420
    assert list(tmp_path.iterdir()) == []


def test_existing_numbered_frames_are_refused_before_the_work(tmp_path, capsys, monkeypatch, run):
    from fdstudio.cli import export

    (tmp_path / "f_0002.png").write_bytes(b"mine")
    monkeypatch.setattr(export, "interpolate", lambda *a, **k: pytest.fail("work was done"))
    code, _, err = run(capsys, *EXPORT, "-o", tmp_path / "f.png")
    assert code == 2 and "already exists" in err and err.count("\n") == 1
    assert (tmp_path / "f_0002.png").read_bytes() == b"mine"
