"""Every citation of the maths reference names docs/math.md and a section it has.

Code, tests and docs cite the mathematics as ``docs/math.md §N``. This scans every tracked
text file of the repository (``git ls-files``; binary files and lock files skipped) and
fails, naming file:line, on a citation that does not lead to a real section.

What counts as a citation, and what is checked:

- A file name ending in ``math.md`` or ``maths.md`` (any case) followed by sections:
  ``§7``, a range ``§2-3`` or ``§4–8`` (every section of the range must exist), a list
  ``§14, §16`` or ``§7 and §9``. Between the name and the first ``§`` only spaces, line
  breaks, comment marks and closing brackets or quotes may stand, so ``docs/math.md §15's``
  and a Markdown link to the file followed by ``§15`` are citations, and ``paper §3.2``
  is not.
- The name must be the file: ``docs/math.md`` written from the repository's root, or, as
  the target of a Markdown link, a path relative to the citing file (``math.md`` from
  docs/guide.md, ``../math.md`` from a notebook). Every Markdown link to a file of that
  name must lead to it too.
- ``§N`` must be a ``## N. …`` heading of docs/math.md. A subsection ``§N.M`` must be a
  heading ``N.M …`` of docs/math.md (there are none today, so any such citation fails).
- The old name of the reference — upper case, without ``docs/``; the file never was in the
  repository — must not appear anywhere.

A bare ``§N`` with no file name before it (a follow-up like "keyframes (§15)" later in a
sentence) is not checked: nothing there says which document it means.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path, PurePosixPath

import pytest

ROOT = Path(__file__).resolve().parent.parent
TARGET = "docs/math.md"
#: the old bare name, spelt so that this file does not contain it
OLD_NAME = "MATH" + ".md"
#: lock files: generated, hashes only
LOCK_SUFFIXES = (".lock",)
LOCK_NAMES = {"package-lock.json", "uv.lock", "poetry.lock", "Pipfile.lock", "yarn.lock"}

_NAME = re.compile(r"(?<![\w./-])(?P<name>[\w./-]*maths?\.md)", re.IGNORECASE)
#: what may stand between a file name and its first section
_GAP = re.compile(r"(?:[\s)\]`'\"*_,]|#|//)*")
_SECTION = r"§\s*(\d+(?:\.\d+)?)(?:\s*[-–]\s*§?\s*(\d+(?:\.\d+)?))?"
_FIRST = re.compile(_SECTION)
_NEXT = re.compile(r"\s*(?:,\s*and|,|and|&)\s*" + _SECTION)
_LINK = re.compile(r"\]\((?P<target>[^)\s#]*maths?\.md)(?:#[^)]*)?\)", re.IGNORECASE)


def headings(text: str) -> tuple[list[int], set[str]]:
    """The ``## N.`` section numbers of the maths reference, and its ``N.M`` subsections."""
    sections = [int(m) for m in re.findall(r"^## (\d+)\. ", text, flags=re.M)]
    subsections = set(re.findall(r"^#{3,} (\d+\.\d+)\.? ", text, flags=re.M))
    return sections, subsections


def _link_target(name: str, path: str) -> str:
    """The repository path a Markdown link ``name`` in file ``path`` leads to."""
    parts: list[str] = []
    for part in (PurePosixPath(path).parent / name).parts:
        if part == "..":
            if not parts:
                return f"(outside the repository: {name})"
            parts.pop()
        elif part != ".":
            parts.append(part)
    return "/".join(parts)


def _resolves(name: str, path: str, linked: bool) -> bool:
    """Whether ``name``, written in file ``path``, names docs/math.md: from the root in
    text, from the file's folder as a link target (as Markdown reads it)."""
    return (_link_target(name, path) if linked else name) == TARGET


def _sections(text: str, pos: int) -> list[tuple[str, str | None]]:
    """The sections cited from ``pos`` on: ``[(first, last or None), …]``."""
    m = _FIRST.match(text, pos)
    out: list[tuple[str, str | None]] = []
    while m:
        out.append((m.group(1), m.group(2)))
        m = _NEXT.match(text, m.end())
    return out


def _bad_section(first: str, last: str | None, sections: set[int],
                 subsections: set[str]) -> str | None:
    """Why ``§first[–last]`` is not a section of the maths reference (None if it is)."""
    def missing(s: str) -> bool:
        return s not in subsections if "." in s else int(s) not in sections

    if last is None:
        return f"§{first} is not a section of {TARGET}" if missing(first) else None
    if "." not in first and "." not in last:
        lo, hi = int(first), int(last)
        if hi <= lo:
            return f"§{first}–{last} is not a range"
        gone = [str(n) for n in range(lo, hi + 1) if n not in sections]
        return f"§{', §'.join(gone)} (in §{first}–{last}) not in {TARGET}" if gone else None
    gone = [s for s in (first, last) if missing(s)]
    return f"§{', §'.join(gone)} (in §{first}–{last}) not in {TARGET}" if gone else None


