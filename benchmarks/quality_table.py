"""The judged table of the quality benchmark (benchmarks/bench_quality.py, issue 25 item 5):
single and compound icon pairs, flubber, GSAP MorphSVG and FD Studio's rows, every
sequence judged by :mod:`quality_judge` at the frames and along the whole path.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import quality_fd
import quality_icons
import quality_judge
import quality_peers

__all__ = ["TOOLS", "Result", "measure_judged", "summarise_judged", "judged_display",
           "pair_details"]

FLUBBER = "flubber"
GSAP = "GSAP MorphSVG"
#: The rows, in the table's order.
TOOLS = [FLUBBER, GSAP] + [label for label, _ in quality_fd.ROWS]


class Result(NamedTuple):
    """One tool on one pair."""

    pair: str
    compound: bool
    tool: str
    judged: quality_judge.Judged
    seconds: float
    label: str


def _split(total: int, parts: int) -> list[int]:
    return [total // parts + (k < total % parts) for k in range(parts)]


def load_pairs(modules: Path, singles: int, compounds: int, seed: int, log=print
               ) -> tuple[list[quality_icons.Pair], list[quality_icons.Pair], dict[str, Any]]:
    """The single and the compound pairs, split evenly over the icon sets."""
    sets = list(quality_icons.ICON_SETS)
    single, compound, skipped = [], [], {}
    for k, (name, s, c) in enumerate(zip(sets, _split(singles, len(sets)),
                                         _split(compounds, len(sets)), strict=True)):
        t0 = time.perf_counter()
        files = quality_icons.icon_files(modules, name)
        got_s, got_c, sk = quality_icons.choose_pairs(files, name, s, c, seed + k)
        single += got_s
        compound += got_c
        skipped[name] = sk
        log(f"  {name}: {len(got_s)} single and {len(got_c)} compound pairs from "
            f"{len(files)} icons ({sk} skipped) in {time.perf_counter() - t0:.0f} s")
    return single, compound, skipped


def _peer_results(name: str, fn: Callable, pairs: Sequence[quality_icons.Pair],
                  modules: Path, frames: int, k: int) -> tuple[list[Result], dict[str, Any]]:
    times = np.arange(k * frames + 1) / (k * frames)
    got = fn([(p.a.contours, p.b.contours) for p in pairs], modules, frames, times)
    seqs, version = got[0], got[1]
    facts: dict[str, Any] = {"version": version}
    if len(got) > 2:
        facts["checks"] = got[2]
    out = []
    for p, (fine_contours, seconds) in zip(pairs, seqs, strict=True):
        fine, o = quality_judge.layout_of(fine_contours)
        out.append(Result(p.name, p.compound, name,
                          quality_judge.judge(fine[::k], fine, o), seconds, ""))
    return out, facts


def measure_judged(modules: Path, singles: int, compounds: int, frames: int, seed: int,
                   peers: bool = True, log=print) -> tuple[list[Result], dict[str, Any]]:
    """Every tool on every pair, judged; and facts about the run (for the notes)."""
    k = quality_judge.FINE
    t_start = time.perf_counter()
    single, compound, skipped = load_pairs(modules, singles, compounds, seed, log)
    pairs = single + compound
    facts: dict[str, Any] = {"skipped": skipped, "singles": len(single),
                             "compounds": len(compound), "load_seconds":
                             time.perf_counter() - t_start, "peers": {}}
    results: list[Result] = []
    mismatch = 0.0
    t0 = time.perf_counter()
    for n, p in enumerate(pairs):
        if p.compound:
            seqs = quality_fd.compound_sequences(p.a, p.b, frames, k=k)
        else:
            seqs = quality_fd.single_sequences(p.a.contours[0], p.b.contours[0], frames, k=k)
        for tool, s in seqs.items():
            results.append(Result(p.name, p.compound, tool,
                                  quality_judge.judge(s.frames, s.fine, s.offsets),
                                  s.seconds, s.label))
            mismatch = max(mismatch, s.mismatch)
        if (n + 1) % 10 == 0:
            log(f"  FD Studio: {n + 1}/{len(pairs)} pairs, {time.perf_counter() - t0:.0f} s")
    facts["fd_seconds"] = time.perf_counter() - t0
    facts["fd_fine_mismatch"] = mismatch
    if peers:
        for name, fn in ((FLUBBER, quality_peers.flubber_morphs),
                         (GSAP, quality_peers.gsap_morphs)):
            t0 = time.perf_counter()
            try:
                got, info = _peer_results(name, fn, pairs, modules, frames, k)
            except RuntimeError as exc:  # no node / no chromium: the row is left out, said why
                facts["peers"][name] = {"error": str(exc)}
                log(f"  {name}: not run ({exc})")
                continue
            info["seconds"] = time.perf_counter() - t0
            facts["peers"][name] = info
            results += got
            log(f"  {name}: {len(got)} pairs in {info['seconds']:.0f} s")
    facts["total_seconds"] = time.perf_counter() - t_start
    return results, facts


def summarise_judged(results: Sequence[Result]) -> list[dict[str, Any]]:
    """Per tool, the table's figures (counts, medians, the 95th percentile)."""
    rows = []
    for tool in TOOLS:
        rs = [r for r in results if r.tool == tool]
        if not rs:
            continue
        s = [r for r in rs if not r.compound]
        c = [r for r in rs if r.compound]

        def med(xs):
            return statistics.median(xs) if xs else float("nan")

        rows.append({
            "tool": tool, "singles": len(s), "compounds": len(c),
            "single_frames_free": sum(r.judged.frames_free for r in s),
            "single_path_free": sum(r.judged.path_free for r in s),
            "compound_frames_free": sum(r.judged.frames_free for r in c),
            "compound_path_free": sum(r.judged.path_free for r in c),
            "compound_path_within": sum(r.judged.path_within > 0 for r in c),
            "compound_path_between": sum(r.judged.path_between > 0 for r in c),
            "evenness_single": med([r.judged.evenness for r in s]),
            "evenness_compound": med([r.judged.evenness for r in c]),
            "even_2x_single": sum(r.judged.evenness <= 2.0 for r in s),
            "even_2x_compound": sum(r.judged.evenness <= 2.0 for r in c),
            "snaps_single": sum(r.judged.snap > quality_judge.SNAP for r in s),
            "snaps_compound": sum(r.judged.snap > quality_judge.SNAP for r in c),
            "area_p95_single": (float(np.percentile([r.judged.area_deviation for r in s], 95))
                                if s else float("nan")),
            "area_p95_compound": (float(np.percentile([r.judged.area_deviation for r in c],
                                                      95)) if c else float("nan")),
            "ms_single": med([r.seconds for r in s]) * 1e3,
            "ms_compound": med([r.seconds for r in c]) * 1e3,
            "ms_max": max(r.seconds for r in rs) * 1e3,
        })
    return rows


