"""Valid input everywhere in the engine (docs/math.md §1; issue 23 item 4, issue 24 item 4).

Every public function of :mod:`fdstudio.core` refuses, with a ``ValueError`` whose message
names the argument, values that are not finite, coordinates beyond ``MAX_COORDINATE``,
counts that are not whole numbers (1.5, a bool) and contours of zero extent where a
contour is prepared; the sample budget is checked from the numbers, before anything is
allocated; and shapes at the ends of the limits (×2**49 ≈ 5.6e14, ×2**-333 ≈ 5.7e-101 and
below) give the same frames up to scale, with no RuntimeWarning on the way.
"""

from __future__ import annotations

import re
import tracemalloc
import warnings

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core import (
    MAX_COORDINATE,
    MODES,
    Alignment,
    KeyChain,
    MorphSettings,
    Shape,
    align,
    align_candidates,
    apply_alignment,
    as_complex,
    budget,
    check_ratio,
    choose,
    choose_keys,
    choose_shapes,
    circle,
    clean,
    compound_quality,
    crossing_counts,
    default_phases,
    descriptors,
    distance,
    fig1,
    filled_areas,
    frequencies,
    heart,
    hfs_frame,
    hfs_order,
    increments,
    insert_pseudo_vertices,
    interpolate,
    interpolate_descriptors,
    interpolate_keys,
    interpolate_matched,
    interpolate_shapes,
    keep_largest,
    lowpass,
    match_chain,
    match_contours,
    match_pair,
    match_shapes,
    orientation,
    perimeter,
    pin_resample,
    polygon,
    preset,
    progress,
    resample,
    reverse,
    sequence_score,
    signed_area,
    star,
    synthesize,
    to_common_n,
)
from fdstudio.core.animation import Animation
from fdstudio.core.compound import choose_matched, pair_weights
from fdstudio.core.valid import MAX_DESCRIPTOR, MAX_FRAME_COORDINATE

N = 16
Z0 = circle(N)
ZQ = star(4, N)
C0 = descriptors(Z0)
CQ = descriptors(ZQ)
PIN = ((1.0, 0.0), (1.0, 0.0))


def _ring(scale: float = 1.0) -> Shape:
    return Shape([circle(48, 2.0 * scale), circle(24, 0.6 * scale) + 0.5 * scale],
                 [False, True])


def _blob(scale: float = 1.0) -> Shape:
    return Shape([star(5, 40, 0.5, 2.2 * scale), heart(24, 0.7 * scale) - 0.4j * scale],
                 [False, True])


A, B = _ring(), _blob()
MATCHED = match_shapes(A, B, total_points=96)
KEYS = [Shape.single(Z0), Shape.single(ZQ), Shape.single(heart(N))]
FRAMES = interpolate(Z0, ZQ, 4, "linear")

#: what each kind of bad value is, for coordinates (a finite value too large: twice the
#: limit of the argument's kind)
_NONFINITE = {"nan": np.nan, "inf": np.inf, "-inf": -np.inf}
COORDS = ("nan", "inf", "-inf", "big")
COUNTS = ("half", "bool")


def spoil(z, kind: str, limit: float = MAX_COORDINATE) -> np.ndarray:
    """``z`` with one vertex (or component) bad, or, for ``"zero"``, every vertex the same
    point; ``"good"`` leaves it as it is."""
    z = np.array(z, dtype=complex)
    if kind == "good":
        return z
    if kind == "zero":
        return np.full(z.size, 0.25 + 0.5j)
    if kind == "big":
        z[3] = complex(0.5, 2 * limit)
    else:
        z[3] = complex(_NONFINITE[kind], 0.5) if kind != "-inf" else complex(0.5, -np.inf)
    return z


def spec(c, kind: str) -> np.ndarray:
    return spoil(c, kind, MAX_DESCRIPTOR)


def frames_(kind: str) -> np.ndarray:
    f = FRAMES.copy()
    f[2] = spoil(f[2], kind, MAX_FRAME_COORDINATE)
    return f


def count(kind: str, good):
    """A count: ``good`` itself, 1.5 more than it (not a whole number) or a bool."""
    return {"good": good, "half": good + 0.5, "bool": True}[kind]


def number(kind: str, good: float):
    """A number parameter: ``good``, or NaN / ±inf / a finite value beyond the limit."""
    if kind == "good":
        return good
    return 2 * MAX_COORDINATE if kind == "big" else _NONFINITE[kind]


def pin(kind: str):
    if kind == "good":
        return [PIN]
    v = number(kind, 0.0)
    return [((1.0, v), (1.0, 0.0))]


