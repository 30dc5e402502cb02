"""The engine without Qt (issue 22 §6): core, readers, vector and data writers, the CLI's
info/export/render/pair to those formats and the notebook helpers work where PySide6 and
pyqtgraph are not installed; the raster outputs and ``glyph:`` refuse with one line.

How Qt is taken away: every subprocess here starts with a ``sitecustomize`` (on
``PYTHONPATH``, run by ``site`` before anything else) that puts a finder first on
``sys.meta_path``; it raises ``ModuleNotFoundError`` — what a missing package raises —
for ``PySide6``, ``shiboken6`` and ``pyqtgraph`` and all their submodules, and records
each attempt. So ``python -m fdstudio …`` runs exactly as typed, ``__main__`` included,
in an interpreter that cannot load Qt. Each result is compared with the same work done
in this process, where Qt is installed: the bytes, frames and text must be the same.

The finder blocks every way an import can happen — ``import``,
``importlib.import_module``, ``__import__`` — and the first test shows that it does. The
real thing, a venv made by README's two commands for the engine alone (no PySide6, no
pyqtgraph installed at all), is ``tests/test_wheel.py``'s
``test_the_engine_alone_installs_and_works_without_qt`` (slow: it builds the wheel).
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import fdstudio
from fdstudio import core

ROOT = Path(fdstudio.__file__).resolve().parents[1]
EXAMPLES = ROOT / "resources" / "examples"
QT = ("PySide6", "shiboken6", "pyqtgraph")
INSTALL = "pip install PySide6-Essentials"

BLOCKER = textwrap.dedent(f"""
    # written by tests/test_headless.py: this interpreter cannot import Qt
    import sys

    BLOCKED = {QT!r}
    attempts = []


    class _NoQt:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in BLOCKED:
                attempts.append(name)
                raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
            return None


    sys.meta_path.insert(0, _NoQt())
