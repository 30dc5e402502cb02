"""Issue 24 §2, §3: every request past a budget is refused from its numbers, before the
work it would cost is allocated — one ``fdstudio: error:`` line, exit status 2, no file,
and little memory (the peak of Python's allocations, numpy's arrays included, traced by
``tracemalloc`` while the command runs in this process).

The budgets are :mod:`fdstudio.io.limits`; the peaks of the largest accepted requests
are measured by ``tests/io/test_io_memory.py`` (slow).
"""

from __future__ import annotations

import os
import tracemalloc

import pytest

from fdstudio import cli
from fdstudio.core import MorphSettings, preset
from fdstudio.io import limits
from fdstudio.io.formats import FORMATS
from fdstudio.io.project import save_project

#: What a refusal may allocate (Python objects and numpy arrays) while it runs: the
#: parser, a few shapes (1,001 contours are the largest), the messages. Each
#: request below would take from hundreds of megabytes to many gigabytes.
REFUSAL_PEAK = 64 * 1024 * 1024


def refused(capsys, tmp_path, args, needle):
    """Run ``fdstudio ARGS`` with tracemalloc on: exit 2, one stderr line holding
    ``needle``, nothing written in ``tmp_path``, a small peak. Returns the line."""
    before = sorted(os.listdir(tmp_path))
    tracemalloc.start()
    try:
        code = cli.run_cli([str(a) for a in args])
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    out, err = capsys.readouterr()
    lines = err.splitlines()
    assert code == 2 and out == "", err
    assert len(lines) == 1 and lines[0].startswith("fdstudio: error: "), err
    assert needle in lines[0], lines[0]
    assert peak < REFUSAL_PEAK, f"{peak / 2**20:.1f} MiB allocated before: {lines[0]}"
    assert sorted(os.listdir(tmp_path)) == before
    return lines[0]


def export(out, *extra, start="circle", end="star:5", mode="linear", frames="10"):
    return ["export", "--start", start, "--end", end, "--mode", mode, "--frames", frames,
            "-o", out, *extra]


# -- frames and keys: refused before a shape is read or a frame index made -----------------

FRAMES = {
    "the issue's 10**8": (["--frames", "100000000"], "at most 100,000, got 100000000"),
    "one past Q's cap": (["--frames", "100001"], "at most 100,000, got 100001"),
    "20 digits": (["--frames", "1" * 20], "--frames must be a whole number from 1 to 100,000"),
    "more counts than segments can be": (["--frames", ",".join(["5"] * 1001)],
                                         "--frames gives 1,001 counts"),
    "Q at the cap, N at the cap": (["--frames", "100000", "--points", "262144"],
                                   "above the limit of 16,777,216"),
    "Q at the cap, N = 168": (["--frames", "100000", "--points", "168"],
                              "16,800,168 samples, above the limit of 16,777,216"),
}


@pytest.mark.parametrize("case", list(FRAMES))
def test_frames_refused_from_the_numbers(tmp_path, capsys, case):
    args, needle = FRAMES[case]
    base = export(tmp_path / "o.npz")
    at = base.index("--frames")
    del base[at : at + 2]
    refused(capsys, tmp_path, base + args, needle)


def test_keys_refused_before_any_is_read(tmp_path, capsys):
    keys = [a for _ in range(limits.MAX_KEYS + 1) for a in ("--key", "circle")]
    refused(capsys, tmp_path, ["export", *keys, "--mode", "linear", "--frames", "2", "-o",
                               tmp_path / "o.npz"], "1,001 keys; an animation takes at most 1,000")


@pytest.mark.parametrize(("count", "total"), [(57, "5,600,000"), (200, "19,900,000"),
                                             (1000, "99,900,000")])
def test_key_animation_past_the_budget_at_any_n(tmp_path, capsys, count, total):
    """Keys whose frames exceed the budget even at N = 3 are refused before a key is read
    (each read would be a shape)."""
    keys = [a for i in range(count) for a in ("--key", "circle" if i % 2 else "star:5")]
    refused(capsys, tmp_path, ["export", *keys, "--mode", "linear", "--frames", "100000",
                               "-o", tmp_path / "o.npz"],
            f"Q = {total} frames is more than any shape fits: at the fewest vertices (N = 3) "
            "at most Q = 5,592,404 fit the budget of 16,777,216")


# -- the sample budget once N is known, before the interpolation --------------------------


@pytest.mark.parametrize(("shapes", "frames", "needle"), [
    (("polygon:3@20000", "star:5"), "1000", "1,001 frames of 20,000 vertices"),
    (("circle@262144", "heart"), "64", "65 frames of 262,144 vertices"),
    (("circle@600", "star:5@600"), "100000", "100,001 frames of 600 vertices"),
])
def test_samples_refused_once_n_is_known(tmp_path, capsys, shapes, frames, needle):
    refused(capsys, tmp_path, export(tmp_path / "o.npz", start=shapes[0], end=shapes[1],
                                     frames=frames), needle)


