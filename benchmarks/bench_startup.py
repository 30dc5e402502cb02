"""Start-up: FD Studio's window against a bare PySide6 window, in the same run.

Each sample is a fresh Python process, timed from its start (``Popen``) to the lines it
prints: the bare one makes a ``QApplication``, shows an empty 1024×700 ``QMainWindow``
and prints once it is exposed and has painted; FD Studio's runs :func:`fdstudio.launch.
launch_gui` as ``fdstudio`` does, with ``QApplication.exec`` replaced by "wait, print,
quit", and prints twice: when its window is first exposed and painted (the shell: title,
final size, the skeleton of the panes — the issue's target, ≤ 1.5× the bare window), and
when it is complete and interactive (panes, menus and toolbar built, the timeline's first
sequence computed, and painted again after that). The two kinds alternate so a busy
machine slows both alike; medians and their ratios to the bare window are reported. Both
run on the same platform: ``offscreen`` by default, or a private Xvfb server (``--xvfb``,
as the issue measured). Settings and the autosave live in a scratch HOME, so no
recovery dialog interferes; bytecode is cached (``PYTHONDONTWRITEBYTECODE`` is dropped,
so the warm-up runs write ``__pycache__``), as in an installed app.

    python benchmarks/bench_startup.py [--runs 9] [--xvfb]
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TITLE = "Start-up: time to the first painted window, and to the complete window"

_WAIT = """
import sys
from PySide6.QtCore import QEvent, QObject
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QWidget

class _Painted(QObject):
    # Counts the paint events of the watched window and its children. A wait prints its
    # line once a paint has ended: at the first other event after it (before e.g. a
    # timer the paint started runs) or when control is back in the wait, whichever is
    # first, so work scheduled by a paint is never counted in, nor the paint left out.
    window = None
    count = 0
    after = None  # waiting for a paint after this count
    line = ""
    def eventFilter(self, obj, ev):
        if (ev.type() == QEvent.Type.Paint and isinstance(obj, QWidget)
                and obj.window() is _Painted.window):
            _Painted.count += 1
        elif _Painted.after is not None and _Painted.count > _Painted.after:
            _report()
        return False

def _report():
    print(_Painted.line, flush=True)
    _Painted.after = None

def watch(window):
    _Painted.window = window
    app = QApplication.instance()
    app.installEventFilter(_Painted(app))

def wait_painted(window, line, after=0):
    app = QApplication.instance()
    _Painted.line, _Painted.after = line, after
    QTest.qWaitForWindowExposed(window, 20000)
    while _Painted.after is not None:
        app.processEvents()
        if _Painted.after is not None and _Painted.count > _Painted.after:
            _report()
"""

BARE = _WAIT + """
import sys
from PySide6.QtWidgets import QMainWindow
app = QApplication(sys.argv[:1])
w = QMainWindow()
w.resize(1024, 700)
watch(w)
w.show()
wait_painted(w, "shown")
"""

APP = _WAIT + """
import sys
from PySide6.QtWidgets import QMainWindow

_show = QMainWindow.show

def show(self):
    watch(self)
    _show(self)
    show.window = self

QMainWindow.show = show

def complete(window):
    if not getattr(window, "is_ready", lambda: True)():  # (a window built at once)
        return False
    store = window.timeline.store
    return store.frames() is not None and not store.busy()

def fake_exec(*_args):
    app = QApplication.instance()
    window = show.window
    wait_painted(window, "shown")
    while not complete(window):
        app.processEvents()
    seen = _Painted.count
    window.update()
    wait_painted(window, "complete", after=seen)
    return 0

QApplication.exec = fake_exec
from fdstudio.launch import launch_gui
sys.exit(launch_gui([]))
"""


def _sample(code: str, env: dict[str, str], lines: int = 1) -> list[float]:
    """Seconds from the process's start to each of its first ``lines`` output lines."""
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT)
    assert proc.stdout is not None
    times, seen = [], []
    for _ in range(lines):
        seen.append(proc.stdout.readline().strip())
        times.append(time.perf_counter() - t0)
    _out, err = proc.communicate(timeout=60)
    if seen != ["shown", "complete"][:lines]:
        raise RuntimeError(f"the window did not show: {seen} {err.strip()[-400:]}")
    return times


def measure(runs: int = 9, xvfb: bool = False) -> dict[str, float]:
    """Median seconds to the bare window, to FD Studio's first painted window and to its
    complete window, and the two ratios to the bare window."""
    home = tempfile.mkdtemp(prefix="fdstudio-bench-")
    env = dict(os.environ, HOME=home, XDG_CONFIG_HOME=f"{home}/.config",
               XDG_DATA_HOME=f"{home}/.local/share", XDG_CACHE_HOME=f"{home}/.cache",
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    # bytecode cached, as an installed app has it (the warm-up runs write it)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    server = None
    try:
        if xvfb:
            if shutil.which("Xvfb") is None:
                raise RuntimeError("--xvfb: Xvfb is not installed")
            display = f":{90 + os.getpid() % 9}"
            server = subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x1024x24"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(1.0)
            env.pop("QT_QPA_PLATFORM", None)
            env["DISPLAY"] = display
        else:
            env["QT_QPA_PLATFORM"] = "offscreen"
        _sample(BARE, env)  # warm the file cache for both
        _sample(APP, env, 2)
        bare, shown, complete = [], [], []
        for _ in range(runs):
            bare.extend(_sample(BARE, env))
            first, done = _sample(APP, env, 2)
            shown.append(first)
            complete.append(done)
    finally:
        if server is not None:
            server.terminate()
            server.wait()
        shutil.rmtree(home, ignore_errors=True)
    b, s, c = (statistics.median(x) for x in (bare, shown, complete))
    return {"bare_s": b, "fdstudio_s": s, "ratio": s / b, "complete_s": c,
            "complete_ratio": c / b, "runs": runs}


def run() -> list[dict[str, object]]:
    """Rows for benchmarks/run.py (offscreen, as ``make bench`` runs)."""
    r = measure(runs=7)
    return [{"platform": "offscreen", "runs": r["runs"],
             "bare PySide6 window (s)": round(r["bare_s"], 3),
             "FD Studio first paint (s)": round(r["fdstudio_s"], 3),
             "ratio": round(r["ratio"], 2),
             "FD Studio complete (s)": round(r["complete_s"], 3),
             "complete ratio": round(r["complete_ratio"], 2)}]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--xvfb", action="store_true", help="run both under a private Xvfb")
    args = parser.parse_args(argv)
    r = measure(args.runs, args.xvfb)
    where = "Xvfb" if args.xvfb else "offscreen"
    print(f"{where}, median of {args.runs}: bare window {r['bare_s']:.3f} s; FD Studio "
          f"first painted window {r['fdstudio_s']:.3f} s (ratio {r['ratio']:.2f}, target "
          f"≤ 1.5); complete and interactive {r['complete_s']:.3f} s (ratio "
          f"{r['complete_ratio']:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
