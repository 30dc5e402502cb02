"""Points readers/writers, atomic writes, the shape and writer registries, progress bars."""

from __future__ import annotations

import io
import json
import os
import stat

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fdstudio import core
from fdstudio import io as fio
from fdstudio.io import atomic, points, points_npz, registry, shapes
from fdstudio.io.points import InputError

SQUARE = np.array([0, 1, 1 + 1j, 1j])


def one_line(exc: BaseException) -> str:
    text = str(exc)
    assert "\n" not in text
    return text


# -- CSV ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "0,0\n1,0\n1,1\n0,1\n",
        "x,y\n0,0\n1,0\n1,1\n0,1\n",
        "# a square\n0 0\n1 0   # right\n1\t1\n\n0 1\n",
        "\ufeffX , Y\n0, 0\n1, 0\n1, 1\n0, 1\n0, 0\n",  # BOM, spaces, closing vertex
        "id,y,x\n7,0,0\n8,0,1\n9,1,1\n10,1,0\n",  # named columns in another order
        "0,0,9\n1,0,9\n1,1,9\n0,1,9\n",  # extra columns ignored
    ],
)
def test_csv_reads_square(tmp_path, text):
    p = tmp_path / "sq.csv"
    p.write_text(text, encoding="utf-8")
    np.testing.assert_array_equal(points.read_points(p), SQUARE)


def test_csv_exact_float_round_trip(tmp_path):
    z = core.preset("heart", 50)
    p = tmp_path / "h.csv"
    p.write_text("".join(f"{float(v.real)!r},{float(v.imag)!r}\n" for v in z))
    np.testing.assert_array_equal(points.read_points(p), z)


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    st.lists(
        st.tuples(
            st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False),
            st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False),
        ),
        min_size=3,
        max_size=60,
    ),
    st.sampled_from([",", " ", "\t", ", "]),
)
def test_csv_round_trip_property(tmp_path, pts, sep):
    z = np.array([complex(x, y) for x, y in pts])
    try:
        want = core.clean(z)
    except core.CurveError:
        return
    p = tmp_path / "prop.csv"
    p.write_text("".join(f"{x!r}{sep}{y!r}\n" for x, y in pts))
    np.testing.assert_array_equal(points.read_points(p), want)


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("0,0\n1,0\n1,nan\n0,1\n", "line 3: coordinate 'nan' is not finite"),
        ("0,0\n1,inf\n1,1\n", "line 2: coordinate 'inf' is not finite"),
        ("0,0\n1,zero\n1,1\n", "line 2: 'zero' is not a number"),
        ("0,0\n1\n1,1\n", "line 2: expected at least 2 columns, got 1"),
        ("1,oops\n0,0\n1,1\n", "line 1: 'oops' is not a number"),
        ("0,0\n1,0\n", "at least 3 distinct vertices"),
        ("0,0\n1,1\n0,0\n1,1\n", "at least 3 distinct vertices"),
        ("# nothing\n\n", "no points found"),
        ("x,y\n", "no points found"),
        ("x\n1\n2\n3\n", "fewer than two columns"),
    ],
)
def test_csv_refusals(tmp_path, text, needle):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(InputError) as ei:
        points.read_points(p)
    msg = one_line(ei.value)
    assert msg.startswith(f"{p}: ")
    assert needle in msg


def test_csv_not_utf8(tmp_path):
    p = tmp_path / "latin.csv"
    p.write_bytes(b"0,0\n1,0\n1,1\n\xe9,1\n")
    with pytest.raises(InputError, match=r"is not UTF-8 text \(invalid byte at offset 12\)"):
        points.read_points(p)


