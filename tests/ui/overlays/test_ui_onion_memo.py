"""The onion skin remembers what it drew of each frame while a scrub revisits frames
(ui.items.memo): a revisited frame is drawn with the same data as on its first visit and
as a fresh overlay draws it, a ghost's painter path is not made again, and a view change
or new frames forget what was remembered."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
import pytest

from fdstudio import core
from fdstudio.model.frames import frame_store
from fdstudio.model.keyframes import Key
from fdstudio.ui.items.memo import FrameMemo
from fdstudio.ui.overlays.onion import OnionSkinOverlay
from fdstudio.ui.theme import LARGE_N


def blobs(count: int, n: int, shift: float) -> core.Shape:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    cs = [(k % 4) * 3 + 3j * (k // 4) + shift + (1 + 0.3 * np.cos((3 + k % 3) * t))
          * np.exp(1j * t) for k in range(count)]
    return core.Shape(cs, [False] * count)


@pytest.fixture
def many(document):
    document.apply_key(0, Key.from_shape(blobs(12, 64, 0.0)))
    document.apply_key(1, Key.from_shape(blobs(12, 64, 0.5)))
    assert frame_store(document).wait()
    assert document.sequence().shape[1] > LARGE_N
    return document


def shown(qtbot, document):
    """A shown plot (500 × 400) with the onion skin of ``document`` on it."""
    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    plot.resize(500, 400)
    plot.show()
    return plot, OnionSkinOverlay(document, plot.getPlotItem())


def drawn(item) -> tuple[np.ndarray, np.ndarray]:
    x, y = item.getData()
    return x + 1j * y, np.asarray(item.opts["connect"])


def test_a_revisited_frame_is_drawn_as_on_its_first_visit(qtbot, many):
    plot, overlay = shown(qtbot, many)
    many.set_view(onion=2)
    many.set_frame(5)
    first = drawn(overlay.current)
    ghosts = [drawn(g) for g in overlay.ghosts if g.isVisible()]
    many.set_frame(11)
    many.set_frame(5)
    again = drawn(overlay.current)
    np.testing.assert_array_equal(again[0], first[0])
    np.testing.assert_array_equal(again[1], first[1])
    for (z, c), g in zip(ghosts, [g for g in overlay.ghosts if g.isVisible()], strict=True):
        np.testing.assert_array_equal(drawn(g)[0], z)
        np.testing.assert_array_equal(drawn(g)[1], c)
    # what a fresh overlay (nothing remembered) draws of that frame
    fresh = OnionSkinOverlay(many, plot.getPlotItem())
    np.testing.assert_array_equal(drawn(fresh.current)[0], first[0])
    np.testing.assert_array_equal(drawn(fresh.current)[1], first[1])
    # every contour closed on itself, none joined to the next: each contour's first
    # vertex is drawn again as the last of its run
    z, connect = drawn(overlay.current)
    ends = np.flatnonzero(~connect)
    assert ends.size == 12


def test_a_ghost_path_is_made_once_per_frame(qtbot, many, monkeypatch):
    plot, overlay = shown(qtbot, many)
    many.set_view(onion=1)
    made = []
    real = pg.PlotCurveItem.generatePath
    monkeypatch.setattr(pg.PlotCurveItem, "generatePath",
                        lambda self, x, y: (made.append(1), real(self, x, y))[1])

    def paths_made(q: int) -> int:
        made.clear()
        many.set_frame(q)
        for g in overlay.ghosts:
            if g.isVisible():
                g.getPath()
        return len(made)

    assert paths_made(6) == 2  # frames 5 and 7
    assert paths_made(8) == 1  # 7 is known, 9 is new
    assert paths_made(6) == 0
    # new frames: nothing known
    many.apply_key(1, Key.from_shape(blobs(12, 64, 0.7)))
    assert frame_store(many).wait()
    overlay.redraw()
    assert paths_made(6) == 2


def test_a_view_change_redraws_the_current_frame_for_the_new_view(qtbot, many):
    plot, overlay = shown(qtbot, many)
    many.set_frame(4)
    plot.getPlotItem().getViewBox().setRange(xRange=(0, 3), yRange=(0, 3), padding=0)
    qtbot.wait(10)
    zoomed = drawn(overlay.current)
    many.set_frame(9)
    many.set_frame(4)
    np.testing.assert_array_equal(drawn(overlay.current)[0], zoomed[0])
    fresh = OnionSkinOverlay(many, plot.getPlotItem())
    np.testing.assert_array_equal(drawn(fresh.current)[0], zoomed[0])


def test_frame_memo_is_bounded_and_forgets_on_change():
    memo: FrameMemo[int] = FrameMemo(3)
    a, b = np.zeros(2), np.zeros(2)
    memo.depends_on(a, (1, 2))
    calls = []

    def make(v):
        return lambda: (calls.append(v), v)[1]

    for k in range(4):
        assert memo.get(k, make(k)) == k
    assert len(memo) == 3
    assert memo.get(3, make(-1)) == 3 and memo.get(0, make(10)) == 10  # 0 was dropped
    memo.depends_on(a, (1, 2))  # the same: kept
    assert len(memo) == 3
    memo.depends_on(b, (1, 2))  # other frames (by identity): forgotten
    assert len(memo) == 0


def test_a_resting_playhead_draws_the_nearest_frames_ahead(qtbot, many, monkeypatch):
    from fdstudio.ui.overlays import onion

    plot, overlay = shown(qtbot, many)
    many.set_view(onion=1)
    qtbot.waitExposed(plot)
    qtbot.wait(60)  # the plot's layout settled: the view stays, and the memo with it
    many.set_frame(6)
    total = frame_store(many).frames().shape[0]
    before = overlay.remembered()  # the frames shown (0, then 6), nothing ahead yet
    assert before <= 2
    qtbot.wait(onion.PREFILL_REST_MS // 5)
    many.set_frame(7)  # the playhead moved: the rest starts again
    qtbot.wait(onion.PREFILL_REST_MS // 5)
    assert overlay.remembered() == before + 1
    qtbot.waitUntil(lambda: overlay.remembered() == min(total, onion.MEMO_FRAMES),
                    timeout=5000)
    # a frame drawn ahead is drawn as a fresh overlay draws it, its ghosts' paths made
    made = []
    real = pg.PlotCurveItem.generatePath
    monkeypatch.setattr(pg.PlotCurveItem, "generatePath",
                        lambda self, x, y: (made.append(1), real(self, x, y))[1])
    far = total - 2
    many.set_frame(far)
    for g in overlay.ghosts:
        if g.isVisible():
            g.getPath()
    assert made == []
    got = drawn(overlay.current)
    monkeypatch.undo()
    fresh = OnionSkinOverlay(many, plot.getPlotItem())
    np.testing.assert_array_equal(got[0], drawn(fresh.current)[0])
    np.testing.assert_array_equal(got[1], drawn(fresh.current)[1])
    overlay.forget()
    assert overlay.remembered() == 0
