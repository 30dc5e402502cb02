"""End to end in a real window: Xvfb + Qt's xcb platform (not offscreen).

Imports an SVG, drags a frequency in the spectrum, previews HFS, exports a GIF and
checks the GIF's frames. Skipped, with the reason, only where Xvfb cannot run or Qt's
xcb platform cannot load on it (missing xcb libraries: probed in a subprocess, since a
platform plugin that fails to load aborts the process).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageSequence

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SVG = ROOT / "resources" / "examples" / "sources" / "fish.svg"

pytestmark = pytest.mark.xvfb


def _free_display() -> int:
    for n in range(90, 200):
        if not Path(f"/tmp/.X11-unix/X{n}").exists() and not Path(f"/tmp/.X{n}-lock").exists():
            return n
    raise RuntimeError("no free X display number")


@pytest.fixture(scope="module")
def xvfb():
    exe = shutil.which("Xvfb")
    if exe is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb); .ci/run installs it")
    n = _free_display()
    proc = subprocess.Popen([exe, f":{n}", "-screen", "0", "1400x1000x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    sock = Path(f"/tmp/.X11-unix/X{n}")
    for _ in range(100):
        if sock.exists() or proc.poll() is not None:
            break
        time.sleep(0.05)
    if proc.poll() is not None or not sock.exists():
        err = proc.stderr.read().decode(errors="replace")[-300:] if proc.stderr else ""
        proc.kill()
        pytest.skip(f"Xvfb could not start here: {err.strip() or 'no socket'}")
    try:
        reason = _xcb_unusable(f":{n}")
        if reason:
            pytest.skip(f"Xvfb runs but Qt's xcb platform cannot load: {reason}")
        yield f":{n}"
    finally:
        _stop(proc)


XCB_PROBE = ("import sys\n"
             "from PySide6.QtGui import QGuiApplication\n"
             "app = QGuiApplication(sys.argv[:1])\n"
             "print('PLATFORM', app.platformName())\n")


def _xcb_unusable(display: str) -> str:
    """Why a Qt application cannot start on ``display`` with the xcb platform ("" if it
    can). In a subprocess: Qt aborts the process when a platform plugin fails to load."""
    env = {**os.environ, "DISPLAY": display, "QT_QPA_PLATFORM": "xcb"}
    try:
        out = subprocess.run([sys.executable, "-c", XCB_PROBE], env=env, capture_output=True,
                             text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "a Qt application did not start within 120 s"
    if out.returncode == 0 and "PLATFORM xcb" in out.stdout:
        return ""
    lines = [ln.strip() for ln in out.stderr.splitlines() if ln.strip()]
    # Qt's own message names the plugin and the missing library; keep it, in one line
    said = next((ln for ln in lines if "xcb" in ln), lines[-1] if lines else "")
    return said[:300] or f"exit status {out.returncode}"


def _stop(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(5)
    except subprocess.TimeoutExpired:
        proc.kill()


def test_import_edit_preview_export_in_a_real_window(xvfb, tmp_path):
    env = dict(os.environ)
    env.update(DISPLAY=xvfb, QT_QPA_PLATFORM="xcb", XDG_CONFIG_HOME=str(tmp_path / "cfg"),
               XDG_DATA_HOME=str(tmp_path / "data"), XDG_RUNTIME_DIR=str(tmp_path / "run"))
    (tmp_path / "run").mkdir(mode=0o700)
    proc = subprocess.run([sys.executable, str(HERE / "driver.py"), str(SVG), str(tmp_path)],
                          env=env, capture_output=True, text=True, timeout=240, cwd=ROOT)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("E2E ")]
    assert proc.returncode == 0 and lines, proc.stderr[-3000:]
    r = json.loads(lines[-1][4:])

    assert r["platform"] == "xcb"
    # the SVG became the start shape in one undoable step
    assert r["imported"] and r["import_dialog"]
    assert r["undo_text_import"].startswith("Import")
    assert r["n_start"] >= 3
    # the drag changed exactly c(3), upwards
    assert r["edited_k"] == [3]
    assert r["amp_after"] > r["amp_before"]
    assert "c(3)" in r["undo_text_edit"]
    # HFS is previewed at the middle frame and equals the engine
    assert r["mode"] == "hfs"
    assert r["frame"] == r["frames"] // 2
    assert r["sequence_matches_core"]
    shot = Image.open(r["screenshot"])
    assert shot.width >= 1000 and np.unique(np.asarray(shot.convert("L"))).size > 20
    # the GIF has Q + 1 frames of the chosen size, black strokes on white, moving
    assert r["exported"]
    gif = Image.open(r["gif"])
    frames = [np.asarray(f.convert("L")) for f in ImageSequence.Iterator(gif)]
    assert len(frames) == r["frames"] + 1
    assert all(f.shape == (200, 240) for f in frames)
    for f in frames:
        dark = f < 128
        assert 50 < dark.sum() < 0.5 * f.size  # an outline was drawn, not a blob
        # one fixed view for all frames, 10 px margin: a mitred 2 px stroke (SVG's miter
        # limit 4) reaches at most 4 px into it at a spike, so the outer 5 px stay white
        assert not dark[:5].any() and not dark[-5:].any()
        assert not dark[:, :5].any() and not dark[:, -5:].any()
    assert any(not np.array_equal(frames[0], f) for f in frames[1:])


def test_the_xcb_probe_says_why_qt_cannot_start():
    """The reason the end-to-end test would be skipped with: Qt's own words, one line."""
    reason = _xcb_unusable(f":{_free_display()}")  # a display nobody serves
    assert reason and "\n" not in reason
    assert "xcb" in reason or "display" in reason.lower()