def _ms(v: float) -> str:
    if not np.isfinite(v):
        return "—"
    return f"{v:.3g}" if v < 1000 else f"{v:,.0f}"


def judged_display(rows: Sequence[dict[str, Any]], versions: dict[str, str] | None = None
                   ) -> list[dict[str, str]]:
    """The summary as the text cells of the published table (the issue's columns)."""
    versions = versions or {}
    out = []
    for r in rows:
        s, c = r["singles"], r["compounds"]
        name = r["tool"] + (f" {versions[r['tool']]}" if r["tool"] in versions else "")
        out.append({
            "": name,
            "single crossing-free: frames": f"{r['single_frames_free']}/{s}",
            "single: whole path": f"{r['single_path_free']}/{s}",
            "compound crossing-free: frames": f"{r['compound_frames_free']}/{c}",
            "compound: whole path, within and between contours":
                f"{r['compound_path_free']}/{c} ({r['compound_path_within']} cross within, "
                f"{r['compound_path_between']} between)",
            "largest step / mean step, median (single · compound)":
                f"{r['evenness_single']:.2f} · {r['evenness_compound']:.2f}",
            "largest step ≤ 2 × mean step (single · compound)":
                f"{r['even_2x_single']}/{s} · {r['even_2x_compound']}/{c}",
            "pairs where one step carries > 25 %":
                f"{r['snaps_single']} of {s} single, {r['snaps_compound']} of {c} compound",
            "area deviation p95 (single · compound)":
                f"{r['area_p95_single']:.0%} · {r['area_p95_compound']:.0%}",
            "time per pair, median ms (single · compound)":
                f"{_ms(r['ms_single'])} · {_ms(r['ms_compound'])}",
        })
    return out


