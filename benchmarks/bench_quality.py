"""Quality of the in-betweens on real icons: FD Studio against flubber and GSAP MorphSVG.

Run on its own::

    python benchmarks/bench_quality.py [--single 60] [--compound 40] [--pairs 200] [--no-write]

or through ``benchmarks/run.py quality`` (``run()`` returns the judged table's rows). It
installs the icon sets, flubber and GSAP from npm into ``benchmarks/.cache/``
(git-ignored, ``npm ci`` from benchmarks/npm/package-lock.json) on the first run, so it
needs ``node`` and ``npm``; GSAP runs in headless Chromium (``chromium``). ``BENCH_QUICK=1``
runs a few pairs and writes no results file.

Two tables:

1. **The judged table** (issue 25): single outlines and compound shapes (holes, several
   contours) from two filled icon sets, flubber, GSAP MorphSVG and FD Studio's linear,
   ``auto`` (default settings) and ``auto`` with v0.2's score, every sequence judged by one judge
   (benchmarks/quality_judge.py): crossings at the frames and along the whole path (a
   grid 8× finer than the frames), the evenness of the steps and the area's deviation
   from a linear ramp. The pieces: quality_icons.py (the pairs), quality_fd.py (FD
   Studio's frames and fine grid), quality_peers.py (flubber in node, GSAP in Chromium),
   quality_table.py (the run and its table).
2. **The fixed settings** (as before): the largest outline of Material Design Icons,
   centred and scaled, every fixed setting of FD Studio, ``auto`` and flubber, scored by
   :func:`fdstudio.core.quality.sequence_score` at the frames.

The pipeline of table 2, per icon: FD Studio's own SVG reader
(:func:`fdstudio.io.svg.read_svg_outlines`, the largest closed outline),
:func:`fdstudio.core.resample` to N = 256 vertices by arc length, centred, scaled to
unit RMS radius. Per pair: :func:`fdstudio.core.match_pair`,
then every fixed setting, ``auto`` and flubber, Q = 20 (Q + 1 frames), the uniform law
(flubber's ``t = q/Q``). Both tables go to stdout and to ``benchmarks/RESULTS-quality.md``.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for _p in (ROOT, HERE):  # the engine, and the quality_* modules beside this file
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

import quality_table  # noqa: E402

from fdstudio import core  # noqa: E402
from fdstudio.core.auto import choose  # noqa: E402
from fdstudio.core.quality import self_intersections, sequence_score  # noqa: E402

TITLE = "Quality of the in-betweens: icon pairs, FD Studio against flubber and GSAP"
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")

N = 256
Q = 20
SEED = 2026
PAIRS = 20 if QUICK else 200
#: The judged table's pairs: single outlines and compound shapes, split over the sets.
SINGLES = 4 if QUICK else 60
COMPOUNDS = 4 if QUICK else 40
#: Pinned so the numbers are reproducible. Filled icons (the outline of what is drawn),
#: not lucide-static: Lucide icons are stroked centre lines, so their largest closed
#: path is mostly the icon's frame (a circle or rounded square) and a quarter of them
#: have no closed path at all.
#: The versions come from benchmarks/npm/package-lock.json (``npm ci``; ``make lock``).
NPM = HERE / "npm"
_NPM_DEPS = json.loads((NPM / "package.json").read_text(encoding="utf-8"))["devDependencies"]
ICON_PACKAGE = f"@mdi/svg@{_NPM_DEPS['@mdi/svg']}"
FLUBBER_PACKAGE = f"flubber@{_NPM_DEPS['flubber']}"
CACHE = HERE / ".cache"
RESULTS_FILE = HERE / "RESULTS-quality.md"
#: Per pair, each fixed setting is timed this many times (median); auto once.
FIXED_REPEATS = 3
FLUBBER_REPEATS = 5

#: The fixed settings, as ``interpolate`` keywords (casting with its default phases).
FIXED: list[tuple[str, dict[str, Any]]] = [
    ("linear", {"mode": "linear"}),
    ("HFS (high-first)", {"mode": "hfs", "order": "high-first"}),
    ("HFS low-first", {"mode": "hfs", "order": "low-first"}),
    ("casting ν=2", {"mode": "cast", "nu": 2}),
    ("casting ν=4", {"mode": "cast", "nu": 4}),
    ("casting ν=6", {"mode": "cast", "nu": 6}),
    ("casting ν=10", {"mode": "cast", "nu": 10}),
    ("polar", {"mode": "polar"}),
]
AUTO: list[tuple[str, dict[str, Any]]] = [
    ("auto", {}),
    ("auto, vary_nu=True", {"vary_nu": True}),
]
ORACLE = "best fixed per pair (oracle)"
FLUBBER = "flubber (node)"
#: Every row of the table, in order (flubber only when node could run it).
LABELS = [name for name, _ in FIXED] + [ORACLE] + [name for name, _ in AUTO] + [FLUBBER]

_NOTES = """
How to read these rows:

- Icons: `@mdi/svg` (Material Design Icons, filled), read by FD Studio's SVG importer,
  largest closed outline, resampled to N = 256 by arc length, centred, unit RMS radius;
  icons whose resampled outline crosses itself are skipped. Pairs: disjoint random
  pairs of distinct icons (seed 2026). Q = 20, uniform law.
- *crossing-free*: pairs none of whose in-between frames (1 … Q − 1) has a proper
  self-crossing; *mean crossing frames*: such frames per pair, over all pairs.
- *area deviation*: `sequence_score`'s largest |A(q) − blend of the end areas| over the
  larger end area, median and 95th percentile over the pairs.
- *time per pair*: median over the pairs of the time from the two prepared rings to the
  Q + 1 frames, the correspondence included (`match_pair` for FD Studio; flubber's own
  ring normalisation and rotation). Fixed settings: each pair's median of 3 runs; auto:
  one run (every candidate interpolated and scored); flubber: each pair's median of 5
  runs, timed inside node after a warm-up (no process start, no JSON).
- *oracle*: the best fixed setting of each pair, chosen after the fact (no time).
- flubber gets the same prepared rings, called as `flubber.interpolate(a, b,
  {string: false, maxSegmentLength: false})`: with equal lengths and no bisection it adds
  no point, makes both rings clockwise, rotates the start ring to the offset of least
  summed squared distance and blends the points linearly.
"""
#: What run.py prints under the table: the notes and, after a run, facts about it.
NOTES = _NOTES


class PairResult(NamedTuple):
    """One setting on one pair."""

    crossing_frames: int
    area_deviation: float
    seconds: float


# ------------------------------------------------------------------------- the icons


def install(cache: Path = CACHE) -> Path:
    """``node_modules`` of ``cache`` with the icon set and flubber: ``npm ci`` from
    benchmarks/npm/package-lock.json, run again whenever that lock changes."""
    npm = shutil.which("npm")
    lock = (NPM / "package-lock.json").read_bytes()
    modules = cache / "node_modules"
    installed = cache / "package-lock.json"
    if (installed.is_file() and installed.read_bytes() == lock
            and all((modules / name / "package.json").exists() for name in _NPM_DEPS)):
        return modules
    if npm is None:
        raise RuntimeError("npm is not on PATH (apt-get install -y nodejs npm)")
    cache.mkdir(parents=True, exist_ok=True)
    for name in ("package.json", "package-lock.json"):
        shutil.copyfile(NPM / name, cache / name)
    subprocess.run([npm, "ci", "--prefix", str(cache), "--no-audit", "--no-fund",
                    "--loglevel", "error"], check=True)
    return modules


def icon_files(modules: Path) -> list[Path]:
    """Every SVG of the icon set, sorted (so a seed picks the same icons anywhere)."""
    return sorted((modules / "@mdi" / "svg" / "svg").glob("*.svg"))


def prepare(points, n: int = N) -> np.ndarray:
    """A ring as the benchmark uses it: n vertices by arc length, centred, unit RMS radius."""
    z = core.resample(core.clean(points), n)
    z = z - z.mean()
    return z / float(np.sqrt(np.mean(np.abs(z) ** 2)))


def read_ring(path: Path, n: int = N) -> np.ndarray:
    """The largest closed outline of an SVG file, read by FD Studio, as a prepared ring."""
    from fdstudio.io.outline import pick
    from fdstudio.io.svg import SvgError, read_svg_outlines

    return prepare(pick(read_svg_outlines(path), None, path.name, SvgError).points, n)


def load_rings(files: Sequence[Path], count: int, seed: int = SEED
               ) -> tuple[list[tuple[str, np.ndarray]], dict[str, int]]:
    """``count`` prepared rings of random files (fixed seed), and why others were skipped."""
    from fdstudio.io.outline import ShapeImportError

    order = np.random.default_rng(seed).permutation(len(files))
    rings: list[tuple[str, np.ndarray]] = []
    skipped = {"unreadable": 0, "crosses itself": 0}
    for i in order:
        if len(rings) == count:
            break
        path = files[int(i)]
        try:
            z = read_ring(path)
        except (ShapeImportError, ValueError):
            skipped["unreadable"] += 1
            continue
        if self_intersections(z):
            # real outlines do not cross themselves; resampling a hairline feature can
            skipped["crosses itself"] += 1
            continue
        rings.append((path.stem, z))
    if len(rings) < count:
        raise RuntimeError(f"only {len(rings)} usable icons, {count} wanted")
    return rings, skipped


def make_pairs(rings: Sequence[tuple[str, np.ndarray]]
               ) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Consecutive rings as disjoint pairs (the rings are already in random order)."""
    return [(f"{rings[i][0]} → {rings[i + 1][0]}", rings[i][1], rings[i + 1][1])
            for i in range(0, len(rings) - 1, 2)]


