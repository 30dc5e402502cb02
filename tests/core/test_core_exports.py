"""The public API of fdstudio.core: compound shapes, keyframes and auto are importable from it."""

from __future__ import annotations

import fdstudio.core as core
from fdstudio.core import auto, compound, keyframes, pins


def test_compound_keyframe_and_auto_api_exported():
    for name, module in [
        ("Shape", compound), ("match_contours", compound), ("match_shapes", compound),
        ("interpolate_shapes", compound), ("interpolate_matched", compound),
        ("budget", compound), ("filled_areas", compound), ("compound_quality", compound),
        ("pin_resample", pins), ("match_chain", keyframes), ("KeyChain", keyframes),
        ("interpolate_keys", keyframes), ("choose", auto),
    ]:
        assert name in core.__all__
        assert getattr(core, name) is getattr(module, name)


def test_all_names_exist_and_are_unique():
    assert len(set(core.__all__)) == len(core.__all__)
    for name in core.__all__:
        assert hasattr(core, name), name
    # the single-contour crossing counter keeps its name; the compound one stays in compound
    assert core.crossing_counts is core.quality.crossing_counts