def test_missing_file_and_folder(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        points.read_points(tmp_path / "nope.csv")
    d = tmp_path / "dir.csv"
    d.mkdir()
    with pytest.raises(InputError, match="is a folder"):
        points.read_points(d)


def test_too_large_file_refused_before_reading(tmp_path):
    p = tmp_path / "huge.csv"
    with open(p, "wb") as fh:
        fh.truncate(points.MAX_FILE_BYTES + 1)  # sparse: costs nothing
    with pytest.raises(InputError,
                       match=r"file too large \(67,108,865 bytes; the limit is 64 MiB\)"):
        points.read_points(p)


def test_too_many_points_csv(tmp_path):
    p = tmp_path / "many.csv"
    m = core.MAX_POINTS + 1
    t = np.arange(m)
    with open(p, "w") as fh:
        fh.write("".join(f"{i},{i % 7}\n" for i in t))
    with pytest.raises(InputError, match=r"too many points: more than 262,144"):
        points.read_points(p)


# -- NPY ---------------------------------------------------------------------------


def test_npy_complex_and_real(tmp_path):
    z = core.preset("star:5", 40)
    np.save(tmp_path / "c.npy", z)
    np.save(tmp_path / "r.npy", np.column_stack((z.real, z.imag)))
    np.save(tmp_path / "i.npy", np.array([[0, 0], [2, 0], [2, 2], [0, 2]], dtype=np.int32))
    np.testing.assert_array_equal(points.read_points(tmp_path / "c.npy"), z)
    np.testing.assert_array_equal(points.read_points(tmp_path / "r.npy"), z)
    np.testing.assert_array_equal(points.read_points(tmp_path / "i.npy"), 2 * SQUARE)


@pytest.mark.parametrize(
    ("array", "needle"),
    [
        (np.zeros((5, 3)), "expected a complex (N,) or real (N, 2) array, got shape (5, 3)"),
        (np.zeros(5), "expected a complex (N,) or real (N, 2) array, got shape (5,)"),
        (np.zeros((2, 3), dtype=complex), "a complex array must have shape (N,), got (2, 3)"),
        (np.array(["a", "b"]), "values, not numbers"),
        (np.array([[0, 0], [1, np.nan], [1, 1]]), "not finite"),
        (np.array([[0, 0], [1, 1]]), "at least 3 distinct vertices"),
        (np.zeros(core.MAX_POINTS + 1, dtype=complex), "too many points: 262,145"),
    ],
)
def test_npy_refusals(tmp_path, array, needle):
    p = tmp_path / "bad.npy"
    np.save(p, array)
    with pytest.raises(InputError) as ei:
        points.read_points(p)
    assert needle in one_line(ei.value)


def test_npy_object_array_refused_without_unpickling(tmp_path):
    p = tmp_path / "obj.npy"
    np.save(p, np.array([[0, 0], [1, 0], [1, 1]], dtype=object), allow_pickle=True)
    with pytest.raises(InputError, match="holds Python objects, which are refused"):
        points.read_points(p)


def test_npy_truncated_and_garbage(tmp_path):
    good = tmp_path / "g.npy"
    np.save(good, SQUARE)
    cut = tmp_path / "cut.npy"
    cut.write_bytes(good.read_bytes()[:-10])
    junk = tmp_path / "junk.npy"
    junk.write_bytes(b"hello world, not numpy")
    for p in (cut, junk):
        with pytest.raises(InputError, match="is not a valid .npy file"):
            points.read_points(p)


def test_npy_huge_header_refused_before_allocation(tmp_path):
    p = tmp_path / "huge.npy"
    with open(p, "wb") as fh:
        header = {"descr": "<c16", "fortran_order": False, "shape": (10**12,)}
        np.lib.format.write_array_header_1_0(fh, header)
        fh.write(b"\0" * 64)
    with pytest.raises(InputError, match=r"too many values: shape \(1000000000000,\)"):
        points.read_points(p)


def test_npy_damaged_header(tmp_path):
    good = tmp_path / "g.npy"
    np.save(good, SQUARE)
    raw = bytearray(good.read_bytes())
    raw[10:12] = b"(("  # break the header's Python literal
    bad = tmp_path / "bad.npy"
    bad.write_bytes(bytes(raw))
    with pytest.raises(InputError, match="is not a valid .npy file"):
        points.read_points(bad)


def test_npz_under_npy_name(tmp_path):
    p = tmp_path / "z.npy"
    with open(p, "wb") as fh:
        np.savez(fh, frames=SQUARE[None, :])
    with pytest.raises(InputError, match="is an .npz archive"):
        points.read_points(p)


# -- JSON --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "doc",
    [
        [[0, 0], [1, 0], [1, 1], [0, 1]],
        {"points": [[0, 0], [1.0, 0], [1, 1], [0, 1]], "name": "square"},
    ],
)
def test_json_reads_square(tmp_path, doc):
    p = tmp_path / "sq.json"
    p.write_text(json.dumps(doc))
    np.testing.assert_array_equal(points.read_points(p), SQUARE)


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("[[0,0],[1,0],[1,1]", "is not valid JSON ("),
        ('{"pts": []}', 'an object with "points"'),
        ("[[0,0],[1,0],[1]]", "item[2] is [1], expected [x, y] with two numbers"),
        ('[[0,0],[1,0],[1,"1"]]', 'item[2] is [1, "1"]'),
        ("[[0,0],[1,0],[true,1]]", "item[2] is [true, 1]"),
        ("[[0,0],[1,0],[NaN,1]]", "item[2] is not finite"),
        ('{"points": 3}', "points must be a list of [x, y] pairs"),
        ("[[0,0],[1,1]]", "at least 3 distinct vertices"),
        ("[" * 100_000 + "]" * 100_000, "nested too deeply"),
    ],
)
def test_json_refusals(tmp_path, text, needle):
    p = tmp_path / "bad.json"
    p.write_text(text)
    with pytest.raises(InputError) as ei:
        points.read_points(p)
    assert needle in one_line(ei.value)


