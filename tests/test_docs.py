"""The user guide tells the truth: its Python runs, its formulas are docs/math.md's, its
figures are made by docs/figures.py, its images exist (or are made by `make screenshots`),
and its command lines run."""

from __future__ import annotations

import doctest
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "docs" / "guide.md"
FIGURES = ROOT / "docs" / "figures.py"
#: Screenshots other scripts make (`make screenshots`, under Xvfb); the guide may cite them.
GUI_SCREENSHOTS = {"window.png", "spectrum.png", "timeline.png", "contact-sheet.png"}
FIGURE_PNGS = ("fig1.png", "fig2.png", "fig3.png", "fig4.png")


def _blocks(lang: str) -> list[tuple[int, str]]:
    """Fenced blocks of ``lang`` in the guide as (line number, text)."""
    text = GUIDE.read_text(encoding="utf-8")
    out = []
    for m in re.finditer(rf"^```{lang}\n(.*?)^```", text, flags=re.S | re.M):
        out.append((text[: m.start()].count("\n") + 1, m.group(1)))
    return out


def test_guide_python_blocks_are_doctests():
    blocks = _blocks("python")
    assert len(blocks) >= 10, "the guide should show the engine at work"
    assert all(">>>" in b for _, b in blocks), "every python block is a doctest"


def test_guide_doctests_pass():
    """All ``>>>`` examples, in order, sharing one namespace (like a reader's session)."""
    parser = doctest.DocTestParser()
    flags = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
    runner = doctest.DocTestRunner(optionflags=flags)
    globs: dict = {}
    ran = 0
    for line, text in _blocks("python"):
        test = parser.get_doctest(text, globs, f"guide.md:{line}", str(GUIDE), line)
        runner.run(test, out=sys.stdout.write, clear_globs=False)
        globs = test.globs
        ran += len(test.examples)
    result = runner.summarize(verbose=False)
    assert ran >= 40
    assert result.failed == 0, f"{result.failed} guide example(s) failed (see stdout)"


@pytest.mark.parametrize(
    "formula",
    [
        "c = fft(z) / N",
        "z = N · ifft(c)",
        "e^{−2πik/N}",  # the paper's 1-based count, docs/math.md §2
        "d(c, c') = Σ_{k≠0} |c(k) − c'(k)|²",  # docs/math.md §3 as corrected
        "Σ_i |z[i] − z'[i]|² = N · Σ_k |c(k) − c'(k)|²",
        "i_p = N·(p + (φ₁ − θ)/2π) / (k − 1)",  # docs/math.md §2: the maxima, pushed out
        "i_p = N·(p + ½ + (φ₁ − θ)/2π) / (k − 1)",  # the minima, pulled in
        "r = δ(Q)/δ(1)",
        "δ(q) ∝ 1 + (r − 1)(q − 1)/(Q − 1)",
        "c_q(0) = c_0(0) + s(q)·(c_Q(0) − c_0(0))",
        "c_q = (1 − s(q))·c_0 + s(q)·c_Q",
        "N/2, −(N/2−1), N/2−1, −(N/2−2), …, −1, 1",
        "α = (1 − λ) + j·√(λ(1 − λ))",
        "c_q(k) = α·c_0(k) + (1 − α)·c_Q(k)",
        "λ = B_left / D_k",
        "d(c_0, c_q) = S(q)",
        "d(c_q, c_Q) = D − S(q)",
        "Q1 + Q2 + Q3 = Q",
        "Σ_i |z_0[i] − z_Q[i+s]|²",
        "|k − 1|",
    ],
)
def test_guide_states_the_formulas_of_math_md(formula):
    assert formula in GUIDE.read_text(encoding="utf-8")


def test_guide_names_the_papers_figure_parameters():
    text = GUIDE.read_text(encoding="utf-8")
    for phrase in ("N = 64 and Q = 19", "Q1 = Q3 = 8, Q2 = 3, ν = 6", "c(1) = 3"):
        assert phrase in text


def test_guide_fig1_c1_matches_core():
    from fdstudio.core import FIG1_C1

    assert f"**c(1) = {FIG1_C1:g}**" in GUIDE.read_text(encoding="utf-8")


