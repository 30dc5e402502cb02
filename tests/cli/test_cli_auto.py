"""``fdstudio export --mode auto``: one search, its choice reported and stored, reproducible."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fdstudio import core
from fdstudio import io as fio


def matched(start, end):
    return core.match_pair(fio.load_shape(start), fio.load_shape(end))


@pytest.mark.parametrize("flags", [[], ["--law", "linear", "--ratio", "2"], ["--vary-nu"],
                                   ["--no-vary-nu"]])
def test_auto_settings_reproduce_the_frames(tmp_path, capsys, flags, run):
    out = tmp_path / "auto.npz"
    code, stdout, err = run(capsys, "export", "--start", "fig1c", "--end", "star:5", "--mode",
                            "auto", "--frames", 12, *flags, "-o", out)
    assert (code, err) == (0, ""), err
    lines = stdout.splitlines()
    assert len(lines) == 2 and lines[0].startswith("auto chose {")
    printed = json.loads(lines[0][len("auto chose "):])
    with np.load(out, allow_pickle=False) as z:
        frames = z["frames"]
        descs = z["descriptors"]
        stored = json.loads(str(z["settings"]))
        meta = json.loads(str(z["meta"]))
    assert stored == printed
    assert meta["mode"] == "auto"
    a, b = matched("fig1c", "star:5")
    # the settings passed back to interpolate give the very same frames
    settings = dict(stored)
    mode = settings.pop("mode")
    assert mode != "auto"
    np.testing.assert_array_equal(core.interpolate(a, b, 12, mode, **settings), frames)
    # and they are what the engine itself chooses
    want, chosen, _ = core.auto.choose(a, b, 12, **_law(flags))
    np.testing.assert_array_equal(frames, want)
    assert chosen == stored
    np.testing.assert_allclose(descs, core.descriptors(frames), atol=1e-12)
    np.testing.assert_array_equal(frames[0], a)


def _law(flags):
    out = {"law": "uniform", "ratio": 3.0, "translation": "law"}
    if "--law" in flags:
        out.update(law="linear", ratio=2.0)
    if "--vary-nu" in flags:
        out["vary_nu"] = True
    if "--no-vary-nu" in flags:
        out["vary_nu"] = False
    return out


def test_vary_nu_is_on_by_default(tmp_path, capsys, run):
    """The CLI's auto is the engine's default (vary_nu on); --no-vary-nu is the engine's
    vary_nu=False, whose settings never hold a varying cut-off."""
    printed = {}
    for flags in ([], ["--no-vary-nu"]):
        out = tmp_path / f"a{len(flags)}.npz"
        code, stdout, err = run(capsys, "export", "--start", "fig1c", "--end", "star:5",
                                "--mode", "auto", "--frames", 12, *flags, "-o", out)
        assert (code, err) == (0, ""), err
        printed[len(flags)] = json.loads(stdout.splitlines()[0][len("auto chose "):])
    a, b = matched("fig1c", "star:5")
    assert printed[0] == core.auto.choose(a, b, 12, **_law([]))[1]
    assert printed[1] == core.auto.choose(a, b, 12, **_law(["--no-vary-nu"]))[1]
    assert "frame_nu" not in printed[1]


def test_auto_quiet_prints_nothing(tmp_path, capsys, run):
    code, stdout, err = run(capsys, "export", "--start", "circle", "--end", "star:5", "--mode",
                            "auto", "--frames", 5, "-q", "-o", tmp_path / "a.npz")
    assert (code, stdout, err) == (0, "", "")


@pytest.mark.parametrize(("flags", "needle"), [
    (["--mode", "auto", "--order", "low-first"], "--order does not apply to --mode auto"),
    (["--mode", "auto", "--alpha", "real"], "--alpha does not apply to --mode auto"),
    (["--mode", "auto", "--nu", "4"], "--nu only applies to --mode cast"),
    (["--mode", "hfs", "--vary-nu"], "--vary-nu only applies to --mode auto"),
    (["--mode", "hfs", "--no-vary-nu"], "--no-vary-nu only applies to --mode auto"),
])
def test_auto_refusals(tmp_path, capsys, flags, needle, run):
    code, out, err = run(capsys, "export", "--start", "circle", "--end", "star:5",
                         "--frames", 5, *flags, "-o", tmp_path / "a.npz")
    assert code == 2 and out == ""
    assert len(err.splitlines()) == 1 and needle in err
    assert not (tmp_path / "a.npz").exists()
