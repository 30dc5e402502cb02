"""Run FD Studio's benchmarks: every ``benchmarks/bench_*.py`` module's ``run()``.

Usage (``make bench`` runs it with QT_QPA_PLATFORM=offscreen)::

    python benchmarks/run.py                 # all modules, results to benchmarks/RESULTS.md
    python benchmarks/run.py core            # only modules whose name contains "core"
    python benchmarks/run.py --no-write gui  # print only

A benchmark module is any ``bench_NAME.py`` here with a ``run()`` returning a list of
rows, each a dict of column -> cell (numbers or text); the columns are the keys in
order of first appearance. An optional module-level ``TITLE`` names its section,
otherwise the first line of its docstring does; an optional ``NOTES`` string (markdown)
is printed under the table. ``run()`` may instead print its own
table and return None. Each module's section in RESULTS.md is replaced on its own,
so running a subset keeps the other modules' last results.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import importlib.util
import inspect
import os
import platform
import re
import sys
import time
import traceback
from pathlib import Path
from types import ModuleType
from typing import Any

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

RESULTS = HERE / "RESULTS.md"
COMMAND = "make bench"


def discover(filters: list[str]) -> list[Path]:
    """``bench_*.py`` files, sorted, whose module name contains one of ``filters``."""
    found = sorted(HERE.glob("bench_*.py"))
    if filters:
        found = [p for p in found if any(f.lower() in p.stem.lower() for f in filters)]
    return found


def load(path: Path) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"benchmarks.{path.stem}", path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot load {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def title_of(module: ModuleType) -> str:
    title = getattr(module, "TITLE", None)
    if title:
        return str(title)
    doc = (module.__doc__ or "").strip().splitlines()
    return doc[0].rstrip(".") if doc else module.__name__


def _cell(value: Any) -> str:
    if isinstance(value, float):
        text = f"{value:.4g}"
    else:
        text = str(value)
    return text.replace("|", "\\|").replace("\n", " ")


def markdown_table(rows: list[dict[str, Any]]) -> str:
    """Rows of dicts as a GitHub-flavoured markdown table."""
    columns: list[str] = []
    for r in rows:
        for key in r:
            if key not in columns:
                columns.append(key)
    lines = ["| " + " | ".join(columns) + " |", "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(_cell(r.get(c, "")) for c in columns) + " |" for r in rows]
    return "\n".join(lines)


def machine_info() -> list[tuple[str, str]]:
    import numpy
    import scipy

    try:
        nproc = len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        nproc = os.cpu_count() or 0
    cpu = platform.processor() or ""
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    info = [
        ("date", _dt.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")),
        ("nproc", str(nproc)),
        ("cpu", cpu or "unknown"),
        ("python", platform.python_version()),
        ("numpy", numpy.__version__),
        ("scipy", scipy.__version__),
        ("platform", platform.platform()),
    ]
    try:  # other work on the machine skews every number: say how busy it was
        load = " / ".join(f"{v:.2f}" for v in os.getloadavg())
        info.append(("load average (1/5/15 min)", load))
    except (AttributeError, OSError):
        pass
    for var in ("OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        if os.environ.get(var):
            info.append((var, os.environ[var]))
    return info


def run_module(path: Path) -> tuple[str, str, float]:
    """(title, markdown body, seconds) of one module; a failure becomes its body."""
    t0 = time.perf_counter()
    try:
        module = load(path)
        title = title_of(module)
        rows = module.run()
    except Exception:  # one broken benchmark must not hide the others
        body = "**failed:**\n\n```\n" + traceback.format_exc().rstrip() + "\n```"
        return path.stem, body, time.perf_counter() - t0
    if rows is None:
        body = "(printed its own table; see the console output)"
    elif not rows:
        body = "(no rows)"
    else:
        body = markdown_table(list(rows))
    notes = getattr(module, "NOTES", "")
    if notes:
        body += "\n\n" + inspect.cleandoc(notes)
    return title, body, time.perf_counter() - t0


def _section(name: str, title: str, body: str, seconds: float) -> str:
    return (f"<!-- bench:{name} -->\n## {title} (`{name}.py`)\n\n{body}\n\n"
            f"_{seconds:.1f} s._\n<!-- /bench:{name} -->")


def write_results(sections: dict[str, str], path: Path = RESULTS) -> None:
    """Replace these modules' sections of RESULTS.md, keep the others, refresh the header."""
    old = path.read_text(encoding="utf-8") if path.exists() else ""
    kept: dict[str, str] = {}
    for m in re.finditer(r"<!-- bench:(\S+) -->.*?<!-- /bench:\1 -->", old, re.DOTALL):
        kept[m.group(1)] = m.group(0)
    kept.update(sections)
    machine = "\n".join(f"| {k} | {_cell(v)} |" for k, v in machine_info())
    text = (
        "# FD Studio benchmarks\n\n"
        f"Produced by `{COMMAND}` (`python benchmarks/run.py [FILTER]`). Times are medians "
        "of repeated runs (`time.perf_counter`); ratios compare two things measured in the "
        "same process, interleaved, so they travel between machines better than the "
        "absolute times.\n\n"
        "| machine | |\n|---|---|\n" + machine + "\n\n"
        + "\n\n".join(kept[k] for k in sorted(kept)) + "\n"
    )
    try:
        from fdstudio.io import atomic_write
    except ImportError:  # pragma: no cover - a tree without the io package
        path.write_text(text, encoding="utf-8")
    else:
        atomic_write(path, text.encode("utf-8"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Run FD Studio's benchmarks.")
    parser.add_argument("filters", nargs="*", metavar="FILTER",
                        help="run only modules whose name contains one of these")
    parser.add_argument("--no-write", action="store_true",
                        help="print the tables without updating RESULTS.md")
    parser.add_argument("--output", type=Path, default=RESULTS, help="results file")
    ns = parser.parse_args(argv)
    paths = discover(ns.filters)
    if not paths:
        print(f"no benchmarks match {' '.join(ns.filters)!r}", file=sys.stderr)
        return 2
    print("\n".join(f"- {k}: {v}" for k, v in machine_info()), flush=True)
    sections = {}
    failed = False
    for path in paths:
        print(f"\n## {path.stem} …", flush=True)
        title, body, seconds = run_module(path)
        failed |= body.startswith("**failed:**")
        print(f"\n### {title}\n\n{body}\n\n({seconds:.1f} s)", flush=True)
        sections[path.stem] = _section(path.stem, title, body, seconds)
    if not ns.no_write:
        write_results(sections, ns.output)
        print(f"\nwrote {ns.output}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