# ------------------------------------------------------------------------ FD Studio


def _timed(fn: Callable[[], np.ndarray], repeats: int) -> tuple[np.ndarray, float]:
    runs = []
    out = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        runs.append(time.perf_counter() - t0)
    assert out is not None
    return out, statistics.median(runs)


def fd_frames(a: np.ndarray, b: np.ndarray, frames: int = Q,
              repeats: int = FIXED_REPEATS) -> dict[str, tuple[np.ndarray, float]]:
    """FD Studio's sequences of one pair: label -> (frames (Q + 1, N), seconds).

    The seconds include :func:`~fdstudio.core.match_pair` (the correspondence), as
    flubber's include its own.
    """
    (am, bm), t_match = _timed(lambda: core.match_pair(a, b, n=a.size), repeats)
    out: dict[str, tuple[np.ndarray, float]] = {}
    for name, kw in FIXED:
        opts = dict(kw)
        mode = opts.pop("mode")
        z, t = _timed(lambda mode=mode, opts=opts: core.interpolate(am, bm, frames, mode,
                                                                     **opts), repeats)
        out[name] = (z, t + t_match)
    for name, kw in AUTO:
        z, t = _timed(lambda kw=kw: choose(am, bm, frames, **kw)[0], 1)
        out[name] = (z, t + t_match)
    return out


def score(frames: np.ndarray) -> tuple[int, float]:
    """(in-between frames with a proper crossing, area deviation) of a sequence."""
    sc = sequence_score(frames)
    return sc.crossing_frames, sc.area_deviation


def evaluate_pair(a: np.ndarray, b: np.ndarray, frames: int = Q,
                  repeats: int = FIXED_REPEATS) -> dict[str, PairResult]:
    """Every FD Studio row of one pair, scored; the oracle is the best fixed setting."""
    out = {}
    for name, (z, t) in fd_frames(a, b, frames, repeats).items():
        out[name] = PairResult(*score(z), t)
    best = min((out[name] for name, _ in FIXED),
               key=lambda r: (r.crossing_frames, r.area_deviation))
    out[ORACLE] = PairResult(best.crossing_frames, best.area_deviation, float("nan"))
    return out


# -------------------------------------------------------------------------- flubber