@pytest.mark.parametrize(("extra", "frames", "needle"), [
    (["--points", "4096"], "64", "Q = 64 frames of N = 4,096 vertices is 266,240 samples"),
    (["--points", "262144"], "1", "above auto's budget of 262,144"),
    ([], "5000", "Q = 5,000 frames of N = 64 vertices is 320,064 samples, above auto's"),
    (["--points", "3"], "100000", "Q = 100,000 frames of N = 3 vertices is 300,003"),
])
def test_auto_has_its_own_budget(tmp_path, capsys, extra, frames, needle):
    refused(capsys, tmp_path, export(tmp_path / "o.npz", *extra, mode="auto", frames=frames),
            needle)


def test_auto_budget_for_a_compound_shape(tmp_path, capsys):
    ring = tmp_path / "ring.svg"
    ring.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">'
                    '<path fill-rule="evenodd" d="M10 10H90V90H10Z M30 30H70V70H30Z"/></svg>')
    refused(capsys, tmp_path, export(tmp_path / "o.npz", "--points", "512", start=ring,
                                     end=ring, mode="auto", frames="600"),
            "above auto's budget of 262,144")


def test_contours_refused_before_matching(tmp_path, capsys):
    """A compound frames file (as ``fdstudio export`` writes it) of 1,001 squares: read,
    then refused before matching compares 1,001 × 1,001 contours (and an SVG of 2,000
    circles took 1.3 GB there)."""
    import numpy as np

    count = limits.MAX_CONTOURS + 1
    square = np.array([0, 1, 1 + 1j, 1j])
    frames = np.concatenate([square + 3 * (i % 40) + 3j * (i // 40) for i in range(count)])
    many = tmp_path / "squares.npz"
    np.savez(many, frames=frames[None, :], offsets=np.arange(0, 4 * count + 1, 4),
             holes=np.zeros(count, bool))
    refused(capsys, tmp_path, export(tmp_path / "o.npz", start=many, end="circle"),
            "squares.npz: a shape of 1,001 contours; an interpolation takes at most 1,000")


# -- the formats' own budgets: pixels, frames written, one-document formats ---------------

IMAGES = {
    "GIF past 8192²": ("a.gif", ["-O", "size=8193"],
                       "GIF frames are at most 67,108,864 pixels (8192 × 8192)"),
    "GIF wide": ("a.gif", ["-O", "width=16384", "-O", "height=4097"],
                 "and 16,384 × 4,097 is 67,125,248; use a smaller size"),
    "width past the side": ("a.png", ["-O", "width=16385"],
                            "option width must be a whole number from 1 to 16384"),
    "size past the side": ("a.sheet.png", ["-O", "size=20000"],
                           "option size must be a whole number from 1 to 16384"),
    "sheet page": ("a.sheet.png", ["-O", "width=16384", "-O", "columns=2"],
                   "the contact sheet would be 16,384 × "),
    "sheet too tall": ("a.sheet.png", ["-O", "width=4096", "-O", "columns=1"],
                       "the contact sheet would be 4,096 × "),
    "PDF sheet too tall": ("a.pdf", ["-O", "width=2000", "-O", "columns=1"],
                           "the contact sheet would be 2,000 × "),
}


@pytest.mark.parametrize("case", list(IMAGES))
def test_image_sizes_refused_before_drawing(tmp_path, capsys, case):
    name, extra, needle = IMAGES[case]
    refused(capsys, tmp_path, export(tmp_path / name, *extra), needle)


@pytest.mark.skipif(FORMATS["mp4"].available() is not None, reason="no ffmpeg here")
@pytest.mark.parametrize(("size", "needle"), [
    (["-O", "size=2050"], "and 2,050 × 2,050 is 4,202,500"),
    (["-O", "width=3840", "-O", "height=2160"], "and 3,840 × 2,160 is 8,294,400"),
    (["-O", "size=16384"], "MP4 frames are at most 4,194,304 pixels (2048 × 2048)"),
])
def test_mp4_frames_refused_before_ffmpeg_starts(tmp_path, capsys, size, needle):
    refused(capsys, tmp_path, export(tmp_path / "a.mp4", *size), needle)


@pytest.mark.parametrize(("name", "extra", "frames", "needle"), [
    ("a.lottie.json", ["--points", "4096"], "1024", "1,025 frames of 4,096 vertices"),
    ("a.anim.svg", ["--points", "65536"], "64", "65 frames of 65,536 vertices"),
    ("a.sheet.svg", ["--points", "8192"], "1000", "above the 4,194,304 this format writes"),
    ("a.pdf", ["--points", "16384"], "300", "above the 4,194,304 this format writes"),
    ("a.json", ["--points", "262144"], "63", "64 frames of 262,144 vertices is 16,777,216"),
    ("a.csv", ["--points", "1000"], "5000", "5,001 frames of 1,000 vertices"),
])
def test_text_formats_have_a_smaller_budget(tmp_path, capsys, name, extra, frames,
                                                   needle):
    refused(capsys, tmp_path, export(tmp_path / name, *extra, frames=frames), needle)


@pytest.mark.parametrize("out", ["a.npz", "f.png", "a.gif"])
def test_frames_written_by_one_export(tmp_path, capsys, out):
    """Two segments of 60,000 steps fit the sample budget at N = 64, but one export
    writes at most 100,001 frames (a sequence is that many files): refused at once."""
    refused(capsys, tmp_path, ["export", "--key", "circle", "--key", "star:5", "--key",
                               "heart", "--mode", "linear", "--frames", "60000", "-o",
                               tmp_path / out],
            "this export writes 120,001 frames; one export writes at most 100,001")


def test_a_step_brings_a_long_export_within_the_cap(tmp_path, capsys):
    out = tmp_path / "a.npz"
    code = cli.run_cli(["export", "--key", "circle", "--key", "star:5", "--key", "heart",
                        "--mode", "linear", "--frames", "60000", "-O", "step=2", "-o",
                        str(out), "--quiet"])
    assert code == 0, capsys.readouterr().err
    import numpy as np

    with np.load(out) as z:
        assert z["frames"].shape[0] == 60_001
        assert z["keys"].tolist() == [0, 60_000, 120_000]


# -- render: a project's request, before its frames are computed --------------------------


def _project(path, mode, frames, n):
    state = {
        "keys": [{"contours": [preset(f"circle@{n}")], "holes": (False,), "frame": 0},
                 {"contours": [preset(f"star:5@{n}")], "holes": (False,), "frame": frames}],
        "segments": [{"settings": MorphSettings(mode=mode, frames=frames), "pairs": [],
                      "pins": []}],
        "loop": False,
    }
    save_project(path, state)
    return path


@pytest.mark.parametrize(("mode", "frames", "n", "out", "needle"), [
    ("auto", 4096, 64, "o.npz", "above auto's budget of 262,144"),
    ("linear", 1000, 8192, "o.lottie.json", "1,001 frames of 8,192 vertices is 8,200,192"),
    ("linear", 100, 64, "o.gif", "and 9,000 × 9,000 is 81,000,000"),
])
def test_render_checks_the_project_before_computing(tmp_path, capsys, mode, frames, n, out,
                                                   needle):
    project = _project(tmp_path / "p.fdstudio", mode, frames, n)
    extra = ["-O", "size=9000"] if out.endswith(".gif") else []
    refused(capsys, tmp_path, ["render", project, "-o", tmp_path / out, *extra], needle)


# -- one definition of each limit ---------------------------------------------------------


def test_the_limits_are_one_definition():
    from fdstudio.cli import output
    from fdstudio.io import anim_common, formats, sheet_render
    from fdstudio.io.project import schema

    assert cli.MAX_SAMPLES == output.MAX_SAMPLES == limits.MAX_SAMPLES == 2**24
    assert schema.MAX_KEYS == limits.MAX_KEYS
    assert schema.MAX_CONTOURS == limits.MAX_CONTOURS
    assert schema.SETTING_BOUNDS["frames"] == (1, limits.MAX_FRAMES)
    sides = {o.hi for f in FORMATS.values() for o in f.options
             if o.name in ("width", "height", "size")}
    sides |= {o.hi for o in anim_common.DRAWING_OPTIONS if o.name in ("width", "height", "size")}
    assert sides == {limits.MAX_SIDE}
    assert formats.MAX_SIDE is limits.MAX_SIDE
    assert sheet_render.MAX_SHEET_PIXELS == limits.MAX_PAGE_PIXELS
    from fdstudio.io import sprites

    assert sprites.MAX_SHEET == limits.MAX_SIDE


def test_help_says_the_limits(capsys):
    for sub in ("export", "render"):
        assert cli.run_cli([sub, "--help"]) == 0
        text = " ".join(capsys.readouterr().out.split())
        assert f"at most {limits.MAX_SAMPLES:,}" in text
        assert f"({limits.AUTO_MAX_SAMPLES:,} for --mode auto" in text
        assert f"each Q from 1 to {limits.MAX_FRAMES:,}" in text
        assert f"contours of a shape: at most {limits.MAX_CONTOURS:,}" in text
        assert "frames of at most 67,108,864 pixels (8192 × 8192)" in text  # GIF
        assert "a page of at most 268,435,456 pixels (16384 × 16384)" in text  # sheets
        assert f"at most {limits.TEXT_MAX_SAMPLES:,} samples" in text  # Lottie …
