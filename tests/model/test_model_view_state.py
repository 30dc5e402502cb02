"""The typed view state: defaults, strict setting, tolerant reading, one signal per field."""

from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fdstudio.core.modes import MODES
from fdstudio.model import Document
from fdstudio.model.view_state import (
    _CHECKS,
    FPS_RANGE,
    MAX_COMPARE_FRAMES,
    MAX_ONION,
    SPECTRUM_RANGES,
    ViewState,
)


def test_every_field_is_checked():
    assert set(_CHECKS) == set(ViewState.names())


def test_defaults_and_dict_round_trip():
    v = ViewState()
    assert (v.grid, v.ghost, v.onion, v.compare, v.fps, v.spectrum_range) == (
        False, True, 2, False, 12.0, "16")
    d = v.to_dict()
    assert set(d) == set(ViewState.names())
    assert ViewState.from_dict(json.loads(json.dumps(d))) == v


def test_from_dict_ignores_unknown_keys_and_bad_values():
    v = ViewState.from_dict({
        "onion": 5, "compare": True, "compare_mode": "polar", "fps": 24,
        "curve_range": [[-1, 2], [-3, 4]], "spectrum_range": 64,
        "thing": [1, 2], "filter_preview_nu": 3,  # unknown / transient: ignored
    })
    assert (v.onion, v.compare, v.compare_mode, v.fps) == (5, True, "polar", 24.0)
    assert v.curve_range == ((-1.0, 2.0), (-3.0, 4.0)) and v.spectrum_range == "64"
    bad = ViewState.from_dict({
        "onion": 1000, "compare": "yes", "compare_mode": "warp", "fps": 0.0,
        "curve_range": [[2, 1], [0, 1]], "spectrum_range": "7", "grid": 1,
        "compare_frames": -1, "loop": None, "ghost": 1.5,
    })
    assert bad == ViewState()
    assert ViewState.from_dict([1, 2, 3]) == ViewState()
    assert ViewState.from_dict(None) == ViewState()


@pytest.mark.parametrize("changes", [
    {"onion": MAX_ONION + 1}, {"onion": 2.0}, {"grid": 1}, {"fps": FPS_RANGE[1] * 2},
    {"fps": float("nan")}, {"compare_mode": "warp"}, {"spectrum_range": "8"},
    {"curve_range": ((0, 1), (1, 0))}, {"compare_frames": MAX_COMPARE_FRAMES + 1},
    {"no_such_field": True},
])
def test_replace_is_strict(changes):
    with pytest.raises(ValueError):
        ViewState().replace(**changes)


def test_set_view_signals_each_really_changed_field_once():
    doc = Document()
    seen: list[str] = []
    doc.view_changed.connect(seen.append)
    doc.set_view(onion=4, grid=True, ghost=True)  # ghost is already True
    assert sorted(seen) == ["grid", "onion"]
    seen.clear()
    doc.set_view(onion=4, grid=True)
    assert seen == []
    with pytest.raises(ValueError):
        doc.set_view(onion=-1)
    assert doc.view.onion == 4 and seen == []  # a refused change changes nothing


def test_load_state_restores_the_view_and_signals_what_changed():
    doc = Document()
    doc.set_view(onion=5, compare=True, compare_mode="polar")
    state = doc.state()
    assert state["view"]["onion"] == 5 and isinstance(state["view"], dict)
    other = Document()
    seen: list[str] = []
    other.view_changed.connect(seen.append)
    other.load_state(state)
    assert (other.view.onion, other.view.compare, other.view.compare_mode) == (5, True, "polar")
    assert sorted(seen) == ["compare", "compare_mode", "onion"]


def test_filter_preview_is_transient():
    doc = Document()
    seen = []
    doc.filter_preview_changed.connect(lambda: seen.append(doc.filter_preview))
    doc.set_filter_preview(("nu", 3))
    doc.set_filter_preview(("nu", 3))
    assert doc.filter_preview == ("nu", 3) and seen == [("nu", 3)]
    assert "filter" not in json.dumps(doc.state()["view"])
    with pytest.raises(ValueError):
        doc.set_filter_preview(("median", 3))
    doc.load_state(doc.state())
    assert doc.filter_preview is None and seen == [("nu", 3), None]


_finite = st.floats(-1e6, 1e6, allow_nan=False)
_views = st.builds(
    ViewState,
    grid=st.booleans(), ghost=st.booleans(),
    curve_range=st.none() | st.tuples(_finite, _finite, _finite, _finite).filter(
        lambda r: r[1] > r[0] and r[3] > r[2]).map(lambda r: ((r[0], r[1]), (r[2], r[3]))),
    fps=st.floats(*FPS_RANGE), loop=st.booleans(), pingpong=st.booleans(),
    onion=st.integers(0, MAX_ONION), compare=st.booleans(),
    compare_mode=st.none() | st.sampled_from(MODES),
    compare_frames=st.integers(0, MAX_COMPARE_FRAMES),
    spectrum_log=st.booleans(), spectrum_degrees=st.booleans(),
    spectrum_show_c0=st.booleans(), spectrum_ghost=st.booleans(),
    spectrum_range=st.sampled_from(SPECTRUM_RANGES),
)


@given(_views)
def test_json_round_trip_keeps_every_valid_view(v):
    assert ViewState.from_dict(json.loads(json.dumps(v.to_dict()))) == v


_scalar = (st.none() | st.booleans() | st.integers(-100, 200_000) | st.floats()
           | st.sampled_from(["", "16", "all", "polar", "warp"]))
_json = _scalar | st.lists(_scalar, max_size=3) | st.lists(st.lists(_scalar, max_size=3),
                                                           max_size=3)


@given(st.dictionaries(st.sampled_from([*ViewState.names(), "other"]), _json, max_size=8))
def test_any_json_object_reads_as_a_valid_view(data):
    v = ViewState.from_dict(data)
    assert ViewState.from_dict(v.to_dict()) == v  # whatever was read is itself valid
