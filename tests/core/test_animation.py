"""The one animation type (fdstudio.core.animation): a pair of outlines under the paper's
rules (``as_drawn``) is computed by the chain like every animation, and its frames are
``match_pair`` then ``interpolate`` bit for bit — whatever the direction the outlines were
drawn in, the alignment, the vertex counts, the resampling and the mode, ``auto`` too."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import Animation, FrameSet, MorphSettings, Shape, interpolate, match_pair


def _blob(rng: np.random.Generator, n: int) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 1 + 0.3 * np.sin(3 * t + rng.uniform(0, 6)) + 0.1 * rng.standard_normal(n)
    return r * np.exp(1j * t) + complex(*rng.normal(size=2))


def _paper(a, b, s: MorphSettings) -> np.ndarray:
    z0, zq = match_pair(a, b, n=s.common_n, method=s.resample_method, align_start=s.align,
                        match_orientation=s.align)
    return interpolate(z0, zq, s.frames, s.mode, **s.interpolation_options())


@pytest.mark.slow  # about 20 s here (make test-fast skips it)
@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), na=st.integers(8, 100), nb=st.integers(8, 100),
       cw=st.tuples(st.booleans(), st.booleans()),
       mode=st.sampled_from(["linear", "hfs", "cast", "polar", "auto"]),
       align=st.booleans(), common_n=st.none() | st.integers(3, 40),
       method=st.sampled_from(["arclength", "pseudo"]), frames=st.integers(3, 16))
def test_a_pair_of_outlines_is_the_papers_morph(seed, na, nb, cw, mode, align, common_n,
                                                method, frames):
    rng = np.random.default_rng(seed)
    a, b = _blob(rng, na), _blob(rng, nb)
    a = a[::-1].copy() if cw[0] else a
    b = b[::-1].copy() if cw[1] else b
    s = MorphSettings(mode=mode, frames=frames, align=align, common_n=common_n,
                      resample_method=method)
    want = _paper(a, b, s)
    anim = Animation((Shape.single(a), Shape.single(b)), (0, frames), (s,), False,
                     ((),), ((),), (a, b), as_drawn=True)
    got = anim.frames()
    assert isinstance(got, FrameSet)
    np.testing.assert_array_equal(got.frames, want)
    np.testing.assert_array_equal(got.offsets, [0, want.shape[1]])
    assert got.holes == (False,) and got.styles is None
    frames_, key_frames, offsets, holes = got  # unpacks as the old 4-tuple
    assert frames_ is got.frames and list(key_frames) == [0, frames]


def test_without_the_papers_rules_a_clockwise_pair_runs_in_normal_form():
    """The compound rules (normal form) differ from the paper's for a clockwise outline:
    the flag is what chooses, not the number of contours."""
    rng = np.random.default_rng(3)
    a, b = _blob(rng, 64)[::-1].copy(), _blob(rng, 64)
    s = MorphSettings(mode="hfs", frames=8)
    paper = Animation((Shape.single(a), Shape.single(b)), (0, 8), (s,), False, ((),), ((),),
                      (a, b), as_drawn=True).frames().frames
    normal = Animation((Shape.single(a), Shape.single(b)), (0, 8), (s,), False, ((),),
                       ((),), (a, b)).frames().frames
    np.testing.assert_array_equal(paper, _paper(a, b, s))
    assert np.abs(paper - normal).max() > 0.1  # the frames run the other way round
    np.testing.assert_array_equal(normal[0], Shape.single(a).contours[0])


def test_drawn_contours_must_be_the_keys():
    from fdstudio.core.keyframes import match_chain

    a = _blob(np.random.default_rng(1), 20)
    with pytest.raises(ValueError, match="drawn"):
        match_chain([Shape.single(a), Shape.single(a * 2)], drawn=[[a], [a[:10]]])
