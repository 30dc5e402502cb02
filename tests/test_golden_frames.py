"""Every frame of every bundled example and of the paper's figures is what it was at
edac850 (issue 22's safeguard): rendered again through the same entry point as the
baseline in tests/data/golden/, max |Δ| ≤ 1e-12 of the shape's box.

A change meant to move frames re-baselines with tests/data/golden/make_golden.py (its
docstring says how) and names the examples it changes in its commit.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

GOLDEN = Path(__file__).resolve().parent / "data" / "golden"

#: max |Δ| allowed, as a fraction of the shape's box (the larger side, all frames)
TOLERANCE = 1e-12


def _make_golden():
    spec = importlib.util.spec_from_file_location("make_golden", GOLDEN / "make_golden.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


make_golden = _make_golden()
CASES = make_golden.case_names()


def test_every_case_has_a_baseline_and_every_baseline_a_case():
    stored = sorted(p.stem for p in GOLDEN.glob("*.npz"))
    assert stored == sorted(CASES), (
        "a bundled example was added or removed: render its baseline with "
        "tests/data/golden/make_golden.py NAME (or delete the stale .npz)")


def _worst(now: np.ndarray, base: np.ndarray, box: float) -> tuple[float, int]:
    """max |Δ| over the frames as a fraction of ``box``, and the frame where it is."""
    per_frame = np.abs(now - base).reshape(base.shape[0], -1).max(axis=1)
    q = int(np.argmax(per_frame))
    return float(per_frame[q]) / box, q


@pytest.mark.slow
@pytest.mark.parametrize("name", CASES)
def test_frames_match_the_baseline(name):
    with np.load(GOLDEN / f"{name}.npz", allow_pickle=False) as z:
        base = {key: z[key] for key in z.files}
    now = make_golden.render(name)
    assert sorted(now) == sorted(base), f"{name}: arrays {sorted(now)}, baseline {sorted(base)}"
    for key in ("k", "offsets", "holes", "keys"):  # the layout: exactly the same
        if key in base:
            assert np.array_equal(now[key], base[key]), (
                f"{name}: {key} {now[key].tolist()}, baseline {base[key].tolist()}")
    box = make_golden.box_size(base["frames"])
    for key in ("frames", "descriptors"):
        if key not in base:
            continue
        assert now[key].shape == base[key].shape, (
            f"{name}: {key} {now[key].shape}, baseline {base[key].shape}")
        dev, q = _worst(now[key], base[key], box)
        assert dev <= TOLERANCE, (
            f"{name}: {key} differ from the baseline by max |Δ| = {dev:.3g} of the box "
            f"({box:.6g}) at frame {q} (allowed {TOLERANCE:g})")
