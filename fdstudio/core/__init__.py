"""The numerical engine of FD Studio: numpy and scipy only, never Qt.

Everything a script or notebook needs::

    from fdstudio.core import descriptors, synthesize, interpolate, preset, match_pair

``interpolate(z0, zq, Q, "auto")`` picks the best of a fixed set of settings; its sibling
:func:`choose` (:mod:`fdstudio.core.auto`) also returns the settings it chose and every score.

Compound shapes (several contours, holes; docs/math.md §14, §16) and keyframes (§15)::

    from fdstudio.core import Shape, interpolate_shapes, KeyChain, interpolate_keys
"""

# modules reached by name (core.auto.choose, core.quality.areas, core.teaching…; core.valid:
# the limits and checks of docs/math.md §1 every public function makes first)
from . import auto, quality, teaching, valid
from .animation import Animation, FrameSet
from .auto import choose
from .compound import (
    CompoundFrames,
    MatchedPair,
    Shape,
    budget,
    choose_shapes,
    compound_quality,
    filled_areas,
    interpolate_matched,
    interpolate_shapes,
    match_contours,
    match_shapes,
)
from .curves import (
    MAX_COORDINATE,
    MAX_POINTS,
    MAX_SAMPLES,
    Alignment,
    CurveError,
    align,
    align_candidates,
    apply_alignment,
    as_complex,
    clean,
    insert_pseudo_vertices,
    match_pair,
    orientation,
    perimeter,
    resample,
    reverse,
    signed_area,
    to_common_n,
)
from .descriptors import (
    descriptors,
    distance,
    frequencies,
    hfs_order,
    keep_largest,
    lowpass,
    synthesize,
)
from .interpolate import MODES, default_phases, hfs_frame, interpolate, interpolate_descriptors
from .keyframes import KeyChain, MatchedChain, choose_keys, interpolate_keys, match_chain
from .laws import LAWS, check_ratio, increments, progress
from .pins import pin_resample
from .presets import FIG1_C1, PRESETS, circle, fig1, heart, polygon, preset, star
from .quality import SequenceScore, crossing_counts, sequence_score
from .settings import MorphSettings, SettingsError

__all__ = [
    "FIG1_C1",
    "LAWS",
    "MAX_COORDINATE",
    "MAX_POINTS",
    "MAX_SAMPLES",
    "MODES",
    "PRESETS",
    "Alignment",
    "Animation",
    "CompoundFrames",
    "CurveError",
    "FrameSet",
    "KeyChain",
    "MatchedChain",
    "MatchedPair",
    "MorphSettings",
    "SequenceScore",
    "SettingsError",
    "Shape",
    "align",
    "align_candidates",
    "apply_alignment",
    "as_complex",
    "auto",
    "budget",
    "check_ratio",
    "choose",
    "choose_keys",
    "choose_shapes",
    "circle",
    "clean",
    "compound_quality",
    "crossing_counts",
    "default_phases",
    "descriptors",
    "distance",
    "fig1",
    "filled_areas",
    "frequencies",
    "heart",
    "hfs_frame",
    "hfs_order",
    "increments",
    "insert_pseudo_vertices",
    "interpolate",
    "interpolate_descriptors",
    "interpolate_keys",
    "interpolate_matched",
    "interpolate_shapes",
    "keep_largest",
    "lowpass",
    "match_chain",
    "match_contours",
    "match_pair",
    "match_shapes",
    "orientation",
    "perimeter",
    "pin_resample",
    "polygon",
    "preset",
    "progress",
    "quality",
    "resample",
    "reverse",
    "sequence_score",
    "signed_area",
    "star",
    "synthesize",
    "teaching",
    "to_common_n",
    "valid",
]
