"""Fixtures of the timeline's tests: the pane, and an animation of five keys."""

from __future__ import annotations

import pytest

from fdstudio import core
from fdstudio.core import MorphSettings


@pytest.fixture
def make_pane(qtbot):
    """``make_pane(doc, size=(1200, 360), show=True)``: a TimelinePane over ``doc``, resized
    to ``size`` (kept at its own size if None), then shown and exposed unless ``show`` is
    false."""
    from fdstudio.ui.timeline import TimelinePane

    def make(doc, size: tuple[int, int] | None = (1200, 360), show: bool = True):
        p = TimelinePane(doc)
        qtbot.addWidget(p)
        if size is not None:
            p.resize(*size)
        if show:
            p.show()
            qtbot.waitExposed(p)
        return p
    return make


@pytest.fixture
def pane(make_pane, document):
    """The timeline pane over ``document``, 1200×360 and shown; a module over another
    document overrides it with ``make_pane``."""
    return make_pane(document)


@pytest.fixture
def five_keys(document):
    """Five keys, four segments of different modes and lengths (frames 0, 10, 22, 36, 52):
    modes hfs, linear, polar, cast and Q 10, 12, 14, 16 (the tests' MODES and QS)."""
    specs = ("star:5", "heart", "circle", "polygon:6", "star:7")
    state = {
        "keys": [{"contours": [core.preset(s, 64)], "holes": (False,), "frame": 0}
                 for s in specs],
        "segments": [{"settings": MorphSettings(mode=m, frames=q), "pairs": [], "pins": []}
                     for m, q in zip(("hfs", "linear", "polar", "cast"), (10, 12, 14, 16),
                                     strict=True)],
        "loop": False, "current_key": 0, "active": "start", "frame": 0,
    }
    document.load_state(state)
    assert document.key_frames() == (0, 10, 22, 36, 52)
    return document