def test_guide_images_exist_or_are_made_by_screenshots():
    text = GUIDE.read_text(encoding="utf-8")
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert images
    for rel in images:
        path = GUIDE.parent / rel
        assert rel.startswith("screenshots/"), rel
        if path.name in GUI_SCREENSHOTS:
            continue  # made by `make screenshots` under Xvfb
        assert path.is_file(), f"the guide shows {rel}, which does not exist"
    for name in FIGURE_PNGS:
        assert f"screenshots/{name}" in images


def test_figures_script_renders_every_figure(tmp_path):
    out = tmp_path / "figs"
    proc = subprocess.run(
        [sys.executable, str(FIGURES), "--out", str(out)],
        capture_output=True, text=True, timeout=120, cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    from PIL import Image

    for name in FIGURE_PNGS:
        with Image.open(out / name) as img:
            assert img.format == "PNG"
            w, h = img.size
            assert w >= 800 and h >= 150
            px = np.asarray(img.convert("L"))
            ink = float((px < 200).mean())
            assert 0.005 < ink < 0.5, f"{name}: {ink:.3%} dark pixels — blank or smeared?"


def test_figures_follow_the_paper():
    sys.path.insert(0, str(FIGURES.parent))
    try:
        import figures
    finally:
        sys.path.remove(str(FIGURES.parent))
    from fdstudio.core import descriptors, distance, lowpass, progress, synthesize

    panels = {letter: z for letter, z, _ in figures.fig1_panels()}
    assert len(figures.push_points(panels["a"])) == 1
    assert len(figures.push_points(panels["c"])) == 4   # c(5) pushes at 4 points
    assert len(figures.push_points(panels["d"])) == 14  # c(−13) pulls at 14 points
    for frames in (figures.fig2_frames(), figures.fig3_frames(), figures.fig4_frames()):
        assert frames.shape == (20, 64)
    f3 = figures.fig3_frames()
    c = descriptors(f3)
    assert np.allclose(f3[8], synthesize(lowpass(c[0], 6)))
    assert np.allclose(f3[11], synthesize(lowpass(c[-1], 6)))
    # the paper's point: HFS in-betweens (Fig. 4) are jarred and entangled, casting's
    # (Fig. 3) smooth — more frames of Fig. 4 cross themselves, and they turn more
    from fdstudio.core.quality import self_intersection_counts

    def turning(z):  # total absolute turning, in turns
        d = np.roll(z, -1, axis=-1) - z
        return np.abs(np.angle(np.roll(d, -1, axis=-1) / d)).sum(axis=-1) / (2 * np.pi)

    x3 = self_intersection_counts(f3)
    x4 = self_intersection_counts(figures.fig4_frames())
    assert (x4 > 0).sum() >= 3 * max((x3 > 0).sum(), 1)
    assert turning(figures.fig4_frames()[1:-1]).mean() > 1.1 * turning(f3[1:-1]).mean()
    f4 = descriptors(figures.fig4_frames())
    d = distance(f4[0], f4[-1])
    assert np.allclose(distance(f4[0], f4), progress(19, "linear", 3.0) * d)


def _console_commands() -> list[str]:
    cmds = []
    for _, text in _blocks("console"):
        cmds += [line[2:] for line in text.splitlines() if line.startswith("$ fdstudio")]
    return cmds


@pytest.mark.slow  # over 5 s on the 2-core machine (make test-fast skips it)
def test_guide_command_lines_run(tmp_path):
    pytest.importorskip("fdstudio.cli")
    cmds = _console_commands()
    assert cmds
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        p for p in (str(ROOT), os.environ.get("PYTHONPATH", "")) if p)}
    for cmd in cmds:
        argv = shlex.split(cmd)
        proc = subprocess.run(
            [sys.executable, "-m", "fdstudio", *argv[1:]],
            capture_output=True, text=True, timeout=120, cwd=tmp_path, env=env,
        )
        assert proc.returncode == 0, f"`{cmd}` exited {proc.returncode}: {proc.stderr}"
    with np.load(tmp_path / "fig2.npz", allow_pickle=False) as data:
        assert data["frames"].shape == (20, 64)