def _kf(kind: str) -> list:
    return [0, count(kind, 6), 12]


# (label, kinds, the argument the message names, the call for a kind)
TABLE = [
    ("as_complex", COORDS, "points", lambda k: as_complex(spoil(Z0, k))),
    ("clean", COORDS, r"\bcoordinates?\b", lambda k: clean(spoil(Z0, k))),
    ("clean zero", ("zero",), "distinct vertices", lambda k: clean(spoil(Z0, k))),
    ("clean max_points", COUNTS, "max_points", lambda k: clean(Z0, count(k, 64))),
    ("signed_area", COORDS, "z", lambda k: signed_area(spoil(Z0, k))),
    ("orientation", COORDS, "z", lambda k: orientation(spoil(Z0, k))),
    ("perimeter", COORDS, "z", lambda k: perimeter(spoil(Z0, k))),
    ("reverse", COORDS, "z", lambda k: reverse(spoil(Z0, k))),
    ("resample", (*COORDS, "zero"), "z", lambda k: resample(spoil(Z0, k), 8)),
    ("resample n", COUNTS, "N", lambda k: resample(Z0, count(k, 8))),
    ("insert_pseudo_vertices", (*COORDS, "zero"), "z",
     lambda k: insert_pseudo_vertices(spoil(Z0, k), 24)),
    ("insert_pseudo_vertices n", COUNTS, "N", lambda k: insert_pseudo_vertices(Z0, count(k, 24))),
    ("to_common_n", (*COORDS, "zero"), "z", lambda k: to_common_n(spoil(Z0, k), 24)),
    ("to_common_n n", COUNTS, "N", lambda k: to_common_n(Z0, count(k, 24))),
    ("align z_ref", COORDS, "z_ref", lambda k: align(spoil(Z0, k), ZQ)),
    ("align z", COORDS, "z", lambda k: align(Z0, spoil(ZQ, k))),
    ("align_candidates", COORDS, "z", lambda k: align_candidates(Z0, spoil(ZQ, k))),
    ("align_candidates count", COUNTS, "count", lambda k: align_candidates(Z0, ZQ, count(k, 2))),
    ("apply_alignment", COORDS, "z", lambda k: apply_alignment(spoil(ZQ, k), Alignment(1, 0, 0))),
    ("apply_alignment shift", COUNTS, "alignment.shift",
     lambda k: apply_alignment(ZQ, Alignment(count(k, 1), False, 0.0))),
    ("match_pair z0", (*COORDS, "zero"), "z0", lambda k: match_pair(spoil(Z0, k), ZQ)),
    ("match_pair zq", (*COORDS, "zero"), "zq", lambda k: match_pair(Z0, spoil(ZQ, k))),
    ("match_pair n", COUNTS, "N", lambda k: match_pair(Z0, ZQ, count(k, 32))),
    ("descriptors", COORDS, "z", lambda k: descriptors(spoil(Z0, k))),
    ("synthesize", COORDS, "c", lambda k: synthesize(spec(C0, k))),
    ("frequencies", COUNTS, "N", lambda k: frequencies(count(k, 8))),
    ("lowpass", COORDS, "c", lambda k: lowpass(spec(C0, k), 2)),
    ("lowpass nu", COUNTS, "nu", lambda k: lowpass(C0, count(k, 2))),
    ("keep_largest", COORDS, "c", lambda k: keep_largest(spec(C0, k), 3)),
    ("keep_largest count", COUNTS, "count", lambda k: keep_largest(C0, count(k, 3))),
    ("distance a", COORDS, "a", lambda k: distance(spec(C0, k), CQ)),
    ("distance b", COORDS, "b", lambda k: distance(C0, spec(CQ, k))),
    ("hfs_order", COUNTS, "N", lambda k: hfs_order(count(k, 8))),
    ("interpolate z0", COORDS, "z0", lambda k: interpolate(spoil(Z0, k), ZQ, 4, "hfs")),
    ("interpolate zq", COORDS, "zq", lambda k: interpolate(Z0, spoil(ZQ, k), 4, "polar")),
    ("interpolate auto z0", COORDS, "z0", lambda k: interpolate(spoil(Z0, k), ZQ, 4, "auto")),
    ("interpolate frames", COUNTS, "frames", lambda k: interpolate(Z0, ZQ, count(k, 4))),
    ("interpolate auto frames", COUNTS, "frames",
     lambda k: interpolate(Z0, ZQ, count(k, 4), "auto")),
    ("interpolate ratio", ("nan", "inf", "-inf"), "ratio",
     lambda k: interpolate(Z0, ZQ, 4, "linear", law="linear", ratio=number(k, 3.0))),
    ("interpolate points", ("nan", "inf", "-inf"), "points",
     lambda k: interpolate(Z0, ZQ, 4, "hfs", law="curve",
                           points=[(0.3, number(k, 0.4)), (0.7, 0.8)])),
    ("interpolate nu", COUNTS, "nu", lambda k: interpolate(Z0, ZQ, 6, "cast", nu=count(k, 2))),
    ("interpolate phases", COUNTS, r"phases[0]",
     lambda k: interpolate(Z0, ZQ, 6, "cast", phases=[count(k, 2), 2, 2])),
    ("interpolate frame_nu", ("nan", "inf", "-inf"), "frame_nu[1]",
     lambda k: interpolate(Z0, ZQ, 2, "linear", frame_nu=[None, number(k, 4.0), None])),
    ("interpolate shift", COUNTS, "shift", lambda k: interpolate(Z0, ZQ, 4, shift=count(k, 1))),
    ("interpolate_descriptors c0", COORDS, "c0",
     lambda k: interpolate_descriptors(spec(C0, k), CQ, 4, "hfs")),
    ("interpolate_descriptors cq", COORDS, "cq",
     lambda k: interpolate_descriptors(C0, spec(CQ, k), 4, "auto")),
    ("interpolate_descriptors frames", COUNTS, "frames",
     lambda k: interpolate_descriptors(C0, CQ, count(k, 4), "linear")),
    ("hfs_frame", COORDS, "c0", lambda k: hfs_frame(spec(C0, k), CQ, 0.1)),
    ("hfs_frame budget", ("nan", "inf", "-inf"), "budget",
     lambda k: hfs_frame(C0, CQ, number(k, 0.1))),
    ("default_phases", COUNTS, "frames", lambda k: default_phases(count(k, 19))),
    ("choose", COORDS, "zq", lambda k: choose(Z0, spoil(ZQ, k), 4)),
    ("choose frames", COUNTS, "frames", lambda k: choose(Z0, ZQ, count(k, 4))),
    ("progress frames", COUNTS, "frames", lambda k: progress(count(k, 4))),
    ("progress ratio", ("nan", "inf", "-inf"), "ratio",
     lambda k: progress(4, "linear", number(k, 2.0))),
    ("progress points", ("nan", "inf", "-inf"), "points",
     lambda k: progress(4, "curve", points=[(0.3, number(k, 0.4)), (0.7, 0.8)])),
    ("increments s", ("nan", "inf", "-inf"), r"\bs\b",
     lambda k: increments(np.array([0.0, number(k, 0.5), 1.0]))),
    ("increments total", ("nan", "inf", "-inf"), "total",
     lambda k: increments(progress(4), number(k, 2.0))),
    ("check_ratio", ("nan", "inf", "-inf", "bool"), "ratio",
     lambda k: check_ratio(True if k == "bool" else number(k, 2.0))),
    ("pin_resample za", (*COORDS, "zero"), "za",
     lambda k: pin_resample(spoil(Z0, k), ZQ, N, [PIN])),
    ("pin_resample zb", (*COORDS, "zero"), "zb",
     lambda k: pin_resample(Z0, spoil(ZQ, k), N, [PIN])),
    ("pin_resample n", COUNTS, r"\bn\b", lambda k: pin_resample(Z0, ZQ, count(k, N), [PIN])),
    ("pin_resample pins", COORDS, "pins", lambda k: pin_resample(Z0, ZQ, N, pin(k))),
    ("circle n", COUNTS, "N", lambda k: circle(count(k, 8))),
    ("circle radius", COORDS, "radius", lambda k: circle(8, number(k, 1.0))),
    ("circle zero", ("zero",), "radius", lambda k: circle(8, 0.0)),
    ("polygon sides", COUNTS, "sides", lambda k: polygon(count(k, 6))),
    ("polygon n", COUNTS, "N", lambda k: polygon(6, count(k, 12))),
    ("polygon radius", COORDS, "radius", lambda k: polygon(6, 12, number(k, 1.0))),
    ("star points", COUNTS, "points", lambda k: star(count(k, 5))),
    ("star inner", ("nan", "inf", "-inf"), "inner", lambda k: star(5, 20, number(k, 0.4))),
    ("star radius", COORDS, "radius", lambda k: star(5, 20, 0.4, number(k, 1.0))),
    ("heart n", COUNTS, "N", lambda k: heart(count(k, 16))),
    ("heart size", COORDS, "size", lambda k: heart(16, number(k, 1.0))),
    ("fig1 n", COUNTS, "N", lambda k: fig1("a", count(k, 32))),
    ("preset n", COUNTS, "N", lambda k: preset("circle", count(k, 16))),
    ("preset sides", ("half",), "sides", lambda k: preset(f"polygon:{count(k, 6)}")),
    ("preset radius", ("big",), "radius", lambda k: preset(f"circle:{number(k, 1.0)}")),
    ("Shape", (*COORDS, "zero"), "contour 1", lambda k: Shape([Z0, spoil(0.3 * ZQ, k)])),
    ("Shape.single", (*COORDS, "zero"), "contour 0", lambda k: Shape.single(spoil(Z0, k))),
    ("Shape.from_contours", (*COORDS, "zero"), "contour 0",
     lambda k: Shape.from_contours([spoil(Z0, k)])),
    ("Shape.from_layout points", COORDS, "points",
     lambda k: Shape.from_layout(spoil(np.concatenate([Z0, 0.3 * ZQ]), k), [0, N, 2 * N])),
    ("Shape.from_layout offsets", COUNTS, "offsets",
     lambda k: Shape.from_layout(np.concatenate([Z0, 0.3 * ZQ]), [0, count(k, N), 2 * N])),
    ("match_contours pairs", COUNTS, r"pairs[0][0]",
     lambda k: match_contours(A, B, [(count(k, 0), 0)])),
    ("pair_weights pairs", COUNTS, r"pairs[1][1]",
     lambda k: pair_weights(A, B, [(0, 0), (1, count(k, 1))])),
    ("budget weights", ("nan", "inf", "-inf"), "weights",
     lambda k: budget([1.0, number(k, 2.0)], 64)),
    ("budget total", COUNTS, "total", lambda k: budget([1.0, 2.0], count(k, 64))),
    ("budget minimum", COUNTS, "minimum", lambda k: budget([1.0, 2.0], 64, count(k, 16))),
    ("match_shapes total_points", COUNTS, "total_points",
     lambda k: match_shapes(A, B, count(k, 96))),
    ("match_shapes pins", COORDS, "pins", lambda k: match_shapes(A, B, 96, pins=pin(k))),
    ("interpolate_shapes frames", COUNTS, "frames",
     lambda k: interpolate_shapes(A, B, count(k, 4), "linear", 96)),
    ("interpolate_shapes total_points", COUNTS, "total_points",
     lambda k: interpolate_shapes(A, B, 4, "hfs", count(k, 96))),
    ("choose_shapes frames", COUNTS, "frames", lambda k: choose_shapes(A, B, count(k, 4), 96)),
    ("interpolate_matched frames", COUNTS, "frames",
     lambda k: interpolate_matched(MATCHED, count(k, 4), "hfs")),
    ("interpolate_matched matched", COORDS, "matched.zq",
     lambda k: interpolate_matched(MATCHED._replace(zq=(spoil(MATCHED.zq[0], k),
                                                        *MATCHED.zq[1:])), 4, "linear")),
    ("choose_matched frames", COUNTS, "frames", lambda k: choose_matched(MATCHED, count(k, 4))),
    ("match_chain total_points", COUNTS, "total_points",
     lambda k: match_chain(KEYS, count(k, 48))),
    ("match_chain minimum", COUNTS, "minimum",
     lambda k: match_chain(KEYS, 48, minimum=count(k, 8))),
    ("match_chain pins", COORDS, "pins", lambda k: match_chain(KEYS, pins=[pin(k), None])),
    ("KeyChain key_frames", COUNTS, r"key_frames[1]",
     lambda k: KeyChain(KEYS, _kf(k), {"mode": "linear"}).frames()),
    ("interpolate_keys key_frames", COUNTS, r"key_frames[1]",
     lambda k: interpolate_keys(KEYS, _kf(k), {"mode": "hfs"})),
    ("choose_keys key_frames", COUNTS, r"key_frames[1]",
     lambda k: choose_keys(KEYS, _kf(k), {"mode": "auto"})),
    ("Animation key_frames", COUNTS, r"key_frames[1]",
     lambda k: Animation(tuple(KEYS), tuple(_kf(k)), (MorphSettings(frames=6),) * 2,
                         False).frames()),
    ("MorphSettings frames", COUNTS, r"Q \(frames\)",
     lambda k: MorphSettings(frames=count(k, 19))),
    ("MorphSettings nu", COUNTS, "ν", lambda k: MorphSettings(mode="cast", nu=count(k, 6))),
    ("MorphSettings phases", COUNTS, "Q1, Q2, Q3",
     lambda k: MorphSettings(mode="cast", frames=3, phases=(count(k, 1), 1, 1))),
    ("MorphSettings common_n", COUNTS, "common N",
     lambda k: MorphSettings(common_n=count(k, 64))),
    ("MorphSettings ratio", ("nan", "inf", "-inf"), "ratio",
     lambda k: MorphSettings(ratio=number(k, 3.0))),
    ("sequence_score", COORDS, "frames", lambda k: sequence_score(frames_(k))),
    ("sequence_score s", ("nan", "inf", "-inf"), r"\bs\b",
     lambda k: sequence_score(FRAMES, s=[0.0, 0.25, number(k, 0.5), 0.75, 1.0])),
    ("crossing_counts", COORDS, "frames", lambda k: crossing_counts(frames_(k))),
    ("quality.frame_quality", COORDS, "frames", lambda k: core.quality.frame_quality(frames_(k))),
    ("quality.frame_quality stride", COUNTS, "stride",
     lambda k: core.quality.frame_quality(FRAMES, stride=count(k, 2))),
    ("filled_areas", COORDS, "frames", lambda k: filled_areas(frames_(k), [0, 8, N])),
    ("filled_areas offsets", ("half",), "offsets",
     lambda k: filled_areas(FRAMES, [0, count(k, 8), N])),
    ("compound_quality", COORDS, "frames", lambda k: compound_quality(frames_(k), [0, 8, N])),
    ("compound_quality stride", COUNTS, "stride",
     lambda k: compound_quality(FRAMES, [0, 8, N], stride=count(k, 2))),
]

