"""Start-up: FD Studio's window against a bare PySide6 window, in the same run.

Each sample is a fresh Python process, timed from its start (``Popen``) to the line it
prints once its window is exposed and has painted: the bare one makes a ``QApplication``
and shows an empty 1024×700 ``QMainWindow``; FD Studio's runs :func:`fdstudio.launch.
launch_gui` as ``fdstudio`` does, with ``QApplication.exec`` replaced by "wait for the
window, paint, print, quit". The two kinds alternate so a busy machine slows both alike;
the medians and their ratio are reported. Both run on the same platform: ``offscreen`` by
default, or a private Xvfb server (``--xvfb``, as the issue measured). Settings and the
autosave live in a scratch HOME, so no recovery dialog interferes.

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
TITLE = "Start-up: time to the first painted window"

_WAIT = """
from PySide6.QtCore import QEvent, QObject
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication

class _Painted(QObject):
    seen = False
    def eventFilter(self, obj, ev):
        if ev.type() == QEvent.Type.Paint:
            _Painted.seen = True
        return False

def wait_and_quit(window):
    app = QApplication.instance()
    QTest.qWaitForWindowExposed(window, 20000)
    while not _Painted.seen:
        app.processEvents()
    print("shown", flush=True)
    return 0
"""

BARE = _WAIT + """
import sys
from PySide6.QtWidgets import QMainWindow
app = QApplication(sys.argv[:1])
w = QMainWindow()
w.resize(1024, 700)
f = _Painted()
w.installEventFilter(f)
w.show()
sys.exit(wait_and_quit(w))
"""

APP = _WAIT + """
import sys
from PySide6.QtWidgets import QMainWindow

_filter = _Painted()
_show = QMainWindow.show

def show(self):
    self.installEventFilter(_filter)
    _show(self)
    show.window = self

QMainWindow.show = show

def fake_exec(*_args):
    return wait_and_quit(show.window)

QApplication.exec = fake_exec
from fdstudio.launch import launch_gui
sys.exit(launch_gui([]))
"""


def _sample(code: str, env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    elapsed = time.perf_counter() - t0
    _out, err = proc.communicate(timeout=60)
    if line.strip() != "shown":
        raise RuntimeError(f"the window did not show: {err.strip()[-400:]}")
    return elapsed


def measure(runs: int = 9, xvfb: bool = False) -> dict[str, float]:
    """Median seconds to the first painted window, bare and FD Studio, and their ratio."""
    home = tempfile.mkdtemp(prefix="fdstudio-bench-")
    env = dict(os.environ, HOME=home, XDG_CONFIG_HOME=f"{home}/.config",
               XDG_DATA_HOME=f"{home}/.local/share", XDG_CACHE_HOME=f"{home}/.cache",
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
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
        _sample(APP, env)
        bare, app = [], []
        for _ in range(runs):
            bare.append(_sample(BARE, env))
            app.append(_sample(APP, env))
    finally:
        if server is not None:
            server.terminate()
            server.wait()
        shutil.rmtree(home, ignore_errors=True)
    b, a = statistics.median(bare), statistics.median(app)
    return {"bare_s": b, "fdstudio_s": a, "ratio": a / b, "runs": runs}


def run() -> list[dict[str, object]]:
    """Rows for benchmarks/run.py (offscreen, as ``make bench`` runs)."""
    r = measure(runs=7)
    return [{"platform": "offscreen", "runs": r["runs"], "bare PySide6 window (s)":
             round(r["bare_s"], 3), "FD Studio window (s)": round(r["fdstudio_s"], 3),
             "ratio": round(r["ratio"], 2)}]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--xvfb", action="store_true", help="run both under a private Xvfb")
    args = parser.parse_args(argv)
    r = measure(args.runs, args.xvfb)
    where = "Xvfb" if args.xvfb else "offscreen"
    print(f"{where}, median of {args.runs}: bare {r['bare_s']:.3f} s, FD Studio "
          f"{r['fdstudio_s']:.3f} s, ratio {r['ratio']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
