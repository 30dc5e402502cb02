"""Every spec the CLI names is read once (issue 22 §3): its compound shape and its one
outline come from that one read, for an SVG (the parser counted) and for a plug-in
loader (its calls counted)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from fdstudio.io import registry, shapes, svg

DATA = Path(__file__).resolve().parent.parent / "data" / "compound"


@pytest.fixture
def parses(monkeypatch):
    """How many times each SVG was parsed (``svg._parse`` counted by file name)."""
    seen: Counter[str] = Counter()
    real = svg._parse

    def counted(data, where):
        seen[Path(where).name] += 1
        return real(data, where)

    monkeypatch.setattr(svg, "_parse", counted)
    return seen


@pytest.fixture
def spy(monkeypatch, tmp_path):
    """A ``.spy`` loader (one square) that counts its calls; the file it reads."""
    monkeypatch.setattr(registry, "_READERS", dict(registry._READERS))
    calls: list[tuple] = []

    def loader(path, fragment, n):
        calls.append((path, fragment, n))
        return [[0, 0], [3, 0], [3, 3], [0, 3]]

    shapes.register_loader(".spy", loader)
    p = tmp_path / "square.spy"
    p.write_text("anything")
    return p, calls


@pytest.mark.parametrize("name", ["octagon_no_z.svg", "letter_b.svg"])
def test_info_parses_an_svg_once(capsys, run, parses, name):
    code, out, _ = run(capsys, "info", DATA / name)
    assert code == 0 and "contours" in out
    assert parses == {name: 1}


def test_export_of_two_outlines_parses_each_svg_once(capsys, run, parses, tmp_path):
    # two single outlines: the compound read and the two-outline path share the read
    out = tmp_path / "out.npz"
    code, _, err = run(capsys, "export", "--start", DATA / "octagon_no_z.svg",
                       "--end", "star:5", "-q", "--mode", "linear", "--frames", "4", "-o", out)
    assert code == 0, err
    assert parses == {"octagon_no_z.svg": 1}


def test_export_of_compound_shapes_parses_each_svg_once(capsys, run, parses, tmp_path):
    code, _, err = run(capsys, "export", "--start", DATA / "letter_b.svg",
                       "--end", DATA / "ring.svg", "-q", "--mode", "linear",
                       "--frames", "4", "-o", tmp_path / "out.npz")
    assert code == 0, err
    assert parses == {"letter_b.svg": 1, "ring.svg": 1}


def test_info_and_export_call_a_plugin_loader_once(capsys, run, spy, tmp_path):
    p, calls = spy
    code, out, err = run(capsys, "info", p)
    assert code == 0, err
    assert calls == [(p, None, None)]
    calls.clear()
    code, _, err = run(capsys, "export", "--start", p, "--end", "circle", "-q",
                       "--mode", "linear", "--frames", "3", "-o", tmp_path / "o.npz")
    assert code == 0, err
    assert calls == [(p, None, None)]
