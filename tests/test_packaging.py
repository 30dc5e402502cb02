"""Packaging files without running PyInstaller: the .desktop entry, the AppStream
metainfo, the icons, and the resource helpers the window and the bundle use."""

from __future__ import annotations

import configparser
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import fdstudio
from fdstudio import resources

ROOT = Path(__file__).resolve().parent.parent
PKG = ROOT / "packaging"
APP_ID = "io.github.fdstudio.FDStudio"
DESKTOP = PKG / f"{APP_ID}.desktop"
METAINFO = PKG / f"{APP_ID}.metainfo.xml"
ICONS = ROOT / "resources" / "icons"


def _desktop_entry() -> dict[str, str]:
    cp = configparser.ConfigParser(interpolation=None, strict=True)
    cp.optionxform = str  # keys are case-sensitive
    cp.read(DESKTOP, encoding="utf-8")
    return dict(cp["Desktop Entry"])


def test_desktop_entry_keys():
    entry = _desktop_entry()
    assert entry["Type"] == "Application"
    assert entry["Name"] == "FD Studio"
    assert entry["Exec"].split()[0] == "fdstudio"
    assert entry["Icon"] == APP_ID == resources.APP_ID
    cats = entry["Categories"]
    assert cats.endswith(";")
    assert {"Graphics", "Education"} <= set(filter(None, cats.split(";")))
    assert entry["Terminal"] == "false"
    assert entry["MimeType"].rstrip(";") == "application/x-fdstudio-project"


@pytest.mark.skipif(shutil.which("desktop-file-validate") is None,
                    reason="desktop-file-validate (desktop-file-utils) is not installed")
