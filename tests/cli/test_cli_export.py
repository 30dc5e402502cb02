"""``fdstudio export`` and ``fdstudio pair``: round trips against the core on the same shapes."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

from fdstudio import core
from fdstudio import io as fio
from fdstudio.cli import run_cli
from fdstudio.io import reporting
from fdstudio.io.formats import FORMATS, Format, Option


def matched(start: str, end: str, n: int | None = None, align: bool = True, method="arclength"):
    z0 = fio.load_shape(start, n)
    zq = fio.load_shape(end, n)
    return core.match_pair(z0, zq, n=n, method=method, align_start=align,
                           match_orientation=align)


MODES = [
    ("linear", {}, []),
    ("hfs", {"law": "linear", "ratio": 3.0}, ["--law", "linear", "--ratio", "3"]),
    ("hfs", {"order": "low-first", "alpha": "real"}, ["--order", "low-first", "--alpha", "real"]),
    ("cast", {"nu": 6, "phases": (8, 3, 8)}, ["--phases", "8,3,8"]),
    ("cast", {"nu": 4, "phase_modes": ("hfs", "polar", "linear")},
     ["--nu", "4", "--phase-modes", "hfs,polar,linear"]),
    ("polar", {"law": "ease"}, ["--law", "ease"]),
]


@pytest.mark.parametrize(("mode", "opts", "flags"), MODES)
def test_export_npz_matches_core(tmp_path, capsys, mode, opts, flags, run):
    out = tmp_path / "run.npz"
    code, stdout, err = run(capsys, "export", "--start", "fig1c", "--end", "star:5", "--mode", mode,
                            "--frames", 19, *flags, "-o", out)
    assert (code, err) == (0, "")
    assert stdout == f"wrote {out}: 20 frames of 64 vertices ({mode})\n"
    a, b = matched("fig1c", "star:5")
    want = core.interpolate(a, b, 19, mode, **opts)
    want_c = core.interpolate_descriptors(core.descriptors(a), core.descriptors(b), 19, mode,
                                          **opts)
    with np.load(out, allow_pickle=False) as z:
        np.testing.assert_allclose(z["frames"], want, rtol=0, atol=1e-12)
        np.testing.assert_allclose(z["descriptors"], want_c, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(z["k"], core.frequencies(64))
        np.testing.assert_array_equal(z["frames"][0], a)
        np.testing.assert_array_equal(z["frames"][-1], b)
        # the stored descriptors are the spectra of the stored frames
        np.testing.assert_allclose(core.synthesize(z["descriptors"]), z["frames"], atol=1e-12)
        meta = json.loads(str(z["meta"]))
    assert meta["mode"] == mode and meta["Q"] == 19 and meta["N"] == 64
    assert meta["start"] == "fig1c" and meta["end"] == "star:5" and meta["align"] is True


def test_hfs_distance_law_holds_in_the_export(tmp_path, capsys, run):
    out = tmp_path / "hfs.npz"
    code, *_ = run(capsys, "export", "--start", "circle", "--end", "heart", "--mode", "hfs",
                   "--frames", 10, "--law", "linear", "--ratio", "2", "-o", out, "-q")
    assert code == 0
    with np.load(out) as z:
        c = z["descriptors"]
    d_total = core.distance(c[0], c[-1])
    s = core.progress(10, "linear", 2.0)
    np.testing.assert_allclose(core.distance(c[0][None, :], c), s * d_total, rtol=1e-9)


def test_export_with_points_and_files(tmp_path, capsys, run):
    src = tmp_path / "tri.csv"
    src.write_text("x,y\n0,0\n4,0\n0,3\n")
    out = tmp_path / "o.npz"
    code, *_ = run(capsys, "export", "--start", src, "--end", "circle", "--mode", "hfs",
                   "--frames", 5, "--points", 48, "-o", out)
    assert code == 0
    a, b = matched(str(src), "circle", 48)
    assert a.size == 48
    with np.load(out) as z:
        assert z["frames"].shape == (6, 48)
        np.testing.assert_allclose(z["frames"], core.interpolate(a, b, 5, "hfs"), atol=1e-12)


def test_preset_takes_the_files_vertex_count(tmp_path, capsys, run):
    src = tmp_path / "shape.npy"
    np.save(src, core.preset("heart", 100))
    out = tmp_path / "o.npz"
    code, *_ = run(capsys, "export", "--start", src, "--end", "circle", "--mode", "linear",
                   "--frames", 2, "-o", out)
    assert code == 0
    with np.load(out) as z:
        end = z["frames"][-1]
    assert end.size == 100
    # the circle was generated at N = 100, every vertex on the unit circle; a 64-gon
    # resampled to 100 would have vertices inside it (down to cos(pi/64) = 0.9988)
    np.testing.assert_allclose(np.abs(end), 1.0, atol=1e-12)


def test_no_align_and_pseudo(tmp_path, capsys, run):
    out = tmp_path / "o.npz"
    rot = tmp_path / "rot.npy"
    np.save(rot, np.roll(core.reverse(core.preset("star:5", 40)), 7))
    for flags, align in ((["--no-align"], False), ([], True)):
        code, *_ = run(capsys, "export", "--start", "star:5@40", "--end", rot, "--mode", "linear",
                       "--frames", 3, "--resample", "pseudo", *flags, "-o", out, "--force")
        assert code == 0
        a, b = matched("star:5@40", str(rot), align=align, method="pseudo")
        with np.load(out) as z:
            np.testing.assert_allclose(z["frames"][-1], b, atol=1e-12)
    np.testing.assert_allclose(b, core.preset("star:5", 40), atol=1e-12)  # undone by --align


def test_export_csv_contents(tmp_path, capsys, run):
    out = tmp_path / "o.csv"
    code, *_ = run(capsys, "export", "--start", "circle@8", "--end", "polygon:4@8", "--mode",
                   "linear", "--frames", 2, "-o", out)
    assert code == 0
    a, b = matched("circle@8", "polygon:4@8")
    want = core.interpolate(a, b, 2, "linear")
    lines = out.read_text().splitlines()
    assert lines[0] == "frame,contour,vertex,x,y"
    assert len(lines) == 1 + 3 * 8
    rows = [line.split(",") for line in lines[1:]]
    assert [(int(r[0]), int(r[1]), int(r[2])) for r in rows] == [
        (q, 0, v) for q in range(3) for v in range(8)]
    got = np.array([complex(float(r[3]), float(r[4])) for r in rows]).reshape(3, 8)
    np.testing.assert_allclose(got, want, atol=1e-14)


def test_export_json_contents(tmp_path, capsys, run):
    out = tmp_path / "o.json"
    code, *_ = run(capsys, "export", "--start", "circle", "--end", "heart", "--mode", "hfs",
                   "--frames", 4, "--points", 16, "-o", out, "-O", "first=0", "-O", "step=1")
    assert code == 0
    doc = json.loads(out.read_text())
    a, b = matched("circle", "heart", 16)
    assert doc["k"] == core.frequencies(16).tolist()
    f = np.array(doc["frames"])
    assert f.shape == (5, 16, 2)
    np.testing.assert_allclose(f[..., 0] + 1j * f[..., 1], core.interpolate(a, b, 4, "hfs"),
                               atol=1e-12)
    assert doc["options"]["writer_options"] == {"first": 0, "step": 1}
    assert doc["options"]["mode"] == "hfs"


def test_incremental_synthesis_same_frames(tmp_path, capsys, run):
    outs = []
    for synth in ("batched", "incremental"):
        out = tmp_path / f"{synth}.npz"
        code, *_ = run(capsys, "export", "--start", "star:5", "--end", "heart", "--mode", "hfs",
                       "--frames", 30, "--synthesis", synth, "-o", out)
        assert code == 0
        with np.load(out) as z:
            outs.append(z["frames"])
    np.testing.assert_allclose(outs[0], outs[1], atol=1e-10)


def test_existing_output_needs_force(tmp_path, capsys, run):
    out = tmp_path / "o.npz"
    out.write_bytes(b"precious")
    args = ["export", "--start", "circle", "--end", "star:5", "--mode", "hfs", "--frames", 4,
            "-o", out]
    code, stdout, err = run(capsys, *args)
    assert code == 2 and stdout == ""
    assert err == f"fdstudio: error: {out} already exists (use --force to overwrite)\n"
    assert out.read_bytes() == b"precious"
    code, _, err = run(capsys, *args, "--force")
    assert (code, err) == (0, "")
    with np.load(out) as z:
        assert z["frames"].shape == (5, 64)


def test_failed_write_leaves_no_file(tmp_path, capsys, monkeypatch, run):
    def failing(job):
        with open(job.paths[0], "wb") as fh:
            fh.write(b"partial data " * 1000)
        raise OSError(28, "No space left on device")

    monkeypatch.setitem(FORMATS, "bad", Format("bad", "a failing format", (".bad",), "file",
                                               failing))
    old = tmp_path / "old.bad"
    old.write_bytes(b"old export")
    for target, force in ((tmp_path / "new.bad", []), (old, ["--force"])):
        code, _, err = run(capsys, "export", "--start", "circle", "--end", "heart", "--mode",
                           "linear", "--frames", 3, "-o", target, *force)
        assert code == 2
        assert err == f"fdstudio: error: cannot write {target}: No space left on device\n"
    assert sorted(os.listdir(tmp_path)) == ["old.bad"]
    assert old.read_bytes() == b"old export"


def test_a_new_format_row_gets_the_sequence(tmp_path, capsys, monkeypatch, run):
    # adding a format is one writer plus one row: the CLI, its help and -O checks follow
    calls = []

    def record(job):
        calls.append(job)
        job.paths[0].write_bytes(b"made")

    cols = Option("cols", "int", 1, 9, None, "how many columns")
    monkeypatch.setitem(FORMATS, "rec", Format("rec", "a recorded sheet", (".rec.txt",),
                                               "file", record, (cols,)))
    out = tmp_path / "x.rec.txt"
    code, *_ = run(capsys, "export", "--start", "circle", "--end", "heart", "--mode", "hfs",
                   "--frames", 6, "-o", out, "-O", "cols=4")
    assert code == 0 and out.read_bytes() == b"made"
    (job,) = calls
    a, b = matched("circle", "heart")
    assert job.targets == [out] and list(job.indices) == list(range(7))
    np.testing.assert_allclose(job.frames, core.interpolate(a, b, 6, "hfs"), atol=1e-12)
    np.testing.assert_allclose(job.descriptors, core.descriptors(job.frames), atol=1e-12)
    assert job.options.extra == {"cols": 4}
    assert job.options.meta["writer_options"] == {"cols": 4}
    code, _, err = run(capsys, "export", "--start", "circle", "--end", "heart", "--mode",
                       "hfs", "--frames", 6, "-o", tmp_path / "y.rec.txt", "-O", "cols=10")
    assert code == 2
    assert err == ("fdstudio: error: option cols must be a whole number from 1 to 9, got "
                   "'10'\n")
    code, out_help, _ = run(capsys, "export", "--help")
    assert code == 0 and ".rec.txt a recorded sheet" in " ".join(out_help.split())


def test_pair_npz_and_json(tmp_path, capsys, run):
    out = tmp_path / "pair.npz"
    code, stdout, _ = run(capsys, "pair", "--start", "star:5", "--end", "heart", "--points", 50,
                          "-o", out)
    assert code == 0 and "50 vertices each" in stdout
    a, b = matched("star:5", "heart", 50)
    with np.load(out) as z:
        np.testing.assert_array_equal(z["frames"], np.stack((a, b)))
        np.testing.assert_allclose(z["descriptors"], core.descriptors(np.stack((a, b))),
                                   atol=1e-15)
        assert json.loads(str(z["meta"]))["kind"] == "pair"
    np.testing.assert_array_equal(fio.load_shape(f"{out}#1"), b)
    js = tmp_path / "pair.json"
    code, *_ = run(capsys, "pair", "--start", "star:5", "--end", "heart", "-o", js, "-q")
    assert code == 0
    doc = json.loads(js.read_text())
    a, b = matched("star:5", "heart")
    f = np.array(doc["frames"])
    np.testing.assert_array_equal(f[..., 0] + 1j * f[..., 1], np.stack((a, b)))


def test_export_silent_on_stderr_when_piped(tmp_path, capsys, run):
    code, _, err = run(capsys, "export", "--start", "circle", "--end", "heart", "--mode", "hfs",
                       "--frames", 200, "--points", 512, "-o", tmp_path / "o.csv", "-q")
    assert (code, err) == (0, "")


class _FakeTTY:
    def __init__(self):
        self.parts: list[str] = []

    def write(self, text):
        self.parts.append(text)
        return len(text)

    def flush(self):
        pass

    def isatty(self):
        return True


def test_progress_bar_on_a_terminal(tmp_path, capsys, monkeypatch):
    class Eager(fio.TerminalProgress):
        def __init__(self, total, label="", stream=None):
            super().__init__(total, label, stream, delay=0.0, interval=0.0)

    monkeypatch.setattr(reporting, "TerminalProgress", Eager)  # where the bars are made
    tty = _FakeTTY()
    monkeypatch.setattr("sys.stderr", tty)
    out = tmp_path / "o.csv"
    assert run_cli(["export", "--start", "circle", "--end", "heart", "--mode", "hfs",
                    "--frames", "9", "-o", str(out), "-q"]) == 0
    text = "".join(tty.parts)
    assert "\rinterpolating [" in text and "2/2" in text
    assert "\rwriting o.csv [" in text and "100% 10/10" in text
    assert text.endswith("\r")  # the bar is erased, the terminal line left clean
    assert "error" not in text
