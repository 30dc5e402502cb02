"""Project files: bit-exact round trips, every kind of bad file refused, atomic saves."""

from __future__ import annotations

import hashlib
import json
import os
import re
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.io.project import (
    FORMAT,
    MAX_PROJECT_BYTES,
    VERSION,
    ProjectError,
    load_project,
    save_project,
    state_from_json,
    state_to_json,
)

ROOT = Path(__file__).resolve().parents[2]


def make_state(**changes):
    state = {
        "start": core.preset("star:5"),
        "end": core.preset("heart@80"),
        "settings": MorphSettings(mode="cast", frames=19, phases=(8, 3, 8), nu=6),
        "active": "end",
        "frame": 7,
        "selected_k": -3,
        "view": {"grid": True, "curve_range": [[-1.5, 1.5], [-1.2, 1.2]]},
    }
    state.update(changes)
    return state


def v1_text(state):
    """A version-1 project as FD Studio 0.2 wrote it (it writes only the current version
    now; version 1 is still read, through the upgrade)."""
    settings = state.get("settings") or MorphSettings()
    if not isinstance(settings, MorphSettings):
        settings = MorphSettings.from_dict(settings)
    header = {"format": FORMAT, "version": 1, "active": state.get("active", "start"),
              "frame": int(state.get("frame", 0)),
              "selected_k": int(state.get("selected_k", 2)),
              # 0.2 had no pacing, area, casting's cut-off, auto's scoring nor riding holes
              # (docs/math.md §20, §22, §8, §21, §14): no version-1 file holds them
              "settings": {k: v for k, v in settings.to_dict().items()
                           if k not in ("pacing", "area", "cutoff", "scoring", "holes")},
              "view": dict(state.get("view") or {})}
    text = json.dumps(header, indent=2, ensure_ascii=False)
    parts = [text[:-2] + ',\n  "shapes": {\n']
    for which in ("start", "end"):
        z = core.as_complex(state[which])
        lines = ",\n".join(f"      [{x!r}, {y!r}]" for x, y in zip(z.real.tolist(),
                                                                    z.imag.tolist(),
                                                                    strict=True))
        parts.append(f'    "{which}": [\n{lines}\n    ]' + (",\n" if which == "start" else "\n"))
    return "".join(parts) + "  }\n}\n"


def test_the_v1_writer_here_is_0_2s():
    """The version-1 text above is byte for byte what 0.2 wrote (kept in tests/data)."""
    path = ROOT / "tests" / "data" / "projects" / "v1-star-heart.fdstudio"
    assert v1_text(make_state()) == path.read_text(encoding="utf-8")


def assert_same(a, b):
    for w in ("start", "end"):
        assert a[w].dtype == b[w].dtype == complex
        np.testing.assert_array_equal(a[w], b[w])  # bit-exact
    for key in ("settings", "active", "frame", "selected_k", "view"):
        assert a[key] == b[key]


def test_round_trip_is_exact(tmp_path):
    state = make_state()
    path = tmp_path / "p.fdstudio"
    save_project(path, state)
    assert_same(load_project(path), state)


def test_text_is_readable_and_diffable():
    text = state_to_json(make_state())
    obj = json.loads(text)
    # one writer: two shapes are written in the current version, as every document
    assert obj["format"] == FORMAT and obj["version"] == VERSION == 3
    assert list(obj)[:2] == ["format", "version"]
    assert list(obj)[-1] == "keys"  # settings first, the long vertex lists last
    assert obj["as_drawn"] is True  # two shapes keep the paper's rules, saved
    vertex_lines = [ln for ln in text.splitlines() if re.match(r"^          \[-?\d", ln)]
    assert len(vertex_lines) == 64 + 80  # one vertex per line
    assert text.endswith("}\n")


def test_version_1_is_upgraded_to_the_same_state():
    path = ROOT / "tests" / "data" / "projects" / "v1-star-heart.fdstudio"
    old = load_project(path)
    assert_same(old, make_state())
    assert old.keyframes.as_drawn and old.keyframes.count == 2 and old.current_key == 1
    again = state_from_json(state_to_json(old))  # written as version 3, read back
    assert_same(again, make_state())
    assert again.keyframes == old.keyframes


finite = st.floats(allow_nan=False, allow_infinity=False, width=64)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(finite, finite), min_size=3, max_size=60, unique=True),
       st.integers(1, 200), st.sampled_from(["linear", "hfs", "cast", "polar"]),
       st.floats(0.1, 10))
