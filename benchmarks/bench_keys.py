"""The Document as an animation: one key edited, and 50-key projects opened and saved.

Run on its own (``python benchmarks/bench_keys.py``) it prints a table of medians;
``benchmarks/run.py`` also finds it (``run()`` returns the rows). ``BENCH_QUICK=1`` runs
fewer repeats.
"""

from __future__ import annotations

import gc
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from fdstudio.core import MorphSettings, preset  # noqa: E402
from fdstudio.io.project import load_project, save_project  # noqa: E402

TITLE = "Keyframes in the Document (issue 13)"
NOTES = """
How to read these rows:

- *Edit one key*: a Document of 10 single-contour keys in a loop (10 segments) × 100
  frames a segment × 1024 vertices, HFS (linear law, r = 3). One `SetShapeCommand` on
  key 5 (one vertex moved), then `document.sequence()`: the Document's `KeyChain`
  re-matches key 5 only and recomputes the two segments that touch it; *baseline*: the
  same keys loaded into a fresh Document and every segment computed. Both times include
  assembling all 1001 frames (16 MiB). The segment counts come from `KeyChain.computed`.
- *Scrub*: the same 10-key loop in the real main window (offscreen, 1400 × 900): one
  step is `document.set_frame(q)` then `processEvents` (Qt paints what changed: curve
  editor preview and onion skin, scrubber, plots' lines); *baseline*, in the same run, a
  bare pyqtgraph `PlotWidget` given frame q (`setData` + paint). The segment under the
  playhead becomes current (curve and spectrum editors, settings row show its keys and
  settings) once the playhead rests (`keys.REST_MS` = 150 ms without a frame change, or
  the scrubber's release, or a pause): steps follow each other faster than that, as a
  scrub does, so they repaint the frame only. Rows: random frames; every step in the next
  segment; a sweep of 8 frames a step; the same "every step in the next segment" with the
  switch made at every step (what scrubbing cost before it was coalesced: cProfile shows
  the switch's cost in pyqtgraph paint events of the spectrum editor's plots and axes and
  the curve editor, ~12 ms); within one segment; across segments with the compare view
  shown. *The switch once the playhead rests* times that one switch and its paint.
  *Play*: the real player (its QTimer, 24 fps) started 4 frames before each of 9
  boundaries, 8 frames each: the intervals between frames at the 3 frames from the
  crossing, against those within a segment. During playback the segment played becomes
  current inside the tick that crosses the boundary (at most once per 150 ms): its
  repaint joins the frame's own paint pass; made just after that paint instead, the
  second paint pass made the next tick up to 50 ms late (measured, not kept).
- *Undo history*: 45 key edits (keys in turn, start vertex rolled), then undo all the way
  back, each state's frames compared (blake2b of the bytes) with the first time seen;
  the matchings kept, and the segments an undo recomputes once old frames were dropped.
- *Open* is `io.project.load_project` (validation included) + `Document.load_state`;
  *save* is `Document.state()` + `io.project.save_project` (atomic: temp file, rename). 50 keys
  of 256 vertices (about 12 800 vertex lines, 0.6 MB) and of 1024 vertices.
"""

QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")


def _reps(n: int) -> int:
    return max(3, n // 3) if QUICK else n


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms"


def row(name, ours, baseline, ratio, target="", met="", note="") -> dict[str, str]:
    return {"benchmark": name, "ours": ours, "baseline": baseline, "ratio": ratio,
            "target": target, "met": met, "note": note}


def median_time(fn, repeats: int) -> float:
    fn()
    gc.collect()
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples)


def _state(keys: int, frames: int, n: int, loop: bool = False) -> dict:
    specs = ["star:5", "heart", "circle", "polygon:6", "star:7", "fig1c"]
    rng = np.random.default_rng(13)
    zs = [preset(specs[k % len(specs)], n) * (1 + 0.2 * rng.random()) for k in range(keys)]
    settings = MorphSettings(mode="hfs", frames=frames, law="linear", ratio=3.0)
    return {"keys": [{"contours": [z], "holes": (False,), "frame": frames * k}
                     for k, z in enumerate(zs)],
            "segments": [{"settings": settings, "pairs": [], "pins": []}] * (keys - 1 + loop),
            "loop": loop, "current_key": 0, "active": "start", "frame": 0,
            "selected_k": 2, "view": {}}


