"""Scale: a 500-contour key, a 100-key chain and a 65,536-vertex outline (issue 22 §8).

Three large projects, each opened, scrubbed and edited as bench_keys does it for a
10-key loop: *open* is File ▸ Open in the real main window until the first frame is
shown, *scrub* is ``document.set_frame(q)`` + ``processEvents`` against a bare
``PlotWidget`` repaint of the same frame, *edit one key* is one ``SetShapeCommand`` and
``document.sequence()`` with the segments recomputed counted by ``KeyChain.computed``.

Run on its own (``python benchmarks/bench_scale.py``) it prints a table of medians;
``benchmarks/run.py`` also finds it (``run()`` returns the rows). ``BENCH_QUICK=1`` runs
fewer repeats.
"""

from __future__ import annotations

import gc
import inspect
import json
import os
import random
import shutil
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from fdstudio.core import MorphSettings, preset  # noqa: E402
from fdstudio.io.project import read_project, save_project  # noqa: E402

TITLE = "Scale: large projects opened, scrubbed and edited (issue 22 §8)"
_NOTES = """
How to read these rows:

- The projects. *500 contours*: 4 keys (3 segments), each a compound shape of 500
  separate outer contours (stars of 3–7 points on a 23 × 22 grid, no holes) of 100
  vertices, 50 000 vertices a key. *100 keys*: 100 single-contour keys (99 segments) of
  2000 vertices (star, heart, circle, hexagon … in turn, rescaled). *65 536 vertices*: two
  single-contour keys (a star and a heart), no loop — a version-1 document: a two-key
  `KeyChain` under the paper's rules (`match_pair` + `interpolate` bit for bit). Every
  segment HFS, linear law r = 3, Q = 24 a segment; the frames are 73 × 50 000, 2377 × 2000
  and 25 × 65 536 complex128 (58, 76 and 26 MB). Each project is written once with
  `io.project.save_project` (its size in the row).
- *Open*: `ProjectFiles.open_path` — what File ▸ Open does once a file is chosen:
  `io.project.read_project` (read, parsed, validated) then `Document.load_state`, whose
  signals redraw every pane — in the real main window (offscreen, 1400 × 900), until the
  `FrameStore` (the frames every view reads, computed in its worker thread) has frames
  and the events are processed, so the first frame is painted. The store's worker
  computes the segment under the playhead first and the onion skin draws its frame at
  once (`FrameStore.first_frames_ready`); the other segments follow (the note says when
  every frame was there). The note splits the time: *read* (read_project, timed inside
  the open), *load* (load_state and the panes' handlers: the spectrum editor asks for the
  current pair, so the key chain is matched here, in the GUI thread) and *frames*
  (waiting for the worker: the current segment's frames, and the first paint of the
  window, which competes with the worker for the GIL). *Baseline*: `json.loads` of the
  file's bytes in the same run (parsing alone, no validation, no shapes). The store's
  quality curves (the timeline's plots) come after the first frame: the next row times
  them once, from the first open; in the later opens they are held back until the frame
  is painted and given from a memo (the same frames, the same curves), so no open queues
  behind the one before in the store's one worker thread.
- *Scrub*: as bench_keys (same baseline): one step is `document.set_frame(q)`
  then `processEvents` in the window; the baseline, a bare pyqtgraph `PlotWidget` given
  frame q (`setData` of every vertex as one curve + paint), in blocks of 10 steps
  alternating with the window's (`BLOCK`: step by step, each evicted the other's data
  from the CPU caches, ~3 ms a step on both). Rows: random
  frames, and every step in the next segment (no next segment in the two-key project); a
  row stops after 5 s (at least 10 steps). The segment under the playhead becomes current
  once it rests (`keys.REST_MS` = 150 ms): a step slower than that would let the rest
  timer fire inside the next paint (the steps or the baseline's), so each step cancels
  it; that switch (curve and spectrum editors, settings row, their paint) is timed in a
  row of its own.
- *Edit one key*: a Document with the project loaded and every frame computed (no
  window); one `SetShapeCommand` on a middle key (one vertex moved, a new shape each
  time) then `document.sequence()`. The segments recomputed are those whose frames are
  new arrays after the edit (the edit forks the chain, `KeyChain.computed` carried over,
  so its increase no longer tells; a pair of outlines is matched afresh: its one
  segment).
  *Baseline*: the same state loaded into a fresh Document and every frame computed
  (matching included). Both times include assembling every frame. *Contours changed*: the
  key given one contour fewer (500 → 499) or one more (a small circle beside the outline),
  through `SetKeyCommand`: the chain is matched again and every segment recomputed (timed
  once).
- Targets (issue 22 §8): scrub ≤ 16 ms a frame (median), open ≤ 1 s, an edit of one key
  that keeps its contours recomputes only its two segments.
- Where the time went (cProfile and per-item paint timing, before the scale branch). Scrub,
  500 contours: one paint of the curve editor per step, in which the neighbour keys'
  ghost (a dotted, antialiased 1.2-px stroke of 2 × 50 000 vertices) took ~90 ms and
  the current frame (a 2.5-px pen over 50 500 vertices, not thinned for a compound
  frame) ~50 ms, though neither needs redrawing: the ghost and the pair's outlines,
  fills and markers now come from a device-coordinate cache, the current frame is
  clipped and thinned on screen contour by contour (~27 000 of 50 500 vertices kept at
  1 px). 100 keys: the timeline plots repaint their 4 × 98 key lines near the playhead
  (one Python `InfiniteLine.paint` each, ~20 ms a step; a cache does not stop it) and
  replayed all eight axis pictures (the left axis draws the grid across the plot; now
  cached). 65 536 vertices: the axes again (~6-15 ms), the rest near the baseline. Open,
  500 contours (3.6 s): read 0.94 s (json 0.37, `_shape` per contour 0.30, `core.Shape`
  0.20), load 1.6 s (the key chain matched in the GUI thread: `match_chain` 0.79 s, of
  which `core.clean` 8000 times — every contour cleaned four times between the file and
  the chain — 0.63 s, and `Shape.from_layout` once more 0.26 s), frames 1.05 s (all
  three segments before the first frame).
- Round 2 (the scale2 branch). Open, 500 contours: every contour is cleaned once —
  `core.Shape` checks all its contours at once (`core.shape.is_clean`: a few array
  operations) and skips `core.clean` when it would change nothing, orients them from one
  summation of their areas, a `Key` keeps the `Shape` it was built from, and a project's
  key is parsed as one array (`io.project.schema._shapes`, contour by contour only when
  something is wrong, so every refusal keeps its message): `state_v2` 0.72 → 0.16 s
  (profiled). What is left: `json.loads` (~0.33 s) and the key chain's matching, still
  in the GUI thread at load (`match_chain` ~0.6 s: `match_pair` per contour and
  `match_contours`, in `core.keyframes`/`core.matching`/`core.curves`), asked first by
  the status bar's D. Scrub, 100 keys: the timeline's 4 × 98 key lines are one item a
  plot (`ui.timeline.key_lines.KeyLines`, one `drawLines`), the scrubber's 100 key
  markers one cached path (the groove's geometry was asked once per key, ~15 ms a
  paint), and the plots' quality curves and bars are cached in device coordinates
  (the cache set on a `PlotDataItem`'s curve: the 2 px curves of 2377 frames were
  repainted as thousands of line segments, ~2 ms each, 5 a step). Scrub, 500 contours:
  what is left is the curve editor's current frame (`ui.overlays.onion`: clipping and
  thinning 50 500 vertices, `ui.items.contours.thinned`, and one 2.5 px `drawLines`,
  ~12 ms a step).
- Round 3 (the scrub branch). Scrub, 500 contours: the onion skin remembers, per frame
  index, what it drew of a frame (`ui.items.memo.FrameMemo`, at most 96 frames, forgotten
  on new frames, a new layout or any change of the view's size or transform): the
  current frame's clipped and thinned on-screen polyline (~2.5 ms of numpy a first
  visit) and each ghost's painter path (`MemoPathCurve`: `arrayToQPath` ~0.4 ms a ghost);
  `closed_contours` + `thinned` of every step are one gather by indices computed once per
  layout, and `visible_polyline` skips the clipping passes for edges nothing lies beyond.
  Same pixels (the same vertices drawn). Profiled, a revisited step is ~14 ms of which
  the curve editor's paint is most: the current frame's 2.5 px `drawLines` (~3 ms), the
  ghosts' `drawPath` (~1 ms), the views' own paint and blits (~3 ms), bounding rects
  (~1 ms). Interleaved in one process (main's overlay against this one's on the same
  window, 30 random steps): 14.4 → 12.3 ms and 15.0 → 11.9 ms (bare repaint ~11 ms).
- Round 4. Open, 500 contours: the project's JSON is parsed by orjson where it reads it as
  json does (`io.project.schema._fast_loads`: json.loads ~0.28 s → ~0.07 s with the
  collector off), and each key's contours are aligned to their partners together
  (`core.curves.matched_ends`: the orientation, centring and FFT cross-correlation of
  every contour of one N on one 2-D array, bit for bit `matched_end`'s; the key chain's
  alignment 0.25 → ~0.03 s, profiled). The window runs as `fdstudio.launch` runs it:
  Python's cycle collector switched off and run from the event loop
  (`ui.collector.GarbageCollector`) — before, the bench's opens paid collections the app
  does not make inside the open. Scrub: what is left of a first visit is the current
  frame's clipping and thinning and the ghosts' paths (~3–5 ms a step over the bare
  repaint); once the playhead rests (`ui.overlays.onion.PREFILL_REST_MS`) the overlay
  draws the frames nearest it ahead, in slices of a few ms, so a scrub that starts later
  finds them made: the last scrub row rests 1 s before its steps. Every row starts from
  no memo (`OnionSkinOverlay.forget`).
- Round 5 (scrub, 500 contours). Each step's "frame q/Q" label asked the transport row's
  layout to be set up again (`QLabel.setText` → `updateGeometry`), and the tab widget
  that holds the row in its corner then repainted all of itself: 8 tool buttons, the tab
  bar, the check box, every timeline plot (~1.4 ms a step, every row). The label's size
  is now fixed to fit the widest q of the current Q (`ui.timeline.pane._FrameLabel`), so
  only the label repaints. A first visit's clipping and thinning picks the same vertices
  with less work (`ui.items.screen`: no gathers while nothing is clipped, only the
  places a `drop_flat` pass looks at computed, `np.compress` for masks, `to_pixels`
  without the zero products of a view that does not rotate): ~1.9 → ~0.9 ms (warm
  caches). What is left of a first visit: that thinning (~1.5 ms with cold caches) and
  ~0.4 ms for each new ghost path (`QDataStream >> QPainterPath` in `arrayToQPath`).
  Three runs of the 500-contour case, ours/bare (ms): random 14.0/10.7, 15.7/11.7,
  12.4/8.88 → 10.0/8.70, 10.5/9.08, 11.0/9.75; next segment 14.2/10.3, 15.6/11.4,
  14.3/10.4 → 10.9/9.27, 11.0/9.12, 11.7/9.80; after a rest 9.40/8.64, 12.4/11.6,
  11.5/9.65 → 9.48/9.39, 9.17/9.13, 9.75/9.55 (median ratios 1.34, 1.38, 1.09 →
  1.15, 1.19, 1.01).
"""

