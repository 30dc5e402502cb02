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
