"""The timeline's quality curves of a compound animation count holes and contours."""

from __future__ import annotations

import numpy as np

from fdstudio.core import signed_area
from fdstudio.core.compound_quality import filled_areas
from fdstudio.io.project import load_project
from fdstudio.model import Document
from fdstudio.model.frames import frame_store
from fdstudio.resources import resource_path


def test_compound_quality_curves(qapp):
    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    store = frame_store(doc)
    assert store.wait()
    q, z = store.quality(), store.frames()
    offsets, holes = doc.sequence_layout()
    assert len(offsets) == 4 and sum(holes) == 2  # B: an outer and two holes
    # the two keys are drawings without crossings: none counted at either end (as one
    # polygon the joined contours crossed each other 3 times)
    assert q.crossings[0] == 0 and q.crossings[-1] == 0
    np.testing.assert_allclose(q.area, filled_areas(z, offsets, holes))
    outer = int(np.flatnonzero(~np.asarray(holes))[0])
    a, b = offsets[outer], offsets[outer + 1]
    assert 0 < q.area[0] < abs(signed_area(z[0, a:b]))  # the holes are taken off
