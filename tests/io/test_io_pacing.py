"""Pacing in project files (docs/math.md §20): written with every segment, a file written
before it reads as the paper's clock with its frames kept, "visual" round-trips, and a bad
value is refused naming the field."""

from __future__ import annotations

import dataclasses
import json

import pytest

from fdstudio.io.project import (
    VERSION,
    ProjectError,
    load_project,
    save_project,
    state_from_json,
    state_to_json,
)
from fdstudio.resources import resource_path

EXAMPLES = ("fig3-casting", "compound-B-to-8", "letters-S-U-N")


def _example(name: str):
    return load_project(resource_path("examples") / f"{name}.fdstudio")


def _with_pacing(state, pacing: str):
    kf = state.keyframes
    segs = tuple(dataclasses.replace(s, settings=s.settings.replace(pacing=pacing))
                 for s in kf.segments)
    return dataclasses.replace(state, keyframes=dataclasses.replace(kf, segments=segs))


def _same_frames(a, b) -> bool:
    fa, fb = a.animation().frames(), b.animation().frames()
    return fa.frames.tobytes() == fb.frames.tobytes()


@pytest.mark.parametrize("name", EXAMPLES)
def test_a_file_without_pacing_reads_as_descriptor_and_keeps_its_frames(name):
    state = _example(name)  # bundled files of versions 1 and 2: no pacing in them
    text = (resource_path("examples") / f"{name}.fdstudio").read_text(encoding="utf-8")
    assert '"pacing"' not in text
    assert all(s.settings.pacing == "descriptor" for s in state.keyframes.segments)
    # the current version writes it with every segment
    now = state_to_json(state)
    obj = json.loads(now)
    assert obj["version"] == VERSION == 3
    assert [seg["settings"]["pacing"] for seg in obj["segments"]] == \
        ["descriptor"] * len(obj["segments"])
    # a version-3 file written before pacing existed (the same file without the field)
    for seg in obj["segments"]:
        del seg["settings"]["pacing"]
    before = state_from_json(json.dumps(obj))
    assert before.keyframes == state.keyframes
    assert _same_frames(before, state)


@pytest.mark.parametrize("name", EXAMPLES)
def test_visual_pacing_round_trips_through_a_file(tmp_path, name):
    state = _with_pacing(_example(name), "visual")
    path = tmp_path / f"{name}.fdstudio"
    save_project(path, state)
    text = path.read_text(encoding="utf-8")
    assert text.count('"pacing": "visual"') == len(state.keyframes.segments)
    back = load_project(path)
    assert back.keyframes == state.keyframes
    assert all(s.settings.pacing == "visual" for s in back.keyframes.segments)
    assert _same_frames(back, state)
    # and the frames are paced: not the descriptor ones, the keys the same
    paced = back.animation().frames()
    plain = _example(name).animation().frames()
    assert paced.frames.tobytes() != plain.frames.tobytes()
    for f in paced.key_frames:
        assert paced.frames[f].tobytes() == plain.frames[f].tobytes()


@pytest.mark.parametrize("value, shown", [('"fast"', "'fast'"), ("1", "1"), ("null", "None")])
def test_a_bad_pacing_is_refused_naming_the_field(value, shown):
    obj = json.loads(state_to_json(_example("letters-S-U-N")))
    text = json.dumps(obj).replace('"pacing": "descriptor"', f'"pacing": {value}', 1)
    with pytest.raises(ProjectError) as info:
        state_from_json(text)
    message = str(info.value)
    assert message.startswith("segments[0].settings: unknown pacing "), message
    assert shown in message and "descriptor, visual" in message and "\n" not in message


def test_a_version_1_file_refuses_a_bad_pacing_too():
    text = (resource_path("examples") / "fig3-casting.fdstudio").read_text(encoding="utf-8")
    bad = text.replace('"mode": "cast",', '"mode": "cast", "pacing": "even",', 1)
    with pytest.raises(ProjectError, match=r"^settings: unknown pacing 'even'"):
        state_from_json(bad)
    good = text.replace('"mode": "cast",', '"mode": "cast", "pacing": "visual",', 1)
    assert state_from_json(good).settings.pacing == "visual"
