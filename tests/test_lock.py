"""The development environment comes from one lock (requirements/dev.lock, made by uv).

What is checked without a network: every requirement of pyproject (the runtime ranges and
every extra) and of requirements/tools.in is pinned in the lock, exactly, with hashes, at
a version inside its range; and the Makefile installs nothing that does not come from the
lock (the one exception, ``make test-latest``, resolves afresh on purpose). The npm
packages the tests and benchmarks use come from package-lock.json files that pin the
version package.json asks for, with an integrity hash.
"""

from __future__ import annotations

import json
import os
import re
import tomllib
from pathlib import Path

import pytest
from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parent.parent
LOCK = ROOT / "requirements" / "dev.lock"


def _entries() -> list[tuple[Requirement, list[str]]]:
    """(the pinned requirement with its marker, its hashes) per entry of the lock."""
    text = LOCK.read_text(encoding="utf-8").replace("\\\n", " ")
    out = []
    for line in text.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        spec, *hashes = re.split(r"\s+--hash=", line.split(" #")[0].strip())
        out.append((Requirement(spec.strip()), hashes))
    return out


def _pins_here() -> dict[str, Version]:
    """The lock's pins that apply to this interpreter and platform."""
    env = default_environment()
    pins = {}
    for req, _ in _entries():
        if req.marker is None or req.marker.evaluate(env):
            (spec,) = req.specifier
            pins[canonicalize_name(req.name)] = Version(spec.version)
    return pins


def _wanted() -> list[Requirement]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    reqs = list(project["dependencies"])
    for extra in project["optional-dependencies"].values():
        reqs += extra
    for line in (ROOT / "requirements" / "tools.in").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            reqs.append(line.strip())
    return [Requirement(r) for r in reqs]


def test_every_lock_entry_is_exact_and_hashed():
    entries = _entries()
    assert len(entries) > 50
    for req, hashes in entries:
        (spec,) = req.specifier
        assert spec.operator == "==", req
        assert hashes and all(re.fullmatch(r"sha256:[0-9a-f]{64}", h) for h in hashes), req


@pytest.mark.parametrize("req", _wanted(), ids=str)
def test_every_requirement_is_locked_within_its_range(req):
    pins = _pins_here()
    name = canonicalize_name(req.name)
    if req.marker is not None and not req.marker.evaluate(default_environment()):
        return
    assert name in pins, f"{req} is not in {LOCK.name}: run make lock"
    assert req.specifier.contains(pins[name], prereleases=True), (
        f"{LOCK.name} pins {name}=={pins[name]}, outside {req}: run make lock")


@pytest.mark.skipif(os.environ.get("FDSTUDIO_TEST_LATEST") == "1",
                    reason="make test-latest runs against the newest releases, not the lock")
def test_the_lock_pins_the_environment_it_was_tested_in():
    """The installed versions are the lock's (make test installs from it)."""
    from importlib.metadata import PackageNotFoundError, version
    wrong = []
    for name, pinned in _pins_here().items():
        try:
            have = Version(version(name))
        except PackageNotFoundError:
            wrong.append(f"{name} missing")
            continue
        if have != pinned:
            wrong.append(f"{name} {have} != {pinned}")
    assert not wrong, "the environment is not the lock's (make venv): " + ", ".join(wrong)


def test_the_makefile_installs_only_from_the_lock():
    lines = (ROOT / "Makefile").read_text(encoding="utf-8").replace("\\\n", " ").splitlines()
    target = None
    installs = []
    for line in lines:
        if re.match(r"^[A-Za-z$(][^\s:=]*:(?!=)", line):
            target = line.split(":")[0]
        if "pip install" in line or "uv pip install" in line:
            installs.append((target, line.strip()))
    assert installs
    for target, line in installs:
        if target == "test-latest":
            continue
        assert "--require-hashes" in line and "-r $(LOCK)" in line or (
            "--no-deps" in line and "--no-build-isolation" in line and "-e ." in line), (
            target, line)


@pytest.mark.parametrize("folder", ["tests/npm", "benchmarks/npm"])
def test_npm_packages_are_locked(folder):
    pkg = json.loads((ROOT / folder / "package.json").read_text(encoding="utf-8"))
    lock = json.loads((ROOT / folder / "package-lock.json").read_text(encoding="utf-8"))
    assert lock["lockfileVersion"] >= 2
    assert lock["packages"][""]["devDependencies"] == pkg["devDependencies"]
    for name, rng in pkg["devDependencies"].items():
        entry = lock["packages"][f"node_modules/{name}"]
        assert entry["integrity"].startswith("sha512-"), name
        if re.fullmatch(r"\d+\.\d+\.\d+", rng):
            assert entry["version"] == rng, name
        else:  # ^x.y.z: the same major, not older
            want = Version(rng.lstrip("^"))
            got = Version(entry["version"])
            assert got.major == want.major and got >= want, name
    for path, entry in lock["packages"].items():
        if path:
            assert "integrity" in entry, path
