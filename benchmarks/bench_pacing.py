"""Even pacing (docs/math.md §20): what the visual clock costs a segment, and its evenness.

Run on its own (``python benchmarks/bench_pacing.py``) it prints a table of medians;
``benchmarks/run.py pacing`` also finds it (``run()`` returns the rows). ``BENCH_QUICK=1``
runs fewer repeats.
"""

from __future__ import annotations

import dataclasses
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from fdstudio import core  # noqa: E402
from fdstudio.core import pacing  # noqa: E402
from fdstudio.core import quality as qual  # noqa: E402
from fdstudio.core.sequences import fixed_frames  # noqa: E402
from fdstudio.io.project import load_project  # noqa: E402
from fdstudio.resources import resource_path  # noqa: E402

TITLE = "Even pacing: the visual clock of a segment (docs/math.md §20)"
NOTES = """
How to read these rows:

- *ours* is the segment's frames with `pacing="visual"`, *baseline* the same segment with
  the paper's clock (`pacing="descriptor"`), interleaved in one process; *ratio* is ours
  over baseline. Visual pacing computes the path at 8·Q steps and measures each fine step
  with shapely (the symmetric difference of the filled regions), so it costs one fine-grid
  path plus 8·Q overlays of the outline.
- *share* is the largest step as a share of the whole visual change, measured frame to
  frame (1/Q is even: 5 % at Q = 20): baseline → ours.
- The *parts* rows split visual pacing of the N = 256 casting pair: the fine path alone
  (the engine at 8·Q steps), the regions (shapely polygons, made valid where needed), and
  the symmetric differences.
- *quality* is the timeline's quality figures (area, perimeter, crossings, progress) with
  and without the visual steps the step plot's "largest" reads.
- Compound rows render a bundled example's whole animation (`Animation.frames()`), every
  segment on the uniform law, with each clock.
"""

QUICK = os.environ.get("BENCH_QUICK") == "1"
Q = 20


def _reps(n: int) -> int:
    return max(3, n // 4) if QUICK else n


def timed(*fns, repeats: int) -> list[float]:
    """Median seconds of each of ``fns``, called in turn ``repeats`` times (interleaved)."""
    for f in fns:  # warm up: imports (shapely), caches
        f()
    samples: list[list[float]] = [[] for _ in fns]
    for _ in range(repeats):
        for i, f in enumerate(fns):
            t0 = time.perf_counter()
            f()
            samples[i].append(time.perf_counter() - t0)
    return [statistics.median(s) for s in samples]


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms"


def row(name, ours, baseline, share="", note="") -> dict[str, str]:
    ratio = f"{ours / baseline:.3g}×" if baseline else ""
    return {"benchmark": name, "ours": ms(ours), "baseline": ms(baseline) if baseline else "",
            "ratio": ratio, "share": share, "note": note}


def _share(a, b, offsets=None, holes=None) -> str:
    return (f"{100 * pacing.largest_step_share(a, offsets, holes):.1f} % → "
            f"{100 * pacing.largest_step_share(b, offsets, holes):.1f} %")


def bench_single(mode: str, a: str, b: str, **opts) -> dict[str, str]:
    za, zb = core.match_pair(core.preset(a, 256), core.preset(b, 256))

    def visual():
        return core.interpolate(za, zb, Q, mode, pacing="visual", **opts)

    def descriptor():
        return core.interpolate(za, zb, Q, mode, **opts)

    t_vis, t_desc = timed(visual, descriptor, repeats=_reps(20))
    label = ", ".join(f"{k}={v}" for k, v in opts.items())
    return row(f"single N = 256, Q = 20: {a} → {b}, {mode}" + (f" ({label})" if label else ""),
               t_vis, t_desc, _share(descriptor(), visual()))


def bench_parts() -> list[dict[str, str]]:
    za, zb = core.match_pair(core.preset("circle", 256), core.preset("star:5", 256))
    cast = {"mode": "cast", "law": "uniform", "nu": 4}
    fo = pacing.fine_options(cast, Q)
    mode = fo.pop("mode")
    fine = fixed_frames(za, zb, pacing.FINE * Q, mode, **fo)
    regions = pacing.regions(fine)

    def path():
        return fixed_frames(za, zb, pacing.FINE * Q, mode, **fo)

    def make_regions():
        return pacing.regions(fine)

    def overlays():
        return pacing._symmetric_areas(regions[:-1], regions[1:])

    def steps():
        return pacing.visual_steps(fine)

    t_path, t_reg, t_ov, t_steps = timed(path, make_regions, overlays, steps,
                                         repeats=_reps(20))
    return [row("parts: the fine path (8·Q = 160 steps)", t_path, 0.0),
            row("parts: the regions (161 frames)", t_reg, 0.0),
            row("parts: 160 symmetric differences", t_ov, 0.0,
                note="every step; visual_steps skips those that are rounding"),
            row("parts: visual_steps (regions + the steps that move)", t_steps, 0.0)]


def bench_quality() -> dict[str, str]:
    za, zb = core.match_pair(core.preset("star:5", 256), core.preset("heart", 256))
    z = core.interpolate(za, zb, Q, "hfs")
    with_visual, without = timed(lambda: qual.frame_quality(z, visual=True),
                                 lambda: qual.frame_quality(z), repeats=_reps(20))
    return row("quality figures of N = 256, Q = 20 with the visual steps", with_visual,
               without)


def bench_example(name: str) -> dict[str, str]:
    state = load_project(resource_path("examples") / f"{name}.fdstudio")
    anim = state.animation()
    anim = dataclasses.replace(anim, segments=tuple(s.replace(law="uniform")
                                                    for s in anim.segments))
    paced = dataclasses.replace(anim, segments=tuple(s.replace(pacing="visual")
                                                     for s in anim.segments))
    t_vis, t_desc = timed(paced.frames, anim.frames, repeats=_reps(12))
    fs, fp = anim.frames(), paced.frames()
    modes = "/".join(s.mode for s in anim.segments)
    return row(f"example {name} ({len(fs.holes)} contours, N = {fs.frames.shape[1]}, "
               f"{fs.frames.shape[0]} frames, {modes})", t_vis, t_desc,
               _share(fs.frames, fp.frames, fs.offsets, fs.holes))


def run() -> list[dict[str, str]]:
    rows = [
        bench_single("cast", "circle", "star:5", law="uniform", nu=4),
        bench_single("cast", "star:5", "heart", law="uniform", nu=4),
        bench_single("hfs", "star:5", "heart", law="uniform"),
        bench_single("linear", "star:5", "heart", law="uniform"),
        *bench_parts(),
        bench_quality(),
        bench_example("compound-B-to-8"),
        bench_example("compound-two-blobs-to-one"),
        bench_example("compound-Hi-to-Oh"),
    ]
    return rows


if __name__ == "__main__":
    out = run()
    cols = list(out[0])
    print(" | ".join(cols))
    for r in out:
        print(" | ".join(str(r[c]) for c in cols))
