"""Saves killed by SIGKILL at random moments never lose the previous file; autosave
recovers the work of a killed session.

Kill trials: a helper process imports :mod:`fdstudio.io.project` once and forks one
saver per trial (fork is safe there: no Qt application, no threads); each saver
rewrites a large project over and over, alternating two states A and B, until the test
kills it with SIGKILL after a random delay. The file must then be, byte for byte, a
complete save of A or of B (both are checked to load). The figures — trials, kills that
landed mid-write, files lost — are printed for docs/robustness.md.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from fdstudio.io.project import load_project, save_project, state_to_json

ROOT = Path(__file__).resolve().parents[2]
TRIALS = 60
N = 30_000

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="needs fork and SIGKILL")

ZYGOTE = textwrap.dedent("""
    import json, os, sys, time
    import numpy as np
    from fdstudio.io.project import save_project

    def state(seed):
        rng = np.random.default_rng(seed)
        n = int(sys.argv[1])
        z = np.exp(2j * np.pi * np.arange(n) / n) * (1 + 0.1 * rng.random(n))
        return {"start": z, "end": z[::-1] * (2 + seed), "frame": seed, "selected_k": 2}

    states = [state(0), state(1)]
    print("ready", flush=True)
    for line in sys.stdin:
        path = line.strip()
        pid = os.fork()
        if pid == 0:
            phase = os.open(path + ".phase", os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
            i = 0
            while True:
                os.pwrite(phase, b"1", 0)  # inside save_project
                save_project(path, states[i % 2])
                os.pwrite(phase, b"0", 0)
                i += 1
        print(pid, flush=True)
        _, status = os.waitpid(pid, 0)
        print(json.dumps({"signal": os.WTERMSIG(status) if os.WIFSIGNALED(status) else None}),
              flush=True)
""")


def _state(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    z = np.exp(2j * np.pi * np.arange(N) / N) * (1 + 0.1 * rng.random(N))
    return {"start": z, "end": z[::-1] * (2 + seed), "frame": seed, "selected_k": 2}


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
def test_sigkill_during_save_never_loses_the_previous_file(tmp_path):
    versions = [state_to_json(_state(s)).encode() for s in (0, 1)]
    target = tmp_path / "big.fdstudio"
    save_project(target, _state(0))
    assert target.read_bytes() == versions[0]  # what save_project writes, byte for byte
    for v in versions:
        probe = tmp_path / "probe.fdstudio"
        probe.write_bytes(v)
        assert load_project(probe)["start"].size == N
    probe.unlink()
    t0 = time.perf_counter()
    save_project(target, _state(1))
    save_time = time.perf_counter() - t0

    env = dict(os.environ, PYTHONPATH=str(ROOT))
    env.pop("QT_QPA_PLATFORM", None)
    zygote = subprocess.Popen([sys.executable, "-c", ZYGOTE, str(N)], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, text=True, cwd=ROOT, env=env)
    rng = np.random.default_rng(2024)
    mid_write = lost = 0
    seen = set()
    try:
        assert zygote.stdout.readline().strip() == "ready"
        for _ in range(TRIALS):
            zygote.stdin.write(f"{target}\n")
            zygote.stdin.flush()
            pid = int(zygote.stdout.readline())
            time.sleep(float(rng.uniform(0.0, 3.0 * save_time)))
            os.kill(pid, signal.SIGKILL)
            report = json.loads(zygote.stdout.readline())
            assert report["signal"] == signal.SIGKILL
            phase = Path(f"{target}.phase")
            if phase.exists():  # a kill right after fork comes before the first save
                mid_write += phase.read_bytes() == b"1"
                phase.unlink()
            # a kill mid-save leaves the temporary (.fdstudio-tmp-PID-…) beside the
            # project; the next save there would sweep it, the test removes it itself
            for p in tmp_path.iterdir():
                if p.name != target.name:
                    p.unlink()
            data = target.read_bytes()
            if data not in versions:
                lost += 1
            else:
                seen.add(versions.index(data))
    finally:
        zygote.stdin.close()
        zygote.wait(timeout=30)
    print(f"\nkill trials: {TRIALS}, killed mid-write: {mid_write}, files lost: {lost}, "
          f"save time {save_time:.2f} s")
    assert lost == 0
    assert mid_write >= TRIALS // 4  # the kills really did land inside saves
    assert seen == {0, 1}
    assert load_project(target)["start"].size == N


AUTOSAVE_CHILD = textwrap.dedent("""
    import sys
    from PySide6.QtGui import QGuiApplication
    app = QGuiApplication(["x", "-platform", "offscreen"])
    from fdstudio import core
    from fdstudio.model import Document, SetShapeCommand
    from fdstudio.model.autosave import Autosaver

    doc = Document()
    saver = Autosaver(doc, sys.argv[1], interval_ms=20)
    count = [0]

    def edit():
        z = core.preset("star:7", 64 + count[0])
        doc.undo_stack.push(SetShapeCommand(doc, "start", z, f"edit {count[0]}"))
        count[0] += 1

    def on_written(path):
        print("written", count[0], flush=True)
        if count[0] < 5:
            edit()

    saver.written.connect(on_written)
    edit()
    saver.start()
    app.exec()
""")


def test_autosave_recovers_after_sigkill(tmp_path, document):
    from fdstudio import core
    from fdstudio.model.autosave import Autosaver

    path = tmp_path / "autosave.fdstudio"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    child = subprocess.Popen([sys.executable, "-c", AUTOSAVE_CHILD, str(path)],
                             stdout=subprocess.PIPE, text=True, cwd=ROOT, env=env)
    try:
        last = None
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            line = child.stdout.readline()
            if line.startswith("written"):
                last = int(line.split()[1])
                if last >= 5:
                    break
        assert last == 5
        child.send_signal(signal.SIGKILL)
        assert child.wait(timeout=30) == -signal.SIGKILL
    finally:
        if child.poll() is None:
            child.kill()
    # the next session finds the autosave and recovers the last edit
    saver = Autosaver(document, path)
    assert saver.exists()
    state = saver.recover()
    np.testing.assert_array_equal(state["start"], core.clean(core.preset("star:7", 64 + 4)))
    document.load_state(state)
    assert document.n("start") == 68


EXPORT = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "40",
          "-O", "size=256"]


@pytest.mark.slow
@pytest.mark.parametrize("name", ["a.gif", "f.png", "d.npz"])
def test_sigkill_during_export_never_leaves_half_a_file(tmp_path, name):
    """Exports killed at random moments: each output is absent or whole; what a kill
    leaves is named as a leftover, and the next export into the folder removes it."""
    from fdstudio.io import atomic
    from fdstudio.io.animation import gif_frame_count
    from fdstudio.io.points import read_frames

    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    cmd = [sys.executable, "-m", "fdstudio", *EXPORT, "-o", str(tmp_path / name)]
    if name.endswith(".npz"):
        cmd = [c for c in cmd if c not in ("-O", "size=256")] + ["-n", "20000"]
    t0 = time.perf_counter()
    assert subprocess.run(cmd, env=env, capture_output=True).returncode == 0
    full = time.perf_counter() - t0

    def whole(folder: Path) -> None:
        outs = sorted(p for p in folder.iterdir() if not p.name.startswith(".fdstudio-"))
        if name.endswith(".gif"):
            assert outs in ([], [folder / name])
            if outs:
                assert gif_frame_count(outs[0]) == 41
        elif name.endswith(".png"):
            assert len(outs) in (0, 41)  # a sequence is put in place all together
        else:
            assert outs in ([], [folder / name])
            if outs:
                assert read_frames(outs[0]).shape == (41, 20000)

    rng = np.random.default_rng(7)
    kills = left = 0
    for trial in range(8):
        folder = tmp_path / f"t{trial}"
        folder.mkdir()
        run = [c.replace(str(tmp_path / name), str(folder / name)) for c in cmd]
        proc = subprocess.Popen(run, env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        # inside the run even when the machine is busy (one timed run is a noisy yardstick)
        time.sleep(float(rng.uniform(0.2 * full, 0.7 * full)))
        proc.kill()
        proc.wait(timeout=30)
        kills += proc.returncode == -signal.SIGKILL
        whole(folder)
        leftovers = [p for p in folder.iterdir() if p.name.startswith(".fdstudio-")]
        assert all(p.name.startswith((f"{atomic.STAGE_PREFIX}{proc.pid}-",
                                      f"{atomic.TMP_PREFIX}{proc.pid}-")) for p in leftovers)
        left += bool(leftovers)
        atomic.sweep_leftovers(folder)  # what the next export there does first
        assert not any(p.name.startswith(".fdstudio-") for p in folder.iterdir())
        whole(folder)
    print(f"\nexport kill trials ({name}): 8, killed mid-run: {kills}, left a temporary: {left}")
    # Whether a random kill lands while the temporary exists depends on the machine's load
    # (start-up dominates on a busy one); the leftover-and-sweep path itself is exercised
    # deterministically by test_io_export_safety's test_sigkill_leftovers_are_swept_….
    assert kills >= 4
