"""Every example in resources/examples opens through io.project and the Document, and
plays: every frame of the animation finite, each key frame the matched key."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fdstudio.io.project import load_project
from fdstudio.ui.examples import TITLES, add_examples_menu, example_paths, examples

EXAMPLES = Path(__file__).resolve().parent.parent / "resources" / "examples"
FILES = sorted(EXAMPLES.glob("*.fdstudio"))


def test_every_titled_example_exists_and_is_listed():
    names = [p.stem for p in example_paths()]
    assert names[:len(TITLES)] == list(TITLES)
    assert {p.name for p in FILES} == {f"{s}.fdstudio" for s in names}
    assert len(FILES) >= 10
    # every example has a title of its own: the arrow came out as "compound pins untwist"
    assert {p.stem for p in FILES} == set(TITLES)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_example_opens_and_plays(path, document):
    state = load_project(path)
    document.load_state(state, str(path))
    frames = document.sequence()
    kf = document.key_frames()
    last = document.total_frames()
    assert kf[0] == 0 and kf[-1] == last
    assert frames.shape[0] == last + 1
    assert np.all(np.isfinite(frames))
    for i in range(document.segment_count()):  # each segment runs between its matched keys
        document.set_current_key(i)
        a, b = document.matched_pair()
        assert frames.shape[1] == a.size
        np.testing.assert_allclose(frames[kf[i]], a, atol=1e-9)
        np.testing.assert_allclose(frames[kf[i + 1]], b, atol=1e-9)
    for k in range(last + 1):  # stepping through the timeline
        document.set_frame(k)
    assert document.frame == last


KEY_EXAMPLES = [p for p in FILES if len(load_project(p)["keys"]) >= 3]


def test_key_examples():
    assert len(KEY_EXAMPLES) >= 2
    loops = [p for p in KEY_EXAMPLES if load_project(p)["loop"]]
    assert loops
    modes = {s["settings"].mode for s in load_project(loops[0])["segments"]}
    assert len(modes) >= 3  # a mode of its own in each segment


@pytest.mark.parametrize("path", KEY_EXAMPLES, ids=lambda p: p.stem)
def test_key_example_plays_in_the_frame_store(path, document):
    from fdstudio.io.project import read_animation
    from fdstudio.model.frames import frame_store

    document.load_state(load_project(path), str(path))
    store = frame_store(document)
    assert store.wait()
    frames = store.frames()
    np.testing.assert_array_equal(frames, document.sequence())
    np.testing.assert_array_equal(frames, read_animation(path).frames()[0])  # the CLI's
    quality = store.quality()
    assert len(quality.area) == frames.shape[0]
    if document.loop:
        np.testing.assert_array_equal(frames[-1], frames[0])


def test_paper_settings():
    def settings(stem):
        return load_project(EXAMPLES / f"{stem}.fdstudio")["settings"]

    s2 = settings("fig2-hfs")
    assert (s2.mode, s2.frames, s2.law) == ("hfs", 19, "linear") and s2.ratio > 1
    s3 = settings("fig3-casting")
    assert (s3.mode, s3.frames, s3.nu, s3.effective_phases()) == ("cast", 19, 6, (8, 3, 8))
    s4 = settings("fig4-hfs")
    assert (s4.mode, s4.frames) == ("hfs", 19)
    st3 = load_project(EXAMPLES / "fig3-casting.fdstudio")
    st4 = load_project(EXAMPLES / "fig4-hfs.fdstudio")
    for which in ("start", "end"):
        np.testing.assert_array_equal(st3[which], st4[which])  # Fig. 4 on Fig. 3's shapes
        assert st3[which].size == 64
    for letter in "abcde":
        st = load_project(EXAMPLES / f"fig1{letter}.fdstudio")
        assert st["start"].size == 64


def test_fig_examples_are_what_the_script_makes(qapp):
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_examples",
                                                  EXAMPLES / "make_examples.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    made = mod.examples()
    spec = importlib.util.spec_from_file_location("make_key_examples",
                                                  EXAMPLES / "make_key_examples.py")
    keys = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(keys)
    made_keys = keys.examples()
    assert set(made) | set(made_keys) == {p.name for p in FILES}
    for name, state in made_keys.items():
        saved = load_project(EXAMPLES / name)
        # the animations have three keys or more; the compound examples are two-key morphs
        assert len(saved["keys"]) == len(state["keys"]) >= (2 if "compound" in name else 3)
        assert [s["settings"] for s in saved["segments"]] == [
            s["settings"] for s in state["segments"]]
        for a, b in zip(saved["keys"], state["keys"], strict=True):
            assert a["frame"] == b["frame"]
            assert [c.size for c in a["contours"]] == [c.size for c in b["contours"]]
            assert tuple(a["holes"]) == tuple(b["holes"])
    for name, state in made.items():
        saved = load_project(EXAMPLES / name)
        if name.startswith("fig"):  # pure maths: equal to rounding
            # Not bit for bit across machines: numpy's vectorised float64 maths (the
            # heart's trigonometry, hypot, interp) dispatches on the CPU's SIMD features,
            # and the last bit can differ — fig2's heart came out 9.5e-16 off on an AMD
            # EPYC machine (at edac850 too, with numpy 2.3.5, 2.4.5 and 2.4.6 and scipy
            # 1.16.3 and 1.17.1), the file having been made on another machine.
            # 1e-12 of the shape's box: the tolerance of the golden frames.
            for key in ("start", "end"):
                box = float(np.ptp(np.r_[saved[key].real, saved[key].imag]))
                np.testing.assert_allclose(saved[key], state[key], rtol=0, atol=1e-12 * box,
                                           err_msg=f"{name}: {key}")
        else:  # through fonts and image tracing: the same within font-version noise
            assert saved["start"].size == state["start"].size
        assert saved["settings"] == state["settings"]


def test_examples_menu(qapp):
    from PySide6.QtWidgets import QMenu

    menu = QMenu()
    opened = []
    actions = add_examples_menu(menu, opened.append)
    assert len(actions) == len(examples())
    assert actions[0].text().startswith("Fig. 1(a)")
    actions[-1].trigger()
    assert opened == [str(example_paths()[-1])]


def test_compound_examples_keep_their_contours_and_holes():
    """The compound examples are what their names say (docs/math.md §14)."""
    holes = {name: [sum(k["holes"]) for k in load_project(EXAMPLES / name)["keys"]]
             for name in ("compound-B-to-8.fdstudio", "compound-ring-to-disc.fdstudio",
                          "compound-two-blobs-to-one.fdstudio")}
    assert holes["compound-B-to-8.fdstudio"] == [2, 2]
    assert holes["compound-ring-to-disc.fdstudio"] == [1, 0]
    blobs = load_project(EXAMPLES / "compound-two-blobs-to-one.fdstudio")["keys"]
    assert [len(k["contours"]) for k in blobs] == [2, 1]
    hi = load_project(EXAMPLES / "compound-Hi-to-Oh.fdstudio")["keys"]
    assert len(hi[0]["contours"]) == 3 and sum(hi[0]["holes"]) == 0  # H, i's stem and dot
    assert sum(hi[1]["holes"]) >= 1  # O's counter (and h's, if the font closes it)