""")


@pytest.fixture(scope="module")
def no_qt_env(tmp_path_factory):
    """The environment of a subprocess that cannot import Qt (and imports this fdstudio)."""
    boot = tmp_path_factory.mktemp("no-qt")
    (boot / "sitecustomize.py").write_text(BLOCKER, encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "QT_QPA_PLATFORM")}
    env["PYTHONPATH"] = os.pathsep.join([str(boot), str(ROOT)])
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


def headless(env, args, cwd=None, code=None):
    """Run ``python -c CODE`` or ``python -m fdstudio ARGS`` without Qt."""
    cmd = [sys.executable, "-c", code] if code is not None else [
        sys.executable, "-m", "fdstudio", *map(str, args)]
    return subprocess.run(cmd, env=env, cwd=cwd or ROOT, capture_output=True, text=True,
                          timeout=240)


def probe(env, body: str) -> dict:
    """Run ``body`` without Qt; it sets ``out`` (a dict), printed back as JSON with the Qt
    imports that were attempted."""
    code = "import json, sitecustomize\nout = {}\n" + textwrap.dedent(body) + (
        "\nprint(json.dumps({'out': out, 'attempts': sitecustomize.attempts}))\n")
    proc = headless(env, (), code=code)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def digest(a) -> str:
    a = np.ascontiguousarray(a)
    return f"{a.dtype}{a.shape}:" + hashlib.sha256(a.tobytes()).hexdigest()


def test_the_blocker_takes_qt_away(no_qt_env):
    report = probe(no_qt_env, """
        import importlib
        for name in ("PySide6", "PySide6.QtGui", "shiboken6", "pyqtgraph"):
            try:
                importlib.import_module(name)
            except ModuleNotFoundError as exc:
                out[name] = exc.name
            else:
                out[name] = "imported"
        try:
            __import__("PySide6.QtCore")
        except ImportError:
            out["__import__"] = "refused"
    """)
    assert report["out"] == {"PySide6": "PySide6", "PySide6.QtGui": "PySide6",
                             "shiboken6": "shiboken6", "pyqtgraph": "pyqtgraph",
                             "__import__": "refused"}
    # and Qt is really installed here, so the comparisons below are with Qt
    import PySide6.QtGui  # noqa: F401


ENGINE_MODULES = [
    "fdstudio.core", "fdstudio.io", "fdstudio.io.points", "fdstudio.io.vertex_data",
    "fdstudio.io.svg", "fdstudio.io.raster", "fdstudio.io.glyph", "fdstudio.io.importers",
    "fdstudio.io.shapes", "fdstudio.io.project", "fdstudio.io.project.version2",
    "fdstudio.io.formats", "fdstudio.io.export", "fdstudio.io.frame_style",
    "fdstudio.io.image_sequence", "fdstudio.io.anim_svg", "fdstudio.io.lottie",
    "fdstudio.io.sprites", "fdstudio.io.sheet_render", "fdstudio.io.animation",
    "fdstudio.notebook", "fdstudio.cli", "fdstudio.__main__",
]


def test_the_engine_imports_without_trying_qt(no_qt_env):
    report = probe(no_qt_env, f"""
        import importlib, sys
        for name in {ENGINE_MODULES!r}:
            importlib.import_module(name)
        out["loaded"] = sorted(m for m in sys.modules if m.split(".")[0] in {QT!r})
        out["from"] = sys.modules["fdstudio"].__file__
    """)
    assert report["out"]["loaded"] == []
    assert report["attempts"] == []  # not even tried and caught
    assert Path(report["out"]["from"]).resolve() == ROOT / "fdstudio" / "__init__.py"


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """One file of every input format the engine reads, made with Qt present."""
    from PIL import Image, ImageDraw

    from fdstudio.io.points import write_frames_npz

    d = tmp_path_factory.mktemp("inputs")
    z = core.preset("star:5", 40)
    np.savetxt(d / "points.csv", np.column_stack([z.real, z.imag]), delimiter=",",
               header="x,y", comments="")
    (d / "points.json").write_text(json.dumps([[p.real, p.imag] for p in z]))
    np.save(d / "points.npy", z)
    write_frames_npz(d / "frames.npz", np.stack([z, 2 * z]))
    (d / "shape.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">'
        '<path d="M10 10 C 40 0, 60 0, 90 10 L 80 90 Q 50 60 20 90 Z"/>'
        '<circle cx="50" cy="40" r="12"/></svg>')
    img = Image.new("L", (120, 90), 255)
    ImageDraw.Draw(img).ellipse((20, 15, 100, 75), fill=0)
    img.save(d / "shape.png")
    return d


READ = """
    import hashlib
    import numpy as np
    from fdstudio.io import load_shape
    from fdstudio.io.project import load_project, read_animation, save_project
    from fdstudio.io.shapes import load_compound

    def digest(a):
        a = np.ascontiguousarray(a)
        return f"{a.dtype}{a.shape}:" + hashlib.sha256(a.tobytes()).hexdigest()

    def read_all(folder, examples):
        got = {}
        for name in ("points.csv", "points.json", "points.npy", "frames.npz", "frames.npz#1",
                     "shape.svg", "shape.svg#1", "shape.png"):
            got[name] = digest(load_shape(f"{folder}/{name}", 64))
        shape = load_compound(f"{folder}/shape.svg")
        got["compound shape.svg"] = [[digest(c) for c in shape.contours], list(shape.holes)]
        for name in ("fig3-casting", "compound-B-to-8"):  # project versions 1 and 2
            anim = read_animation(f"{examples}/{name}.fdstudio")
            got[name] = [digest(a) for a in anim.frames()[:3]]
            state = load_project(f"{examples}/{name}.fdstudio")
            save_project(f"{folder}/{name}.saved.fdstudio", state)
        return got
