"""The teaching notebook runs and says what the paper says; the notebook helpers draw.

docs/notebooks/fourier-descriptors.ipynb is executed with nbclient on the current
Python (ipykernel), and the numbers its cells print are checked against the laws
(docs/math.md §2-8): push/pull counts, Parseval, the linear and HFS distance laws, the Thales
sphere, casting's end frames, and the exercises' answers.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from fdstudio import core, notebook
from fdstudio.io import anim_svg

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "docs" / "notebooks" / "fourier-descriptors.ipynb"
SVG = "{http://www.w3.org/2000/svg}"


def star_heart(q: int = 12) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, q, "hfs")


# -- the helpers -----------------------------------------------------------------------
def test_show_is_an_inline_animated_svg():
    z = star_heart(12)
    fig = notebook.show(z, size=200, fps=10)
    root = ET.fromstring(fig._repr_svg_().encode())
    (path,) = root.findall(f"{SVG}path")
    anim = path.find(f"{SVG}animate")
    assert anim.get("attributeName") == "d" and anim.get("dur") == "1.3s"
    assert len(anim.get("values").split(";")) == 13
    html = fig._repr_html_()
    assert html.startswith("<div><svg") and "<?xml" not in html and "<animate" in html


def test_show_draws_like_the_animated_svg_export():
    """Same pixels as ``OUT.anim.svg`` with the same options (the export's mapping)."""
    z = star_heart(12)
    mine = notebook.show(z, size=256, fill="#4682b4", stroke="#1b1b1b", stroke_width=2)
    export = anim_svg.build_anim_svg(z, {"size": 256, "fill": "#4682b4"})

    def values(text):
        return ET.fromstring(text.encode()).find(f"{SVG}path/{SVG}animate").get("values")

    assert values(mine.svg) == values(export)


def test_show_one_shape_and_a_compound(tmp_path):
    fig = notebook.show(core.preset("heart"))
    (path,) = ET.fromstring(fig.svg.encode()).findall(f"{SVG}path")
    assert path.find(f"{SVG}animate") is None and path.get("d").count("M") == 1
    outer = np.exp(2j * np.pi * np.arange(8) / 8) * 2
    hole = np.exp(-2j * np.pi * np.arange(6) / 6) * 0.5
    shape = np.concatenate([outer, hole])
    fig = notebook.show(shape, offsets=[0, 8, 14], holes=[False, True])
    (path,) = ET.fromstring(fig.svg.encode()).findall(f"{SVG}path")
    assert path.get("d").count("M") == 2
    assert fig.save(tmp_path / "x.svg").read_text() == fig.svg


@pytest.mark.parametrize("kwargs, message", [
    ({"size": 5}, "size"),
    ({"fill": "red\" onload=\"x"}, "not a colour"),
    ({"precision": 8}, "precision"),
    ({"calc": "spline"}, "calc"),
    ({"offsets": [0, 5]}, "offsets"),
])
def test_show_refuses_bad_input(kwargs, message):
    with pytest.raises(ValueError, match=message):
        notebook.show(star_heart(3), **kwargs)
    with pytest.raises(ValueError, match="non-finite"):
        notebook.show(np.full((2, 4), np.nan, complex))


def test_spectrum_stems():
    c = np.zeros(16, complex)
    c[0], c[1], c[5], c[-3] = 9.0, 1.0, 0.5, 0.25j
    fig = notebook.spectrum(c, highlight=[5])
    assert fig.k.tolist() == [k for k in range(-7, 9) if k != 0]  # c(0) left out
    mags = dict(zip(fig.k.tolist(), fig.magnitude.tolist(), strict=True))
    assert (mags[1], mags[5], mags[-3], mags[2]) == (1.0, 0.5, 0.25, 0.0)
    root = ET.fromstring(fig.svg.encode())
    stems = [ln for ln in root.iter(f"{SVG}line") if ln.find(f"{SVG}title") is not None]
    assert len(stems) == 15
    tallest = {ln.find(f"{SVG}title").text.split(":")[0]:
               float(ln.get("y1")) - float(ln.get("y2")) for ln in stems}
    assert tallest["c(1)"] == pytest.approx(2 * tallest["c(5)"], abs=0.15)
    assert tallest["c(2)"] == 0
    assert sum(1 for ln in stems if ln.get("stroke") == "#e67e22") == 1  # highlighted c(5)
    assert notebook.spectrum(c, include_position=True, kmax=2).k.tolist() == [-2, -1, 0, 1, 2]


def test_helpers_need_no_qt():
    code = ("import sys; from fdstudio import core, notebook; "
            "notebook.show(core.preset('heart')).svg; "
            "notebook.spectrum(core.descriptors(core.preset('star:5'))).svg; "
            "sys.exit(any(m.startswith('PySide6') for m in sys.modules))")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    assert subprocess.run([sys.executable, "-c", code], env=env, cwd=ROOT).returncode == 0


# -- the notebook ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def executed():
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(nb)
    # the kernel runs this Python with this checkout first on its path
    env_path = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = env_path
    try:
        client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                         resources={"metadata": {"path": str(NOTEBOOK.parent)}})
        client.execute()
    finally:
        if old is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = old
    return nb