def bench_edit(keys: int = 10, frames: int = 100, n: int = 1024) -> list[dict[str, str]]:
    from fdstudio.io.qt_offscreen import ensure_gui_app
    from fdstudio.model import Document
    from fdstudio.model.commands import SetShapeCommand

    ensure_gui_app()

    state = _state(keys, frames, n, loop=True)  # a loop: as many segments as keys
    doc = Document()
    doc.load_state(state)
    doc.sequence()
    k = keys // 2
    doc.set_current_key(k)
    counts = []
    step = [0]

    def edit():
        z = np.array(doc.shape("start"))
        step[0] += 1
        z[7] += 1e-3 * (1 if step[0] % 2 else -1)  # a new shape each time (no memo hit)
        z[11] += 1e-4 * step[0]
        before = doc.key_chain().computed
        doc.undo_stack.push(SetShapeCommand(doc, "start", z, "Move vertex"))
        out = doc.sequence()
        counts.append(doc.key_chain().computed - before)
        return out

    full_counts = []

    def full():
        fresh = Document()
        fresh.load_state(state)
        out = fresh.sequence()
        full_counts.append(fresh.key_chain().computed)
        return out

    reps = _reps(9)
    t_edit = median_time(edit, reps)
    t_full = median_time(full, reps)
    ok = set(counts) == {2} and set(full_counts) == {keys}
    return [row(f"Document: edit one key of {keys} keys (a loop) x {frames} frames x {n} "
                "vertices vs full recompute", ms(t_edit), ms(t_full),
                f"{t_full / t_edit:.1f}x faster", f"2 segments, not {keys}",
                "yes" if ok else "no",
                f"segments computed per edit: {sorted(set(counts))}, per full: "
                f"{sorted(set(full_counts))}")]


def bench_history(keys: int = 10, frames: int = 100, n: int = 1024,
                  edits: int = 45) -> list[dict[str, str]]:
    """Undo at any depth: what the ChainCache keeps after ``edits`` key edits, and an undo
    all the way back (each frame set compared with the first time it was seen)."""
    import hashlib

    from fdstudio.io.qt_offscreen import ensure_gui_app
    from fdstudio.model import Document
    from fdstudio.model.commands import SetShapeCommand

    ensure_gui_app()
    doc = Document()
    doc.load_state(_state(keys, frames, n, loop=True))
    rng = np.random.default_rng(5)

    def digest() -> bytes:
        return hashlib.blake2b(doc.sequence().tobytes(), digest_size=16).digest()

    seen = [digest()]
    for step in range(edits):
        doc.set_current_key((3 * step) % keys)
        z = np.roll(np.array(doc.shape("start")), int(rng.integers(1, n)))
        z = z + 0.01 * (rng.random(n) - 0.5)
        doc.undo_stack.push(SetShapeCommand(doc, "start", z, f"edit {step}"))
        seen.append(digest())
    stats = doc._chains.stats()
    times, counts, exact = [], [], True
    for back in range(edits, 0, -1):
        t0 = time.perf_counter()
        doc.undo_stack.undo()
        chain = doc.key_chain()
        c0 = chain.computed
        doc.sequence()
        times.append(time.perf_counter() - t0)
        d = digest()
        counts.append(chain.computed - c0)
        exact &= d == seen[back - 1]
    after = doc._chains.stats()
    frame_mb = frames * n * 16 / 2**20
    return [row(f"undo {edits} key edits all the way back ({keys} keys x {frames} frames x {n} "
                "vertices): every state's matching kept, frames of the last "
                f"{doc._chains.size}", f"{stats['polygon_bytes'] / 2**20:.2f} MB of matchings",
                f"{frame_mb:.1f} MB a segment's frames", "", "bit-exact at any depth",
                "yes" if exact else "no",
                f"{stats['states']} states, {stats['polygons']} distinct key polygons; frames "
                f"held for {after['with_frames']} states; an undo and its 1001 frames "
                f"{ms(statistics.median(times))} median, segments recomputed per undo "
                f"{sorted(set(counts))}")]


def bench_files(keys: int = 50, n: int = 256) -> list[dict[str, str]]:
    from fdstudio.io.qt_offscreen import ensure_gui_app
    from fdstudio.model import Document

    ensure_gui_app()

    doc = Document()
    doc.load_state(_state(keys, 24, n))
    folder = Path(tempfile.mkdtemp(prefix="bench_keys_"))
    path = folder / "keys.fdstudio"

    def save():
        save_project(path, doc.state())

    def load():
        other = Document()
        other.load_state(load_project(path), str(path))

    reps = _reps(15)
    t_save = median_time(save, reps)
    size = path.stat().st_size
    t_load = median_time(load, reps)
    path.unlink()
    folder.rmdir()
    target = 0.200
    return [
        row(f"save a {keys}-key project ({n} vertices a key, {size / 1e6:.2f} MB)", ms(t_save),
            "", "", "≤ 200 ms", "yes" if t_save <= target else "no"),
        row(f"open a {keys}-key project ({n} vertices a key)", ms(t_load), "", "",
            "≤ 200 ms", "yes" if t_load <= target else "no",
            "load_project (validated) + Document.load_state"),
    ]


