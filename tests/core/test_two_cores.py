"""Work split in two halves on two cores (``core.two_cores``): the same results bit for bit
as on one core, the second half on the worker thread, short arrays and one core whole."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from fdstudio.core import pacing, preset, two_cores
from fdstudio.core.auto_cross import PartCrossings


@pytest.fixture
def one_core(monkeypatch):
    def use(cores: int) -> None:
        monkeypatch.setattr(two_cores, "_cores", lambda: cores)
    return use


def test_halves_split_at_the_middle_and_use_the_worker(one_core):
    one_core(2)
    seen = []

    def fn(a, b):
        seen.append((a, b, threading.current_thread().name))
        return list(range(a, b))

    out = two_cores.halves(fn, 9)
    assert out == [[0, 1, 2, 3], [4, 5, 6, 7, 8]]
    names = {(a, b): name for a, b, name in seen}
    assert names[(4, 9)].startswith("fdstudio-geos")
    assert names[(0, 4)] == threading.current_thread().name


def test_short_arrays_and_one_core_run_whole(one_core):
    one_core(2)
    assert two_cores.halves(lambda a, b: (a, b), two_cores.MIN_SPLIT - 1) == [(0, 7)]
    assert two_cores.halves(lambda a, b: (a, b), 2, least=2) == [(0, 1), (1, 2)]
    one_core(1)
    assert two_cores.halves(lambda a, b: (a, b), 100) == [(0, 100)]


def test_a_call_from_the_worker_runs_whole(one_core):
    one_core(2)
    inner = two_cores.halves(lambda a, b: two_cores.halves(lambda c, d: (c, d), 20), 10)
    assert inner[1] == [(0, 20)]  # the worker does not wait on itself
    assert inner[0] == [(0, 10), (10, 20)]


def test_a_pool_that_is_shut_down_runs_the_work_whole(one_core, monkeypatch):
    # at the interpreter's exit concurrent.futures takes no new work, while a worker
    # thread (the studio's frame store) may still be computing
    from concurrent.futures import ThreadPoolExecutor

    one_core(2)
    gone = ThreadPoolExecutor(max_workers=1)
    gone.shutdown()
    monkeypatch.setattr(two_cores, "_pool", gone)
    assert two_cores.halves(lambda a, b: (a, b), 20) == [(0, 20)]


def test_an_error_in_either_half_is_raised(one_core):
    one_core(2)

    def fn(a, b):
        if a > 0:
            raise ValueError("second half")
        return a

    with pytest.raises(ValueError, match="second half"):
        two_cores.halves(fn, 10)


def _path(n: int = 64, f: int = 41) -> np.ndarray:
    s = np.linspace(0, 1, f)[:, None]
    a = (1 - s) * preset(f"star:5@{n}") + s * np.roll(preset(f"polygon:4@{n}"), 9) * 0.8
    b = (1 - s) * preset(f"circle@{n}") * 0.3 + s * preset(f"heart@{n}") * 0.2 + 0.1
    return np.concatenate((a, b), axis=1)


def test_visual_steps_are_the_same_on_one_core_and_two(one_core):
    z, o = _path(), np.array([0, 64, 128])
    one_core(1)
    alone = pacing.visual_steps(z, o, (False, False))
    one_core(2)
    both = pacing.visual_steps(z, o, (False, False))
    assert alone.size == 40 and alone.max() > 0
    np.testing.assert_array_equal(both, alone)


def test_part_crossings_are_the_same_on_one_core_and_two(one_core):
    z, o = _path(f=161), np.array([0, 64, 128])
    parts = [[z[:, :64], z[:, :64][::-1]], [z[:, 64:], z[:, 64:] * 1.5]]
    out = {}
    for cores in (1, 2):
        one_core(cores)
        pc = PartCrossings(o, [], lambda g, j, i: parts[j][i])
        out[cores] = [pc.rows([i, k]) for i in (0, 1) for k in (0, 1)]
    for (r1, w1), (r2, w2) in zip(out[1], out[2], strict=True):
        assert w1 == w2
        np.testing.assert_array_equal(r1, r2)
    assert any(r[1:-1].any() for r, _ in out[1])
