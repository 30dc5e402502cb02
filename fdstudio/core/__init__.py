"""The numerical engine of FD Studio: numpy and scipy only, never Qt.

Everything a script or notebook needs::

    from fdstudio.core import descriptors, synthesize, interpolate, preset, match_pair

``interpolate(z0, zq, Q, "auto")`` picks the best of a fixed set of settings; its sibling
:func:`fdstudio.core.auto.choose` also returns the settings it chose and every score.
"""

# modules reached by name (core.auto.choose, core.quality.areas, core.teaching…)
from . import auto, quality, teaching
from .curves import (
    MAX_COORDINATE,
    MAX_POINTS,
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
from .laws import LAWS, check_ratio, increments, progress
from .presets import FIG1_C1, PRESETS, circle, fig1, heart, polygon, preset, star
from .quality import SequenceScore, crossing_counts, sequence_score
from .settings import MorphSettings, SettingsError

__all__ = [
    "MAX_COORDINATE", "MAX_POINTS", "Alignment", "CurveError", "align", "align_candidates",
    "apply_alignment",
    "as_complex", "clean",
    "insert_pseudo_vertices", "match_pair", "orientation", "perimeter", "resample", "reverse",
    "signed_area", "to_common_n", "descriptors", "distance", "frequencies", "hfs_order",
    "keep_largest", "lowpass", "synthesize", "MODES", "default_phases", "hfs_frame",
    "interpolate", "interpolate_descriptors", "LAWS", "check_ratio", "increments", "progress",
    "FIG1_C1",
    "PRESETS", "MorphSettings", "SettingsError", "circle", "fig1", "heart", "polygon", "preset",
    "star", "SequenceScore", "crossing_counts", "sequence_score", "auto", "quality", "teaching",
]