def output(nb, tag: str) -> str:
    (cell,) = [c for c in nb.cells if tag in c.get("metadata", {}).get("tags", [])]
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


def numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+\.\d+(?:e[-+]\d+)?|-?\d+e[-+]\d+", text)]


def test_notebook_ran_and_uses_fdstudio_here(executed):
    errors = [o for c in executed.cells if c.cell_type == "code" for o in c.outputs
              if o.output_type == "error"]
    assert errors == []


def test_notebook_descriptors_and_push_pull(executed):
    circle = output(executed, "circle")
    assert "c(1) = 2.000000" in circle
    assert all(v < 1e-12 for v in numbers(circle)[1:])
    lines = output(executed, "push-pull").strip().splitlines()
    assert len(lines) == 5
    for line in lines:
        k, kind, count, expected = re.match(
            r"k = +(-?\d+): (push|pull) at (\d+) points? \(\|k - 1\| = (\d+)\)", line).groups()
        assert int(count) == int(expected) == abs(int(k) - 1)
        assert kind == ("push" if int(k) >= 2 else "pull")


def test_notebook_laws(executed):
    assert numbers(output(executed, "parseval"))[-1] < 1e-12
    assert numbers(output(executed, "linear-law"))[-1] < 1e-12  # d = s² D
    start, end = numbers(output(executed, "hfs-law"))
    assert start < 1e-12 and end < 1e-12  # d(c0, cq) = S(q), d(cq, cQ) = D − S(q)
    hfs_sphere, lin_line, lin_min = numbers(output(executed, "thales"))
    assert hfs_sphere < 1e-12 and lin_line < 1e-12 and lin_min < 1
    assert max(numbers(output(executed, "casting"))) < 1e-12


def test_notebook_answers(executed):
    assert "{5: 4, -3: 4}" in output(executed, "answer-1")
    assert numbers(output(executed, "answer-2")) == [0.25, 0.5]
    lag, inside = numbers(output(executed, "answer-3"))
    assert lag > 0.01 and inside > 0.01 and "never ahead: True" in output(executed, "answer-3")
    count = int(re.search(r"answer 4: (\d+)", output(executed, "answer-4")).group(1))
    assert 1 <= count <= 12


def test_notebook_shows_animations(executed):
    shown = [o for c in executed.cells if c.cell_type == "code" for o in c.outputs
             if o.output_type in ("display_data", "execute_result")]
    svgs = [o["data"]["image/svg+xml"] for o in shown if "image/svg+xml" in o["data"]]
    assert len(svgs) >= 5
    assert sum("<animate" in s for s in svgs) >= 3  # linear, HFS and casting play inline
    assert all("text/html" in o["data"] for o in shown)


def test_answers_are_collapsed():
    nbformat = pytest.importorskip("nbformat")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    answers = [c for c in nb.cells if "solution" in c.metadata.get("tags", [])]
    assert len(answers) == 4
    assert all(c.metadata["jupyter"]["source_hidden"] for c in answers)
    assert all(c.cell_type != "code" or not c.get("outputs") for c in nb.cells)  # stored clean