"""


def test_every_reader_works_without_qt_and_reads_the_same(no_qt_env, inputs, tmp_path):
    ns: dict = {}
    exec(textwrap.dedent(READ), ns)
    mine = tmp_path / "qt"
    mine.mkdir()
    for f in inputs.iterdir():
        (mine / f.name).write_bytes(f.read_bytes())
    with_qt = ns["read_all"](mine, EXAMPLES)
    report = probe(no_qt_env, textwrap.dedent(READ) + f"\nout.update(read_all("
                              f"{str(inputs)!r}, {str(EXAMPLES)!r}))\n")
    assert report["out"] == with_qt
    assert report["attempts"] == []
    for name in ("fig3-casting", "compound-B-to-8"):  # saved without Qt: the same bytes
        saved = f"{name}.saved.fdstudio"
        assert (inputs / saved).read_bytes() == (mine / saved).read_bytes()


EXPORT = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "6",
          "-n", "48"]
WRITES = {
    "npz": [*EXPORT, "-o", "x.npz"],
    "csv": [*EXPORT, "-o", "x.csv"],
    "json": [*EXPORT, "-o", "x.json"],
    "svg": [*EXPORT, "-o", "x.svg", "-O", "fill=steel blue"],
    "anim.svg": [*EXPORT, "-o", "x.anim.svg", "-O", "background=none"],
    "lottie.json": [*EXPORT, "-o", "x.lottie.json"],
    "sheet.svg": [*EXPORT, "-o", "x.sheet.svg", "-O", "columns=3"],
    "from files": ["export", "--start", "{inputs}/shape.svg", "--end", "{inputs}/shape.png",
                   "--mode", "linear", "--frames", "4", "-o", "x.csv"],
    "compound": ["render", EXAMPLES / "compound-ring-to-disc.fdstudio", "-o", "x.anim.svg"],
    "render v1": ["render", "example:fig3-casting", "-o", "x.npz"],
    "render v2": ["render", "example:compound-B-to-8", "-o", "x.lottie.json"],
    "render file": ["render", EXAMPLES / "fig2-hfs.fdstudio", "-o", "x.json"],
    "pair": ["pair", "--start", "star:5", "--end", "heart", "-o", "x.pair.npz"],
    "info shape": ["info", "heart"],
    "info project": ["info", EXAMPLES / "compound-B-to-8.fdstudio"],
}


@pytest.mark.parametrize("case", list(WRITES))
def test_the_cli_writes_the_same_files_without_qt(no_qt_env, inputs, case, tmp_path,
                                                  monkeypatch, capsys):
    from fdstudio.cli import run_cli

    args = [str(a).replace("{inputs}", str(inputs)) for a in WRITES[case]]
    bare, qt = tmp_path / "bare", tmp_path / "qt"
    bare.mkdir()
    qt.mkdir()
    proc = headless(no_qt_env, args, cwd=bare)
    assert proc.returncode == 0, proc.stderr
    monkeypatch.chdir(qt)
    assert run_cli(args) == 0
    out, err = capsys.readouterr()
    assert proc.stdout == out and proc.stderr == err == ""
    files = sorted(p.name for p in bare.iterdir())
    assert files == sorted(p.name for p in qt.iterdir())
    assert files or case.startswith("info")
    for name in files:
        assert (bare / name).read_bytes() == (qt / name).read_bytes(), name


REFUSED = {
    "png": ([*EXPORT, "-o", "x.png"], "export to .png needs PySide6 to draw the frames"),
    "gif": ([*EXPORT, "-o", "x.gif"], "export to .gif needs PySide6 to draw the frames"),
    "mp4": ([*EXPORT, "-o", "x.mp4"], "export to .mp4 needs PySide6 to draw the frames"),
    "pdf": ([*EXPORT, "-o", "x.pdf"], "export to .pdf needs PySide6 to draw the frames"),
    "sheet.png": ([*EXPORT, "-o", "x.sheet.png"],
                  "export to .sheet.png needs PySide6 to draw the frames"),
    "sprites": ([*EXPORT, "-o", "x.sprites.png"],
                "export to .sprites.png needs PySide6 to draw the frames"),
    "render png": (["render", "example:fig3-casting", "-o", "x.png"],
                   "export to .png needs PySide6 to draw the frames"),
    "glyph info": (["info", "glyph:A"], "glyph:A needs PySide6 to read fonts"),
    "glyph export": (["export", "--start", "glyph:A", "--end", "heart", "--mode", "hfs",
                      "--frames", "4", "-o", "x.npz"], "glyph:A needs PySide6 to read fonts"),
}


@pytest.mark.parametrize("case", list(REFUSED))
def test_what_needs_qt_refuses_with_one_line(no_qt_env, case, tmp_path):
    args, needs = REFUSED[case]
    proc = headless(no_qt_env, args, cwd=tmp_path)
    assert proc.returncode == 2
    assert proc.stdout == ""
    assert proc.stderr == (f"fdstudio: error: {needs}; it is not installed here "
                           f"({INSTALL})\n")
    assert list(tmp_path.iterdir()) == []  # refused before any work: no file, no temporary


def test_the_notebook_helpers_work_without_qt(no_qt_env):
    body = """
        from fdstudio import core, notebook
        a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
        frames = core.interpolate(a, b, 9, "hfs")
        out["show"] = notebook.show(frames, fill="steelblue")._repr_svg_()
        out["shape"] = notebook.show(a)._repr_html_()
        out["spectrum"] = notebook.spectrum(core.descriptors(a))._repr_svg_()
    """
    report = probe(no_qt_env, body)
    ns: dict = {"out": {}}
    exec(textwrap.dedent(body), ns)
    assert report["out"] == ns["out"]
    assert report["attempts"] == []
    assert "<animate" in report["out"]["show"]


def test_the_window_refuses_with_one_line_without_qt(no_qt_env, tmp_path):
    env = dict(no_qt_env, QT_QPA_PLATFORM="offscreen")  # a display: only Qt is missing
    for args in ([], [EXAMPLES / "fig1a.fdstudio"]):
        proc = headless(env, args, cwd=tmp_path)
        assert proc.returncode == 2 and proc.stdout == ""
        assert proc.stderr == (
            "fdstudio: error: the window needs PySide6 and pyqtgraph; PySide6 is not "
            "installed here (pip install PySide6-Essentials pyqtgraph); the headless "
            "commands work without them (fdstudio export --help)\n")


def engine_requirements() -> list[str]:
    """pyproject's dependencies less the two of the window (Qt)."""
    import tomllib

    meta = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    deps = meta["project"]["dependencies"]
    assert any(d.startswith("PySide6-Essentials") for d in deps)  # the app is the default
    assert any(d.startswith("pyqtgraph") for d in deps)
    return [d for d in deps if not d.startswith(("PySide6", "pyqtgraph"))]


def test_the_readme_installs_the_engine_with_pyprojects_ranges():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    engine = engine_requirements()
    assert len(engine) == 8
    assert "\npip install --no-deps fdstudio\n" in readme
    assert "\npip install " + " ".join(f'"{d}"' for d in engine) + "\n" in readme


def test_qt_missing_names_what_to_do(monkeypatch):
    import builtins

    from fdstudio.io.qt_offscreen import qt_missing

    assert qt_missing("export to .png", "to draw the frames") is None  # Qt is here
    monkeypatch.setitem(sys.modules, "PySide6.QtGui", None)  # as if not installed
    assert qt_missing("export to .png", "to draw the frames") == (
        "export to .png needs PySide6 to draw the frames; it is not installed here "
        f"({INSTALL})")
    real_import = builtins.__import__

    def broken(name, *args, **kwargs):  # installed, but a system library is missing
        if name.startswith("PySide6"):
            raise ImportError("libEGL.so.1: cannot open shared object file: No such file")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", broken)
    assert qt_missing("glyph:A", "to read fonts") == (
        "glyph:A needs PySide6 to read fonts; it does not load here (libEGL.so.1: cannot "
        "open shared object file: No such file)")
