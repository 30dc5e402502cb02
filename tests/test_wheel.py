"""The wheel is the whole app: build it, install it into a fresh venv, use it elsewhere.

Slow — measured 37-97 s here with a warm pip cache, depending on the machine's load (the
build fetches setuptools, the install PySide6, numpy, scipy …; a plain fresh venv, no
system site-packages: the install itself took 19 s) — so marked ``slow``; it runs in
``make test``.
Skipped with the reason when the build or the install cannot reach a package index.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import fdstudio

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.slow

#: What the build needs of the checkout (a copy, so the checkout gets no build/ folder).
SOURCES = ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md", "LICENSE", "fdstudio",
           "resources", "docs", "packaging")
APP_ID = "io.github.fdstudio.FDStudio"

GUI_CHECK = r"""
import sys
from pathlib import Path
from PySide6.QtCore import QStandardPaths
from PySide6.QtWidgets import QApplication

QStandardPaths.setTestModeEnabled(True)
app = QApplication(["fdstudio"])
import fdstudio
from fdstudio import resources
from fdstudio.ui.main_window import MainWindow

package = Path(fdstudio.__file__).resolve().parent
assert "site-packages" in package.parts, package
assert resources.guide_path().is_relative_to(package / "_data"), resources.guide_path()
w = MainWindow()
w.show()
app.processEvents()
menus = {a.text().replace("&", ""): a.menu() for a in w.menuBar().actions() if a.menu()}
guide = [a for a in menus["Help"].actions() if a.text().replace("&", "") == "Guide"]
guide[0].trigger()
app.processEvents()
text = w._guide.browser.toPlainText()
assert "not found" not in text and "Fourier" in text and len(text) > 5000, text[:200]
# the guide's screenshots load from the installed package data
import re
from PySide6.QtCore import QUrl
from PySide6.QtGui import QTextDocument
names = sorted(set(re.findall(r"screenshots/[\w.-]+\.png", resources.guide_path().read_text())))
assert names, "the guide shows no screenshots"
kind = int(QTextDocument.ResourceType.ImageResource.value)
for name in names:
    data = w._guide.browser.loadResource(kind, QUrl(name))
    assert data is not None and data.size() > 1000, name
examples = [a for a in w.examples_menu.actions() if a.isEnabled() and a.toolTip()]
assert len(examples) >= 10, [a.text() for a in w.examples_menu.actions()]
fig3 = [a for a in examples if Path(a.toolTip()).stem == "fig3-casting"][0]
assert Path(fig3.toolTip()).is_relative_to(package / "_data"), fig3.toolTip()
fig3.trigger()
app.processEvents()
assert "fig3-casting" in w.windowTitle(), w.windowTitle()
w.document.undo_stack.clear()
w.close()
print("GUI OK", len(examples), "examples", len(names), "screenshots")
"""


def lock_pins() -> str:
    """requirements/dev.lock as plain pins (``name==version ; marker``), no hashes."""
    text = (ROOT / "requirements" / "dev.lock").read_text(encoding="utf-8")
    return "".join(line.rstrip(" \\") + "\n" for line in text.splitlines()
                   if line and not line.startswith((" ", "#")))


def _run(cmd, cwd, env, timeout=600) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(venv bin folder, a scratch folder outside the checkout, the environment)."""
    top = tmp_path_factory.mktemp("wheel")
    src = top / "src"
    src.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "_data", "*.egg-info")
    for name in SOURCES:
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=ignore)
        else:
            shutil.copy2(path, src / name)
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME")}
    env.update(HOME=str(top / "home"), QT_QPA_PLATFORM="offscreen",
               XDG_RUNTIME_DIR=str(top), PIP_DISABLE_PIP_VERSION_CHECK="1")
    if "PIP_CACHE_DIR" not in env and (Path.home() / ".cache" / "pip").is_dir():
        env["PIP_CACHE_DIR"] = str(Path.home() / ".cache" / "pip")  # reuse downloads
    (top / "home").mkdir()
    dist = top / "dist"
    # built by the locked setuptools of this environment (no isolated, freshly fetched one)
    build = _run([sys.executable, "-m", "pip", "wheel", "-v", "--no-deps",
                  "--no-build-isolation", "-w", str(dist), str(src)], top, env)
    if build.returncode != 0:
        if "No matching distribution" in build.stdout + build.stderr:
            pytest.skip("the build backend (setuptools>=77) cannot be fetched from an index")
        pytest.fail(f"the wheel did not build:\n{build.stdout[-3000:]}\n{build.stderr[-3000:]}")
    log = build.stdout + build.stderr
    assert "Deprecat" not in log and "deprecated" not in log.lower(), [
        line for line in log.splitlines() if "eprecat" in line]
    (wheel,) = dist.glob("fdstudio-*.whl")
    venv = top / "venv"
    made = _run([sys.executable, "-m", "venv", str(venv)], top, env)
    assert made.returncode == 0, made.stderr
    bin_dir = venv / ("Scripts" if os.name == "nt" else "bin")
    # the wheel's own ranges resolved, at the lock's versions (its pins as constraints)
    pins = top / "pins.txt"
    pins.write_text(lock_pins(), encoding="utf-8")
    inst = _run([str(bin_dir / "python"), "-m", "pip", "install", "-q", "-c", str(pins),
                 str(wheel)], top, env, timeout=1200)
    if inst.returncode != 0:
        if "No matching distribution" in inst.stderr or "Could not find" in inst.stderr:
            pytest.skip(f"the dependencies cannot be installed: {inst.stderr[-300:]}")
        pytest.fail(f"pip install of the wheel failed:\n{inst.stderr[-3000:]}")
    work = top / "elsewhere"
    work.mkdir()
    return wheel, bin_dir, work, env


