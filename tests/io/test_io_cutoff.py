"""Casting's cut-off in project files (docs/math.md §8, soft casting): a file without it
reads as sharp with its frames kept, "soft" round-trips with its frames, and a bad value
is refused naming the field."""

from __future__ import annotations

import dataclasses
import json

import pytest

from fdstudio.io.project import (
    ProjectError,
    load_project,
    save_project,
    state_from_json,
    state_to_json,
)
from fdstudio.resources import resource_path

EXAMPLES = ("fig3-casting", "letters-S-U-N")


def _example(name: str):
    return load_project(resource_path("examples") / f"{name}.fdstudio")


def _with_cutoff(state, cutoff: str):
    kf = state.keyframes
    segs = tuple(dataclasses.replace(s, settings=s.settings.replace(cutoff=cutoff))
                 for s in kf.segments)
    return dataclasses.replace(state, keyframes=dataclasses.replace(kf, segments=segs))


def _frames(state):
    return state.animation().frames()


@pytest.mark.parametrize("name", EXAMPLES)
def test_a_file_without_cutoff_reads_sharp_and_keeps_its_frames(name):
    state = _example(name)
    text = (resource_path("examples") / f"{name}.fdstudio").read_text(encoding="utf-8")
    assert '"cutoff"' not in text
    assert all(s.settings.cutoff == "sharp" for s in state.keyframes.segments)
    obj = json.loads(state_to_json(state))
    assert [seg["settings"]["cutoff"] for seg in obj["segments"]] == \
        ["sharp"] * len(obj["segments"])
    for seg in obj["segments"]:  # the same file written before the field existed
        del seg["settings"]["cutoff"]
    before = state_from_json(json.dumps(obj))
    assert before.keyframes == state.keyframes
    assert _frames(before).frames.tobytes() == _frames(state).frames.tobytes()


@pytest.mark.parametrize("name", EXAMPLES)
def test_soft_round_trips_through_a_file(tmp_path, name):
    state = _with_cutoff(_example(name), "soft")
    path = tmp_path / f"{name}.fdstudio"
    save_project(path, state)
    assert path.read_text(encoding="utf-8").count('"cutoff": "soft"') == \
        len(state.keyframes.segments)
    back = load_project(path)
    assert back.keyframes == state.keyframes
    soft, plain = _frames(back), _frames(_example(name))
    assert soft.frames.tobytes() == _frames(state).frames.tobytes()
    # a casting segment's in-betweens change, every key stays
    assert soft.frames.tobytes() != plain.frames.tobytes()
    for f in soft.key_frames:
        assert soft.frames[f].tobytes() == plain.frames[f].tobytes()


def test_a_bad_cutoff_is_refused_naming_the_field():
    obj = json.loads(state_to_json(_example("letters-S-U-N")))
    text = json.dumps(obj).replace('"cutoff": "sharp"', '"cutoff": "blur"', 1)
    with pytest.raises(ProjectError) as info:
        state_from_json(text)
    message = str(info.value)
    assert message == ("segments[0].settings: unknown cutoff 'blur'; choose one of "
                       "sharp, soft"), message