def _mark(j: quality_judge.Judged) -> str:
    if not j.frames_free:
        return "✗"
    return "✓" if j.path_free else "fold"


def pair_details(results: Sequence[Result]) -> str:
    """A markdown table, one line a pair: each tool's verdict (✓ crossing-free along the
    whole path; fold: only between frames; ✗ at a frame), evenness, and auto's choice."""
    tools = [t for t in TOOLS if any(r.tool == t for r in results)]
    by: dict[str, dict[str, Result]] = {}
    for r in results:
        by.setdefault(r.pair, {})[r.tool] = r
    head = ("| pair | " + " | ".join(tools) + " | largest/mean step (" + " · ".join(tools)
            + ") | FD auto chose |")
    lines = [head, "|" + "---|" * (len(tools) + 3)]
    for pair, row in by.items():
        marks = " | ".join(_mark(row[t].judged) if t in row else "—" for t in tools)
        even = " · ".join(f"{row[t].judged.evenness:.2f}" if t in row else "—" for t in tools)
        chose = row["FD auto"].label if "FD auto" in row else ""
        lines.append(f"| {pair} | {marks} | {even} | {chose} |")
    return "\n".join(lines)


JUDGED_NOTES = """
How the judged table is made:

- **Pairs.** Two filled icon sets, the same number of pairs from each: Material Design
  Icons (`@mdi/svg`) and Font Awesome Free solid (`@fortawesome/fontawesome-free`,
  `svgs/solid`). Each icon is read by FD Studio's reader (every filled contour with its
  holes), placed in its artboard (the viewBox, its height 1 box unit), every contour
  resampled to N = 256 by arc length. *Single*: icons of one contour; *compound*: 2 to 6
  contours (holes or several parts). Icons whose prepared contours cross are skipped.
  Both icons of a pair come from one set; the icons of each set in a seeded random order
  (seed 2026 + the set's index), consecutive icons of one kind paired. Q = 20, uniform law.
- **One judge for every tool** (benchmarks/quality_judge.py). *Crossings*: FD Studio's
  counter (`fdstudio.core.quality.crossing_counts`), within each contour and between
  contours; a pair of contours that already meets in a key (in the tool's own layout;
  flubber's `separate` pieces share edges at their key) is not counted between.
  *Frames*: the in-between frames 1 … 19. *Whole path*: a grid 8× finer, t = j/160,
  j = 1 … 159 — FD Studio's settings recomputed at 160 steps (casting's phases ×8, a
  varying cut-off's strength 1/ν² interpolated linearly between frames; frame 8q of the
  grid equals frame q), flubber's and GSAP's interpolators asked at those t. A pair is
  crossing-free when no such frame has a crossing.
- *Steps* (shapely 2): the area of the symmetric difference of two consecutive frames'
  filled regions (even-odd rule over all contours), box units. *Largest step / mean
  step*: per pair, median over pairs, and the pairs where it is at most 2. *One step
  carries > 25 %*: the largest step over the sum of the 20 steps. *Area deviation*: the
  largest |A(q) − ((1 − q/Q)·A(0) + q/Q·A(Q))| over the in-between frames, over the larger
  key area (A: the region's area), 95th percentile over pairs.
- **flubber** (node): single outlines `flubber.interpolate(a, b, {string: false,
  maxSegmentLength: false})`; compound shapes: each shape's contours largest first,
  paired in that order by `interpolateAll`, and when the counts differ the rest handed to
  `separate` (one contour cut into several) or `combine` (several into one); flubber
  makes every ring run one way, so its holes stay holes only under the even-odd rule
  (the judge's).
- **GSAP MorphSVG** (headless Chromium): every contour in one `<path>`, `gsap.to(path,
  {morphSVG: {shape: end, precision: 4}, ease: "none", paused: true})` with MorphSVG's
  defaults (`shapeIndex: "auto"`, `map: "size"`, `type: "linear"`), `tween.progress(t)`
  and the path's `d` at each t; page units 1000 a box, so precision 4 is 1e-7 box.
  The strings are cubic Béziers whose control points lie on their chords (checked), read
  as the polygons of their anchors; one frame a pair is read again by FD Studio's SVG
  reader and compared.
- **FD Studio**: single outlines `match_pair`, then `interpolate(…, "linear")` or
  `auto.choose` (default settings — the path score of docs/math.md §21, `vary_nu` on —
  then v0.2's score, `scoring="frames"`, `vary_nu` off); compound `match_shapes`, then
  `interpolate_matched(…, "linear")` or `compound.choose_matched` (the whole-shape
  choice of `auto.choose_pairs`).
- *Time per pair*: the morph's set-up and its 21 frames in the tool's own runtime (FD
  Studio: the match included, fixed modes the median of 3 runs, auto one run; flubber and
  GSAP: median of 5 after a warm-up, node's and the page's clocks), median over pairs.
"""