def test_wheel_carries_the_data(installed):
    wheel = installed[0]
    names = set(zipfile.ZipFile(wheel).namelist())
    for name in ("fdstudio/_data/docs/guide.md",
                 "fdstudio/_data/docs/screenshots/window.png",
                 "fdstudio/_data/resources/examples/fig3-casting.fdstudio",
                 "fdstudio/_data/resources/examples/sources/cat.png",
                 "fdstudio/_data/resources/icons/fdstudio-256.png",
                 "fdstudio/_data/docs/math.md",
                 "fdstudio/_data/resources/icons/fdstudio.svg",
                 f"fdstudio/_data/packaging/{APP_ID}.desktop",
                 f"fdstudio/_data/packaging/{APP_ID}.metainfo.xml",
                 f"fdstudio/_data/packaging/{APP_ID}.mime.xml",
                 "fdstudio/py.typed"):
        assert name in names, name
    for shot in (ROOT / "docs" / "screenshots").glob("*.png"):
        assert f"fdstudio/_data/docs/screenshots/{shot.name}" in names
    assert not [n for n in names if n.startswith("fdstudio/_data/packaging/")
                and not n.endswith((".desktop", ".xml"))]  # no spec, no scripts
    entry_points = zipfile.ZipFile(wheel).read(
        f"fdstudio-{fdstudio.__version__}.dist-info/entry_points.txt").decode()
    assert "[gui_scripts]\nfdstudio-gui = fdstudio.launch:main" in entry_points
    assert "[console_scripts]\nfdstudio = fdstudio.__main__:main" in entry_points
    metadata = zipfile.ZipFile(wheel).read(
        f"fdstudio-{fdstudio.__version__}.dist-info/METADATA").decode()
    assert "License-Expression: MIT" in metadata
    assert "License-File: LICENSE" in metadata
    licence = zipfile.ZipFile(wheel).read(
        f"fdstudio-{fdstudio.__version__}.dist-info/licenses/LICENSE").decode()
    assert licence == (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert licence.startswith("MIT License")
    urls = dict(line.split(": ", 1)[1].split(", ", 1) for line in metadata.splitlines()
                if line.startswith("Project-URL: "))
    assert {"Homepage", "Documentation", "Mathematics", "Source", "Issues"} <= set(urls)
    assert urls["Mathematics"].endswith("/docs/math.md")


def test_installed_cli_from_another_folder(installed):
    _, bin_dir, work, env = installed
    assert (bin_dir / "fdstudio-gui").exists()
    version = _run([str(bin_dir / "fdstudio"), "--version"], work, env)
    assert version.returncode == 0 and fdstudio.__version__ in version.stdout + version.stderr
    exp = _run([str(bin_dir / "fdstudio"), "export", "--start", "star:5", "--end", "heart",
                "--mode", "hfs", "--frames", "5", "-o", "x.gif"], work, env)
    assert exp.returncode == 0, exp.stderr
    check = _run([str(bin_dir / "python"), "-c",
                  "from PIL import Image; im = Image.open('x.gif'); print(im.n_frames)"],
                 work, env)
    assert check.stdout.strip() == "6", check.stderr
    # the render subcommand (issue 13), once it exists; asked through Python, since an
    # unknown first word would start the window instead
    has_render = _run([str(bin_dir / "python"), "-c",
                       "import sys; from fdstudio.cli import SUBCOMMANDS; "
                       "sys.exit('render' not in SUBCOMMANDS)"], work, env)
    if has_render.returncode == 0:
        ren = _run([str(bin_dir / "fdstudio"), "render", "example:fig3-casting", "-o",
                    "fig3.gif"], work, env)
        assert ren.returncode == 0, ren.stderr
        assert (work / "fig3.gif").stat().st_size > 1000


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="freedesktop only")
def test_installed_desktop_integration(installed, tmp_path):
    """`fdstudio install-desktop` of the wheel: its own data files, Exec= its fdstudio-gui."""
    _, bin_dir, work, env = installed
    share = tmp_path / "share"
    env = dict(env, XDG_DATA_HOME=str(share))
    inst = _run([str(bin_dir / "fdstudio"), "install-desktop"], work, env)
    assert inst.returncode == 0, inst.stderr
    gui = bin_dir / "fdstudio-gui"
    assert f"(Exec={gui})" in inst.stdout
    entry = (share / "applications" / f"{APP_ID}.desktop").read_text(encoding="utf-8")
    assert f"\nExec={gui} %f\n" in entry and f"\nTryExec={gui}\n" in entry
    ours = [share / "mime" / "packages" / f"{APP_ID}.xml",
            share / "metainfo" / f"{APP_ID}.metainfo.xml",
            share / "icons" / "hicolor" / "scalable" / "apps" / f"{APP_ID}.svg",
            share / "icons" / "hicolor" / "512x512" / "apps" / f"{APP_ID}.png"]
    assert ours[0].read_bytes() == (ROOT / "packaging" / f"{APP_ID}.mime.xml").read_bytes()
    assert ours[3].read_bytes() == (ROOT / "resources" / "icons" / "fdstudio-512.png"
                                    ).read_bytes()
    assert all(p.is_file() for p in ours)
    gone = _run([str(bin_dir / "fdstudio"), "uninstall-desktop"], work, env)
    assert gone.returncode == 0, gone.stderr
    assert not any(p.exists() for p in [share / "applications" / f"{APP_ID}.desktop", *ours])