def problems(path: str, text: str, sections: set[int], subsections: set[str]) -> list[str]:
    """Every bad citation of the maths reference in ``text`` (the file ``path``), as
    ``path:line: why``."""
    out: list[str] = []

    def say(pos: int, why: str) -> None:
        out.append(f"{path}:{text.count(chr(10), 0, pos) + 1}: {why}")

    for m in re.finditer(re.escape(OLD_NAME), text):
        say(m.start(), f"{OLD_NAME} cited: the maths reference is {TARGET}")
    for m in _NAME.finditer(text):
        name = m.group("name")
        cited = _sections(text, _GAP.match(text, m.end()).end())
        if not cited:
            continue
        # a link's target is checked below, with every other link
        linked = text[max(m.start() - 2, 0) : m.start()] == "]("
        if name != OLD_NAME and not linked and not _resolves(name, path, False):
            say(m.start(), f"{name!r} cited (§{cited[0][0]}), not {TARGET}")
        for first, last in cited:
            why = _bad_section(first, last, sections, subsections)
            if why:
                say(m.start(), why)
    for m in _LINK.finditer(text):
        if not _resolves(m.group("target"), path, True):
            where = _link_target(m.group("target"), path)
            say(m.start(), f"a link to {m.group('target')!r} leads to {where}, not {TARGET}")
    return out


def _tracked() -> list[str]:
    try:
        proc = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True,
                              timeout=60, check=True)
    except (OSError, subprocess.SubprocessError):
        pytest.skip("not a git checkout (or no git): the tracked files are unknown")
    return [p for p in proc.stdout.decode("utf-8", "surrogateescape").split("\0") if p]


def _text(path: Path) -> str | None:
    """The file's text, or None for a binary (or unreadable) file."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    if b"\0" in data[:8192]:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def _reference() -> tuple[set[int], set[str]]:
    sections, subsections = headings((ROOT / TARGET).read_text(encoding="utf-8"))
    return set(sections), subsections


def test_the_maths_reference_numbers_its_sections_from_1():
    sections, _ = headings((ROOT / TARGET).read_text(encoding="utf-8"))
    assert sections[:16] == list(range(1, 17)), sections
    assert sections == list(range(1, len(sections) + 1)), "numbered in order, no gaps"


def test_every_citation_names_docs_math_md_and_one_of_its_sections():
    sections, subsections = _reference()
    found: list[str] = []
    scanned = cited = 0
    for rel in _tracked():
        name = PurePosixPath(rel).name
        if name in LOCK_NAMES or name.endswith(LOCK_SUFFIXES):
            continue
        text = _text(ROOT / rel)
        if text is None:
            continue
        scanned += 1
        cited += len(_NAME.findall(text))
        found += problems(rel, text, sections, subsections)
    assert scanned > 100 and cited > 100, (scanned, cited)  # the scan saw the repository
    assert found == [], "\n".join(found)


# -- the checker itself catches what it should ---------------------------------------------
# (the examples are put together from pieces, so this file itself cites nothing)
DOC = TARGET
MD = "math" + ".md"
LINK = "]("


@pytest.mark.parametrize(
    ("path", "text", "bad"),
    [
        ("fdstudio/core/x.py", f"# see {DOC} §7", 0),
        ("fdstudio/core/x.py", f"(paper §3.2, {DOC} §2-3, §7 and §9)", 0),
        ("fdstudio/core/x.py", f"{DOC} §4–8, §10-11", 0),
        ("fdstudio/core/x.py", f"key i ({DOC}\n§15's Q_i)", 0),
        ("fdstudio/core/x.py", f"a comment ({DOC}\n    # §15)", 0),
        ("docs/guide.md", f"([{DOC}{LINK}{MD}) §15)", 0),
        ("docs/notebooks/n.ipynb", f"[{DOC}{LINK}../{MD})", 0),
        ("README.md", f"[{DOC}{LINK}{DOC})", 0),
        ("fdstudio/core/x.py", "paper §3.4, eq. 3-4", 0),
        ("fdstudio/core/x.py", f"{DOC} §99", 1),
        ("fdstudio/core/x.py", f"{DOC} §7, §21", 1),
        ("fdstudio/core/x.py", f"{DOC} §15–17", 1),
        ("fdstudio/core/x.py", f"{DOC} §14.3", 1),
        ("fdstudio/core/x.py", f"{DOC} §8-5", 1),
        ("fdstudio/core/x.py", f"docs/{MD[:-3]}s.md §7", 1),
        ("fdstudio/core/x.py", f"{MD} §7", 1),
        ("docs/figures.py", f"../shared/{MD} §12", 1),
        ("docs/guide.md", f"([{DOC}{LINK}{DOC}) §15)", 1),
        ("docs/guide.md", f"the [reference{LINK}../{MD})", 1),
        ("fdstudio/core/x.py", OLD_NAME + " §7", 1),
        ("fdstudio/core/x.py", "follows `" + OLD_NAME + "`", 1),
    ],
)
def test_the_checker_catches_bad_citations(path, text, bad):
    sections, subsections = set(range(1, 17)), set()
    assert len(problems(path, text, sections, subsections)) == bad, text


def test_a_problem_names_file_and_line():
    text = f"one\ntwo {DOC} §3\nthree {DOC} §42\n"
    assert problems("a/b.py", text, set(range(1, 17)), set()) == [
        f"a/b.py:3: §42 is not a section of {TARGET}"
    ]


def test_the_wheel_ships_the_maths_reference():
    import runpy

    build = runpy.run_path(str(ROOT / "setup.py"), run_name="fdstudio_setup")  # no setup()
    assert TARGET in {p.as_posix() for p in build["data_files"]()}
