"""The quality benchmark's pipeline (benchmarks/bench_quality.py) on synthetic pairs, no npm.

The icon set and flubber come from npm only in the benchmark itself; here the pairs are
presets, and the flubber check runs only where a previous benchmark run left flubber in
``benchmarks/.cache``.
"""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core
from fdstudio.core.auto import choose

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "benchmarks" / "bench_quality.py"


def _load():
    spec = importlib.util.spec_from_file_location("bench_quality_under_test", BENCH)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


bq = _load()

SPECS = [("star:5", "heart"), ("polygon:3", "fig1b"), ("circle", "star:7:0.3")]


@pytest.fixture(scope="module")
def pairs():
    return [(bq.prepare(core.preset(a, 300)), bq.prepare(core.preset(b, 200)))
            for a, b in SPECS]


@pytest.fixture(scope="module")
def results(pairs):
    out: dict[str, list] = {}
    for a, b in pairs:
        for name, r in bq.evaluate_pair(a, b, repeats=1).items():
            out.setdefault(name, []).append(r)
    return out


def test_prepare_gives_n_points_centred_unit_rms():
    z = bq.prepare(core.preset("heart", 999) * 7 + (3 - 2j))
    assert z.shape == (bq.N,)
    assert abs(z.mean()) < 1e-12
    assert np.sqrt(np.mean(np.abs(z) ** 2)) == pytest.approx(1.0, abs=1e-12)
    # by arc length: every edge the same length, to the corner cutting of resampling
    edges = np.abs(np.diff(np.append(z, z[0])))
    assert edges.max() / edges.min() < 1.2


def test_read_ring_takes_the_largest_outline(tmp_path):
    svg = tmp_path / "two.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">'
                   '<path d="M1,1H3V3H1Z M5,5H20V10H5Z"/></svg>', encoding="utf-8")
    z = bq.read_ring(svg)
    assert z.shape == (bq.N,)
    # the 15 × 5 rectangle, not the 2 × 2 square: width over height 3
    assert np.ptp(z.real) / np.ptp(z.imag) == pytest.approx(3.0, rel=1e-9)


def test_make_pairs_are_disjoint_and_consecutive():
    rings = [(f"r{i}", np.full(4, i, dtype=complex)) for i in range(7)]
    prs = bq.make_pairs(rings)
    assert [p[0] for p in prs] == ["r0 → r1", "r2 → r3", "r4 → r5"]
    assert all(p[1][0] == 2 * k and p[2][0] == 2 * k + 1 for k, p in enumerate(prs))


def test_frames_are_fd_studios_own(pairs):
    for a, b in pairs:
        got = bq.fd_frames(a, b, repeats=1)
        am, bm = core.match_pair(a, b, n=a.size)
        assert list(got) == [name for name, _ in bq.FIXED] + [name for name, _ in bq.AUTO]
        np.testing.assert_array_equal(got["linear"][0], core.interpolate(am, bm, bq.Q, "linear"))
        np.testing.assert_array_equal(got["casting ν=6"][0],
                                      core.interpolate(am, bm, bq.Q, "cast", nu=6))
        np.testing.assert_array_equal(got["auto"][0], choose(am, bm, bq.Q)[0])
        np.testing.assert_array_equal(got["auto, vary_nu=True"][0],
                                      choose(am, bm, bq.Q, vary_nu=True)[0])
        for z, seconds in got.values():
            assert z.shape == (bq.Q + 1, bq.N)
            assert seconds > 0


def test_table_has_every_row_and_sane_values(results):
    rows = bq.summarise(results)
    assert [r["setting"] for r in rows] == [n for n in bq.LABELS if n != bq.FLUBBER]
    for r in rows:
        assert r["pairs"] == len(SPECS)
        assert 0.0 <= r["crossing_free"] <= 1.0
        assert 0.0 <= r["mean_crossing_frames"] <= bq.Q - 1
        assert 0.0 <= r["area_dev_median"] <= r["area_dev_p95"]
        if r["setting"] == bq.ORACLE:
            assert np.isnan(r["seconds"])
        else:
            assert r["seconds"] > 0
    by = {r["setting"]: r for r in rows}
    # the oracle is the best fixed setting of each pair; auto searches a superset
    for k in range(len(SPECS)):
        best = min(results[name][k].crossing_frames for name, _ in bq.FIXED)
        assert results[bq.ORACLE][k].crossing_frames == best
        assert results["auto"][k].crossing_frames <= best
    assert by[bq.ORACLE]["mean_crossing_frames"] <= min(
        by[name]["mean_crossing_frames"] for name, _ in bq.FIXED)
    table = bq.markdown(bq.display_rows(rows))
    lines = table.splitlines()
    assert len(lines) == 2 + len(rows)
    assert lines[0].startswith("| setting | crossing-free |")
    assert all(f"| {r['setting']} |" in table for r in rows)


def test_scores_match_sequence_score(pairs, results):
    a, b = pairs[0]
    z = core.interpolate(*core.match_pair(a, b, n=a.size), bq.Q, "hfs")
    sc = core.sequence_score(z)
    got = results["HFS (high-first)"][0]
    assert (got.crossing_frames, got.area_deviation) == (sc.crossing_frames,
                                                         sc.area_deviation)


def test_same_as_linear_reindexes_and_refuses_other_starts(pairs):
    a, b = pairs[0]
    lin = core.interpolate(*core.match_pair(a, b, n=a.size), bq.Q, "linear")
    perm = np.roll(np.arange(a.size)[::-1], 5)  # reversed and rotated, as flubber may
    assert bq.same_as_linear(lin[:, perm], a, lin) == 0.0
    assert bq.same_as_linear(lin[:, perm] * 1.5, a, lin) == np.inf


_CACHED = (bq.CACHE / "node_modules" / "flubber" / "package.json").exists()


@pytest.mark.skipif(shutil.which("node") is None or not _CACHED,
                    reason="needs node and flubber in benchmarks/.cache (run the benchmark)")
def test_flubber_is_linear_on_the_same_rings(pairs):
    seqs, version = bq.flubber_frames(pairs, bq.CACHE / "node_modules", repeats=1)
    assert version
    for (z, seconds), (a, b) in zip(seqs, pairs, strict=True):
        assert z.shape == (bq.Q + 1, bq.N)
        assert seconds > 0
        lin = core.interpolate(*core.match_pair(a, b, n=a.size), bq.Q, "linear")
        assert bq.same_as_linear(z, a, lin) < 1e-9