_NODE_SCRIPT = r"""
// Morph each pair of rings with flubber; frames and the median time per pair (ms).
const fs = require("fs");
const flubber = require("flubber");
const job = JSON.parse(fs.readFileSync(process.argv[2], "utf8"));
const Q = job.frames;
function morph(a, b) {
  // maxSegmentLength false: no bisection, so our N points stay N points
  const f = flubber.interpolate(a, b, {string: false, maxSegmentLength: false});
  const out = [];
  for (let q = 0; q <= Q; q++) out.push(f(q / Q));
  return out;
}
for (let i = 0; i < Math.min(job.pairs.length, 10); i++) morph(job.pairs[i][0], job.pairs[i][1]);
const frames = [], ms = [];
for (const [a, b] of job.pairs) {
  const times = [];
  let out = null;
  for (let r = 0; r < job.repeats; r++) {
    const t0 = process.hrtime.bigint();
    out = morph(a, b);
    times.push(Number(process.hrtime.bigint() - t0) / 1e6);
  }
  times.sort((x, y) => x - y);
  ms.push(times[Math.floor(times.length / 2)]);
  frames.push(out);
}
const version = require("flubber/package.json").version;
fs.writeFileSync(process.argv[3], JSON.stringify({version, ms, frames}));
"""


def _xy(z: np.ndarray) -> list[list[float]]:
    return np.column_stack([z.real, z.imag]).tolist()


def flubber_frames(pairs: Sequence[tuple[np.ndarray, np.ndarray]], modules: Path,
                   frames: int = Q, repeats: int = FLUBBER_REPEATS
                   ) -> tuple[list[tuple[np.ndarray, float]], str]:
    """flubber's sequences of the pairs, run by node: [(frames (Q + 1, N), seconds)], version."""
    node = shutil.which("node")
    if node is None:
        raise RuntimeError("node is not on PATH (apt-get install -y nodejs)")
    # the script lives beside node_modules so that require("flubber") finds the cached one
    script = modules.parent / "flubber_frames.js"
    script.write_text(_NODE_SCRIPT, encoding="utf-8")
    with tempfile.TemporaryDirectory() as tmp:
        job, result = Path(tmp) / "job.json", Path(tmp) / "out.json"
        job.write_text(json.dumps({"frames": int(frames), "repeats": int(repeats),
                                   "pairs": [[_xy(a), _xy(b)] for a, b in pairs]}),
                       encoding="utf-8")
        subprocess.run([node, str(script), str(job), str(result)], check=True)
        data = json.loads(result.read_text(encoding="utf-8"))
    out = []
    for seq, ms in zip(data["frames"], data["ms"], strict=True):
        arr = np.asarray(seq, dtype=float)
        out.append((arr[..., 0] + 1j * arr[..., 1], ms / 1e3))
    return out, str(data["version"])


def same_as_linear(flub: np.ndarray, a: np.ndarray, linear: np.ndarray) -> float:
    """Largest vertex distance between flubber's frames and FD Studio's linear ones.

    flubber may reverse and rotate the start ring, so its vertex j is first matched to
    the vertex of ``a`` it is (frame 0 is ``a`` re-indexed); inf if frame 0 is not ``a``.
    """
    d = np.abs(flub[0][:, None] - a[None, :])
    idx = d.argmin(axis=1)
    if d[np.arange(idx.size), idx].max() > 1e-12 or np.unique(idx).size != idx.size:
        return float("inf")
    return float(np.abs(flub - linear[:, idx]).max())


# -------------------------------------------------------------------------- the table


def summarise(results: dict[str, list[PairResult]]) -> list[dict[str, Any]]:
    """Per label: pairs, crossing-free fraction, mean crossing frames, area deviation
    (median, 95th percentile), median seconds per pair (NaN for the oracle)."""
    rows = []
    for name in LABELS:
        if name not in results:
            continue
        rs = results[name]
        cf = np.array([r.crossing_frames for r in rs], dtype=float)
        dev = np.array([r.area_deviation for r in rs], dtype=float)
        secs = [r.seconds for r in rs if np.isfinite(r.seconds)]
        rows.append({
            "setting": name,
            "pairs": len(rs),
            "crossing_free": float(np.mean(cf == 0)),
            "mean_crossing_frames": float(cf.mean()),
            "area_dev_median": float(np.median(dev)),
            "area_dev_p95": float(np.percentile(dev, 95)),
            "seconds": statistics.median(secs) if secs else float("nan"),
        })
    return rows


def display_rows(rows: Sequence[dict[str, Any]]) -> list[dict[str, str]]:
    """The summary as text cells, the columns of the published table."""
    out = []
    for r in rows:
        ms = r["seconds"] * 1e3
        out.append({
            "setting": r["setting"],
            "crossing-free": f"{r['crossing_free']:.1%}",
            "mean crossing frames": f"{r['mean_crossing_frames']:.2f}",
            "area deviation, median": f"{r['area_dev_median']:.3f}",
            "area deviation, 95th pct": f"{r['area_dev_p95']:.3f}",
            "time per pair (ms), median": "—" if not np.isfinite(ms) else f"{ms:.3g}",
        })
    return out


