"""``fdstudio install-desktop`` / ``uninstall-desktop``: the files, the Exec line, the caches."""

from __future__ import annotations

import configparser
import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from fdstudio import desktop, resources

ROOT = Path(__file__).resolve().parents[2]
APP_ID = "io.github.fdstudio.FDStudio"
NAMES = [name for name, _ in desktop.TARGETS]


def program(path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("#!/bin/sh\nexit 0\n")
    path.chmod(0o755)
    return path


def files(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}


def entry(share: Path) -> dict[str, str]:
    cp = configparser.ConfigParser(interpolation=None, strict=True)
    cp.optionxform = str
    cp.read(share / "applications" / f"{APP_ID}.desktop", encoding="utf-8")
    return dict(cp["Desktop Entry"])


@pytest.fixture
def place(tmp_path, monkeypatch):
    """(the XDG data home, the fdstudio-gui beside a fake sys.executable); no tools on PATH."""
    share = tmp_path / "data"
    share.mkdir()
    monkeypatch.setenv("XDG_DATA_HOME", str(share))
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    empty = tmp_path / "nothing-on-path"
    empty.mkdir()
    monkeypatch.setenv("PATH", str(empty))
    gui = program(tmp_path / "venv" / "bin" / "fdstudio-gui")
    monkeypatch.setattr(sys, "executable", str(tmp_path / "venv" / "bin" / "python"))
    return share, gui


def test_install_writes_every_file_and_uninstall_removes_exactly_them(place, capsys, run):
    share, gui = place
    (share / "applications").mkdir()
    (share / "applications" / "other.desktop").write_text("[Desktop Entry]\n")  # not ours
    before = files(share)

    code, out, err = run(capsys, "install-desktop")
    assert (code, err) == (0, "")
    assert out == (f"installed {APP_ID} under {share}: {len(NAMES)} files written, 0 already "
                   f"up to date (Exec={gui})\n")
    assert files(share) == before | set(NAMES)  # no temporary file left either
    e = entry(share)
    assert e["Exec"] == f"{gui} %f" and e["TryExec"] == str(gui)
    assert e["StartupWMClass"] == "fdstudio-gui"
    assert e["Icon"] == APP_ID and e["MimeType"] == "application/x-fdstudio-project;"
    assert e["Name"] == "FD Studio"  # the rest is the template's
    mime = (share / "mime" / "packages" / f"{APP_ID}.xml").read_bytes()
    assert mime == (ROOT / "packaging" / f"{APP_ID}.mime.xml").read_bytes()
    assert (share / "metainfo" / f"{APP_ID}.metainfo.xml").read_bytes() == (
        ROOT / "packaging" / f"{APP_ID}.metainfo.xml").read_bytes()
    svg = share / "icons" / "hicolor" / "scalable" / "apps" / f"{APP_ID}.svg"
    assert svg.read_bytes() == (ROOT / "resources" / "icons" / "fdstudio.svg").read_bytes()
    for size in resources.ICON_SIZES:
        png = share / "icons" / "hicolor" / f"{size}x{size}" / "apps" / f"{APP_ID}.png"
        assert png.read_bytes() == resources.icon_paths()[size].read_bytes()

    # again: nothing rewritten
    stamps = {n: (share / n).stat().st_mtime_ns for n in NAMES}
    code, out, err = run(capsys, "install-desktop")
    assert (code, err) == (0, "")
    assert f"0 files written, {len(NAMES)} already up to date" in out
    assert stamps == {n: (share / n).stat().st_mtime_ns for n in NAMES}

    code, out, err = run(capsys, "uninstall-desktop")
    assert (code, err) == (0, "")
    assert out == f"removed {len(NAMES)} files of {APP_ID} from {share}\n"
    assert files(share) == before
    code, out, err = run(capsys, "uninstall-desktop")
    assert (code, err) == (0, "")
    assert out == f"nothing to remove: {APP_ID} is not installed under {share}\n"


def test_a_changed_file_is_rewritten(place, capsys, run):
    share, gui = place
    assert run(capsys, "install-desktop")[0] == 0
    (share / NAMES[0]).write_text("[Desktop Entry]\nExec=old\n")
    code, out, _ = run(capsys, "install-desktop")
    assert code == 0 and f"1 file written, {len(NAMES) - 1} already up to date" in out
    assert entry(share)["Exec"] == f"{gui} %f"


def test_prefix_and_the_xdg_rules(place, tmp_path, monkeypatch, capsys, run):
    share, _ = place
    assert run(capsys, "install-desktop", "--prefix", tmp_path / "usr")[0] == 0
    assert files(tmp_path / "usr" / "share") == set(NAMES) and files(share) == set()
    assert run(capsys, "uninstall-desktop", "--prefix", tmp_path / "usr")[0] == 0
    assert files(tmp_path / "usr" / "share") == set()
    # a relative XDG_DATA_HOME is ignored (XDG Base Directory Specification): ~/.local/share
    monkeypatch.setenv("XDG_DATA_HOME", "relative/data")
    assert run(capsys, "install-desktop")[0] == 0
    assert files(tmp_path / "home" / ".local" / "share") == set(NAMES)
    monkeypatch.delenv("XDG_DATA_HOME")
    assert run(capsys, "uninstall-desktop")[0] == 0
    assert files(tmp_path / "home" / ".local" / "share") == set()


def test_the_program_on_path_and_exec(place, tmp_path, monkeypatch, capsys, run, refuse):
    share, gui = place
    gui.unlink()
    line = refuse(capsys, ["install-desktop"], "cannot find the fdstudio-gui program")
    assert "--exec" in line and files(share) == set()
    on_path = program(tmp_path / "bin" / "fdstudio-gui")
    monkeypatch.setenv("PATH", str(tmp_path / "bin"))
    assert run(capsys, "install-desktop")[0] == 0
    assert entry(share)["Exec"] == f"{on_path} %f"
    # --exec: a name on PATH or a path, written absolute
    other = program(tmp_path / "bin" / "fd-wrapper")
    assert run(capsys, "install-desktop", "--exec", "fd-wrapper")[0] == 0
    assert entry(share)["Exec"] == f"{other} %f"
    monkeypatch.chdir(tmp_path)
    assert run(capsys, "install-desktop", "--exec", "bin/fd-wrapper")[0] == 0
    assert entry(share)["TryExec"] == str(other)
    refuse(capsys, ["install-desktop", "--exec", "no-such-program"], "--exec 'no-such-program'")
    not_executable = tmp_path / "bin" / "plain"
    not_executable.write_text("")
    refuse(capsys, ["install-desktop", "--exec", not_executable], "no executable program")
    assert entry(share)["Exec"] == f"{other} %f"  # a refusal changes nothing


def test_exec_with_reserved_characters_is_quoted():
    template = "[Desktop Entry]\nExec=fdstudio %f\nTryExec=fdstudio\nStartupWMClass=fdstudio\n"
    text = desktop.desktop_entry(template, '/opt/my apps/100%/"fd"$x/fdstudio-gui')
    lines = text.splitlines()
    # quoted, with " ` $ \ escaped inside the quotes, % doubled, then the string's \ doubled
    assert lines[1] == r'Exec="/opt/my apps/100%%/\\"fd\\"\\$x/fdstudio-gui" %f'
    assert lines[2] == 'TryExec=/opt/my apps/100%/"fd"$x/fdstudio-gui'
    assert lines[3] == "StartupWMClass=fdstudio-gui"
    plain = desktop.desktop_entry(template, "/usr/bin/fdstudio-gui").splitlines()
    assert plain[1] == "Exec=/usr/bin/fdstudio-gui %f"
    with pytest.raises(desktop.DesktopError, match="no Exec= line"):
        desktop.desktop_entry("[Desktop Entry]\nName=x\n", "/usr/bin/fdstudio-gui")


TOOL = """#!/bin/sh
echo "${{0##*/}} $*" >> "{log}"
{tail}
"""


def test_the_cache_tools_run_when_present(place, tmp_path, monkeypatch, capsys, run):
    share, _ = place
    tools = tmp_path / "tools"
    log = tmp_path / "tools.log"
    for name in ("update-desktop-database", "update-mime-database", "gtk-update-icon-cache"):
        program(tools / name).write_text(TOOL.format(log=log, tail="exit 0"))
    monkeypatch.setenv("PATH", str(tools))
    code, _, err = run(capsys, "install-desktop")
    assert (code, err) == (0, "")
    expected = [f"update-desktop-database -q {share}/applications",
                f"update-mime-database {share}/mime",
                f"gtk-update-icon-cache -q -t {share}/icons/hicolor"]
    assert log.read_text().splitlines() == expected
    log.unlink()
    assert run(capsys, "uninstall-desktop")[0] == 0
    assert log.read_text().splitlines() == expected  # refreshed without our files
    # a tool that fails: a warning line, the files are in place all the same
    (tools / "update-mime-database").write_text(
        TOOL.format(log=log, tail='echo "bad cache" >&2; exit 3'))
    code, _, err = run(capsys, "install-desktop")
    assert code == 0 and files(share) >= set(NAMES)
    assert err == (f"fdstudio: warning: update-mime-database {share}/mime failed with exit "
                   f"status 3: bad cache\n")


UPDATE_MIME = shutil.which("update-mime-database")


@pytest.mark.skipif(UPDATE_MIME is None,
                    reason="update-mime-database (shared-mime-info) is not installed")
def test_the_real_mime_database_learns_the_type(place, monkeypatch, capsys, run):
    share, _ = place
    monkeypatch.setenv("PATH", os.path.dirname(UPDATE_MIME))
    assert run(capsys, "install-desktop")[0] == 0
    globs = (share / "mime" / "globs2").read_text()
    assert "application/x-fdstudio-project:*.fdstudio" in globs
    assert run(capsys, "uninstall-desktop")[0] == 0
    assert "fdstudio" not in (share / "mime" / "globs2").read_text()


def test_an_unwritable_place_is_one_line(place, tmp_path, capsys, refuse):
    blocker = tmp_path / "file"
    blocker.write_text("")
    refuse(capsys, ["install-desktop", "--prefix", blocker], f"cannot write {blocker}/share/")
    if os.geteuid() != 0:  # root writes anywhere
        ro = tmp_path / "ro"
        (ro / "share").mkdir(parents=True)
        ro.joinpath("share").chmod(stat.S_IRUSR | stat.S_IXUSR)
        try:
            refuse(capsys, ["install-desktop", "--prefix", ro], "Permission denied")
        finally:
            ro.joinpath("share").chmod(0o755)
        assert files(ro) == set()


@pytest.mark.parametrize("platform", ["darwin", "win32"])
@pytest.mark.parametrize("command", ["install-desktop", "uninstall-desktop"])
def test_other_platforms_are_refused(place, monkeypatch, capsys, platform, command, refuse):
    share, _ = place
    monkeypatch.setattr(sys, "platform", platform)
    line = refuse(capsys, [command], "freedesktop")
    assert f"which {platform} does not use" in line
    assert files(share) == set()


def test_desktop_imports_no_qt():
    code = ("import sys, fdstudio.desktop; "
            "sys.exit(any(m.startswith(('PySide6', 'shiboken6')) for m in sys.modules))")
    assert subprocess.run([sys.executable, "-c", code], cwd=ROOT).returncode == 0