def test_round_trip_property(points, frames, mode, ratio):
    z = np.array([complex(x, y) for x, y in points])
    if mode == "cast":
        frames = max(frames, 3)
    try:
        z = core.clean(z)
    except core.CurveError:
        return
    state = make_state(start=z, end=z[::-1].copy(), active="start", frame=0, selected_k=1,
                       settings=MorphSettings(mode=mode, frames=frames, ratio=ratio))
    assert_same(state_from_json(state_to_json(state)), state)


def test_bytes_and_bom_accepted():
    text = state_to_json(make_state())
    assert_same(state_from_json(text.encode()), make_state())
    assert_same(state_from_json(b"\xef\xbb\xbf" + text.encode()), make_state())


def _obj():
    return json.loads(v1_text(make_state()))


def _edit(fn):
    obj = _obj()
    fn(obj)
    return json.dumps(obj)


def _set(path, value):
    def fn(obj):
        target = obj
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
    return _edit(fn)


def _delete(path):
    def fn(obj):
        target = obj
        for key in path[:-1]:
            target = target[key]
        del target[path[-1]]
    return _edit(fn)


GOOD = v1_text(make_state())

BAD = {
    "empty": ("", "empty"),
    "whitespace": ("  \n ", "empty"),
    "not json": ("hello", "damaged"),
    "truncated": (GOOD[: len(GOOD) // 2], "truncated"),
    "truncated at the end": (GOOD[:-3], "truncated"),
    "non-utf8": (b"\xff\xfe{\x00", "not UTF-8"),
    "latin-1 text": ('{"format": "fdstudio", "name": "caf\xe9"}'.encode("latin-1"), "UTF-8"),
    "json array": ("[1, 2, 3]", "not a JSON object"),
    "json string": ('"fdstudio"', "not a JSON object"),
    "no format": (_delete(["format"]), "no \"format\""),
    "wrong format": (_set(["format"], "inkscape"), "not an FD Studio project"),
    "newer version": (_set(["version"], VERSION + 1), f"newer FD Studio (schema v{VERSION + 1})"),
    "version zero": (_set(["version"], 0), "schema version"),
    "version string": (_set(["version"], "1"), "schema version"),
    "version bool": (_set(["version"], True), "schema version"),
    "unknown field": (_set(["colour"], "red"), "unknown field"),
    "no shapes": (_delete(["shapes"]), "shapes"),
    "shapes list": (_set(["shapes"], []), "shapes"),
    "missing end": (_delete(["shapes", "end"]), "end shape is missing"),
    "extra shape": (_set(["shapes", "middle"], [[0, 0]]), "unknown shape"),
    "shape not list": (_set(["shapes", "start"], "star"), "start shape"),
    "vertex not pair": (_set(["shapes", "start"], [[0, 0, 0], [1, 0, 0], [0, 1, 0]]), "pairs"),
    "vertex string": (_set(["shapes", "start"], [[0, 0], ["1", 0], [0, 1]]), "pairs"),
    "vertex bool": (_set(["shapes", "start"], [[0, 0], [True, 0], [0, 1]]), "pairs"),
    "vertex null": (_set(["shapes", "start"], [[0, 0], [None, 0], [0, 1]]), "pairs"),
    "vertex nested": (_set(["shapes", "start"], [[0, 0], [[1], 0], [0, 1]]), "pairs"),
    "vertex object": (_set(["shapes", "start"], [[0, 0], {"x": 1}, [0, 1]]), "pairs"),
    "two points": (_set(["shapes", "start"], [[0, 0], [1, 0]]), "at least 3"),
    "three equal points": (_set(["shapes", "end"], [[1, 1], [1, 1], [1, 1]]), "at least 3"),
    "NaN coordinate": (GOOD.replace("[6.123233995736766e-17, 1.0]", "[NaN, 1.0]", 1), "NaN"),
    "Infinity coordinate": (GOOD.replace("[6.123233995736766e-17, 1.0]", "[Infinity, 1.0]",
                                         1), "Infinity"),
    "huge coordinate": (GOOD.replace("[6.123233995736766e-17, 1.0]", "[1e999, 1.0]", 1),
                        "not finite"),
    "huge integer": (GOOD.replace("[6.123233995736766e-17, 1.0]", f"[{10 ** 400}, 1.0]", 1),
                     "shapes.start[0][0]: a whole number of 401 digits"),
    "unknown setting": (_set(["settings", "speed"], 3), "unknown setting"),
    "bad mode": (_set(["settings", "mode"], "warp"), "unknown mode"),
    "frames string": (_set(["settings", "frames"], "19"), "whole number"),
    "frames float": (_set(["settings", "frames"], 19.5), "whole number"),
    "ratio string": (_set(["settings", "ratio"], "3"), "ratio"),
    "ratio huge": (GOOD.replace('"ratio": 3.0', '"ratio": 1e999'), "too large"),
    "ratio infinity": (_set(["settings", "ratio"], 1e999), "Infinity"),
    "phases not summing": (_set(["settings", "phases"], [8, 3, 9]), "must equal Q"),
    "phases wrong type": (_set(["settings", "phases"], "8,3,8"), "phases"),
    "phases strings": (_set(["settings", "phases"], ["8", "3", "8"]), "settings"),
    "settings list": (_set(["settings"], [1]), "settings"),
    "active other": (_set(["active"], "middle"), "active"),
    "frame negative": (_set(["frame"], -1), "frame"),
    "frame too big": (_set(["frame"], 20), "frame"),
    "frame string": (_set(["frame"], "0"), "frame"),
    "selected k out of range": (_set(["selected_k"], 500), "selected frequency"),
    "selected k float": (_set(["selected_k"], 2.0), "selected frequency"),
    "view list": (_set(["view"], [1]), "view"),
    "view huge number": (GOOD.replace('"grid": true', '"grid": 1e999'), "too large"),
    "origin number": (_set(["origin"], 5), "origin"),
    "deep nesting": ('{"format": "fdstudio", "version": 1, "view": ' + "[" * 100000
                     + "]" * 100000 + "}", "nested"),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_project_refused(name):
    data, fragment = BAD[name]
    with pytest.raises(ProjectError) as info:
        state_from_json(data)
    message = str(info.value)
    assert fragment.lower() in message.lower(), message
    assert "\n" not in message  # one line for the dialog


def test_bad_files_on_disk(tmp_path):
    with pytest.raises(ProjectError, match="cannot read"):
        load_project(tmp_path / "missing.fdstudio")
    with pytest.raises(ProjectError, match="folder"):
        load_project(tmp_path)
    big = tmp_path / "big.fdstudio"
    with big.open("wb") as fh:  # sparse: costs no disk
        fh.truncate(MAX_PROJECT_BYTES + 1)
    with pytest.raises(ProjectError, match="MiB"):
        load_project(big)


def test_oversized_text_refused():
    with pytest.raises(ProjectError, match="MiB"):
        state_from_json(b" " * (MAX_PROJECT_BYTES + 1))


def test_too_many_vertices_refused():
    obj = _obj()
    obj["shapes"]["start"] = [[0, 0]] * (core.MAX_POINTS + 1)
    with pytest.raises(ProjectError, match="limit"):
        state_from_json(json.dumps(obj))


@pytest.mark.parametrize("bad", [
    {"start": np.array([0, 1, np.nan])},
    {"start": np.array([0, 1])},
    {"view": {"thing": object()}},
    {"settings": {"mode": "warp"}},
    {"frame": 20},
    {"active": "middle"},
    {"selected_k": 100},
])
def test_unsaveable_state_refused_before_touching_the_file(tmp_path, bad):
    path = tmp_path / "p.fdstudio"
    save_project(path, make_state())
    before = path.read_bytes()
    with pytest.raises(ProjectError):
        save_project(path, make_state(**bad))
    assert path.read_bytes() == before


def test_save_into_missing_folder(tmp_path):
    with pytest.raises(ProjectError, match="cannot write"):
        save_project(tmp_path / "no" / "such" / "p.fdstudio", make_state())


def test_save_replaces_and_keeps_no_temporary(tmp_path):
    path = tmp_path / "p.fdstudio"
    save_project(path, make_state())
    save_project(path, make_state(active="start"))
    assert load_project(path)["active"] == "start"
    assert os.listdir(tmp_path) == ["p.fdstudio"]


def test_save_returns_the_signature_of_the_bytes_written(tmp_path):
    path = tmp_path / "p.fdstudio"
    sig = save_project(path, make_state())
    data = path.read_bytes()
    assert data == state_to_json(make_state()).encode()
    st_ = path.stat()
    assert (sig.size, sig.mtime_ns, sig.sha256) == (
        len(data), st_.st_mtime_ns, hashlib.sha256(data).hexdigest())


def test_save_keeps_the_permissions_of_the_file_it_replaces(tmp_path):
    path = tmp_path / "p.fdstudio"
    save_project(path, make_state())
    os.chmod(path, 0o640)
    save_project(path, make_state(active="start"))
    assert path.stat().st_mode & 0o7777 == 0o640
    os.chmod(path, 0o4750)  # a setuid bit is not carried over to new content
    save_project(path, make_state())
    assert path.stat().st_mode & 0o7777 == 0o750


def test_a_new_project_gets_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        save_project(tmp_path / "p.fdstudio", make_state())
    finally:
        os.umask(old)
    assert (tmp_path / "p.fdstudio").stat().st_mode & 0o777 == 0o640


def test_save_through_a_symbolic_link_keeps_the_link(tmp_path):
    # as QSaveFile did: the file the link names is replaced, the link stays a link
    real = tmp_path / "real.fdstudio"
    save_project(real, make_state())
    link = tmp_path / "link.fdstudio"
    link.symlink_to(real.name)
    sig = save_project(link, make_state(active="start"))
    assert link.is_symlink() and load_project(real)["active"] == "start"
    assert sig.sha256 == hashlib.sha256(real.read_bytes()).hexdigest()
    assert sorted(os.listdir(tmp_path)) == ["link.fdstudio", "real.fdstudio"]


@pytest.mark.parametrize("user", ["root", "a user who may not write the file"])
def test_a_read_only_project_is_replaced_keeping_its_mode(tmp_path, monkeypatch, user):
    # as the CLI's writer replaces a 0444 output with --force (issue 24 §7): one writer
    # (io.atomic), one behaviour; the folder's permission decides, the file keeps 0444
    path = tmp_path / "p.fdstudio"
    save_project(path, make_state())
    os.chmod(path, 0o444)
    if user != "root":  # root may write anything: ask as a user would be answered
        monkeypatch.setattr(os, "access", lambda p, mode, **kw: False)
    save_project(path, make_state(active="start"))
    assert load_project(path)["active"] == "start"
    assert path.stat().st_mode & 0o7777 == 0o444
    assert os.listdir(tmp_path) == ["p.fdstudio"]


def test_saving_over_a_folder_is_refused(tmp_path):
    (tmp_path / "p.fdstudio").mkdir()
    with pytest.raises(ProjectError, match="cannot write p.fdstudio: it is a folder"):
        save_project(tmp_path / "p.fdstudio", make_state())
    assert os.listdir(tmp_path) == ["p.fdstudio"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    from fdstudio.io.project import files  # where save_project writes each piece

    path = tmp_path / "p.fdstudio"
    save_project(path, make_state())
    before = path.read_bytes()

    def full(out, text, where, digest):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(files, "_write", full)
    with pytest.raises(ProjectError, match="cannot write p.fdstudio: No space left on device"):
        save_project(path, make_state(active="start"))
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["p.fdstudio"]


def test_save_accepts_settings_dict(tmp_path):
    path = tmp_path / "p.fdstudio"
    save_project(path, make_state(settings={"mode": "linear", "frames": 4}, frame=2))
    assert load_project(path)["settings"] == MorphSettings(mode="linear", frames=4)


KILL_SCRIPT = textwrap.dedent("""
    import sys, time
    import numpy as np
    from fdstudio.io import project
    from fdstudio.io.project import files
    original = files._write
    def slow_write(out, text, path, digest):
        original(out, text, path, digest)
        print("chunk", flush=True)  # one piece is in the temporary file
        time.sleep(0.05)
    files._write = slow_write
    n = 262_144
    rng = np.random.default_rng(1)
    z = np.exp(2j * np.pi * np.arange(n) / n) * (1 + 0.1 * rng.random(n))
    project.save_project(sys.argv[1], {"start": z, "end": z[::-1].copy()})
    print("done", flush=True)
""")


@pytest.mark.slow
def test_save_killed_midway_leaves_the_old_file(tmp_path):
    path = tmp_path / "work.fdstudio"
    old = make_state()
    save_project(path, old)
    before = path.read_bytes()
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-c", KILL_SCRIPT, str(path)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = proc.stdout.readline()
        assert line.strip() == "chunk", proc.stderr.read()
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == -signal.SIGKILL
    assert path.read_bytes() == before
    assert_same(load_project(path), old)
    # the temporary is a sibling named .fdstudio-tmp-PID-….tmp, never the project itself
    assert all(p.name == "work.fdstudio" or not p.name.endswith(".fdstudio")
               for p in tmp_path.iterdir())


# -- no size is trusted: budgets and widget ranges, refused when the project is read ----------
def _digits(n):
    return "9" * n


UNTRUSTED = {
    # the frames a document would allocate: (Q + 1) × N against limits.MAX_SAMPLES
    "common_n 262144, frames 100000": (
        {"settings": {"mode": "hfs", "frames": 100_000, "common_n": 262_144}},
        "settings: frames and common_n: Q = 100,000 frames of N = 262,144"),
    "frames 100000, common_n 2048": (
        {"settings": {"mode": "hfs", "frames": 100_000, "common_n": 2048}},
        "at most Q = 8,191 fits"),
    "frames 100000 with large shapes": (
        {"settings": {"mode": "linear", "frames": 100_000}, "n": 4096},
        "settings: frames (and the shapes' N)"),
    "common_n above the vertex limit": (
        {"settings": {"mode": "hfs", "frames": 2, "common_n": 10**7}},
        "settings: common_n = 10,000,000 is out of range"),
    # values that overflow the widgets showing them
    "nu 1e30 (an integer)": ({"settings": {"nu": 10**30}}, "settings: nu = 1,000,000,000"),
    "nu 2**31": ({"settings": {"nu": 2**31}}, "settings: nu"),
    "ratio 1e308": ({"settings": {"ratio": 1e308}}, "settings: ratio = 1e+308 is out of range"),
    "ratio tiny": ({"settings": {"ratio": 1e-300}}, "settings: ratio"),
    "phases huge": ({"settings": {"mode": "cast", "frames": 19, "phases": [2**40, 3, 8]}},
                    "settings: phases[0]"),
    "fps 1e9": ({"view": {"fps": 1e9}}, "the view state: fps"),
    "onion 10**6": ({"view": {"onion": 10**6}}, "the view state: onion"),
    "compare_frames huge": ({"view": {"compare_frames": 2**40}}, "compare_frames"),
    "filter preview nu negative": ({"view": {"filter_preview_nu": -5}}, "filter_preview_nu"),
    "curve_range 1e308": ({"view": {"curve_range": [[-1e308, 1e308], [-1, 1]]}},
                          "the view state: curve_range[0][0]"),
    "spectrum_range 1e300": ({"view": {"spectrum_range": [0, 1e300]}}, "spectrum_range[1]"),
    # 5,000-digit integers name the field, not sys.set_int_max_str_digits
    "5000-digit nu": ({"raw": ("\"nu\": 6", f"\"nu\": {_digits(5000)}")},
                      "settings.nu: a whole number of 5,000 digits"),
    "5000-digit frame": ({"raw": ("\"frame\": 7", f"\"frame\": -{_digits(5000)}")},
                         "frame: a whole number of 5,000 digits"),
    "5000-digit vertex": ({"raw": ("[6.123233995736766e-17, 1.0]", f"[{_digits(5000)}, 1]")},
                          "shapes.start[0][0]: a whole number of 5,000 digits"),
    "5000-digit view value": ({"raw": ('"grid": true', f'"grid": {_digits(5000)}')},
                              "view.grid: a whole number of 5,000 digits"),
}


def _untrusted_text(case):
    if "raw" in case:
        old, new = case["raw"]
        text = v1_text(make_state(start=core.preset("star:5@64"), active="start",
                                  selected_k=2))
        assert old in text
        return text.replace(old, new, 1)
    n = case.get("n", 64)
    obj = json.loads(v1_text(make_state(start=core.preset(f"star:5@{n}"),
                                        end=core.preset(f"heart@{n}"), frame=0,
                                        active="start", selected_k=2,
                                        settings=MorphSettings())))
    obj["settings"].update(case.get("settings", {}))
    obj["view"].update(case.get("view", {}))
    return json.dumps(obj)


@pytest.mark.parametrize("name", list(UNTRUSTED))
def test_untrusted_sizes_refused_when_read(name, tmp_path):
    import time

    text = _untrusted_text(UNTRUSTED[name][0])
    path = tmp_path / "p.fdstudio"
    path.write_text(text)
    t0 = time.perf_counter()
    with pytest.raises(ProjectError) as info:
        load_project(path)
    assert time.perf_counter() - t0 < 2.0  # refused before anything is built
    message = str(info.value)
    assert message.startswith("p.fdstudio: ") and "\n" not in message
    assert UNTRUSTED[name][1] in message, message
    assert "set_int_max_str_digits" not in message


def test_the_largest_sequence_that_fits_opens():
    from fdstudio.io import limits

    n = 2048
    q = limits.largest_frames(n)
    assert (q + 1) * n <= limits.MAX_SAMPLES < (q + 2) * n
    obj = json.loads(v1_text(make_state(frame=0, settings=MorphSettings())))
    obj["settings"].update(frames=q, common_n=n)
    assert state_from_json(json.dumps(obj))["settings"].frames == q
    obj["settings"].update(frames=q + 1)
    with pytest.raises(ProjectError, match=f"at most Q = {q:,} fits"):
        state_from_json(json.dumps(obj))


def test_cli_budget_is_the_one_budget():
    from fdstudio import cli
    from fdstudio.io import limits

    assert cli.MAX_SAMPLES == limits.MAX_SAMPLES


def test_bounds_are_the_widgets_ranges(qapp):
    """SETTING_BOUNDS / VIEW_BOUNDS are declared once, as the widgets' own ranges."""
    from fdstudio.io.project import SETTING_BOUNDS, VIEW_BOUNDS
    from fdstudio.model import Document
    from fdstudio.ui.timeline.controls import SettingsControls
    from fdstudio.ui.timeline.pane import TimelinePane

    doc = Document()
    controls = SettingsControls(doc)
    for name, box in (("frames", controls.frames), ("nu", controls.nu),
                      ("ratio", controls.ratio), ("phases", controls.q1)):
        assert (box.minimum(), box.maximum()) == SETTING_BOUNDS[name], name
    pane = TimelinePane(doc)
    assert (pane.fps.minimum(), pane.fps.maximum()) == VIEW_BOUNDS["fps"]
    assert (pane.onion.minimum(), pane.onion.maximum()) == VIEW_BOUNDS["onion"]
    pane.deleteLater()
    controls.deleteLater()


# -- version 2: keys and segments -------------------------------------------------------
EXAMPLES = sorted((ROOT / "resources" / "examples").glob("*.fdstudio"))


def _ring():
    outer = core.preset("circle@48")
    return [outer, 0.5 * outer[::-1].copy()]


def make_keys_state(**changes):
    s = MorphSettings
    state = {
        "keys": [
            {"contours": [core.preset("circle@64")], "holes": (False,), "frame": 0},
            {"contours": _ring(), "holes": (False, True), "frame": 12},
            {"contours": [core.preset("heart@80")], "holes": (False,), "frame": 31},
        ],
        "segments": [
            {"settings": s(mode="linear", frames=12), "pairs": [(0, 0), (None, 1)],
             "pins": [((0.0, 1.0), (0.0, 1.0))]},
            {"settings": s(mode="cast", frames=19, phases=(8, 3, 8)), "pairs": [],
             "pins": []},
            {"settings": s(mode="hfs", frames=7), "pairs": [], "pins": []},
        ],
        "loop": True,
        "current_key": 1,
        "active": "start",
        "frame": 20,
        "selected_k": -3,
        "view": {"grid": True},
    }
    state.update(changes)
    return state


def test_v2_round_trip_is_exact(tmp_path):
    state = make_keys_state()
    path = tmp_path / "k.fdstudio"
    save_project(path, state)
    assert json.loads(path.read_text())["version"] == VERSION == 3
    back = load_project(path)
    assert len(back["keys"]) == 3 and back["loop"] is True
    for a, b in zip(back["keys"], state["keys"], strict=True):
        assert a["frame"] == b["frame"] and tuple(a["holes"]) == tuple(b["holes"])
        shape = core.Shape(b["contours"], b["holes"])
        want = b["contours"] if len(b["contours"]) == 1 else shape.contours
        for za, zb in zip(a["contours"], want, strict=True):
            np.testing.assert_array_equal(za, zb)  # bit-exact
    for a, b in zip(back["segments"], state["segments"], strict=True):
        assert a["settings"] == b["settings"]
        assert a["pairs"] == list(b["pairs"]) and a["pins"] == list(b["pins"])
    # the current pair as the two-shape fields, for readers of version 1
    assert back["settings"] == state["segments"][1]["settings"]
    np.testing.assert_array_equal(back["end"], core.preset("heart@80"))
    for key in ("current_key", "active", "frame", "selected_k", "view"):
        assert back[key] == state[key]
    # saved again: the same text
    assert state_to_json(back) == path.read_text()


def _version(path):
    try:
        return json.loads(path.read_text())["version"]
    except (ValueError, KeyError, TypeError, UnicodeDecodeError, RecursionError):
        return None


V1_FILES = [p for p in EXAMPLES + sorted((ROOT / "tests" / "data").rglob("*.fdstudio"))
            if _version(p) in (1, None)]


def test_the_shipped_examples_are_v1_or_v2():
    versions = {p.stem: _version(p) for p in EXAMPLES}
    assert set(versions.values()) == {1, 2}
    assert sum(v == 1 for v in versions.values()) >= 10  # every example made before keys


@pytest.mark.parametrize("path", V1_FILES, ids=lambda p: p.stem)
def test_every_v1_file_reads_as_two_keys(path):
    from fdstudio.io.project import read_animation

    try:
        state = load_project(path)
    except ProjectError:
        assert "hostile" in path.parts  # the hostile corpus is refused as before
        return
    assert json.loads(path.read_text())["version"] == 1
    anim = read_animation(path)
    q = state["settings"].frames
    assert anim.key_frames == (0, q) and anim.loop is False
    assert anim.segments == (state["settings"],)
    frames, keys, offsets, holes = anim.frames()
    assert keys.tolist() == [0, q] and holes == (False,)
    a, b = core.match_pair(state["start"], state["end"], n=state["settings"].common_n)
    want = core.interpolate(a, b, q, state["settings"].mode,
                            **state["settings"].interpolation_options())
    np.testing.assert_array_equal(frames, want)
    # saved again it is the current version, and reads back as the same state: the same
    # two keys under the paper's rules, so the same frames (one writer, issue 22 §4)
    again = state_from_json(state_to_json(state))
    assert json.loads(state_to_json(state))["version"] == VERSION
    assert again.keyframes == state.keyframes and again.keyframes.as_drawn
    assert state_to_json(state) == state_to_json({k: state[k] for k in (
        "start", "end", "settings", "active", "frame", "selected_k", "view", "origin")})


def test_read_animation_of_keys(tmp_path):
    from fdstudio.io.project import Animation, read_animation

    path = tmp_path / "k.fdstudio"
    save_project(path, make_keys_state())
    anim = read_animation(path)
    assert isinstance(anim, Animation)
    assert anim.key_frames == (0, 12, 31, 38) and anim.loop
    assert [s.mode for s in anim.segments] == ["linear", "cast", "hfs"]
    assert [len(k) for k in anim.keys] == [1, 2, 1] and anim.keys[1].holes == (False, True)
    frames, keys, offsets, holes = anim.frames()
    chain = core.KeyChain(anim.keys, anim.key_frames,
                          [{"mode": s.mode, **s.interpolation_options()} for s in anim.segments],
                          loop=True, pairs=[list(p) or None for p in anim.pairs],
                          pins=[list(p) or None for p in anim.pins])
    np.testing.assert_array_equal(frames, chain.frames())
    assert frames.shape[0] == 39 and keys.tolist() == [0, 12, 31, 38]
    np.testing.assert_array_equal(frames[38], frames[0])  # the loop closes on key 0


def _v2(edit):
    obj = json.loads(state_to_json(make_keys_state()))
    edit(obj)
    return json.dumps(obj)


def _setv2(path, value):
    def fn(obj):
        target = obj
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
    return _v2(fn)


BAD_V2 = {
    "no keys": (_setv2(["keys"], None), "no \"keys\""),
    "one key": (_v2(lambda o: o.update(keys=o["keys"][:1], segments=o["segments"][:1],
                                       loop=False, current_key=0)), "from 2"),
    "too many keys": (_v2(lambda o: o.update(keys=o["keys"] * 400)), "from 2 to 1,000"),
    "first frame": (_setv2(["keys", 0, "frame"], 1), "keys[0].frame must be 0"),
    "frames decrease": (_setv2(["keys", 2, "frame"], 12), "keys[2].frame = 12 must be after"),
    "frame not int": (_setv2(["keys", 1, "frame"], 1.5), "keys[1].frame must be a whole"),
    "frame bool": (_setv2(["keys", 1, "frame"], True), "keys[1].frame must be a whole"),
    "Q disagrees": (_setv2(["keys", 2, "frame"], 30), "segments[1].settings: Q = 19"),
    "segment count": (_v2(lambda o: o["segments"].pop()), "need a list of 3 segments"),
    "bad setting": (_setv2(["segments", 2, "settings", "mode"], "warp"),
                    "segments[2].settings: unknown mode"),
    "setting out of range": (_setv2(["segments", 2, "settings", "nu"], 10**9),
                             "segments[2].settings: nu = 1,000,000,000 is out of range"),
    "segment field": (_setv2(["segments", 0, "extra"], 1), "segments[0]: unknown field"),
    "pairs": (_setv2(["segments", 0, "pairs"], [[0, 5]]), "segments[0].pairs: 5 is not"),
    "pins": (_setv2(["segments", 0, "pins"], [[0, 1]]), "segments[0].pins must be"),
    "pin too far": (_setv2(["segments", 0, "pins"], [[[0, 1e300], [0, 0]]]),
                     "segments[0].pins: a pin's coordinates"),
    "loop pins": (_setv2(["segments", 2, "pins"], [[[0, 1], [0, 1]]]), "closing segment"),
    "loop flag": (_setv2(["loop"], "yes"), "\"loop\" must be true or false"),
    "holes": (_setv2(["keys", 1, "holes"], [False]), "keys[1].holes must be one"),
    "all holes": (_setv2(["keys", 0, "holes"], [True]), "keys[0]: a shape needs at least"),
    "contour": (_setv2(["keys", 1, "contours", 1], [[0, 0], [1]]),
                "keys[1].contours[1] shape must be a list"),
    "no contours": (_setv2(["keys", 1, "contours"], []), "keys[1].contours must be a list"),
    "key field": (_setv2(["keys", 1, "name"], "x"), "keys[1]: unknown field"),
    "current key": (_setv2(["current_key"], 7), "\"current_key\" must be"),
    "frame": (_setv2(["frame"], 39), "the frame must be a whole number from 0 to 38"),
    "budget": (_v2(lambda o: (o["segments"][0]["settings"].update(common_n=2048),
                              o["segments"][2]["settings"].update(frames=100_000))),
               "the whole animation: Q = 100,031 frames of N = 2,048"),
    "unknown field": (_setv2(["shapes"], {}), "unknown field(s) in the project: shapes"),
}


@pytest.mark.parametrize("name", list(BAD_V2))
def test_bad_v2_refused_with_the_field_named(name):
    text, message = BAD_V2[name]
    with pytest.raises(ProjectError) as info:
        state_from_json(text)
    assert message in str(info.value), str(info.value)
    assert "\n" not in str(info.value)


def test_v2_vertex_cap_per_key():
    obj = json.loads(state_to_json(make_keys_state()))
    obj["keys"][1]["contours"][0] = [[0, 0]] * (core.MAX_POINTS + 1)
    with pytest.raises(ProjectError, match=r"keys\[1\].contours\[0\].*limit"):
        state_from_json(json.dumps(obj))


@pytest.mark.parametrize("bad", [
    {"loop": False},  # four segments for three keys
    {"current_key": 5},
    {"frame": 100},
])
def test_unsaveable_v2_state_refused_before_touching_the_file(tmp_path, bad):
    path = tmp_path / "k.fdstudio"
    save_project(path, make_keys_state())
    before = path.read_bytes()
    with pytest.raises(ProjectError):
        save_project(path, make_keys_state(**bad))
    assert path.read_bytes() == before


def test_read_animation_needs_no_qt_application():
    """``fdstudio render`` reads a project with no QApplication (a plain script)."""
    code = textwrap.dedent(f"""
        from fdstudio.io.project import read_animation
        from PySide6.QtCore import QCoreApplication
        anim = read_animation({str(ROOT / "resources" / "examples" /
                                   "cycle-circle-star-heart.fdstudio")!r})
        frames, keys, offsets, holes = anim.frames()
        assert QCoreApplication.instance() is None
        print(len(anim.keys), frames.shape[0], keys.tolist(), anim.loop)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["3", "55", "[0,", "16,", "35,", "54]", "True"]


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.integers(3, 40), st.sampled_from(["circle", "star:5", "heart"]),
                          st.sampled_from(["linear", "hfs", "polar"]), st.booleans()),
                min_size=2, max_size=6),
       st.booleans(), st.floats(0.2, 5.0))
def test_v2_round_trip_property(keys, loop, scale):
    frames, f = [], 0
    for q, *_ in keys:
        frames.append(f)
        f += q
    state = {
        "keys": [{"contours": ([scale * core.preset(f"{name}@{20 + 3 * i}")] if not hole else
                               [core.preset("circle@32"), 0.3 * core.preset("circle@24")[::-1]]),
                  "holes": (False,) if not hole else (False, True), "frame": frames[i]}
                 for i, (_, name, _, hole) in enumerate(keys)],
        "segments": [{"settings": MorphSettings(mode=m, frames=q), "pairs": [], "pins": []}
                     for q, _, m, _ in keys[: len(keys) - 1 + loop]],
        "loop": loop, "current_key": 0, "active": "start", "frame": 0, "selected_k": 1,
        "view": {},
    }
    back = state_from_json(state_to_json(state))
    assert back["loop"] == loop and len(back["keys"]) == len(keys)
    for a, b in zip(back["keys"], state["keys"], strict=True):
        assert a["frame"] == b["frame"] and tuple(a["holes"]) == tuple(b["holes"])
        want = (b["contours"] if len(b["contours"]) == 1
                else core.Shape(b["contours"], b["holes"]).contours)
        for za, zb in zip(a["contours"], want, strict=True):
            np.testing.assert_array_equal(za, core.clean(zb))
    assert [s["settings"] for s in back["segments"]] == [
        s["settings"] for s in state["segments"]]