def test_json_syntax_error_names_line(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text('[[0, 0],\n [1, 0],\n [1 1]]')
    with pytest.raises(InputError, match=r"at line 3, column 5"):
        points.read_points(p)


def test_unknown_extension(tmp_path):
    p = tmp_path / "shape.xyz"
    p.write_text("0,0\n1,0\n1,1\n")
    with pytest.raises(InputError, match="unknown points file type '.xyz'"):
        points.read_points(p)


# -- frames writers ----------------------------------------------------------------


@pytest.fixture
def sequence():
    a, b = core.match_pair(core.preset("circle", 32), core.preset("star:5", 32))
    frames = core.interpolate(a, b, 7, "hfs", law="linear", ratio=3)
    descs = core.interpolate_descriptors(core.descriptors(a), core.descriptors(b), 7, "hfs",
                                         law="linear", ratio=3)
    return frames, descs


def test_npz_writer(tmp_path, sequence):
    frames, descs = sequence
    p = tmp_path / "out.npz"
    points.write_frames_npz(p, frames, descs, {"mode": "hfs", "Q": 7})
    with np.load(p, allow_pickle=False) as z:
        assert sorted(z.files) == ["descriptors", "frames", "holes", "k", "meta", "offsets"]
        np.testing.assert_array_equal(z["offsets"], [0, 32])
        np.testing.assert_array_equal(z["holes"], [False])
        np.testing.assert_array_equal(z["frames"], frames)
        np.testing.assert_array_equal(z["descriptors"], descs)
        np.testing.assert_array_equal(z["k"], core.frequencies(32))
        assert z["frames"].dtype == complex and z["frames"].shape == (8, 32)
        assert json.loads(str(z["meta"])) == {"mode": "hfs", "Q": 7}
    np.testing.assert_array_equal(points.read_frames(p), frames)


def test_npz_writer_defaults_descriptors_to_fft(tmp_path, sequence):
    frames, _ = sequence
    p = tmp_path / "out.npz"
    points.write_frames_npz(p, frames)
    with np.load(p) as z:
        np.testing.assert_allclose(z["descriptors"], core.descriptors(frames), atol=1e-15)


def test_csv_writer(tmp_path, sequence):
    frames, _ = sequence
    p = tmp_path / "out.csv"
    points.write_frames_csv(p, frames, None, {})
    lines = p.read_text().splitlines()
    assert lines[0] == "frame,contour,vertex,x,y"
    assert len(lines) == 1 + 8 * 32
    q, c, v, x, y = lines[1 + 3 * 32 + 5].split(",")
    assert (int(q), int(c), int(v)) == (3, 0, 5)
    assert complex(float(x), float(y)) == frames[3, 5]
    np.testing.assert_array_equal(points.read_frames(p), frames)
    np.testing.assert_array_equal(points.read_points(p), core.clean(frames[0]))
    np.testing.assert_array_equal(shapes.load_shape(f"{p}#-1"), core.clean(frames[-1]))


def test_json_writer(tmp_path, sequence):
    frames, descs = sequence
    p = tmp_path / "out.json"
    points.write_frames_json(p, frames, descs, {"mode": "hfs"})
    doc = json.loads(p.read_text())
    assert doc["k"] == core.frequencies(32).tolist()
    assert (doc["N"], doc["Q"], doc["options"]) == (32, 7, {"mode": "hfs"})
    f = np.array(doc["frames"])
    assert f.shape == (8, 32, 2)
    np.testing.assert_array_equal(f[..., 0] + 1j * f[..., 1], frames)
    d = np.array(doc["descriptors"])
    np.testing.assert_array_equal(d[..., 0] + 1j * d[..., 1], descs)
    np.testing.assert_array_equal(points.read_frames(p), frames)
    np.testing.assert_array_equal(shapes.load_shape(f"{p}#4"), core.clean(frames[4]))


def test_frames_file_fragment_errors(tmp_path, sequence):
    frames, _ = sequence
    p = tmp_path / "out.npz"
    points.write_frames_npz(p, frames)
    with pytest.raises(InputError, match=r"frame 8 does not exist \(the file has frames 0 to 7\)"):
        shapes.load_shape(f"{p}#8")
    with pytest.raises(InputError, match="is not a frame number"):
        shapes.load_shape(f"{p}#last")
    c = tmp_path / "plain.csv"
    c.write_text("0,0\n1,0\n1,1\n")
    with pytest.raises(InputError, match="holds one shape"):
        shapes.load_shape(f"{c}#2")


def test_npz_without_frames_and_zip_bomb_cap(tmp_path, monkeypatch):
    p = tmp_path / "other.npz"
    np.savez(p, x=np.zeros(3))
    with pytest.raises(InputError, match="has no 'frames' array"):
        points.read_points(p)
    q = tmp_path / "big.npz"
    np.savez_compressed(q, frames=np.zeros((64, 1024), dtype=complex))
    # the cap is read where it is defined (points re-exports it for reading)
    monkeypatch.setattr(points_npz, "MAX_NPZ_UNPACKED", 1024 * 1024)
    with pytest.raises(InputError, match=r"unpacks to 1 MiB; the limit is 1 MiB"):
        points.read_points(q)


# -- atomic writes -----------------------------------------------------------------


def leftovers(folder) -> list[str]:
    return sorted(n for n in os.listdir(folder) if n.endswith(".tmp"))


def test_atomic_write_bytes_and_callable(tmp_path):
    p = tmp_path / "a.bin"
    assert atomic.atomic_write(p, b"hello") == p
    assert p.read_bytes() == b"hello"
    atomic.atomic_write(p, lambda fh: fh.write(b"world"))
    assert p.read_bytes() == b"world"
    assert leftovers(tmp_path) == []


def test_atomic_write_failure_keeps_old_file(tmp_path):
    p = tmp_path / "keep.txt"
    p.write_bytes(b"old")

    def boom(fh):
        fh.write(b"half of the new")
        raise RuntimeError("disk on fire")

    with pytest.raises(RuntimeError, match="disk on fire"):
        atomic.atomic_write(p, boom)
    assert p.read_bytes() == b"old"
    assert leftovers(tmp_path) == []
    with pytest.raises(RuntimeError):
        atomic.atomic_write(tmp_path / "new.txt", boom)
    assert not (tmp_path / "new.txt").exists()
    assert leftovers(tmp_path) == []


def test_atomic_write_interrupt_cleans_up(tmp_path):
    def interrupted(fh):
        fh.write(b"x")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic.atomic_write(tmp_path / "k.txt", interrupted)
    assert os.listdir(tmp_path) == []


def test_atomic_write_no_overwrite(tmp_path):
    p = tmp_path / "x.txt"
    p.write_text("mine")
    with pytest.raises(atomic.OutputExists, match="already exists"):
        atomic.atomic_write(p, b"theirs", overwrite=False)
    assert p.read_text() == "mine"

    def sneaky(fh):  # the file appears while the data is being produced
        (tmp_path / "y.txt").write_text("appeared")
        fh.write(b"late")

    with pytest.raises(atomic.OutputExists):
        atomic.atomic_write(tmp_path / "y.txt", sneaky, overwrite=False)
    assert (tmp_path / "y.txt").read_text() == "appeared"
    assert leftovers(tmp_path) == []


def test_atomic_write_missing_folder(tmp_path):
    with pytest.raises(FileNotFoundError):
        atomic.atomic_write(tmp_path / "no" / "x.txt", b"1")


def test_atomic_write_permissions(tmp_path):
    p = tmp_path / "perm.txt"
    atomic.atomic_write(p, b"1")
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(p.stat().st_mode) == 0o666 & ~umask
    os.chmod(p, 0o600)
    atomic.atomic_write(p, b"2")
    assert stat.S_IMODE(p.stat().st_mode) == 0o600


def test_check_output(tmp_path):
    p = tmp_path / "o.npz"
    assert atomic.check_output(p) == p
    p.write_bytes(b"")
    with pytest.raises(atomic.OutputExists) as ei:
        atomic.check_output(p)
    assert str(ei.value) == f"{p} already exists (use --force to overwrite)"
    assert isinstance(ei.value, FileExistsError) and ei.value.path == p
    assert atomic.check_output(p, force=True) == p
    with pytest.raises(IsADirectoryError, match="is a folder"):
        atomic.check_output(tmp_path, force=True)
    with pytest.raises(FileNotFoundError, match="does not exist"):
        atomic.check_output(tmp_path / "missing" / "o.npz")


def test_writer_failure_leaves_nothing(tmp_path, sequence, monkeypatch):
    frames, _ = sequence
    p = tmp_path / "out.csv"
    p.write_text("previous export")
    calls = {"n": 0}
    class Exploding(fio.Progress):
        def update(self, n=1):
            super().update(n)
            if self.done == 3:
                calls["n"] += 1
                raise OSError(28, "No space left on device")

    old = fio.set_progress_factory(Exploding)
    try:
        with pytest.raises(OSError, match="No space left"):
            points.write_frames_csv(p, frames)
        with pytest.raises(OSError):
            points.write_frames_json(tmp_path / "new.json", frames)
    finally:
        fio.set_progress_factory(old)
    assert calls["n"] == 2
    assert p.read_text() == "previous export"
    assert sorted(os.listdir(tmp_path)) == ["out.csv"]


# -- shapes registry ---------------------------------------------------------------


def test_load_shape_presets():
    np.testing.assert_array_equal(shapes.load_shape("circle"), core.preset("circle"))
    np.testing.assert_array_equal(shapes.load_shape("star:5", 100), core.preset("star:5", 100))
    z = shapes.load_shape("star:5@128", 100)  # an explicit @N is resampled to n
    assert z.size == 100
    np.testing.assert_allclose(z, core.resample(core.preset("star:5@128"), 100))


@pytest.mark.parametrize(
    ("spec", "needle"),
    [
        ("blob", "unknown shape 'blob': not a preset (circle, polygon"),
        ("star:x", "star:x: bad preset parameters"),
        ("fig1a@10", "Fig. 1 shapes need N >= 27"),
        ("shape.svgz", "no such file"),
        ("", "empty shape name"),
    ],
)
def test_load_shape_refusals(spec, needle):
    with pytest.raises(InputError) as ei:
        shapes.load_shape(spec)
    assert needle in one_line(ei.value)


def test_load_shape_n_limits():
    with pytest.raises(InputError, match="too small"):
        shapes.load_shape("circle", 2)
    with pytest.raises(InputError, match="above the limit"):
        shapes.load_shape("circle", core.MAX_POINTS + 1)


def test_load_shape_file_resampled(tmp_path):
    p = tmp_path / "sq.csv"
    p.write_text("0,0\n1,0\n1,1\n0,1\n")
    np.testing.assert_array_equal(shapes.load_shape(str(p)), SQUARE)
    z = shapes.load_shape(str(p), 8)
    np.testing.assert_allclose(z, [0, 0.5, 1, 1 + 0.5j, 1 + 1j, 0.5 + 1j, 1j, 0.5j])
    zp = shapes.load_shape(str(p), 6, method="pseudo")
    assert zp.size == 6 and set(SQUARE) <= set(zp)  # pseudo-vertices keep every vertex


def test_unknown_file_type_names_readable_ones(tmp_path):
    p = tmp_path / "shape.dxf"
    p.write_text("nothing")
    with pytest.raises(InputError) as ei:
        shapes.load_shape(str(p))
    msg = one_line(ei.value)
    assert msg.startswith(f"{p}: cannot read .dxf files (readable: ")
    assert ".csv" in msg and ".npy" in msg and ".json" in msg


def test_register_loader_and_scheme(tmp_path, monkeypatch):
    monkeypatch.setattr(registry, "_READERS", dict(registry._READERS))  # the one table
    seen = {}

    def loader(path, fragment, n):
        seen.update(path=path, fragment=fragment, n=n)
        return [[0, 0], [3, 0], [3, 3], [0, 3]]

    shapes.register_loader("DXF", loader)
    p = tmp_path / "shape.dxf"
    p.write_text("anything")
    assert shapes.spec_kind(f"{p}#2") == "file"
    z = shapes.load_shape(f"{p}#2", 8)
    assert seen == {"path": p, "fragment": "2", "n": 8}
    assert z.size == 8 and z[1] == 1.5

    shapes.register_loader(".two", lambda path, fragment: SQUARE)  # two-argument loaders too
    (tmp_path / "s.two").write_text("")
    np.testing.assert_array_equal(shapes.load_shape(str(tmp_path / "s.two")), SQUARE)

    shapes.register_scheme("poly", lambda arg, n: core.polygon(int(arg), n or 12))
    assert shapes.spec_kind("poly:5") == "scheme"
    assert shapes.load_shape("poly:5").size == 12
    assert shapes.load_shape("poly:5", 30).size == 30
    with pytest.raises(ValueError, match="is a preset name"):
        shapes.register_scheme("star", loader)


def test_lazy_loader_by_name(tmp_path, monkeypatch):
    monkeypatch.setattr(registry, "_READERS", dict(registry._READERS))
    shapes.register_loader(".lazy", "fdstudio.io.points:read_csv_points")
    p = tmp_path / "s.lazy"
    p.write_text("0,0\n1,0\n1,1\n0,1\n")
    np.testing.assert_array_equal(shapes.load_shape(str(p)), SQUARE)
    shapes.register_loader(".gone", "fdstudio.io.no_such_module:reader")
    (tmp_path / "s.gone").write_text("")
    with pytest.raises(InputError, match="is not available"):
        shapes.load_shape(str(tmp_path / "s.gone"))


def test_spec_kind():
    assert shapes.spec_kind("star:5:0.4") == "preset"
    assert shapes.spec_kind("star:5@128") == "preset"
    assert shapes.spec_kind("fig1c") == "preset"
    assert shapes.spec_kind("outline.csv") == "file"
    assert shapes.spec_kind("run.npz#3") == "file"
    assert shapes.spec_kind("dir/whatever") == "file"


# -- progress ----------------------------------------------------------------------


class FakeTTY(io.StringIO):
    def isatty(self):
        return True


def test_progress_silent_by_default():
    bar = fio.progress(10, "x")
    with bar:
        bar.update(10)
    assert type(bar) is fio.Progress and bar.done == 10


def test_terminal_progress_draws_and_erases():
    out = FakeTTY()
    bar = fio.TerminalProgress(4, "writing", out, delay=0.0, interval=0.0, width=8)
    with bar:
        bar.update()
        assert out.getvalue().endswith("writing [##------]  25% 1/4")
        bar.update(3)
        assert out.getvalue().endswith("writing [########] 100% 4/4")
    assert out.getvalue().endswith("\r" + " " * len("writing [########] 100% 4/4") + "\r")


def test_terminal_progress_waits_before_drawing():
    out = FakeTTY()
    with fio.TerminalProgress(100, "quick", out, delay=60.0) as bar:
        bar.update(100)
    assert out.getvalue() == ""


def test_terminal_progress_only_on_a_tty():
    with fio.terminal_progress(io.StringIO()) as shown:
        assert shown is False
        assert type(fio.progress(3)) is fio.Progress
    tty = FakeTTY()
    with fio.terminal_progress(tty) as shown:
        assert shown is True
        bar = fio.progress(3, "t")
        assert isinstance(bar, fio.TerminalProgress) and bar.stream is tty
    assert type(fio.progress(3)) is fio.Progress
