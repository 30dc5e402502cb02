"""A project whose sequence fails (issue 24 §9): once it is open, no chart, flag or frame
of the document before it is left showing — the charts are the new document's (none,
with the reason said), whether the sequence failed at once or in the worker."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from fdstudio.model import Document
from fdstudio.model.frames import frame_store

ROOT = Path(__file__).resolve().parents[3]
EXAMPLES = ROOT / "resources" / "examples"
WHY = "the shapes cannot be interpolated (test)"


def curve_points(plots) -> dict[str, int]:
    """How many points each chart of the timeline draws."""
    out = {}
    for name in ("from_start", "to_end", "area", "perimeter"):
        x = getattr(plots, name).getData()[0]
        out[name] = 0 if x is None else len(x)
    for name in ("step_bars", "cross_bars"):
        h = getattr(plots, name).opts.get("height")
        out[name] = int(np.count_nonzero(np.asarray(h if h is not None else [])))
    return out


@pytest.fixture
def opened(make_main_window, tmp_path):
    w = make_main_window(show=False, autosave_path=tmp_path / "app" / "a.fdstudio")
    first = tmp_path / "first.fdstudio"
    second = tmp_path / "second.fdstudio"
    shutil.copy(EXAMPLES / "cycle-circle-star-heart.fdstudio", first)
    shutil.copy(EXAMPLES / "fig3-casting.fdstudio", second)
    assert w.files.open_path(str(first), ask=False)
    assert frame_store(w.document).wait()
    return w, second


def failing(monkeypatch, where: str):
    real = Document.sequence_job

    def job(self):
        if not self.path.endswith("second.fdstudio"):
            return real(self)
        if where == "at once":
            raise ValueError(WHY)
        made = real(self)

        def work():
            raise ValueError(WHY)

        return type(made)(made.samples, work, made.offer, made.chain)

    monkeypatch.setattr(Document, "sequence_job", job)


@pytest.mark.parametrize("where", ["at once", "in the worker"])
def test_a_failing_sequence_leaves_no_chart_of_the_previous_document(opened, monkeypatch,
                                                                     where, qtbot):
    w, second = opened
    plots, pane = w.timeline.plots, w.timeline
    before = curve_points(plots)
    assert before["area"] > 0 and before["perimeter"] > 0  # the first project's charts
    failing(monkeypatch, where)
    store = frame_store(w.document)
    if where == "in the worker":
        monkeypatch.setattr(type(store), "sync_samples", 0)
    assert w.files.open_path(str(second), ask=False)
    qtbot.waitUntil(lambda: store.error() == WHY, timeout=5000)
    assert w.document.path == str(second)
    assert store.frames() is None and store.quality() is None
    assert curve_points(plots) == {"from_start": 0, "to_end": 0, "area": 0, "perimeter": 0,
                                   "step_bars": 0, "cross_bars": 0}
    assert pane.scrubber.flags() == []
    assert pane.busy.text() == WHY and not pane.busy.isHidden()
    assert store.key_indices() == w.document.key_frames()