def _modes(results: Sequence[Result]) -> str:
    counts: dict[str, int] = {}
    for r in results:
        mode = r.label.split(",")[0].split(" ")[0]
        counts[mode] = counts.get(mode, 0) + 1
    return ", ".join(f"{m} {n}" for m, n in sorted(counts.items(), key=lambda x: -x[1]))


def auto_choices(results: Sequence[Result]) -> str:
    """What FD auto chose on the single pairs, and on those it folds between frames."""
    parts = []
    for tool in TOOLS[3:]:
        s = [r for r in results if r.tool == tool and not r.compound]
        if not s:
            continue
        hidden = [r for r in s if r.judged.frames_free and not r.judged.path_free]
        parts.append(f"{tool} chose, on the {len(s)} single pairs: {_modes(s)}; on the "
                     f"{len(hidden)} crossing-free at the frames but not along the path: "
                     f"{_modes(hidden) or 'none'}")
    return "; ".join(parts) + "." if parts else ""


def judged_facts_text(facts: dict[str, Any], rows: Sequence[dict[str, Any]],
                      results: Sequence[Result] = ()) -> str:
    """What a run found beside the table: skipped icons, checks, versions, times, and
    what auto chose."""
    parts = []
    sk = facts["skipped"]
    parts.append("Icons skipped: " + "; ".join(
        f"{name} {v['unreadable']} unreadable, {v['crosses']} crossing, "
        f"{v['too many contours']} with more than {quality_icons.MAX_CONTOURS} contours"
        for name, v in sk.items()) + ".")
    parts.append(f"Pairs: {facts['singles']} single, {facts['compounds']} compound; "
                 f"icons read in {facts['load_seconds']:.0f} s; FD Studio's rows "
                 f"{facts['fd_seconds']:.0f} s (serial); FD Studio's fine grid equals its "
                 f"frames at every 8th step to {facts['fd_fine_mismatch']:.1e}.")
    slow = ", ".join(f"{r['tool']} {_ms(r['ms_max'])} ms" for r in rows)
    parts.append(f"Slowest pair: {slow}.")
    for name, info in facts["peers"].items():
        if "error" in info:
            parts.append(f"{name}: not run ({info['error']}).")
            continue
        text = f"{name} {info['version']}: {info['seconds']:.0f} s with its start-up"
        if "checks" in info:
            ch = info["checks"]
            text += (f"; control points at most {ch['bend']:.1e} box from their chords, "
                     f"closing gaps at most {ch['gap']:.1e}; FD Studio's SVG reader puts "
                     f"the middle frame's outline within {ch['reader']:.1e} box of the "
                     "parsed anchors")
        parts.append(text + ".")
    choices = auto_choices(results)
    if choices:
        parts.append(choices)
    return "\n\n".join(parts)
