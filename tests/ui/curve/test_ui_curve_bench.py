"""The curve-editor benchmark module runs (its timings are for `make bench`, not asserted)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

BENCH = Path(__file__).resolve().parents[3] / "benchmarks" / "bench_ui_curve.py"


def test_bench_ui_curve_measures_one_paint_per_step(qapp):
    spec = importlib.util.spec_from_file_location("bench_ui_curve", BENCH)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    rows = module.measure(n=256, repeats=3)
    assert [r["step"] for r in rows] == ["mouse move → repaint", "preview_shape → repaint",
                                         "baseline: bare repaint"]
    for r in rows:
        assert r["repeats"] == 3 and r["median ms"] > 0
        assert r["paints per step"] == 1.0
