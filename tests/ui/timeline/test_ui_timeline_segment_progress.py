"""In an animation of several keys (a loop above all, whose last frame is its first) the
progress and step plots are measured within each segment, like the dashed law."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio import core
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.model.frames import frame_store
from fdstudio.resources import resource_path
from fdstudio.ui.timeline.plots import TimelinePlots


def _doc(name):
    doc = Document()
    doc.load_state(load_project(resource_path("examples") / f"{name}.fdstudio"))
    return doc


@pytest.mark.parametrize("name", ["cycle-circle-star-heart", "letters-S-U-N"])
def test_progress_runs_from_0_to_1_in_every_segment(qtbot, name):
    doc = _doc(name)
    plots = TimelinePlots(doc)
    qtbot.addWidget(plots)
    store = frame_store(doc)
    assert store.wait()
    qtbot.waitUntil(lambda: store.quality() is not None)
    plots._on_data()
    keys = doc.key_frames()
    assert len(keys) >= 3
    frames = store.frames()
    x, y0 = plots.from_start.getData()
    _, y1 = plots.to_end.getData()
    heights = np.asarray(plots.step_bars.opts["height"])
    assert np.all(np.isfinite(heights)) and heights.size == keys[-1]
    # segments are not joined across a key frame: one NaN between two
    breaks = np.nonzero(np.isnan(y0))[0]
    assert breaks.size == len(keys) - 2 and np.all(np.isnan(x[breaks]))
    pieces = np.split(np.arange(x.size), breaks)
    for i, (a, b) in enumerate(zip(keys[:-1], keys[1:], strict=True)):
        seg = pieces[i][1:] if i else pieces[i]  # after its NaN
        np.testing.assert_array_equal(x[seg], np.arange(a, b + 1))
        d0, d1, total = core.quality.progress_distances(frames[a:b + 1])
        assert total > 0
        np.testing.assert_allclose(y0[seg], d0 / total, atol=1e-9)
        np.testing.assert_allclose(y1[seg], d1 / total, atol=1e-9)
        assert y0[seg][0] == pytest.approx(0, abs=1e-9) and y0[seg][-1] == pytest.approx(1)
        assert y1[seg][-1] == pytest.approx(0, abs=1e-9) and y1[seg][0] == pytest.approx(1)
        np.testing.assert_allclose(heights[a:b], core.quality.step_distances(
            frames[a:b + 1]) / total, atol=1e-9)


def test_two_keys_are_measured_as_before(qtbot):
    doc = Document(core.preset("circle"), core.preset("heart"))
    plots = TimelinePlots(doc)
    qtbot.addWidget(plots)
    store = frame_store(doc)
    assert store.wait()
    plots._on_data()
    q = store.quality()
    _, y = plots.from_start.getData()
    np.testing.assert_allclose(y, q.from_start / q.total)