CASES = [pytest.param(call, kind, name, id=f"{label}-{kind}")
         for label, kinds, name, call in TABLE for kind in kinds]
GOOD = [pytest.param(call, id=label) for label, kinds, _, call in TABLE
        if "zero" not in label and label not in ("circle zero",)]


def _names(name: str) -> re.Pattern:
    # a name given as a pattern (\b…\b, escaped brackets) is used as it is
    if "\\" in name:
        return re.compile(name)
    return re.compile(rf"(?<![\w.]){re.escape(name)}(?![\w])")


@pytest.mark.parametrize(("call", "kind", "name"), CASES)
def test_every_public_function_refuses_naming_the_argument(call, kind, name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning of any kind on the way to the refusal
        with pytest.raises(ValueError) as info:
            call(kind)
    message = str(info.value)
    assert _names(name).search(message), message
    assert "\n" not in message  # one line, as the CLI and the dialogs show it


@pytest.mark.parametrize("call", GOOD)
def test_the_same_calls_with_good_values_are_accepted(call):
    """Each refusal above is for the bad value alone: the call as written, with the good
    value in its place, runs."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        call("good")


# -- the issue's own examples ----------------------------------------------------------


def test_issue_examples_nan_and_inf_vertices_and_descriptors():
    z0, zq = match_pair(circle(64), star(5, 64))
    for bad in (np.nan, np.inf):
        z = z0.copy()
        z[10] = bad
        with pytest.raises(ValueError, match="^z0: 1 coordinate"):
            interpolate(z, zq, 10)
        with pytest.raises(ValueError, match="^z0: 1 coordinate"):
            match_pair(z, zq)
        with pytest.raises(ValueError, match="^zq: 1 coordinate"):
            match_pair(zq, z)
        c = descriptors(zq)
        c[3] = complex(bad, 0.0)
        with pytest.raises(ValueError, match="^cq: 1 descriptor"):
            interpolate_descriptors(descriptors(z0), c, 10)


def test_match_pair_refuses_n_below_3_as_interpolate_does():
    two_a, two_b = np.array([0, 1 + 1j]), np.array([0, 2 + 0j])
    with pytest.raises(ValueError, match="N must be at least 3, got 2"):
        match_pair(two_a, two_b)
    with pytest.raises(ValueError, match="N must be at least 3, got 2"):
        match_pair(Z0, ZQ, 2)
    with pytest.raises(ValueError, match="at least 3 vertices"):
        interpolate(two_a, two_b, 4)


@pytest.mark.parametrize("weights", [[1e308, 1e308], [1e308, 1e308, 1e308, 5e-324],
                                     [1.7e308, 1e-300], [5e-324, 5e-324], [0.0, 0.0]])
def test_budget_is_never_negative_and_adds_up(weights):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        n = budget(weights, 100)
    assert n.dtype.kind == "i" and n.sum() == 100
    assert np.all(n >= 16)


def test_budget_of_huge_equal_weights_is_an_equal_split():
    assert list(budget([1e308, 1e308], 100)) == [50, 50]
    # the scaling is exact: the split of w and of w times a power of two are one split
    w = np.array([3.0, 1.0, 7.5, 0.25])
    assert list(budget(w, 200)) == list(budget(w * 2.0**1000, 200)) == list(
        budget(w * 2.0**-1070, 200))


def test_counts_take_numpy_integers():
    assert np.array_equal(interpolate(Z0, ZQ, np.int64(4)), interpolate(Z0, ZQ, 4))
    assert np.array_equal(resample(Z0, np.int32(8)), resample(Z0, 8))
    out, kf, _, _ = interpolate_keys(KEYS, np.array([0, 6, 12]), {"mode": "linear"})
    assert np.array_equal(out, interpolate_keys(KEYS, [0, 6, 12], {"mode": "linear"})[0])
    assert list(kf) == [0, 6, 12]


def test_a_whole_float_is_not_a_count_either():
    with pytest.raises(ValueError, match="frames must be a whole number, got 4.0"):
        interpolate(Z0, ZQ, 4.0)
    with pytest.raises(ValueError, match=r"key_frames\[1\] must be a whole number, got 12.5"):
        interpolate_keys(KEYS, [0, 12.5, 20], {"mode": "linear"})


def test_the_engines_degenerate_partner_is_accepted():
    """A contour without a partner grows from a point (§14): that point, all vertices
    equal, is what interpolate takes for it — one side, or both (a track absent from both
    keys of a segment)."""
    point = np.full(N, 0.5 + 0.25j)
    for mode in MODES:
        f = interpolate(point, ZQ, 4, mode)
        assert np.array_equal(f[0], point) and np.array_equal(f[-1], ZQ)
    assert np.array_equal(interpolate(point, point + 1, 2), np.array([point, point + 0.5,
                                                                      point + 1]))


# -- the frame budget: refused from the numbers, before allocating ----------------------


def _peak(call) -> tuple[str, int]:
    tracemalloc.start()
    try:
        with pytest.raises(ValueError) as info:
            call()
        return str(info.value), tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize("call", [
    pytest.param(lambda: interpolate(circle(64), star(5, 64), 10**7, "linear"), id="interpolate"),
    pytest.param(lambda: interpolate(circle(64), star(5, 64), 10**7, "auto"), id="auto"),
    pytest.param(lambda: interpolate_descriptors(descriptors(circle(64)),
                                                 descriptors(star(5, 64)), 10**7, "hfs"),
                 id="interpolate_descriptors"),
    pytest.param(lambda: choose(circle(64), star(5, 64), 10**7), id="choose"),
    pytest.param(lambda: progress(10**9), id="progress"),
    pytest.param(lambda: interpolate_keys(KEYS, [0, 12, 10**12], {"mode": "linear"}),
                 id="interpolate_keys"),
    pytest.param(lambda: choose_keys(KEYS, [0, 12, 10**12], {"mode": "auto"}), id="choose_keys"),
    pytest.param(lambda: interpolate_shapes(A, B, 10**7, "hfs"), id="interpolate_shapes"),
    pytest.param(lambda: choose_shapes(A, B, 10**7), id="choose_shapes"),
    pytest.param(lambda: interpolate_matched(MATCHED, 10**7, "hfs"), id="interpolate_matched"),
])
def test_the_frame_budget_is_refused_before_allocating(call):
    message, peak = _peak(call)
    assert f"above the budget of {core.MAX_SAMPLES:,}" in message, message
    # 10**7 frames of 64 vertices would be 10 GB; the refusal costs what the inputs cost
    # (the budget by name: a lower one refuses these all the same)
    assert peak < 4_000_000, peak


def test_a_chain_whose_key_frames_grew_past_the_budget_refuses_its_frames():
    chain = KeyChain(KEYS, [0, 6, 12], {"mode": "linear"})
    chain.key_frames = np.array([0, 6, 10**9])  # what a caller may set after matching
    message, peak = _peak(chain.frames)
    assert message.startswith("key_frames: Q = 1,000,000,000 frames")
    assert peak < 1_000_000


# -- the ends of the limits: the same frames up to scale --------------------------------

#: powers of two: scaling by them is exact, so where the maths is scale-free the frames
#: are the same bits times the factor (2**49 ≈ 5.6e14 keeps a star of radius 1 within
#: MAX_COORDINATE; 2**-333 ≈ 5.7e-101; 2**-900 ≈ 1.2e-271)
EXACT_SCALES = [2.0**49, 2.0**-333, 2.0**-500, 2.0**-900]


def _times(z, s: float) -> np.ndarray:
    k = int(np.log2(s))
    return np.ldexp(z.real, k) + 1j * np.ldexp(z.imag, k)


@pytest.mark.parametrize("s", EXACT_SCALES)
@pytest.mark.parametrize("mode", MODES)
def test_single_outlines_scaled_give_the_same_frames_times_the_scale(s, mode):
    a, b = match_pair(star(5, 64), heart(64))
    base = interpolate(a, b, 12, mode)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sa, sb = match_pair(_times(star(5, 64), s), _times(heart(64), s))
        assert np.array_equal(sa, _times(a, s)) and np.array_equal(sb, _times(b, s))
        out = interpolate(sa, sb, 12, mode)
        score = sequence_score(out)
    assert np.array_equal(out, _times(base, s))
    ref = sequence_score(base)
    assert (score.crossing_frames, score.area_deviation, score.smoothness) == (
        ref.crossing_frames, ref.area_deviation, ref.smoothness)
    assert np.array_equal(score.frame_crossings, ref.frame_crossings)


@pytest.mark.parametrize("s", EXACT_SCALES)
def test_spectra_distances_and_auto_scaled(s):
    a, b = match_pair(star(5, 64), heart(64))
    sa, sb = _times(a, s), _times(b, s)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        c0, cq = descriptors(sa), descriptors(sb)
        spec_ = interpolate_descriptors(c0, cq, 10, "hfs")
        frames, settings, table = choose(sa, sb, 10)
        al = align(sa, np.roll(sb, 5))
    assert np.array_equal(spec_, _times(interpolate_descriptors(descriptors(a), descriptors(b),
                                                                10, "hfs"), s))
    frames0, settings0, table0 = choose(a, b, 10)
    assert settings == settings0 and np.array_equal(frames, _times(frames0, s))
    assert [t.label for t in table] == [t.label for t in table0]
    assert al.shift == align(a, np.roll(b, 5)).shift
    d = distance(descriptors(a), descriptors(b))
    if s > 2.0**-500:  # a square of 2**-1000 is itself below the smallest float
        assert distance(c0, cq) == d * s * s
        assert orientation(sa) == orientation(a) == 1
    assert orientation(sa) == 1  # decided in the curve's own units however small


@pytest.mark.parametrize("scale", [1e15 / 2.3, 1e-100, 3e-160, 1e-300])
def test_any_scale_within_the_limits_is_finite_and_scale_free(scale):
    """Not a power of two: rounding differs, so the frames agree to rounding (polar and
    auto, whose candidates include it, take a component's turn of exactly ±π either way
    round by rounding on this symmetric pair: only finite for them)."""
    z0, zq = star(5, 64) * scale, heart(64) * scale
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a, b = match_pair(z0, zq)
        for mode in MODES:
            f = interpolate(a, b, 12, mode)
            assert np.all(np.isfinite(f))
            q = core.quality.frame_quality(f)
            # every figure measured is finite (visual_step: None, not asked for here)
            assert q.visual_step is None
            assert all(np.all(np.isfinite(np.asarray(v, dtype=float)))
                       for v in q if v is not None)
            score = sequence_score(f)
            assert np.isfinite(score.area_deviation) and np.isfinite(score.smoothness)
            if mode in ("linear", "hfs", "cast"):
                a1, b1 = match_pair(star(5, 64), heart(64))
                ref = interpolate(a1, b1, 12, mode)
                np.testing.assert_allclose(f / scale, ref, rtol=0, atol=1e-12)
                assert score.crossing_frames == sequence_score(ref).crossing_frames


@pytest.mark.parametrize("s", [2.0**48, 2.0**-333])
def test_compound_pairs_and_frames_scaled(s):
    """Tiny and huge compound shapes pair as at unit size (the matching in box units is
    helper ``match``'s; the property tests of helper ``cross`` sweep ×1e-6 … ×1e6)."""
    a, b = _ring(), _blob()
    sa, sb = _ring(s), _blob(s)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pairs = match_contours(sa, sb)
        out = interpolate_shapes(sa, sb, 8, "hfs", total_points=120)
        auto = interpolate_shapes(sa, sb, 6, "auto", total_points=120)
        q = compound_quality(out.frames, out.offsets)
    assert pairs == match_contours(a, b)
    base = interpolate_shapes(a, b, 8, "hfs", total_points=120)
    np.testing.assert_allclose(out.frames / s, base.frames, rtol=0, atol=1e-12)
    assert auto.settings == interpolate_shapes(a, b, 6, "auto", total_points=120).settings
    assert np.all(np.isfinite(q.area)) and np.all(q.crossings >= 0)


def test_tiny_pins_land_where_they_do_at_unit_size():
    s = 2.0**-400
    za, zb = polygon(4, 32), star(4, 32)
    pins = [((1.0, 0.0), (1.0, 0.0)), ((0.0, 1.0), (0.0, 1.0))]
    a, b = pin_resample(za, zb, 32, pins)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sa, sb = pin_resample(_times(za, s), _times(zb, s), 32,
                              [((x0 * s, y0 * s), (x1 * s, y1 * s)) for (x0, y0), (x1, y1) in pins])
    assert np.array_equal(sa, _times(a, s)) and np.array_equal(sb, _times(b, s))


# -- odd values anywhere: a ValueError, never another error nor a warning ----------------

ODD = [None, "x", 10**400, -10**400, 1e308, 5e-324, -1, 0, 1j, True, [], [1, 2],
       np.zeros((2, 2)), np.array([np.nan]), np.full(N, 1e300 + 0j), np.full(N, 0j),
       float("nan"), object()]
TAKERS = {
    "interpolate z0": lambda v: interpolate(v, ZQ, 4),
    "interpolate frames": lambda v: interpolate(Z0, ZQ, v),
    "interpolate ratio": lambda v: interpolate(Z0, ZQ, 4, law="linear", ratio=v),
    "interpolate points": lambda v: interpolate(Z0, ZQ, 4, law="curve", points=v),
    "interpolate phases": lambda v: interpolate(Z0, ZQ, 6, "cast", phases=v),
    "interpolate frame_nu": lambda v: interpolate(Z0, ZQ, 2, frame_nu=v),
    "interpolate_descriptors": lambda v: interpolate_descriptors(v, CQ, 4),
    "synthesize": lambda v: synthesize(v),
    "descriptors": lambda v: descriptors(v),
    "match_pair": lambda v: match_pair(v, ZQ),
    "match_pair n": lambda v: match_pair(Z0, ZQ, v),
    "orientation": lambda v: orientation(v),
    "budget weights": lambda v: budget(v, 64),
    "budget total": lambda v: budget([1, 2], v),
    "pin_resample pins": lambda v: pin_resample(Z0, ZQ, N, v),
    "progress frames": lambda v: progress(v),
    "default_phases": lambda v: default_phases(v),
    "circle radius": lambda v: circle(8, v),
    "preset": lambda v: preset(v),
    "Shape": lambda v: Shape([v]),
    "Shape.from_layout offsets": lambda v: Shape.from_layout(np.concatenate([Z0, 0.3 * ZQ]), v),
    "match_contours pairs": lambda v: match_contours(A, B, v),
    "pair_weights pairs": lambda v: pair_weights(A, B, v),
    "match_shapes pins": lambda v: match_shapes(A, B, 96, pins=v),
    "interpolate_keys key_frames": lambda v: interpolate_keys(KEYS[:2], v, {"mode": "linear"}),
    "interpolate_keys settings": lambda v: interpolate_keys(KEYS[:2], [0, 4], v),
    "sequence_score": lambda v: sequence_score(v),
    "sequence_score s": lambda v: sequence_score(FRAMES, s=v),
    "increments": lambda v: increments(v),
    "hfs_frame budget": lambda v: hfs_frame(C0, CQ, v),
}


@pytest.mark.parametrize("take", list(TAKERS.values()), ids=list(TAKERS))
def test_odd_values_are_a_value_error_and_no_warning(take):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for v in ODD:
            try:
                take(v)
            except ValueError as exc:
                assert "\n" not in str(exc)


def test_a_chains_batched_alignment_takes_tiny_pairs_as_one_by_one():
    """``matched_ends`` (a key's contours aligned together) is ``matched_end`` of each, bit
    for bit, for tiny contours too (those are aligned in their own units)."""
    from fdstudio.core.curves import matched_end, matched_ends

    rng = np.random.default_rng(7)
    refs, zs = [], []
    for i in range(6):
        s = 2.0**-700 if i % 2 else 1.0
        refs.append(_times(star(5, 40, 0.5, 1.0 + 0.1 * i) + rng.normal() * 0.1, s))
        zs.append(_times(np.roll(heart(40, 1.0 + 0.05 * i)[::-1], 7 * i), s))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = matched_ends(refs, zs, [40] * 6)
    for r, z, g in zip(refs, zs, got, strict=True):
        assert np.array_equal(g, matched_end(r, z, 40))
        assert np.array_equal(g, match_pair(r, z, 40)[1])