def markdown(rows: Sequence[dict[str, str]]) -> str:
    cols = list(rows[0])
    lines = ["| " + " | ".join(cols) + " |",
             "|" + "|".join(["---"] + ["---:"] * (len(cols) - 1)) + "|"]
    lines += ["| " + " | ".join(r[c] for c in cols) + " |" for r in rows]
    return "\n".join(lines)


# ---------------------------------------------------------------------------- running


def measure(pairs: int = PAIRS, flubber: bool = True, log=print
            ) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Run the benchmark: the summary rows and facts about the run (for the notes)."""
    t_start = time.perf_counter()
    modules = install()
    rings, skipped = load_rings(icon_files(modules), 2 * pairs)
    prs = make_pairs(rings)
    log(f"{len(prs)} pairs of {ICON_PACKAGE} icons ({skipped} skipped) "
        f"in {time.perf_counter() - t_start:.1f} s")
    results: dict[str, list[PairResult]] = {}
    linear_frames = []
    t0 = time.perf_counter()
    for k, (_, a, b) in enumerate(prs):
        for name, r in evaluate_pair(a, b).items():
            results.setdefault(name, []).append(r)
        linear_frames.append(core.interpolate(*core.match_pair(a, b, n=a.size), Q, "linear"))
        if (k + 1) % 25 == 0:
            log(f"  FD Studio: {k + 1}/{len(prs)} pairs, {time.perf_counter() - t0:.0f} s")
    facts: dict[str, Any] = {"skipped": skipped, "fd_seconds": time.perf_counter() - t0}
    facts["slowest"] = {name: max(r.seconds for r in results[name]) for name, _ in AUTO}
    if flubber:
        t0 = time.perf_counter()
        seqs, version = flubber_frames([(a, b) for _, a, b in prs], modules)
        facts["flubber_version"] = version
        facts["flubber_seconds"] = time.perf_counter() - t0
        same = 0
        for (z, t), (_, a, _b), lin in zip(seqs, prs, linear_frames, strict=True):
            results.setdefault(FLUBBER, []).append(PairResult(*score(z), t))
            same += same_as_linear(z, a, lin) < 1e-9
        facts["flubber_same_as_linear"] = same
    facts["total_seconds"] = time.perf_counter() - t_start
    facts["pairs"] = len(prs)
    return summarise(results), facts


def _facts_text(facts: dict[str, Any]) -> str:
    sk = facts["skipped"]
    text = (f"Icons skipped: {sk['unreadable']} unreadable, {sk['crosses itself']} whose "
            f"resampled outline crosses itself. FD Studio rows: {facts['fd_seconds']:.0f} s "
            "for all pairs, serial. Slowest pair: "
            + ", ".join(f"{name} {t * 1e3:.0f} ms" for name, t in facts["slowest"].items())
            + ".")
    if "flubber_version" in facts:
        text += (f" flubber {facts['flubber_version']}: {facts['flubber_seconds']:.0f} s "
                 f"with node's start and the JSON; its frames equal FD Studio's linear "
                 f"frames (to 1e-9, after re-indexing) on {facts['flubber_same_as_linear']} "
                 f"of {facts['pairs']} pairs.")
    return text


def measure_judged(singles: int = SINGLES, compounds: int = COMPOUNDS, peers: bool = True,
                   log=print) -> tuple[list[dict[str, Any]], list, dict[str, Any]]:
    """Run the judged table: its summary rows, every result, and facts about the run."""
    modules = install()
    log(f"judged table: {singles} single and {compounds} compound pairs")
    results, facts = quality_table.measure_judged(modules, singles, compounds, Q, SEED,
                                                  peers=peers, log=log)
    return quality_table.summarise_judged(results), results, facts


def _versions(facts: dict[str, Any]) -> dict[str, str]:
    return {name: info["version"] for name, info in facts["peers"].items()
            if "version" in info}


def judged_markdown(rows, results, facts) -> str:
    """The judged section: table, how it is made, the run's facts, one line a pair."""
    table = markdown(quality_table.judged_display(rows, _versions(facts)))
    return (table + "\n\n" + quality_table.JUDGED_NOTES.strip() + "\n\n"
            + quality_table.judged_facts_text(facts, rows, results) + "\n\n<details><summary>Every "
            "pair (✓ crossing-free along the whole path; fold: crossing only between "
            "frames; ✗ crossing at a frame)</summary>\n\n"
            + quality_table.pair_details(results) + "\n\n</details>")


