"""``fdstudio render PROJECT`` and ``fdstudio info PROJECT`` (issue 13 §3), ``example:NAME``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio.cli import example_names, resolve_project
from fdstudio.core import MorphSettings
from fdstudio.io.project import read_animation, save_project


@pytest.fixture
def keys_project(tmp_path):
    outer = core.preset("circle@48")
    state = {
        "keys": [
            {"contours": [core.preset("circle@64")], "holes": (False,), "frame": 0},
            {"contours": [outer, 0.5 * outer[::-1].copy()], "holes": (False, True),
             "frame": 6},
            {"contours": [core.preset("heart@80")], "holes": (False,), "frame": 15},
        ],
        "segments": [
            {"settings": MorphSettings(mode="linear", frames=6), "pairs": [], "pins": []},
            {"settings": MorphSettings(mode="cast", frames=9, phases=(3, 3, 3)), "pairs": [],
             "pins": []},
            {"settings": MorphSettings(mode="hfs", frames=5), "pairs": [], "pins": []},
        ],
        "loop": True,
    }
    path = tmp_path / "keys.fdstudio"
    save_project(path, state)
    return path


def test_render_example_npz_is_the_projects_frames(tmp_path, capsys, run):
    out = tmp_path / "fig3.npz"
    code, stdout, err = run(capsys, "render", "example:fig3-casting", "-o", out)
    assert (code, err) == (0, ""), err
    assert stdout == (f"wrote {out}: 20 frames of 64 vertices from example:fig3-casting "
                      "(2 keys)\n")
    anim = read_animation(resolve_project("example:fig3-casting"))
    s = anim.segments[0]
    assert (s.mode, s.nu) == ("cast", 6)
    # computed apart from the renderer: the version-1 pipeline on the shapes as drawn
    a, b = core.match_pair(*anim.drawn, n=s.common_n, method=s.resample_method,
                           align_start=s.align, match_orientation=s.align)
    want = core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())
    with np.load(out, allow_pickle=False) as z:
        np.testing.assert_array_equal(z["frames"], want)
        np.testing.assert_array_equal(z["keys"], [0, 19])
        np.testing.assert_array_equal(z["offsets"], [0, 64])
        meta = json.loads(str(z["meta"]))
    assert meta["segments"][0]["mode"] == "cast"


def test_render_example_gif(tmp_path, capsys, run, refuse):
    from PIL import Image

    out = tmp_path / "fig3.gif"
    code, _, err = run(capsys, "render", "example:fig3-casting", "-o", out, "-O", "size=64")
    assert (code, err) == (0, "")
    with Image.open(out) as im:
        assert im.n_frames == 20 and im.size == (64, 64)
    refuse(capsys, ["render", "example:fig3-casting", "-o", out], "already exists")
    assert run(capsys, "render", "example:fig3-casting", "-o", out, "--force", "-q")[:2] == (0, "")


def test_render_keys_project(tmp_path, capsys, keys_project, run):
    out = tmp_path / "k.npz"
    code, stdout, err = run(capsys, "render", keys_project, "-o", out)
    assert (code, err) == (0, ""), err
    anim = read_animation(keys_project)
    frames, kf, offsets, holes = anim.frames()
    chain = core.KeyChain(anim.keys, anim.key_frames,
                          [{"mode": s.mode, **s.interpolation_options()} for s in anim.segments],
                          loop=True)
    with np.load(out, allow_pickle=False) as z:
        np.testing.assert_array_equal(z["frames"], chain.frames())
        np.testing.assert_array_equal(z["keys"], [0, 6, 15, 20])
        np.testing.assert_array_equal(z["offsets"], chain.offsets)
        np.testing.assert_array_equal(z["holes"], chain.holes)
        got = z["frames"]
    for i in range(3):
        np.testing.assert_array_equal(got[kf[i]], chain.chain.key_points(i))
    np.testing.assert_array_equal(got[20], got[0])
    assert f"in {len(holes)} contours" in stdout and "(3 keys)" in stdout
    # drawn with its holes by the animated writers and the image formats alike
    assert run(capsys, "render", keys_project, "-o", tmp_path / "k.anim.svg")[0] == 0
    assert run(capsys, "render", keys_project, "-o", tmp_path / "k.gif")[0] == 0
    assert (tmp_path / "k.gif").read_bytes()[:6] == b"GIF89a"


def test_info_project(capsys, keys_project, run):
    code, out, err = run(capsys, "info", keys_project)
    assert (code, err) == (0, "")
    lines = out.splitlines()
    assert lines[1].split() == ["keys", "3"]
    assert lines[2].startswith("segments     3 (a loop")
    assert lines[3].split() == ["frames", "21"]
    assert "key 1   at frame 6     2 contours, 1 hole, N 96" in lines[5]
    seg = [line for line in lines if line.startswith("  segment")]
    assert len(seg) == 3
    assert "key 1 -> key 2, 9 frames, mode cast:" in seg[1] and "phases=3,3,3" in seg[1]
    assert "key 2 -> key 0, 5 frames, mode hfs:" in seg[2]
    code, out, _ = run(capsys, "info", keys_project, "--json")
    doc = json.loads(out)
    assert [k["frame"] for k in doc["keys"]] == [0, 6, 15]
    assert [s["settings"]["mode"] for s in doc["segments"]] == ["linear", "cast", "hfs"]
    assert doc["loop"] is True and doc["keys"][1]["holes"] == 1


def test_info_example(capsys, run):
    code, out, _ = run(capsys, "info", "example:fig2-hfs")
    assert code == 0 and "keys         2" in out and "mode hfs" in out


def test_unknown_example_has_a_hint(tmp_path, capsys, refuse):
    assert "fig3-casting" in example_names()
    refuse(capsys, ["render", "example:fig3-cast", "-o", tmp_path / "x.gif"],
           "no bundled example 'fig3-cast'; did you mean example:fig3-casting?")
    err = refuse(capsys, ["info", "example:zzzzzz"], "no bundled example 'zzzzzz' (examples: ")
    listed = err.split("(examples: ", 1)[1].rstrip(")\n").split(", ")
    assert listed == sorted(example_names())
    refuse(capsys, ["render", tmp_path / "nope.fdstudio", "-o", tmp_path / "x.gif"],
           "no such project file")
    bad = tmp_path / "bad.fdstudio"
    bad.write_text("{")
    refuse(capsys, ["render", bad, "-o", tmp_path / "x.gif"], "bad.fdstudio")
    assert not (tmp_path / "x.gif").exists()


def test_example_opens_in_the_window(monkeypatch, capsys):
    import fdstudio.__main__ as entry
    import fdstudio.launch

    opened = []
    monkeypatch.setattr(fdstudio.launch, "launch_gui", lambda args: opened.append(args) or 0)
    assert entry.main(["example:fig1c"]) == 0
    assert opened == [[str(resolve_project("example:fig1c"))]]
    assert opened[0][0].endswith("fig1c.fdstudio")
    assert entry.main(["example:fig1x"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "did you mean example:fig1" in err
    assert len(opened) == 1
