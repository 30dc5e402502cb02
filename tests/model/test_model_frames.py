"""The FrameStore's worker jobs outlive their computer safely (fdstudio/model/frames.py)."""

from __future__ import annotations

import gc

import numpy as np
from PySide6.QtCore import QCoreApplication, QEvent

from fdstudio import core
from fdstudio.model.frames import SequenceComputer, _Job


def test_a_job_that_runs_after_its_computer_is_gone_does_nothing(qapp):
    """A worker job may start or finish after the window dropped its computer: it asks a
    plain generation object, not the QObject, and its results are dropped without an
    error. (A full-suite teardown once raised ``'FrameStore' object has no attribute
    '_gen'`` from the worker thread; this test does not reproduce that race — it pins the
    behaviour the fix relies on.)"""
    computer = SequenceComputer()
    calls = []

    def work():
        calls.append("work")
        return np.tile(core.preset("circle@16"), (3, 1))

    job = _Job(computer.generation, work, None, computer._relay,
               computer._generation.current)
    job.setAutoDelete(False)
    computer.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    del computer
    gc.collect()
    job.run()  # the computer's generation is still current: computed, the emits dropped
    assert calls == ["work"]


def test_a_stale_job_computes_nothing(qapp):
    computer = SequenceComputer()
    calls = []
    job = _Job(computer.generation, lambda: calls.append("work"), None, computer._relay,
               computer._generation.current)
    job.setAutoDelete(False)
    computer.clear()  # a newer request or a clear makes the job stale
    job.run()
    assert calls == []


def test_the_visual_steps_are_measured_only_within_their_sample_budget(qapp, monkeypatch):
    """The quality curves measure the visual steps (shapely) of frames within
    ``VISUAL_QUALITY_SAMPLES``; beyond it they are left out (None), as during a drag, so a
    500-contour project does not keep the worker busy for minutes. Both paths: at once in
    the GUI thread and in the worker's job."""
    import fdstudio.model.frames as frames_module

    z = core.interpolate(core.preset("circle@64"), core.preset("star:5@64"), 10, "linear")
    computer = SequenceComputer()
    got = []
    computer.quality_ready.connect(lambda: got.append(computer.quality()))
    for cap, measured in ((z.size, True), (z.size - 1, False)):
        monkeypatch.setattr(frames_module, "VISUAL_QUALITY_SAMPLES", cap)
        computer.request_work(z.size, lambda: z, known=z)  # the GUI thread's path
        q = computer.quality()
        assert (q.visual_step is not None) is measured
        if measured:
            assert q.largest_share() > 0.05  # linear circle → star: a measured share
        # the worker's path: the job decides on the frames it computed
        results = []
        job = _Job(computer.generation, lambda: z, z, computer._relay,
                   lambda gen: True, visual=True)
        job._emit = lambda name, *args, out=results: out.append((name, args))
        job.run()
        (name, (_gen, quality)), = results
        assert name == "quality_done"
        assert (quality.visual_step is not None) is measured


def test_an_auto_segment_counts_its_search_and_runs_in_the_worker(qapp):
    """auto tries ~90 candidates and their fine paths (docs/math.md §21): the Document
    counts its frames AUTO_COST times, so at N = 256, Q = 20 it is computed in the
    worker (a fixed mode of that size is computed at once in the GUI thread)."""
    from fdstudio.core import MorphSettings
    from fdstudio.core.auto import AUTO_COST
    from fdstudio.model import Document
    from fdstudio.model.frames import SequenceComputer, sequence_samples

    doc = Document(core.preset("star:5@256"), core.preset("heart@256"))
    doc.apply_settings(MorphSettings(mode="linear", frames=20))
    assert sequence_samples(doc) == 256 * 21 <= SequenceComputer.sync_samples
    doc.apply_settings(doc.settings.replace(mode="auto"))
    assert sequence_samples(doc) == 256 * (21 + (AUTO_COST - 1) * 20)
    assert sequence_samples(doc) > SequenceComputer.sync_samples