def test_installed_window_guide_and_examples(installed):
    _, bin_dir, work, env = installed
    gui = _run([str(bin_dir / "python"), "-c", GUI_CHECK], work, env, timeout=300)
    assert gui.returncode == 0, gui.stdout + gui.stderr
    assert "GUI OK" in gui.stdout


ENGINE_CHECK = r"""
import importlib.util, json, sys
from pathlib import Path
import fdstudio
from fdstudio import core, notebook
a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
svg = notebook.show(core.interpolate(a, b, 9, "hfs"))._repr_svg_()
print(json.dumps({
    "site": "site-packages" in Path(fdstudio.__file__).resolve().parts,
    "qt": [m for m in ("PySide6", "shiboken6", "pyqtgraph") if importlib.util.find_spec(m)],
    "notebook": "<animate" in svg,
}))
"""


def test_the_engine_alone_installs_and_works_without_qt(installed, tmp_path):
    """README's two commands for the engine alone, in a fresh venv: no PySide6, no
    pyqtgraph; the vector and data outputs work, the raster ones refuse in one line."""
    import tomllib

    deps = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["project"]["dependencies"]
    engine = [d for d in deps if not d.startswith(("PySide6", "pyqtgraph"))]  # README's eight
    assert len(engine) == 8
    wheel, _, work, env = installed
    venv = tmp_path / "engine"
    assert _run([sys.executable, "-m", "venv", str(venv)], tmp_path, env).returncode == 0
    bin_dir = venv / ("Scripts" if os.name == "nt" else "bin")
    pins = tmp_path / "pins.txt"
    pins.write_text(lock_pins(), encoding="utf-8")
    pip = [str(bin_dir / "python"), "-m", "pip", "install", "-q"]
    alone = _run([*pip, "--no-deps", str(wheel)], tmp_path, env)
    assert alone.returncode == 0, alone.stderr
    deps = _run([*pip, "-c", str(pins), *engine], tmp_path, env, timeout=1200)
    if deps.returncode != 0 and ("No matching distribution" in deps.stderr
                                 or "Could not find" in deps.stderr):
        pytest.skip(f"the engine's dependencies cannot be installed: {deps.stderr[-300:]}")
    assert deps.returncode == 0, deps.stderr
    check = _run([str(bin_dir / "python"), "-c", ENGINE_CHECK], work, env)
    assert check.returncode == 0, check.stderr
    assert json.loads(check.stdout) == {"site": True, "qt": [], "notebook": True}
    fd = str(bin_dir / "fdstudio")
    export = [fd, "export", "--start", "star:5", "--end", "heart", "--mode", "hfs",
              "--frames", "5"]
    for out in ("x.npz", "x.csv", "x.json", "x.svg", "x.anim.svg", "x.lottie.json"):
        done = _run([*export, "-o", out], work, env)
        assert done.returncode == 0, done.stderr
    assert len(list(work.glob("x_*.svg"))) == 6
    ren = _run([fd, "render", "example:fig3-casting", "-o", "fig3.npz"], work, env)
    assert ren.returncode == 0 and (work / "fig3.npz").is_file(), ren.stderr
    png = _run([*export, "-o", "y.png"], work, env)
    assert (png.returncode, png.stdout) == (2, "")
    assert png.stderr == ("fdstudio: error: export to .png needs PySide6 to draw the "
                          "frames; it is not installed here (pip install PySide6-Essentials)\n")
    assert not list(work.glob("y*"))