NOTES = _NOTES  # run() adds how busy the machine was
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
Q = 24
SETTINGS = MorphSettings(mode="hfs", frames=Q, law="linear", ratio=3.0)
SCRUB_LIMIT = 0.016
OPEN_LIMIT = 1.0
#: A scrub row stops after this long (at least MIN_STEPS steps): a 500-contour frame
#: takes a good part of a second.
SCRUB_BUDGET_S = 3.0 if QUICK else 5.0
#: The rest before the last scrub row: what the playhead's rest lets the onion skin draw
#: ahead (``ui.overlays.onion.PREFILL_REST_MS``, then slices of a few ms).
REST_S = 1.0
MIN_STEPS = 10
#: Scrub steps and baseline repaints alternate in blocks of this many steps (the same
#: frames): alternating step by step, each window's 50 000-vertex repaint evicted the
#: other's data from the CPU caches and added ~3 ms to both (measured: 500 contours,
#: 15.7 ms interleaved against 12.4 ms alone, the same revisited frames).
BLOCK = 10


def _log(what: str, t0: float) -> None:
    print(f"  {what} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr, flush=True)


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms"


def sec(seconds: float) -> str:
    return f"{seconds:.3g} s"


def row(name, ours, baseline, ratio, target="", met="", note="") -> dict[str, str]:
    return {"benchmark": name, "ours": ours, "baseline": baseline, "ratio": ratio,
            "target": target, "met": met, "note": note}


def timed(*fns, repeats: int) -> list[float]:
    """Median seconds of each function, the runs interleaved (a, b, a, b, …)."""
    samples: list[list[float]] = [[] for _ in fns]
    gc.collect()
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            result = fn()
            samples[i].append(time.perf_counter() - t0)
            del result
    return [statistics.median(s) for s in samples]


# -- the projects ----------------------------------------------------------------------
def blobs(count: int, n: int, seed: int) -> list[np.ndarray]:
    """``count`` separate star-like contours of ``n`` vertices on a jittered grid."""
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(count)))
    out = []
    for k in range(count):
        c = (k % side) * 3.0 + 1j * (k // side) * 3.0 + 0.3 * (rng.random() + 1j * rng.random())
        z = preset(f"star:{3 + k % 5}:{0.4 + 0.4 * rng.random():.3f}", n)
        out.append(c + (0.6 + 0.4 * rng.random()) * z * np.exp(1j * rng.random() * 6))
    return out


def _state(keys: list[list[np.ndarray]]) -> dict:
    return {"keys": [{"contours": cs, "holes": (False,) * len(cs), "frame": Q * k}
                     for k, cs in enumerate(keys)],
            "segments": [{"settings": SETTINGS, "pairs": [], "pins": []}] * (len(keys) - 1),
            "loop": False, "current_key": 0, "active": "start", "frame": 0,
            "selected_k": 2, "view": {}}


def compound_keys() -> list[list[np.ndarray]]:
    return [blobs(500, 100, seed) for seed in (1, 2, 3, 4)]


def chain_keys() -> list[list[np.ndarray]]:
    specs = ["star:5", "heart", "circle", "polygon:6", "star:7", "fig1c"]
    rng = np.random.default_rng(13)
    return [[preset(specs[k % len(specs)], 2000) * (1 + 0.2 * rng.random())]
            for k in range(100)]


def outline_keys() -> list[list[np.ndarray]]:
    return [[preset("star:5", 65_536)], [preset("heart", 65_536)]]


def _fewer_contours(contours: list[np.ndarray]) -> tuple[list[np.ndarray], tuple[bool, ...]]:
    return contours[:-1], (False,) * (len(contours) - 1)


def _one_more_contour(contours: list[np.ndarray]) -> tuple[list[np.ndarray], tuple[bool, ...]]:
    z = contours[0]
    far = complex(z.real.max() + 1.0, 0.0)
    return contours + [far + 0.2 * preset("circle", 64)], (False,) * (len(contours) + 1)


@dataclass
class Case:
    label: str  # what the rows name
    keys: Callable[[], list[list[np.ndarray]]]
    edit_key: int  # the key edited (a middle one where there is one)
    recontour: Callable  # contours → (contours, holes) with another contour count
    recontour_label: str


CASES = (
    Case("500 contours x 100 vertices (4 keys)", compound_keys, 1, _fewer_contours,
         "500 -> 499 contours"),
    Case("100 keys x 2000 vertices", chain_keys, 50, _one_more_contour,
         "1 -> 2 contours"),
    Case("one outline of 65,536 vertices (2 keys)", outline_keys, 1, _one_more_contour,
         "1 -> 2 contours"),
)


# -- open ------------------------------------------------------------------------------
class QualityGate:
    """The FrameStore's quality curves, held back until an open's timing is over.

    The store's worker computes the quality curves right after the frames (the first
    frame is shown before them); a compound project's take long (tens of seconds for
    500 contours), and the next open's frames would queue behind them in the store's
    one worker thread. Installed in place of ``fdstudio.model.frames.sequence_quality``:
    in the worker it waits for :meth:`release`, then computes the curves of frames not
    seen before and gives those of frames already seen (the same bytes) from a memo.
    In the GUI thread (small sequences) it computes at once.
    """

    def __init__(self, real) -> None:
        import threading

        self.real = real
        self._main = threading.main_thread
        self._current = threading.current_thread
        self._open = threading.Event()
        self._memo: dict = {}

    def __call__(self, z, layout=None, *more):
        if self._current() is self._main():
            return self.real(z, layout, *more)
        import hashlib

        self._open.wait()
        digest = hashlib.blake2b(np.ascontiguousarray(z).view(np.uint8), digest_size=16)
        if layout is not None:
            digest.update(np.asarray(layout[0]).tobytes() + repr(layout[1]).encode())
        key = (z.shape, digest.digest(), more)
        if key not in self._memo:
            self._memo[key] = self.real(z, layout, *more)
        return self._memo[key]

    def hold(self) -> None:
        self._open.clear()

    def release(self) -> None:
        self._open.set()

    def clear(self) -> None:
        self._memo.clear()


def _await_frames(app, store, first: bool = False) -> None:
    """Until every frame is computed (``first``: until the current frame is — the
    store's worker computes the segment under the playhead first) and painted."""
    def ready() -> bool:
        if first:
            return store.frame(store.document.frame) is not None
        return store.frames() is not None

    while not ready():
        if store.error():
            raise RuntimeError(f"the frames failed: {store.error()}")
        app.processEvents()
        time.sleep(0.0005)
    app.processEvents()  # the frame painted


def bench_open(app, win, store, gate: QualityGate, case: Case, path: Path,
               size: int) -> list[dict[str, str]]:
    import fdstudio.ui.project_files as project_files

    reads: list[float] = []
    real_read = project_files.read_project

    def read_timed(p):  # what the window's read costs, inside the open
        t0 = time.perf_counter()
        try:
            return real_read(p)
        finally:
            reads.append(time.perf_counter() - t0)

    runs = 2 if QUICK else 3
    totals, loads, waits, alls = [], [], [], []
    t_quality = float("nan")
    gate.clear()
    project_files.read_project = read_timed
    try:
        for run in range(runs):
            gate.hold()
            gc.collect()
            t0 = time.perf_counter()
            assert win.files.open_path(path, ask=False)
            t1 = time.perf_counter()
            _await_frames(app, store, first=True)
            t2 = time.perf_counter()
            _await_frames(app, store)  # and the other segments' frames
            alls.append(time.perf_counter() - t0)
            totals.append(t2 - t0)
            loads.append(t1 - t0 - reads[-1])
            waits.append(t2 - t1)
            gate.release()
            t3 = time.perf_counter()
            store.wait(600)
            if run == 0:  # computed for real once; the later runs' come from the memo
                t_quality = time.perf_counter() - t3
    finally:
        project_files.read_project = real_read
        gate.release()
    data = path.read_bytes()
    (t_json,) = timed(lambda: json.loads(data), repeats=runs)
    med = statistics.median(totals)
    shape = store.frames().shape
    return [
        row(f"open {case.label} ({size / 1e6:.1f} MB file) in the main window until the "
            "first frame is painted, vs json.loads of the file", sec(med), sec(t_json),
            f"{med / t_json:.1f}x", "≤ 1 s", "yes" if med <= OPEN_LIMIT else "no",
            f"median of {runs}: read {sec(statistics.median(reads))}, load "
            f"{sec(statistics.median(loads))}, frames {sec(statistics.median(waits))} "
            f"({'the current segment first' if doc_segments(store) > 1 else 'its one segment'}"
            f"; all {shape[0]} x {shape[1]} at {sec(statistics.median(alls))})"),
        row(f"then the quality curves of {case.label} (the timeline's plots), in the "
            "store's worker", sec(t_quality), "", "", "report", "",
            "after the first frame; timed once"),
    ]


def doc_segments(store) -> int:
    return int(store.document.segment_count())


# -- scrub -----------------------------------------------------------------------------
def bench_scrub(app, win, doc, store, bare, bare_curve, case: Case) -> list[dict[str, str]]:
    follower = win.timeline.keys.follower
    frames = store.frames()
    total = frames.shape[0]
    segs = doc.segment_count()

    def scrub(q: int) -> float:
        t0 = time.perf_counter()
        doc.set_frame(q)
        # a step slower than REST_MS would let the rest timer make the segment switch
        # inside this paint or the baseline's: held back, it is the row of its own
        follower.cancel()
        app.processEvents()
        return time.perf_counter() - t0

    def baseline(q: int) -> float:
        z = frames[q]
        t0 = time.perf_counter()
        bare_curve.setData(z.real, z.imag)
        app.processEvents()
        return time.perf_counter() - t0

    onion = win.overlays["onion"]

    def rest(seconds: float) -> None:  # the playhead left alone: the event loop runs
        t_end = time.perf_counter() + seconds
        while time.perf_counter() < t_end:
            app.processEvents()
            time.sleep(0.002)

    rng = random.Random(22)
    for q in (1, total // 2, total - 2):  # warm-up
        scrub(q)
        baseline(q)
    follower.flush()
    steps = 20 if QUICK else 60
    cases = [("random frames", [rng.randrange(0, total) for _ in range(steps)], False)]
    if segs > 1:
        cases.append(("every step in the next segment",
                      [((i + 1) * Q + rng.randrange(1, Q)) % (total - 1)
                       for i in range(steps)], False))
    cases.append((f"random frames after a rest of {REST_S:g} s",
                  [rng.randrange(0, total) for _ in range(steps)], True))
    rows = []
    for label, qs, rested in cases:
        onion.forget()  # nothing drawn before: each row starts from no memo
        scrub(qs[0])
        follower.flush()
        if rested:
            rest(REST_S)
        remembered = onion.remembered()
        ours, base, crossed = [], [], 0
        t_end = time.perf_counter() + SCRUB_BUDGET_S
        for b0 in range(0, len(qs), BLOCK):
            if b0 >= MIN_STEPS and time.perf_counter() > t_end:
                break  # a slow case: fewer steps, the count in the note
            block = qs[b0:b0 + BLOCK]
            for q in block:
                crossed += doc.segment_at(q) != doc.segment_at(doc.frame)
                ours.append(scrub(q))
            base.extend(baseline(q) for q in block)
        follower.flush()
        med, bmed = statistics.median(ours), statistics.median(base)
        rows.append(row(f"scrub {case.label} in the main window, {label}, vs a bare "
                        "PlotWidget repaint", ms(med), ms(bmed), f"{med / bmed:.1f}x",
                        "≤ 16 ms a frame", "yes" if med <= SCRUB_LIMIT else "no",
                        f"median of {len(ours)} steps ({crossed} crossing a boundary) of "
                        f"{total} frames, p90 {ms(float(np.percentile(ours, 90)))}"
                        + (f"; {remembered} frames drawn ahead while it rested"
                           if rested else "")))
    if segs > 1:
        rests = []
        t_end = time.perf_counter() + SCRUB_BUDGET_S
        for i in range(4 if QUICK else 8):
            if i >= 3 and time.perf_counter() > t_end:
                break
            q = ((doc.current_segment + 1 + i % (segs - 1)) % segs) * Q + Q // 2
            doc.set_frame(q)
            follower.cancel()  # however long the paint, the switch waits for flush()
            app.processEvents()
            t0 = time.perf_counter()
            changed = follower.flush()
            app.processEvents()
            rests.append(time.perf_counter() - t0)
            assert changed and doc.current_segment == doc.segment_at(q)
        rows.append(row(f"the segment switch once the playhead rests ({case.label}): curve "
                        "and spectrum editors, settings and their paint",
                        ms(statistics.median(rests)), "", "", "report", "",
                        f"median of {len(rests)} switches, p90 "
                        f"{ms(float(np.percentile(rests, 90)))}"))
    return rows


# -- edit one key ----------------------------------------------------------------------
def bench_edit(case: Case, state: dict) -> list[dict[str, str]]:
    from fdstudio.model import Document
    from fdstudio.model.commands import SetShapeCommand
    from fdstudio.model.key_commands import SetKeyCommand
    from fdstudio.model.keyframes import Key

    doc = Document()
    doc.load_state(state)
    doc.sequence()
    k = case.edit_key
    doc.set_current_key(k)
    which = doc.active  # "end" for the last key of an open animation
    assert doc.key_index(which) == k
    segs = doc.segment_count()
    counts: list[int] = []
    step = [0]

    def recomputed(before) -> int:
        # the segments whose frames are not the arrays they were: an edit forks the chain
        # (its ``computed`` count carried over), a pair of outlines is matched afresh
        old_frames = before[0]._cache
        new_frames = doc.key_chain()._cache
        return sum(1 for i, z in enumerate(new_frames)
                   if i >= len(old_frames) or z is not old_frames[i])

    def edit():
        z = np.array(doc.shape(which))
        step[0] += 1
        z[7] += 1e-3 * (1 if step[0] % 2 else -1)  # a new shape each time (no memo hit)
        z[11] += 1e-4 * step[0]
        chain = doc.key_chain()
        before = (chain, chain.computed)
        doc.undo_stack.push(SetShapeCommand(doc, which, z, "Move vertex"))
        out = doc.sequence()
        counts.append(recomputed(before))
        return out

    full_counts: list[int] = []

    def full():
        fresh = Document()
        fresh.load_state(state)
        out = fresh.sequence()
        chain = fresh.key_chain()
        full_counts.append(chain.computed)
        return out

    reps = 2 if QUICK else 3
    edit()  # warm-up
    t_edit, t_full = timed(edit, full, repeats=reps)
    want = min(2, segs)
    ok = set(counts) == {want}
    rows = [row(f"edit one key of {case.label} (key {k}, one vertex moved, contours kept) vs "
                "full recompute", ms(t_edit), ms(t_full), f"{t_full / t_edit:.1f}x faster",
                f"{want} segment{'s' * (want > 1)} of {segs}", "yes" if ok else "no",
                f"segments recomputed per edit: {sorted(set(counts))}, per full: "
                f"{sorted(set(full_counts))}"
                + ("; a pair of outlines: matched afresh, its one segment" if segs == 1
                   else ""))]
    # another contour count: the chain is matched again, every segment recomputed
    contours, holes = case.recontour([np.array(c) for c in doc.key(k).contours()])
    old_chain = doc.key_chain()
    gc.collect()
    t0 = time.perf_counter()
    doc.undo_stack.push(SetKeyCommand(doc, k, Key.from_contours(contours, holes),
                                      "Change contours"))
    doc.sequence()
    t_re = time.perf_counter() - t0
    chain = doc.key_chain()
    rematched = chain is not old_chain
    count = chain.computed if rematched else 0
    rows.append(row(f"edit one key of {case.label}, its contours changed "
                    f"({case.recontour_label}): the chain matched again", ms(t_re), ms(t_full),
                    f"{t_re / t_full:.2f}x the full recompute",
                    f"all {segs} segments" if segs > 1 else "its 1 segment",
                    "yes" if rematched and count == segs else "no",
                    f"timed once; a new KeyChain: {'yes' if rematched else 'no'}, segments "
                    f"computed {count} of {segs}"))
    doc.deleteLater()
    return rows


def _load() -> float:
    try:
        return os.getloadavg()[0]
    except (AttributeError, OSError):
        return float("nan")


def _note_load(before: float) -> None:
    """Say how busy the machine was during this module's run (run.py prints NOTES after
    ``run()``): these absolute times move with the load, the ratios less."""
    global NOTES
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    NOTES = inspect.cleandoc(_NOTES) + (
        f"\n\nThis run: load average (1 min) {before:.2f} at the start, {_load():.2f} at "
        f"the end, on {cores} cores.")


# -- the run ---------------------------------------------------------------------------
def run() -> list[dict[str, str]]:
    import pyqtgraph as pg
    from PySide6.QtCore import QCoreApplication, QEvent, QSettings, QStandardPaths

    import fdstudio.model.frames as frames_module
    from fdstudio.io.qt_offscreen import ensure_gui_app
    from fdstudio.model import Document
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.main_window import MainWindow

    app = ensure_gui_app()
    from fdstudio.ui.collector import GarbageCollector

    # as fdstudio.launch runs the window: cycles collected from the event loop
    collector = GarbageCollector(app)
    QStandardPaths.setTestModeEnabled(True)
    scratch = Path(tempfile.mkdtemp(prefix="bench_scale_"))
    doc = Document()
    win = MainWindow(doc, settings=QSettings(str(scratch / "s.ini"), QSettings.Format.IniFormat),
                     autosave_path=scratch / "autosave.fdstudio")
    win.resize(1400, 900)
    win.show()
    gate = QualityGate(frames_module.sequence_quality)
    gate.release()
    frames_module.sequence_quality = gate
    store = frame_store(doc)
    store.wait(60)
    bare = pg.PlotWidget()
    bare.resize(640, 560)
    bare_curve = bare.plot()
    bare.show()
    for _ in range(10):
        app.processEvents()
    rows: list[dict[str, str]] = []
    load_before = _load()
    t0 = time.perf_counter()
    try:
        for case in CASES:
            state = _state(case.keys())
            path = scratch / "scale.fdstudio"
            save_project(path, state)
            size = path.stat().st_size
            _log(f"{case.label}: written", t0)
            rows.extend(bench_open(app, win, store, gate, case, path, size))
            _log("opened", t0)
            rows.extend(bench_scrub(app, win, doc, store, bare, bare_curve, case))
            _log("scrubbed", t0)
            rows.extend(bench_edit(case, read_project(path)[0]))
            _log("edited", t0)
            path.unlink()
            gc.collect()
    finally:
        frames_module.sequence_quality = gate.real
        collector.stop()  # the later modules run with the interpreter's own collection
        _note_load(load_before)
        win.close()
        bare.close()
        for obj in (win, bare, doc):  # the later modules start without them
            obj.deleteLater()
        QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
        gc.collect()
        shutil.rmtree(scratch, ignore_errors=True)
    return rows


if __name__ == "__main__":
    rows = run()
    cols = list(rows[0])
    print(" | ".join(cols))
    for r in rows:
        print(" | ".join(str(r[c]) for c in cols))