def _machine() -> str:
    load = ""
    try:
        load = " / ".join(f"{v:.2f}" for v in os.getloadavg())
    except (AttributeError, OSError):
        pass
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else "?"
    return f"{cores} cores, load average {load or '?'}"


def write_results(judged: str, judged_facts: dict[str, Any], table: str,
                  facts: dict[str, Any], path: Path = RESULTS_FILE) -> None:
    """``RESULTS-quality.md``: both tables, how to read them, and the machine."""
    stamp = _dt.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    text = (
        f"# {TITLE}\n\n"
        f"Produced by `python benchmarks/bench_quality.py --single {judged_facts['singles']} "
        f"--compound {judged_facts['compounds']} --pairs {facts['pairs']}` on {stamp} "
        f"({_machine()}); {judged_facts['total_seconds'] + facts['total_seconds']:.0f} s "
        "in all.\n\n"
        "## Judged at the frames and along the whole path (issue 25)\n\n"
        + judged + "\n\n"
        "## The fixed settings, `auto` and flubber: largest outlines, scored at the frames"
        "\n\n" + table + "\n\n" + _NOTES.strip() + "\n\n" + _facts_text(facts) + "\n"
    )
    path.write_text(text, encoding="utf-8")


def run(pairs: int = PAIRS, write: bool = True, singles: int = SINGLES,
        compounds: int = COMPOUNDS) -> list[dict[str, str]]:
    """What ``benchmarks/run.py`` calls: the judged table's rows as text (the fixed
    settings' table in NOTES), RESULTS-quality.md refreshed.

    A ``BENCH_QUICK`` smoke run leaves RESULTS-quality.md alone (its few pairs would
    replace the published ones).
    """
    jrows, jresults, jfacts = measure_judged(singles, compounds)
    judged = judged_markdown(jrows, jresults, jfacts)
    rows, facts = measure(pairs)
    table = markdown(display_rows(rows))
    if write and not QUICK:
        write_results(judged, jfacts, table, facts)
    global NOTES
    NOTES = (quality_table.JUDGED_NOTES.strip() + "\n\n"
             + quality_table.judged_facts_text(jfacts, jrows, jresults)
             + f"\n\nThe fixed settings on {facts['pairs']} pairs of largest outlines:\n\n"
             + table + "\n\n" + _NOTES.strip() + "\n\n" + _facts_text(facts) + "\n")
    return quality_table.judged_display(jrows, _versions(jfacts))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--single", type=int, default=SINGLES,
                        help=f"single-outline pairs of the judged table (default {SINGLES})")
    parser.add_argument("--compound", type=int, default=COMPOUNDS,
                        help=f"compound pairs of the judged table (default {COMPOUNDS})")
    parser.add_argument("--pairs", type=int, default=PAIRS,
                        help=f"pairs of the fixed settings' table (default {PAIRS})")
    parser.add_argument("--no-write", action="store_true",
                        help=f"print only, do not write {RESULTS_FILE.name}")
    ns = parser.parse_args(argv)
    if ns.pairs < 1:
        parser.error("--pairs must be at least 1")
    if ns.single < 0 or ns.compound < 0 or ns.single + ns.compound < 1:
        parser.error("--single and --compound must be at least 0, together at least 1")
    try:
        rows = run(ns.pairs, write=not ns.no_write, singles=ns.single, compounds=ns.compound)
    except (RuntimeError, subprocess.CalledProcessError) as exc:  # no npm/node, no network
        print(f"bench_quality: {exc}", file=sys.stderr)
        return 2
    print("\n" + markdown(rows) + "\n\n" + NOTES.strip())
    if not ns.no_write and not QUICK:
        print(f"\nwrote {RESULTS_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