def bench_scrub(keys: int = 10, frames: int = 100, n: int = 1024) -> list[dict[str, str]]:
    """Scrubbing the animation in the real main window, against a bare repaint.

    One step: ``document.set_frame(q)`` (every handler: the key chain's frame lookup, the
    timeline's segment-following, the scrubber, the plots' lines, the onion skin and the
    curve editor's preview), then ``processEvents`` — Qt paints what the change made
    dirty. Baseline, interleaved in the same run: a bare pyqtgraph ``PlotWidget`` given
    frame q (``setData`` + ``processEvents``). Steps follow each other faster than
    ``keys.REST_MS``, as a scrub does, so the segment switch waits for the playhead to
    rest; the "switching every frame" row makes it at every step (what scrubbing cost
    before it was coalesced), and the "once the playhead rests" row times that one
    switch alone.
    """
    import random
    import tempfile as _tempfile

    import pyqtgraph as pg
    from PySide6.QtCore import QSettings, QStandardPaths

    from fdstudio.io.qt_offscreen import ensure_gui_app
    from fdstudio.model import Document
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.main_window import MainWindow

    app = ensure_gui_app()
    QStandardPaths.setTestModeEnabled(True)
    scratch = Path(_tempfile.mkdtemp(prefix="bench_scrub_"))
    doc = Document()
    doc.load_state(_state(keys, frames, n, loop=True))
    win = MainWindow(doc, settings=QSettings(str(scratch / "s.ini"), QSettings.Format.IniFormat),
                     autosave_path=scratch / "autosave.fdstudio")
    win.resize(1400, 900)
    win.show()
    follower = win.timeline.keys.follower
    player = win.timeline.player
    store = frame_store(doc)
    store.wait(120)
    all_frames = store.frames()
    total = all_frames.shape[0]
    bare = pg.PlotWidget()
    bare.resize(640, 560)
    bare_curve = bare.plot()
    bare.show()
    for _ in range(10):
        app.processEvents()

    def scrub(q: int, switch: bool = False) -> float:
        t0 = time.perf_counter()
        doc.set_frame(q)
        if switch:
            follower.flush()  # the switch made at once (uncoalesced)
        app.processEvents()
        return time.perf_counter() - t0

    def baseline(q: int) -> float:
        z = all_frames[q]
        t0 = time.perf_counter()
        bare_curve.setData(z.real, z.imag)
        app.processEvents()
        return time.perf_counter() - t0

    def rest_switch(q: int) -> float:
        """The playhead rests on q (in another segment): the one switch, and its paint."""
        doc.set_frame(q)
        app.processEvents()
        t0 = time.perf_counter()
        changed = follower.flush()
        app.processEvents()
        assert changed and doc.current_segment == doc.segment_at(q)
        return time.perf_counter() - t0

    rng = random.Random(13)
    for q in (1, 150, 420):  # warm-up
        scrub(q, True)
        baseline(q)
    steps = 30 if QUICK else 120
    seg = frames  # every segment is `frames` long

    def random_frames(lo: int, hi: int):
        return [rng.randrange(lo, hi) for _ in range(steps)]

    def across():  # every step lands in the next segment (the worst case for switching)
        return [((i + 1) * seg + rng.randrange(0, seg)) % total for i in range(steps)]

    def sweep():  # a drag of the handle: 8 frames a step, through 9 boundaries
        return [(50 + 8 * i) % total for i in range(steps)]

    cases = (
        ("anywhere (random frames, most in another segment)", random_frames(0, total), False),
        ("across segment boundaries (every step in the next segment)", across(), False),
        ("a sweep of the handle across boundaries (8 frames a step)", sweep(), False),
        ("across segment boundaries, switching every frame (before: uncoalesced)", across(),
         True),
        ("within segment 3 (frames 200-299)", random_frames(2 * frames, 3 * frames), False),
    )
    rows = []

    def compare_on():
        doc.set_view(compare=True)
        view = win.timeline.compare
        for _ in range(10):
            app.processEvents()
        view.other.wait(120)
        for _ in range(10):
            app.processEvents()

    cases += (("across segment boundaries with the compare view (the whole animation in the "
               "other modes) shown", across(), False, compare_on),)
    for case in cases:
        label, qs, switch = case[:3]
        if len(case) > 3:
            case[3]()
        scrub(qs[0], True)
        ours, base, crossed = [], [], 0
        for q in qs:
            crossed += doc.segment_at(q) != doc.segment_at(doc.frame)
            ours.append(scrub(q, switch))
            base.append(baseline(q))
        follower.flush()
        med, bmed = statistics.median(ours), statistics.median(base)
        p90 = float(np.percentile(ours, 90))
        rows.append(row(f"scrub {keys} keys (a loop) x {frames} frames x {n} vertices in the "
                        f"main window, {label}, vs a bare PlotWidget repaint", ms(med),
                        ms(bmed), f"{med / bmed:.1f}x", "≤ 16 ms a frame",
                        "yes" if med <= 0.016 else "no",
                        f"median of {len(qs)} steps ({crossed} crossing a boundary) of "
                        f"{total} frames, p90 {ms(p90)}"))
    doc.set_view(compare=False)
    for _ in range(5):
        app.processEvents()
    # the one switch once the playhead rests, against a frame of the same scrub
    rests = [rest_switch(((doc.current_segment + 1 + i % (keys - 1)) % keys) * seg + 50)
             for i in range(steps // 3)]  # each in another segment than the one shown
    med = statistics.median(rests)
    rows.append(row(f"the segment switch once the playhead rests ({keys} keys x {n} vertices): "
                    "curve and spectrum editors, settings and their paint, once per rest",
                    ms(med), "", "", f"after {_rest_ms()} ms at rest", "",
                    f"median of {len(rests)} switches, p90 {ms(float(np.percentile(rests, 90)))}"))
    # playback in real time: the frame intervals around each boundary crossed (the
    # segment played becomes current inside the tick that crosses it)
    fps = 24.0
    crossings = 4 if QUICK else 9
    near, far = [], []
    for b in range(1, crossings + 1):
        a, c = _play(app, doc, player, follower, fps, b * seg - 4, 8, seg)
        near.extend(a)
        far.extend(c)
    nominal = 1000 / fps
    rows.append(row(f"play {keys} keys x {frames} frames x {n} vertices at {fps:g} fps across "
                    f"{crossings} boundaries (the segment played becomes current as it is "
                    "crossed): the 3 frame intervals from each crossing",
                    f"median {np.median(near):.1f} ms, p90 {np.percentile(near, 90):.1f} ms",
                    f"within a segment: median {np.median(far):.1f}, p90 "
                    f"{np.percentile(far, 90):.1f} ms", "",
                    f"frames on time ({nominal:.1f} ms)",
                    "yes" if np.percentile(near, 90) <= nominal * 1.25 else "no",
                    f"{len(near)} intervals at crossings, {len(far)} within; the worst "
                    f"{max(near):.1f} vs {max(far):.1f} ms"))
    win.close()
    bare.close()
    return rows


def _play(app, doc, player, follower, fps: float, start: int, span: int, seg: int
          ) -> tuple[list[float], list[float]]:
    """Play ``span`` frames from ``start`` at ``fps`` with the player's real QTimer: the
    intervals (ms) ending at the 3 frames from the first segment boundary on, and the
    others."""
    from PySide6.QtCore import QEventLoop, QTimer

    doc.set_view(fps=fps, loop=True, pingpong=False)
    doc.set_frame(start)
    follower.flush()
    for _ in range(5):
        app.processEvents()
    stamps: list[tuple[float, int]] = []
    loop = QEventLoop()

    def seen(q: int) -> None:
        stamps.append((time.perf_counter(), q))
        if len(stamps) > span:
            player.pause()
            loop.quit()

    doc.frame_changed.connect(seen)
    guard = QTimer()
    guard.setSingleShot(True)
    guard.timeout.connect(loop.quit)
    guard.start(int(span * 3000 / fps) + 2000)
    follower._last = float("-inf")
    player.play()
    loop.exec()
    player.pause()
    doc.frame_changed.disconnect(seen)
    t = np.array([x[0] for x in stamps])
    q = [x[1] for x in stamps]
    first = next(i for i in range(len(q)) if q[i] % seg == 0)
    at = set(range(max(first, 1), first + 3))
    gaps = [(i, float(t[i] - t[i - 1]) * 1e3) for i in range(2, len(t))]  # 0 → 1: the start
    return [g for i, g in gaps if i in at], [g for i, g in gaps if i not in at]


def _rest_ms() -> int:
    from fdstudio.ui.timeline.keys import REST_MS

    return REST_MS


def run() -> list[dict[str, str]]:
    return (bench_edit() + bench_history() + bench_scrub() + bench_files(n=256)
            + bench_files(n=1024))


if __name__ == "__main__":
    rows = run()
    cols = list(rows[0])
    print(" | ".join(cols))
    for r in rows:
        print(" | ".join(str(r[c]) for c in cols))
