"""``fdstudio info``: the values printed, checked against closed forms."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fdstudio import core
from fdstudio.cli import run_cli, shape_info


def info(capsys, *args) -> tuple[dict[str, str], list[list[str]]]:
    assert run_cli(["info", *map(str, args)]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    lines = out.splitlines()
    head = {}
    at = next(i for i, line in enumerate(lines) if line.startswith("largest descriptors"))
    for line in lines[:at]:
        if line.startswith("  contour "):
            continue
        key, value = line[:13].strip(), line[13:].strip()
        head[key] = value
    assert lines[at].startswith("largest descriptors")
    assert "(k != 0" in lines[at]
    assert lines[at + 1].split() == ["k", "|c(k)|", "theta", "(deg)"]
    rows = [line.split() for line in lines[at + 2:]]
    return head, rows


def test_info_circle(capsys):
    head, rows = info(capsys, "circle")
    n = 64
    assert head["shape"] == "circle" and head["N"] == "64"
    cx, cy = (float(v) for v in head["centroid"].strip("()").split(","))
    assert abs(cx) < 1e-12 and abs(cy) < 1e-12
    assert float(head["signed area"]) == pytest.approx(0.5 * n * math.sin(2 * math.pi / n),
                                                       rel=1e-6)
    assert head["orientation"] == "CCW"
    assert float(head["perimeter"]) == pytest.approx(2 * n * math.sin(math.pi / n), rel=1e-6)
    assert len(rows) == 10
    assert rows[0][0] == "1" and float(rows[0][1]) == pytest.approx(1.0)
    assert float(rows[0][2]) == pytest.approx(0.0, abs=0.005)
    assert all(float(r[1]) < 1e-12 for r in rows[1:])


def test_info_fig1b_phase_and_points(capsys):
    head, rows = info(capsys, "fig1b", "--points", 128)
    assert head["N"] == "128"
    top = {int(r[0]): (float(r[1]), float(r[2])) for r in rows[:2]}
    assert top[1][0] == pytest.approx(core.FIG1_C1, rel=1e-3)  # resampled by arc length
    assert top[2][1] == pytest.approx(60.0, abs=1.0)  # c(2) = e^{jπ/3}


def test_info_clockwise_file(tmp_path, capsys):
    z = 2 * core.reverse(core.preset("circle", 12)) + (3 - 1j)
    p = tmp_path / "cw.npy"
    np.save(p, z)
    head, rows = info(capsys, p)
    assert head["orientation"] == "CW" and head["N"] == "12"
    cx, cy = (float(v) for v in head["centroid"].strip("()").split(","))
    assert (cx, cy) == (pytest.approx(3), pytest.approx(-1))
    assert float(head["signed area"]) == pytest.approx(-4 * 0.5 * 12 * math.sin(math.pi / 6))
    assert rows[0][0] == "-1" and float(rows[0][1]) == pytest.approx(2.0)


def test_info_json_and_top(capsys):
    assert run_cli(["info", "star:5", "--json", "--top", "3"]) == 0
    doc = json.loads(capsys.readouterr().out)
    z = core.preset("star:5")
    c = core.descriptors(z)
    assert doc["shape"] == "star:5" and doc["N"] == 64
    assert doc["signed_area"] == pytest.approx(core.signed_area(z))
    assert doc["perimeter"] == pytest.approx(core.perimeter(z))
    assert doc["centroid"] == pytest.approx([c[0].real, c[0].imag])
    ks = [row[0] for row in doc["descriptors"]]
    assert len(ks) == 3 and ks[0] == 1
    mags = np.abs(c[1:])
    assert [row[1] for row in doc["descriptors"]] == pytest.approx(np.sort(mags)[::-1][:3])
    for k, mag, deg in doc["descriptors"]:
        assert mag == pytest.approx(abs(c[k]))
        assert deg == pytest.approx(math.degrees(np.angle(c[k])))


def test_shape_info_tie_order():
    # c(2) and c(-2) of equal size: the lower |k| first, then negative before positive
    c = np.zeros(16, dtype=complex)
    c[1], c[2], c[-2], c[-1] = 3, 0.5, 0.5, 0.5
    rows = shape_info(core.synthesize(c), top=4)["descriptors"]
    assert [r[0] for r in rows] == [1, -1, -2, 2]