def test_desktop_entry_validates():
    proc = subprocess.run(["desktop-file-validate", str(DESKTOP)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "error" not in proc.stdout


def test_metainfo_has_what_appstream_needs():
    root = ET.parse(METAINFO).getroot()
    assert root.tag == "component" and root.get("type") == "desktop-application"
    assert root.findtext("id") == APP_ID
    assert root.findtext("name") == "FD Studio"
    assert len(root.findtext("summary", "")) > 10
    desc = root.find("description")
    assert desc is not None and len(desc.findall("p")) >= 1
    launch = root.find("launchable")
    assert launch is not None and launch.get("type") == "desktop-id"
    assert launch.text == DESKTOP.name
    assert root.findtext("metadata_license") == "CC0-1.0"
    assert root.findtext("project_license") == "MIT"
    assert root.findtext("provides/binary") == "fdstudio"


def test_metainfo_release_is_the_package_version():
    root = ET.parse(METAINFO).getroot()
    versions = [r.get("version") for r in root.iterfind("releases/release")]
    assert versions and versions[0] == fdstudio.__version__


@pytest.mark.skipif(shutil.which("appstreamcli") is None,
                    reason="appstreamcli (Debian package appstream) is not installed")
def test_metainfo_validates():
    proc = subprocess.run(["appstreamcli", "validate", "--no-net", str(METAINFO)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_mime_type_file_parses():
    root = ET.parse(PKG / f"{APP_ID}.mime.xml").getroot()
    ns = {"m": "http://www.freedesktop.org/standards/shared-mime-info"}
    mt = root.find("m:mime-type", ns)
    assert mt is not None and mt.get("type") == "application/x-fdstudio-project"
    assert mt.find("m:glob", ns).get("pattern") == "*.fdstudio"


@pytest.mark.parametrize("size", resources.ICON_SIZES)
def test_icon_png_exists_with_its_size(size):
    from PIL import Image

    path = ICONS / f"fdstudio-{size}.png"
    assert path.is_file()
    with Image.open(path) as img:
        assert img.format == "PNG"
        assert img.size == (size, size)
        assert img.mode == "RGBA"
        alpha = img.getchannel("A")
        assert alpha.getpixel((0, 0)) == 0  # rounded corner: transparent
        assert alpha.getpixel((size // 2, size // 2)) == 255  # the middle is drawn


def test_icon_svg_is_the_generators_output():
    """The SVG is made by make_icons.py from fdstudio.core and is up to date."""
    root = ET.parse(ICONS / "fdstudio.svg").getroot()
    assert root.tag.endswith("svg") and root.get("viewBox") == "0 0 512 512"
    sys.path.insert(0, str(ICONS))
    try:
        import make_icons
    finally:
        sys.path.remove(str(ICONS))
    assert (ICONS / "fdstudio.svg").read_text(encoding="utf-8") == make_icons.svg()


def test_icons_render_from_the_generator(tmp_path, qapp):
    sys.path.insert(0, str(ICONS))
    try:
        import make_icons
    finally:
        sys.path.remove(str(ICONS))
    written = make_icons.main(tmp_path)
    assert {p.name for p in written} == (
        {"fdstudio.svg"} | {f"fdstudio-{s}.png" for s in resources.ICON_SIZES}
    )


def test_resource_path_finds_the_icons():
    path = resources.resource_path("icons", "fdstudio.svg")
    assert path.is_file() and path == ICONS / "fdstudio.svg"
    assert set(resources.icon_paths()) == set(resources.ICON_SIZES)
    assert resources.guide_path() == ROOT / "docs" / "guide.md"
    assert resources.guide_path().is_file()


def test_resource_path_in_a_pyinstaller_bundle(tmp_path, monkeypatch):
    bundled = tmp_path / "resources" / "icons" / "fdstudio-64.png"
    bundled.parent.mkdir(parents=True)
    bundled.write_bytes(b"png")
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "guide.md").write_text("# guide")
    monkeypatch.setattr(sys, "_MEIPASS", str(tmp_path), raising=False)
    assert resources.resource_path("icons", "fdstudio-64.png") == bundled
    assert resources.guide_path() == tmp_path / "docs" / "guide.md"
    # what the bundle lacks is still found in the checkout
    assert resources.resource_path("icons", "fdstudio.svg") == ICONS / "fdstudio.svg"


def test_resource_path_of_a_missing_file_names_the_first_root(tmp_path, monkeypatch):
    monkeypatch.setenv("FDSTUDIO_DATA", str(tmp_path))
    assert resources.resource_path("nope.txt") == tmp_path / "resources" / "nope.txt"


def test_resource_helpers_import_no_qt():
    code = ("import sys, fdstudio.resources as r; r.resource_path('icons'); "
            "sys.exit(any(m.startswith('PySide6') for m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT)
    assert proc.returncode == 0


def test_app_icon_is_not_null(qapp):
    icon = resources.app_icon()
    assert not icon.isNull()
    sizes = {s.width() for s in icon.availableSizes()}
    assert sizes == set(resources.ICON_SIZES)
    assert not icon.pixmap(48, 48).isNull()


def test_spec_and_scripts_are_sound():
    spec = (PKG / "fdstudio.spec").read_text(encoding="utf-8")
    compile(spec, "fdstudio.spec", "exec")
    assert 'collect_submodules("fdstudio")' in spec
    assert (PKG / "fdstudio_entry.py").is_file() and (PKG / "rthook_fdstudio.py").is_file()
    for script in ("build.sh", "package_test.sh"):
        proc = subprocess.run(["bash", "-n", str(PKG / script)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
    test = (PKG / "package_test.sh").read_text(encoding="utf-8")
    assert "export --start star:5 --end heart --mode hfs --frames 19" in test


def test_install_desktop_puts_everything_in_place(tmp_path):
    """The script runs `fdstudio install-desktop` of the checkout (tests/cli/test_cli_desktop.py
    checks the command itself), and `--uninstall` takes it all away."""
    exe = tmp_path / "opt" / "fd" / "fdstudio"
    exe.parent.mkdir(parents=True)
    exe.write_text("#!/bin/sh\n")
    exe.chmod(0o755)
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path / "home"), "PYTHON": sys.executable}
    script = ["bash", str(PKG / "install-desktop.sh"), "--prefix", str(tmp_path)]
    proc = subprocess.run([*script, "--exec", str(exe)], capture_output=True, text=True,
                          env=env)
    assert proc.returncode == 0, proc.stderr
    share = tmp_path / "share"
    desktop = (share / "applications" / DESKTOP.name).read_text(encoding="utf-8")
    assert f"Exec={exe} %f" in desktop
    assert (share / "metainfo" / METAINFO.name).is_file()
    assert (share / "mime" / "packages" / f"{APP_ID}.xml").is_file()
    assert (share / "icons" / "hicolor" / "scalable" / "apps" / f"{APP_ID}.svg").is_file()
    for size in resources.ICON_SIZES:
        assert (share / "icons" / "hicolor" / f"{size}x{size}" / "apps" / f"{APP_ID}.png").is_file()
    proc = subprocess.run([*script, "--uninstall"], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    from fdstudio import desktop

    assert not any((share / name).exists() for name, _ in desktop.TARGETS)
    assert (share / "icons" / "hicolor" / "64x64" / "apps").is_dir()  # folders stay
    bad = subprocess.run([*script, "--exec", str(tmp_path / "none")], capture_output=True,
                         text=True, env=env)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1, bad.stderr


def test_entry_points_console_and_gui():
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert project["scripts"]["fdstudio"] == "fdstudio.__main__:main"
    assert project["gui-scripts"]["fdstudio-gui"] == "fdstudio.launch:main"
    assert project["license"] == "MIT"  # an SPDX string (no setuptools deprecation)
    from fdstudio import launch

    assert callable(launch.main)
    # the PyInstaller spec builds the windowed program from the same function
    spec = (PKG / "fdstudio.spec").read_text(encoding="utf-8")
    assert '"fdstudio_gui_entry.py"' in spec and "console=False" in spec
    entry = (PKG / "fdstudio_gui_entry.py").read_text(encoding="utf-8")
    assert "from fdstudio.launch import main" in entry
    compile(entry, "fdstudio_gui_entry.py", "exec")


def test_wheel_build_copies_the_data_files():
    """setup.py's list of data files: the examples, icons, guide and screenshots."""
    import runpy

    build = runpy.run_path(str(ROOT / "setup.py"), run_name="fdstudio_setup")  # no setup()
    files = {p.as_posix() for p in build["data_files"]()}
    assert "docs/guide.md" in files
    assert "resources/examples/fig3-casting.fdstudio" in files
    assert "resources/icons/fdstudio-64.png" in files
    assert {f"packaging/{APP_ID}.{end}" for end in ("desktop", "metainfo.xml", "mime.xml")
            } <= files  # what `fdstudio install-desktop` installs
    assert {f"docs/screenshots/{p.name}" for p in (ROOT / "docs" / "screenshots").glob("*.png")
            } <= files
    assert not any(f.endswith(".py") for f in files)  # build scripts stay in the checkout


def test_resources_prefer_the_package_data(tmp_path, monkeypatch):
    """An installed wheel's fdstudio/_data is where resources are looked for."""
    package = tmp_path / "site" / "fdstudio"
    (package / "_data" / "docs").mkdir(parents=True)
    (package / "_data" / "docs" / "guide.md").write_text("# installed guide")
    monkeypatch.setattr(resources, "__file__", str(package / "resources.py"))
    monkeypatch.delenv("FDSTUDIO_DATA", raising=False)
    assert resources.data_roots() == [package / "_data"]
    assert resources.guide_path() == package / "_data" / "docs" / "guide.md"


def test_file_open_event_opens_the_file(qapp, tmp_path):
    from PySide6.QtCore import QEvent, QUrl
    from PySide6.QtGui import QFileOpenEvent
    from PySide6.QtWidgets import QApplication

    from fdstudio.ui.file_open import install_file_open_handler

    opened = []
    handler = install_file_open_handler(qapp, opened.append)
    try:
        target = tmp_path / "shape.fdstudio"
        assert QApplication.sendEvent(qapp, QFileOpenEvent(str(target))) is True
        assert QApplication.sendEvent(qapp, QFileOpenEvent(QUrl.fromLocalFile(str(target))))
        assert opened == [str(target), str(target)] == handler.opened
        # other events pass through untouched
        assert not handler.eventFilter(qapp, QEvent(QEvent.Type.User))
        assert opened == [str(target), str(target)]
    finally:
        qapp.removeEventFilter(handler)
        handler.deleteLater()


def test_launch_wires_the_file_open_handler():
    source = (ROOT / "fdstudio" / "launch.py").read_text(encoding="utf-8")
    assert "install_file_open_handler(app, window.open_path)" in source


def test_desktop_file_declares_the_installed_mime_type():
    root = ET.parse(PKG / f"{APP_ID}.mime.xml").getroot()
    ns = {"m": "http://www.freedesktop.org/standards/shared-mime-info"}
    declared = root.find("m:mime-type", ns).get("type")
    assert _desktop_entry()["MimeType"] == declared + ";"
    assert "%f" in _desktop_entry()["Exec"]  # the double-clicked file is passed on
    from fdstudio import desktop

    targets = dict(desktop.TARGETS)
    assert targets[f"mime/packages/{APP_ID}.xml"] == ("packaging", f"{APP_ID}.mime.xml")
    assert targets[f"applications/{DESKTOP.name}"] == ("packaging", DESKTOP.name)
